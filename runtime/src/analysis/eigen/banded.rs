//! Banded storage of a model's matrices and the complex banded LU of its quadratic pencil
//! `P(λ) = λ²M + λ(C_b + ΩG) + K`.
//!
//! Station rotors and beam models couple each node to its neighbours only, so their matrices
//! are banded: [`Band::of`] detects the bandwidth of the dense matrices once, [`BandedPencil`]
//! keeps only the band (memory O(n × bandwidth)), and [`BandLu`] factors `P(λ)` with partial
//! pivoting (LAPACK `zgbtrf` layout: `kl` extra rows for the fill of the row interchanges) in
//! O(n · kl · (kl + ku)) operations, solves with it or its transpose, and gives its log-det.

use nalgebra::DMatrix;
use num_complex::Complex64;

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
    /// The bandwidth of the union of the nonzero patterns of `mats` (square, same size).
    pub(crate) fn of(mats: &[&DMatrix<f64>]) -> Band {
        let mut band = Band { lower: 0, upper: 0 };
        for m in mats {
            let n = m.nrows();
            for (j, col) in m.as_slice().chunks_exact(n.max(1)).enumerate() {
                // Only the entries outside the band found so far can widen it.
                for (i, &v) in col.iter().enumerate() {
                    if v != 0.0 {
                        if i > j {
                            band.lower = band.lower.max(i - j);
                        } else {
                            band.upper = band.upper.max(j - i);
                        }
                    }
                }
            }
        }
        band
    }
}

/// The band of M, C = C_b + ΩG and K at one speed, row-major by diagonal offset: entry
/// (i, j), `j − i ∈ [−lower, upper]`, at `i · width + (j + lower − i)`.
#[derive(Debug, Clone)]
pub(crate) struct BandedPencil {
    /// Size n.
    pub n: usize,
    /// Bandwidth.
    pub band: Band,
    m: Vec<f64>,
    c: Vec<f64>,
    k: Vec<f64>,
    /// Frobenius norms of M, C and K.
    pub norms: [f64; 3],
}

impl BandedPencil {
    /// The band `band` of `mats` at spin speed `spin` (entries outside it must be zero).
    pub(crate) fn new(mats: &SystemMatrices, spin: f64, band: Band) -> BandedPencil {
        let n = mats.ndof();
        let width = band.lower + band.upper + 1;
        let mut out = BandedPencil {
            n,
            band,
            m: vec![0.0; n * width],
            c: vec![0.0; n * width],
            k: vec![0.0; n * width],
            norms: [0.0; 3],
        };
        for i in 0..n {
            for j in i.saturating_sub(band.lower)..(i + band.upper + 1).min(n) {
                let at = i * width + j + band.lower - i;
                out.m[at] = mats.mass[(i, j)];
                out.c[at] = mats.damping[(i, j)] + spin * mats.gyroscopic[(i, j)];
                out.k[at] = mats.stiffness[(i, j)];
            }
        }
        let fro = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        out.norms = [fro(&out.m), fro(&out.c), fro(&out.k)];
        out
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

    /// `y = (a M + b C + c K) x` for complex coefficients.
    pub(crate) fn combine_mul(
        &self,
        [a, b, c]: [Complex64; 3],
        x: &[Complex64],
        y: &mut [Complex64],
    ) {
        for (i, yi) in y.iter_mut().enumerate().take(self.n) {
            let (lo, hi, at) = self.row_range(i);
            let mut s = Complex64::new(0.0, 0.0);
            for (t, xj) in x[lo..hi].iter().enumerate() {
                let p = at + t;
                s += (a * self.m[p] + b * self.c[p] + c * self.k[p]) * xj;
            }
            *yi = s;
        }
    }

    /// `y = (a M + b C + c K)ᵀ x`.
    pub(crate) fn combine_mul_transposed(
        &self,
        [a, b, c]: [Complex64; 3],
        x: &[Complex64],
        y: &mut [Complex64],
    ) {
        y.iter_mut().for_each(|v| *v = Complex64::new(0.0, 0.0));
        for (i, xi) in x.iter().enumerate().take(self.n) {
            let (lo, hi, at) = self.row_range(i);
            for (t, yj) in y[lo..hi].iter_mut().enumerate() {
                let p = at + t;
                *yj += (a * self.m[p] + b * self.c[p] + c * self.k[p]) * xi;
            }
        }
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

    /// The LU factorization of `P(λ)`.
    pub(crate) fn factor(&self, lambda: Complex64) -> Result<BandLu, SingularPencil> {
        BandLu::factor(self, lambda)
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

/// `P(λ)` has an exactly zero pivot (λ is an eigenvalue to the last bit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SingularPencil;

/// The LU factorization with partial pivoting `P(λ) = Πᵀ L U` of a banded complex matrix,
/// column-major with leading dimension `2 kl + ku + 1`: entry (i, j) of the working matrix at
/// `j · ld + kl + ku + i − j`, U's fill reaching `kl + ku` above the diagonal.
#[derive(Debug, Clone)]
pub(crate) struct BandLu {
    n: usize,
    kl: usize,
    ku: usize,
    ab: Vec<Complex64>,
    pivots: Vec<usize>,
    /// Smallest |U_ii| over the largest |P(λ)_ij|: near ε the shift sits on an eigenvalue.
    pub pivot_ratio: f64,
}

impl BandLu {
    fn ld(&self) -> usize {
        2 * self.kl + self.ku + 1
    }

    #[inline]
    fn at(&self, i: usize, j: usize) -> usize {
        j * self.ld() + self.kl + self.ku + i - j
    }

    fn factor(p: &BandedPencil, lambda: Complex64) -> Result<BandLu, SingularPencil> {
        let (n, kl, ku) = (p.n, p.band.lower, p.band.upper);
        let mut lu = BandLu {
            n,
            kl,
            ku,
            ab: vec![Complex64::new(0.0, 0.0); n * (2 * kl + ku + 1)],
            pivots: vec![0; n],
            pivot_ratio: 1.0,
        };
        let l2 = lambda * lambda;
        let mut amax: f64 = 0.0;
        for i in 0..n {
            let (lo, hi, at) = p.row_range(i);
            for j in lo..hi {
                let q = at + j - lo;
                let v = l2 * p.m[q] + lambda * p.c[q] + p.k[q];
                amax = amax.max(v.norm());
                let idx = lu.at(i, j);
                lu.ab[idx] = v;
            }
        }
        let mut umin = f64::INFINITY;
        for c in 0..n {
            let last = (c + kl).min(n - 1);
            let l1 = |v: Complex64| v.re.abs() + v.im.abs();
            let mut piv = c;
            let mut best = -1.0;
            for r in c..=last {
                let v = l1(lu.ab[lu.at(r, c)]);
                if v > best {
                    (piv, best) = (r, v);
                }
            }
            lu.pivots[c] = piv;
            let right = (c + kl + ku).min(n - 1);
            if piv != c {
                for j in c..=right {
                    let (a, b) = (lu.at(c, j), lu.at(piv, j));
                    lu.ab.swap(a, b);
                }
            }
            let d = lu.ab[lu.at(c, c)];
            if d == Complex64::new(0.0, 0.0) {
                return Err(SingularPencil);
            }
            umin = umin.min(d.norm());
            let inv = d.inv();
            for r in c + 1..=last {
                let idx = lu.at(r, c);
                lu.ab[idx] *= inv;
            }
            for j in c + 1..=right {
                let ucj = lu.ab[lu.at(c, j)];
                if ucj == Complex64::new(0.0, 0.0) {
                    continue;
                }
                let base = lu.at(c + 1, j);
                let lbase = lu.at(c + 1, c);
                for t in 0..last - c {
                    let l = lu.ab[lbase + t];
                    lu.ab[base + t] -= l * ucj;
                }
            }
        }
        lu.pivot_ratio = if amax > 0.0 { umin / amax } else { 0.0 };
        Ok(lu)
    }

    /// Solves `P(λ) x = b` in place.
    #[allow(clippy::needless_range_loop)] // band offsets index both the factor and b
    pub(crate) fn solve(&self, b: &mut [Complex64]) {
        let (n, kl) = (self.n, self.kl);
        for c in 0..n {
            b.swap(c, self.pivots[c]);
            let bc = b[c];
            let last = (c + kl).min(n - 1);
            let lbase = self.at(c + 1, c);
            for t in 0..last - c {
                b[c + 1 + t] -= self.ab[lbase + t] * bc;
            }
        }
        for c in (0..n).rev() {
            b[c] /= self.ab[self.at(c, c)];
            let bc = b[c];
            let first = c.saturating_sub(kl + self.ku);
            for r in first..c {
                b[r] -= self.ab[self.at(r, c)] * bc;
            }
        }
    }

    /// Solves `P(λ)ᵀ x = b` in place (no conjugation).
    #[allow(clippy::needless_range_loop)] // band offsets index both the factor and b
    pub(crate) fn solve_transposed(&self, b: &mut [Complex64]) {
        let (n, kl) = (self.n, self.kl);
        for c in 0..n {
            let first = c.saturating_sub(kl + self.ku);
            let mut s = b[c];
            for r in first..c {
                s -= self.ab[self.at(r, c)] * b[r];
            }
            b[c] = s / self.ab[self.at(c, c)];
        }
        for c in (0..n).rev() {
            let last = (c + kl).min(n - 1);
            let lbase = self.at(c + 1, c);
            let mut s = b[c];
            for t in 0..last - c {
                s -= self.ab[lbase + t] * b[c + 1 + t];
            }
            b[c] = s;
            b.swap(c, self.pivots[c]);
        }
    }

    /// `ln det P(λ)`: `ln|det|` as the real part, the argument (not reduced to (−π, π]) as the
    /// imaginary part.
    pub(crate) fn log_det(&self) -> Complex64 {
        let mut s = Complex64::new(0.0, 0.0);
        for c in 0..self.n {
            s += self.ab[self.at(c, c)].ln();
            if self.pivots[c] != c {
                s += Complex64::new(0.0, std::f64::consts::PI);
            }
        }
        s
    }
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
    }

    #[test]
    fn banded_lu_matches_dense_solve_transposed_solve_and_determinant() {
        for (n, kl, ku) in [(1, 0, 0), (5, 1, 1), (12, 2, 3), (20, 4, 1), (7, 6, 6)] {
            let s = mats(n, kl, ku);
            let spin = 1.3;
            let lambda = Complex64::new(-0.4, 1.7);
            let band = Band::of(&[&s.mass, &s.damping, &s.gyroscopic, &s.stiffness]);
            let p = BandedPencil::new(&s, spin, band);
            let lu = p.factor(lambda).unwrap();
            let dense = dense_p(&s, spin, lambda);
            let b: Vec<Complex64> = (0..n)
                .map(|i| Complex64::new(i as f64 + 1.0, 0.5 - i as f64))
                .collect();
            let mut x = b.clone();
            lu.solve(&mut x);
            let r = &dense * DMatrix::from_column_slice(n, 1, &x)
                - DMatrix::from_column_slice(n, 1, &b);
            assert!(
                r.norm() < 1e-12 * dense.norm() * (1.0 + x.iter().map(|v| v.norm()).sum::<f64>())
            );
            let mut y = b.clone();
            lu.solve_transposed(&mut y);
            let r = dense.transpose() * DMatrix::from_column_slice(n, 1, &y)
                - DMatrix::from_column_slice(n, 1, &b);
            assert!(
                r.norm() < 1e-12 * dense.norm() * (1.0 + y.iter().map(|v| v.norm()).sum::<f64>())
            );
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
        }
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
