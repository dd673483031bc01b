//! The parameter derivatives of a model file's matrices, evaluated from the run-time
//! engine's symbolic derivatives (see `rotorgen_lagrange::sensitivity`).

use rotorgen_lagrange::sensitivity::{self, SystemMatrix};

use super::DerivedModel;
use crate::{DerivativeEntry, MatrixDerivatives, MatrixKind};

fn kind(m: SystemMatrix) -> MatrixKind {
    match m {
        SystemMatrix::Mass => MatrixKind::Mass,
        SystemMatrix::Damping => MatrixKind::Damping,
        SystemMatrix::Gyroscopic => MatrixKind::Gyroscopic,
        SystemMatrix::Stiffness => MatrixKind::Stiffness,
    }
}

/// The symbolic derivatives `symbolic` of `model` at its current parameters.
pub(super) fn evaluate(
    model: &DerivedModel,
    symbolic: &[sensitivity::DerivativeEntry],
) -> MatrixDerivatives {
    MatrixDerivatives {
        keys: model.params().iter().map(|p| p.key.clone()).collect(),
        values: model.values().to_vec(),
        entries: symbolic
            .iter()
            .map(|e| DerivativeEntry {
                param: e.param as usize,
                matrix: kind(e.matrix),
                row: e.row,
                col: e.col,
                value: model.eval(&e.expr),
            })
            .collect(),
    }
}
