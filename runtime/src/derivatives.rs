//! The exact derivatives of a model's matrices with respect to its parameters: the sparse
//! list of every nonzero `∂X[i, j]/∂p`, X one of M, C_b, G and K.
//!
//! `#[derive(Model)]` generates them (the engine differentiates the symbolic matrices at
//! compile time; see [`ModelInfo::matrix_derivatives`](crate::ModelInfo::matrix_derivatives)),
//! model files get them from the run-time derivation, and the analyses ask any model through
//! [`DynMatrices::matrix_derivatives_at`](crate::DynMatrices::matrix_derivatives_at).

use crate::model::ModelInfo;

/// One of the four system matrices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum MatrixKind {
    /// The mass matrix M.
    Mass,
    /// The damping matrix C_b.
    Damping,
    /// The gyroscopic matrix G (C = C_b + Ω G).
    Gyroscopic,
    /// The stiffness matrix K.
    Stiffness,
}

impl MatrixKind {
    /// The matrix of index 0 (M), 1 (C_b), 2 (G) or 3 (K), as generated code stores it.
    pub fn from_index(i: u8) -> Option<MatrixKind> {
        match i {
            0 => Some(MatrixKind::Mass),
            1 => Some(MatrixKind::Damping),
            2 => Some(MatrixKind::Gyroscopic),
            3 => Some(MatrixKind::Stiffness),
            _ => None,
        }
    }
}

/// One nonzero entry of a derivative matrix: `∂X[row, col]/∂p = value`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DerivativeEntry {
    /// The parameter's index (into [`MatrixDerivatives::keys`]).
    pub param: usize,
    /// Which matrix X is.
    pub matrix: MatrixKind,
    /// Row.
    pub row: usize,
    /// Column.
    pub col: usize,
    /// The derivative at the current parameters (per SI unit of the parameter).
    pub value: f64,
}

/// Every nonzero derivative of M, C_b, G and K with respect to every parameter, at the
/// current parameters.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MatrixDerivatives {
    /// The parameters' keys (`m1`, `bearing1.kxx`), in the model's order.
    pub keys: Vec<String>,
    /// The parameters' current values, by index.
    pub values: Vec<f64>,
    /// The nonzero entries, sorted by (parameter, matrix, row, column).
    pub entries: Vec<DerivativeEntry>,
}

impl MatrixDerivatives {
    /// The entries of parameter `param` (a contiguous run of the sorted list).
    pub fn of_param(&self, param: usize) -> &[DerivativeEntry] {
        let lo = self.entries.partition_point(|e| e.param < param);
        let hi = self.entries.partition_point(|e| e.param <= param);
        &self.entries[lo..hi]
    }

    /// The dense `n × n` derivative of matrix `which` with respect to `param`.
    pub fn dense(&self, param: usize, which: MatrixKind, n: usize) -> nalgebra::DMatrix<f64> {
        let mut out = nalgebra::DMatrix::zeros(n, n);
        for e in self.of_param(param).iter().filter(|e| e.matrix == which) {
            if e.row < n && e.col < n {
                out[(e.row, e.col)] = e.value;
            }
        }
        out
    }
}

/// Builds the derivatives of a macro model from its generated table of
/// `(parameter, matrix index, row, column)` and the values its fill method wrote.
#[doc(hidden)]
pub fn from_slots<T: ModelInfo + ?Sized>(
    model: &T,
    slots: &[(u32, u8, usize, usize)],
    values: Vec<f64>,
) -> MatrixDerivatives {
    let params = model.params();
    let entries = slots
        .iter()
        .zip(values)
        .filter_map(|(&(p, m, row, col), value)| {
            Some(DerivativeEntry {
                param: p as usize,
                matrix: MatrixKind::from_index(m)?,
                row,
                col,
                value,
            })
        })
        .collect();
    MatrixDerivatives {
        keys: params.iter().map(|p| p.key.to_string()).collect(),
        values: params
            .iter()
            .map(|p| model.param(p.key).unwrap_or(f64::NAN))
            .collect(),
        entries,
    }
}
