//! The undamped critical speed map (API 684): the synchronous critical speeds of the rotor
//! with every bearing replaced by an isotropic spring of stiffness k, over a range of k.
//!
//! With every declared bearing replaced by `kxx = kyy = k` (no cross-coupling, no damping),
//! C_b of the bearings removed and λ = iΩ, C = ΩG, the synchronous critical speeds are the
//! positive roots Ω of
//!
//! `det(K − Ω² (M − iG)) = 0`.
//!
//! **Seals** (a declared support of [`BearingKind::Seal`](crate::BearingKind), `kind =
//! "seal"` in a station file) are left out: the map is the undamped rotor on its bearing
//! springs alone, as API 684 draws it (a seal's stiffness, small and with cross-coupling, is
//! not a support; it enters the damped analyses). Only the bearings' kxx and kyy curves are
//! drawn on the map.
//!
//! M − iG is Hermitian (G is real skew-symmetric), so with μ = Ω² this is the Hermitian pencil
//! `K v = μ (M − iG) v`. K with every bearing a positive spring is positive definite for a
//! supported rotor: with `K = L Lᴴ` the roots are `ν = 1/μ`, the eigenvalues of the Hermitian
//! matrix `L⁻¹ (M − iG) L⁻ᴴ`, and every positive ν is a critical speed `Ω = 1/√ν`. Each is
//! labelled by the whirl of its shape `v = L⁻ᴴ w` at the model's stations, as the modes are
//! ([`whirl`](super::whirl): the direction of the amplitude-weighted ratio of the circular
//! components, planar within ±0.1); a double root (a rotor without gyroscopic coupling) is
//! split into its backward and forward circular shapes (backward first, the order in which
//! `modal` lists a repeated pair).

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::error::AnalysisError;
use super::stations::Station;
use super::whirl::{WhirlDirection, circular_components, circular_pair, direction_of_ratio};
use crate::{Bearing, DeclaredBearing, DynMatrices, SystemMatrices, replace_bearings};

/// Relative gap under which two roots are one double root (split by whirl).
const DOUBLE_ROOT: f64 = 1e-8;
/// The bearings' stiffness curves are sampled at this many speeds.
const CURVE_POINTS: usize = 41;

/// A log-spaced range of bearing stiffness (N/m): `count` values from `lo` to `hi`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffnessRange {
    /// The first stiffness (N/m), > 0.
    pub lo: f64,
    /// The last stiffness (N/m), > `lo` (or equal with `count == 1`).
    pub hi: f64,
    /// How many, ≥ 1.
    pub count: usize,
}

impl StiffnessRange {
    /// The range, checked: finite, positive and increasing, at least one value.
    pub fn new(lo: f64, hi: f64, count: usize) -> Result<Self, AnalysisError> {
        let bad = |why: &str| {
            Err(AnalysisError::InvalidInput(format!(
                "stiffness range {lo}:{hi}:{count}: {why}"
            )))
        };
        if !(lo.is_finite() && hi.is_finite()) || lo <= 0.0 || hi <= 0.0 {
            return bad("the stiffnesses must be positive numbers (N/m)");
        }
        if count == 0 {
            return bad("the count must be at least 1");
        }
        if hi < lo || (hi == lo && count > 1) {
            return bad("the stiffness must increase from the first to the second");
        }
        Ok(StiffnessRange { lo, hi, count })
    }

    /// The values, log-spaced (the ends exact).
    pub fn values(&self) -> Vec<f64> {
        if self.count == 1 {
            return vec![self.lo];
        }
        let (a, b) = (self.lo.ln(), self.hi.ln());
        let last = (self.count - 1) as f64;
        (0..self.count)
            .map(|i| match i {
                0 => self.lo,
                i if i + 1 == self.count => self.hi,
                i => (a + (b - a) * i as f64 / last).exp(),
            })
            .collect()
    }
}

/// One synchronous critical speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct UcsRoot {
    /// The speed (rpm).
    pub speed_rpm: f64,
    /// The whirl of its shape: forward, backward, or planar when neither dominates.
    pub whirl: WhirlDirection,
}

/// A real bearing's direct stiffness over speed, as API 684 draws it on the map.
///
/// JSON fields: `name`, `speeds_rpm`, `kxx`, `kyy`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BearingCurve {
    /// The bearing's name.
    pub name: String,
    /// The speeds (rpm) at which the coefficients were evaluated.
    pub speeds_rpm: Vec<f64>,
    /// kxx at each speed (N/m).
    pub kxx: Vec<f64>,
    /// kyy at each speed (N/m).
    pub kyy: Vec<f64>,
}

/// The map.
///
/// JSON fields: `stiffness_n_per_m`, `critical_speeds_rpm` (one ascending list per
/// stiffness), `whirl` (the label of each, same shape), `bearings` (their curves).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UcsMap {
    /// The bearing stiffnesses (N/m).
    pub stiffness_n_per_m: Vec<f64>,
    /// For each stiffness, the critical speeds (rpm), ascending.
    pub critical_speeds_rpm: Vec<Vec<f64>>,
    /// For each stiffness, the whirl of each critical speed.
    pub whirl: Vec<Vec<WhirlDirection>>,
    /// The model's real bearings' kxx and kyy over speed.
    pub bearings: Vec<BearingCurve>,
    /// The speeds (rpm) the plot shows: the lowest [`SHOWN`] criticals, with a margin.
    pub speed_range_rpm: (f64, f64),
}

/// How many of the lowest criticals the map plots.
pub const SHOWN: usize = 4;

/// The undamped critical speed map of `model` over `range`, with the real bearings' curves
/// over the speeds of the lowest [`SHOWN`] criticals ([`UcsMap::speed_range_rpm`]).
///
/// A model that declares no bearings is an error, and so is a K that is not positive
/// definite with the springs in place (a rotor the bearings do not hold).
pub fn ucs_map(model: &dyn DynMatrices, range: &StiffnessRange) -> Result<UcsMap, AnalysisError> {
    let declared = model.declared_bearings();
    let bearings: Vec<DeclaredBearing> =
        declared.iter().filter(|b| !b.is_seal()).cloned().collect();
    if bearings.is_empty() {
        let why = if declared.is_empty() {
            "the model declares no bearings".to_string()
        } else {
            format!(
                "the model declares only seals ({}), no bearings",
                declared.len()
            )
        };
        return Err(AnalysisError::InvalidInput(format!(
            "{why}: the critical speed map replaces the bearings by springs"
        )));
    }
    let spin = reference_speed(model);
    let mats = model.matrices_at(spin)?;
    mats.check_shapes()?;
    let stations = whirl_stations(model, &bearings);
    let mut base = mats;
    // Bearings and seals out; the springs go in at the bearings only.
    replace_bearings(&mut base, spin, &declared, |_, _| Bearing::default())?;
    let b = hermitian_mass(&base);
    let stiffness = range.values();
    let mut critical_speeds_rpm = Vec::with_capacity(stiffness.len());
    let mut whirl = Vec::with_capacity(stiffness.len());
    for &k in &stiffness {
        let mut kk = base.stiffness.clone();
        for br in &bearings {
            kk[(br.x, br.x)] += k;
            kk[(br.y, br.y)] += k;
        }
        let roots = synchronous_roots(&kk, &b, &stations).ok_or_else(|| {
            AnalysisError::InvalidInput(format!(
                "with every bearing a spring of {k} N/m, K is not positive definite (the springs do not hold the rotor)"
            ))
        })?;
        critical_speeds_rpm.push(roots.iter().map(|r| r.speed_rpm).collect());
        whirl.push(roots.iter().map(|r| r.whirl).collect());
    }
    let speed_range_rpm = shown_range(&critical_speeds_rpm);
    Ok(UcsMap {
        stiffness_n_per_m: stiffness,
        bearings: bearing_curves(&bearings, model, speed_range_rpm),
        critical_speeds_rpm,
        whirl,
        speed_range_rpm,
    })
}

/// The speed range (rpm) that shows the lowest [`SHOWN`] criticals of every stiffness, with
/// a margin (`(1, 10)` when there are none).
fn shown_range(speeds: &[Vec<f64>]) -> (f64, f64) {
    let shown = || speeds.iter().flat_map(|s| s.iter().take(SHOWN).copied());
    let lo = shown().fold(f64::INFINITY, f64::min);
    let hi = shown().fold(0.0, f64::max);
    if lo.is_finite() && hi > 0.0 {
        (lo / 1.25, hi * 1.25)
    } else {
        (1.0, 10.0)
    }
}

/// A speed at which the model's matrices are defined (the start of a limited table).
fn reference_speed(model: &dyn DynMatrices) -> f64 {
    model.speed_limits().map_or(0.0, |(lo, _)| lo.max(0.0))
}

/// The stations whose whirl labels a root: the model's, else the bearings' pairs.
fn whirl_stations(model: &dyn DynMatrices, bearings: &[DeclaredBearing]) -> Vec<Station> {
    let st = model.stations();
    if !st.is_empty() {
        return st;
    }
    bearings
        .iter()
        .map(|b| Station {
            name: b.name.as_str().into(),
            x: b.x,
            y: b.y,
            position: None,
        })
        .collect()
}

/// `M − iG`.
fn hermitian_mass(m: &SystemMatrices) -> DMatrix<Complex<f64>> {
    DMatrix::from_fn(m.ndof(), m.ndof(), |i, j| {
        Complex::new(m.mass[(i, j)], -m.gyroscopic[(i, j)])
    })
}

/// The positive roots of `det(K − Ω² B) = 0` (K real symmetric positive definite, B
/// Hermitian), ascending, labelled; `None` when K is not positive definite.
pub(crate) fn synchronous_roots(
    k: &DMatrix<f64>,
    b: &DMatrix<Complex<f64>>,
    stations: &[Station],
) -> Option<Vec<UcsRoot>> {
    let n = k.nrows();
    let sym = DMatrix::from_fn(n, n, |i, j| 0.5 * (k[(i, j)] + k[(j, i)]));
    let l = sym.cholesky()?.l();
    // H = L⁻¹ B L⁻ᴴ, by triangular solves with the real L on the real and imaginary parts
    // apart (what the complex solves with L's zero imaginary parts compute, a quarter of
    // the work): X = L⁻¹B, then H = (L⁻¹Xᴴ)ᴴ.
    let solve = |re: DMatrix<f64>, im: DMatrix<f64>| -> Option<DMatrix<Complex<f64>>> {
        let (re, im) = (
            l.solve_lower_triangular(&re)?,
            l.solve_lower_triangular(&im)?,
        );
        Some(DMatrix::from_fn(re.nrows(), re.ncols(), |i, j| {
            Complex::new(re[(i, j)], im[(i, j)])
        }))
    };
    let x = solve(b.map(|v| v.re), b.map(|v| v.im))?;
    let xh = x.adjoint();
    let h = solve(xh.map(|v| v.re), xh.map(|v| v.im))?.adjoint();
    let h = (&h + h.adjoint()) * Complex::new(0.5, 0.0);
    let lc: DMatrix<Complex<f64>> = l.map(|v| Complex::new(v, 0.0));
    let (values, vectors) = hermitian_eigen(&h)?;
    let scale = values.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    let lt = lc.adjoint();
    let mut shapes: Vec<(f64, DVector<Complex<f64>>)> = (0..n)
        .filter(|&i| values[i] > scale * 1e-12)
        .filter_map(|i| {
            let w = vectors.column(i).into_owned();
            let v = lt.solve_upper_triangular(&w)?;
            Some((1.0 / values[i].sqrt(), v))
        })
        .collect();
    shapes.sort_by(|a, b| a.0.total_cmp(&b.0));
    Some(label(shapes, stations))
}

/// The eigenvalues and eigenvectors (columns) of the Hermitian `h`: nalgebra's for small
/// matrices, faer's beyond [`SMALL`] rows.
fn hermitian_eigen(h: &DMatrix<Complex<f64>>) -> Option<(Vec<f64>, DMatrix<Complex<f64>>)> {
    let n = h.nrows();
    if n <= SMALL {
        let e = h.clone().symmetric_eigen();
        return Some((e.eigenvalues.iter().copied().collect(), e.eigenvectors));
    }
    let a = faer::Mat::<faer::c64>::from_fn(n, n, |i, j| {
        let v = h[(i, j)];
        faer::c64::new(v.re, v.im)
    });
    let e = a.self_adjoint_eigen(faer::Side::Lower).ok()?;
    let (s, u) = (e.S().column_vector(), e.U());
    let values = (0..n).map(|i| s[i].re).collect();
    let vectors = DMatrix::from_fn(n, n, |i, j| {
        let v = u[(i, j)];
        Complex::new(v.re, v.im)
    });
    Some((values, vectors))
}

/// The largest size for nalgebra's Hermitian eigen-solver (faer beyond).
const SMALL: usize = 24;

/// Labels each root by whirl, splitting double roots into their circular shapes (backward
/// first, as `modal` lists a repeated pair).
fn label(shapes: Vec<(f64, DVector<Complex<f64>>)>, stations: &[Station]) -> Vec<UcsRoot> {
    let rpm = |w: f64| w * 30.0 / std::f64::consts::PI;
    let root = |w: f64, v: &DVector<Complex<f64>>| UcsRoot {
        speed_rpm: rpm(w),
        whirl: whirl_of(v.as_slice(), stations),
    };
    let mut out = Vec::with_capacity(shapes.len());
    let mut i = 0;
    while i < shapes.len() {
        let (w, v) = &shapes[i];
        if let Some((w2, v2)) = shapes.get(i + 1)
            && (w2 - w).abs() <= DOUBLE_ROOT * w.abs()
        {
            match circular_pair(v.as_slice(), v2.as_slice(), stations) {
                Some((back, fwd)) => {
                    out.push(UcsRoot {
                        speed_rpm: rpm(*w),
                        whirl: whirl_of(&back, stations),
                    });
                    out.push(UcsRoot {
                        speed_rpm: rpm(*w2),
                        whirl: whirl_of(&fwd, stations),
                    });
                }
                None => out.extend([root(*w, v), root(*w2, v2)]),
            }
            i += 2;
            continue;
        }
        out.push(root(*w, v));
        i += 1;
    }
    out
}

/// The whirl of a shape at the stations: the direction of its amplitude-weighted ratio
/// `(Σ forward − Σ backward)/(Σ forward + Σ backward)` of the circular components (planar
/// within ±[`PLANAR_TOLERANCE`](super::whirl::PLANAR_TOLERANCE), as the modes' whirl);
/// `none` when no station moves.
fn whirl_of(v: &[Complex<f64>], stations: &[Station]) -> WhirlDirection {
    let (f, b) = stations
        .iter()
        .map(|s| circular_components(v[s.x], v[s.y]))
        .fold((0.0, 0.0), |(a, c), (f, b)| (a + f, c + b));
    if f + b > 0.0 {
        direction_of_ratio((f - b) / (f + b))
    } else {
        WhirlDirection::None
    }
}

/// kxx and kyy of every bearing at log-spaced speeds across `(lo, hi)` rpm (speeds where a
/// table is not defined are left out).
fn bearing_curves(
    bearings: &[DeclaredBearing],
    model: &dyn DynMatrices,
    (lo, hi): (f64, f64),
) -> Vec<BearingCurve> {
    let (lo, hi) = match model.speed_limits() {
        Some((a, b)) => (
            lo.max(a * 30.0 / std::f64::consts::PI),
            hi.min(b * 30.0 / std::f64::consts::PI),
        ),
        None => (lo, hi),
    };
    bearings
        .iter()
        .map(|b| {
            let mut c = BearingCurve {
                name: b.name.clone(),
                speeds_rpm: Vec::new(),
                kxx: Vec::new(),
                kyy: Vec::new(),
            };
            for i in 0..CURVE_POINTS {
                let t = i as f64 / (CURVE_POINTS - 1) as f64;
                let rpm = lo * (hi / lo).powf(t);
                if let Ok(k) = b.coefficients_at(rpm * std::f64::consts::PI / 30.0) {
                    c.speeds_rpm.push(rpm);
                    c.kxx.push(k.kxx);
                    c.kyy.push(k.kyy);
                }
            }
            c
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ModelError;
    use crate::analysis::Station;

    /// Fixed matrices with bearings on given pairs (constant coefficients).
    struct Fixed {
        mats: SystemMatrices,
        bearings: Vec<(usize, usize, Bearing)>,
        stations: Vec<(usize, usize)>,
    }

    impl DynMatrices for Fixed {
        fn dof_names(&self) -> Vec<String> {
            (0..self.mats.ndof()).map(|i| format!("q{i}")).collect()
        }
        fn matrices_at(&self, _spin: f64) -> Result<SystemMatrices, ModelError> {
            Ok(self.mats.clone())
        }
        fn stations(&self) -> Vec<Station> {
            self.stations
                .iter()
                .map(|&(x, y)| Station {
                    name: format!("{x}").into(),
                    x,
                    y,
                    position: None,
                })
                .collect()
        }
        fn declared_bearings(&self) -> Vec<DeclaredBearing> {
            self.bearings
                .iter()
                .enumerate()
                .map(|(i, &(x, y, b))| DeclaredBearing::constant(&format!("b{i}"), x, y, b))
                .collect()
        }
    }

    fn mats(m: [[f64; 2]; 2], g: [[f64; 2]; 2], k: [[f64; 2]; 2]) -> SystemMatrices {
        let d = |a: [[f64; 2]; 2]| DMatrix::from_fn(2, 2, |i, j| a[i][j]);
        SystemMatrices {
            mass: d(m),
            damping: d([[50.0, 3.0], [-3.0, 50.0]]),
            gyroscopic: d(g),
            stiffness: d(k),
        }
    }

    const RPM: f64 = 30.0 / std::f64::consts::PI;

    /// A disk of transverse inertia It and polar Ip on an angular spring k on its tilts
    /// (θx, θy), G[θx, θy] = +Ip. `det(K − Ω²(M − iG))` with `M − iG = [[It, −iIp], [iIp, It]]`
    /// is `(k − Ω² It)² − Ω⁴ Ip²`, so `Ω² = k/(It ± Ip)`. At `Ω² = k/(It + Ip)` the first row
    /// reads `Ω² Ip (a + i b) = 0`: `b = i a`, backward; at `k/(It − Ip)`, `b = −i a`, forward.
    /// The bearing it replaces (cross-coupled, damped) must leave no trace.
    #[test]
    fn a_gyroscopic_disk_has_its_closed_form_forward_and_backward_criticals() {
        let (it, ip) = (0.5, 0.3);
        let real = Bearing {
            kxy: 2.0e5,
            kyx: -1.0e5,
            ..Bearing::isotropic(7.0e6, 900.0)
        };
        let model = Fixed {
            mats: mats(
                [[it, 0.0], [0.0, it]],
                [[0.0, ip], [-ip, 0.0]],
                [[7.0e6, 2.0e5], [-1.0e5, 7.0e6]],
            ),
            bearings: vec![(0, 1, real)],
            stations: vec![],
        };
        let range = StiffnessRange::new(1.0e4, 1.0e8, 5).unwrap();
        let map = ucs_map(&model, &range).unwrap();
        for (k, (speeds, whirl)) in map
            .stiffness_n_per_m
            .iter()
            .zip(map.critical_speeds_rpm.iter().zip(&map.whirl))
        {
            let backward = (k / (it + ip)).sqrt() * RPM;
            let forward = (k / (it - ip)).sqrt() * RPM;
            assert_eq!(speeds.len(), 2);
            assert!(
                (speeds[0] - backward).abs() <= 1e-10 * backward,
                "{speeds:?}"
            );
            assert!((speeds[1] - forward).abs() <= 1e-10 * forward, "{speeds:?}");
            assert_eq!(whirl, &[WhirlDirection::Backward, WhirlDirection::Forward]);
        }
        assert_eq!(map.bearings[0].kxx, vec![7.0e6; CURVE_POINTS]);
    }

    /// A point mass m on an isotropic bearing, no gyroscopic coupling: one double root
    /// Ω = √(k/m), split into a forward and a backward whirl; a second spring on the same
    /// mass (a shaft of stiffness s to ground, not a bearing) stays: Ω = √((k + s)/m).
    #[test]
    fn a_jeffcott_rotor_on_springs_has_its_double_root_split_by_whirl() {
        let (m, s) = (3.0, 2.0e5);
        let model = Fixed {
            mats: mats(
                [[m, 0.0], [0.0, m]],
                [[0.0; 2]; 2],
                [[1.0e6 + s, 0.0], [0.0, 1.0e6 + s]],
            ),
            bearings: vec![(0, 1, Bearing::isotropic(1.0e6, 10.0))],
            stations: vec![(0, 1)],
        };
        let range = StiffnessRange::new(1.0e5, 1.0e9, 3).unwrap();
        let map = ucs_map(&model, &range).unwrap();
        for (k, (speeds, whirl)) in map
            .stiffness_n_per_m
            .iter()
            .zip(map.critical_speeds_rpm.iter().zip(&map.whirl))
        {
            let w = ((k + s) / m).sqrt() * RPM;
            assert_eq!(speeds.len(), 2);
            for v in speeds {
                assert!((v - w).abs() <= 1e-10 * w, "{speeds:?} vs {w}");
            }
            assert_eq!(whirl, &[WhirlDirection::Backward, WhirlDirection::Forward]);
        }
        // The modes of the same (undamped, isotropic) rotor list their repeated pair in the
        // same order.
        let modal = crate::analysis::modal_analysis(&model, 0.0).unwrap();
        let modes: Vec<WhirlDirection> = modal.modes.iter().map(|m| m.whirl.direction).collect();
        assert_eq!(modes, map.whirl[0]);
    }

    #[test]
    fn a_bad_stiffness_range_or_a_model_without_bearings_is_an_error() {
        for (lo, hi, n) in [(0.0, 1.0, 3), (-1.0, 1.0, 3), (1e6, 1e5, 3), (1e5, 1e5, 3)] {
            let e = StiffnessRange::new(lo, hi, n).unwrap_err().to_string();
            assert!(e.contains("stiffness range"), "{e}");
        }
        assert!(StiffnessRange::new(1e5, 1e6, 0).is_err());
        assert!(StiffnessRange::new(f64::NAN, 1e6, 2).is_err());
        let model = Fixed {
            mats: mats(
                [[1.0, 0.0], [0.0, 1.0]],
                [[0.0; 2]; 2],
                [[1.0, 0.0], [0.0, 1.0]],
            ),
            bearings: vec![],
            stations: vec![],
        };
        let range = StiffnessRange::new(1.0e5, 1.0e9, 3).unwrap();
        let e = ucs_map(&model, &range).unwrap_err().to_string();
        assert!(e.contains("declares no bearings"), "{e}");
    }

    #[test]
    fn the_stiffnesses_are_log_spaced_with_exact_ends() {
        let v = StiffnessRange::new(1e5, 1e10, 51).unwrap().values();
        assert_eq!((v.len(), v[0], v[50]), (51, 1e5, 1e10));
        assert!((v[10] - 1e6).abs() < 1e-6);
    }
}
