//! Eigenvalues of a small real matrix: reduction to Hessenberg form by stabilized elementary
//! similarity transformations (EISPACK `elmhes`) and the Francis double-shift QR iteration on
//! the active block (EISPACK `hqr`).
//!
//! The working matrix is an `NN × NN` row-major array whose leading `n × n` block holds the
//! matrix (`NN` the power of two at or above `n`, at most [`SMALL_LIMIT`]): the stride is a
//! constant, so index arithmetic folds and rows are fixed-size arrays.

use nalgebra::DMatrix;

use super::balance::{Leading, balance_into};

use crate::analysis::error::AnalysisError;

/// Largest matrix dimension solved here (larger ones go to faer).
pub(crate) const SMALL_LIMIT: usize = 64;

/// Reused buffer of [`hessenberg_eigenvalues`], and what it leaves for the error bounds.
#[derive(Default)]
pub(crate) struct HqrWork {
    h: Vec<f64>,
    /// The balancing D of the last matrix (`D⁻¹AD` was iterated on).
    pub(crate) d: Vec<f64>,
    /// Frobenius norm of the balanced matrix `D⁻¹AD`.
    pub(crate) norm: f64,
}

/// Why the small solver stopped.
enum QrFailure {
    /// The QR iteration did not converge within this many steps.
    NoConvergence(usize),
    /// The working array could not be laid out (does not happen: the buffer is sized first).
    Workspace,
}

/// Eigenvalues of `a` (dimension at most [`SMALL_LIMIT`]) into `d` (real parts) and `e`
/// (imaginary parts); a complex pair occupies consecutive slots, positive imaginary part first.
///
/// `a` is [balanced](super::balance) first (a diagonal similarity by powers of 2, eigenvalues
/// unchanged): each coordinate on its own scale, so a soft block next to a stiff one, or a
/// pencil seen through a change of scale, keeps its accuracy. D and the balanced matrix's
/// norm are left in `work` ([`HqrWork::d`], [`HqrWork::norm`]).
pub(crate) fn hessenberg_eigenvalues(
    a: &DMatrix<f64>,
    speed: f64,
    work: &mut HqrWork,
    d: &mut Vec<f64>,
    e: &mut Vec<f64>,
) -> Result<(), AnalysisError> {
    let n = a.nrows();
    d.clear();
    d.resize(n, 0.0);
    e.clear();
    e.resize(n, 0.0);
    let result = match n {
        0 => Ok(()),
        1..=2 => eigenvalues_in::<2>(a, work, d, e),
        3..=4 => eigenvalues_in::<4>(a, work, d, e),
        5..=8 => eigenvalues_in::<8>(a, work, d, e),
        9..=16 => eigenvalues_in::<16>(a, work, d, e),
        17..=32 => eigenvalues_in::<32>(a, work, d, e),
        33..=SMALL_LIMIT => eigenvalues_in::<SMALL_LIMIT>(a, work, d, e),
        _ => {
            return Err(AnalysisError::EigenSolver {
                speed,
                reason: format!("matrix of dimension {n} is too large for the small solver"),
            });
        }
    };
    result.map_err(|failure| AnalysisError::EigenSolver {
        speed,
        reason: match failure {
            QrFailure::NoConvergence(steps) => {
                format!("QR iteration did not converge in {steps} steps")
            }
            QrFailure::Workspace => "workspace layout failed".to_string(),
        },
    })
}

/// Copies `a` into an `NN × NN` array in `work`, balances, reduces and iterates.
fn eigenvalues_in<const NN: usize>(
    a: &DMatrix<f64>,
    work: &mut HqrWork,
    d: &mut [f64],
    e: &mut [f64],
) -> Result<(), QrFailure> {
    let n = a.nrows();
    let HqrWork {
        h: buf,
        d: dd,
        norm,
    } = work;
    buf.clear();
    buf.resize(NN * NN, 0.0);
    let (rows, _) = buf.as_chunks_mut::<NN>();
    let Some(h) = rows
        .get_mut(..NN)
        .and_then(|r| <&mut [[f64; NN]; NN]>::try_from(r).ok())
    else {
        return Err(QrFailure::Workspace);
    };
    for (j, col) in a.column_iter().enumerate() {
        for (&v, row) in col.iter().zip(h.iter_mut()) {
            row[j] = v;
        }
    }
    dd.clear();
    dd.resize(n, 1.0);
    balance_into(&mut Leading { h, n }, dd);
    *norm = h[..n]
        .iter()
        .map(|row| row[..n].iter().map(|v| v * v).sum::<f64>())
        .sum::<f64>()
        .sqrt();
    elmhes(h, n);
    hqr(h, n, d, e)
}

/// Reduces the leading `n × n` block of `h` to upper Hessenberg form by stabilized elementary
/// similarity transformations (Gaussian elimination with row/column interchanges; EISPACK
/// `elmhes`). Half the work of Householder reduction; the multipliers are at most 1.
fn elmhes<const NN: usize>(h: &mut [[f64; NN]; NN], n: usize) {
    let mut mult = [0.0f64; NN];
    for m in 1..n.saturating_sub(1) {
        // Pivot: the largest |h[i][m − 1]| for i ≥ m.
        let (mut piv, mut x) = (m, 0.0f64);
        for (i, row) in h[m..n].iter().enumerate() {
            if row[m - 1].abs() > x.abs() {
                x = row[m - 1];
                piv = m + i;
            }
        }
        if x == 0.0 {
            continue;
        }
        if piv != m {
            h.swap(piv, m);
            for row in h[..n].iter_mut() {
                row.swap(piv, m);
            }
        }
        // Rows i > m −= y_i · row m, with y_i = h[i][m − 1]/x ...
        let inv = 1.0 / x;
        let (top, rest) = h.split_at_mut(m + 1);
        let pivot_row = &top[m][m..n];
        let mult = &mut mult[m + 1..n];
        for (row, y) in rest[..n - m - 1].iter_mut().zip(mult.iter_mut()) {
            *y = row[m - 1] * inv;
            row[m - 1] = 0.0;
            if *y != 0.0 {
                for (a, b) in row[m..n].iter_mut().zip(pivot_row) {
                    *a -= *y * b;
                }
            }
        }
        // ... and the inverse on the right: column m += Σ y_i · column i.
        for row in h[..n].iter_mut() {
            let acc: f64 = row[m + 1..n]
                .iter()
                .zip(mult.iter())
                .map(|(a, y)| y * a)
                .sum();
            row[m] += acc;
        }
    }
}

/// Eigenvalues of the upper Hessenberg leading `nn × nn` block of `h` (EISPACK `hqr`).
#[allow(clippy::many_single_char_names)]
fn hqr<const NN: usize>(
    h: &mut [[f64; NN]; NN],
    nn: usize,
    d: &mut [f64],
    e: &mut [f64],
) -> Result<(), QrFailure> {
    let eps = f64::EPSILON;
    let mut exshift = 0.0;
    let mut norm = 0.0;
    for (i, row) in h[..nn].iter().enumerate() {
        norm += row[i.saturating_sub(1)..nn]
            .iter()
            .map(|v| v.abs())
            .sum::<f64>();
    }
    let max_steps = 60 * nn.max(10);
    let mut steps = 0usize;
    let mut iter = 0;
    let mut top = nn;
    while top > 0 {
        let nu = top - 1;
        // Look for a single small subdiagonal element.
        let mut l = nu;
        while l > 0 {
            let mut s = h[l - 1][l - 1].abs() + h[l][l].abs();
            if s == 0.0 {
                s = norm;
            }
            let sub = h[l][l - 1];
            if sub == 0.0 || sub.abs() < eps * s {
                break;
            }
            l -= 1;
        }
        if l == nu {
            // One root.
            d[nu] = h[nu][nu] + exshift;
            e[nu] = 0.0;
            top -= 1;
            iter = 0;
            continue;
        }
        if l + 1 == nu {
            // Two roots.
            let w = h[nu][nu - 1] * h[nu - 1][nu];
            let p = (h[nu - 1][nu - 1] - h[nu][nu]) / 2.0;
            let q = p * p + w;
            let z = q.abs().sqrt();
            let x = h[nu][nu] + exshift;
            if q >= 0.0 {
                let z = if p >= 0.0 { p + z } else { p - z };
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
            top -= 2;
            iter = 0;
            continue;
        }
        // No convergence yet: form the shift.
        let mut x = h[nu][nu];
        let mut y = h[nu - 1][nu - 1];
        let mut w = h[nu][nu - 1] * h[nu - 1][nu];
        if iter == 10 {
            // Wilkinson's ad hoc shift. Every diagonal entry of the unfinished rows 0..=nu is
            // shifted, not only the active block's: the blocks above a split get `exshift`
            // added back when they deflate.
            exshift += x;
            for (i, row) in h.iter_mut().enumerate().take(nu + 1) {
                row[i] -= x;
            }
            let s = h[nu][nu - 1].abs() + h[nu - 1][nu - 2].abs();
            x = 0.75 * s;
            y = x;
            w = -0.4375 * s * s;
        }
        if iter == 30 {
            // MATLAB's ad hoc shift.
            let s = (y - x) / 2.0;
            let s2 = s * s + w;
            if s2 > 0.0 {
                let root = if y < x { -s2.sqrt() } else { s2.sqrt() };
                let shift = x - w / (s + root);
                for (i, row) in h.iter_mut().enumerate().take(nu + 1) {
                    row[i] -= shift;
                }
                exshift += shift;
                x = 0.964;
                y = x;
                w = x;
            }
        }
        iter += 1;
        steps += 1;
        if steps > max_steps {
            return Err(QrFailure::NoConvergence(max_steps));
        }
        // Look for two consecutive small subdiagonal elements. The test is homogeneous in
        // (p, q, r): it runs on them scaled by h(m+1, m)·s, without the divisions, and the
        // scaled first column is formed for the chosen m only.
        let mut m = nu - 2;
        while m > l {
            let zz = h[m][m];
            let (rr, ss) = (x - zz, y - zz);
            let hm = h[m + 1][m];
            let pt = (rr * ss - w) + h[m][m + 1] * hm;
            let qt = (h[m + 1][m + 1] - zz - rr - ss) * hm;
            let rt = h[m + 2][m + 1] * hm;
            let neighbours = h[m - 1][m - 1].abs() + zz.abs() + h[m + 1][m + 1].abs();
            if h[m][m - 1].abs() * (qt.abs() + rt.abs()) < eps * (pt.abs() * neighbours) {
                break;
            }
            m -= 1;
        }
        let z = h[m][m];
        let (r, s) = (x - z, y - z);
        let p = (r * s - w) / h[m + 1][m] + h[m][m + 1];
        let q = h[m + 1][m + 1] - z - r - s;
        let r = h[m + 2][m + 1];
        let s = p.abs() + q.abs() + r.abs();
        for i in m + 2..=nu {
            h[i][i - 2] = 0.0;
            if i > m + 2 {
                h[i][i - 3] = 0.0;
            }
        }
        sweep(h, l, m, nu, [p / s, q / s, r / s]);
    }
    Ok(())
}

/// One double-shift QR step (a bulge chase) on rows `l..=nu`, columns `m..=nu` of the active
/// block, from the scaled first column `first = (p, q, r)`.
#[allow(clippy::many_single_char_names)]
fn sweep<const NN: usize>(h: &mut [[f64; NN]; NN], l: usize, m: usize, nu: usize, first: [f64; 3]) {
    let [mut p, mut q, mut r] = first;
    for k in m..nu {
        let notlast = k != nu - 1;
        let mut x = 0.0;
        if k != m {
            p = h[k][k - 1];
            q = h[k + 1][k - 1];
            r = if notlast { h[k + 2][k - 1] } else { 0.0 };
            x = p.abs() + q.abs() + r.abs();
            if x == 0.0 {
                continue;
            }
            // Scale (p, q, r) to order 1 against over- and underflow: by the power of 2
            // nearest 1/x (exact, and no division on the sweep's critical path), outside the
            // normal range by 1/x itself.
            let exponent = (x.to_bits() >> 52) & 0x7ff;
            let inv = if (1..=2045).contains(&exponent) {
                x = f64::from_bits(exponent << 52);
                f64::from_bits((2046 - exponent) << 52)
            } else {
                1.0 / x
            };
            p *= inv;
            q *= inv;
            r *= inv;
        }
        let mut s = (p * p + q * q + r * r).sqrt();
        if p < 0.0 {
            s = -s;
        }
        if s == 0.0 {
            continue;
        }
        if k != m {
            h[k][k - 1] = -s * x;
        } else if l != m {
            h[k][k - 1] = -h[k][k - 1];
        }
        p += s;
        let (inv_s, inv_p) = (1.0 / s, 1.0 / p);
        let (x, y, z) = (p * inv_s, q * inv_s, r * inv_s);
        let (q, r) = (q * inv_p, r * inv_p);
        // Rows k, k+1 (, k+2) on columns k..=nu, then columns k, k+1 (, k+2) on rows
        // l..=min(k+3, nu).
        let last = nu.min(k + 3);
        if notlast {
            if let [r0, r1, r2, ..] = &mut h[k..] {
                let (r0, r1, r2) = (&mut r0[k..=nu], &mut r1[k..=nu], &mut r2[k..=nu]);
                for ((a0, a1), a2) in r0.iter_mut().zip(r1.iter_mut()).zip(r2.iter_mut()) {
                    let t = *a0 + q * *a1 + r * *a2;
                    *a0 -= t * x;
                    *a1 -= t * y;
                    *a2 -= t * z;
                }
            }
            for row in &mut h[l..=last] {
                if let [a0, a1, a2, ..] = &mut row[k..] {
                    let t = x * *a0 + y * *a1 + z * *a2;
                    *a0 -= t;
                    *a1 -= t * q;
                    *a2 -= t * r;
                }
            }
        } else {
            if let [r0, r1, ..] = &mut h[k..] {
                let (r0, r1) = (&mut r0[k..=nu], &mut r1[k..=nu]);
                for (a0, a1) in r0.iter_mut().zip(r1.iter_mut()) {
                    let t = *a0 + q * *a1;
                    *a0 -= t * x;
                    *a1 -= t * y;
                }
            }
            for row in &mut h[l..=last] {
                if let [a0, a1, ..] = &mut row[k..] {
                    let t = x * *a0 + y * *a1;
                    *a0 -= t;
                    *a1 -= t * q;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eigenvalues(a: &DMatrix<f64>) -> Vec<(f64, f64)> {
        let (mut d, mut e) = (Vec::new(), Vec::new());
        hessenberg_eigenvalues(a, 0.0, &mut HqrWork::default(), &mut d, &mut e).unwrap();
        let mut v: Vec<(f64, f64)> = d.into_iter().zip(e).collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        v
    }

    /// A triangular block above a shifted cyclic permutation block `P + 2I`: the double-shift
    /// QR stalls on it (both shifts are 2 and `(P + 2I − 2I)²` is orthogonal) until the
    /// exceptional shift, which then must also move the block above the split, or that
    /// block's eigenvalues come out shifted by it.
    #[test]
    fn exceptional_shift_below_a_split_keeps_the_upper_block_right() {
        #[rustfmt::skip]
        let a = DMatrix::from_row_slice(6, 6, &[
            5.0, 1.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 7.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 2.0, 0.0, 0.0, 1.0,
            0.0, 0.0, 1.0, 2.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 1.0, 2.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 1.0, 2.0,
        ]);
        let expected = [
            (1.0, 0.0),
            (2.0, -1.0),
            (2.0, 1.0),
            (3.0, 0.0),
            (5.0, 0.0),
            (7.0, 0.0),
        ];
        for ((re, im), (er, ei)) in eigenvalues(&a).into_iter().zip(expected) {
            assert!(
                (re - er).abs() < 1e-12 && (im - ei).abs() < 1e-12,
                "{re} {im}"
            );
        }
    }

    /// Every bucket size (the working array's stride is the next power of two).
    #[test]
    fn every_dimension_up_to_the_limit_matches_its_diagonal() {
        for n in 1..=SMALL_LIMIT {
            // Upper triangular with distinct diagonal, then a similarity by a unit lower
            // bidiagonal matrix to make it full: eigenvalues 1..=n.
            let t = DMatrix::from_fn(n, n, |i, j| match j.cmp(&i) {
                std::cmp::Ordering::Equal => (i + 1) as f64,
                std::cmp::Ordering::Greater => 0.5 / (1 + j - i) as f64,
                std::cmp::Ordering::Less => 0.0,
            });
            let l = DMatrix::from_fn(n, n, |i, j| f64::from(i == j) + 0.5 * f64::from(i == j + 1));
            let mut l_inv = DMatrix::identity(n, n);
            for i in 1..n {
                for j in 0..i {
                    l_inv[(i, j)] = -0.5 * l_inv[(i - 1, j)];
                }
            }
            let a = &l * t * l_inv;
            let got = eigenvalues(&a);
            for (k, (re, im)) in got.into_iter().enumerate() {
                let want = (k + 1) as f64;
                assert!(
                    (re - want).abs() < 1e-8 * n as f64 && im.abs() < 1e-8,
                    "{n}: {re} {im}"
                );
            }
        }
    }
}
