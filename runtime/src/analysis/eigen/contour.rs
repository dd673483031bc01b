//! The number of eigenvalues of `P(λ) = λ²M + λC + K` inside the disc `|λ| < R`, by the
//! argument principle on `det P(λ)` (the banded LU's log-det), deflated by the eigenvalues
//! already found.
//!
//! `g(λ) = det P(λ) / Π (λ − λ_i)` over the found eigenvalues λ_i winds around 0 along the
//! circle `|λ| = R` as many times as P has eigenvalues inside the disc that are *not* among
//! the λ_i (minus found ones that are not eigenvalues). With every nearby eigenvalue found,
//! g varies slowly, so a few samples resolve its winding. The matrices are real and the found
//! set is closed under conjugation, so `g(λ̄) = conj g(λ)`: the winding over the circle is
//! twice the change of arg g over the upper half circle, sampled from angle 0 to π.
//! Sampling is adaptive (see [`missing_inside`]); a neighbouring speed's count replays its
//! samples ([`missing_inside_along`]).

use num_complex::Complex64;

use super::band_lu::ScaledProduct;
use super::banded::{BandLu, BandedPencil};

/// Initial samples over the half circle.
const INITIAL_STEPS: usize = 8;
/// Halvings of a step at most.
const MAX_DEPTH: usize = 16;
/// Largest accepted change of arg g per step.
const MAX_PHASE_STEP: f64 = std::f64::consts::PI / 8.0;
/// Largest accepted change of ln|g| per step.
const MAX_MODULUS_STEP: f64 = 1.0;

/// `ln g(λ)` at `R e^{it}` (its argument modulo 2π); `None` where P(λ) is exactly singular
/// (or λ is a found value).
fn log_g(
    pencil: &BandedPencil,
    lu: &mut BandLu,
    radius: f64,
    t: f64,
    found: &[Complex64],
) -> Option<Complex64> {
    let lambda = Complex64::from_polar(radius, t);
    pencil.factor_into(lambda, lu).ok()?;
    let mut product = ScaledProduct::default();
    for &l in found {
        product.mul(lambda - l);
    }
    Some(lu.log_det() - product.ln())
}

/// The rates (d arg g/dt, d ln|g|/dt) at `t` extrapolated linearly from the last two
/// accepted steps (constant from one).
fn predict(rates: &[(f64, f64, f64)], t: f64) -> Option<(f64, f64)> {
    match rates {
        [(_, p, m)] => Some((*p, *m)),
        [(t0, p0, m0), (t1, p1, m1)] => {
            let f = (t - t1) / (t1 - t0);
            Some((p1 + f * (p1 - p0), m1 + f * (m1 - m0)))
        }
        _ => None,
    }
}

/// The principal value of an angle difference, in (−π, π].
fn principal(d: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    let r = d - tau * (d / tau).round();
    if r <= -std::f64::consts::PI {
        r + tau
    } else {
        r
    }
}

/// The accepted samples of a count: for each step, its end angle and the changes of arg g
/// and ln|g| over it.
#[derive(Debug, Clone, Default)]
pub(crate) struct ContourTrace {
    steps: Vec<(f64, f64, f64)>,
}

/// A count: the winding number and the samples that resolved it.
pub(crate) struct Count {
    /// Eigenvalues inside missing from the found ones (see [`missing_inside`]).
    pub missing: i64,
    /// The samples, for a neighbouring speed's [`missing_inside_along`].
    pub trace: ContourTrace,
}

/// The winding number of g on `|λ| = R` (eigenvalues inside the disc missing from `found`,
/// minus found values inside that are not eigenvalues); `None` when the sampling cannot
/// resolve it (an eigenvalue on the circle).
///
/// The step adapts: a step is accepted when arg g changes by at most [`MAX_PHASE_STEP`] and
/// ln|g| by at most [`MAX_MODULUS_STEP`], or when both changes stay within those limits of
/// the rates extrapolated from the last accepted steps (g smooth: the unfound eigenvalues
/// beyond the circle turn its phase by radians, but smoothly) and the phase change is at
/// most π/2 (far from the π at which a winding could hide); after an accepted step the next
/// one doubles, after a rejected one it halves (down to π/8 · 2⁻¹⁶).
pub(crate) fn missing_inside(
    pencil: &BandedPencil,
    radius: f64,
    found: &[Complex64],
) -> Option<Count> {
    let pi = std::f64::consts::PI;
    let mut lu = pencil.workspace();
    let mut trace = ContourTrace::default();
    let mut t0 = 0.0;
    let mut g0 = log_g(pencil, &mut lu, radius, t0, found)?;
    let first = pi / INITIAL_STEPS as f64;
    let shortest = first / (1u64 << MAX_DEPTH) as f64;
    let mut h = first;
    // (midpoint, d arg g / dt, d ln|g| / dt) of the last two accepted steps.
    let mut rates: Vec<(f64, f64, f64)> = Vec::with_capacity(2);
    while t0 < pi {
        let t1 = if t0 + h >= pi * (1.0 - 1e-12) {
            pi
        } else {
            t0 + h
        };
        let step = t1 - t0;
        let g1 = log_g(pencil, &mut lu, radius, t1, found)?;
        let dphase = principal(g1.im - g0.im);
        let dmod = g1.re - g0.re;
        let small = dphase.abs() <= MAX_PHASE_STEP && dmod.abs() <= MAX_MODULUS_STEP;
        let predicted = predict(&rates, t0 + 0.5 * step)
            .is_some_and(|(p, m)| consistent((dphase, dmod), (p * step, m * step)));
        if small || predicted {
            trace.steps.push((t1, dphase, dmod));
            if rates.len() == 2 {
                rates.remove(0);
            }
            rates.push((t0 + 0.5 * step, dphase / step, dmod / step));
            t0 = t1;
            g0 = g1;
            h = 2.0 * step;
        } else {
            if step <= shortest {
                return None;
            }
            h = 0.5 * step;
        }
    }
    trace.count()
}

/// Whether a step's changes `(arg, ln|.|)` agree with the predicted ones: within
/// [`MAX_PHASE_STEP`] and [`MAX_MODULUS_STEP`], and the phase change at most π/2.
fn consistent((dphase, dmod): (f64, f64), (p, m): (f64, f64)) -> bool {
    dphase.abs() <= 0.5 * std::f64::consts::PI
        && (dphase - p).abs() <= MAX_PHASE_STEP
        && (dmod - m).abs() <= MAX_MODULUS_STEP
}

/// [`missing_inside`] at the samples of a neighbouring speed's count (`previous`): each
/// step is accepted when its changes agree with that count's changes over the same step (the
/// same rule as for extrapolated rates; the neighbour's are a closer prediction). At the first
/// step that does not, the adaptive count decides.
pub(crate) fn missing_inside_along(
    pencil: &BandedPencil,
    radius: f64,
    found: &[Complex64],
    previous: &ContourTrace,
) -> Option<Count> {
    let mut lu = pencil.workspace();
    let mut trace = ContourTrace::default();
    let mut g0 = log_g(pencil, &mut lu, radius, 0.0, found)?;
    for &(t1, p, m) in &previous.steps {
        let Some(g1) = log_g(pencil, &mut lu, radius, t1, found) else {
            return missing_inside(pencil, radius, found);
        };
        let (dphase, dmod) = (principal(g1.im - g0.im), g1.re - g0.re);
        if !consistent((dphase, dmod), (p, m)) {
            return missing_inside(pencil, radius, found);
        }
        trace.steps.push((t1, dphase, dmod));
        g0 = g1;
    }
    match trace.count() {
        Some(count) => Some(count),
        None => missing_inside(pencil, radius, found),
    }
}

impl ContourTrace {
    /// The winding of the sampled half circle (`None`: not a whole number, or the samples do
    /// not reach π).
    fn count(self) -> Option<Count> {
        let pi = std::f64::consts::PI;
        if self.steps.last().is_none_or(|s| s.0 < pi) {
            return None;
        }
        let total: f64 = self.steps.iter().map(|s| s.1).sum();
        // Full-circle winding = 2 · (half-circle change) / 2π.
        let winding = total / pi;
        let rounded = winding.round();
        if (winding - rounded).abs() > 0.05 {
            return None;
        }
        Some(Count {
            missing: rounded as i64,
            trace: self,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::eigen::Band;
    use crate::state_space::SystemMatrices;
    use nalgebra::DMatrix;

    /// `λ² + c λ + k_i` on the diagonal: eigenvalues `(−c ± √(c² − 4k_i)) / 2`.
    fn diagonal(k: &[f64], c: f64) -> SystemMatrices {
        let n = k.len();
        SystemMatrices {
            mass: DMatrix::identity(n, n),
            damping: DMatrix::from_diagonal_element(n, n, c),
            gyroscopic: DMatrix::zeros(n, n),
            stiffness: DMatrix::from_fn(n, n, |i, j| if i == j { k[i] } else { 0.0 }),
        }
    }

    fn eigenvalues(k: &[f64], c: f64) -> Vec<Complex64> {
        k.iter()
            .flat_map(|&k| {
                let d = Complex64::new(c * c - 4.0 * k, 0.0).sqrt();
                [(-c + d) / 2.0, (-c - d) / 2.0]
            })
            .collect()
    }

    fn pencil(m: &SystemMatrices) -> BandedPencil {
        BandedPencil::new(m, 0.0, Band { lower: 0, upper: 0 })
    }

    /// The replayed count agrees with the adaptive one when nothing crossed the circle, and
    /// still sees an eigenvalue that entered it between the two pencils (a neighbour's
    /// samples must not hide it).
    #[test]
    fn a_replayed_count_sees_what_the_adaptive_one_sees() {
        let (c, radius) = (0.05, 3.5);
        let k = [1.0, 4.0, 9.0, 16.0, 25.0, 40.0];
        let found = |k: &[f64]| -> Vec<Complex64> {
            eigenvalues(k, c)
                .into_iter()
                .filter(|l| l.norm() < radius)
                .collect()
        };
        let base = pencil(&diagonal(&k, c));
        let first = missing_inside(&base, radius, &found(&k)).expect("resolved");
        assert_eq!(first.missing, 0);
        assert!(first.trace.steps.len() >= 2);
        // Moved a little: every eigenvalue stays on its side; the replay counts none missing.
        let near = [1.0, 4.02, 9.05, 16.1, 25.0, 40.0];
        let moved = pencil(&diagonal(&near, c));
        let replay = missing_inside_along(&moved, radius, &found(&near), &first.trace);
        assert_eq!(replay.map(|r| r.missing), Some(0));
        // One pair crosses into the disc (16 → 11.2: |λ| ≈ 3.35) and is not among the found:
        // two missing, from the replay or from the adaptive count it falls back to.
        let crossed = [1.0, 4.0, 9.0, 11.2, 25.0, 40.0];
        let entered = pencil(&diagonal(&crossed, c));
        let count = missing_inside_along(&entered, radius, &found(&k), &first.trace);
        assert_eq!(count.map(|r| r.missing), Some(2));
        let adaptive = missing_inside(&entered, radius, &found(&k));
        assert_eq!(adaptive.map(|r| r.missing), Some(2));
        // A found value that is not an eigenvalue (the pair at 3i moved to 3.9i, outside)
        // counts −2 in either count.
        let left = [1.0, 4.0, 15.2, 16.0, 25.0, 40.0];
        let out = pencil(&diagonal(&left, c));
        let count = missing_inside_along(&out, radius, &found(&k), &first.trace);
        assert_eq!(count.map(|r| r.missing), Some(-2));
    }
}
