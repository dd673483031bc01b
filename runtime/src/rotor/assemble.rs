//! Assembly of the global M, G and K of a station rotor from its element matrices and disks,
//! into node blocks (a shaft line couples only neighbouring nodes), and the bearings' K and C
//! on the (x, y) of their nodes.

use nalgebra::{DMatrix, Matrix4, SMatrix};

use super::spec::DiskSpec;
use crate::Bearing;
use crate::shaft::ElementMatrices;

/// Coordinates per node: x, y, θx, θy.
pub const DOFS_PER_NODE: usize = 4;

/// A global matrix of a shaft line as 4×4 node blocks: the diagonal blocks (n, n) and the
/// blocks (n, n + 1) and (n + 1, n) between neighbours; every other block is zero.
#[derive(Debug, Clone, PartialEq)]
pub struct NodeBlocks {
    diagonal: Vec<Matrix4<f64>>,
    upper: Vec<Matrix4<f64>>,
    lower: Vec<Matrix4<f64>>,
}

impl NodeBlocks {
    /// The zero matrix of `nodes` nodes.
    pub fn zeros(nodes: usize) -> Self {
        NodeBlocks {
            diagonal: vec![Matrix4::zeros(); nodes],
            upper: vec![Matrix4::zeros(); nodes.saturating_sub(1)],
            lower: vec![Matrix4::zeros(); nodes.saturating_sub(1)],
        }
    }

    /// The number of nodes.
    pub fn nodes(&self) -> usize {
        self.diagonal.len()
    }

    /// Adds an element matrix on nodes `n` and `n + 1` (which must exist).
    pub fn add_element(&mut self, n: usize, m: &SMatrix<f64, 8, 8>) {
        self.diagonal[n] += m.fixed_view::<4, 4>(0, 0);
        self.upper[n] += m.fixed_view::<4, 4>(0, 4);
        self.lower[n] += m.fixed_view::<4, 4>(4, 0);
        self.diagonal[n + 1] += m.fixed_view::<4, 4>(4, 4);
    }

    /// Adds `v` at local coordinates (`i`, `j`) of node `n`'s diagonal block.
    pub fn add_at_node(&mut self, n: usize, i: usize, j: usize, v: f64) {
        self.diagonal[n][(i, j)] += v;
    }

    /// The dense global matrix.
    pub fn to_dense(&self) -> DMatrix<f64> {
        let n = DOFS_PER_NODE * self.nodes();
        let mut out = DMatrix::zeros(n, n);
        for (k, b) in self.diagonal.iter().enumerate() {
            let at = DOFS_PER_NODE * k;
            out.fixed_view_mut::<4, 4>(at, at).copy_from(b);
        }
        for (k, (u, l)) in self.upper.iter().zip(&self.lower).enumerate() {
            let (a, b) = (DOFS_PER_NODE * k, DOFS_PER_NODE * (k + 1));
            out.fixed_view_mut::<4, 4>(a, b).copy_from(u);
            out.fixed_view_mut::<4, 4>(b, a).copy_from(l);
        }
        out
    }
}

/// The shaft and disk part of the global matrices (no bearings), as node blocks.
#[derive(Debug, Clone, PartialEq)]
pub struct Assembled {
    /// M.
    pub mass: NodeBlocks,
    /// G (C = C_b + Ω G).
    pub gyroscopic: NodeBlocks,
    /// K of the shaft.
    pub stiffness: NodeBlocks,
}

/// Adds each element `(n, matrices)` on nodes n and n + 1 of a line of `nodes` nodes (layers
/// on the same n add) and each disk on its node: diag(m, m, it, it) in M,
/// `G[θx, θy] = +ip`, `G[θy, θx] = −ip`. Element and disk nodes must exist.
pub fn assemble(
    nodes: usize,
    elements: &[(usize, ElementMatrices)],
    disks: &[DiskSpec],
) -> Assembled {
    let mut mass = NodeBlocks::zeros(nodes);
    let mut gyroscopic = NodeBlocks::zeros(nodes);
    let mut stiffness = NodeBlocks::zeros(nodes);
    for (n, e) in elements {
        mass.add_element(*n, &e.mass);
        gyroscopic.add_element(*n, &e.gyroscopic);
        stiffness.add_element(*n, &e.stiffness);
    }
    for d in disks {
        for (i, v) in [d.m, d.m, d.it, d.it].into_iter().enumerate() {
            mass.add_at_node(d.n, i, i, v);
        }
        gyroscopic.add_at_node(d.n, 2, 3, d.ip);
        gyroscopic.add_at_node(d.n, 3, 2, -d.ip);
    }
    Assembled {
        mass,
        gyroscopic,
        stiffness,
    }
}

/// Adds a bearing's 2×2 stiffness and damping on (x, y) of `node`.
pub fn add_bearing(
    stiffness: &mut DMatrix<f64>,
    damping: &mut DMatrix<f64>,
    node: usize,
    b: &Bearing,
) {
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
