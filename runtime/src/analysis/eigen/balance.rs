//! Balancing (Parlett & Reinsch, as LAPACK `dgebal` without permutations): a diagonal
//! similarity `D⁻¹AD`, D made of powers of 2 (exact), that makes each row and column of
//! similar size. Eigenvalues are unchanged; an eigenvector `v′` of the balanced matrix gives
//! `v = D v′` of the original. For badly scaled state matrices (beam models: `M⁻¹K` entries up
//! to ~1e15 next to the identity block) it is what keeps the QR iteration accurate for the
//! small eigenvalues.

use nalgebra::DMatrix;

/// Balances `a` in place; returns the diagonal of D.
pub(crate) fn balance(a: &mut DMatrix<f64>) -> Vec<f64> {
    const RADIX: f64 = 2.0;
    let n = a.nrows();
    let mut d = vec![1.0; n];
    if n == 0 || a.ncols() != n {
        return d;
    }
    let data = a.as_mut_slice();
    // A bounded number of passes (LAPACK converges in a few).
    for _ in 0..100 {
        let mut converged = true;
        for i in 0..n {
            // Column i is contiguous (column-major), row i has stride n.
            let col = &data[i * n..(i + 1) * n];
            let c: f64 = col[..i].iter().chain(&col[i + 1..]).map(|v| v.abs()).sum();
            let r: f64 = (0..n)
                .filter(|&j| j != i)
                .map(|j| data[j * n + i].abs())
                .sum();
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
                d[i] *= f;
                data[i..].iter_mut().step_by(n).for_each(|v| *v /= f);
                data[i * n..(i + 1) * n].iter_mut().for_each(|v| *v *= f);
            }
        }
        if converged {
            break;
        }
    }
    d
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
    }
}
