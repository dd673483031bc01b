//! What a drawing of a station rotor needs: the nodes with their axial positions and DOFs, the
//! shaft sections (layers) between them, the disks and the supports (bearings, seals).

use crate::analysis::error::AnalysisError;

/// A station rotor as drawn: independent of how it was read, so that any rotor description
/// (a station file, a hand-built model) can be drawn.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RotorGeometry {
    /// The nodes in order (node `n` is `nodes[n]`).
    pub nodes: Vec<GeometryNode>,
    /// The shaft sections: every layer of every element.
    pub sections: Vec<ShaftSection>,
    /// The disks.
    pub disks: Vec<DiskMark>,
    /// The bearings and seals.
    pub supports: Vec<SupportMark>,
}

/// One node of the shaft line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeometryNode {
    /// Axial position (m).
    pub z: f64,
    /// Indices of `x, y, θx, θy` of this node in the model's DOF order, when all four are
    /// DOFs of the model (needed to draw mode shapes along the shaft).
    pub dofs: Option<[usize; 4]>,
}

/// One layer of one shaft element, from node `n` to node `n + 1`.
#[derive(Debug, Clone, PartialEq)]
pub struct ShaftSection {
    /// The element's first node.
    pub n: usize,
    /// Outer diameter (m).
    pub od: f64,
    /// Inner diameter (m).
    pub id: f64,
    /// 0 for the first layer of the element (the core), 1, 2, … for the layers on it.
    pub layer: usize,
}

/// A rigid disk at a node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiskMark {
    /// The node.
    pub n: usize,
    /// Mass (kg).
    pub m: f64,
    /// Transverse moment of inertia (kg m²).
    pub it: f64,
    /// Polar moment of inertia (kg m²).
    pub ip: f64,
}

impl DiskMark {
    /// The outer diameter (m) of the uniform thin disk with this mass and polar inertia,
    /// `√(8 ip / m)` (ip = m r²/2); 0 without polar inertia.
    pub fn equivalent_diameter(&self) -> f64 {
        if self.m > 0.0 && self.ip > 0.0 {
            (8.0 * self.ip / self.m).sqrt()
        } else {
            0.0
        }
    }

    /// The thickness (m) of the uniform disk with this mass and inertias,
    /// `√(12 (it − ip/2) / m)` (it = m r²/4 + m t²/12); 0 when it ≤ ip/2.
    pub fn equivalent_thickness(&self) -> f64 {
        let extra = self.it - 0.5 * self.ip;
        if self.m > 0.0 && extra > 0.0 {
            (12.0 * extra / self.m).sqrt()
        } else {
            0.0
        }
    }
}

/// What a support is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SupportKind {
    /// A bearing.
    Bearing,
    /// A seal (drawn as labyrinth teeth on the shaft surface).
    Seal,
}

/// A bearing or seal at a node.
#[derive(Debug, Clone, PartialEq)]
pub struct SupportMark {
    /// The node.
    pub n: usize,
    /// Its label (a name, or e.g. `bearing at node 4`).
    pub label: String,
    /// Bearing or seal.
    pub kind: SupportKind,
}

impl RotorGeometry {
    /// Checks that there are at least two nodes with finite, non-decreasing positions, and
    /// that every section, disk and support refers to existing nodes with sensible sizes.
    pub fn validate(&self) -> Result<(), AnalysisError> {
        let bad = |m: String| Err(AnalysisError::InvalidInput(m));
        if self.nodes.len() < 2 {
            return bad(format!(
                "a rotor drawing needs at least two nodes, got {}",
                self.nodes.len()
            ));
        }
        for (k, w) in self.nodes.windows(2).enumerate() {
            if !(w[0].z.is_finite() && w[1].z.is_finite() && w[1].z >= w[0].z) {
                return bad(format!(
                    "node {} at z = {} m is not after node {k} at z = {} m",
                    k + 1,
                    w[1].z,
                    w[0].z
                ));
            }
        }
        let nodes = self.nodes.len();
        for s in &self.sections {
            if s.n + 1 >= nodes {
                return bad(format!(
                    "a shaft section from node {} needs node {}; the rotor has {nodes} nodes",
                    s.n,
                    s.n + 1
                ));
            }
            if !(s.od.is_finite() && s.id.is_finite() && s.id >= 0.0 && s.od > s.id) {
                return bad(format!(
                    "the shaft section at node {} has od {} m and id {} m",
                    s.n, s.od, s.id
                ));
            }
        }
        let outside = self
            .disks
            .iter()
            .map(|d| d.n)
            .chain(self.supports.iter().map(|s| s.n))
            .find(|&n| n >= nodes);
        if let Some(n) = outside {
            return bad(format!(
                "a disk or support at node {n}; the rotor has {nodes} nodes"
            ));
        }
        Ok(())
    }

    /// The axial position of node `n` (m).
    pub fn z(&self, n: usize) -> f64 {
        self.nodes.get(n).map_or(0.0, |node| node.z)
    }

    /// The largest outer radius of the shaft sections touching node `n` (m).
    pub fn shaft_radius_at(&self, n: usize) -> f64 {
        self.sections
            .iter()
            .filter(|s| s.n == n || s.n + 1 == n)
            .map(|s| 0.5 * s.od)
            .fold(0.0, f64::max)
    }

    /// The largest radius anything of the rotor reaches (m): shaft sections and disks.
    pub fn max_radius(&self) -> f64 {
        let shaft = self.sections.iter().map(|s| 0.5 * s.od).fold(0.0, f64::max);
        let disks = self
            .disks
            .iter()
            .map(|d| 0.5 * d.equivalent_diameter())
            .fold(0.0, f64::max);
        shaft.max(disks)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equivalent_disk_of_a_uniform_disk() {
        // A steel disk of radius 0.2 m and thickness 0.05 m: m = ρ π r² t.
        let (r, t) = (0.2_f64, 0.05_f64);
        let m = 7850.0 * std::f64::consts::PI * r * r * t;
        let d = DiskMark {
            n: 0,
            m,
            it: m * r * r / 4.0 + m * t * t / 12.0,
            ip: m * r * r / 2.0,
        };
        assert!((d.equivalent_diameter() - 2.0 * r).abs() < 1e-12);
        assert!((d.equivalent_thickness() - t).abs() < 1e-12);
        let point = DiskMark {
            n: 0,
            m: 5.0,
            it: 0.0,
            ip: 0.0,
        };
        assert_eq!(point.equivalent_diameter(), 0.0);
        assert_eq!(point.equivalent_thickness(), 0.0);
    }

    #[test]
    fn validation_names_the_fault() {
        let node = |z| GeometryNode { z, dofs: None };
        let mut g = RotorGeometry {
            nodes: vec![node(0.0), node(0.5)],
            sections: vec![ShaftSection {
                n: 0,
                od: 0.05,
                id: 0.0,
                layer: 0,
            }],
            ..Default::default()
        };
        assert!(g.validate().is_ok());
        g.sections[0].n = 1;
        let e = g.validate().unwrap_err().to_string();
        assert!(e.contains("needs node 2"), "{e}");
        g.sections[0].n = 0;
        g.nodes[1].z = -1.0;
        let e = g.validate().unwrap_err().to_string();
        assert!(e.contains("is not after node 0"), "{e}");
    }
}
