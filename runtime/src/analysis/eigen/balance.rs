//! Balancing (Parlett & Reinsch, as LAPACK `dgebal` without permutations): a diagonal
//! similarity `D⁻¹AD`, D made of powers of 2 (exact), that makes each row and column of
//! similar size. Eigenvalues are unchanged; an eigenvector `v′` of the balanced matrix gives
//! `v = D v′` of the original. For badly scaled state matrices (beam models: `M⁻¹K` entries up
//! to ~1e15 next to the identity block; a stiff station next to a soft one; a pencil seen
//! through a diagonal change of scale) it is what keeps the QR iteration accurate for the
//! small eigenvalues. Both back ends balance: faer's on a [`DMatrix`], the small solver on its
//! fixed-stride working array.

use nalgebra::DMatrix;

/// A square matrix that can be balanced: off-diagonal row and column sums, and the scaling of
/// one coordinate.
pub(crate) trait Balanceable {
    /// Dimension.
    fn dim(&self) -> usize;
    /// Σ_{j≠i} |a_ji| (column i) and Σ_{j≠i} |a_ij| (row i).
    fn column_row_sums(&self, i: usize) -> (f64, f64);
    /// Row i divided by f, column i multiplied by f.
    fn scale(&mut self, i: usize, f: f64);
}

impl Balanceable for DMatrix<f64> {
    fn dim(&self) -> usize {
        if self.ncols() == self.nrows() {
            self.nrows()
        } else {
            0
        }
    }

    fn column_row_sums(&self, i: usize) -> (f64, f64) {
        let n = self.nrows();
        let data = self.as_slice();
        // Column i is contiguous (column-major), row i has stride n.
        // Summed in the same order as the fixed-stride form (identical D either way).
        let col = &data[i * n..(i + 1) * n];
        let c: f64 = col[..i].iter().map(|v| v.abs()).sum::<f64>()
            + col[i + 1..].iter().map(|v| v.abs()).sum::<f64>();
        let row = |js: std::ops::Range<usize>| js.map(|j| data[j * n + i].abs()).sum::<f64>();
        let r = row(0..i) + row(i + 1..n);
        (c, r)
    }

    fn scale(&mut self, i: usize, f: f64) {
        let n = self.nrows();
        let data = self.as_mut_slice();
        data[i..].iter_mut().step_by(n).for_each(|v| *v /= f);
        data[i * n..(i + 1) * n].iter_mut().for_each(|v| *v *= f);
    }
}

/// The leading `n × n` block of a row-major fixed-stride array (the small solver's).
pub(crate) struct Leading<'a, const NN: usize> {
    pub h: &'a mut [[f64; NN]; NN],
    pub n: usize,
}

impl<const NN: usize> Balanceable for Leading<'_, NN> {
    fn dim(&self) -> usize {
        self.n
    }

    fn column_row_sums(&self, i: usize) -> (f64, f64) {
        let rows = &self.h[..self.n];
        let (above, rest) = rows.split_at(i);
        let c: f64 = above.iter().map(|row| row[i].abs()).sum::<f64>()
            + rest[1..].iter().map(|row| row[i].abs()).sum::<f64>();
        let row = &rest[0][..self.n];
        let r: f64 = row[..i].iter().map(|v| v.abs()).sum::<f64>()
            + row[i + 1..].iter().map(|v| v.abs()).sum::<f64>();
        (c, r)
    }

    fn scale(&mut self, i: usize, f: f64) {
        let n = self.n;
        let inv = 1.0 / f; // exact: f is a power of 2
        self.h[i][..n].iter_mut().for_each(|v| *v *= inv);
        self.h[..n].iter_mut().for_each(|row| row[i] *= f);
    }
}

/// Balances `a` in place; returns the diagonal of D.
pub(crate) fn balance(a: &mut DMatrix<f64>) -> Vec<f64> {
    let mut d = vec![1.0; a.nrows()];
    balance_into(a, &mut d);
    d
}

/// Balances `a` in place and writes the diagonal of D into `d` (length `a.dim()`).
pub(crate) fn balance_into<A: Balanceable>(a: &mut A, d: &mut [f64]) {
    const RADIX: f64 = 2.0;
    let n = a.dim();
    d.iter_mut().for_each(|x| *x = 1.0);
    // A bounded number of passes (LAPACK converges in a few).
    for _ in 0..100 {
        let mut converged = true;
        for (i, di) in d.iter_mut().enumerate().take(n) {
            let (c, r) = a.column_row_sums(i);
            if c <= 0.0 || r <= 0.0 || !(c + r).is_finite() {
                continue;
            }
            let total = c + r;
            let mut f = 1.0;
            let (mut cs, low, high) = (c, r / RADIX, r * RADIX);
            while cs < low && f < 1e150 {
                f *= RADIX;
                cs *= RADIX * RADIX;
            }
            while cs >= high && f > 1e-150 {
                f /= RADIX;
                cs /= RADIX * RADIX;
            }
            // Accept when the row + column norm drops by 5 % or more.
            if (cs + r / (f * f)) * f < 0.95 * total {
                converged = false;
                *di *= f;
                a.scale(i, f);
            }
        }
        if converged {
            break;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn balancing_is_a_similarity_that_evens_norms() {
        // Badly scaled 3×3: a similarity diag(1, 1e6, 1e-6) of a matrix of ones.
        let s = [1.0, 1e6, 1e-6];
        let a0 = DMatrix::<f64>::from_fn(3, 3, |i, j| (1 + i + j) as f64 * s[j] / s[i]);
        let mut a = a0.clone();
        let d = balance(&mut a);
        // D⁻¹ A₀ D = A.
        for i in 0..3 {
            for j in 0..3 {
                let want = a0[(i, j)] * d[j] / d[i];
                assert!((a[(i, j)] - want).abs() <= 1e-15 * want.abs());
            }
        }
        let spread = |m: &DMatrix<f64>| {
            let v: Vec<f64> = (0..9).map(|k| m[(k / 3, k % 3)].abs()).collect();
            v.iter().copied().fold(0.0, f64::max) / v.iter().copied().fold(f64::MAX, f64::min)
        };
        assert!(spread(&a0) > 1e11 && spread(&a) < 100.0, "{}", spread(&a));
        assert!(d.iter().all(|x| x.log2().fract() == 0.0), "powers of 2");
        // The fixed-stride form gives the same D and the same matrix.
        let mut h = [[0.0f64; 4]; 4];
        for (i, row) in h.iter_mut().enumerate().take(3) {
            for (j, v) in row.iter_mut().enumerate().take(3) {
                *v = a0[(i, j)];
            }
        }
        let mut d2 = [0.0; 3];
        balance_into(&mut Leading { h: &mut h, n: 3 }, &mut d2);
        assert_eq!(d2.to_vec(), d);
        for (i, row) in h.iter().enumerate().take(3) {
            for (j, v) in row.iter().enumerate().take(3) {
                assert_eq!(*v, a[(i, j)]);
            }
        }
    }
}
