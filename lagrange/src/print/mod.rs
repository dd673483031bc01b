//! Printing expressions and matrices as plain text and LaTeX.
//!
//! Atoms print through [`Names`], the model's symbol table: coordinates by name, velocities
//! as `dot(x)`, accelerations as `ddot(x)`, parameters by key, the spin speed and time by
//! their declared names.
//!
//! There are three expression printers:
//! - [`Names::text`]: the flat canonical form, one factor after the other with signed
//!   exponents (`3*ei*l^-3`), used in error messages and tests;
//! - [`Names::display`]: the form a person writes, negative powers as a denominator
//!   (`3*ei/l^3`, `bearing1.kxx*l^3/(3*ei)`);
//! - [`Names::latex`]: LaTeX (`\frac{3 \mathit{ei}}{l^{3}}`), with Greek names, subscripts
//!   (`theta_x` → `\theta_{x}`, `m1` → `m_{1}`) and bearing keys as
//!   `bearing1.kxx` → `k_{xx}^{(1)}`.
//!
//! Matrices ([`matrix_text`], [`matrix_latex`]) print in the layout of the book's Eq. 2.18:
//! rows on lines, columns aligned, and a common factor pulled out in front when that makes
//! the matrix simpler (see [`common_factor`]); entries the factor does not divide are written
//! as quotients (`1 + bearing1.kxx*l^3/(3*ei)`).
//!
//! ```
//! use rotorgen_lagrange::print::{latex_symbol, Names};
//! use rotorgen_lagrange::{Atom, Expr, Monomial, Rational};
//! let names = Names { params: vec!["ei".into(), "l".into()], ..Names::default() };
//! let m = Monomial::from_factors(vec![(Atom::Param(0), 1), (Atom::Param(1), -3)]);
//! let e = Expr::term(m, Rational::int(3));
//! assert_eq!(names.text(&e), "3*ei*l^-3");
//! assert_eq!(names.display(&e), "3*ei/l^3");
//! assert_eq!(names.latex(&e), r"\frac{3 \mathit{ei}}{l^{3}}");
//! assert_eq!(latex_symbol("bearing1.kxx"), "k_{xx}^{(1)}");
//! ```

use std::fmt::Write;

use crate::expr::{Atom, Expr, Monomial};
use crate::rational::Rational;

mod factor;
mod matrix;
mod symbol;

pub use factor::{Factor, common_factor};
pub use matrix::{Printed, PrintedEquations, matrix_latex, matrix_text, vector_latex, vector_text};
use symbol::Symbol;
pub use symbol::latex_symbol;

/// Matrices up to this size print densely (every entry, in rows); larger ones as a list of
/// their nonzero entries.
pub const DENSE_LIMIT: usize = 16;

/// The names atoms print as.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Names {
    /// Coordinate names, by index.
    pub coordinates: Vec<String>,
    /// Parameter keys, by index.
    pub params: Vec<String>,
    /// The spin-speed symbol.
    pub spin: String,
    /// The time symbol.
    pub time: String,
    /// Integration variables, by index.
    pub variables: Vec<String>,
}

impl Names {
    /// The plain-text name of an atom.
    pub fn atom_text(&self, a: &Atom) -> String {
        let get = |v: &Vec<String>, i: u32| {
            v.get(i as usize)
                .cloned()
                .unwrap_or_else(|| format!("?{i}"))
        };
        match a {
            Atom::Param(i) => get(&self.params, *i),
            Atom::Spin => self.spin.clone(),
            Atom::Time => self.time.clone(),
            Atom::Var(i) => get(&self.variables, *i),
            Atom::Coord(i) => get(&self.coordinates, *i),
            Atom::Vel(i) => format!("dot({})", get(&self.coordinates, *i)),
            Atom::Acc(i) => format!("ddot({})", get(&self.coordinates, *i)),
            Atom::Sin(u) => format!("sin({})", self.text(u)),
            Atom::Cos(u) => format!("cos({})", self.text(u)),
            Atom::Recip(u) => format!("1/({})", self.text(u)),
        }
    }

    /// Plain text of a monomial times a positive coefficient, e.g. `3/2*ei*l^-3*x1^2`.
    pub fn monomial_text(&self, m: &Monomial, coef: &Rational) -> String {
        let mut s = String::new();
        if !coef.is_one() || m.is_one() {
            s.push_str(&coef.to_string());
        }
        for (a, e) in m.factors() {
            if !s.is_empty() {
                s.push('*');
            }
            s.push_str(&self.atom_text(a));
            if *e != 1 {
                let _ = write!(s, "^{e}");
            }
        }
        s
    }

    /// Plain text of an expression: `m1 + 3*ei*l^-3 - kxx`.
    pub fn text(&self, e: &Expr) -> String {
        signed_sum(e, |m, c| self.monomial_text(m, c), " + ", " - ")
    }

    /// A monomial times a positive coefficient as a person writes it: negative powers and
    /// the coefficient's denominator below a `/` (`3*ei*x1^2/(2*l^3)`).
    pub fn display_monomial(&self, m: &Monomial, coef: &Rational) -> String {
        let (num, den) =
            split_fraction(m, coef, |a| self.display_atom(a), |b, e| format!("{b}^{e}"));
        let num = if num.is_empty() {
            "1".to_string()
        } else {
            num.join("*")
        };
        match den.len() {
            0 => num,
            1 => format!("{num}/{}", den[0]),
            _ => format!("{num}/({})", den.join("*")),
        }
    }

    /// An expression as a person writes it: `3*ei/l^3 + bearing1.kxx`.
    pub fn display(&self, e: &Expr) -> String {
        signed_sum(e, |m, c| self.display_monomial(m, c), " + ", " - ")
    }

    fn display_atom(&self, a: &Atom) -> String {
        match a {
            Atom::Sin(u) => format!("sin({})", self.display(u)),
            Atom::Cos(u) => format!("cos({})", self.display(u)),
            // Printed below the fraction bar (see `split_fraction_with`).
            Atom::Recip(u) => format!("({})", self.display(u)),
            _ => self.atom_text(a),
        }
    }

    /// The LaTeX of an atom: `x_{1}`, `\dot{\theta}_{x}`, `k_{xx}^{(1)}`, `\sin\left(\omega t\right)`.
    pub fn atom_latex(&self, a: &Atom) -> String {
        let name = |v: &Vec<String>, i: u32| {
            v.get(i as usize)
                .cloned()
                .unwrap_or_else(|| format!("q{i}"))
        };
        match a {
            Atom::Param(i) => latex_symbol(&name(&self.params, *i)),
            Atom::Spin => latex_symbol(&self.spin),
            Atom::Time => latex_symbol(&self.time),
            Atom::Var(i) => latex_symbol(&name(&self.variables, *i)),
            Atom::Coord(i) => latex_symbol(&name(&self.coordinates, *i)),
            Atom::Vel(i) => Symbol::parse(&name(&self.coordinates, *i)).render(Some("dot")),
            Atom::Acc(i) => Symbol::parse(&name(&self.coordinates, *i)).render(Some("ddot")),
            Atom::Sin(u) => format!("\\sin\\left({}\\right)", self.latex(u)),
            Atom::Cos(u) => format!("\\cos\\left({}\\right)", self.latex(u)),
            Atom::Recip(u) => format!("\\frac{{1}}{{{}}}", self.latex(u)),
        }
    }

    fn atom_power_latex(&self, a: &Atom, e: u32) -> String {
        if let Atom::Recip(u) = a {
            // Printed below the fraction bar (see `split_fraction_with`).
            let base = format!("\\left({}\\right)", self.latex(u));
            return if e == 1 {
                base
            } else {
                format!("{base}^{{{e}}}")
            };
        }
        if e == 1 {
            return self.atom_latex(a);
        }
        match a {
            Atom::Sin(u) => format!("\\sin^{{{e}}}\\left({}\\right)", self.latex(u)),
            Atom::Cos(u) => format!("\\cos^{{{e}}}\\left({}\\right)", self.latex(u)),
            _ => {
                let base = self.atom_latex(a);
                if base.contains('^') {
                    format!("\\left({base}\\right)^{{{e}}}")
                } else {
                    format!("{base}^{{{e}}}")
                }
            }
        }
    }

    /// The LaTeX of a monomial times a positive coefficient: `\frac{3 \mathit{ei}}{l^{3}}`.
    pub fn latex_monomial(&self, m: &Monomial, coef: &Rational) -> String {
        let (num, den) = split_fraction_with(m, coef, |a, e| self.atom_power_latex(a, e));
        let num = if num.is_empty() {
            "1".to_string()
        } else {
            num.join(" ")
        };
        if den.is_empty() {
            num
        } else {
            format!("\\frac{{{num}}}{{{}}}", den.join(" "))
        }
    }

    /// The LaTeX of an expression.
    pub fn latex(&self, e: &Expr) -> String {
        signed_sum(e, |m, c| self.latex_monomial(m, c), " + ", " - ")
    }
}

/// Joins the terms of `e` with their signs; zero prints as `0`.
fn signed_sum(
    e: &Expr,
    term: impl Fn(&Monomial, &Rational) -> String,
    plus: &str,
    minus: &str,
) -> String {
    if e.is_zero() {
        return "0".to_string();
    }
    let mut s = String::new();
    for (i, (m, c)) in e.terms().iter().enumerate() {
        match (i, c.is_negative()) {
            (0, true) => s.push('-'),
            (0, false) => {}
            (_, true) => s.push_str(minus),
            (_, false) => s.push_str(plus),
        }
        s.push_str(&term(m, &c.abs()));
    }
    s
}

/// The factors of `coef × m` above and below the fraction bar, each printed by `power`
/// (atom and positive exponent); the coefficient's numerator and denominator come first.
fn split_fraction_with(
    m: &Monomial,
    coef: &Rational,
    power: impl Fn(&Atom, u32) -> String,
) -> (Vec<String>, Vec<String>) {
    let (n, d) = coef.parts();
    let mut num = Vec::new();
    let mut den = Vec::new();
    if n != "1" {
        num.push(n);
    }
    if d != "1" {
        den.push(d);
    }
    // Lower powers of parameters first (`kxx*l^3`, as books write it), then the rest.
    let mut factors: Vec<&(Atom, i32)> = m.factors().iter().collect();
    factors.sort_by_key(|(a, e)| match a {
        Atom::Param(_) => (0, e.unsigned_abs()),
        _ => (1, 0),
    });
    for (a, e) in factors {
        let p = power(a, e.unsigned_abs());
        // `Recip(u)^e` is `u^-e`: its base goes below the bar.
        let above = (*e > 0) != matches!(a, Atom::Recip(_));
        if above { num.push(p) } else { den.push(p) }
    }
    (num, den)
}

fn split_fraction(
    m: &Monomial,
    coef: &Rational,
    atom: impl Fn(&Atom) -> String,
    pow: impl Fn(&str, u32) -> String,
) -> (Vec<String>, Vec<String>) {
    split_fraction_with(m, coef, |a, e| {
        let base = atom(a);
        if e == 1 { base } else { pow(&base, e) }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lagrange::SparseMatrix;

    fn names() -> Names {
        Names {
            coordinates: vec!["x1".into(), "theta_x".into()],
            params: vec!["ei".into(), "l".into(), "bearing1.kxx".into(), "m".into()],
            spin: "omega".into(),
            time: "t".into(),
            ..Names::default()
        }
    }
    fn p(i: u32) -> Expr {
        Expr::atom(Atom::Param(i))
    }
    fn mono(f: &[(Atom, i32)]) -> Monomial {
        Monomial::from_factors(f.to_vec())
    }
    /// c · ei · l^e
    fn beam(c: i64, e: i32) -> Expr {
        Expr::term(
            mono(&[(Atom::Param(0), 1), (Atom::Param(1), e)]),
            Rational::int(c),
        )
    }

    #[test]
    fn text_keeps_the_flat_canonical_form() {
        let n = names();
        assert_eq!(n.text(&beam(3, -3)), "3*ei*l^-3");
        assert_eq!(n.text(&Expr::zero()), "0");
        assert_eq!(n.text(&-&p(3)), "-m");
    }

    #[test]
    fn display_writes_negative_powers_below_the_bar() {
        let n = names();
        assert_eq!(n.display(&beam(3, -3)), "3*ei/l^3");
        assert_eq!(n.display(&beam(-6, -1)), "-6*ei/l");
        let half = Expr::term(
            mono(&[
                (Atom::Param(0), 1),
                (Atom::Param(1), -3),
                (Atom::Coord(0), 2),
            ]),
            Rational::new(3, 2),
        );
        assert_eq!(n.display(&half), "3*ei*x1^2/(2*l^3)");
        let inv = Expr::term(mono(&[(Atom::Param(3), -1)]), Rational::one());
        assert_eq!(n.display(&inv), "1/m");
        assert_eq!(n.display(&Expr::constant(Rational::new(-1, 3))), "-1/3");
        assert_eq!(
            n.display(&(&p(2) + &beam(3, -3))),
            "3*ei/l^3 + bearing1.kxx"
        );
        let vel = Expr::term(
            mono(&[(Atom::Vel(1), 2), (Atom::Param(3), 1)]),
            Rational::new(1, 2),
        );
        assert_eq!(n.display(&vel), "m*dot(theta_x)^2/2");
    }

    #[test]
    fn latex_of_names() {
        assert_eq!(latex_symbol("theta_x"), r"\theta_{x}");
        assert_eq!(latex_symbol("m1"), "m_{1}");
        assert_eq!(latex_symbol("x"), "x");
        assert_eq!(latex_symbol("ei"), r"\mathit{ei}");
        assert_eq!(latex_symbol("omega"), r"\omega");
        assert_eq!(latex_symbol("Omega"), r"\Omega");
        assert_eq!(latex_symbol("bearing1.kxx"), "k_{xx}^{(1)}");
        assert_eq!(latex_symbol("bearing2.cyx"), "c_{yx}^{(2)}");
        assert_eq!(latex_symbol("disk.m"), r"m^{(\mathrm{disk})}");
        assert_eq!(latex_symbol("phi_d"), r"\phi_{d}");
    }

    #[test]
    fn latex_of_expressions() {
        let n = names();
        assert_eq!(n.latex(&beam(3, -3)), r"\frac{3 \mathit{ei}}{l^{3}}");
        assert_eq!(
            n.latex(&(&beam(3, -2) - &p(2))),
            r"\frac{3 \mathit{ei}}{l^{2}} - k_{xx}^{(1)}"
        );
        let vel = Expr::term(
            mono(&[(Atom::Vel(1), 2), (Atom::Param(3), 1)]),
            Rational::new(1, 2),
        );
        assert_eq!(n.latex(&vel), r"\frac{m \dot{\theta}_{x}^{2}}{2}");
        let wt = &Expr::atom(Atom::Spin) * &Expr::atom(Atom::Time);
        let s2 = Expr::sin(&wt).pow_u(2);
        assert_eq!(n.latex(&s2), r"\sin^{2}\left(\omega t\right)");
        let k2 = p(2).pow_u(2);
        assert_eq!(n.latex(&k2), r"\left(k_{xx}^{(1)}\right)^{2}");
        assert_eq!(
            n.latex(&Expr::constant(Rational::new(1, 3))),
            r"\frac{1}{3}"
        );
    }

    /// The 8-DOF rotor's K: (3EI/L³) times Eq. 2.18's matrix, with bearings on (x1, y1)
    /// and (x3, y3).
    fn eight_dof_k() -> (Names, SparseMatrix) {
        let coords = ["x1", "y1", "x2", "y2", "theta_x", "theta_y", "x3", "y3"];
        let mut params: Vec<String> = vec!["ei".into(), "l".into()];
        for b in ["bearing1", "bearing2"] {
            for f in ["kxx", "kxy", "kyx", "kyy"] {
                params.push(format!("{b}.{f}"));
            }
        }
        let names = Names {
            coordinates: coords.iter().map(|s| s.to_string()).collect(),
            params,
            spin: "omega".into(),
            time: "t".into(),
            ..Names::default()
        };
        // (row, col, coefficient, power of l) of the beam part, divided by 3EI/L³ · L^power
        #[rustfmt::skip]
        let beam_entries: [(usize, usize, i64, i32); 24] = [
            (0, 0, 1, 0), (0, 2, -1, 0), (0, 5, 1, 1),
            (1, 1, 1, 0), (1, 3, -1, 0), (1, 4, -1, 1),
            (2, 0, -1, 0), (2, 2, 2, 0), (2, 6, -1, 0),
            (3, 1, -1, 0), (3, 3, 2, 0), (3, 7, -1, 0),
            (4, 1, -1, 1), (4, 4, 2, 2), (4, 7, 1, 1),
            (5, 0, 1, 1), (5, 5, 2, 2), (5, 6, -1, 1),
            (6, 2, -1, 0), (6, 5, -1, 1), (6, 6, 1, 0),
            (7, 3, -1, 0), (7, 4, 1, 1), (7, 7, 1, 0),
        ];
        let mut entries: Vec<(usize, usize, Expr)> = beam_entries
            .iter()
            .map(|&(i, j, c, e)| (i, j, beam(3 * c, e - 3)))
            .collect();
        for (b, (x, y)) in [(0u32, (0usize, 1usize)), (1, (6, 7))] {
            let k = |f: u32| p(2 + 4 * b + f);
            entries.push((x, x, k(0)));
            entries.push((x, y, k(1)));
            entries.push((y, x, k(2)));
            entries.push((y, y, k(3)));
        }
        (names, SparseMatrix::from_entries(8, entries))
    }

    #[test]
    fn eq_2_18_factor_is_pulled_out() {
        let (names, k) = eight_dof_k();
        let f = common_factor(k.entries.iter().map(|(_, _, e)| e)).unwrap();
        assert_eq!(names.display(&f.to_expr()), "3*ei/l^3");
        let text = matrix_text(&names, &k);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "3*ei/l^3 *");
        assert_eq!(lines.len(), 9);
        assert!(
            lines[1].starts_with("[  1 + bearing1.kxx*l^3/(3*ei)   bearing1.kxy*l^3/(3*ei)"),
            "{text}"
        );
        assert!(lines[5].contains("2*l^2"), "{text}");
        // columns line up: every row has the same length
        assert!(
            lines[1..]
                .iter()
                .all(|l| l.chars().count() == lines[1].chars().count()),
            "{text}"
        );
        let latex = matrix_latex(&names, &k);
        assert!(latex.starts_with(r"\frac{3 \mathit{ei}}{l^{3}} \begin{pmatrix} 1 + \frac{k_{xx}^{(1)} l^{3}}{3 \mathit{ei}} & "), "{latex}");
        assert!(latex.ends_with(r"\end{pmatrix}"));
        assert_eq!(latex.matches(r" \\ ").count(), 7);
    }

    #[test]
    fn no_factor_for_a_diagonal_of_different_masses() {
        let names = names();
        let m = SparseMatrix::from_entries(2, vec![(0, 0, p(3)), (1, 1, p(0))]);
        assert_eq!(matrix_text(&names, &m), "[ m  0  ]\n[ 0  ei ]");
        assert_eq!(
            matrix_latex(&names, &m),
            r"\begin{pmatrix} m & 0 \\ 0 & \mathit{ei} \end{pmatrix}"
        );
        // two equal entries are not worth a factor either
        let g = SparseMatrix::from_entries(2, vec![(0, 1, p(3)), (1, 0, -&p(3))]);
        assert_eq!(matrix_text(&names, &g), "[  0  m ]\n[ -m  0 ]");
    }

    #[test]
    fn zero_matrix_and_vector() {
        let names = names();
        assert_eq!(
            matrix_text(&names, &SparseMatrix::zeros(2)),
            "[ 0  0 ]\n[ 0  0 ]"
        );
        assert_eq!(vector_text(&names, &[Expr::zero(), p(3)]), "[ 0 ]\n[ m ]");
        assert_eq!(
            vector_latex(&names, &[Expr::zero(), p(3)]),
            r"\begin{pmatrix} 0 \\ m \end{pmatrix}"
        );
    }

    #[test]
    fn large_matrices_list_their_entries() {
        let n = DENSE_LIMIT + 1;
        let names = Names {
            coordinates: (0..n).map(|i| format!("q{i}")).collect(),
            params: vec!["m".into()],
            ..Names::default()
        };
        let m = SparseMatrix::from_entries(n, (0..n).map(|i| (i, i, p(0))).collect());
        let text = matrix_text(&names, &m);
        assert_eq!(text.lines().count(), n + 1, "{text}");
        assert_eq!(text.lines().next(), Some("m *"));
        assert_eq!(text.lines().nth(1), Some("(q0, q0): 1"));
        let latex = matrix_latex(&names, &m);
        assert!(
            latex.starts_with(r"m \begin{array}{ll} (q_{0}, q_{0}) & 1 \\ "),
            "{latex}"
        );
    }

    #[test]
    fn factor_division_is_exact() {
        let (_, k) = eight_dof_k();
        let f = common_factor(k.entries.iter().map(|(_, _, e)| e)).unwrap();
        for (_, _, e) in &k.entries {
            assert_eq!(&f.divide(e) * &f.to_expr(), *e);
        }
    }
}
