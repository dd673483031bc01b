//! Printing expressions as plain text (and, for matrices, LaTeX).
//!
//! Atoms print through [`Names`], the model's symbol table: coordinates by name, velocities
//! as `dot(x)`, accelerations as `ddot(x)`, parameters by key, the spin speed and time by
//! their declared names.

use std::fmt::Write;

use crate::expr::{Atom, Expr, Monomial};
use crate::rational::Rational;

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
        if e.is_zero() {
            return "0".to_string();
        }
        let mut s = String::new();
        for (i, (m, c)) in e.terms().iter().enumerate() {
            let neg = c.is_negative();
            match (i, neg) {
                (0, true) => s.push('-'),
                (0, false) => {}
                (_, true) => s.push_str(" - "),
                (_, false) => s.push_str(" + "),
            }
            s.push_str(&self.monomial_text(m, &c.abs()));
        }
        s
    }
}
