//! The parameter derivatives of a station rotor's matrices, for
//! [`sensitivity`](crate::analysis::sensitivity): every bearing coefficient at the speed
//! (`{bearing}.kxx` … `{bearing}.cyy`, the bearing's name or `bearings[i]`) and every disk's
//! `m`, `it` and `ip` (`{disk}.m`, the disk's name or `disks[i]`). Each enters one entry of
//! K, C_b, M or G at its node with coefficient ±1, so the derivatives are exact. The shaft
//! elements' od, id and length are not among them (yet).

use super::{DOFS_PER_NODE, Rotor};
use crate::error::ModelError;
use crate::{Bearing, DerivativeEntry, MatrixDerivatives, MatrixKind};

/// Where each bearing coefficient goes, in [`Bearing::FIELDS`] order: (matrix, row, col) at
/// the node's (x, y).
const BEARING_SLOTS: [(MatrixKind, usize, usize); 8] = [
    (MatrixKind::Stiffness, 0, 0),
    (MatrixKind::Stiffness, 0, 1),
    (MatrixKind::Stiffness, 1, 0),
    (MatrixKind::Stiffness, 1, 1),
    (MatrixKind::Damping, 0, 0),
    (MatrixKind::Damping, 0, 1),
    (MatrixKind::Damping, 1, 0),
    (MatrixKind::Damping, 1, 1),
];

impl Rotor {
    /// The derivatives of M, C_b, G and K at `spin` (rad/s) with respect to the bearing
    /// coefficients (at that speed) and the disks' m, it, ip.
    pub fn matrix_derivatives(&self, spin: f64) -> Result<MatrixDerivatives, ModelError> {
        let mut d = MatrixDerivatives::default();
        let push = |d: &mut MatrixDerivatives,
                    key: String,
                    value: f64,
                    at: &[(MatrixKind, usize, usize, f64)]| {
            let param = d.keys.len();
            d.keys.push(key);
            d.values.push(value);
            for &(matrix, row, col, v) in at {
                d.entries.push(DerivativeEntry {
                    param,
                    matrix,
                    row,
                    col,
                    value: v,
                });
            }
        };
        for b in &self.bearings {
            let c = b.at(spin)?.to_array();
            let base = DOFS_PER_NODE * b.n;
            for (k, field) in Bearing::FIELDS.iter().enumerate() {
                let (m, i, j) = BEARING_SLOTS[k];
                push(
                    &mut d,
                    format!("{}.{field}", b.name),
                    c[k],
                    &[(m, base + i, base + j, 1.0)],
                );
            }
        }
        for (i, disk) in self.spec.disks.iter().enumerate() {
            let name = disk.name.clone().unwrap_or_else(|| format!("disks[{i}]"));
            let base = DOFS_PER_NODE * disk.n;
            let (mass, gyro) = (MatrixKind::Mass, MatrixKind::Gyroscopic);
            push(
                &mut d,
                format!("{name}.m"),
                disk.m,
                &[(mass, base, base, 1.0), (mass, base + 1, base + 1, 1.0)],
            );
            push(
                &mut d,
                format!("{name}.it"),
                disk.it,
                &[
                    (mass, base + 2, base + 2, 1.0),
                    (mass, base + 3, base + 3, 1.0),
                ],
            );
            push(
                &mut d,
                format!("{name}.ip"),
                disk.ip,
                &[
                    (gyro, base + 2, base + 3, 1.0),
                    (gyro, base + 3, base + 2, -1.0),
                ],
            );
        }
        Ok(d)
    }
}
