//! Banded complex LU with partial pivoting inside the band (LAPACK `zgbtrf`/`zgbtrs`
//! arrangement; a transposed solve is not written yet), for the dynamic stiffness of shaft-line models: a finite-element rotor
//! numbered along the shaft couples each node with its neighbours only, so `K − Ω²M + iΩC`
//! has a small bandwidth and factors in O(n · kl · (kl + ku)) with O(n · (2kl + ku)) memory.
//!
//! # Storage
//! Row `i` keeps columns `i − kl ..= i + ku + kl` (the `kl` extra columns hold the fill of
//! the row swaps). After [`BandedLu::factor`] the upper part holds U and column `c` of row
//! `r > c` the multiplier of step `c`; the row swaps are applied to the right-hand side step
//! by step when solving, as LAPACK does, so earlier multipliers never move.
//!
//! # Singularity
//! Same rule as the dense solver ([`super::linsolve`]): the caller scales each row by its
//! reference size (the size of the terms summed into it before they cancel) and a pivot of
//! at most `tiny` is singular.

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::error::above;

/// A zero (or non-finite) pivot: the matrix is singular to working precision.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct BandSingular;

/// The lower and upper bandwidths `(kl, ku)` of the union of the non-zero patterns of
/// `mats` (all square, the same size): `a_ij = 0` for `i − j > kl` or `j − i > ku`.
pub(crate) fn bandwidth(mats: &[&DMatrix<f64>]) -> (usize, usize) {
    let (mut kl, mut ku) = (0, 0);
    for m in mats {
        // Column-major: column j, rows i.
        for (j, col) in m.as_slice().chunks_exact(m.nrows().max(1)).enumerate() {
            if let Some(first) = col.iter().position(|v| *v != 0.0) {
                ku = ku.max(j.saturating_sub(first));
            }
            if let Some(last) = col.iter().rposition(|v| *v != 0.0) {
                kl = kl.max(last.saturating_sub(j));
            }
        }
    }
    (kl, ku)
}

/// A banded complex matrix and, after [`factor`](Self::factor), its LU factors.
#[derive(Debug, Clone)]
pub(crate) struct BandedLu {
    n: usize,
    kl: usize,
    ku: usize,
    /// Row stride: 2 kl + ku + 1.
    width: usize,
    a: Vec<Complex64>,
    pivots: Vec<usize>,
}

impl BandedLu {
    /// A zero n × n matrix of bandwidths `kl` (below the diagonal) and `ku` (above).
    pub(crate) fn new(n: usize, kl: usize, ku: usize) -> Self {
        let width = 2 * kl + ku + 1;
        BandedLu {
            n,
            kl,
            ku,
            width,
            a: vec![Complex64::default(); n * width],
            pivots: (0..n).collect(),
        }
    }

    /// The size n.
    pub(crate) fn n(&self) -> usize {
        self.n
    }

    /// Index of `(i, j)` in the storage; `j` must be within `i − kl ..= i + ku + kl`.
    #[inline]
    fn at(&self, i: usize, j: usize) -> usize {
        i * self.width + (j + self.kl - i)
    }

    /// The columns of row `i` inside the original band: `i − kl ..= i + ku` (clipped to n).
    pub(crate) fn row_columns(&self, i: usize) -> std::ops::Range<usize> {
        i.saturating_sub(self.kl)..(i + self.ku + 1).min(self.n)
    }

    /// Row `i` of the band, columns [`row_columns`](Self::row_columns), to fill; the fill
    /// columns beyond are zeroed.
    pub(crate) fn row_mut(&mut self, i: usize) -> &mut [Complex64] {
        let cols = self.row_columns(i);
        let (start, len) = (self.at(i, cols.start), cols.len());
        let row = &mut self.a[i * self.width..(i + 1) * self.width];
        let offset = start - i * self.width;
        row[offset + len..]
            .iter_mut()
            .for_each(|v| *v = Complex64::default());
        row[..offset]
            .iter_mut()
            .for_each(|v| *v = Complex64::default());
        &mut self.a[start..start + len]
    }

    /// Factors in place, `P A = L U` with partial pivoting inside the band (largest |re| +
    /// |im| of the column's candidates); a pivot of at most `tiny` (or non-finite) is
    /// [`BandSingular`].
    pub(crate) fn factor(&mut self, tiny: f64) -> Result<(), BandSingular> {
        let (n, kl, ku) = (self.n, self.kl, self.ku);
        let l1 = |v: Complex64| v.re.abs() + v.im.abs();
        for c in 0..n {
            let last_row = (c + kl).min(n - 1);
            let last_col = (c + kl + ku).min(n - 1);
            let (mut piv, mut best) = (c, -1.0);
            for r in c..=last_row {
                let v = l1(self.a[self.at(r, c)]);
                if v > best {
                    (piv, best) = (r, v);
                }
            }
            if !(above(best, tiny) && best.is_finite()) {
                return Err(BandSingular);
            }
            self.pivots[c] = piv;
            if piv != c {
                for j in c..=last_col {
                    let (x, y) = (self.at(c, j), self.at(piv, j));
                    self.a.swap(x, y);
                }
            }
            let inv = self.a[self.at(c, c)].inv();
            for r in c + 1..=last_row {
                let rc = self.at(r, c);
                let f = self.a[rc] * inv;
                self.a[rc] = f;
                if f == Complex64::default() {
                    continue;
                }
                let (pc, rr) = (self.at(c, c + 1), self.at(r, c + 1));
                let len = last_col - c;
                let (lo, hi) = self.a.split_at_mut(rr);
                for (x, u) in hi[..len].iter_mut().zip(&lo[pc..pc + len]) {
                    *x -= f * u;
                }
            }
        }
        Ok(())
    }

    /// Solves `A x = b` in place with the factors of [`factor`](Self::factor).
    pub(crate) fn solve(&self, b: &mut [Complex64]) {
        let (n, kl, ku) = (self.n, self.kl, self.ku);
        for c in 0..n {
            b.swap(c, self.pivots[c]);
            let bc = b[c];
            let last = (c + kl).min(n.saturating_sub(1));
            for (r, x) in b.iter_mut().enumerate().take(last + 1).skip(c + 1) {
                *x -= self.a[self.at(r, c)] * bc;
            }
        }
        for i in (0..n).rev() {
            let mut acc = b[i];
            let last = (i + kl + ku).min(n - 1);
            for (j, x) in b.iter().enumerate().take(last + 1).skip(i + 1) {
                acc -= self.a[self.at(i, j)] * *x;
            }
            b[i] = acc / self.a[self.at(i, i)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::Mat;
    use faer::linalg::solvers::Solve;

    /// A banded test matrix with a weak diagonal (so pivoting must swap rows), entries from a
    /// fixed pseudo-random sequence.
    fn test_matrix(n: usize, kl: usize, ku: usize, seed: u64) -> Vec<Vec<Complex64>> {
        let mut s = seed;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        if i > j + kl || j > i + ku {
                            Complex64::default()
                        } else if i == j {
                            Complex64::new(1e-3 * next(), 1e-3 * next())
                        } else {
                            Complex64::new(next(), next())
                        }
                    })
                    .collect()
            })
            .collect()
    }

    fn banded(a: &[Vec<Complex64>], kl: usize, ku: usize) -> BandedLu {
        let n = a.len();
        let mut lu = BandedLu::new(n, kl, ku);
        for (i, row) in a.iter().enumerate() {
            let cols = lu.row_columns(i);
            lu.row_mut(i).copy_from_slice(&row[cols]);
        }
        lu
    }

    fn dense_solve(a: &[Vec<Complex64>], b: &[Complex64], transposed: bool) -> Vec<Complex64> {
        let n = a.len();
        let m = Mat::<Complex64>::from_fn(n, n, |i, j| if transposed { a[j][i] } else { a[i][j] });
        let rhs = Mat::<Complex64>::from_fn(n, 1, |i, _| b[i]);
        let x = m.partial_piv_lu().solve(&rhs);
        (0..n).map(|i| x[(i, 0)]).collect()
    }

    #[test]
    fn agrees_with_dense_lu_on_indefinite_banded_matrices() {
        for (n, kl, ku, seed) in [
            (1, 0, 0, 1),
            (7, 1, 1, 2),
            (30, 3, 5, 3),
            (60, 7, 7, 4),
            (10, 9, 9, 7),
        ] {
            let a = test_matrix(n, kl, ku, seed);
            let b: Vec<Complex64> = (0..n)
                .map(|i| Complex64::new(1.0 + i as f64, -0.5))
                .collect();
            let mut lu = banded(&a, kl, ku);
            lu.factor(1e-300).unwrap();
            for transposed in [false] {
                let mut x = b.clone();
                lu.solve(&mut x);
                let reference = dense_solve(&a, &b, transposed);
                let scale = reference.iter().map(|v| v.norm()).fold(0.0, f64::max);
                for (u, v) in x.iter().zip(&reference) {
                    assert!(
                        (u - v).norm() <= 1e-10 * scale,
                        "n {n} kl {kl} ku {ku} T {transposed}: {u} vs {v}"
                    );
                }
            }
            // The pivoting did swap rows somewhere (the diagonal is weak).
            if n > 1 && kl > 0 {
                assert!(lu.pivots.iter().enumerate().any(|(i, &p)| p != i));
            }
        }
    }

    #[test]
    fn reports_a_singular_band_and_measures_bandwidth() {
        let mut nan = BandedLu::new(2, 0, 0);
        nan.row_mut(0)[0] = Complex64::new(f64::NAN, 0.0);
        nan.row_mut(1)[0] = Complex64::new(1.0, 0.0);
        assert_eq!(nan.factor(1e-12), Err(BandSingular));
        let m = DMatrix::<f64>::from_fn(
            6,
            6,
            |i, j| if j <= i + 2 && i <= j + 1 { 1.0 } else { 0.0 },
        );
        let d = DMatrix::<f64>::from_fn(6, 6, |i, j| if i == 5 && j == 0 { 1.0 } else { 0.0 });
        assert_eq!(bandwidth(&[&m]), (1, 2));
        assert_eq!(bandwidth(&[&m, &d]), (5, 2));
        assert_eq!(bandwidth(&[&DMatrix::<f64>::zeros(0, 0)]), (0, 0));
    }
}
