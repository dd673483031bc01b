//! Exact derivatives of the system matrices with respect to the parameters:
//! `∂M/∂p`, `∂C_b/∂p`, `∂G/∂p`, `∂K/∂p` for every parameter `p`, as a sparse list.
//!
//! Each entry of M, C_b, G and K is a polynomial in the parameters and in reciprocals of
//! parameter sums; [`diff`](crate::calculus::diff) differentiates it exactly (the quotient
//! rule through `1/u`). Only the parameters an entry contains are tried, and only nonzero
//! derivatives are kept, so a large model with local parameters (a chain) has about as many
//! derivative entries as matrix entries.
//!
//! ```
//! use rotorgen_lagrange::{derive_model, parse::parse_expr, sensitivity, Decl, Loc, ModelSpec};
//! let spec = ModelSpec {
//!     name: "Oscillator".into(),
//!     coordinates: vec![Decl::new("x", Loc(0))],
//!     params: vec![Decl::new("m", Loc(0)), Decl::new("k", Loc(0))],
//!     kinetic: vec![parse_expr("0.5 * m * dot(x).powi(2)").unwrap()],
//!     potential: vec![parse_expr("k * x * x / 2").unwrap()],
//!     ..ModelSpec::default()
//! };
//! let d = derive_model(&spec).unwrap();
//! let entries = sensitivity::param_derivatives(&d);
//! // ∂M/∂m = 1 at (0, 0), ∂K/∂k = 1 at (0, 0).
//! assert_eq!(entries.len(), 2);
//! assert_eq!((entries[0].param, entries[0].matrix), (0, sensitivity::SystemMatrix::Mass));
//! assert_eq!((entries[1].param, entries[1].matrix), (1, sensitivity::SystemMatrix::Stiffness));
//! ```

use std::collections::BTreeSet;

use crate::calculus::diff;
use crate::expr::{Atom, Expr};
use crate::lagrange::{Derivation, SparseMatrix};

/// One of the four system matrices, in the order M, C_b, G, K (the order of the derivative
/// list, and the index [`SystemMatrix::index`] that generated code stores).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum SystemMatrix {
    /// The mass matrix M.
    Mass,
    /// The damping matrix C_b.
    Damping,
    /// The gyroscopic matrix G.
    Gyroscopic,
    /// The stiffness matrix K.
    Stiffness,
}

impl SystemMatrix {
    /// All four, in order.
    pub const ALL: [SystemMatrix; 4] = [
        SystemMatrix::Mass,
        SystemMatrix::Damping,
        SystemMatrix::Gyroscopic,
        SystemMatrix::Stiffness,
    ];

    /// 0 for M, 1 for C_b, 2 for G, 3 for K.
    pub fn index(self) -> u8 {
        self as u8
    }

    /// The inverse of [`index`](SystemMatrix::index).
    pub fn from_index(i: u8) -> Option<SystemMatrix> {
        SystemMatrix::ALL.get(usize::from(i)).copied()
    }

    /// The label as printed: `M`, `C_b`, `G`, `K`.
    pub fn label(self) -> &'static str {
        match self {
            SystemMatrix::Mass => "M",
            SystemMatrix::Damping => "C_b",
            SystemMatrix::Gyroscopic => "G",
            SystemMatrix::Stiffness => "K",
        }
    }
}

/// One nonzero entry of a derivative matrix: `∂X[row, col]/∂p = expr`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DerivativeEntry {
    /// The parameter's index (into `Names::params`).
    pub param: u32,
    /// Which matrix X is.
    pub matrix: SystemMatrix,
    /// Row.
    pub row: usize,
    /// Column.
    pub col: usize,
    /// The derivative, exact.
    pub expr: Expr,
}

/// The derivation's matrices, by [`SystemMatrix`].
pub fn matrix_of(d: &Derivation, which: SystemMatrix) -> &SparseMatrix {
    match which {
        SystemMatrix::Mass => &d.mass,
        SystemMatrix::Damping => &d.damping,
        SystemMatrix::Gyroscopic => &d.gyroscopic,
        SystemMatrix::Stiffness => &d.stiffness,
    }
}

/// The parameters an expression contains, also inside reciprocals and functions.
fn params_in(e: &Expr, out: &mut BTreeSet<u32>) {
    for (m, _) in e.terms() {
        for (a, _) in m.factors() {
            match a {
                Atom::Param(p) => {
                    out.insert(*p);
                }
                Atom::Sin(u) | Atom::Cos(u) | Atom::Recip(u) => params_in(u, out),
                _ => {}
            }
        }
    }
}

/// Every nonzero `∂X[i, j]/∂p` of the four matrices, sorted by (parameter, matrix, row,
/// column). Deterministic.
pub fn param_derivatives(d: &Derivation) -> Vec<DerivativeEntry> {
    let mut out = Vec::new();
    for which in SystemMatrix::ALL {
        for (row, col, e) in &matrix_of(d, which).entries {
            let mut ps = BTreeSet::new();
            params_in(e, &mut ps);
            for p in ps {
                let expr = diff(e, &Atom::Param(p));
                if !expr.is_zero() {
                    out.push(DerivativeEntry {
                        param: p,
                        matrix: which,
                        row: *row,
                        col: *col,
                        expr,
                    });
                }
            }
        }
    }
    out.sort_by_key(|e| (e.param, e.matrix, e.row, e.col));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(i: u32) -> Expr {
        Expr::atom(Atom::Param(i))
    }

    #[test]
    fn quotient_rule_through_a_reciprocal_of_a_sum() {
        // K[0,0] = p0 / (p0 + p1): ∂/∂p1 = −p0/(p0+p1)².
        let u = &p(0) + &p(1);
        let r = Expr::atom(Atom::Recip(std::sync::Arc::new(u.clone())));
        let mut d = Derivation {
            name: "T".into(),
            names: crate::print::Names::default(),
            has_spin: false,
            mass: SparseMatrix::zeros(1),
            damping: SparseMatrix::zeros(1),
            gyroscopic: SparseMatrix::zeros(1),
            stiffness: SparseMatrix::from_entries(1, vec![(0, 0, &p(0) * &r)]),
            forcing: vec![Expr::zero()],
            constraints: Vec::new(),
            angles: Vec::new(),
            bearings: Vec::new(),
        };
        d.names.params = vec!["a".into(), "b".into()];
        let got = param_derivatives(&d);
        assert_eq!(got.len(), 2);
        assert_eq!(got[1].param, 1);
        let vals = |e: &Expr| {
            e.eval(&|a| match a {
                Atom::Param(0) => 2.0,
                Atom::Param(1) => 3.0,
                _ => 0.0,
            })
        };
        // a/(a+b) at (2, 3): ∂/∂a = b/(a+b)² = 0.12, ∂/∂b = −a/(a+b)² = −0.08.
        assert!((vals(&got[0].expr) - 0.12).abs() < 1e-15);
        assert!((vals(&got[1].expr) + 0.08).abs() < 1e-15);
    }
}
