//! The page's tables: cells typed as text or numbers, and one number format per column
//! (every number of a column fixed-point with the same decimals, or all scientific), so a
//! column never mixes `920388` and `1.2876e7`.

/// One cell.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// Text, as is.
    Text(String),
    /// A number in its column's format, then `suffix` (a unit, or empty).
    Number {
        /// The value.
        value: f64,
        /// Printed after the number (` µm`).
        suffix: String,
    },
}

impl Cell {
    /// A text cell.
    pub fn text(s: impl Into<String>) -> Self {
        Cell::Text(s.into())
    }
    /// A number without a unit.
    pub fn num(value: f64) -> Self {
        Cell::Number {
            value,
            suffix: String::new(),
        }
    }
}

/// How a column prints its numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Chosen from the column's numbers ([`NumberFormat::for_values`]).
    Auto,
    /// A fixed number of decimals.
    Fixed(usize),
}

/// The format of every number of one column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NumberFormat {
    /// Fixed point with this many decimals.
    Fixed(usize),
    /// Scientific, 5 significant digits (`1.2876e7`), as [`crate::output::num`] writes
    /// large and small numbers.
    Scientific,
}

impl NumberFormat {
    /// The format for a column of `values`: fixed point when every nonzero finite magnitude
    /// is in [1e-3, 1e6) and they span less than four decades, with the decimals that give
    /// the smallest four significant digits; otherwise scientific.
    pub fn for_values(values: impl IntoIterator<Item = f64>) -> Self {
        let mags = values
            .into_iter()
            .filter(|x| x.is_finite() && *x != 0.0)
            .map(f64::abs);
        let (lo, hi) = mags.fold((f64::INFINITY, 0.0_f64), |(lo, hi), m| {
            (lo.min(m), hi.max(m))
        });
        if hi == 0.0 {
            return NumberFormat::Fixed(0);
        }
        if lo < 1e-3 || hi >= 1e6 || hi / lo >= 1e4 {
            return NumberFormat::Scientific;
        }
        NumberFormat::Fixed((3 - lo.log10().floor() as i32).max(0) as usize)
    }

    /// `x` in this format; an exact zero is `0`, a NaN `-`, an infinity `∞` or `-∞`.
    pub fn apply(self, x: f64) -> String {
        match self {
            _ if x == 0.0 => "0".into(),
            _ if x.is_nan() => "-".into(),
            _ if x.is_infinite() => if x > 0.0 { "∞" } else { "-∞" }.into(),
            NumberFormat::Fixed(d) => format!("{x:.d$}"),
            NumberFormat::Scientific => format!("{x:.4e}"),
        }
    }
}

/// A table: its headers, each column's format, its rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The CSS class (`modes`, `matrix`, …).
    pub class: &'static str,
    /// Column headers.
    pub headers: Vec<String>,
    /// One format per column.
    pub formats: Vec<Format>,
    /// The rows, one cell per column.
    pub rows: Vec<Vec<Cell>>,
}

impl Table {
    /// An empty table of the columns `(header, format)`.
    pub fn new(class: &'static str, columns: &[(&str, Format)]) -> Self {
        Table {
            class,
            headers: columns.iter().map(|(h, _)| h.to_string()).collect(),
            formats: columns.iter().map(|(_, f)| *f).collect(),
            rows: Vec::new(),
        }
    }

    /// The number format of column `j`.
    pub fn number_format(&self, j: usize) -> NumberFormat {
        match self.formats.get(j) {
            Some(Format::Fixed(d)) => NumberFormat::Fixed(*d),
            _ => NumberFormat::for_values(self.rows.iter().filter_map(|r| match r.get(j) {
                Some(Cell::Number { value, .. }) => Some(*value),
                _ => None,
            })),
        }
    }

    /// The rows as printed: each number in its column's format.
    pub fn printed(&self) -> Vec<Vec<String>> {
        let formats: Vec<NumberFormat> = (0..self.headers.len())
            .map(|j| self.number_format(j))
            .collect();
        self.rows
            .iter()
            .map(|r| {
                r.iter()
                    .zip(&formats)
                    .map(|(c, f)| match c {
                        Cell::Text(s) => s.clone(),
                        Cell::Number { value, suffix } => format!("{}{suffix}", f.apply(*value)),
                    })
                    .collect()
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_column_with_a_large_number_is_scientific_throughout() {
        assert_eq!(
            NumberFormat::for_values([920388.0, 1.2876e7, 0.0]),
            NumberFormat::Scientific
        );
        let f = NumberFormat::for_values([920388.0, 1.2876e7]);
        assert_eq!(f.apply(920388.0), "9.2039e5");
        assert_eq!(f.apply(1.2876e7), "1.2876e7");
        assert_eq!(f.apply(0.0), "0");
    }

    #[test]
    fn a_fixed_column_has_the_decimals_of_its_smallest_number() {
        let f = NumberFormat::for_values([61.98448, 309.3, -223.2]);
        assert_eq!(f, NumberFormat::Fixed(2));
        assert_eq!(f.apply(61.98448), "61.98");
        assert_eq!(f.apply(309.3), "309.30");
        assert_eq!(
            NumberFormat::for_values([0.0079, 0.02]),
            NumberFormat::Fixed(6)
        );
        // Four decades or more: scientific, so that the smallest keeps its digits.
        assert_eq!(
            NumberFormat::for_values([0.5, 12000.0]),
            NumberFormat::Scientific
        );
        assert_eq!(
            NumberFormat::for_values([1e-4, 0.5]),
            NumberFormat::Scientific
        );
        assert_eq!(
            NumberFormat::for_values([0.0, f64::NAN]),
            NumberFormat::Fixed(0)
        );
        assert_eq!(NumberFormat::Fixed(1).apply(f64::NAN), "-");
    }

    #[test]
    fn a_table_prints_each_column_in_one_format() {
        let mut t = Table::new(
            "matrix",
            &[
                ("", Format::Auto),
                ("k", Format::Auto),
                ("phase", Format::Fixed(1)),
            ],
        );
        t.rows.push(vec![
            Cell::text("x"),
            Cell::num(920388.0),
            Cell::num(-79.66),
        ]);
        t.rows
            .push(vec![Cell::text("y"), Cell::num(1.2876e7), Cell::text("-")]);
        t.rows.push(vec![
            Cell::text("z"),
            Cell::Number {
                value: 0.0,
                suffix: " µm".into(),
            },
            Cell::num(164.0),
        ]);
        assert_eq!(
            t.printed(),
            vec![
                vec!["x", "9.2039e5", "-79.7"],
                vec!["y", "1.2876e7", "-"],
                vec!["z", "0 µm", "164.0"],
            ]
        );
    }
}
