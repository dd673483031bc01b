//! Assembly of the global M, G and K of a station rotor from its element matrices and disks,
//! and the bearings' K and C on the (x, y) of their nodes.

use nalgebra::DMatrix;

use super::spec::DiskSpec;
use crate::Bearing;
use crate::shaft::ElementMatrices;

/// Coordinates per node: x, y, θx, θy.
pub const DOFS_PER_NODE: usize = 4;

/// The shaft and disk part of the global matrices (no bearings).
#[derive(Debug, Clone, PartialEq)]
pub struct Assembled {
    /// M.
    pub mass: DMatrix<f64>,
    /// G (C = C_b + Ω G).
    pub gyroscopic: DMatrix<f64>,
    /// K of the shaft.
    pub stiffness: DMatrix<f64>,
}

/// Adds each element `(n, matrices)` on nodes n and n + 1 (layers on the same n add) and each
/// disk on its node: diag(m, m, it, it) in M, `G[θx, θy] = +ip`, `G[θy, θx] = −ip`.
pub fn assemble(nodes: usize, elements: &[(usize, ElementMatrices)], disks: &[DiskSpec]) -> Assembled {
    let n = DOFS_PER_NODE * nodes;
    let mut mass = DMatrix::zeros(n, n);
    let mut gyroscopic = DMatrix::zeros(n, n);
    let mut stiffness = DMatrix::zeros(n, n);
    for (node, e) in elements {
        let base = DOFS_PER_NODE * node;
        let add = |global: &mut DMatrix<f64>, local: &nalgebra::SMatrix<f64, 8, 8>| {
            let mut block = global.view_mut((base, base), (8, 8));
            block += local;
        };
        add(&mut mass, &e.mass);
        add(&mut gyroscopic, &e.gyroscopic);
        add(&mut stiffness, &e.stiffness);
    }
    for d in disks {
        let b = DOFS_PER_NODE * d.n;
        mass[(b, b)] += d.m;
        mass[(b + 1, b + 1)] += d.m;
        mass[(b + 2, b + 2)] += d.it;
        mass[(b + 3, b + 3)] += d.it;
        gyroscopic[(b + 2, b + 3)] += d.ip;
        gyroscopic[(b + 3, b + 2)] -= d.ip;
    }
    Assembled {
        mass,
        gyroscopic,
        stiffness,
    }
}

/// Adds a bearing's 2×2 stiffness and damping on (x, y) of `node`.
pub fn add_bearing(stiffness: &mut DMatrix<f64>, damping: &mut DMatrix<f64>, node: usize, b: &Bearing) {
    let (x, y) = (DOFS_PER_NODE * node, DOFS_PER_NODE * node + 1);
    stiffness[(x, x)] += b.kxx;
    stiffness[(x, y)] += b.kxy;
    stiffness[(y, x)] += b.kyx;
    stiffness[(y, y)] += b.kyy;
    damping[(x, x)] += b.cxx;
    damping[(x, y)] += b.cxy;
    damping[(y, x)] += b.cyx;
    damping[(y, y)] += b.cyy;
}
