//! Mode tracking between neighbouring speeds by the modal assurance criterion (MAC).

use num_complex::Complex64;

use super::modal::Mode;

/// The modal assurance criterion of two complex shapes: `|uᴴv|² / ((uᴴu)(vᴴv))`, in [0, 1];
/// 1 for shapes that differ only by a complex factor.
///
/// ```
/// use num_complex::Complex64 as C;
/// use rotorgen::analysis::mac;
/// let u = [C::new(1.0, 0.0), C::new(0.0, -1.0)];
/// let v = [C::new(0.0, 2.0), C::new(2.0, 0.0)]; // 2i·u
/// assert!((mac(&u, &v) - 1.0).abs() < 1e-15);
/// let w = [C::new(1.0, 0.0), C::new(0.0, 1.0)]; // the opposite whirl
/// assert!(mac(&u, &w) < 1e-15);
/// ```
pub fn mac(u: &[Complex64], v: &[Complex64]) -> f64 {
    let mut dot = Complex64::new(0.0, 0.0);
    let (mut uu, mut vv) = (0.0, 0.0);
    for (a, b) in u.iter().zip(v) {
        dot += a.conj() * b;
        uu += a.norm_sqr();
        vv += b.norm_sqr();
    }
    if uu == 0.0 || vv == 0.0 {
        0.0
    } else {
        dot.norm_sqr() / (uu * vv)
    }
}

/// Pairs the modes of two neighbouring speeds: returns, for each mode of `previous`, the index
/// of its continuation in `next` (or `None`), and its MAC. Greedy on descending MAC, ties
/// broken by closeness of the eigenvalues, so each mode is used once.
pub(crate) fn match_modes(previous: &[Mode], next: &[Mode]) -> Vec<Option<(usize, f64)>> {
    // The shapes' norms once per mode (the MAC below sums them in the same order as `mac`).
    let norm2 = |m: &Mode| m.shape.iter().map(|a| a.norm_sqr()).sum::<f64>();
    let next_norms: Vec<f64> = next.iter().map(norm2).collect();
    let mut pairs: Vec<(f64, f64, usize, usize)> = Vec::with_capacity(previous.len() * next.len());
    for (i, a) in previous.iter().enumerate() {
        let uu = norm2(a);
        for (j, (b, &vv)) in next.iter().zip(&next_norms).enumerate() {
            // Squared distance: only its order matters.
            let distance = (a.eigenvalue - b.eigenvalue).norm_sqr();
            let m = if uu == 0.0 || vv == 0.0 {
                0.0
            } else {
                let dot = a
                    .shape
                    .iter()
                    .zip(&b.shape)
                    .fold(Complex64::new(0.0, 0.0), |acc, (x, y)| acc + x.conj() * y);
                dot.norm_sqr() / (uu * vv)
            };
            pairs.push((m, distance, i, j));
        }
    }
    // Descending MAC, then ascending distance, then the order the pairs were made in (what a
    // stable sort on the first two keys gives).
    pairs.sort_unstable_by(|x, y| {
        y.0.total_cmp(&x.0)
            .then(x.1.total_cmp(&y.1))
            .then(x.2.cmp(&y.2))
            .then(x.3.cmp(&y.3))
    });
    let mut out = vec![None; previous.len()];
    let mut used = vec![false; next.len()];
    let mut left = previous.len().min(next.len());
    for (m, _, i, j) in pairs {
        if left == 0 {
            break;
        }
        if out[i].is_none() && !used[j] {
            out[i] = Some((j, m));
            used[j] = true;
            left -= 1;
        }
    }
    out
}

/// The mode of `candidates` that best continues `reference` (highest MAC).
pub(crate) fn best_match(reference: &[Complex64], candidates: &[Mode]) -> Option<(usize, f64)> {
    candidates
        .iter()
        .enumerate()
        .map(|(j, m)| (j, mac(reference, &m.shape)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}
