//! The derivation: Lagrange operator, direct (Newton–Euler) form, and extraction of
//! M, C_b, G, K and the forcing from the linearized equations.

use crate::error::Error;
use crate::expr::Expr;
use crate::print::Names;
use crate::spec::ModelSpec;

/// A sparse square matrix of canonical expressions, entries sorted by (row, column).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct SparseMatrix {
    /// The dimension.
    pub n: usize,
    /// Nonzero entries `(row, col, value)`, sorted, no zeros.
    pub entries: Vec<(usize, usize, Expr)>,
}

impl SparseMatrix {
    /// An empty `n × n` matrix.
    pub fn zeros(n: usize) -> Self {
        SparseMatrix { n, entries: Vec::new() }
    }

    /// Builds a matrix from entries in any order, summing duplicates and dropping zeros.
    pub fn from_entries(n: usize, mut entries: Vec<(usize, usize, Expr)>) -> Self {
        entries.sort_by(|a, b| (a.0, a.1).cmp(&(b.0, b.1)));
        let mut out: Vec<(usize, usize, Expr)> = Vec::with_capacity(entries.len());
        for (i, j, e) in entries {
            match out.last_mut() {
                Some(last) if last.0 == i && last.1 == j => last.2.add_assign(&e),
                _ => out.push((i, j, e)),
            }
        }
        out.retain(|(_, _, e)| !e.is_zero());
        SparseMatrix { n, entries: out }
    }

    /// The entry at `(i, j)` (zero when absent).
    pub fn get(&self, i: usize, j: usize) -> Expr {
        self.entries
            .binary_search_by(|(r, c, _)| (*r, *c).cmp(&(i, j)))
            .map(|k| self.entries[k].2.clone())
            .unwrap_or_default()
    }

    /// True when every entry is zero.
    pub fn is_zero(&self) -> bool {
        self.entries.is_empty()
    }
}

/// Whether a parameter must be positive (a mass or inertia) or nonzero (a divisor).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ParamConstraint {
    /// Appears in M: must be `> 0`.
    pub positive: bool,
    /// Appears with a negative power: must be nonzero.
    pub nonzero: bool,
}

/// The derived linear equations `M q̈ + (C_b + Ω G) q̇ + K q = R(t)` of a model.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Derivation {
    /// The model's name.
    pub name: String,
    /// The symbol table: coordinate names, parameter keys, spin and time names.
    pub names: Names,
    /// Whether the model declares a spin speed.
    pub has_spin: bool,
    /// The mass matrix M.
    pub mass: SparseMatrix,
    /// C_b: the part of C independent of Ω.
    pub damping: SparseMatrix,
    /// G: C = C_b + Ω G.
    pub gyroscopic: SparseMatrix,
    /// The stiffness matrix K.
    pub stiffness: SparseMatrix,
    /// The forcing R(t), one entry per coordinate.
    pub forcing: Vec<Expr>,
    /// One constraint per parameter.
    pub constraints: Vec<ParamConstraint>,
}

/// Derives the linear equations of motion of a model declaration.
///
/// Every error found is returned (not only the first), each with the location of the
/// declaration at fault.
pub fn derive_model(spec: &ModelSpec) -> Result<Derivation, Vec<Error>> {
    let _ = spec;
    Err(vec![Error::new(crate::error::ErrorKind::NoKinetic)])
}
