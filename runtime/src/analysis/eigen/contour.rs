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
//! Sampling is adaptive (see [`missing_inside`]).

use num_complex::Complex64;

use super::banded::{BandLu, BandedPencil};

/// Initial samples over the half circle.
const INITIAL_STEPS: usize = 8;
/// Halvings of a step at most.
const MAX_DEPTH: usize = 16;
/// Largest accepted change of arg g per step.
const MAX_PHASE_STEP: f64 = std::f64::consts::PI / 8.0;
/// Largest accepted change of ln|g| per step.
const MAX_MODULUS_STEP: f64 = 1.0;

/// `ln g(λ)` at `R e^{it}`; `None` where P(λ) is exactly singular.
fn log_g(
    pencil: &BandedPencil,
    lu: &mut BandLu,
    radius: f64,
    t: f64,
    found: &[Complex64],
) -> Option<Complex64> {
    let lambda = Complex64::from_polar(radius, t);
    pencil.factor_into(lambda, lu).ok()?;
    let mut s = lu.log_det();
    for &l in found {
        s -= (lambda - l).ln();
    }
    Some(s)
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
) -> Option<i64> {
    let pi = std::f64::consts::PI;
    let mut lu = pencil.workspace();
    let mut total = 0.0;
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
        let predicted = predict(&rates, t0 + 0.5 * step).is_some_and(|(p, m)| {
            dphase.abs() <= 0.5 * pi
                && (dphase - p * step).abs() <= MAX_PHASE_STEP
                && (dmod - m * step).abs() <= MAX_MODULUS_STEP
        });
        if small || predicted {
            total += dphase;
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
    // Full-circle winding = 2 · (half-circle change) / 2π.
    let winding = total / pi;
    let rounded = winding.round();
    if (winding - rounded).abs() > 0.05 {
        return None;
    }
    Some(rounded as i64)
}
