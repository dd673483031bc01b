//! Matrices and vectors in the layout of Eq. 2.18, as text and LaTeX.

use std::fmt::Write;

use super::{DENSE_LIMIT, Factor, Names, common_factor, latex_symbol};
use crate::expr::Expr;
use crate::lagrange::{Derivation, SparseMatrix};

/// Pads the cells of each column to a common width. A column with a negative entry gets a
/// space before its other entries, so the numbers line up.
fn align(rows: &[Vec<String>]) -> Vec<String> {
    let cols = rows.iter().map(Vec::len).max().unwrap_or(0);
    let mut cells: Vec<Vec<String>> = rows.to_vec();
    for j in 0..cols {
        let negative = cells
            .iter()
            .any(|r| r.get(j).is_some_and(|c| c.starts_with('-')));
        if negative {
            for r in cells.iter_mut() {
                if let Some(c) = r.get_mut(j).filter(|c| !c.starts_with('-')) {
                    c.insert(0, ' ');
                }
            }
        }
    }
    let widths: Vec<usize> = (0..cols)
        .map(|j| {
            cells
                .iter()
                .filter_map(|r| r.get(j))
                .map(|c| c.chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    cells
        .iter()
        .map(|r| {
            let mut line = String::from("[");
            for (j, c) in r.iter().enumerate() {
                let pad = widths[j] - c.chars().count();
                let _ = write!(line, " {c}{}", " ".repeat(pad));
                if j + 1 < r.len() {
                    line.push(' ');
                }
            }
            line.push_str(" ]");
            line
        })
        .collect()
}

/// A grid of entries: a matrix, or a vector (one column).
struct Grid<'a> {
    rows: usize,
    cols: usize,
    /// Nonzero entries `(row, col, value)`.
    entries: Vec<(usize, usize, &'a Expr)>,
}

impl<'a> Grid<'a> {
    fn matrix(m: &'a SparseMatrix) -> Self {
        Grid {
            rows: m.n,
            cols: m.n,
            entries: m.entries.iter().map(|(i, j, e)| (*i, *j, e)).collect(),
        }
    }

    fn vector(v: &'a [Expr]) -> Self {
        Grid {
            rows: v.len(),
            cols: 1,
            entries: v
                .iter()
                .enumerate()
                .filter(|(_, e)| !e.is_zero())
                .map(|(i, e)| (i, 0, e))
                .collect(),
        }
    }

    fn factor(&self) -> Option<Factor> {
        common_factor(self.entries.iter().map(|(_, _, e)| *e))
    }

    fn cells(
        &self,
        factor: Option<&Factor>,
        print: impl Fn(&Expr) -> String,
    ) -> Vec<(usize, usize, String)> {
        self.entries
            .iter()
            .map(|(i, j, e)| {
                let text = match factor {
                    Some(f) => print(&f.divide(e)),
                    None => print(e),
                };
                (*i, *j, text)
            })
            .collect()
    }

    fn dense(&self, cells: Vec<(usize, usize, String)>) -> Vec<Vec<String>> {
        let mut rows = vec![vec!["0".to_string(); self.cols]; self.rows];
        for (i, j, c) in cells {
            rows[i][j] = c;
        }
        rows
    }

    fn label(&self, names: &Names, i: usize, j: usize, latex: bool) -> String {
        let name = |k: usize| {
            let n = names
                .coordinates
                .get(k)
                .cloned()
                .unwrap_or_else(|| k.to_string());
            if latex { latex_symbol(&n) } else { n }
        };
        if self.cols == 1 {
            name(i)
        } else {
            format!("({}, {})", name(i), name(j))
        }
    }

    fn text(&self, names: &Names) -> String {
        let factor = self.factor();
        let cells = self.cells(factor.as_ref(), |e| names.display(e));
        let mut out = String::new();
        if let Some(f) = &factor {
            let _ = writeln!(out, "{} *", names.display(&f.to_expr()));
        }
        if self.rows <= DENSE_LIMIT {
            out.push_str(&align(&self.dense(cells)).join("\n"));
        } else if cells.is_empty() {
            out.push('0');
        } else {
            let lines: Vec<String> = cells
                .into_iter()
                .map(|(i, j, c)| format!("{}: {c}", self.label(names, i, j, false)))
                .collect();
            out.push_str(&lines.join("\n"));
        }
        out
    }

    fn latex(&self, names: &Names) -> String {
        let factor = self.factor();
        let cells = self.cells(factor.as_ref(), |e| names.latex(e));
        let mut out = String::new();
        if let Some(f) = &factor {
            let _ = write!(out, "{} ", names.latex(&f.to_expr()));
        }
        if self.rows <= DENSE_LIMIT {
            let rows = self.dense(cells);
            let body: Vec<String> = rows.iter().map(|r| r.join(" & ")).collect();
            if self.cols <= 10 {
                let _ = write!(
                    out,
                    "\\begin{{pmatrix}} {} \\end{{pmatrix}}",
                    body.join(" \\\\ ")
                );
            } else {
                let spec = "c".repeat(self.cols);
                let _ = write!(
                    out,
                    "\\left(\\begin{{array}}{{{spec}}} {} \\end{{array}}\\right)",
                    body.join(" \\\\ ")
                );
            }
        } else if cells.is_empty() {
            out.push('0');
        } else {
            let lines: Vec<String> = cells
                .into_iter()
                .map(|(i, j, c)| format!("{} & {c}", self.label(names, i, j, true)))
                .collect();
            let _ = write!(
                out,
                "\\begin{{array}}{{ll}} {} \\end{{array}}",
                lines.join(" \\\\ ")
            );
        }
        out
    }
}

/// A matrix as plain text in the layout of Eq. 2.18: an optional common factor on its own
/// line (`3*ei/l^3 *`), then one bracketed row per line, columns aligned. Matrices larger
/// than [`DENSE_LIMIT`] print as one `(row, col): entry` line per nonzero entry.
pub fn matrix_text(names: &Names, m: &SparseMatrix) -> String {
    Grid::matrix(m).text(names)
}

/// A matrix as LaTeX: the common factor, then a `pmatrix` (an `array` past ten columns; a
/// list of the nonzero entries past [`DENSE_LIMIT`]).
pub fn matrix_latex(names: &Names, m: &SparseMatrix) -> String {
    Grid::matrix(m).latex(names)
}

/// A column vector (the forcing) as plain text, one entry per line.
pub fn vector_text(names: &Names, v: &[Expr]) -> String {
    Grid::vector(v).text(names)
}

/// A column vector as LaTeX.
pub fn vector_latex(names: &Names, v: &[Expr]) -> String {
    Grid::vector(v).latex(names)
}

/// Plain text and LaTeX of one matrix or vector.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Printed {
    /// Plain text (rows on lines).
    pub text: String,
    /// LaTeX.
    pub latex: String,
    /// Every nonzero entry `(row, col, canonical text)` (see [`Names::text`]), row-major;
    /// `col` is 0 for a vector.
    pub entries: Vec<(usize, usize, String)>,
}

/// The printed equations of motion `M q̈ + (C_b + Ω G) q̇ + K q = R(t)` of a derivation.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct PrintedEquations {
    /// The mass matrix M.
    pub mass: Printed,
    /// The damping matrix C_b.
    pub damping: Printed,
    /// The gyroscopic matrix G.
    pub gyroscopic: Printed,
    /// The stiffness matrix K.
    pub stiffness: Printed,
    /// The forcing R(t).
    pub forcing: Printed,
    /// The coordinate vector, `q = [x1, y1, ...]`.
    pub coordinates: String,
}

impl PrintedEquations {
    /// Prints the matrices of a derivation.
    pub fn new(d: &Derivation) -> Self {
        let n = &d.names;
        let matrix = |m: &SparseMatrix| Printed {
            text: matrix_text(n, m),
            latex: matrix_latex(n, m),
            entries: m
                .entries
                .iter()
                .map(|(i, j, e)| (*i, *j, n.text(e)))
                .collect(),
        };
        PrintedEquations {
            mass: matrix(&d.mass),
            damping: matrix(&d.damping),
            gyroscopic: matrix(&d.gyroscopic),
            stiffness: matrix(&d.stiffness),
            forcing: Printed {
                text: vector_text(n, &d.forcing),
                latex: vector_latex(n, &d.forcing),
                entries: d
                    .forcing
                    .iter()
                    .enumerate()
                    .filter(|(_, e)| !e.is_zero())
                    .map(|(i, e)| (i, 0, n.text(e)))
                    .collect(),
            },
            coordinates: format!("q = [{}]", n.coordinates.join(", ")),
        }
    }

    /// All of it as one plain-text report: the equation, the coordinates, then each matrix
    /// under its name.
    pub fn to_text(&self, spin: &str) -> String {
        let spin = if spin.is_empty() { "Ω" } else { spin };
        let mut s = format!(
            "M q'' + (C_b + {spin} G) q' + K q = R(t),  {}\n",
            self.coordinates
        );
        for (name, p) in [
            ("M", &self.mass),
            ("C_b", &self.damping),
            ("G", &self.gyroscopic),
            ("K", &self.stiffness),
            ("R(t)", &self.forcing),
        ] {
            let _ = write!(s, "\n{name} =\n{}\n", p.text);
        }
        s
    }
}
