//! The linear solver of the forced-response sweeps: `(K − Ω²M + iΩ(C_b + ΩG)) Q = F` per
//! speed, dense (LU of the full matrix, `linsolve`) or banded (`banded`:
//! the bandwidth of the four matrices measured once per sweep for a model whose matrices do
//! not depend on the speed, once per speed otherwise).
//!
//! Both paths equilibrate each row by its reference size (the terms before they cancel) and
//! call the matrix singular on the same pivot rule (see `linsolve`).

use nalgebra::DMatrix;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use super::banded::{BandedLu, bandwidth};
use super::error::AnalysisError;
use super::linsolve::{ComplexSolver, PIVOT_TOLERANCE};
use super::unbalance::solve_at;
use crate::state_space::SystemMatrices;

/// Which factorization the forced-response sweeps use. JSON: `"auto"`, `"dense"`, `"banded"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LinearSolver {
    /// Banded when the band is narrow (stored width `2kl + ku + 1` at most a third of n, and
    /// n above 16), dense otherwise.
    #[default]
    Auto,
    /// Dense LU of the full matrix at every speed: O(n³) per speed (the reference path).
    Dense,
    /// Banded LU: O(n kl (kl + ku)) per speed, O(n (2kl + ku)) memory.
    Banded,
}

/// Whether [`LinearSolver::Auto`] takes the banded path for size `n` and bandwidths.
fn band_pays(n: usize, kl: usize, ku: usize) -> bool {
    n > 16 && 3 * (2 * kl + ku + 1) <= n
}

/// The four matrices' band, row by row (stride `kl + ku + 1`, column `j` of row `i` at
/// `i·stride + j + kl − i`), and the LU workspace.
struct Band {
    kl: usize,
    ku: usize,
    k: Vec<f64>,
    m: Vec<f64>,
    c: Vec<f64>,
    g: Vec<f64>,
    lu: BandedLu,
}

impl Band {
    fn of(mats: &SystemMatrices, kl: usize, ku: usize) -> Band {
        let n = mats.ndof();
        let stride = kl + ku + 1;
        let take = |x: &DMatrix<f64>| {
            let mut v = vec![0.0; n * stride];
            for i in 0..n {
                for j in i.saturating_sub(kl)..(i + ku + 1).min(n) {
                    v[i * stride + j + kl - i] = x[(i, j)];
                }
            }
            v
        };
        Band {
            kl,
            ku,
            k: take(&mats.stiffness),
            m: take(&mats.mass),
            c: take(&mats.damping),
            g: take(&mats.gyroscopic),
            lu: BandedLu::new(n, kl, ku),
        }
    }

    /// Solves in place at `spin`: fills, equilibrates, factors, solves.
    fn solve(&mut self, q: &mut [Complex64], spin: f64) -> Result<(), AnalysisError> {
        let n = self.lu.n();
        let (kl, stride) = (self.kl, self.kl + self.ku + 1);
        let w2 = spin * spin;
        let singular = || AnalysisError::SingularDynamicStiffness { speed: spin };
        for (i, qi) in q.iter_mut().enumerate() {
            let cols = self.lu.row_columns(i);
            let base = i * stride + cols.start + kl - i;
            let (k, m) = (&self.k[base..], &self.m[base..]);
            let (c, g) = (&self.c[base..], &self.g[base..]);
            let row = self.lu.row_mut(i);
            let mut size = 0.0f64;
            for (t, d) in row.iter_mut().enumerate() {
                let (k, m, c, g) = (k[t], m[t], c[t], g[t]);
                *d = Complex64::new(k - w2 * m, spin * c + w2 * g);
                size = size.max((k.abs() + w2 * m.abs()).max((spin * c).abs() + w2 * g.abs()));
            }
            if !(size > 0.0 && size.is_finite()) {
                return Err(singular());
            }
            let inv = 1.0 / size;
            row.iter_mut().for_each(|d| *d *= inv);
            *qi *= inv;
        }
        self.lu
            .factor(PIVOT_TOLERANCE * n as f64)
            .map_err(|_| singular())?;
        self.lu.solve(q);
        if q.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(singular())
        }
    }
}

/// The per-sweep solver state: the dense workspace, or the band of a constant model (kept
/// across speeds) or of the last speed's matrices.
pub(crate) struct SweepSolver {
    choice: LinearSolver,
    dense: ComplexSolver,
    band: Option<Band>,
}

impl SweepSolver {
    /// A solver for models of `n` coordinates; `constant`: the matrices of a model that does
    /// not depend on the speed (its band is measured and stored once).
    pub(crate) fn new(n: usize, choice: LinearSolver, constant: Option<&SystemMatrices>) -> Self {
        let mut s = SweepSolver {
            choice,
            dense: ComplexSolver::new(n),
            band: None,
        };
        if let Some(mats) = constant {
            s.band = s.band_for(mats);
        }
        s
    }

    /// The band of `mats` if the choice takes the banded path for it.
    fn band_for(&self, mats: &SystemMatrices) -> Option<Band> {
        if self.choice == LinearSolver::Dense || mats.check_shapes().is_err() {
            return None;
        }
        let (kl, ku) = bandwidth(&[&mats.stiffness, &mats.mass, &mats.damping, &mats.gyroscopic]);
        let wanted = self.choice == LinearSolver::Banded || band_pays(mats.ndof(), kl, ku);
        wanted.then(|| Band::of(mats, kl, ku))
    }

    /// Solves `(K − Ω²M + iΩ(C_b + ΩG)) Q = F` at `spin`; `constant`: whether `mats` are the
    /// constant matrices given to [`new`](Self::new).
    pub(crate) fn solve(
        &mut self,
        mats: &SystemMatrices,
        force: &[Complex64],
        spin: f64,
        constant: bool,
    ) -> Result<Vec<Complex64>, AnalysisError> {
        if !constant {
            self.band = self.band_for(mats);
        }
        let Some(band) = self.band.as_mut() else {
            return solve_at(mats, force, spin, &mut self.dense);
        };
        let mut q = force.to_vec();
        if q.iter().all(|f| *f == Complex64::default()) {
            // As the dense path: no load, no response (even at a singular speed).
            return Ok(q);
        }
        band.solve(&mut q, spin)?;
        Ok(q)
    }
}
