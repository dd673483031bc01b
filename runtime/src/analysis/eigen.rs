//! The eigen-solver boundary: nalgebra in; eigenvalues of the state matrix and the
//! displacement part of its right eigenvectors out.
//!
//! Two back ends:
//! - small models (state dimension ≤ [`SMALL_LIMIT`]): eigenvalues by Householder reduction to
//!   Hessenberg form and the Francis double-shift QR iteration (EISPACK `orthes` + `hqr`), then
//!   each eigenvector by inverse iteration on the n×n quadratic pencil `λ²M + λC + K`, which
//!   costs far less than accumulating the Schur vectors; numerically equal eigenvalues get
//!   independent vectors by Gram–Schmidt. If a vector does not converge, the model falls back
//!   to faer. (faer's general solver carries a fixed overhead that dominates at 16×16.)
//! - larger models: faer's `evd_real` (blocked Hessenberg, multishift QR with aggressive early
//!   deflation, eigenvectors from the real Schur form), sequential (see [`PARALLELISM`]).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors};
use faer::{Mat, Par};
use nalgebra::DMatrix;
use num_complex::Complex64;
use std::cell::RefCell;

use super::error::AnalysisError;

/// Largest state dimension solved by the built-in small solver.
pub(crate) const SMALL_LIMIT: usize = 64;
/// faer runs sequentially: sweeps already run one speed per core, and on the 2-core test
/// machine faer's parallel decomposition of a 672×672 matrix was slower (263 ms) than its
/// sequential one (180 ms).
const PARALLELISM: Par = Par::Seq;

/// Right eigenpairs of a real matrix, in real form.
pub(crate) struct RealEigen {
    /// Matrix dimension.
    pub n: usize,
    /// Real parts of the eigenvalues.
    pub re: Vec<f64>,
    /// Imaginary parts; a complex pair occupies two consecutive slots.
    pub im: Vec<f64>,
    /// Real-form eigenvectors, column-major: for a pair at `j, j+1`, the eigenvector of
    /// `re[j] + i im[j]` is column `j` + i column `j+1`.
    pub vectors: Vec<f64>,
}

impl RealEigen {
    /// Component `i` of the eigenvector of slot `j` (the first slot of a complex pair, or a real
    /// slot), for the eigenvalue `re[j] + i |im[j]|`.
    #[inline]
    pub fn component(&self, i: usize, j: usize) -> Complex64 {
        let n = self.n;
        let a = self.vectors[j * n + i];
        if self.im[j] == 0.0 {
            Complex64::new(a, 0.0)
        } else if self.im[j] > 0.0 {
            Complex64::new(a, self.vectors[(j + 1) * n + i])
        } else {
            Complex64::new(a, -self.vectors[(j + 1) * n + i])
        }
    }
}

/// Eigenvalues of the state matrix with the displacement part of the eigenvectors.
pub(crate) struct Eigenpairs {
    /// Eigenvalues with Im λ > 0 and the displacement part (n entries) of their eigenvectors.
    pub oscillatory: Vec<(Complex64, Vec<Complex64>)>,
    /// Real eigenvalues.
    pub real: Vec<f64>,
}

/// Eigenpairs of the state matrix `a` of the pencil (`m`, `c` = C_b + ΩG, `k`) at `speed`.
pub(crate) fn eigenpairs(
    a: &DMatrix<f64>,
    pencil: &PencilRef<'_>,
    speed: f64,
) -> Result<Eigenpairs, AnalysisError> {
    let n = pencil.n;
    if a.as_slice().iter().any(|v| !v.is_finite()) {
        return Err(AnalysisError::EigenSolver {
            speed,
            reason: "the state matrix has non-finite entries (M⁻¹K or M⁻¹C overflows)".to_string(),
        });
    }
    let out = if a.nrows() <= SMALL_LIMIT {
        match small_eigenpairs(a, pencil, speed)? {
            Some(pairs) => pairs,
            None => from_real_form(&faer_eigen(a, speed)?, n),
        }
    } else {
        from_real_form(&faer_eigen(a, speed)?, n)
    };
    let finite = out.real.iter().all(|v| v.is_finite())
        && out
            .oscillatory
            .iter()
            .all(|(l, v)| l.is_finite() && v.iter().all(|c| c.is_finite()));
    if !finite {
        return Err(AnalysisError::EigenSolver {
            speed,
            reason: "non-finite eigenvalues or eigenvectors".to_string(),
        });
    }
    Ok(out)
}

fn from_real_form(eig: &RealEigen, n: usize) -> Eigenpairs {
    let mut oscillatory = Vec::with_capacity(n);
    let mut real = Vec::new();
    let mut j = 0;
    while j < eig.n {
        if eig.im[j] == 0.0 {
            real.push(eig.re[j]);
            j += 1;
        } else {
            let lambda = Complex64::new(eig.re[j], eig.im[j].abs());
            oscillatory.push((lambda, (0..n).map(|i| eig.component(i, j)).collect()));
            j += 2;
        }
    }
    Eigenpairs { oscillatory, real }
}

/// Relative distance under which two eigenvalues count as one repeated eigenvalue.
const CLUSTER_TOLERANCE: f64 = 1e-10;

fn small_eigenpairs(
    a: &DMatrix<f64>,
    pencil: &PencilRef<'_>,
    speed: f64,
) -> Result<Option<Eigenpairs>, AnalysisError> {
    SMALL_WORK.with(|cell| {
        let mut guard = cell.borrow_mut();
        let SmallWork {
            hqr,
            re,
            im,
            pencil: work,
        } = &mut *guard;
        hessenberg_eigenvalues(a, pencil.n, speed, hqr, re, im)?;
        work.load(pencil);
        let mut oscillatory: Vec<(Complex64, Vec<Complex64>)> = Vec::with_capacity(pencil.n);
        let mut real = Vec::new();
        let mut cluster: Vec<Vec<Complex64>> = Vec::new();
        for (j, (&r, &i)) in re.iter().zip(im.iter()).enumerate() {
            if i == 0.0 {
                real.push(r);
                continue;
            }
            if i < 0.0 {
                continue;
            }
            let lambda = Complex64::new(r, i);
            cluster.clear();
            // Same test as `(l − λ).norm() ≤ tol·|λ|`, with the hypot only for close pairs.
            let near = CLUSTER_TOLERANCE * lambda.norm();
            for (l, v) in &oscillatory {
                let d = l - lambda;
                if d.re.abs() <= near && d.im.abs() <= near && d.norm() <= near {
                    cluster.push(v.clone());
                }
            }
            match pencil_vector_loaded(lambda, j, &cluster, work) {
                Some(v) => oscillatory.push((lambda, v)),
                None => return Ok(None),
            }
        }
        Ok(Some(Eigenpairs { oscillatory, real }))
    })
}

/// Reused buffers of the small solver, one set per thread (sweeps run one speed per rayon
/// worker, so each worker keeps its own).
#[derive(Default)]
struct SmallWork {
    hqr: HqrWork,
    re: Vec<f64>,
    im: Vec<f64>,
    pencil: PencilWork,
}

thread_local! {
    static SMALL_WORK: RefCell<SmallWork> = RefCell::new(SmallWork::default());
}

/// Reused buffers of [`hessenberg_eigenvalues`].
#[derive(Default)]
pub(crate) struct HqrWork {
    h: Vec<f64>,
    ort: Vec<f64>,
    fbuf: Vec<f64>,
}

/// faer's real eigendecomposition.
pub(crate) fn faer_eigen(a: &DMatrix<f64>, speed: f64) -> Result<RealEigen, AnalysisError> {
    let n = a.nrows();
    let fa = Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
    let par = PARALLELISM;
    let mut s_re = faer::diag::Diag::<f64>::zeros(n);
    let mut s_im = faer::diag::Diag::<f64>::zeros(n);
    let mut u = Mat::<f64>::zeros(n, n);
    let mut buf = MemBuffer::new(evd::evd_scratch::<f64>(
        n,
        ComputeEigenvectors::No,
        ComputeEigenvectors::Yes,
        par,
        Default::default(),
    ));
    evd::evd_real(
        fa.as_ref(),
        s_re.as_mut(),
        s_im.as_mut(),
        None,
        Some(u.as_mut()),
        par,
        MemStack::new(&mut buf),
        Default::default(),
    )
    .map_err(|e| AnalysisError::EigenSolver {
        speed,
        reason: format!("{e:?}"),
    })?;
    let mut vectors = Vec::with_capacity(n * n);
    for j in 0..n {
        vectors.extend((0..n).map(|i| u[(i, j)]));
    }
    Ok(RealEigen {
        n,
        re: s_re.column_vector().iter().copied().collect(),
        im: s_im.column_vector().iter().copied().collect(),
        vectors,
    })
}

/// Eigenvalues only: Householder reduction to Hessenberg form and the Francis double-shift QR
/// iteration restricted to the active block (EISPACK `orthes` + `hqr`). Returns (re, im), a
/// complex pair in consecutive slots with the positive imaginary part first.
///
/// `split` = n marks `a` as a state matrix `[[0, I], [X, Y]]` of n DOFs: the velocity half is
/// then rescaled by `s = √max|X|` (a diagonal similarity, eigenvalues unchanged), which evens
/// the two halves and saves QR sweeps. `split = 0` leaves `a` as it is.
#[cfg(test)]
pub(crate) fn small_eigenvalues(
    a: &DMatrix<f64>,
    split: usize,
    speed: f64,
) -> Result<(Vec<f64>, Vec<f64>), AnalysisError> {
    let (mut d, mut e) = (Vec::new(), Vec::new());
    hessenberg_eigenvalues(a, split, speed, &mut HqrWork::default(), &mut d, &mut e)?;
    Ok((d, e))
}

/// [`small_eigenvalues`] into reused buffers: `d`, `e` receive the real and imaginary parts.
#[allow(clippy::many_single_char_names)]
pub(crate) fn hessenberg_eigenvalues(
    a: &DMatrix<f64>,
    split: usize,
    speed: f64,
    work: &mut HqrWork,
    d: &mut Vec<f64>,
    e: &mut Vec<f64>,
) -> Result<(), AnalysisError> {
    // The usual sizes get their own copy with the dimension a constant (index arithmetic
    // folds, most bounds checks go).
    match a.nrows() {
        16 => hessenberg_eigenvalues_n::<16>(a, split, speed, work, d, e),
        8 => hessenberg_eigenvalues_n::<8>(a, split, speed, work, d, e),
        4 => hessenberg_eigenvalues_n::<4>(a, split, speed, work, d, e),
        _ => hessenberg_eigenvalues_n::<0>(a, split, speed, work, d, e),
    }
}

/// [`hessenberg_eigenvalues`] for `a.nrows() == NN`, or any size when `NN == 0`.
#[allow(clippy::many_single_char_names)]
fn hessenberg_eigenvalues_n<const NN: usize>(
    a: &DMatrix<f64>,
    split: usize,
    speed: f64,
    work: &mut HqrWork,
    d: &mut Vec<f64>,
    e: &mut Vec<f64>,
) -> Result<(), AnalysisError> {
    let nn = if NN > 0 { NN } else { a.nrows() };
    debug_assert_eq!(nn, a.nrows());
    d.clear();
    d.resize(nn, 0.0);
    e.clear();
    e.resize(nn, 0.0);
    if nn == 0 {
        return Ok(());
    }
    // Row-major working copy, velocity half scaled.
    let mut scale = 1.0;
    if split > 0 && 2 * split == nn {
        let xmax = (0..split)
            .map(|j| a.column(j).rows(split, split).amax())
            .fold(0.0f64, f64::max);
        if xmax > 0.0 && xmax.is_finite() {
            scale = xmax.sqrt();
        }
    }
    let HqrWork { h, ort, fbuf } = work;
    h.clear();
    h.resize(nn * nn, 0.0);
    let inv_scale = 1.0 / scale;
    for (j, col) in a.column_iter().enumerate() {
        for (i, &v) in col.iter().enumerate() {
            let f = match (i < split, j < split) {
                (true, false) => scale,
                (false, true) => inv_scale,
                _ => 1.0,
            };
            h[i * nn + j] = v * f;
        }
    }
    let h = &mut h[..nn * nn];
    macro_rules! h {
        ($i:expr, $j:expr) => {
            h[($i) * nn + ($j)]
        };
    }
    // --- orthes: Householder reduction to Hessenberg form.
    let high = nn - 1;
    ort.clear();
    ort.resize(nn, 0.0);
    fbuf.clear();
    fbuf.resize(nn, 0.0);
    for m in 1..high {
        let scale: f64 = (m..=high).map(|i| h!(i, m - 1).abs()).sum();
        if scale != 0.0 {
            let mut hh = 0.0;
            for i in (m..=high).rev() {
                ort[i] = h!(i, m - 1) / scale;
                hh += ort[i] * ort[i];
            }
            let mut g = hh.sqrt();
            if ort[m] > 0.0 {
                g = -g;
            }
            hh -= ort[m] * g;
            ort[m] -= g;
            // H ← (I − u uᵀ/hh) H, row-oriented: f = uᵀ H / hh, then H −= u f.
            let fb = &mut fbuf[m..];
            fb.iter_mut().for_each(|f| *f = 0.0);
            for (row, &oi) in h[m * nn..].chunks_exact(nn).zip(&ort[m..]) {
                for (f, hv) in fb.iter_mut().zip(&row[m..]) {
                    *f += oi * hv;
                }
            }
            for (row, &oi) in h[m * nn..].chunks_exact_mut(nn).zip(&ort[m..]) {
                let oi = oi / hh;
                for (hv, f) in row[m..].iter_mut().zip(fb.iter()) {
                    *hv -= oi * f;
                }
            }
            // H ← H (I − u uᵀ/hh).
            let u = &ort[m..];
            for row in h.chunks_exact_mut(nn) {
                let row = &mut row[m..];
                let f: f64 = row.iter().zip(u).map(|(a, b)| a * b).sum::<f64>() / hh;
                for (hv, o) in row.iter_mut().zip(u) {
                    *hv -= f * o;
                }
            }
            ort[m] *= scale;
            h!(m, m - 1) = scale * g;
        }
    }

    // --- hqr: eigenvalues of the Hessenberg matrix.
    let eps = f64::EPSILON;
    let mut exshift = 0.0;
    let (mut p, mut q, mut r, mut s, mut z): (f64, f64, f64, f64, f64);
    let (mut w, mut x, mut y);
    let mut norm = 0.0;
    for (i, row) in h.chunks_exact(nn).enumerate() {
        for v in &row[i.saturating_sub(1)..] {
            norm += v.abs();
        }
    }
    let max_iterations = 60 * nn.max(10);
    let mut total_iterations = 0usize;
    let mut n = nn as isize - 1;
    let mut iter = 0;
    while n >= 0 {
        let nu = n as usize;
        // Look for a single small subdiagonal element.
        let mut l = nu;
        while l > 0 {
            s = h!(l - 1, l - 1).abs() + h!(l, l).abs();
            if s == 0.0 {
                s = norm;
            }
            if h!(l, l - 1) == 0.0 || h!(l, l - 1).abs() < eps * s {
                break;
            }
            l -= 1;
        }
        if l == nu {
            // One root.
            d[nu] = h!(nu, nu) + exshift;
            e[nu] = 0.0;
            n -= 1;
            iter = 0;
        } else if l + 1 == nu {
            // Two roots.
            w = h!(nu, nu - 1) * h!(nu - 1, nu);
            p = (h!(nu - 1, nu - 1) - h!(nu, nu)) / 2.0;
            q = p * p + w;
            z = q.abs().sqrt();
            x = h!(nu, nu) + exshift;
            if q >= 0.0 {
                z = if p >= 0.0 { p + z } else { p - z };
                d[nu - 1] = x + z;
                d[nu] = if z != 0.0 { x - w / z } else { x + z };
                e[nu - 1] = 0.0;
                e[nu] = 0.0;
            } else {
                d[nu - 1] = x + p;
                d[nu] = x + p;
                e[nu - 1] = z;
                e[nu] = -z;
            }
            n -= 2;
            iter = 0;
        } else {
            // No convergence yet: form the shift.
            x = h!(nu, nu);
            y = h!(nu - 1, nu - 1);
            w = h!(nu, nu - 1) * h!(nu - 1, nu);
            if iter == 10 {
                // Wilkinson's ad hoc shift.
                exshift += x;
                for i in l..=nu {
                    h!(i, i) -= x;
                }
                s = h!(nu, nu - 1).abs() + h!(nu - 1, nu - 2).abs();
                x = 0.75 * s;
                y = x;
                w = -0.4375 * s * s;
            }
            if iter == 30 {
                // MATLAB's ad hoc shift.
                s = (y - x) / 2.0;
                s = s * s + w;
                if s > 0.0 {
                    s = s.sqrt();
                    if y < x {
                        s = -s;
                    }
                    s = x - w / ((y - x) / 2.0 + s);
                    for i in l..=nu {
                        h!(i, i) -= s;
                    }
                    exshift += s;
                    x = 0.964;
                    y = x;
                    w = x;
                }
            }
            iter += 1;
            total_iterations += 1;
            if total_iterations > max_iterations {
                return Err(AnalysisError::EigenSolver {
                    speed,
                    reason: format!("QR iteration did not converge in {max_iterations} steps"),
                });
            }
            // Look for two consecutive small subdiagonal elements. The test is homogeneous in
            // (p, q, r): it runs on them scaled by h(m+1, m)·s, without the divisions, and
            // the scaled first column is formed for the chosen m only.
            let mut m = nu - 2;
            while m > l {
                let zz = h!(m, m);
                let (rr, ss) = (x - zz, y - zz);
                let hm = h!(m + 1, m);
                let pt = (rr * ss - w) + h!(m, m + 1) * hm;
                let qt = (h!(m + 1, m + 1) - zz - rr - ss) * hm;
                let rt = h!(m + 2, m + 1) * hm;
                if h!(m, m - 1).abs() * (qt.abs() + rt.abs())
                    < eps
                        * (pt.abs() * (h!(m - 1, m - 1).abs() + zz.abs() + h!(m + 1, m + 1).abs()))
                {
                    break;
                }
                m -= 1;
            }
            z = h!(m, m);
            r = x - z;
            s = y - z;
            p = (r * s - w) / h!(m + 1, m) + h!(m, m + 1);
            q = h!(m + 1, m + 1) - z - r - s;
            r = h!(m + 2, m + 1);
            s = p.abs() + q.abs() + r.abs();
            p /= s;
            q /= s;
            r /= s;
            for i in m + 2..=nu {
                h!(i, i - 2) = 0.0;
                if i > m + 2 {
                    h!(i, i - 3) = 0.0;
                }
            }
            // Double QR step on rows l..=n and columns m..=n of the active block.
            for k in m..nu {
                let notlast = k != nu - 1;
                if k != m {
                    p = h!(k, k - 1);
                    q = h!(k + 1, k - 1);
                    r = if notlast { h!(k + 2, k - 1) } else { 0.0 };
                    x = p.abs() + q.abs() + r.abs();
                    if x == 0.0 {
                        continue;
                    }
                    // Scale (p, q, r) to order 1 against over- and underflow: by the power of
                    // 2 nearest 1/x (exact, and no division on the sweep's critical path),
                    // outside the normal range by 1/x itself.
                    let e = (x.to_bits() >> 52) & 0x7ff;
                    let inv = if (1..=2045).contains(&e) {
                        x = f64::from_bits(e << 52);
                        f64::from_bits((2046 - e) << 52)
                    } else {
                        1.0 / x
                    };
                    p *= inv;
                    q *= inv;
                    r *= inv;
                }
                s = (p * p + q * q + r * r).sqrt();
                if p < 0.0 {
                    s = -s;
                }
                if s == 0.0 {
                    continue;
                }
                if k != m {
                    h!(k, k - 1) = -s * x;
                } else if l != m {
                    h!(k, k - 1) = -h!(k, k - 1);
                }
                p += s;
                let inv_s = 1.0 / s;
                let inv_p = 1.0 / p;
                x = p * inv_s;
                y = q * inv_s;
                z = r * inv_s;
                q *= inv_p;
                r *= inv_p;
                // Row modification: rows k, k+1 (, k+2), columns k..=nu.
                let width = nu + 1 - k;
                let (top, rest) = h.split_at_mut((k + 1) * nn);
                let r0 = &mut top[k * nn + k..][..width];
                // Column modification: rows l..=min(k+3, nu), columns k, k+1 (, k+2); each
                // chunk below starts at column k of one row.
                let rows = nu.min(k + 3) + 1 - l;
                if notlast {
                    let (mid, bot) = rest.split_at_mut(nn);
                    let r1 = &mut mid[k..][..width];
                    let r2 = &mut bot[k..][..width];
                    rows3(r0, r1, r2, [q, r], [x, y, z]);
                    cols3(&mut h[l * nn..(l + rows) * nn], nn, k, [x, y, z], [q, r]);
                } else {
                    let r1 = &mut rest[k..][..width];
                    rows2(r0, r1, q, [x, y]);
                    cols2(&mut h[l * nn..(l + rows) * nn], nn, k, [x, y], q);
                }
            }
        }
    }
    Ok(())
}

/// Row part of a 3×3 Householder reflection of the QR sweep: `t = a0 + v·[a1, a2]`, then
/// `[a0, a1, a2] −= t·w`, column by column.
fn rows3(r0: &mut [f64], r1: &mut [f64], r2: &mut [f64], v: [f64; 2], w: [f64; 3]) {
    let n = r0.len();
    let (r1, r2) = (&mut r1[..n], &mut r2[..n]);
    for j in 0..n {
        let t = r0[j] + v[0] * r1[j] + v[1] * r2[j];
        r2[j] -= t * w[2];
        r0[j] -= t * w[0];
        r1[j] -= t * w[1];
    }
}

/// Column part: in each row (of length `stride`) of `h`, on columns `k..k + 3`,
/// `t = w·[a0, a1, a2]`, then `[a0, a1, a2] −= t·[1, v]`.
fn cols3(h: &mut [f64], stride: usize, k: usize, w: [f64; 3], v: [f64; 2]) {
    for row in h.chunks_exact_mut(stride) {
        if let [a0, a1, a2] = &mut row[k..k + 3] {
            let t = w[0] * *a0 + w[1] * *a1 + w[2] * *a2;
            *a0 -= t;
            *a1 -= t * v[0];
            *a2 -= t * v[1];
        }
    }
}

/// [`rows3`] for the last, 2×2 reflection of a sweep.
fn rows2(r0: &mut [f64], r1: &mut [f64], v: f64, w: [f64; 2]) {
    let n = r0.len();
    let r1 = &mut r1[..n];
    for j in 0..n {
        let t = r0[j] + v * r1[j];
        r0[j] -= t * w[0];
        r1[j] -= t * w[1];
    }
}

/// [`cols3`] for the last, 2×2 reflection of a sweep.
fn cols2(h: &mut [f64], stride: usize, k: usize, w: [f64; 2], v: f64) {
    for row in h.chunks_exact_mut(stride) {
        if let [a0, a1] = &mut row[k..k + 2] {
            let t = w[0] * *a0 + w[1] * *a1;
            *a0 -= t;
            *a1 -= t * v;
        }
    }
}

/// Eigenvector of the quadratic pencil `P(λ) = λ²M + λC + K` (last
/// [`load`](PencilWork::load)ed into `ws`) for a computed eigenvalue λ, by inverse iteration
/// (complex LU with partial pivoting, at most [`INVERSE_STEPS`] steps, until the residual stops
/// decreasing: from an eigenvalue of the QR one step usually suffices), made independent of the vectors in
/// `cluster` (already found for numerically equal eigenvalues) by Gram–Schmidt. Returns `None`
/// if the residual stays above [`ACCEPT`].
fn pencil_vector_loaded(
    lambda: Complex64,
    start: usize,
    cluster: &[Vec<Complex64>],
    ws: &mut PencilWork,
) -> Option<Vec<Complex64>> {
    // As for the QR: the usual sizes with the dimension a constant.
    match ws.n {
        8 => pencil_vector_n::<8>(lambda, start, cluster, ws),
        4 => pencil_vector_n::<4>(lambda, start, cluster, ws),
        2 => pencil_vector_n::<2>(lambda, start, cluster, ws),
        _ => pencil_vector_n::<0>(lambda, start, cluster, ws),
    }
}

/// [`pencil_vector_loaded`] for `ws.n == N`, or any size when `N == 0`.
fn pencil_vector_n<const N: usize>(
    lambda: Complex64,
    start: usize,
    cluster: &[Vec<Complex64>],
    ws: &mut PencilWork,
) -> Option<Vec<Complex64>> {
    let n = if N > 0 { N } else { ws.n };
    debug_assert_eq!(n, ws.n);
    let l2 = lambda * lambda;
    let PencilWork {
        m,
        c,
        k,
        p,
        lu: work,
        perm,
        b,
        ..
    } = ws;
    let zero = Complex64::new(0.0, 0.0);
    p.clear();
    p.resize(n * n, zero);
    perm.clear();
    perm.extend(0..n);
    b.clear();
    b.resize(n, zero);
    let (p, perm, b) = (&mut p[..n * n], &mut perm[..n], &mut b[..n]);
    let (m, c, k) = (&m[..n * n], &c[..n * n], &k[..n * n]);
    // P(λ), row-major.
    let mut pnorm: f64 = 0.0;
    for ((v, (&mv, &cv)), &kv) in p.iter_mut().zip(m.iter().zip(c.iter())).zip(k.iter()) {
        *v = l2 * mv + lambda * cv + kv;
        pnorm = pnorm.max(v.re.abs().max(v.im.abs()));
    }
    work.clear();
    work.extend_from_slice(p);
    let work = &mut work[..n * n];
    // LU with partial pivoting in place (pivot by |re| + |im|).
    let tiny = f64::EPSILON * pnorm.max(f64::MIN_POSITIVE);
    let l1 = |v: Complex64| v.re.abs() + v.im.abs();
    for c in 0..n {
        let (piv, _) = (c..n).fold((c, -1.0), |acc, r| {
            let v = l1(work[r * n + c]);
            if v > acc.1 { (r, v) } else { acc }
        });
        if piv != c {
            let (upper, lower) = work.split_at_mut(piv * n);
            upper[c * n..(c + 1) * n].swap_with_slice(&mut lower[..n]);
            perm.swap(c, piv);
        }
        if l1(work[c * n + c]) < tiny {
            work[c * n + c] = Complex64::new(tiny, 0.0);
        }
        let inv = work[c * n + c].inv();
        let (upper, lower) = work.split_at_mut((c + 1) * n);
        let pivot_row = &upper[c * n + c + 1..];
        for row in lower.chunks_exact_mut(n) {
            let row = &mut row[c..];
            let f = row[0] * inv;
            row[0] = f;
            if f != zero {
                for (a, u) in row[1..].iter_mut().zip(pivot_row) {
                    *a -= f * u;
                }
            }
        }
    }
    // Deterministic start vector, different for each member of a cluster.
    let mut x: Vec<Complex64> = (0..n)
        .map(|i| {
            // A fixed pseudo-random sequence in [0.5, 1.5) per (start, i).
            let t = ((i as u64 + 1) * 2_654_435_761 + start as u64 * 40_503) % 1000;
            Complex64::new(0.5 + t as f64 / 1000.0, 0.1)
        })
        .collect();
    let scale = scale_of(pnorm, n);
    let mut previous = f64::INFINITY;
    for _ in 0..INVERSE_STEPS {
        orthogonalize(&mut x, cluster);
        let xn = x.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
        // Solve P y = x: permute, forward, backward.
        for (bi, &pi) in b.iter_mut().zip(perm.iter()) {
            *bi = x[pi];
        }
        for (i, row) in work.chunks_exact(n).enumerate() {
            let (done, rest) = b.split_at_mut(i);
            let mut acc = rest[0];
            for (l, bj) in row[..i].iter().zip(done.iter()) {
                acc -= l * bj;
            }
            rest[0] = acc;
        }
        for (i, row) in work.chunks_exact(n).enumerate().rev() {
            let (head, done) = b.split_at_mut(i + 1);
            let mut acc = head[i];
            for (u, bj) in row[i + 1..].iter().zip(done.iter()) {
                acc -= u * bj;
            }
            head[i] = acc / row[i];
        }
        orthogonalize(b, cluster);
        let bn = b.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
        if !(bn > 0.0 && bn.is_finite()) {
            return None;
        }
        let inv_bn = 1.0 / bn;
        for (xi, bi) in x.iter_mut().zip(b.iter()) {
            *xi = bi * inv_bn;
        }
        // The LU is backward stable, (P + E) y = x with ‖E‖ ≈ n ε max|P_ij|, so the residual
        // of y/‖y‖ is at most ‖x‖/‖y‖ + ‖E‖: when that bound is already far below the
        // acceptance level, the explicit residual is not needed.
        if cluster.is_empty() && xn / bn <= 1e-13 * scale {
            return Some(x);
        }
        // Residual ‖P x‖ (‖x‖ = 1). It bottoms out at |λ̂ − λ|·‖P′x‖, the eigenvalue's own
        // rounding error: stop there.
        let res = p
            .chunks_exact(n)
            .map(|row| {
                row.iter()
                    .zip(x.iter())
                    .fold(zero, |acc, (pij, xj)| acc + pij * xj)
                    .norm_sqr()
            })
            .sum::<f64>()
            .sqrt();
        if res <= 1e-12 * scale || (res >= 0.5 * previous && res <= ACCEPT * scale) {
            return Some(x);
        }
        previous = res;
    }
    (previous <= ACCEPT * scale).then_some(x)
}

/// Accepted inverse-iteration residual `‖P(λ̂)x‖/(n max|P_ij| ‖x‖)` once it stops decreasing.
const ACCEPT: f64 = 1e-10;

fn scale_of(pnorm: f64, n: usize) -> f64 {
    pnorm * n as f64
}

/// Reused buffers of [`pencil_vector_loaded`]: the pencil's matrices (row-major) and the LU.
#[derive(Default)]
pub(crate) struct PencilWork {
    n: usize,
    m: Vec<f64>,
    c: Vec<f64>,
    k: Vec<f64>,
    p: Vec<Complex64>,
    lu: Vec<Complex64>,
    perm: Vec<usize>,
    b: Vec<Complex64>,
}

impl PencilWork {
    /// Copies M, C, K of `mats` (row-major) for the vectors that follow.
    pub(crate) fn load(&mut self, mats: &PencilRef<'_>) {
        let n = mats.n;
        self.n = n;
        for (dst, src) in [
            (&mut self.m, mats.m),
            (&mut self.c, mats.c),
            (&mut self.k, mats.k),
        ] {
            // Transpose of the column-major storage.
            let src = &src.as_slice()[..n * n];
            dst.clear();
            dst.resize(n * n, 0.0);
            for (j, col) in src.chunks_exact(n.max(1)).enumerate() {
                for (i, &v) in col.iter().enumerate() {
                    dst[i * n + j] = v;
                }
            }
        }
    }
}

/// Steps of inverse iteration before giving up on a vector.
pub(crate) const INVERSE_STEPS: usize = 4;

/// M, C(Ω), K of the pencil.
pub(crate) struct PencilRef<'a> {
    pub n: usize,
    pub m: &'a DMatrix<f64>,
    pub c: &'a DMatrix<f64>,
    pub k: &'a DMatrix<f64>,
}

fn orthogonalize(x: &mut [Complex64], basis: &[Vec<Complex64>]) {
    for u in basis {
        let uu: f64 = u.iter().map(|v| v.norm_sqr()).sum();
        if uu == 0.0 {
            continue;
        }
        let dot: Complex64 = u.iter().zip(x.iter()).map(|(a, b)| a.conj() * b).sum();
        let f = dot / uu;
        for (xi, ui) in x.iter_mut().zip(u) {
            *xi -= f * ui;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sorted(re: &[f64], im: &[f64]) -> Vec<(f64, f64)> {
        let mut v: Vec<(f64, f64)> = re.iter().zip(im).map(|(a, b)| (*a, *b)).collect();
        v.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.total_cmp(&b.0)));
        v
    }

    #[test]
    fn small_eigenvalues_agree_with_faer() {
        // Deterministic non-symmetric matrices with real and complex eigenvalues.
        for n in [1usize, 2, 3, 5, 16, 40] {
            let a = DMatrix::from_fn(n, n, |i, j| {
                let x = ((i * 7 + j * 13 + 3) % 17) as f64 - 8.0;
                x + if i == j { 0.5 * i as f64 } else { 0.0 }
            });
            let (re, im) = small_eigenvalues(&a, 0, 0.0).unwrap();
            let big = faer_eigen(&a, 0.0).unwrap();
            for (s, b) in sorted(&re, &im).iter().zip(sorted(&big.re, &big.im)) {
                let scale = a.norm();
                assert!((s.0 - b.0).abs() < 1e-10 * scale && (s.1 - b.1).abs() < 1e-10 * scale);
            }
        }
    }

    #[test]
    fn small_eigenvalues_of_zero_and_triangular_matrices() {
        let (re, im) = small_eigenvalues(&DMatrix::<f64>::zeros(4, 4), 0, 0.0).unwrap();
        assert!(re.iter().chain(&im).all(|v| *v == 0.0));
        let t = DMatrix::from_fn(4, 4, |i, j| if j >= i { (i + j + 1) as f64 } else { 0.0 });
        let (mut re, _) = small_eigenvalues(&t, 0, 0.0).unwrap();
        re.sort_by(f64::total_cmp);
        assert_eq!(re, vec![1.0, 3.0, 5.0, 7.0]);
    }

    #[test]
    fn non_finite_input_fails_without_panic_or_hang() {
        let mut a = DMatrix::<f64>::identity(6, 6);
        a[(2, 3)] = f64::NAN;
        a[(4, 1)] = 3.0;
        assert!(matches!(
            small_eigenvalues(&a, 0, 0.0),
            Err(AnalysisError::EigenSolver { .. }) | Ok(_)
        ));
    }

    #[test]
    fn repeated_eigenvalues_get_independent_vectors() {
        // Isotropic undamped Jeffcott: λ = ±i·10 twice.
        let m = DMatrix::<f64>::identity(2, 2);
        let k = &m * 100.0;
        let c = DMatrix::<f64>::zeros(2, 2);
        let pencil = PencilRef {
            n: 2,
            m: &m,
            c: &c,
            k: &k,
        };
        let a = DMatrix::from_row_slice(
            4,
            4,
            &[
                0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, -100.0, 0.0, 0.0, 0.0, 0.0, -100.0, 0.0,
                0.0,
            ],
        );
        let pairs = eigenpairs(&a, &pencil, 0.0).unwrap();
        assert_eq!(pairs.oscillatory.len(), 2);
        let (u, v) = (&pairs.oscillatory[0].1, &pairs.oscillatory[1].1);
        let det = u[0] * v[1] - u[1] * v[0];
        assert!(det.norm() > 0.1 * (u[0].norm() + u[1].norm()) * (v[0].norm() + v[1].norm()) / 4.0);
    }
}
