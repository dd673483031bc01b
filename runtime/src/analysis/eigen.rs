//! The eigen-solver boundary: nalgebra in, faer's real non-symmetric eigendecomposition inside.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors};
use faer::{Mat, Par};
use nalgebra::DMatrix;
use num_complex::Complex64;

use super::error::AnalysisError;

/// State-matrix sizes from which faer may use the rayon pool inside one decomposition.
const PARALLEL_FROM: usize = 384;

/// Right eigenpairs of a real matrix, in faer's real form.
pub(crate) struct RealEigen {
    /// Real parts of the eigenvalues.
    pub re: Vec<f64>,
    /// Imaginary parts; a complex pair occupies two consecutive slots.
    pub im: Vec<f64>,
    /// Real-form eigenvectors: for a pair at `j, j+1`, the eigenvector of `re[j] + i im[j]` is
    /// column `j` + i column `j+1`.
    pub vectors: Mat<f64>,
}

impl RealEigen {
    /// The eigenvalue with non-negative imaginary part of slot `j` and its eigenvector component
    /// `i`, for the first slot of a complex pair (`im[j] != 0`) or a real slot.
    #[inline]
    pub fn component(&self, i: usize, j: usize) -> Complex64 {
        if self.im[j] == 0.0 {
            Complex64::new(self.vectors[(i, j)], 0.0)
        } else if self.im[j] > 0.0 {
            Complex64::new(self.vectors[(i, j)], self.vectors[(i, j + 1)])
        } else {
            Complex64::new(self.vectors[(i, j)], -self.vectors[(i, j + 1)])
        }
    }
}

/// Eigenvalues and right eigenvectors of the square matrix `a` (the state matrix at `speed`).
pub(crate) fn real_eigen(a: &DMatrix<f64>, speed: f64) -> Result<RealEigen, AnalysisError> {
    let n = a.nrows();
    let fa = Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
    let par = if n >= PARALLEL_FROM { Par::rayon(0) } else { Par::Seq };
    let mut s_re = faer::diag::Diag::<f64>::zeros(n);
    let mut s_im = faer::diag::Diag::<f64>::zeros(n);
    let mut u = Mat::<f64>::zeros(n, n);
    let mut buf = MemBuffer::new(evd::evd_scratch::<f64>(
        n,
        ComputeEigenvectors::No,
        ComputeEigenvectors::Yes,
        par,
        Default::default(),
    ));
    evd::evd_real(
        fa.as_ref(),
        s_re.as_mut(),
        s_im.as_mut(),
        None,
        Some(u.as_mut()),
        par,
        MemStack::new(&mut buf),
        Default::default(),
    )
    .map_err(|e| AnalysisError::EigenSolver { speed, reason: format!("{e:?}") })?;
    let re: Vec<f64> = s_re.column_vector().iter().copied().collect();
    let im: Vec<f64> = s_im.column_vector().iter().copied().collect();
    let vectors_finite = (0..n).all(|j| (0..n).all(|i| u[(i, j)].is_finite()));
    if re.iter().chain(&im).any(|v| !v.is_finite()) || !vectors_finite {
        return Err(AnalysisError::EigenSolver {
            speed,
            reason: "non-finite eigenvalues or eigenvectors".to_string(),
        });
    }
    Ok(RealEigen { re, im, vectors: u })
}
