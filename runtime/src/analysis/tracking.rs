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
    let cols = next.len();
    // (MAC, squared eigenvalue distance) of every pair, row-major over (previous, next).
    let mut pairs: Vec<(f64, f64)> = Vec::with_capacity(previous.len() * cols);
    for a in previous {
        let uu = norm2(a);
        for (b, &vv) in next.iter().zip(&next_norms) {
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
            pairs.push((m, distance));
        }
    }
    // Greedy on the order "descending MAC, then ascending distance, then (i, j)": taking the
    // pairs in that order whenever both modes are still free is the same as taking, again and
    // again, the first pair in that order among the free ones, which needs no sort.
    let mut out = vec![None; previous.len()];
    let mut used = vec![false; cols];
    for _ in 0..previous.len().min(cols) {
        let mut best: Option<(usize, usize)> = None;
        for (i, row) in pairs.chunks_exact(cols.max(1)).enumerate() {
            if out[i].is_some() {
                continue;
            }
            for (j, &(m, d)) in row.iter().enumerate() {
                if used[j] {
                    continue;
                }
                let better = match best {
                    None => true,
                    Some((bi, bj)) => {
                        let (bm, bd) = pairs[bi * cols + bj];
                        // Strictly before in the order (ties on both keys keep the earlier pair).
                        m.total_cmp(&bm).is_gt()
                            || (m.total_cmp(&bm).is_eq() && d.total_cmp(&bd).is_lt())
                    }
                };
                if better {
                    best = Some((i, j));
                }
            }
        }
        let Some((i, j)) = best else { break };
        out[i] = Some((j, pairs[i * cols + j].0));
        used[j] = true;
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
