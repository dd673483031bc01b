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
//! Sampling is adaptive: a step is accepted when arg g changes by less than π/8 and ln|g| by
//! less than 1; otherwise it is halved (at most [`MAX_DEPTH`] times).

use num_complex::Complex64;

use super::banded::BandedPencil;

/// Initial samples over the half circle.
const INITIAL_STEPS: usize = 8;
/// Halvings of a step at most.
const MAX_DEPTH: usize = 16;
/// Largest accepted change of arg g per step.
const MAX_PHASE_STEP: f64 = std::f64::consts::PI / 8.0;
/// Largest accepted change of ln|g| per step.
const MAX_MODULUS_STEP: f64 = 1.0;

/// `ln g(λ)` at `R e^{it}`; `None` where P(λ) is exactly singular.
fn log_g(pencil: &BandedPencil, radius: f64, t: f64, found: &[Complex64]) -> Option<Complex64> {
    let lambda = Complex64::from_polar(radius, t);
    let lu = pencil.factor(lambda).ok()?;
    let mut s = lu.log_det();
    for &l in found {
        s -= (lambda - l).ln();
    }
    Some(s)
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

/// The winding number of g on `|λ| = R` (eigenvalues inside the disc missing from `found`,
/// minus found values inside that are not eigenvalues); `None` when the sampling cannot
/// resolve it (an eigenvalue on the circle).
pub(crate) fn missing_inside(
    pencil: &BandedPencil,
    radius: f64,
    found: &[Complex64],
) -> Option<i64> {
    let pi = std::f64::consts::PI;
    let h = pi / INITIAL_STEPS as f64;
    let mut total = 0.0;
    let mut t0 = 0.0;
    let mut g0 = log_g(pencil, radius, t0, found)?;
    // Stack of (end angle, depth) still to cover from t0.
    let mut stack: Vec<(f64, usize)> = (1..=INITIAL_STEPS)
        .rev()
        .map(|k| (if k == INITIAL_STEPS { pi } else { h * k as f64 }, 0))
        .collect();
    while let Some((t1, depth)) = stack.pop() {
        let g1 = log_g(pencil, radius, t1, found)?;
        let dphase = principal(g1.im - g0.im);
        let dmod = (g1.re - g0.re).abs();
        if dphase.abs() > MAX_PHASE_STEP || dmod > MAX_MODULUS_STEP {
            if depth >= MAX_DEPTH {
                return None;
            }
            stack.push((t1, depth + 1));
            stack.push((0.5 * (t0 + t1), depth + 1));
            continue;
        }
        total += dphase;
        t0 = t1;
        g0 = g1;
    }
    // Full-circle winding = 2 · (half-circle change) / 2π.
    let winding = total / pi;
    let rounded = winding.round();
    if (winding - rounded).abs() > 0.05 {
        return None;
    }
    Some(rounded as i64)
}
