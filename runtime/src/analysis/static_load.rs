//! Static analysis under gravity: deflection, bearing reactions, and along a station rotor's
//! shaft the shear force and bending moment from the element end forces.
//!
//! Gravity `g` acts along −y. Its generalized load is `F = −g M u_y`, with `u_y` the rigid
//! translation in y (1 at every station's y coordinate, 0 elsewhere): for lumped masses the
//! weights, for consistent shaft elements their consistent nodal loads. The deflection solves
//! `K q = F` with the bearings' stiffness at the chosen speed; bearing `b` pushes on the
//! shaft with `f = −K_b q_b` on its pair (reactions: that force, which carries the weight).
//!
//! Along a station rotor, element e between nodes a and b takes the end forces
//! `f_e = K_e q_e − F_e` (F_e its own consistent gravity load). In the gravity (y–z) plane the
//! shear force is `V(z_a) = f_e[y_a]` (the y force the part left of the section exerts on the
//! part to its right) and the bending moment is `M(z_a) = f_e[θx_a]` (sagging positive: a
//! beam on two supports under its weight has `M > 0` between them); at `z_b` the same from
//! the right end with the signs reversed.

use nalgebra::DVector;
use serde::{Deserialize, Serialize};

use super::error::AnalysisError;
use crate::DynMatrices;

/// Standard gravity (m/s²).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// The static deflection of one station.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StationDeflection {
    /// The station's name.
    pub station: String,
    /// Axial position (m), when known.
    pub z: Option<f64>,
    /// x deflection (m).
    pub x: f64,
    /// y deflection (m).
    pub y: f64,
}

/// The force one bearing exerts on the shaft.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BearingReaction {
    /// The bearing's name.
    pub name: String,
    /// Force along x (N).
    pub fx: f64,
    /// Force along y (N): positive holds the rotor up.
    pub fy: f64,
}

/// Shear and moment at one section of the shaft (y–z plane).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SectionForce {
    /// Axial position (m).
    pub z: f64,
    /// Shear force V (N).
    pub shear: f64,
    /// Bending moment M (N m), sagging positive.
    pub moment: f64,
}

/// The result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StaticLoad {
    /// The speed of the bearing coefficients (rpm).
    pub speed_rpm: f64,
    /// Gravity (m/s², along −y).
    pub gravity: f64,
    /// The weight `g u_yᵀ M u_y` (N).
    pub weight: f64,
    /// The deflection of every station.
    pub deflection: Vec<StationDeflection>,
    /// Every declared bearing's force on the shaft.
    pub reactions: Vec<BearingReaction>,
    /// Along a station rotor's shaft, both ends of every element (empty otherwise).
    pub sections: Vec<SectionForce>,
}

/// The generalized coordinates' static solution: `(q, F)`.
fn solve(
    model: &dyn DynMatrices,
    spin: f64,
    gravity: f64,
) -> Result<(DVector<f64>, DVector<f64>, f64), AnalysisError> {
    let m = model.matrices_at(spin)?;
    m.check_shapes()?;
    let n = m.ndof();
    let mut uy = DVector::zeros(n);
    for s in model.stations() {
        uy[s.y] = 1.0;
    }
    let f = -gravity * (&m.mass * &uy);
    let weight = gravity * uy.dot(&(&m.mass * &uy));
    let q = m.stiffness.clone().lu().solve(&f).ok_or_else(|| {
        AnalysisError::InvalidInput(
            "K is singular: the bearings do not hold the rotor (no static solution)".into(),
        )
    })?;
    if !q.iter().all(|v| v.is_finite()) {
        return Err(AnalysisError::InvalidInput(
            "K is singular: no static solution".into(),
        ));
    }
    Ok((q, f, weight))
}

/// Gravity `gravity` (m/s², along −y) on `model` with its bearings at `spin` (rad/s).
pub fn static_load(
    model: &dyn DynMatrices,
    spin: f64,
    gravity: f64,
) -> Result<StaticLoad, AnalysisError> {
    if !(gravity.is_finite() && spin.is_finite()) {
        return Err(AnalysisError::InvalidInput(format!(
            "gravity {gravity} m/s² and speed {spin} rad/s must be finite"
        )));
    }
    let (q, _, weight) = solve(model, spin, gravity)?;
    let deflection = model
        .stations()
        .iter()
        .map(|s| StationDeflection {
            station: s.name.to_string(),
            z: s.position,
            x: q[s.x],
            y: q[s.y],
        })
        .collect();
    let mut reactions = Vec::new();
    for b in model.declared_bearings() {
        let c = b.coefficients_at(spin)?;
        let (x, y) = (q[b.x], q[b.y]);
        reactions.push(BearingReaction {
            name: b.name.clone(),
            fx: -(c.kxx * x + c.kxy * y),
            fy: -(c.kyx * x + c.kyy * y),
        });
    }
    Ok(StaticLoad {
        speed_rpm: spin * 30.0 / std::f64::consts::PI,
        gravity,
        weight,
        deflection,
        reactions,
        sections: Vec::new(),
    })
}

/// [`static_load`] of a station rotor, with the shear force and bending moment at both ends
/// of every shaft element.
#[cfg(feature = "files")]
pub fn rotor_static_load(
    rotor: &crate::rotor::Rotor,
    spin: f64,
    gravity: f64,
) -> Result<StaticLoad, AnalysisError> {
    let mut out = static_load(rotor, spin, gravity)?;
    let (q, _, _) = solve(rotor, spin, gravity)?;
    let elements = rotor
        .element_matrices()
        .map_err(|e| AnalysisError::InvalidInput(e.to_string()))?;
    let z = rotor.node_positions();
    let nodes = rotor.node_count();
    // Sum layers on the same span: end forces per element position n.
    let mut ends: Vec<Option<DVector<f64>>> = vec![None; nodes.saturating_sub(1)];
    for (n, em) in &elements {
        let k = nalgebra::DMatrix::from_fn(8, 8, |i, j| em.stiffness[(i, j)]);
        let mm = nalgebra::DMatrix::from_fn(8, 8, |i, j| em.mass[(i, j)]);
        let qe = DVector::from_fn(8, |i, _| q[4 * n + i]);
        let mut uy = DVector::zeros(8);
        uy[1] = 1.0;
        uy[5] = 1.0;
        let fe = &k * &qe + gravity * (&mm * &uy);
        let slot = &mut ends[*n];
        *slot = Some(match slot.take() {
            Some(s) => s + fe,
            None => fe,
        });
    }
    for (n, fe) in ends.iter().enumerate() {
        if let Some(fe) = fe {
            out.sections.push(SectionForce {
                z: z[n],
                shear: fe[1],
                moment: fe[2],
            });
            out.sections.push(SectionForce {
                z: z[n + 1],
                shear: -fe[5],
                moment: -fe[6],
            });
        }
    }
    Ok(out)
}

#[cfg(all(test, feature = "files"))]
mod tests {
    use super::*;
    use crate::Bearing;
    use crate::rotor::{MaterialSpec, Rotor, ShaftSpec};

    /// A uniform Euler–Bernoulli beam of 8 elements on two (nearly) rigid supports at its
    /// ends, under its own weight w = ρ A g per length: midspan deflection 5 w L⁴/(384 E I)
    /// downward, reactions w L/2 each (their sum the weight), shear ±w L/2 at the supports,
    /// moment w L²/8 at midspan and 0 at the ends. Cubic elements with consistent loads are
    /// exact at the nodes.
    #[test]
    fn a_uniform_beam_on_two_supports_has_the_closed_form_deflection_and_moment() {
        let (rho, e, len, od, parts) = (7800.0, 2.0e11, 1.2, 0.05, 8);
        let mut b = Rotor::builder().material(MaterialSpec::with_poisson("steel", rho, e, 0.3));
        for n in 0..parts {
            b = b.shaft(ShaftSpec::new(n, len / parts as f64, od, 0.0, "steel").euler_bernoulli());
        }
        let support = Bearing::isotropic(1.0e15, 0.0);
        let rotor = b
            .bearing(0, &support)
            .bearing(parts, &support)
            .build()
            .unwrap();
        let area = std::f64::consts::PI * od * od / 4.0;
        let inertia = std::f64::consts::PI * od.powi(4) / 64.0;
        let w = rho * area * STANDARD_GRAVITY;
        let r = rotor_static_load(&rotor, 0.0, STANDARD_GRAVITY).unwrap();
        let close = |a: f64, b: f64, tol: f64| (a - b).abs() <= tol * b.abs().max(1e-300);
        assert!(
            close(r.weight, w * len, 1e-12),
            "{} vs {}",
            r.weight,
            w * len
        );
        let mid = &r.deflection[parts / 2];
        let want = -5.0 * w * len.powi(4) / (384.0 * e * inertia);
        assert!(close(mid.y, want, 1e-6), "{} vs {want}", mid.y);
        assert!(mid.x.abs() < 1e-15);
        let total: f64 = r.reactions.iter().map(|b| b.fy).sum();
        assert!(close(total, w * len, 1e-9), "{total} vs {}", w * len);
        for b in &r.reactions {
            assert!(close(b.fy, w * len / 2.0, 1e-9), "{}", b.fy);
        }
        let first = r.sections[0];
        assert!(close(first.shear, w * len / 2.0, 1e-6), "{}", first.shear);
        assert!(first.moment.abs() < 1e-6 * w * len * len);
        let at_mid = r
            .sections
            .iter()
            .find(|s| close(s.z, len / 2.0, 1e-12))
            .unwrap();
        assert!(
            close(at_mid.moment, w * len * len / 8.0, 1e-6),
            "{}",
            at_mid.moment
        );
        assert!(at_mid.shear.abs() < 1e-6 * w * len);
        let last = r.sections.last().unwrap();
        assert!(close(last.shear, -w * len / 2.0, 1e-6), "{}", last.shear);
    }
}
