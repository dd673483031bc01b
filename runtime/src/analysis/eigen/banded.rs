//! Banded storage of a model's matrices and the complex banded LU of its quadratic pencil
//! `P(λ) = λ²M + λ(C_b + ΩG) + K`.
//!
//! Station rotors and beam models couple each node to its neighbours only, so their matrices
//! are banded: [`Band::of`] detects the bandwidth of the dense matrices once, [`BandedPencil`]
//! keeps only the band (memory O(n × bandwidth)), and [`BandLu`] factors `P(λ)` (or the
//! row-equilibrated dynamic stiffness of the forced-response sweeps) with partial pivoting in
//! O(n · kl · (kl + ku)) operations, solves with it or its transpose, and gives its log-det.

use nalgebra::DMatrix;
use num_complex::Complex64;

pub(crate) use super::band_lu::{BandLu, SingularPencil};
use crate::state_space::SystemMatrices;

/// Lower and upper bandwidth: `A[i][j] = 0` for `i > j + lower` or `j > i + upper`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Band {
    /// Sub-diagonals.
    pub lower: usize,
    /// Super-diagonals.
    pub upper: usize,
}

impl Band {
    /// The bandwidth of the union of the nonzero patterns of `mats` (square, same size; a
    /// NaN counts as nonzero).
    pub(crate) fn of(mats: &[&DMatrix<f64>]) -> Band {
        let mut band = Band { lower: 0, upper: 0 };
        for m in mats {
            let n = m.nrows();
            for (j, col) in m.as_slice().chunks_exact(n.max(1)).enumerate() {
                // Only the entries outside the band found so far can widen it: the rows
                // above it (j − i > upper) and below it (i − j > lower).
                let above = j.saturating_sub(band.upper).min(n);
                if let Some(i) = first_nonzero(&col[..above]) {
                    band.upper = j - i;
                }
                let below = (j + band.lower + 1).min(n);
                if let Some(i) = last_nonzero(&col[below..]) {
                    band.lower = below + i - j;
                }
            }
        }
        band
    }
}

/// Whether a chunk holds a nonzero (or NaN) entry: no early exit, so it vectorizes.
fn any_nonzero(chunk: &[f64]) -> bool {
    chunk.iter().fold(false, |a, &v| a | (v != 0.0))
}

/// The index of the first nonzero entry of `v`.
fn first_nonzero(v: &[f64]) -> Option<usize> {
    let (k, chunk) = v.chunks(16).enumerate().find(|(_, c)| any_nonzero(c))?;
    chunk.iter().position(|&x| x != 0.0).map(|p| 16 * k + p)
}

/// The index of the last nonzero entry of `v`.
fn last_nonzero(v: &[f64]) -> Option<usize> {
    let (k, chunk) = v.rchunks(16).enumerate().find(|(_, c)| any_nonzero(c))?;
    let start = v.len() - 16 * k - chunk.len();
    chunk.iter().rposition(|&x| x != 0.0).map(|p| start + p)
}

/// The band of M, C = C_b + ΩG and K at one speed, row-major by diagonal offset: entry
/// (i, j), `j − i ∈ [−lower, upper]`, at `i · width + (j + lower − i)`. C_b and G are kept
/// apart too, so that [`respin`](Self::respin) moves the pencil to another speed without the
/// dense matrices.
#[derive(Debug, Clone)]
pub(crate) struct BandedPencil {
    /// Size n.
    pub n: usize,
    /// Bandwidth.
    pub band: Band,
    m: Vec<f64>,
    c: Vec<f64>,
    k: Vec<f64>,
    cb: Vec<f64>,
    g: Vec<f64>,
    /// The spin speed Ω of `c`.
    spin: f64,
    /// Frobenius norms of M, C and K.
    pub norms: [f64; 3],
}

/// `M x`, `C x` and `K x` of one vector (see [`BandedPencil::products`]).
#[derive(Debug, Clone, Default)]
pub(crate) struct Products {
    pub m: Vec<Complex64>,
    pub c: Vec<Complex64>,
    pub k: Vec<Complex64>,
}

impl Products {
    /// `(a M + b C + c K) x` into `out`.
    pub(crate) fn combine(&self, [a, b, c]: [Complex64; 3], out: &mut Vec<Complex64>) {
        out.clear();
        out.extend(
            self.m
                .iter()
                .zip(&self.c)
                .zip(&self.k)
                .map(|((m, cc), k)| a * m + b * cc + c * k),
        );
    }
}

fn fro(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

impl BandedPencil {
    /// The band `band` of `mats` at spin speed `spin` (entries outside it must be zero).
    pub(crate) fn new(mats: &SystemMatrices, spin: f64, band: Band) -> BandedPencil {
        let n = mats.ndof();
        let width = band.lower + band.upper + 1;
        let take = |x: &DMatrix<f64>| {
            let mut v = vec![0.0; n * width];
            for i in 0..n {
                for j in i.saturating_sub(band.lower)..(i + band.upper + 1).min(n) {
                    v[i * width + j + band.lower - i] = x[(i, j)];
                }
            }
            v
        };
        let mut out = BandedPencil {
            n,
            band,
            m: take(&mats.mass),
            c: Vec::new(),
            k: take(&mats.stiffness),
            cb: take(&mats.damping),
            g: take(&mats.gyroscopic),
            spin: f64::NAN,
            norms: [0.0; 3],
        };
        out.norms = [fro(&out.m), 0.0, fro(&out.k)];
        out.respin(spin);
        out
    }

    /// Whether every stored entry of M, C_b, G and K is finite (of matrices whose band was
    /// detected by [`Band::of`], every entry outside the band is zero: a non-finite entry is
    /// nonzero and so inside the band).
    pub(crate) fn all_finite(&self) -> bool {
        [&self.m, &self.cb, &self.g, &self.k]
            .iter()
            .all(|v| v.iter().fold(true, |ok, x| ok & x.is_finite()))
    }

    /// The same model at spin speed `spin`.
    pub(crate) fn respin(&mut self, spin: f64) {
        if spin.to_bits() == self.spin.to_bits() {
            return;
        }
        self.spin = spin;
        self.c.clear();
        self.c
            .extend(self.cb.iter().zip(&self.g).map(|(b, g)| b + spin * g));
        self.norms[1] = fro(&self.c);
    }

    fn width(&self) -> usize {
        self.band.lower + self.band.upper + 1
    }

    /// The columns `i − lower ..= i + upper` of row `i` inside the matrix, and the offset of
    /// the first in the row's storage.
    fn row_range(&self, i: usize) -> (usize, usize, usize) {
        let lo = i.saturating_sub(self.band.lower);
        let hi = (i + self.band.upper + 1).min(self.n);
        (lo, hi, i * self.width() + lo + self.band.lower - i)
    }

    /// `M x`, `C x` and `K x` in one pass.
    pub(crate) fn products(&self, x: &[Complex64], out: &mut Products) {
        let zero = Complex64::new(0.0, 0.0);
        for v in [&mut out.m, &mut out.c, &mut out.k] {
            v.clear();
            v.resize(self.n, zero);
        }
        for i in 0..self.n {
            let (lo, hi, at) = self.row_range(i);
            let (mut sm, mut sc, mut sk) = (zero, zero, zero);
            let len = hi - lo;
            let (m, c, k) = (
                &self.m[at..at + len],
                &self.c[at..at + len],
                &self.k[at..at + len],
            );
            for (t, xj) in x[lo..hi].iter().enumerate() {
                sm += xj * m[t];
                sc += xj * c[t];
                sk += xj * k[t];
            }
            (out.m[i], out.c[i], out.k[i]) = (sm, sc, sk);
        }
    }

    /// `P'(σ)ᵀ y = (2σM + C)ᵀ y` into `out` (the left vector's inverse iteration).
    pub(crate) fn derivative_transposed(
        &self,
        sigma: Complex64,
        y: &[Complex64],
        out: &mut Vec<Complex64>,
    ) {
        out.clear();
        out.resize(self.n, Complex64::new(0.0, 0.0));
        let two_sigma = 2.0 * sigma;
        for (i, yi) in y.iter().enumerate().take(self.n) {
            let (lo, hi, at) = self.row_range(i);
            let len = hi - lo;
            let (a, b) = (two_sigma * yi, *yi);
            let (m, c) = (&self.m[at..at + len], &self.c[at..at + len]);
            for ((o, m), c) in out[lo..hi].iter_mut().zip(m).zip(c) {
                *o += a * m + b * c;
            }
        }
    }

    /// `Mᵀ x`, `Cᵀ x` and `Kᵀ x` in one pass.
    #[cfg(test)]
    pub(crate) fn products_transposed(&self, x: &[Complex64], out: &mut Products) {
        let zero = Complex64::new(0.0, 0.0);
        for v in [&mut out.m, &mut out.c, &mut out.k] {
            v.clear();
            v.resize(self.n, zero);
        }
        for (i, xi) in x.iter().enumerate().take(self.n) {
            let (lo, hi, at) = self.row_range(i);
            for (t, j) in (lo..hi).enumerate() {
                out.m[j] += xi * self.m[at + t];
                out.c[j] += xi * self.c[at + t];
                out.k[j] += xi * self.k[at + t];
            }
        }
    }

    /// `y = (a M + b C + c K) x` for complex coefficients.
    #[cfg(test)]
    pub(crate) fn combine_mul(&self, coef: [Complex64; 3], x: &[Complex64], y: &mut [Complex64]) {
        let mut p = Products::default();
        self.products(x, &mut p);
        let mut out = Vec::new();
        p.combine(coef, &mut out);
        y.copy_from_slice(&out);
    }

    /// `y = (a M + b C + c K)ᵀ x`.
    #[cfg(test)]
    pub(crate) fn combine_mul_transposed(
        &self,
        coef: [Complex64; 3],
        x: &[Complex64],
        y: &mut [Complex64],
    ) {
        let mut p = Products::default();
        self.products_transposed(x, &mut p);
        let mut out = Vec::new();
        p.combine(coef, &mut out);
        y.copy_from_slice(&out);
    }

    /// `y = M x` and `y = C x` for real vectors (the Krylov iteration's operator).
    pub(crate) fn mul_real(&self, which: Which, x: &[f64], y: &mut [f64]) {
        let data = match which {
            Which::M => &self.m,
            Which::C => &self.c,
        };
        for (i, yi) in y.iter_mut().enumerate().take(self.n) {
            let (lo, hi, at) = self.row_range(i);
            *yi = data[at..at + hi - lo]
                .iter()
                .zip(&x[lo..hi])
                .map(|(a, b)| a * b)
                .sum();
        }
    }

    /// The diagonal entries `(M_ii, K_ii)`.
    pub(crate) fn diagonals(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        let (w, l) = (self.width(), self.band.lower);
        (0..self.n).map(move |i| (self.m[i * w + l], self.k[i * w + l]))
    }

    /// The size of the terms of `P(λ)`: `|λ|²‖M‖ + |λ|‖C‖ + ‖K‖` (Frobenius norms).
    pub(crate) fn scale_at(&self, lambda: Complex64) -> f64 {
        let a = lambda.norm();
        a * a * self.norms[0] + a * self.norms[1] + self.norms[2]
    }

    /// An LU workspace of this pencil's size and band.
    pub(crate) fn workspace(&self) -> BandLu {
        BandLu::new(self.n, self.band.lower, self.band.upper)
    }

    /// The LU factorization of `P(λ)` (an exactly zero pivot is [`SingularPencil`]), unscaled,
    /// with its [`pivot_ratio`](BandLu::pivot_ratio).
    pub(crate) fn factor(&self, lambda: Complex64) -> Result<BandLu, SingularPencil> {
        let mut lu = self.workspace();
        self.factor_unscaled_into(lambda, &mut lu)?;
        Ok(lu)
    }

    /// [`factor`](Self::factor) into a workspace of [`workspace`](Self::workspace), of the
    /// symmetrically scaled `D P(λ) D` (see [`BandLu::fill_quadratic`]; the diagonal's terms
    /// `|λ|²|M_jj| + |λ||C_jj| + |K_jj|` the sizes), so without a pivot ratio. The solves and
    /// the log-det are those of `P(λ)`.
    pub(crate) fn factor_into(
        &self,
        lambda: Complex64,
        lu: &mut BandLu,
    ) -> Result<(), SingularPencil> {
        let (w, l) = (self.width(), self.band.lower);
        let a = lambda.norm();
        let size = |j: usize| {
            let d = j * w + l;
            a * a * self.m[d].abs() + a * self.c[d].abs() + self.k[d].abs()
        };
        lu.fill_quadratic([&self.m, &self.c, &self.k], lambda, size);
        lu.eliminate(0.0, 0.0)
    }

    /// The LU factorization of `P(λ)` unscaled, with the pivot ratio (the shift of the
    /// Krylov iteration).
    fn factor_unscaled_into(
        &self,
        lambda: Complex64,
        lu: &mut BandLu,
    ) -> Result<(), SingularPencil> {
        let l2 = lambda * lambda;
        let real = lambda.im == 0.0;
        let w = self.width();
        let amax = lu.fill(real, true, |i, re, im| {
            let at = i * w;
            let (m, c, k) = (
                &self.m[at..at + w],
                &self.c[at..at + w],
                &self.k[at..at + w],
            );
            for (((r, m), c), k) in re.iter_mut().zip(m).zip(c).zip(k) {
                *r = l2.re * m + lambda.re * c + k;
            }
            if !real {
                for ((r, m), c) in im.iter_mut().zip(m).zip(c) {
                    *r = l2.im * m + lambda.im * c;
                }
            }
        });
        lu.eliminate(amax, 0.0)
    }

    /// The LU factorization of the dynamic stiffness `P(iΩ) = K − Ω²M + iΩ(C_b + ΩG)` at
    /// speed Ω = `spin` (from C_b and G: the pencil's own speed is neither used nor moved),
    /// each row scaled by its reference size (the terms before they cancel: `max_j max(|K_ij| + Ω²|M_ij|, |Ω C_b,ij| + Ω²|G_ij|)`, written to `scale` as
    /// its inverse); a pivot of the scaled matrix of at most `tiny`, or a row of zero or
    /// non-finite size, is [`SingularPencil`].
    pub(crate) fn dynamic_stiffness_into(
        &self,
        spin: f64,
        tiny: f64,
        lu: &mut BandLu,
        scale: &mut [f64],
    ) -> Result<(), SingularPencil> {
        let w2 = spin * spin;
        let w = self.width();
        let mut bad = false;
        // The reference size of each entry, then of the row (two loops: the first has no
        // dependence from entry to entry and vectorizes).
        let mut sizes = vec![0.0f64; w];
        lu.fill(false, false, |i, re, im| {
            let at = i * w;
            let (k, m) = (&self.k[at..at + w], &self.m[at..at + w]);
            let (cb, g) = (&self.cb[at..at + w], &self.g[at..at + w]);
            let len = w.min(re.len()).min(im.len());
            let entries = re[..len]
                .iter_mut()
                .zip(&mut im[..len])
                .zip(&mut sizes[..len])
                .zip(k.iter().zip(m))
                .zip(cb.iter().zip(g));
            for ((((r, i), s), (k, m)), (cb, g)) in entries {
                *r = k - w2 * m;
                *i = spin * cb + w2 * g;
                let a = k.abs() + w2 * m.abs();
                let b = (spin * cb).abs() + w2 * g.abs();
                *s = if a > b { a } else { b };
            }
            let size = sizes[..len]
                .iter()
                .fold(0.0f64, |s, &v| if v > s { v } else { s });
            if !(size > 0.0 && size.is_finite()) {
                bad = true;
                scale[i] = 0.0;
                return;
            }
            let inv = 1.0 / size;
            re.iter_mut().for_each(|v| *v *= inv);
            im.iter_mut().for_each(|v| *v *= inv);
            scale[i] = inv;
        });
        if bad {
            return Err(SingularPencil);
        }
        // (No pivot ratio is asked of this factorization.)
        lu.eliminate(0.0, tiny)
    }
}

/// Which matrix [`BandedPencil::mul_real`] multiplies by.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Which {
    /// The mass matrix.
    M,
    /// `C_b + ΩG`.
    C,
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    fn mats(n: usize, lower: usize, upper: usize) -> SystemMatrices {
        let f = |seed: usize| {
            DMatrix::from_fn(n, n, move |i, j| {
                if i > j + lower || j > i + upper {
                    0.0
                } else {
                    (((i * 31 + j * 17 + seed * 7) % 23) as f64 - 11.0) / 7.0
                        + if i == j { 3.0 } else { 0.0 }
                }
            })
        };
        SystemMatrices {
            mass: f(1),
            damping: f(2),
            gyroscopic: f(3),
            stiffness: f(4),
        }
    }

    fn dense_p(s: &SystemMatrices, spin: f64, l: Complex64) -> DMatrix<Complex64> {
        let n = s.ndof();
        DMatrix::from_fn(n, n, |i, j| {
            l * l * s.mass[(i, j)]
                + l * (s.damping[(i, j)] + spin * s.gyroscopic[(i, j)])
                + s.stiffness[(i, j)]
        })
    }

    #[test]
    fn band_detection() {
        let s = mats(9, 2, 3);
        let b = Band::of(&[&s.mass, &s.stiffness]);
        assert_eq!(b, Band { lower: 2, upper: 3 });
        // Against the entry-by-entry definition: scattered far entries (a NaN among them),
        // on sizes around the scan's chunk of 16.
        for n in [1usize, 5, 16, 17, 40, 70] {
            for seed in 0..6usize {
                let mut a = DMatrix::<f64>::zeros(n, n);
                let mut b = DMatrix::<f64>::zeros(n, n);
                for t in 0..(seed + 1) {
                    let (i, j) = ((t * 37 + seed * 11) % n, (t * 53 + seed * 29 + 3) % n);
                    a[(i, j)] = if t == 2 { f64::NAN } else { 1.0 + t as f64 };
                    b[(j, (i + seed) % n)] = -1.0;
                }
                let mut want = Band { lower: 0, upper: 0 };
                for m in [&a, &b] {
                    for j in 0..n {
                        for i in 0..n {
                            if m[(i, j)] != 0.0 {
                                if i > j {
                                    want.lower = want.lower.max(i - j);
                                } else {
                                    want.upper = want.upper.max(j - i);
                                }
                            }
                        }
                    }
                }
                assert_eq!(Band::of(&[&a, &b]), want, "n {n}, seed {seed}");
            }
        }
    }

    #[test]
    fn banded_lu_matches_dense_solve_transposed_solve_and_determinant() {
        for (n, kl, ku) in [(1, 0, 0), (5, 1, 1), (12, 2, 3), (20, 4, 1), (7, 6, 6)] {
            let s = mats(n, kl, ku);
            let spin = 1.3;
            let lambda = Complex64::new(-0.4, 1.7);
            let band = Band::of(&[&s.mass, &s.damping, &s.gyroscopic, &s.stiffness]);
            let p = BandedPencil::new(&s, spin, band);
            // Unscaled (the Krylov shift's) and scaled (`factor_into`'s) alike.
            let mut scaled = p.workspace();
            p.factor_into(lambda, &mut scaled).unwrap();
            for lu in [p.factor(lambda).unwrap(), scaled] {
                check_lu(&p, &s, spin, lambda, &lu);
            }
        }
    }

    /// Rows and columns of sizes far apart (as translations beside rotations): the scaled
    /// factorization solves and gives the determinant as the unscaled one, with fewer row
    /// interchanges.
    #[test]
    fn scaled_lu_of_rows_far_apart_matches_with_fewer_interchanges() {
        let (n, kl, ku) = (24, 3, 3);
        let mut s = mats(n, kl, ku);
        let size = |i: usize| if i % 4 < 2 { 1.0 } else { 1e-3 };
        for m in [
            &mut s.mass,
            &mut s.damping,
            &mut s.gyroscopic,
            &mut s.stiffness,
        ] {
            for i in 0..n {
                for j in 0..n {
                    m[(i, j)] *= size(i) * size(j);
                }
            }
        }
        let band = Band::of(&[&s.mass, &s.damping, &s.gyroscopic, &s.stiffness]);
        let p = BandedPencil::new(&s, 0.7, band);
        let lambda = Complex64::new(-0.2, 1.1);
        let mut scaled = p.workspace();
        p.factor_into(lambda, &mut scaled).unwrap();
        let unscaled = p.factor(lambda).unwrap();
        let swaps = |lu: &BandLu| {
            lu.pivots()
                .iter()
                .enumerate()
                .filter(|(c, r)| c != *r)
                .count()
        };
        assert!(
            swaps(&scaled) < swaps(&unscaled),
            "{} vs {}",
            swaps(&scaled),
            swaps(&unscaled)
        );
        for lu in [unscaled, scaled] {
            check_lu(&p, &s, 0.7, lambda, &lu);
        }
    }

    /// `lu` (of `p` at `lambda`) solves, solves transposed and gives the determinant as the
    /// dense LU of `s` does.
    fn check_lu(p: &BandedPencil, s: &SystemMatrices, spin: f64, lambda: Complex64, lu: &BandLu) {
        let n = s.ndof();
        let dense = dense_p(s, spin, lambda);
        let b: Vec<Complex64> = (0..n)
            .map(|i| Complex64::new(i as f64 + 1.0, 0.5 - i as f64))
            .collect();
        let mut x = b.clone();
        lu.solve(&mut x);
        let r =
            &dense * DMatrix::from_column_slice(n, 1, &x) - DMatrix::from_column_slice(n, 1, &b);
        assert!(r.norm() < 1e-12 * dense.norm() * (1.0 + x.iter().map(|v| v.norm()).sum::<f64>()));
        let mut y = b.clone();
        lu.solve_transposed(&mut y);
        let r = dense.transpose() * DMatrix::from_column_slice(n, 1, &y)
            - DMatrix::from_column_slice(n, 1, &b);
        assert!(r.norm() < 1e-12 * dense.norm() * (1.0 + y.iter().map(|v| v.norm()).sum::<f64>()));
        let det = dense.clone().lu().determinant();
        let ld = lu.log_det();
        let ours = ld.exp();
        assert!((ours - det).norm() < 1e-10 * det.norm(), "{ours} vs {det}");
        // The product forms agree.
        let mut y2 = vec![Complex64::new(0.0, 0.0); n];
        let c = [lambda * lambda, lambda, Complex64::new(1.0, 0.0)];
        p.combine_mul(c, &x, &mut y2);
        for (a, e) in y2.iter().zip(&b) {
            assert!((a - e).norm() < 1e-9 * (1.0 + e.norm()));
        }
        p.combine_mul_transposed(c, &y, &mut y2);
        for (a, e) in y2.iter().zip(&b) {
            assert!((a - e).norm() < 1e-9 * (1.0 + e.norm()));
        }
        // P'(λ)ᵀ y in one pass as from the three products.
        let mut d = Vec::new();
        p.derivative_transposed(lambda, &y, &mut d);
        let two = [
            2.0 * lambda,
            Complex64::new(1.0, 0.0),
            Complex64::new(0.0, 0.0),
        ];
        p.combine_mul_transposed(two, &y, &mut y2);
        for (a, e) in d.iter().zip(&y2) {
            assert!((a - e).norm() <= 1e-13 * (1.0 + e.norm()), "{a} vs {e}");
        }
    }

    /// The forced-response path: the row-equilibrated dynamic stiffness `P(iΩ)` of a band
    /// with a weak diagonal (the pivoting must swap rows) solves as the dense LU does; a zero
    /// row and an undamped resonance met exactly are singular.
    #[test]
    fn dynamic_stiffness_matches_dense_solve_and_reports_resonance() {
        for (n, kl, ku) in [(1, 0, 0), (7, 1, 1), (30, 3, 5), (60, 7, 7), (10, 9, 9)] {
            let mut s = mats(n, kl, ku);
            for i in 0..n {
                s.stiffness[(i, i)] = 1e-3 * (i as f64 + 1.0);
                s.mass[(i, i)] = 1e-3;
                s.damping[(i, i)] = 1e-3;
                s.gyroscopic[(i, i)] = 0.0;
            }
            let spin = 0.7;
            let band = Band::of(&[&s.mass, &s.damping, &s.gyroscopic, &s.stiffness]);
            let p = BandedPencil::new(&s, 0.0, band);
            let mut lu = p.workspace();
            let mut scale = vec![0.0; n];
            p.dynamic_stiffness_into(spin, 1e-300, &mut lu, &mut scale)
                .unwrap();
            let b: Vec<Complex64> = (0..n)
                .map(|i| Complex64::new(1.0 + i as f64, -0.5))
                .collect();
            let mut x: Vec<Complex64> = b.iter().zip(&scale).map(|(v, s)| v * s).collect();
            lu.solve(&mut x);
            let dense = dense_p(&s, spin, Complex64::new(0.0, spin));
            let reference = dense
                .lu()
                .solve(&DMatrix::from_column_slice(n, 1, &b))
                .unwrap();
            let size = reference.iter().map(|v| v.norm()).fold(0.0, f64::max);
            for (u, v) in x.iter().zip(reference.iter()) {
                assert!((u - v).norm() <= 1e-9 * size, "n {n}: {u} vs {v}");
            }
            if n > 1 && kl > 0 {
                assert!(lu.pivots().iter().enumerate().any(|(i, &p)| p != i));
            }
        }
        // Undamped, no gyroscopic term: k = m Ω² on the diagonal is singular at Ω.
        let eye = DMatrix::<f64>::identity(3, 3);
        let z = DMatrix::<f64>::zeros(3, 3);
        let s = SystemMatrices {
            mass: eye.clone(),
            damping: z.clone(),
            gyroscopic: z.clone(),
            stiffness: &eye * 4.0,
        };
        let mut p = BandedPencil::new(&s, 0.0, Band { lower: 0, upper: 0 });
        let (mut lu, mut scale) = (p.workspace(), vec![0.0; 3]);
        assert_eq!(
            p.dynamic_stiffness_into(2.0, 1e-14, &mut lu, &mut scale),
            Err(SingularPencil)
        );
        assert!(
            p.dynamic_stiffness_into(1.0, 1e-14, &mut lu, &mut scale)
                .is_ok()
        );
        // Moving the pencil's own speed changes nothing here.
        p.respin(2.0);
        assert!(
            p.dynamic_stiffness_into(1.0, 1e-14, &mut lu, &mut scale)
                .is_ok()
        );
        // A zero row.
        let zero = SystemMatrices {
            mass: z.clone(),
            damping: z.clone(),
            gyroscopic: z.clone(),
            stiffness: z,
        };
        let p = BandedPencil::new(&zero, 1.0, Band { lower: 0, upper: 0 });
        assert_eq!(
            p.dynamic_stiffness_into(1.0, 1e-14, &mut lu, &mut scale),
            Err(SingularPencil)
        );
    }

    #[test]
    fn exactly_singular_pencil_is_reported() {
        let z = DMatrix::<f64>::zeros(3, 3);
        let s = SystemMatrices {
            mass: DMatrix::identity(3, 3),
            damping: z.clone(),
            gyroscopic: z.clone(),
            stiffness: z,
        };
        let p = BandedPencil::new(&s, 0.0, Band { lower: 0, upper: 0 });
        assert_eq!(
            p.factor(Complex64::new(0.0, 0.0)).err(),
            Some(SingularPencil)
        );
        assert!(p.factor(Complex64::new(0.5, 0.0)).is_ok());
    }
}
