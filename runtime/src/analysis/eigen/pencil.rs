//! Eigenvectors of the quadratic pencil `P(λ) = λ²M + λC + K` by inverse iteration, for
//! eigenvalues already computed by the QR iteration: the displacement part of the state
//! matrix's right eigenvector, without accumulating Schur vectors.

use nalgebra::DMatrix;
use num_complex::Complex64;

/// Eigenvector of the quadratic pencil `P(λ) = λ²M + λC + K` (last
/// [`load`](PencilWork::load)ed into `ws`) for a computed eigenvalue λ, by inverse iteration
/// (complex LU with partial pivoting, at most [`INVERSE_STEPS`] steps, until the residual stops
/// decreasing: from an eigenvalue of the QR one step usually suffices), made independent of the vectors in
/// `cluster` (already found for numerically equal eigenvalues) by Gram–Schmidt. Returns `None`
/// if the residual stays above [`ACCEPT`].
///
/// With `want_left`, also a left eigenvector `y` (`y^H P(λ) ≈ 0`, for the eigenvalue's
/// condition number), from the same LU.
pub(crate) fn pencil_vector_loaded(
    lambda: Complex64,
    start: usize,
    cluster: &[Vec<Complex64>],
    want_left: bool,
    ws: &mut PencilWork,
) -> Option<PencilPair> {
    // As for the QR: the usual sizes with the dimension a constant.
    match ws.n {
        8 => pencil_vector_n::<8>(lambda, start, cluster, want_left, ws),
        4 => pencil_vector_n::<4>(lambda, start, cluster, want_left, ws),
        2 => pencil_vector_n::<2>(lambda, start, cluster, want_left, ws),
        _ => pencil_vector_n::<0>(lambda, start, cluster, want_left, ws),
    }
}

/// [`pencil_vector_loaded`] for `ws.n == N`, or any size when `N == 0`.
fn pencil_vector_n<const N: usize>(
    lambda: Complex64,
    start: usize,
    cluster: &[Vec<Complex64>],
    want_left: bool,
    ws: &mut PencilWork,
) -> Option<PencilPair> {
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
    // P(λ), row-major, and the size of its terms max(|λ|²|M_ij| + |λ||C_ij| + |K_ij|): the
    // scale of the rounding in P(λ) (P(λ)'s own entries can all be rounding, e.g. n = 1).
    let (al2, al) = (l2.norm(), lambda.norm());
    let mut pnorm: f64 = 0.0;
    for ((v, (&mv, &cv)), &kv) in p.iter_mut().zip(m.iter().zip(c.iter())).zip(k.iter()) {
        *v = l2 * mv + lambda * cv + kv;
        pnorm = pnorm.max(al2 * mv.abs() + al * cv.abs() + kv.abs());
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
    let mut accepted = false;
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
            accepted = true;
            break;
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
        if res <= 1e-14 * scale || (res >= 0.5 * previous && res <= ACCEPT * scale) {
            accepted = true;
            break;
        }
        previous = res;
    }
    if !(accepted || previous <= ACCEPT * scale) {
        return None;
    }
    let left = if want_left {
        Some(left_vector(work, perm, b, n, start)?)
    } else {
        None
    };
    Some(PencilPair { right: x, left })
}

/// A right and (if asked for) a left eigenvector of the pencil: `P(λ)x ≈ 0`, `y^H P(λ) ≈ 0`.
pub(crate) struct PencilPair {
    pub right: Vec<Complex64>,
    pub left: Option<Vec<Complex64>>,
}

/// Left eigenvector `y` (`P^H y ≈ 0`) by two steps of inverse iteration with the LU `ΠP = LU`
/// already made for the right one: `P^H = U^H L^H Π`. `b` is scratch of length n.
fn left_vector(
    lu: &[Complex64],
    perm: &[usize],
    b: &mut [Complex64],
    n: usize,
    start: usize,
) -> Option<Vec<Complex64>> {
    let mut y: Vec<Complex64> = (0..n)
        .map(|i| {
            let t = ((i as u64 + 3) * 2_246_822_519 + start as u64 * 3_266_489_917) % 1000;
            Complex64::new(0.5 + t as f64 / 1000.0, -0.2)
        })
        .collect();
    for _ in 0..2 {
        // U^H t = y (forward: U^H is lower triangular).
        b.copy_from_slice(&y);
        for i in 0..n {
            let mut acc = b[i];
            for j in 0..i {
                acc -= lu[j * n + i].conj() * b[j];
            }
            b[i] = acc / lu[i * n + i].conj();
        }
        // L^H s = t (backward, unit diagonal), then y = Π^T s.
        for i in (0..n).rev() {
            let mut acc = b[i];
            for j in i + 1..n {
                acc -= lu[j * n + i].conj() * b[j];
            }
            b[i] = acc;
        }
        let bn = b.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
        if !(bn > 0.0 && bn.is_finite()) {
            return None;
        }
        for (&pi, bi) in perm.iter().zip(b.iter()) {
            y[pi] = bi / bn;
        }
    }
    Some(y)
}

impl PencilWork {
    /// First-order error bound of a computed eigenvalue λ of the state matrix from its pencil
    /// vectors: `2n ε ‖B‖_F κ_B(λ)`, where `B = D⁻¹AD` is the balanced state matrix the QR
    /// iterated on (backward error at most a small multiple of `ε‖B‖`) and
    /// `κ_B = ‖D⁻¹v‖ ‖Dw‖ / |w^H v|` the eigenvalue's condition number in B, with the state
    /// vectors `v = [x; λx]` and `w = [(λM + C)^H y; M^H y]` (so `w^H v = y^H P′(λ) x`).
    /// `None` without a left vector.
    pub(crate) fn error_bound(
        &self,
        lambda: Complex64,
        pair: &PencilPair,
        d: &[f64],
        norm: f64,
    ) -> Option<f64> {
        let n = self.n;
        let (x, y) = (&pair.right, pair.left.as_ref()?);
        // `d` scales the state [q; q̇] the QR ran on. A reduced state (massless coordinates
        // condensed or kept as first-order states, see `crate::massless`) is not of that form:
        // its condition is then estimated on the unscaled pencil.
        let scaled = d.len() == 2 * n;
        let d = |k: usize| if scaled { d[k] } else { 1.0 };
        let zero = Complex64::new(0.0, 0.0);
        let (mut vv, mut ww, mut wv) = (0.0, 0.0, zero);
        for (j, &xj) in x.iter().enumerate().take(n) {
            // (M^H y)_j and (C^H y)_j: column j of the row-major M, C.
            let (mut my, mut cy) = (zero, zero);
            for (i, &yi) in y.iter().enumerate().take(n) {
                my += self.m[i * n + j] * yi;
                cy += self.c[i * n + j] * yi;
            }
            let w1 = lambda.conj() * my + cy;
            let (v1, v2) = (xj, lambda * xj);
            vv += (v1 / d(j)).norm_sqr() + (v2 / d(n + j)).norm_sqr();
            ww += (w1 * d(j)).norm_sqr() + (my * d(n + j)).norm_sqr();
            wv += w1.conj() * v1 + my.conj() * v2;
        }
        let kappa = (vv * ww).sqrt() / wv.norm();
        Some(capped_bound(n, norm, kappa))
    }
}

/// Accepted inverse-iteration residual `‖P(λ̂)x‖/(n max(|λ|²|M_ij| + |λ||C_ij| + |K_ij|) ‖x‖)`
/// once it stops decreasing.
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
    /// Copies M, C_b + ΩG and K of `mats` (row-major) for the vectors that follow.
    pub(crate) fn load(&mut self, mats: &PencilRef<'_>) {
        let n = mats.n;
        self.n = n;
        for dst in [&mut self.m, &mut self.c, &mut self.k] {
            dst.clear();
            dst.resize(n * n, 0.0);
        }
        // Row-major copies of the column-major storage (every matrix is n × n).
        fn columns(x: &DMatrix<f64>, n: usize) -> impl Iterator<Item = &[f64]> {
            x.as_slice().chunks_exact(n.max(1)).take(n)
        }
        let all = columns(mats.m, n)
            .zip(columns(mats.c_b, n))
            .zip(columns(mats.g, n))
            .zip(columns(mats.k, n));
        for (j, (((m, c), g), k)) in all.enumerate() {
            let rows = m.iter().zip(c).zip(g).zip(k).enumerate();
            for (i, (((&mv, &cv), &gv), &kv)) in rows {
                self.m[i * n + j] = mv;
                self.c[i * n + j] = cv + gv * mats.spin;
                self.k[i * n + j] = kv;
            }
        }
    }
}

/// Steps of inverse iteration before giving up on a vector.
pub(crate) const INVERSE_STEPS: usize = 4;

/// M, C_b, G and K of the pencil at spin speed `spin`: `C(Ω) = C_b + ΩG`. Every matrix is
/// `n × n` (checked by the caller).
pub(crate) struct PencilRef<'a> {
    pub n: usize,
    pub m: &'a DMatrix<f64>,
    pub c_b: &'a DMatrix<f64>,
    pub g: &'a DMatrix<f64>,
    pub spin: f64,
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

/// `2n ε ‖B‖ κ`, at most ‖B‖ (a bound past every eigenvalue's size says nothing; an infinite κ,
/// a defective eigenvalue, gives that).
pub(crate) fn capped_bound(n: usize, norm: f64, kappa: f64) -> f64 {
    let bound = (2 * n) as f64 * f64::EPSILON * norm * kappa;
    if bound.is_finite() {
        bound.min(norm)
    } else {
        norm
    }
}
