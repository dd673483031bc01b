//! The LU factorization with partial pivoting of a banded complex matrix (LAPACK
//! `zgbtrf`/`zgbtrs` arrangement), its solves, transposed solves and log-determinant.
//!
//! # Storage
//! Row-major, real and imaginary parts apart (the elimination's row updates are then plain
//! real `axpy`s the compiler vectorizes): row `i` keeps columns `i − kl ..= i + ku + kl`, entry
//! (i, j) at `i · w + j + kl − i` with `w = 2kl + ku + 1`; the last `kl` columns of a row hold
//! the fill of the row interchanges. After the elimination the upper part holds U; the
//! multipliers of step `c` are kept apart, contiguous (`kl` per step), for the solves. The row
//! swaps are applied to the right-hand side step by step when solving, as LAPACK does, so
//! earlier multipliers never move.
//!
//! A factorization at a real point keeps no imaginary part and solves in real arithmetic
//! ([`BandLu::solve_real`]). One [`BandLu`] is a workspace: refactoring reuses its storage.

use num_complex::Complex64;

/// A pivot at most the tolerance (or non-finite): singular to the caller's rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct SingularPencil;

/// A banded LU factorization (see the module docs), reused across factorizations.
#[derive(Debug, Clone)]
pub(crate) struct BandLu {
    n: usize,
    kl: usize,
    ku: usize,
    re: Vec<f64>,
    im: Vec<f64>,
    /// The multipliers of step `c` at `c · kl ..`, for rows `c + 1 ..`.
    l_re: Vec<f64>,
    l_im: Vec<f64>,
    /// The pivot row of the current step (a copy, so that the rows below update without
    /// borrowing the factor twice).
    u_re: Vec<f64>,
    u_im: Vec<f64>,
    pivots: Vec<usize>,
    /// The last column of row `i` of U that can be nonzero (`i + ku` without interchanges,
    /// up to `i + kl + ku` with them: LAPACK's `JU`), so that no step updates known zeros.
    u_last: Vec<usize>,
    /// 1 / U_ii (real and imaginary parts).
    inv_re: Vec<f64>,
    inv_im: Vec<f64>,
    /// The symmetric scaling of [`fill_quadratic`](Self::fill_quadratic): `d_j` at `kl + j`, 1
    /// in the `kl` places before and the `ku` after (the band's columns outside the matrix).
    scale: Vec<f64>,
    /// `Σ log₂ d_j`.
    scale_exponent: i64,
    /// The factored matrix is `D A D`.
    scaled: bool,
    /// The matrix is real (no imaginary part stored or used).
    real: bool,
    /// Smallest |U_ii| over the largest |A_ij|: near ε the matrix is numerically singular
    /// (0 after a [`fill`](Self::fill) without `largest`).
    pub pivot_ratio: f64,
}

/// A product of complex numbers with its binary exponent kept apart (no overflow or
/// underflow however many factors), for logarithms of determinants.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ScaledProduct {
    value: Complex64,
    exponent: i64,
}

impl Default for ScaledProduct {
    fn default() -> Self {
        ScaledProduct {
            value: Complex64::new(1.0, 0.0),
            exponent: 0,
        }
    }
}

impl ScaledProduct {
    /// Multiplies by `z` (a zero or non-finite z makes the product so).
    #[inline]
    pub(crate) fn mul(&mut self, z: Complex64) {
        // Both factors with their larger part in [1, 2): the product cannot overflow.
        let (z, ez) = normalized(z);
        let (v, ev) = normalized(self.value * z);
        self.value = v;
        self.exponent += ez + ev;
    }

    /// `ln` of the product: `ln|·|` as the real part, the argument in (−π, π] as the
    /// imaginary part.
    pub(crate) fn ln(&self) -> Complex64 {
        let l = self.value.ln();
        Complex64::new(l.re + self.exponent as f64 * std::f64::consts::LN_2, l.im)
    }
}

impl BandLu {
    /// An empty workspace for n × n matrices of bandwidths `kl` (below) and `ku` (above).
    pub(crate) fn new(n: usize, kl: usize, ku: usize) -> BandLu {
        let w = 2 * kl + ku + 1;
        BandLu {
            n,
            kl,
            ku,
            re: vec![0.0; n * w],
            im: vec![0.0; n * w],
            l_re: vec![0.0; n * kl],
            l_im: vec![0.0; n * kl],
            u_re: vec![0.0; kl + ku],
            u_im: vec![0.0; kl + ku],
            pivots: (0..n).collect(),
            u_last: vec![0; n],
            inv_re: vec![0.0; n],
            inv_im: vec![0.0; n],
            scale: vec![1.0; n + kl + ku],
            scale_exponent: 0,
            scaled: false,
            real: true,
            pivot_ratio: 1.0,
        }
    }

    fn w(&self) -> usize {
        2 * self.kl + self.ku + 1
    }

    #[inline]
    fn at(&self, i: usize, j: usize) -> usize {
        i * self.w() + j + self.kl - i
    }

    /// Fills the matrix row by row: `row(i, re, im)` writes the whole band of row `i`, the
    /// `kl + ku + 1` columns `i − kl ..= i + ku` (those outside the matrix included, which
    /// must be written as zero: they are never read by the elimination, but the largest
    /// |entry| is taken over them); `real`: the matrix is real (`im` is then ignored).
    /// Returns the largest |entry| when `largest` (for [`pivot_ratio`](Self::pivot_ratio)),
    /// otherwise 0.
    pub(crate) fn fill(
        &mut self,
        real: bool,
        largest: bool,
        mut row: impl FnMut(usize, &mut [f64], &mut [f64]),
    ) -> f64 {
        self.scaled = false;
        self.real = real;
        let (w, band) = (self.w(), self.kl + self.ku + 1);

        let mut amax2: f64 = 0.0;
        let rows = self
            .re
            .chunks_exact_mut(w)
            .zip(self.im.chunks_exact_mut(w))
            .enumerate();
        for (i, (re, im)) in rows {
            // The band, then the fill of the row interchanges (zero before the elimination).
            let (re, re_fill) = re.split_at_mut(band);
            let (im, im_fill) = im.split_at_mut(band);
            re_fill.fill(0.0);
            if !real {
                im_fill.fill(0.0);
            }
            row(i, re, im);
            // (A NaN entry fails the pivot test of the elimination.)
            if !largest {
                continue;
            }
            if real {
                amax2 = re.iter().fold(amax2, |a, v| a.max(v * v));
            } else {
                amax2 = re
                    .iter()
                    .zip(im.iter())
                    .fold(amax2, |a, (x, y)| a.max(x * x + y * y));
            }
        }
        amax2.sqrt()
    }

    /// Fills with `D P(λ) D` for the quadratic `P(λ) = λ²M + λC + K` (`bands`: M, C and K
    /// stored by rows of their `kl + ku + 1` band columns, row i's columns
    /// `i − kl ..= i + ku` at `i · (kl + ku + 1)`, those outside the matrix zero), `d_j` the
    /// power of two nearest `1/√size(j)`, `size(j)` a reference size of row and column j (a
    /// zero or non-finite one leaves them unscaled); no largest entry. Powers of two scale
    /// exactly, so this only changes the pivots: rows of very different sizes (translations
    /// beside rotations) otherwise force row interchanges at most steps, and with them fill
    /// that doubles the elimination's work. The solves and [`log_det`](Self::log_det) undo
    /// the scaling.
    pub(crate) fn fill_quadratic(
        &mut self,
        [m, c, k]: [&[f64]; 3],
        lambda: Complex64,
        size: impl Fn(usize) -> f64,
    ) {
        let mut exponent = 0;
        for (j, d) in self.scale[self.kl..self.kl + self.n].iter_mut().enumerate() {
            let e = half_exponent(size(j));
            *d = power_of_two(-e);
            exponent -= e;
        }
        self.scale_exponent = exponent;
        self.scaled = true;
        self.real = lambda.im == 0.0;
        let (w, band) = (self.w(), self.kl + self.ku + 1);
        let l2 = lambda * lambda;
        for i in 0..self.n {
            let (re, im) = (&mut self.re[i * w..][..w], &mut self.im[i * w..][..w]);
            let at = i * band;
            let (m, c, k) = (&m[at..][..band], &c[at..][..band], &k[at..][..band]);
            let di = self.scale[self.kl + i];
            let dj = &self.scale[i..][..band];
            // Index loops over slices of one length: the compiler vectorizes them.
            for t in 0..band {
                let f = di * dj[t];
                re[t] = (l2.re * m[t] + lambda.re * c[t] + k[t]) * f;
                im[t] = (l2.im * m[t] + lambda.im * c[t]) * f;
            }
            // The fill of the row interchanges.
            re[band..].fill(0.0);
            im[band..].fill(0.0);
        }
    }

    /// Eliminates in place after [`fill`](Self::fill) (`amax` its return value): partial
    /// pivoting on the largest `|re| + |im|` of each column; a pivot of at most `tiny` by
    /// that measure (or non-finite) is [`SingularPencil`].
    pub(crate) fn eliminate(&mut self, amax: f64, tiny: f64) -> Result<(), SingularPencil> {
        let mut umin2 = f64::INFINITY;
        // The last column any row of U so far reaches (LAPACK's `JU`).
        let mut reach = 0;
        for c in 0..self.n {
            let piv = self.pivot(c, tiny)?;
            reach = reach.max((piv + self.ku).min(self.n - 1));
            self.u_last[c] = reach;
            let len = reach - c + 1;
            let d2 = if self.real {
                self.step_real(c, piv, len)
            } else {
                self.step_complex(c, piv, len)
            };
            umin2 = umin2.min(d2);
        }
        self.pivot_ratio = if amax > 0.0 { umin2.sqrt() / amax } else { 0.0 };
        Ok(())
    }

    /// The pivot row of step `c`: the largest `|re| + |im|` of column `c` on and below the
    /// diagonal.
    #[inline]
    fn pivot(&self, c: usize, tiny: f64) -> Result<usize, SingularPencil> {
        let last_row = (c + self.kl).min(self.n - 1);
        let stride = self.w() - 1;
        let first = self.at(c, c);
        let (mut piv, mut best) = (c, -1.0);
        for (t, r) in (c..=last_row).enumerate() {
            let p = first + t * stride;
            let v = if self.real {
                self.re[p].abs()
            } else {
                self.re[p].abs() + self.im[p].abs()
            };
            if v > best {
                (piv, best) = (r, v);
            }
        }
        if best > tiny && best.is_finite() {
            Ok(piv)
        } else {
            Err(SingularPencil)
        }
    }

    /// The row interchange of step `c` (rows `c` and `piv`, columns `c ..= c + len − 1`).
    #[inline]
    fn interchange(&mut self, c: usize, piv: usize, len: usize) {
        self.pivots[c] = piv;
        if piv != c {
            let (a, b) = (self.at(c, c), self.at(piv, c));
            swap_segments(&mut self.re, a, b, len);
            if !self.real {
                swap_segments(&mut self.im, a, b, len);
            }
        }
    }

    /// Step `c` of a complex elimination with pivot row `piv`, columns `c .. c + len`;
    /// returns |U_cc|².
    fn step_complex(&mut self, c: usize, piv: usize, len: usize) -> f64 {
        let (n, kl) = (self.n, self.kl);
        let rows = (c + kl).min(n - 1) - c;
        self.interchange(c, piv, len);
        let dc = self.at(c, c);
        let d = Complex64::new(self.re[dc], self.im[dc]);
        let inv = d.inv();
        (self.inv_re[c], self.inv_im[c]) = (inv.re, inv.im);
        let m = len - 1;
        let stride = self.w() - 1;
        let (ur, ui) = (&mut self.u_re[..m], &mut self.u_im[..m]);
        ur.copy_from_slice(&self.re[dc + 1..dc + len]);
        ui.copy_from_slice(&self.im[dc + 1..dc + len]);
        let (lr, li) = (&mut self.l_re[c * kl..], &mut self.l_im[c * kl..]);
        for t in 0..rows {
            let rc = dc + (t + 1) * stride;
            let f = Complex64::new(self.re[rc], self.im[rc]) * inv;
            (lr[t], li[t]) = (f.re, f.im);
            let yr = &mut self.re[rc + 1..rc + len];
            let yi = &mut self.im[rc + 1..rc + len];
            if f.re != 0.0 || f.im != 0.0 {
                complex_axpy(yr, yi, -f, ur, ui);
            }
        }
        d.norm_sqr()
    }

    /// Step `c` of a real elimination with pivot row `piv`, columns `c .. c + len`; returns
    /// U_cc².
    fn step_real(&mut self, c: usize, piv: usize, len: usize) -> f64 {
        let (n, kl) = (self.n, self.kl);
        let rows = (c + kl).min(n - 1) - c;
        self.interchange(c, piv, len);
        let dc = self.at(c, c);
        let d = self.re[dc];
        let inv = 1.0 / d;
        (self.inv_re[c], self.inv_im[c]) = (inv, 0.0);
        let m = len - 1;
        let stride = self.w() - 1;
        let ur = &mut self.u_re[..m];
        ur.copy_from_slice(&self.re[dc + 1..dc + len]);
        let (lr, li) = (&mut self.l_re[c * kl..], &mut self.l_im[c * kl..]);
        for t in 0..rows {
            let rc = dc + (t + 1) * stride;
            let f = self.re[rc] * inv;
            (lr[t], li[t]) = (f, 0.0);
            if f != 0.0 {
                let y = &mut self.re[rc + 1..rc + len];
                for (y, u) in y.iter_mut().zip(ur.iter()) {
                    *y -= f * u;
                }
            }
        }
        d * d
    }

    /// Solves `A x = b` in place.
    pub(crate) fn solve(&self, b: &mut [Complex64]) {
        let (n, kl) = (self.n, self.kl);
        if n == 0 {
            return;
        }
        self.unscale(b);
        for c in 0..n {
            b.swap(c, self.pivots[c]);
            let bc = b[c];
            let rows = (c + kl).min(n - 1) - c;
            let (lr, li) = (
                &self.l_re[c * kl..c * kl + rows],
                &self.l_im[c * kl..c * kl + rows],
            );
            for ((x, r), i) in b[c + 1..=c + rows].iter_mut().zip(lr).zip(li) {
                *x -= Complex64::new(*r, *i) * bc;
            }
        }
        let w = self.w();
        for i in (0..n).rev() {
            let m = self.u_last[i] - i;
            let p = i * w + self.kl + 1;
            let (ur, ui) = (&self.re[p..p + m], &self.im[p..p + m]);
            let (head, tail) = b.split_at_mut(i + 1);
            let mut acc = head[i];
            if self.real {
                for (u, x) in ur.iter().zip(&tail[..m]) {
                    acc -= x * *u;
                }
            } else {
                for ((r, im), x) in ur.iter().zip(ui).zip(&tail[..m]) {
                    acc -= Complex64::new(*r, *im) * x;
                }
            }
            head[i] = acc * Complex64::new(self.inv_re[i], self.inv_im[i]);
        }
        self.unscale(b);
    }

    /// `b ← D b` (the solves of `D A D` on both sides).
    fn unscale(&self, b: &mut [Complex64]) {
        if self.scaled {
            let d = &self.scale[self.kl..self.kl + self.n];
            b.iter_mut().zip(d).for_each(|(x, d)| *x *= d);
        }
    }

    /// Solves `A x = b` in place for a real factorization.
    pub(crate) fn solve_real(&self, b: &mut [f64]) {
        debug_assert!(self.real);
        let (n, kl) = (self.n, self.kl);
        if n == 0 {
            return;
        }
        let d = &self.scale[kl..kl + n];
        if self.scaled {
            b.iter_mut().zip(d).for_each(|(x, d)| *x *= d);
        }
        for c in 0..n {
            b.swap(c, self.pivots[c]);
            let bc = b[c];
            let rows = (c + kl).min(n - 1) - c;
            for (x, l) in b[c + 1..=c + rows].iter_mut().zip(&self.l_re[c * kl..]) {
                *x -= l * bc;
            }
        }
        let w = self.w();
        for i in (0..n).rev() {
            let m = self.u_last[i] - i;
            let p = i * w + self.kl + 1;
            let acc: f64 = self.re[p..p + m]
                .iter()
                .zip(&b[i + 1..i + 1 + m])
                .map(|(u, x)| u * x)
                .sum();
            b[i] = (b[i] - acc) * self.inv_re[i];
        }
        if self.scaled {
            b.iter_mut().zip(d).for_each(|(x, d)| *x *= d);
        }
    }

    /// Solves `Aᵀ x = b` in place (no conjugation).
    pub(crate) fn solve_transposed(&self, b: &mut [Complex64]) {
        let (n, kl) = (self.n, self.kl);
        if n == 0 {
            return;
        }
        self.unscale(b);
        let w = self.w();
        // Uᵀ z = b, row by row of U: z_i from b_i, then b_j −= U_ij z_i.
        for i in 0..n {
            let z = b[i] * Complex64::new(self.inv_re[i], self.inv_im[i]);
            b[i] = z;
            let m = self.u_last[i] - i;
            let p = i * w + self.kl + 1;
            let (ur, ui) = (&self.re[p..p + m], &self.im[p..p + m]);
            let tail = &mut b[i + 1..i + 1 + m];
            if self.real {
                for (x, u) in tail.iter_mut().zip(ur) {
                    *x -= z * *u;
                }
            } else {
                for ((x, r), im) in tail.iter_mut().zip(ur).zip(ui) {
                    *x -= Complex64::new(*r, *im) * z;
                }
            }
        }
        // Lᵀ, backwards, with the interchanges.
        for c in (0..n).rev() {
            let rows = (c + kl).min(n - 1) - c;
            let (lr, li) = (
                &self.l_re[c * kl..c * kl + rows],
                &self.l_im[c * kl..c * kl + rows],
            );
            let (head, tail) = b.split_at_mut(c + 1);
            let mut s = head[c];
            for ((x, r), i) in tail[..rows].iter().zip(lr).zip(li) {
                s -= Complex64::new(*r, *i) * x;
            }
            head[c] = s;
            b.swap(c, self.pivots[c]);
        }
        self.unscale(b);
    }

    /// The row interchanges (tests).
    #[cfg(test)]
    pub(crate) fn pivots(&self) -> &[usize] {
        &self.pivots
    }

    /// `ln det A`: `ln|det|` as the real part, the argument (in (−π, π]) as the imaginary
    /// part.
    pub(crate) fn log_det(&self) -> Complex64 {
        let mut inverse = ScaledProduct::default();
        let mut swaps = false;
        for c in 0..self.n {
            inverse.mul(Complex64::new(self.inv_re[c], self.inv_im[c]));
            swaps ^= self.pivots[c] != c;
        }
        // det A = det(D A D) / (det D)².
        let l = -inverse.ln()
            - Complex64::new(
                2.0 * self.scale_exponent as f64 * std::f64::consts::LN_2,
                0.0,
            );
        if swaps {
            let arg = l.im + std::f64::consts::PI;
            Complex64::new(
                l.re,
                if arg > std::f64::consts::PI {
                    arg - std::f64::consts::TAU
                } else {
                    arg
                },
            )
        } else {
            l
        }
    }
}

/// `⌊e / 2⌋` for the binary exponent e of `x` (so that `2^−⌊e/2⌋ ≈ 1/√x`); 0 for a zero,
/// subnormal or non-finite x.
fn half_exponent(x: f64) -> i64 {
    if !x.is_normal() {
        return 0;
    }
    let e = ((x.abs().to_bits() >> 52) & 0x7ff) as i64 - 1023;
    e.div_euclid(2)
}

/// `2^e` for −1022 ≤ e ≤ 1023 (exact).
fn power_of_two(e: i64) -> f64 {
    f64::from_bits(((1023 + e) as u64) << 52)
}

/// `(z / 2^e, e)` with the larger part of `z / 2^e` in [1, 2) (exactly: power-of-two
/// scalings, each within range); `(z, 0)` when that part is zero or not finite.
fn normalized(z: Complex64) -> (Complex64, i64) {
    let big = z.re.abs().max(z.im.abs());
    if big.is_subnormal() {
        let (z, e) = normalized(z * power_of_two(54));
        return (z, e - 54);
    }
    if !big.is_normal() {
        return (z, 0);
    }
    let e = ((big.to_bits() >> 52) & 0x7ff) as i64 - 1023;
    let half = e / 2;
    (z * power_of_two(-half) * power_of_two(half - e), e)
}

fn swap_segments(v: &mut [f64], a: usize, b: usize, len: usize) {
    debug_assert!(a < b);
    let (lo, hi) = v.split_at_mut(b);
    lo[a..a + len].swap_with_slice(&mut hi[..len]);
}

#[inline]
fn complex_axpy(yr: &mut [f64], yi: &mut [f64], a: Complex64, xr: &[f64], xi: &[f64]) {
    let n = yr.len();
    let (yi, xr, xi) = (&mut yi[..n], &xr[..n], &xi[..n]);
    for t in 0..n {
        let (p, q) = (xr[t], xi[t]);
        yr[t] += a.re * p - a.im * q;
        yi[t] += a.re * q + a.im * p;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The product of factors far beyond f64's range (as the pivots of a large model) keeps
    /// its logarithm: that of the sum of the factors' logarithms.
    #[test]
    fn scaled_product_of_huge_and_tiny_factors_keeps_its_logarithm() {
        let factors = [
            Complex64::new(3e300, -1e300),
            Complex64::new(1e-300, 2e-301),
            Complex64::new(-7e307, 5e306),
            Complex64::new(1.5e307, 1.5e307),
            Complex64::new(2e-308, -1e-308),
            Complex64::new(0.0, 4e-200),
        ];
        let mut p = ScaledProduct::default();
        for _ in 0..50 {
            for &z in &factors {
                p.mul(z);
            }
        }
        let want: Complex64 = factors.iter().map(|z| z.ln()).sum::<Complex64>() * 50.0;
        let got = p.ln();
        assert!(
            (got.re - want.re).abs() < 1e-9 * want.re.abs().max(1.0),
            "{got} vs {want}"
        );
        let turns = (got.im - want.im) / std::f64::consts::TAU;
        assert!((turns - turns.round()).abs() < 1e-9, "{got} vs {want}");
    }
}
