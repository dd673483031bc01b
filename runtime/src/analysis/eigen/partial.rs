//! Partial eigen-solutions of large banded models: every eigenvalue of
//! `P(λ) = λ²M + λ(C_b + ΩG) + K` inside the disc `|λ| < R` of the window, with proof that
//! none is missed.
//!
//! 1. Shift-invert Krylov–Schur ([`krylov`](super::krylov)) around a real shift σ = −ρ < 0
//!    (the eigenvalues nearest to it are, for light damping, those of lowest |ω|): the
//!    Ritz pairs nearest the shift.
//! 2. Each Ritz pair refined on the n × n pencil by Rayleigh-quotient inverse iteration
//!    ([`refine`]), its left vector from the transposed solve, and its error bound.
//! 3. The window's radius: the largest of the requested radius and the one that holds the
//!    lowest `min_modes` modes.
//! 4. The proof: the eigenvalues inside the disc counted by the argument principle
//!    ([`contour`](super::contour)) must equal the found ones inside; otherwise the subspace
//!    grows and the iteration runs again, and an error says so if it never agrees.
//!
//! In a sweep, a speed first tries to *continue* its neighbour's eigenpairs ([`SweepState`]):
//! each is refined on this speed's pencil (step 2 from the neighbour's vectors, at the
//! eigenvalue extrapolated from the last two speeds), and the same count (step 4) must
//! agree; any doubt (a pair that does not converge, two that merge or are not resolved from
//! each other, a complex pair reaching the real axis, a count that disagrees) falls back to
//! steps 1–4.
//!
//! A singular `P(σ)` (an eigenvalue at the shift) moves the shift. Eigenvalues at zero
//! (rigid-body motion) are found and counted like any other, but [`is_rigid_body`] keeps them
//! out of the reported modes and the verdict.

use std::sync::Arc;

use num_complex::Complex64;

use super::banded::{BandLu, BandedPencil, Products};
use super::contour::{ContourTrace, missing_inside, missing_inside_along};
use super::krylov::{KrylovSize, Ritz, ShiftInvert, krylov_schur, warm_start};
use super::{CLUSTER_TOLERANCE, EigenSolverPath, Eigenpairs, cluster_bound, same_eigenvalue};
use crate::analysis::error::AnalysisError;

/// What the partial solver is asked for.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PartialRequest {
    /// Every eigenvalue with |λ| below this (rad/s) at least.
    pub radius: f64,
    /// At least the lowest this many modes (Im λ > 0).
    pub min_modes: usize,
    /// The first run's number of wanted eigenvalues (`None`: from the request).
    pub subspace: Option<usize>,
    /// How many times the subspace may grow after the count disagrees.
    pub enlargements: usize,
}

/// The result: the window's eigenpairs and how they were proved complete.
pub(crate) struct PartialEigen {
    /// Modes (Im λ > 0) and real eigenvalues inside the window, rigid-body ones left out.
    pub pairs: Eigenpairs,
    /// The window radius R (rad/s): every eigenvalue with |λ| < R is in `pairs` or rigid.
    pub radius: f64,
    /// Eigenvalues inside |λ| < R counted by the argument principle (conjugates included).
    pub counted: usize,
    /// Of those, eigenvalues at zero (rigid-body), left out of `pairs`.
    pub rigid_body: usize,
    /// Those eigenvalues (conjugates included), ascending by real part.
    pub rigid_body_values: Vec<Complex64>,
    /// The final shift σ (1/s).
    pub shift: f64,
    /// What a neighbouring speed continues from (see [`partial_eigenpairs`]).
    pub next: SweepState,
    /// Krylov runs made (0: the neighbouring speed's pairs were continued).
    pub krylov_runs: usize,
}

/// What one speed of a sweep hands to the next: its refined eigenpairs (the window's and the
/// first mode beyond it), to be continued, and what a Krylov run started from them needs.
#[derive(Debug, Clone, Default)]
pub(crate) struct SweepState {
    /// The speed Ω (rad/s) of the pairs.
    speed: f64,
    /// Refined eigenpairs, Im λ ≥ 0 (real ones included, rigid-body ones not).
    pairs: Vec<Carried>,
    /// The rigid-body eigenvalues counted (conjugates included).
    rigid: Vec<Complex64>,
    /// Eigenvalue estimates beyond the carried pairs (conjugates included): only to deflate
    /// the count (those still outside its circle wind nothing, and keep its function smooth).
    outside: Vec<Complex64>,
    /// The samples of the count, replayed by the next speed's.
    trace: ContourTrace,
    /// The shift σ of the last Krylov run.
    shift: f64,
    /// The velocity scale of the last Krylov run's operator.
    scale: f64,
}

/// A refined eigenpair as a neighbouring speed continues it.
#[derive(Debug, Clone)]
struct Carried {
    lambda: Complex64,
    /// The right vector x (`P(λ)x = 0`).
    shape: Vec<Complex64>,
    /// The left vector y (`yᵀP(λ) = 0`).
    left: Vec<Complex64>,
    /// dλ/dΩ from this speed and the one it was continued from (`None` after a Krylov run):
    /// the next speed starts at `λ + (dλ/dΩ) ΔΩ`, whose error is second order in ΔΩ.
    drift: Option<Complex64>,
}

/// A speed's [`SweepState`], kept with its modal analysis for the analyses that continue
/// from that speed (critical speeds, the stability onset). Equal to any other: it records how
/// the modes were found, not what they are.
#[derive(Clone, Default)]
pub(crate) struct Continuation(pub(crate) Option<Arc<SweepState>>);

impl PartialEq for Continuation {
    fn eq(&self, _: &Continuation) -> bool {
        true
    }
}

impl std::fmt::Debug for Continuation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.is_some() {
            "Continuation(..)"
        } else {
            "Continuation(None)"
        })
    }
}

impl SweepState {
    /// The Krylov start vector built from the pairs (empty without pairs).
    fn start(&self) -> Vec<f64> {
        warm_start(
            self.pairs.iter().map(|r| (r.lambda, &r.shape[..])),
            self.scale,
        )
    }
}

/// The rigid-body tolerance of a model: |λ| below `1e-7 √(‖K‖/‖M‖)` counts as zero (the
/// eigenvalues of a free rotor's rigid-body motion are defective and come out of any solver
/// as ~√ε times the model's frequency scale).
pub(crate) fn rigid_body_tolerance(pencil: &BandedPencil) -> f64 {
    let [m, _, k] = pencil.norms;
    if m > 0.0 && k > 0.0 {
        1e-7 * (k / m).sqrt()
    } else {
        0.0
    }
}

/// Whether λ is a rigid-body (zero) eigenvalue: outside the window's modes and verdict. The
/// one place the partial path decides it (to be unified with the dense path's rigid-body
/// reporting).
pub(crate) fn is_rigid_body(lambda: Complex64, tolerance: f64) -> bool {
    lambda.norm() <= tolerance
}

/// An eigenvalue and vectors refined on the pencil.
struct Refined {
    lambda: Complex64,
    shape: Vec<Complex64>,
    /// The left vector (unit).
    left: Vec<Complex64>,
    /// dλ/dΩ, when continued from a neighbouring speed (see [`Carried::drift`]).
    drift: Option<Complex64>,
    bound: f64,
    /// The first-order effect of the vectors' own errors on λ, `‖P(λ)x‖ / |yᵀP'(λ)x|` (the
    /// bound without its rounding term, which for a large model is orders of magnitude
    /// above the actual error).
    residual_bound: f64,
    /// The backward error `‖P(λ)x‖ / ((|λ|²‖M‖ + |λ|‖C‖ + ‖K‖)‖x‖)`.
    backward: f64,
}

/// Every eigenvalue inside the window of `request`, proved complete. `warm`: a neighbouring
/// speed's [`PartialEigen::next`], continued when the count agrees, else the start vector of
/// the first Krylov run (later runs, after the count disagreed, start from the previous run's
/// Ritz vectors): it changes how fast the solution is found, not what is accepted (the same
/// refinement and count decide).
pub(crate) fn partial_eigenpairs(
    pencil: &BandedPencil,
    speed: f64,
    request: PartialRequest,
    warm: Option<&SweepState>,
) -> Result<PartialEigen, AnalysisError> {
    let dim = 2 * pencil.n;
    let rigid = rigid_body_tolerance(pencil);
    if dim == 0 {
        return Ok(assemble(Vec::new(), Vec::new(), request.radius, rigid, 0.0));
    }
    if let Some(state) = warm.filter(|s| !s.pairs.is_empty())
        && let Some(out) = continued(pencil, (speed, request), state, rigid)
    {
        return Ok(out);
    }
    let mut rho = initial_rho(pencil, request.radius);
    let mut wanted = request
        .subspace
        .unwrap_or((2 * request.min_modes + 4).max(24))
        .clamp(1, dim);
    let mut last = String::from("no run");
    // The start of the next run when this one found too few modes (its Ritz vectors: the
    // next run is larger and converges from them; the count still decides).
    let mut carried: Option<Vec<f64>> = None;
    for attempt in 0..=request.enlargements {
        let scale = request.radius.max(rho);
        let op = shift_invert(pencil, &mut rho, scale, speed)?;
        let size = KrylovSize {
            wanted,
            // The lowest `min_modes` and the next (the window's radius is half-way to it).
            pairs: request.min_modes + 1,
            basis: (wanted + (wanted / 2).max(24)).min(dim),
            restarts: 40,
        };
        let start = match attempt {
            0 => warm.map(SweepState::start),
            _ => carried.take(),
        };
        let ritz = krylov_schur(&op, size, start.as_deref());
        // The window from the Ritz values; only the pairs that can fall inside are refined.
        let estimate = window_radius_of(ritz.iter().map(|r| r.lambda), rigid, request);
        let reach = estimate.map_or(f64::INFINITY, |r| carry_reach(&ritz, r, rigid, request));
        let (found, refined) = refine_all(pencil, &Seed::at_ritz(&ritz), (rigid, reach));
        let radius = match estimate {
            Some(r) => r,
            None if wanted >= dim => return Err(too_few_modes(speed, request)),
            None => {
                last = format!(
                    "{} eigenvalues found, {} modes asked for",
                    found.len(),
                    request.min_modes
                );
                wanted = enlarged_for_modes(&ritz, rigid, request, wanted).min(dim);
                carried = Some(warm_start(
                    ritz.iter().map(|r| (r.lambda, &r.shape[..])),
                    scale,
                ));
                continue;
            }
        };
        let radius = off_found(radius, &found);
        let inside = found.iter().filter(|l| l.norm() < radius).count();
        match missing_inside(pencil, radius, &found).map(|c| (c.missing, c.trace)) {
            Some((0, trace)) => {
                let pairs = carried_pairs(&refined, radius, request);
                let next = SweepState {
                    speed,
                    trace,
                    outside: beyond(&found, &pairs, radius),
                    pairs,
                    rigid: Vec::new(),
                    shift: op.sigma(),
                    scale,
                };
                let mut out = proved(refined, found, radius, rigid, next);
                out.krylov_runs = attempt + 1;
                return Ok(out);
            }
            Some((missing, _)) => {
                last = format!(
                    "the contour |λ| = {radius} rad/s counts {} eigenvalues inside, the Krylov \
                     iteration found {inside}",
                    inside as i64 + missing
                );
            }
            None => last = format!("the contour |λ| = {radius} rad/s could not be resolved"),
        }
        if wanted >= dim {
            break;
        }
        wanted = grow(wanted, dim);
    }
    Err(not_proved(speed, &last))
}

/// The error of a window that no run proved complete (`last`: why the last run did not).
fn not_proved(speed: f64, last: &str) -> AnalysisError {
    AnalysisError::EigenSolver {
        speed,
        reason: format!(
            "the partial eigen-solver could not prove its window complete ({last}); use the \
             dense solver (--all-modes)"
        ),
    }
}

/// The error of a model with fewer modes than `request`'s window needs.
fn too_few_modes(speed: f64, request: PartialRequest) -> AnalysisError {
    AnalysisError::EigenSolver {
        speed,
        reason: format!(
            "the model has fewer than {} modes; ask for fewer (--modes)",
            request.min_modes + 1
        ),
    }
}

/// Continues a neighbouring speed's eigenpairs (`state`) on this speed's pencil: each pair
/// refined from its vector, every one converged and distinct, no complex pair near the real
/// axis, and the count inside the window equal to the found ones; `None` (a Krylov run
/// decides) otherwise.
fn continued(
    pencil: &BandedPencil,
    (speed, request): (f64, PartialRequest),
    state: &SweepState,
    rigid: f64,
) -> Option<PartialEigen> {
    let step = speed - state.speed;
    let seeds: Vec<Seed<'_>> = state
        .pairs
        .iter()
        .map(|p| {
            let (lambda, start) = match p.drift {
                Some(d) => (p.lambda + d * step, Start::Given),
                None => (p.lambda, Start::Rayleigh),
            };
            Seed {
                lambda,
                shape: &p.shape,
                left: Some(&p.left),
                start,
            }
        })
        .collect();
    let (mut found, mut refined) = refine_all(pencil, &seeds, (rigid, f64::INFINITY));
    let trusted = refined.len() == state.pairs.len()
        && refined.iter().zip(&state.pairs).all(|(r, p)| {
            r.backward <= CONTINUE_TOLERANCE
                && !is_rigid_body(r.lambda, rigid)
                && (p.lambda.im == 0.0 || r.lambda.im > NEAR_REAL * r.lambda.norm())
        });
    if !trusted || !separated(&refined) {
        return None;
    }
    for (r, p) in refined.iter_mut().zip(&state.pairs) {
        let drift = (r.lambda - p.lambda) / step;
        r.drift = if drift.is_finite() {
            Some(drift)
        } else {
            p.drift
        };
    }
    found.extend_from_slice(&state.rigid);
    let estimate = window_radius_of(refined.iter().map(|r| r.lambda), rigid, request)?;
    let radius = off_found(estimate, &found);
    // The estimates beyond the circle join the count's deflation (not the found ones: one
    // inside the circle would stand for an eigenvalue that was not refined).
    let mut deflated = found.clone();
    deflated.extend(
        state
            .outside
            .iter()
            .filter(|l| l.norm() > radius * (1.0 + 1e-3)),
    );
    let count = missing_inside_along(pencil, radius, &deflated, &state.trace)?;
    if count.missing != 0 {
        return None;
    }
    let next = SweepState {
        speed,
        trace: count.trace,
        pairs: carried_pairs(&refined, radius, request),
        rigid: Vec::new(),
        outside: state.outside.clone(),
        shift: state.shift,
        scale: state.scale,
    };
    Some(proved(refined, found, radius, rigid, next))
}

/// Whether every refined pair is resolved from the others: its residual bound at most
/// [`SEPARATION`] of the distance to each other eigenvalue (conjugates included) that is not
/// numerically the same one. A vector continued from a repeated eigenvalue (an isotropic
/// rotor at rest) is any mix of the two that split at the next speed; its iteration stalls
/// there with a small residual, and its value lies between them with a residual bound of the
/// order of their split.
fn separated(refined: &[Refined]) -> bool {
    refined.iter().enumerate().all(|(i, a)| {
        let near = CLUSTER_TOLERANCE * a.lambda.norm();
        refined.iter().enumerate().all(|(j, b)| {
            [(i != j).then_some(b.lambda), Some(b.lambda.conj())]
                .into_iter()
                .flatten()
                .all(|l| {
                    same_eigenvalue(l, a.lambda, near)
                        || a.residual_bound <= SEPARATION * (l - a.lambda).norm()
                })
        })
    })
}

/// The largest residual bound of a continued pair, relative to the distance to the nearest
/// other eigenvalue (see [`separated`]).
const SEPARATION: f64 = 0.25;

/// The result of a window proved complete, with what the next speed continues from (`next`,
/// its rigid-body values taken from `found`).
fn proved(
    refined: Vec<Refined>,
    found: Vec<Complex64>,
    radius: f64,
    rigid: f64,
    mut next: SweepState,
) -> PartialEigen {
    next.rigid = found
        .iter()
        .copied()
        .filter(|l| is_rigid_body(*l, rigid))
        .collect();
    let mut out = assemble(refined, found, radius, rigid, next.shift);
    out.next = next;
    out
}

/// The next run's wanted count when this one found too few modes (overdamped, real
/// eigenvalues took slots): two more per missing mode, and a margin.
fn enlarged_for_modes(ritz: &[Ritz], rigid: f64, request: PartialRequest, wanted: usize) -> usize {
    let modes = ritz
        .iter()
        .filter(|r| r.lambda.im > 0.0 && !is_rigid_body(r.lambda, rigid))
        .count();
    let deficit = (request.min_modes + 1).saturating_sub(modes);
    wanted + 2 * deficit + 8
}

/// Backward error under which a continued pair counts as converged (a continued pair that
/// stops short of it is not trusted in the count: a Krylov run decides).
const CONTINUE_TOLERANCE: f64 = 1e-11;

/// |Im λ| / |λ| under which a continued complex pair may be turning into two real
/// eigenvalues (both of which its one vector cannot stand for): a Krylov run decides.
const NEAR_REAL: f64 = 1e-6;

/// The reach of the refinement: every Ritz pair inside the window (`estimate`, widened by
/// 1 %) and, when the window holds the lowest `min_modes` modes, the next mode beyond it
/// (the neighbouring speed's window needs it).
fn carry_reach(ritz: &[Ritz], estimate: f64, rigid: f64, request: PartialRequest) -> f64 {
    let inside = 1.01 * estimate;
    if request.min_modes == 0 {
        return inside;
    }
    ritz.iter()
        .filter(|r| r.lambda.im > 0.0 && !is_rigid_body(r.lambda, rigid))
        .map(|r| r.lambda.norm())
        .filter(|&l| l >= estimate)
        .fold(None, |a: Option<f64>, l| Some(a.map_or(l, |a| a.min(l))))
        .map_or(inside, |next| inside.max(1.01 * next))
}

/// The found eigenvalues beyond `radius` that `pairs` do not hold (conjugates included).
fn beyond(found: &[Complex64], pairs: &[Carried], radius: f64) -> Vec<Complex64> {
    let farthest = pairs.iter().map(|p| p.lambda.norm()).fold(radius, f64::max);
    found
        .iter()
        .copied()
        .filter(|l| l.norm() > farthest * (1.0 + 1e-9))
        .collect()
}

/// The refined pairs a neighbouring speed continues: those inside `radius` and the first
/// mode beyond it when the window holds the lowest `min_modes` modes.
fn carried_pairs(refined: &[Refined], radius: f64, request: PartialRequest) -> Vec<Carried> {
    let next = if request.min_modes > 0 {
        refined
            .iter()
            .filter(|r| r.lambda.im > 0.0 && r.lambda.norm() >= radius)
            .map(|r| r.lambda.norm())
            .fold(f64::INFINITY, f64::min)
    } else {
        0.0
    };
    refined
        .iter()
        .filter(|r| r.lambda.norm() < radius || r.lambda.norm() <= next)
        .map(|r| Carried {
            lambda: r.lambda,
            shape: r.shape.clone(),
            left: r.left.clone(),
            drift: r.drift,
        })
        .collect()
}

fn grow(wanted: usize, dim: usize) -> usize {
    (wanted * 3 / 2 + 8).min(dim)
}

/// ρ of the shift σ = −ρ: 0.3 × the window's radius, or without one, 1e-4 × the smallest
/// `√(K_ii/M_ii)` (an upper bound of the lowest undamped frequency: a shift below the
/// spectrum orders the lowest modes best and converges fastest).
fn initial_rho(pencil: &BandedPencil, radius: f64) -> f64 {
    if radius > 0.0 {
        return 0.3 * radius;
    }
    let min = pencil
        .diagonals()
        .filter(|(m, k)| *m > 0.0 && *k > 0.0)
        .map(|(m, k)| (k / m).sqrt())
        .fold(f64::INFINITY, f64::min);
    if min.is_finite() { 1e-4 * min } else { 1.0 }
}

/// Factors `P(−ρ)`, moving ρ while the pencil is singular there (an eigenvalue at the shift).
fn shift_invert<'a>(
    pencil: &'a BandedPencil,
    rho: &mut f64,
    scale: f64,
    speed: f64,
) -> Result<ShiftInvert<'a>, AnalysisError> {
    for step in 0..12 {
        if let Ok(op) = ShiftInvert::new(pencil, -*rho, scale.max(f64::MIN_POSITIVE))
            && op.pivot_ratio() > 1e-13
        {
            return Ok(op);
        }
        *rho *= 1.1 + 0.05 * step as f64;
    }
    Err(AnalysisError::EigenSolver {
        speed,
        reason: "the pencil is singular at every shift tried".into(),
    })
}

/// Refines the seeds (Ritz pairs, or a neighbouring speed's pairs) with |λ| below `reach`:
/// the found eigenvalues closed under conjugation (every one, for the count; those beyond
/// `reach` as Ritz values) and the refined non-rigid ones (Im λ ≥ 0).
fn refine_all(
    pencil: &BandedPencil,
    seeds: &[Seed<'_>],
    (rigid, reach): (f64, f64),
) -> (Vec<Complex64>, Vec<Refined>) {
    let mut found = Vec::with_capacity(2 * seeds.len());
    let mut refined: Vec<Refined> = Vec::with_capacity(seeds.len());
    let mut work = RefineWork::new(pencil);
    for (index, r) in seeds.iter().enumerate() {
        let real = r.lambda.im == 0.0;
        if is_rigid_body(r.lambda, rigid) || r.lambda.norm() >= reach {
            found.push(r.lambda);
            if !real {
                found.push(r.lambda.conj());
            }
            continue;
        }
        // The distance to the nearest other eigenvalue (conjugates included).
        let gap = seeds
            .iter()
            .enumerate()
            .flat_map(|(j, s)| {
                let own = j == index;
                [
                    (!own).then_some(s.lambda),
                    (!real).then_some(s.lambda.conj()),
                ]
            })
            .flatten()
            .map(|l| (l - r.lambda).norm())
            .fold(f64::INFINITY, f64::min);
        let Some(mut x) = refine(pencil, r, real, gap, &mut work) else {
            continue;
        };
        // Numerically equal eigenvalues: a vector independent of the earlier ones.
        let near = CLUSTER_TOLERANCE * x.lambda.norm();
        let earlier: Vec<&Vec<Complex64>> = refined
            .iter()
            .filter(|e| same_eigenvalue(e.lambda, x.lambda, near))
            .map(|e| &e.shape)
            .collect();
        if !earlier.is_empty() {
            if !independent(&mut x.shape, &earlier) {
                continue;
            }
            x.bound = cluster_bound(x.lambda, Some(x.bound)).unwrap_or(x.bound);
        }
        found.push(x.lambda);
        if !real {
            found.push(x.lambda.conj());
        }
        refined.push(x);
    }
    (found, refined)
}

/// Gram–Schmidt of `v` against `earlier`; false if nothing independent is left.
fn independent(v: &mut [Complex64], earlier: &[&Vec<Complex64>]) -> bool {
    let norm = |v: &[Complex64]| v.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
    let before = norm(v);
    for _ in 0..2 {
        for u in earlier {
            let uu: f64 = u.iter().map(|c| c.norm_sqr()).sum();
            if uu == 0.0 {
                continue;
            }
            let d: Complex64 = u.iter().zip(v.iter()).map(|(a, b)| a.conj() * b).sum();
            let f = d / uu;
            v.iter_mut().zip(u.iter()).for_each(|(x, a)| *x -= f * a);
        }
    }
    norm(v) > 1e-6 * before
}

/// The window's radius: the requested one, widened to hold the lowest `min_modes` modes
/// (half-way to the next found one) of `values` (Im λ ≥ 0 representatives); `None` when
/// fewer than `min_modes + 1` modes were found.
fn window_radius_of(
    values: impl Iterator<Item = Complex64>,
    rigid: f64,
    request: PartialRequest,
) -> Option<f64> {
    if request.min_modes == 0 {
        return Some(request.radius);
    }
    let mut sizes: Vec<f64> = values
        .filter(|l| l.im > 0.0 && !is_rigid_body(*l, rigid))
        .map(|l| l.norm())
        .collect();
    sizes.sort_by(f64::total_cmp);
    let k = request.min_modes;
    if sizes.len() <= k {
        return None;
    }
    Some(request.radius.max(0.5 * (sizes[k - 1] + sizes[k])))
}

/// `radius`, moved out by a little while a found eigenvalue sits on the circle.
fn off_found(mut radius: f64, found: &[Complex64]) -> f64 {
    for _ in 0..8 {
        if found
            .iter()
            .all(|l| (l.norm() - radius).abs() > 1e-6 * radius)
        {
            break;
        }
        radius *= 1.0 + 1e-4;
    }
    radius
}

fn assemble(
    refined: Vec<Refined>,
    found: Vec<Complex64>,
    radius: f64,
    rigid: f64,
    shift: f64,
) -> PartialEigen {
    let counted = found.iter().filter(|l| l.norm() < radius).count();
    let mut rigid_body_values: Vec<Complex64> = found
        .iter()
        .copied()
        .filter(|l| l.norm() < radius && is_rigid_body(*l, rigid))
        .collect();
    rigid_body_values.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    let mut pairs = Eigenpairs {
        oscillatory: Vec::new(),
        error_bounds: Vec::new(),
        real: Vec::new(),
        solver: EigenSolverPath::Krylov,
    };
    for r in refined.into_iter().filter(|r| r.lambda.norm() < radius) {
        if r.lambda.im > 0.0 {
            pairs.oscillatory.push((r.lambda, r.shape));
            pairs.error_bounds.push(Some(r.bound));
        } else {
            pairs.real.push(r.lambda.re);
        }
    }
    PartialEigen {
        pairs,
        radius,
        counted,
        rigid_body: rigid_body_values.len(),
        rigid_body_values,
        shift,
        next: SweepState::default(),
        krylov_runs: 0,
    }
}

/// Rayleigh-quotient iterations at most.
const REFINE_STEPS: usize = 6;

/// The distance from λ, relative to the nearest other eigenvalue, within which [`refine`]
/// solves with its last factorization instead of factoring again.
const REUSE_LU: f64 = 1e-3;

/// Backward error `‖P(μ)x‖ / ((|μ|²‖M‖ + |μ|‖C‖ + ‖K‖)‖x‖)` at which a refined pair is
/// accepted (a few hundred units of rounding: the residual's own evaluation error is of the
/// order of the bandwidth times ε).
const BACKWARD_TOLERANCE: f64 = 1e-13;

/// The buffers of [`refine`], reused across pairs.
pub(crate) struct RefineWork {
    lu: BandLu,
    products: Products,
    t: Vec<Complex64>,
}

impl RefineWork {
    pub(crate) fn new(pencil: &BandedPencil) -> RefineWork {
        RefineWork {
            lu: pencil.workspace(),
            products: Products::default(),
            t: Vec::with_capacity(pencil.n),
        }
    }
}

/// Where [`refine`] starts its iteration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Start {
    /// At the given eigenvalue: a Ritz value, accurate but not to rounding (an inverse
    /// iteration there keeps two vectors of a double eigenvalue apart, which one at the
    /// eigenvalue to rounding would not).
    Given,
    /// At the Rayleigh quotient of the given vector on this pencil: a neighbouring speed's
    /// pair, continued from its vector.
    Rayleigh,
}

/// What [`refine`] starts from.
struct Seed<'a> {
    /// The eigenvalue estimate (a Ritz value, or a neighbouring speed's extrapolated).
    lambda: Complex64,
    /// The right vector estimate.
    shape: &'a [Complex64],
    /// The left vector estimate (a neighbouring speed's), if any; else the right vector.
    left: Option<&'a [Complex64]>,
    /// Where the iteration starts.
    start: Start,
}

impl Seed<'_> {
    /// Seeds at the Ritz pairs of a Krylov run (no left vectors).
    fn at_ritz(ritz: &[Ritz]) -> Vec<Seed<'_>> {
        ritz.iter()
            .map(|r| Seed {
                lambda: r.lambda,
                shape: &r.shape,
                left: None,
                start: Start::Given,
            })
            .collect()
    }
}

/// Refines a Ritz pair on the pencil (from `start`): inverse iteration
/// `x ← P(λ)⁻¹P'(λ)x` (factoring again only when λ moved by more than [`REUSE_LU`] of `gap`,
/// the distance to the nearest other eigenvalue) alternating with the one-sided Rayleigh
/// quotient (the root nearest λ of `xᴴP(μ)x = 0`) until the backward error reaches
/// [`BACKWARD_TOLERANCE`] or stops falling (one factorization for a converged Ritz pair);
/// then the left vector y by the transposed solve (`gap` decides whether the last
/// factorization is close enough to λ for it), the two-sided quotient (the root of
/// `yᵀP(μ)x = 0`) where it stays within the error bound, and the bound
/// `(‖P(λ)x‖ + 2nε(|λ|²‖M‖ + |λ|‖C‖ + ‖K‖)‖x‖)·‖y‖ / |yᵀP'(λ)x|` (first order: backward
/// error times condition), at most |λ|.
fn refine(
    pencil: &BandedPencil,
    seed: &Seed<'_>,
    real: bool,
    gap: f64,
    work: &mut RefineWork,
) -> Option<Refined> {
    let one = Complex64::new(1.0, 0.0);
    let lambda0 = seed.lambda;
    let mut x = unit(seed.shape.to_vec())?;
    let mut lambda = lambda0;
    // `work.products` holds M x, C x, K x of the current x throughout.
    pencil.products(&x, &mut work.products);
    if seed.start == Start::Rayleigh {
        let mu = rayleigh(&work.products, &x, lambda0).unwrap_or(lambda0);
        lambda = if real { Complex64::new(mu.re, 0.0) } else { mu };
    }
    let mut last_residual = f64::INFINITY;
    let mut factored: Option<Complex64> = None;
    // Within this distance of λ the last factorization serves the next step (each solve
    // then gains three digits on the nearest other eigenvalue).
    let reuse = REUSE_LU * gap.min(lambda.norm());
    for _ in 0..REFINE_STEPS {
        if factored.is_none_or(|at| (lambda - at).norm() > reuse) {
            if pencil.factor_into(lambda, &mut work.lu).is_err() {
                pencil
                    .factor_into(lambda * (1.0 + 1e-13), &mut work.lu)
                    .ok()?;
            }
            factored = Some(lambda);
        }
        work.products
            .combine([2.0 * lambda, one, zero()], &mut work.t);
        work.lu.solve(&mut work.t);
        x = unit(std::mem::take(&mut work.t))?;
        pencil.products(&x, &mut work.products);
        let mu = rayleigh(&work.products, &x, lambda)?;
        lambda = if real { Complex64::new(mu.re, 0.0) } else { mu };
        work.products
            .combine([lambda * lambda, lambda, one], &mut work.t);
        let residual = norm(&work.t);
        if residual <= BACKWARD_TOLERANCE * pencil.scale_at(lambda)
            || residual > 0.5 * last_residual
        {
            last_residual = residual;
            break;
        }
        last_residual = residual;
    }
    // Left vector: transposed inverse iteration from the neighbouring speed's (or from x),
    // with the last factorization when its point is within REUSE_LU of the gap from λ (each
    // step damps a neighbour by shift error / gap; enough steps for 1e-12), otherwise at λ.
    let mut lu_at = factored?;
    if (lambda - lu_at).norm() > REUSE_LU * gap {
        pencil.factor_into(lambda, &mut work.lu).ok()?;
        lu_at = lambda;
    }
    let mut y = unit(seed.left.unwrap_or(&x).to_vec())?;
    for _ in 0..left_steps((lambda - lu_at).norm() / gap) {
        pencil.derivative_transposed(lu_at, &y, &mut work.t);
        work.lu.solve_transposed(&mut work.t);
        y = unit(std::mem::take(&mut work.t))?;
    }
    // `work.products` holds M x, C x, K x of the final x.
    work.products
        .combine([2.0 * lambda, one, zero()], &mut work.t);
    let den: Complex64 = y.iter().zip(&work.t).map(|(a, b)| a * b).sum();
    let bound = error_bound(pencil, lambda, last_residual, den);
    // The two-sided quotient (the root nearest λ of yᵀP(μ)x = 0): second order in the two
    // vectors' errors where the one-sided one is first order for a non-normal pencil. Taken
    // when it stays within the first-order bound of λ.
    let bilinear = |v: &[Complex64]| y.iter().zip(v).map(|(a, b)| a * b).sum::<Complex64>();
    let p = &work.products;
    if let Some(mu) = nearest_root([bilinear(&p.m), bilinear(&p.c), bilinear(&p.k)], lambda) {
        let mu = if real { Complex64::new(mu.re, 0.0) } else { mu };
        if (mu - lambda).norm() <= bound {
            work.products.combine([mu * mu, mu, one], &mut work.t);
            lambda = mu;
            last_residual = norm(&work.t);
        }
    }
    Some(Refined {
        lambda,
        shape: x,
        left: y,
        drift: None,
        bound: error_bound(pencil, lambda, last_residual, den),
        residual_bound: last_residual / den.norm(),
        backward: last_residual / pencil.scale_at(lambda),
    })
}

/// Transposed inverse-iteration steps that damp a neighbouring eigenvalue's part by 1e-12 at
/// a shift whose distance to λ is `ratio` of the gap to that neighbour: 2 to 4, also from a
/// neighbouring speed's left vector (one step fewer left errors of 1e-7 relative in the
/// two-sided quotients of `chain:250`).
fn left_steps(ratio: f64) -> usize {
    if ratio <= 1e-6 {
        2
    } else if ratio <= 1e-4 {
        3
    } else {
        4
    }
}

/// `(‖P(λ)x‖ + 2nε(|λ|²‖M‖ + |λ|‖C‖ + ‖K‖)) / |yᵀP'(λ)x|` for unit x and y (`den` the
/// denominator), at most |λ|.
fn error_bound(pencil: &BandedPencil, lambda: Complex64, residual: f64, den: Complex64) -> f64 {
    let rounding = (2 * pencil.n) as f64 * f64::EPSILON * pencil.scale_at(lambda);
    let bound = (residual + rounding) / den.norm();
    if bound.is_finite() {
        bound.min(lambda.norm())
    } else {
        lambda.norm()
    }
}

fn zero() -> Complex64 {
    Complex64::new(0.0, 0.0)
}

fn norm(v: &[Complex64]) -> f64 {
    v.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt()
}

/// `v / ‖v‖`, `None` for a zero or non-finite vector.
fn unit(mut v: Vec<Complex64>) -> Option<Vec<Complex64>> {
    let norm = norm(&v);
    if !(norm > 0.0 && norm.is_finite()) {
        return None;
    }
    let inv = 1.0 / norm;
    v.iter_mut().for_each(|c| *c *= inv);
    Some(v)
}

/// The one-sided Rayleigh quotient: the root nearest `near` of `xᴴP(μ)x = 0` (`p`: the
/// products of x).
fn rayleigh(p: &Products, x: &[Complex64], near: Complex64) -> Option<Complex64> {
    let form = |v: &[Complex64]| {
        x.iter()
            .zip(v)
            .map(|(a, b)| a.conj() * b)
            .sum::<Complex64>()
    };
    nearest_root([form(&p.m), form(&p.c), form(&p.k)], near)
}

/// The root nearest `near` of `a μ² + b μ + c = 0` (`[a, b, c]`), `None` if not finite.
fn nearest_root([a, b, c]: [Complex64; 3], near: Complex64) -> Option<Complex64> {
    let root = if a.norm()
        <= 1e-14
            * (b.norm() / near.norm().max(f64::MIN_POSITIVE)
                + c.norm() / near.norm_sqr().max(f64::MIN_POSITIVE))
    {
        -c / b
    } else {
        let disc = (b * b - 4.0 * a * c).sqrt();
        let r1 = (-b + disc) / (2.0 * a);
        let r2 = (-b - disc) / (2.0 * a);
        // The root far from the other, by Vieta, for accuracy.
        let (big, small) = if r1.norm() >= r2.norm() {
            (r1, r2)
        } else {
            (r2, r1)
        };
        let small = if big.norm() > 0.0 {
            c / (a * big)
        } else {
            small
        };
        if (big - near).norm() <= (small - near).norm() {
            big
        } else {
            small
        }
    };
    root.is_finite().then_some(root)
}
