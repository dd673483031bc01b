//! Parameter sets of the reference models, and proptest strategies that draw random plausible
//! ones.
//!
//! These structs are deliberately independent of the macro-generated parameter structs, so that
//! the reference routes share nothing with the code they check. All values are SI units.

use proptest::prelude::*;

/// Index of `kxx` in a bearing coefficient array `[kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy]`.
pub const KXX: usize = 0;
/// Index of `kxy` in a bearing coefficient array.
pub const KXY: usize = 1;
/// Index of `kyx` in a bearing coefficient array.
pub const KYX: usize = 2;
/// Index of `kyy` in a bearing coefficient array.
pub const KYY: usize = 3;
/// Index of `cxx` in a bearing coefficient array.
pub const CXX: usize = 4;
/// Index of `cxy` in a bearing coefficient array.
pub const CXY: usize = 5;
/// Index of `cyx` in a bearing coefficient array.
pub const CYX: usize = 6;
/// Index of `cyy` in a bearing coefficient array.
pub const CYY: usize = 7;

/// Parameters of the 8-DOF rotor of Adams sec. 2.2.3 (`shared/docs/eight-dof-model.md`).
///
/// A bearing is `[kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy]` (see [`KXX`] … [`CYY`]); bearing 1
/// acts on (x1, y1), bearing 2 on (x3, y3). Its force on the shaft is
/// `fx = −kxx x − kxy y − cxx ẋ − cxy ẏ`, `fy = −kyx x − kyy y − cyx ẋ − cyy ẏ`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EightDofParams {
    /// Mass lumped at station 1 (bearing 1), kg.
    pub m1: f64,
    /// Disk mass (station 2), kg.
    pub m2: f64,
    /// Mass lumped at station 3 (bearing 2), kg.
    pub m3: f64,
    /// Transverse moment of inertia of the disk, kg m².
    pub it: f64,
    /// Polar moment of inertia of the disk, kg m².
    pub ip: f64,
    /// Bending stiffness EI of the shaft, N m².
    pub ei: f64,
    /// Length of each half span, m.
    pub l: f64,
    /// Bearing 1 coefficients `[kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy]` (N/m, N s/m).
    pub bearing1: [f64; 8],
    /// Bearing 2 coefficients `[kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy]` (N/m, N s/m).
    pub bearing2: [f64; 8],
}

impl Default for EightDofParams {
    /// The default parameter set of the model doc (steel shaft of 50 mm diameter, disk of
    /// radius 0.15 m, cross-coupled bearings).
    fn default() -> Self {
        Self {
            m1: 5.0,
            m2: 30.0,
            m3: 5.0,
            it: 0.16875,
            ip: 0.3375,
            ei: 61359.23151542566,
            l: 0.4,
            bearing1: [1.0e7, 2.0e6, -2.0e6, 1.5e7, 2000.0, 100.0, 100.0, 2500.0],
            bearing2: [1.2e7, 1.5e6, -1.5e6, 1.8e7, 2500.0, 50.0, 50.0, 3000.0],
        }
    }
}

/// Parameters of the Jeffcott rotor: a point mass on a massless isotropic shaft, coordinates
/// (x, y), with `M = m I`, `C = c I`, `K = k I`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JeffcottParams {
    /// Disk mass, kg.
    pub m: f64,
    /// Shaft stiffness, N/m.
    pub k: f64,
    /// Viscous damping coefficient, N s/m.
    pub c: f64,
}

impl Default for JeffcottParams {
    /// An arbitrary lightly damped rotor: m = 10 kg, k = 1e6 N/m, c = 100 N s/m (ζ ≈ 0.016).
    /// Not taken from the model doc.
    fn default() -> Self {
        Self {
            m: 10.0,
            k: 1.0e6,
            c: 100.0,
        }
    }
}

/// Parameters of the planar double pendulum with point masses (absolute angles θ1, θ2 from the
/// downward vertical).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DoublePendulumParams {
    /// Upper bob mass, kg.
    pub m1: f64,
    /// Lower bob mass, kg.
    pub m2: f64,
    /// Upper rod length, m.
    pub l1: f64,
    /// Lower rod length, m.
    pub l2: f64,
    /// Gravitational acceleration, m/s².
    pub g: f64,
}

impl Default for DoublePendulumParams {
    /// Equal unit masses and lengths, g = 9.81 m/s². Not taken from the model doc.
    fn default() -> Self {
        Self {
            m1: 1.0,
            m2: 1.0,
            l1: 1.0,
            l2: 1.0,
            g: 9.81,
        }
    }
}

/// A value drawn log-uniformly from `[lo, hi]` (`0 < lo < hi`).
pub fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> + Clone {
    assert!(0.0 < lo && lo < hi, "log_uniform needs 0 < lo < hi");
    (lo.ln()..=hi.ln()).prop_map(move |u| u.exp().clamp(lo, hi))
}

/// A value whose magnitude is drawn log-uniformly from `[lo, hi]`, with a random sign.
pub fn signed_log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> + Clone {
    (any::<bool>(), log_uniform(lo, hi)).prop_map(|(neg, v)| if neg { -v } else { v })
}

/// A random plausible bearing `[kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy]`.
///
/// Direct stiffnesses kxx, kyy are positive, log-uniform in 1e5–1e9 N/m; cross-coupled
/// stiffnesses kxy, kyx have magnitude log-uniform in 1e5–1e9 N/m and independent random
/// signs (so kxy ≠ kyx almost surely). Direct damping cxx, cyy is uniform in 0–1e4 N s/m;
/// cross damping cxy, cyx is uniform in −1e4–1e4 N s/m.
pub fn bearing() -> impl Strategy<Value = [f64; 8]> + Clone {
    let k = log_uniform(1e5, 1e9);
    let kc = signed_log_uniform(1e5, 1e9);
    let c = 0.0f64..=1e4;
    let cc = -1e4f64..=1e4;
    (k.clone(), kc.clone(), kc, k, c.clone(), cc.clone(), cc, c).prop_map(
        |(kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy)| [kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy],
    )
}

/// Transverse and polar inertia `(it, ip)` of a solid cylindrical disk of mass `m`, radius `r`
/// and axial thickness `h`: `IT = m (3 r² + h²) / 12`, `IP = m r² / 2`.
pub fn disk_inertias(m: f64, r: f64, h: f64) -> (f64, f64) {
    (m * (3.0 * r * r + h * h) / 12.0, m * r * r / 2.0)
}

/// Random plausible parameter sets of the 8-DOF rotor.
///
/// Masses m1, m2, m3 log-uniform in 0.1–100 kg. The disk's inertias are those of a solid
/// cylinder of mass m2 whose density is uniform in 2700–8000 kg/m³ (aluminium to steel) and
/// thickness log-uniform in 5 mm–0.2 m, radius following from the mass; so IP/IT varies in
/// (0, 2) instead of being the thin-disk value 2, which would hide an IT/IP mix-up such as
/// `2·it` written for `ip`. EI log-uniform in 1e3–1e7 N m², half span L uniform in
/// 0.05–2 m, bearings from [`bearing`].
pub fn eight_dof_params() -> impl Strategy<Value = EightDofParams> + Clone {
    let mass = log_uniform(0.1, 100.0);
    (
        mass.clone(),
        mass.clone(),
        mass,
        2700.0f64..=8000.0,
        log_uniform(0.005, 0.2),
        log_uniform(1e3, 1e7),
        0.05f64..=2.0,
        bearing(),
        bearing(),
    )
        .prop_map(|(m1, m2, m3, rho, h, ei, l, bearing1, bearing2)| {
            let r = (m2 / (rho * std::f64::consts::PI * h)).sqrt();
            let (it, ip) = disk_inertias(m2, r, h);
            EightDofParams {
                m1,
                m2,
                m3,
                it,
                ip,
                ei,
                l,
                bearing1,
                bearing2,
            }
        })
}

/// Random plausible Jeffcott rotors: m log-uniform in 0.1–100 kg, k log-uniform in
/// 1e3–1e9 N/m, c uniform in 0–1e4 N s/m. Includes overdamped cases (c > 2√(km)).
pub fn jeffcott_params() -> impl Strategy<Value = JeffcottParams> + Clone {
    (log_uniform(0.1, 100.0), log_uniform(1e3, 1e9), 0.0f64..=1e4)
        .prop_map(|(m, k, c)| JeffcottParams { m, k, c })
}

/// Random plausible double pendulums: masses log-uniform in 0.1–100 kg, lengths uniform in
/// 0.05–2 m, g uniform in 1–25 m/s².
pub fn double_pendulum_params() -> impl Strategy<Value = DoublePendulumParams> + Clone {
    let mass = log_uniform(0.1, 100.0);
    let len = 0.05f64..=2.0;
    (mass.clone(), mass, len.clone(), len, 1.0f64..=25.0)
        .prop_map(|(m1, m2, l1, l2, g)| DoublePendulumParams { m1, m2, l1, l2, g })
}
