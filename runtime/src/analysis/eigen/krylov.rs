//! Shift-invert Krylov–Schur iteration on the linearized quadratic pencil, with only n × n
//! banded solves.
//!
//! The state matrix `A = [[0, I], [−M⁻¹K, −M⁻¹C]]` is never formed: for a real shift σ,
//! `(A − σI)⁻¹ [u; v] = [x; u + σx]` with `x = −P(σ)⁻¹ (M(v + σu) + C u)` and
//! `P(σ) = σ²M + σC + K` factored once ([`BandLu`]); M may be singular (its infinite
//! eigenvalues map to 0). The velocity half of the state is scaled by `s` (the window's size)
//! so that both halves carry similar norms. The operator is real, so the iteration runs in
//! real arithmetic and its Ritz values come in exact conjugate pairs.
//!
//! Restarts keep the invariant subspace of the wanted Ritz values of the projected matrix
//! (orthonormalized real basis of their eigenvectors: the span of the leading Schur vectors
//! of a reordered Schur form), which makes the next basis a Krylov decomposition
//! `T V = V H + v bᵀ` with a full H (Stewart's Krylov–Schur, with the Schur vectors taken as
//! any orthonormal basis of the same span).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors};
use faer::{Mat, Par};
use nalgebra::DMatrix;
use num_complex::Complex64;

use super::banded::{BandLu, BandedPencil, SingularPencil, Which};

/// `(A − σI)⁻¹` on the scaled state `[q; q̇/s]`.
pub(crate) struct ShiftInvert<'a> {
    pencil: &'a BandedPencil,
    lu: BandLu,
    sigma: f64,
    scale: f64,
}

impl<'a> ShiftInvert<'a> {
    /// Factors `P(σ)`.
    pub(crate) fn new(
        pencil: &'a BandedPencil,
        sigma: f64,
        scale: f64,
    ) -> Result<ShiftInvert<'a>, SingularPencil> {
        let lu = pencil.factor(Complex64::new(sigma, 0.0))?;
        Ok(ShiftInvert {
            pencil,
            lu,
            sigma,
            scale,
        })
    }

    /// The factorization's smallest pivot over its largest entry.
    pub(crate) fn pivot_ratio(&self) -> f64 {
        self.lu.pivot_ratio
    }

    /// The shift σ.
    pub(crate) fn sigma(&self) -> f64 {
        self.sigma
    }

    fn dim(&self) -> usize {
        2 * self.pencil.n
    }

    fn apply(&self, z: &[f64], out: &mut [f64], work: &mut OpWork) {
        let n = self.pencil.n;
        let (u, w) = z.split_at(n);
        let (s, sigma) = (self.scale, self.sigma);
        work.t.clear();
        work.t
            .extend(u.iter().zip(w).map(|(a, b)| s * b + sigma * a));
        work.mv.resize(n, 0.0);
        work.cv.resize(n, 0.0);
        self.pencil.mul_real(Which::M, &work.t, &mut work.mv);
        self.pencil.mul_real(Which::C, u, &mut work.cv);
        work.rhs.clear();
        work.rhs
            .extend(work.mv.iter().zip(&work.cv).map(|(a, b)| -(a + b)));
        self.lu.solve_real(&mut work.rhs);
        let (top, bottom) = out.split_at_mut(n);
        for i in 0..n {
            let x = work.rhs[i];
            top[i] = x;
            bottom[i] = (u[i] + sigma * x) / s;
        }
    }
}

#[derive(Default)]
struct OpWork {
    t: Vec<f64>,
    mv: Vec<f64>,
    cv: Vec<f64>,
    rhs: Vec<f64>,
}

/// A converged Ritz pair, Im λ ≥ 0 (a complex one stands for its conjugate too).
#[derive(Debug, Clone)]
pub(crate) struct Ritz {
    /// λ = σ + 1/θ.
    pub lambda: Complex64,
    /// The displacement part of the Ritz vector.
    pub shape: Vec<Complex64>,
}

/// Sizes of one Krylov run.
#[derive(Debug, Clone, Copy)]
pub(crate) struct KrylovSize {
    /// Eigenvalues wanted (the largest |θ|, counted with conjugates).
    pub wanted: usize,
    /// Complex pairs wanted among them at least: real eigenvalues that take slots widen the
    /// wanted ones, up to the basis less four ([`wanted_groups`]).
    pub pairs: usize,
    /// Basis size.
    pub basis: usize,
    /// Restarts at most.
    pub restarts: usize,
}

/// Relative residual `|bᵀy| / |θ|` under which a Ritz pair counts as converged. Each pair
/// is then refined on the pencil to full accuracy and the window's count decides whether any
/// is missing, so this only needs the Ritz values close enough for the refinement to settle
/// on the right eigenvalue (1e-9: a warm-started sweep converges one restart earlier than at
/// 1e-10).
const RITZ_TOLERANCE: f64 = 1e-9;

/// The converged Ritz pairs among the `size.wanted` eigenvalues of `op` of largest |θ| (those
/// nearest the shift); unconverged ones are left out (the caller's count decides whether the
/// run was enough). `warm`: a start vector (of the scaled state, `2n` entries), e.g. from
/// the eigenvectors of a neighbouring speed ([`warm_start`]); the fixed one without it.
#[allow(clippy::needless_range_loop)] // k indexes the residual row and the Ritz vectors
pub(crate) fn krylov_schur(
    op: &ShiftInvert<'_>,
    size: KrylovSize,
    warm: Option<&[f64]>,
) -> Vec<Ritz> {
    let dim = op.dim();
    let m = size.basis.min(dim).max(1);
    let mut basis: Vec<Vec<f64>> = Vec::with_capacity(m + 1);
    basis.push(start(dim, warm));
    let mut h = DMatrix::<f64>::zeros(m + 1, m);
    let mut work = OpWork::default();
    let mut start = 0;
    let mut ritz = Vec::new();
    for restart in 0..=size.restarts {
        extend(op, &mut basis, &mut h, start, m, &mut work);
        let hm = h.view((0, 0), (m, m)).into_owned();
        let Some(eig) = real_eig(&hm) else {
            return ritz;
        };
        let groups = sorted_groups(&eig);
        let last_row: Vec<f64> = (0..m).map(|k| h[(m, k)]).collect();
        let residual = |g: &Group| {
            let (mut r, mut nn) = (Complex64::new(0.0, 0.0), 0.0);
            for k in 0..m {
                let y = eig.vector(k, g.slot);
                r += last_row[k] * y;
                nn += y.norm_sqr();
            }
            r.norm() / nn.sqrt()
        };
        let wanted = wanted_groups(&groups, size, m);
        let converged: Vec<bool> = groups[..wanted]
            .iter()
            .map(|g| residual(g) <= RITZ_TOLERANCE * g.theta.norm())
            .collect();
        let done = converged.iter().all(|&c| c) || m == dim || restart == size.restarts;
        if done {
            ritz = groups[..wanted]
                .iter()
                .zip(&converged)
                .filter(|(_, c)| **c || m == dim)
                .map(|(g, _)| ritz_pair(op, &basis, &eig, g))
                .collect();
            return ritz;
        }
        // Keep the wanted groups and half the rest, leaving room to extend (two columns at
        // least: a kept pair must not fill the basis).
        let held = |k: usize| groups[..k].iter().map(|g| g.count).sum::<usize>();
        let slots = held(wanted).min(m);
        let mut keep = take_count(&groups, (slots + (m - slots) / 2).min(m));
        while keep > 1 && held(keep) + 2 > m {
            keep -= 1;
        }
        if held(keep) + 2 > m {
            return ritz;
        }
        start = restart_basis(&mut basis, &mut h, &eig, &groups[..keep], m);
    }
    ritz
}

/// The start vector: `warm` (normalized) plus 1e-3 × the fixed one (no direction is left
/// out entirely), or the fixed one when `warm` is missing, of the wrong size or not usable.
fn start(dim: usize, warm: Option<&[f64]>) -> Vec<f64> {
    let cold = normalized(start_vector(dim));
    let Some(w) = warm.filter(|w| w.len() == dim) else {
        return cold;
    };
    let norm = dot(w, w).sqrt();
    if !(norm > 0.0 && norm.is_finite()) {
        return cold;
    }
    normalized(
        w.iter()
            .zip(&cold)
            .map(|(a, c)| a / norm + 1e-3 * c)
            .collect(),
    )
}

/// A start vector for the iteration at a neighbouring speed: the sum of the real and
/// imaginary parts of the unit scaled state vectors `[x; λx/s]` of `pairs` (λ, the
/// displacement part x), `scale` the velocity scale s of the next run's operator.
pub(crate) fn warm_start<'a>(
    pairs: impl Iterator<Item = (Complex64, &'a [Complex64])>,
    scale: f64,
) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for (lambda, x) in pairs {
        let n = x.len();
        if out.is_empty() {
            out = vec![0.0; 2 * n];
        }
        if out.len() != 2 * n {
            continue;
        }
        let v = lambda / scale;
        let norm2: f64 = x.iter().map(|c| c.norm_sqr()).sum::<f64>() * (1.0 + v.norm_sqr());
        if !(norm2 > 0.0 && norm2.is_finite()) {
            continue;
        }
        let inv = 1.0 / norm2.sqrt();
        let (top, bottom) = out.split_at_mut(n);
        for ((t, b), c) in top.iter_mut().zip(bottom.iter_mut()).zip(x) {
            let u = v * c;
            *t += (c.re + c.im) * inv;
            *b += (u.re + u.im) * inv;
        }
    }
    out
}

/// A deterministic start vector with every component nonzero.
fn start_vector(dim: usize) -> Vec<f64> {
    (0..dim)
        .map(|i| {
            let x = i as f64;
            1.0 + 0.5 * (0.7 * x + 0.3).sin() + 0.25 * (1.9 * x).cos()
        })
        .collect()
}

/// `aᵀb` with four partial sums (the compiler vectorizes it; a single running sum it may
/// not reorder).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut s = [0.0; 4];
    let (ac, bc) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = ac
        .remainder()
        .iter()
        .zip(bc.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ac.zip(bc) {
        for k in 0..4 {
            s[k] += x[k] * y[k];
        }
    }
    (s[0] + s[1]) + (s[2] + s[3]) + tail
}

fn normalized(mut v: Vec<f64>) -> Vec<f64> {
    let norm = dot(&v, &v).sqrt();
    if norm > 0.0 {
        v.iter_mut().for_each(|x| *x /= norm);
    }
    v
}

/// Arnoldi steps `start..m` with classical Gram–Schmidt applied twice; a breakdown (an exact
/// invariant subspace) continues with a fresh orthogonal vector and a zero subdiagonal.
fn extend(
    op: &ShiftInvert<'_>,
    basis: &mut Vec<Vec<f64>>,
    h: &mut DMatrix<f64>,
    start: usize,
    m: usize,
    work: &mut OpWork,
) {
    let dim = op.dim();
    basis.truncate(start + 1);
    for j in start..m {
        let mut w = vec![0.0; dim];
        op.apply(&basis[j], &mut w, work);
        let before = dot(&w, &w).sqrt();
        for _ in 0..2 {
            for (i, v) in basis.iter().enumerate() {
                let d = dot(v, &w);
                h[(i, j)] += d;
                w.iter_mut().zip(v).for_each(|(x, a)| *x -= d * a);
            }
        }
        let norm = dot(&w, &w).sqrt();
        if norm > 1e-12 * before && norm > 0.0 {
            h[(j + 1, j)] = norm;
            w.iter_mut().for_each(|x| *x /= norm);
            basis.push(w);
        } else {
            h[(j + 1, j)] = 0.0;
            basis.push(fresh_orthogonal(basis, dim, j));
        }
    }
}

fn fresh_orthogonal(basis: &[Vec<f64>], dim: usize, seed: usize) -> Vec<f64> {
    let mut w: Vec<f64> = (0..dim)
        .map(|i| ((i * 7919 + seed * 104_729) % 1009) as f64 / 1009.0 - 0.5)
        .collect();
    for _ in 0..2 {
        for v in basis {
            let d = dot(v, &w);
            w.iter_mut().zip(v).for_each(|(x, a)| *x -= d * a);
        }
    }
    normalized(w)
}

/// Eigenvalues and real-form right eigenvectors of the projected matrix.
struct SmallEig {
    m: usize,
    re: Vec<f64>,
    im: Vec<f64>,
    u: Mat<f64>,
}

impl SmallEig {
    /// Component `k` of the eigenvector of slot `j` (Im ≥ 0 member of a pair, or real).
    fn vector(&self, k: usize, j: usize) -> Complex64 {
        if self.im[j] == 0.0 {
            Complex64::new(self.u[(k, j)], 0.0)
        } else {
            Complex64::new(self.u[(k, j)], self.u[(k, j + 1)])
        }
    }
}

fn real_eig(hm: &DMatrix<f64>) -> Option<SmallEig> {
    let m = hm.nrows();
    let a = Mat::<f64>::from_fn(m, m, |i, j| hm[(i, j)]);
    let mut s_re = faer::diag::Diag::<f64>::zeros(m);
    let mut s_im = faer::diag::Diag::<f64>::zeros(m);
    let mut u = Mat::<f64>::zeros(m, m);
    let mut buf = MemBuffer::new(evd::evd_scratch::<f64>(
        m,
        ComputeEigenvectors::No,
        ComputeEigenvectors::Yes,
        Par::Seq,
        Default::default(),
    ));
    evd::evd_real(
        a.as_ref(),
        s_re.as_mut(),
        s_im.as_mut(),
        None,
        Some(u.as_mut()),
        Par::Seq,
        MemStack::new(&mut buf),
        Default::default(),
    )
    .ok()?;
    let re: Vec<f64> = s_re.column_vector().iter().copied().collect();
    let im: Vec<f64> = s_im.column_vector().iter().copied().collect();
    if re.iter().chain(&im).any(|v| !v.is_finite()) {
        return None;
    }
    // faer stores a pair as (a + ib, a − ib) with columns (Re, Im): make the first slot the
    // one with Im > 0.
    Some(SmallEig { m, re, im, u })
}

/// A real eigenvalue or a conjugate pair of the projected matrix.
struct Group {
    /// The first slot (its eigenvalue has Im ≥ 0 after [`group_theta`]).
    slot: usize,
    /// θ of the slot, Im θ ≥ 0 for a pair … as stored.
    theta: Complex64,
    /// 1 (real) or 2 (pair).
    count: usize,
}

fn sorted_groups(eig: &SmallEig) -> Vec<Group> {
    let mut groups = Vec::with_capacity(eig.m);
    let mut j = 0;
    while j < eig.m {
        let theta = Complex64::new(eig.re[j], eig.im[j]);
        if eig.im[j] == 0.0 || j + 1 == eig.m {
            groups.push(Group {
                slot: j,
                theta,
                count: 1,
            });
            j += 1;
        } else {
            groups.push(Group {
                slot: j,
                theta,
                count: 2,
            });
            j += 2;
        }
    }
    groups.sort_by(|a, b| b.theta.norm().total_cmp(&a.theta.norm()));
    groups
}

/// The number of leading groups that hold at least `count` eigenvalues.
/// The leading groups wanted: those holding `size.wanted` slots, and more while fewer than
/// `size.pairs` of them are complex pairs, within `m − 4` slots.
fn wanted_groups(groups: &[Group], size: KrylovSize, m: usize) -> usize {
    let mut k = take_count(groups, size.wanted.min(m));
    let mut slots: usize = groups[..k].iter().map(|g| g.count).sum();
    let mut pairs = groups[..k].iter().filter(|g| g.count == 2).count();
    let cap = m.saturating_sub(4);
    while pairs < size.pairs && k < groups.len() && slots + groups[k].count <= cap {
        slots += groups[k].count;
        pairs += usize::from(groups[k].count == 2);
        k += 1;
    }
    k
}

fn take_count(groups: &[Group], count: usize) -> usize {
    let mut total = 0;
    for (i, g) in groups.iter().enumerate() {
        if total >= count {
            return i;
        }
        total += g.count;
    }
    groups.len()
}

/// Keeps the invariant subspace of `kept`: the new first columns of the basis, T = QᵀHQ and
/// the residual row bᵀ = H[m, :] Q; returns the new basis size.
fn restart_basis(
    basis: &mut Vec<Vec<f64>>,
    h: &mut DMatrix<f64>,
    eig: &SmallEig,
    kept: &[Group],
    m: usize,
) -> usize {
    let cols: usize = kept.iter().map(|g| g.count).sum();
    let mut w = DMatrix::<f64>::zeros(m, cols);
    let mut c = 0;
    for g in kept {
        for k in 0..m {
            w[(k, c)] = eig.u[(k, g.slot)];
            if g.count == 2 {
                w[(k, c + 1)] = eig.u[(k, g.slot + 1)];
            }
        }
        c += g.count;
    }
    let q = w.qr().q();
    let hm = h.view((0, 0), (m, m)).into_owned();
    let t = q.transpose() * &hm * &q;
    let b = h.view((m, 0), (1, m)) * &q;
    let dim = basis[0].len();
    let mut fresh: Vec<Vec<f64>> = (0..cols).map(|_| vec![0.0; dim]).collect();
    for (r, v) in basis.iter().take(m).enumerate() {
        for (cc, out) in fresh.iter_mut().enumerate() {
            let f = q[(r, cc)];
            if f != 0.0 {
                out.iter_mut().zip(v).for_each(|(o, x)| *o += f * x);
            }
        }
    }
    let last = basis[m].clone();
    fresh.push(last);
    *basis = fresh;
    h.fill(0.0);
    h.view_mut((0, 0), (cols, cols)).copy_from(&t);
    h.view_mut((cols, 0), (1, cols)).copy_from(&b);
    cols
}

/// The Ritz pair of a group: λ = σ + 1/θ with Im λ ≥ 0 and the displacement part of V y.
fn ritz_pair(op: &ShiftInvert<'_>, basis: &[Vec<f64>], eig: &SmallEig, g: &Group) -> Ritz {
    let n = op.pencil.n;
    let mut shape = vec![Complex64::new(0.0, 0.0); n];
    for (k, v) in basis.iter().take(eig.m).enumerate() {
        let y = eig.vector(k, g.slot);
        for (s, x) in shape.iter_mut().zip(&v[..n]) {
            *s += y * x;
        }
    }
    let mut lambda = Complex64::new(op.sigma, 0.0) + g.theta.inv();
    if lambda.im < 0.0 {
        lambda = lambda.conj();
        shape.iter_mut().for_each(|s| *s = s.conj());
    }
    if g.count == 1 {
        lambda.im = 0.0;
    }
    Ritz { lambda, shape }
}
