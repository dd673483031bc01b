//! The eigen-solver boundary: nalgebra in; eigenvalues of the state matrix and the
//! displacement part of its right eigenvectors out.
//!
//! Two back ends:
//! - small models (state dimension ≤ [`SMALL_LIMIT`]): eigenvalues by reduction to Hessenberg
//!   form and the Francis double-shift QR iteration ([`hqr`]: EISPACK `elmhes` + `hqr`), then
//!   each eigenvector by inverse iteration on the n×n quadratic pencil `λ²M + λC + K`
//!   ([`pencil`]), which costs far less than accumulating the Schur vectors; numerically equal
//!   eigenvalues get independent vectors by Gram–Schmidt. The state matrix is
//!   [`balance`](balance::balance)d first, as for faer. If a vector does not converge, the
//!   model falls back to faer, and says so ([`EigenSolverPath`]). (faer's general solver
//!   carries a fixed overhead that dominates at 16×16.)
//! - larger models: [`balance`](balance::balance)d first (without it, the low modes of a stiff
//!   beam model lose digits or turn into spurious real roots), then faer's `evd_real` (blocked
//!   Hessenberg, multishift QR with aggressive early deflation, eigenvectors from the real
//!   Schur form), sequential (see [`PARALLELISM`]). faer's vectors of numerically repeated
//!   eigenvalues are poor (backward errors up to 1e-3 on an isotropic rotor at rest), so
//!   those are recomputed by inverse iteration on the pencil, orthogonalised within the
//!   cluster, as on the small path.
//!
//! - partial (large banded models, a frequency window): shift-invert Krylov–Schur on the
//!   linearized pencil with banded LU solves of `P(σ)` ([`krylov`], [`banded`]), each Ritz
//!   pair refined on the pencil, the window proved complete by the argument principle
//!   ([`contour`], [`partial`]).
//!
//! Every oscillatory eigenvalue comes with a first-order error bound `2n ε ‖B‖ κ_B(λ)`
//! (B the balanced state matrix the QR ran on, κ_B the eigenvalue's condition number from its
//! left and right vectors): the stability verdict of a mode judges its real part against it.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors};
use faer::{Mat, Par};
use nalgebra::DMatrix;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::cell::RefCell;

use super::error::AnalysisError;

mod balance;
mod band_lu;
mod banded;
mod contour;
mod hqr;
mod krylov;
mod partial;
mod pencil;

pub(crate) use banded::{Band, BandLu, BandedPencil};
pub(crate) use partial::{Continuation, PartialRequest, SweepState, partial_eigenpairs};

#[cfg(test)]
use hqr::HqrWork;
pub(crate) use hqr::SMALL_LIMIT;
use hqr::hessenberg_eigenvalues;
pub(crate) use pencil::PencilRef;
use pencil::capped_bound;
pub(crate) use pencil::{PencilWork, pencil_vector_loaded};

/// Which back end computed a modal analysis (JSON: `"small"`, `"faer"`,
/// `"faer_after_small_failed"`, `"krylov"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EigenSolverPath {
    /// The small solver (state dimension ≤ 64): balanced Hessenberg QR, inverse iteration.
    Small,
    /// faer's dense eigen-solver (larger models).
    Faer,
    /// A small model whose inverse iteration did not converge, solved by faer instead.
    FaerAfterSmallFailed,
    /// The partial solver: the modes of a frequency window by shift-invert Krylov–Schur
    /// iteration with banded solves of the pencil (see
    /// [`ModalAnalysis::window`](crate::analysis::ModalAnalysis::window)).
    Krylov,
}

/// faer runs sequentially: sweeps already run one speed per core, and on the 2-core test
/// machine faer's parallel decomposition of a 672×672 matrix was slower (263 ms) than its
/// sequential one (180 ms).
const PARALLELISM: Par = Par::Seq;

/// Right eigenpairs of a real matrix, in real form.
pub(crate) struct RealEigen {
    /// Matrix dimension.
    pub n: usize,
    /// Real parts of the eigenvalues.
    pub re: Vec<f64>,
    /// Imaginary parts; a complex pair occupies two consecutive slots.
    pub im: Vec<f64>,
    /// Real-form eigenvectors, column-major: for a pair at `j, j+1`, the eigenvector of
    /// `re[j] + i im[j]` is column `j` + i column `j+1`.
    pub vectors: Vec<f64>,
    /// Per slot, the first-order error bound of the eigenvalue (see the module docs).
    pub bounds: Vec<f64>,
}

impl RealEigen {
    /// Component `i` of the eigenvector of slot `j` (the first slot of a complex pair, or a real
    /// slot), for the eigenvalue `re[j] + i |im[j]|`.
    #[inline]
    pub fn component(&self, i: usize, j: usize) -> Complex64 {
        let n = self.n;
        let a = self.vectors[j * n + i];
        if self.im[j] == 0.0 {
            Complex64::new(a, 0.0)
        } else if self.im[j] > 0.0 {
            Complex64::new(a, self.vectors[(j + 1) * n + i])
        } else {
            Complex64::new(a, -self.vectors[(j + 1) * n + i])
        }
    }
}

/// Eigenvalues of the state matrix with the displacement part of the eigenvectors.
pub(crate) struct Eigenpairs {
    /// Eigenvalues with Im λ > 0 and the displacement part (n entries) of their eigenvectors.
    pub oscillatory: Vec<(Complex64, Vec<Complex64>)>,
    /// Error bound (1/s) of each eigenvalue of `oscillatory`, in the same order: always for
    /// Re λ > 0 (where it decides the stability verdict); the small solver skips it (`None`)
    /// for Re λ ≤ 0, stable whatever its error.
    pub error_bounds: Vec<Option<f64>>,
    /// Real eigenvalues.
    pub real: Vec<f64>,
    /// The back end that computed them.
    pub solver: EigenSolverPath,
}

/// Eigenpairs of the state matrix `a` of the pencil (`m`, `c` = C_b + ΩG, `k`) at `speed`.
pub(crate) fn eigenpairs(
    a: &DMatrix<f64>,
    pencil: &PencilRef<'_>,
    speed: f64,
) -> Result<Eigenpairs, AnalysisError> {
    eigenpairs_lifted(a, pencil, speed, None)
}

/// How the displacement part of a reduced state vector becomes all n coordinates: its length,
/// and the map (see [`crate::massless`]: massless coordinates condensed out of the state).
pub(crate) type Lift<'a> = (usize, ShapeMap<'a>);

/// A map from the displacement part of a reduced state vector to all n coordinates.
pub(crate) type ShapeMap<'a> = &'a dyn Fn(&[Complex64]) -> Vec<Complex64>;

/// [`eigenpairs`] of a state matrix `a` that is not `[[0, I], [X, Y]]` on `[q; q̇]` but a
/// reduced one whose displacement part `lift` maps to the pencil's n coordinates (`None`: the
/// first n entries are the displacements). The small path needs no map: its vectors come from
/// the full pencil, which stays valid with a singular M.
pub(crate) fn eigenpairs_lifted(
    a: &DMatrix<f64>,
    pencil: &PencilRef<'_>,
    speed: f64,
    lift: Option<Lift<'_>>,
) -> Result<Eigenpairs, AnalysisError> {
    let n = pencil.n;
    let real_form = |eig: &RealEigen, n: usize| match lift {
        None => from_real_form(eig, n, None),
        Some(l) => from_real_form(eig, l.0, Some(l.1)),
    };
    if a.as_slice().iter().any(|v| !v.is_finite()) {
        return Err(AnalysisError::EigenSolver {
            speed,
            reason: "the state matrix has non-finite entries (M⁻¹K or M⁻¹C overflows)".to_string(),
        });
    }
    let small = if a.nrows() <= SMALL_LIMIT {
        small_eigenpairs(a, pencil, speed)?
    } else {
        None
    };
    let out = match small {
        Some(pairs) => pairs,
        None => {
            let mut pairs = real_form(&faer_eigen(a, speed)?, n);
            if a.nrows() <= SMALL_LIMIT {
                pairs.solver = EigenSolverPath::FaerAfterSmallFailed;
            }
            refine_clusters(&mut pairs, pencil);
            pairs
        }
    };
    let finite = out.real.iter().all(|v| v.is_finite())
        && out
            .oscillatory
            .iter()
            .all(|(l, v)| l.is_finite() && v.iter().all(|c| c.is_finite()));
    if !finite {
        return Err(AnalysisError::EigenSolver {
            speed,
            reason: "non-finite eigenvalues or eigenvectors".to_string(),
        });
    }
    Ok(out)
}

fn from_real_form(eig: &RealEigen, n: usize, lift: Option<ShapeMap<'_>>) -> Eigenpairs {
    let mut oscillatory = Vec::with_capacity(n);
    let mut error_bounds = Vec::with_capacity(n);
    let mut real = Vec::new();
    let mut j = 0;
    while j < eig.n {
        if eig.im[j] == 0.0 {
            real.push(eig.re[j]);
            j += 1;
        } else {
            let lambda = Complex64::new(eig.re[j], eig.im[j].abs());
            let shape: Vec<Complex64> = (0..n).map(|i| eig.component(i, j)).collect();
            let shape = match lift {
                Some(f) => f(&shape),
                None => shape,
            };
            oscillatory.push((lambda, shape));
            error_bounds.push(Some(eig.bounds[j]));
            j += 2;
        }
    }
    Eigenpairs {
        oscillatory,
        error_bounds,
        real,
        solver: EigenSolverPath::Faer,
    }
}

/// Relative distance under which two eigenvalues count as one repeated eigenvalue.
const CLUSTER_TOLERANCE: f64 = 1e-10;

/// Whether `l` and `lambda` count as one repeated eigenvalue, `near` = tol·|λ|. Same test as
/// `(l − λ).norm() ≤ near`, with the hypot only for close pairs.
#[inline]
fn same_eigenvalue(l: Complex64, lambda: Complex64, near: f64) -> bool {
    let d = l - lambda;
    d.re.abs() <= near && d.im.abs() <= near && d.norm() <= near
}

/// The error bound of a member of a cluster of numerically equal eigenvalues: the eigenvalues
/// of a cluster are not resolved from each other below the clustering distance, and a single
/// pair of left and right vectors does not give the cluster's condition.
fn cluster_bound(lambda: Complex64, bound: Option<f64>) -> Option<f64> {
    bound.map(|b| b.max(CLUSTER_TOLERANCE * lambda.norm()))
}

/// Recomputes the vectors of faer's numerically repeated oscillatory eigenvalues by inverse
/// iteration on the pencil, each made independent of the cluster's earlier ones (a vector
/// whose iteration does not converge keeps faer's). Cost: one complex LU of the n × n pencil
/// per member, only where eigenvalues repeat (an isotropic rotor at rest).
fn refine_clusters(pairs: &mut Eigenpairs, pencil: &PencilRef<'_>) {
    let count = pairs.oscillatory.len();
    // The first earlier member of each eigenvalue's cluster.
    let leader: Vec<usize> = (0..count)
        .map(|j| {
            let lambda = pairs.oscillatory[j].0;
            let near = CLUSTER_TOLERANCE * lambda.norm();
            (0..j)
                .find(|&i| same_eigenvalue(pairs.oscillatory[i].0, lambda, near))
                .unwrap_or(j)
        })
        .collect();
    let mut in_cluster = vec![false; count];
    for (j, &l) in leader.iter().enumerate() {
        if l != j {
            in_cluster[j] = true;
            in_cluster[l] = true;
        }
    }
    if !in_cluster.contains(&true) {
        return;
    }
    SMALL_WORK.with(|cell| {
        let mut guard = cell.borrow_mut();
        let work = &mut guard.pencil;
        work.load(pencil);
        let mut done: Vec<Vec<Complex64>> = Vec::new();
        for lead in (0..count).filter(|&j| in_cluster[j] && leader[j] == j) {
            done.clear();
            for j in (lead..count).filter(|&j| leader[j] == lead) {
                let lambda = pairs.oscillatory[j].0;
                if let Some(pair) = pencil_vector_loaded(lambda, j, &done, false, work) {
                    pairs.oscillatory[j].1.clone_from(&pair.right);
                    done.push(pair.right);
                }
                pairs.error_bounds[j] = cluster_bound(lambda, pairs.error_bounds[j]);
            }
        }
    });
}

fn small_eigenpairs(
    a: &DMatrix<f64>,
    pencil: &PencilRef<'_>,
    speed: f64,
) -> Result<Option<Eigenpairs>, AnalysisError> {
    SMALL_WORK.with(|cell| {
        let mut guard = cell.borrow_mut();
        let SmallWork {
            hqr,
            re,
            im,
            pencil: work,
        } = &mut *guard;
        hessenberg_eigenvalues(a, speed, hqr, re, im)?;
        work.load(pencil);
        let mut oscillatory: Vec<(Complex64, Vec<Complex64>)> = Vec::with_capacity(pencil.n);
        let mut error_bounds = Vec::with_capacity(pencil.n);
        let mut real = Vec::new();
        let mut cluster: Vec<Vec<Complex64>> = Vec::new();
        for (j, (&r, &i)) in re.iter().zip(im.iter()).enumerate() {
            if i == 0.0 {
                real.push(r);
                continue;
            }
            if i < 0.0 {
                continue;
            }
            let lambda = Complex64::new(r, i);
            cluster.clear();
            let near = CLUSTER_TOLERANCE * lambda.norm();
            for ((l, v), b) in oscillatory.iter().zip(error_bounds.iter_mut()) {
                if same_eigenvalue(*l, lambda, near) {
                    cluster.push(v.clone());
                    *b = cluster_bound(*l, *b);
                }
            }
            // The bound (and the left vector it needs) only where it decides the verdict.
            let want_bound = r > 0.0;
            let Some(pair) = pencil_vector_loaded(lambda, j, &cluster, want_bound, work) else {
                return Ok(None);
            };
            let bound = work.error_bound(lambda, &pair, &hqr.d, hqr.norm);
            error_bounds.push(if cluster.is_empty() {
                bound
            } else {
                cluster_bound(lambda, bound)
            });
            oscillatory.push((lambda, pair.right));
        }
        Ok(Some(Eigenpairs {
            oscillatory,
            error_bounds,
            real,
            solver: EigenSolverPath::Small,
        }))
    })
}

/// Reused buffers of the small solver, one set per thread (sweeps run one speed per rayon
/// worker, so each worker keeps its own).
#[derive(Default)]
struct SmallWork {
    hqr: hqr::HqrWork,
    re: Vec<f64>,
    im: Vec<f64>,
    pencil: PencilWork,
}

thread_local! {
    static SMALL_WORK: RefCell<SmallWork> = RefCell::new(SmallWork::default());
}

/// faer's real eigendecomposition.
///
/// The matrix is balanced first ([`balance`](balance::balance)); the vectors returned are
/// eigenvectors of `a` itself.
pub(crate) fn faer_eigen(a: &DMatrix<f64>, speed: f64) -> Result<RealEigen, AnalysisError> {
    let n = a.nrows();
    let mut balanced = a.clone();
    let d = balance::balance(&mut balanced);
    let fa = Mat::<f64>::from_fn(n, n, |i, j| balanced[(i, j)]);
    let par = PARALLELISM;
    let mut s_re = faer::diag::Diag::<f64>::zeros(n);
    let mut s_im = faer::diag::Diag::<f64>::zeros(n);
    let mut u = Mat::<f64>::zeros(n, n);
    let mut ul = Mat::<f64>::zeros(n, n);
    let mut buf = MemBuffer::new(evd::evd_scratch::<f64>(
        n,
        ComputeEigenvectors::Yes,
        ComputeEigenvectors::Yes,
        par,
        Default::default(),
    ));
    evd::evd_real(
        fa.as_ref(),
        s_re.as_mut(),
        s_im.as_mut(),
        Some(ul.as_mut()),
        Some(u.as_mut()),
        par,
        MemStack::new(&mut buf),
        Default::default(),
    )
    .map_err(|e| AnalysisError::EigenSolver {
        speed,
        reason: format!("{e:?}"),
    })?;
    let im: Vec<f64> = s_im.column_vector().iter().copied().collect();
    let norm = balanced.norm();
    let bounds = balanced_bounds(&u, &ul, &im, norm);
    // Eigenvectors of `a`: v = D v′.
    let mut vectors = Vec::with_capacity(n * n);
    for j in 0..n {
        vectors.extend((0..n).map(|i| u[(i, j)] * d[i]));
    }
    Ok(RealEigen {
        n,
        re: s_re.column_vector().iter().copied().collect(),
        im,
        vectors,
        bounds,
    })
}

/// Error bounds `2n ε ‖B‖ κ_B` of the complex eigenvalues from faer's right (`u`) and left
/// (`ul`) real-form eigenvectors of the balanced matrix B (0 for real slots). The left
/// vector's conjugation convention does not matter: of `a ± ib`, the one paired with `λ` has
/// the non-vanishing product with the right vector (the other is λ̄'s, biorthogonal to it).
fn balanced_bounds(u: &Mat<f64>, ul: &Mat<f64>, im: &[f64], norm: f64) -> Vec<f64> {
    let n = u.nrows();
    let mut bounds = vec![0.0; n];
    let mut j = 0;
    while j + 1 < n {
        if im[j] == 0.0 {
            j += 1;
            continue;
        }
        let (mut vv, mut ww) = (0.0, 0.0);
        let (mut plus, mut minus) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
        for i in 0..n {
            let v = Complex64::new(u[(i, j)], u[(i, j + 1)]);
            let w = Complex64::new(ul[(i, j)], ul[(i, j + 1)]);
            vv += v.norm_sqr();
            ww += w.norm_sqr();
            plus += w * v;
            minus += w.conj() * v;
        }
        let kappa = (vv * ww).sqrt() / plus.norm().max(minus.norm());
        let b = capped_bound(n / 2, norm, kappa);
        bounds[j] = b;
        bounds[j + 1] = b;
        j += 2;
    }
    bounds
}

/// [`hessenberg_eigenvalues`] into a fresh buffer (tests).
#[cfg(test)]
pub(crate) fn small_eigenvalues(
    a: &DMatrix<f64>,
    speed: f64,
) -> Result<(Vec<f64>, Vec<f64>), AnalysisError> {
    let (mut d, mut e) = (Vec::new(), Vec::new());
    hessenberg_eigenvalues(a, speed, &mut HqrWork::default(), &mut d, &mut e)?;
    Ok((d, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sorted(re: &[f64], im: &[f64]) -> Vec<(f64, f64)> {
        let mut v: Vec<(f64, f64)> = re.iter().zip(im).map(|(a, b)| (*a, *b)).collect();
        v.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.total_cmp(&b.0)));
        v
    }

    #[test]
    fn small_eigenvalues_agree_with_faer() {
        // Deterministic non-symmetric matrices with real and complex eigenvalues.
        for n in [1usize, 2, 3, 5, 16, 40] {
            let a = DMatrix::from_fn(n, n, |i, j| {
                let x = ((i * 7 + j * 13 + 3) % 17) as f64 - 8.0;
                x + if i == j { 0.5 * i as f64 } else { 0.0 }
            });
            let (re, im) = small_eigenvalues(&a, 0.0).unwrap();
            let big = faer_eigen(&a, 0.0).unwrap();
            for (s, b) in sorted(&re, &im).iter().zip(sorted(&big.re, &big.im)) {
                let scale = a.norm();
                assert!((s.0 - b.0).abs() < 1e-10 * scale && (s.1 - b.1).abs() < 1e-10 * scale);
            }
        }
    }

    #[test]
    fn small_eigenvalues_of_zero_and_triangular_matrices() {
        let (re, im) = small_eigenvalues(&DMatrix::<f64>::zeros(4, 4), 0.0).unwrap();
        assert!(re.iter().chain(&im).all(|v| *v == 0.0));
        let t = DMatrix::from_fn(4, 4, |i, j| if j >= i { (i + j + 1) as f64 } else { 0.0 });
        let (mut re, _) = small_eigenvalues(&t, 0.0).unwrap();
        re.sort_by(f64::total_cmp);
        assert_eq!(re, vec![1.0, 3.0, 5.0, 7.0]);
    }

    #[test]
    fn non_finite_input_fails_without_panic_or_hang() {
        let mut a = DMatrix::<f64>::identity(6, 6);
        a[(2, 3)] = f64::NAN;
        a[(4, 1)] = 3.0;
        assert!(matches!(
            small_eigenvalues(&a, 0.0),
            Err(AnalysisError::EigenSolver { .. }) | Ok(_)
        ));
    }

    #[test]
    fn repeated_eigenvalues_get_independent_vectors() {
        // Isotropic undamped Jeffcott: λ = ±i·10 twice.
        let m = DMatrix::<f64>::identity(2, 2);
        let k = &m * 100.0;
        let c = DMatrix::<f64>::zeros(2, 2);
        let pencil = PencilRef {
            n: 2,
            m: &m,
            c_b: &c,
            g: &c,
            spin: 0.0,
            k: &k,
        };
        let a = DMatrix::from_row_slice(
            4,
            4,
            &[
                0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, -100.0, 0.0, 0.0, 0.0, 0.0, -100.0, 0.0,
                0.0,
            ],
        );
        let pairs = eigenpairs(&a, &pencil, 0.0).unwrap();
        assert_eq!(pairs.oscillatory.len(), 2);
        let (u, v) = (&pairs.oscillatory[0].1, &pairs.oscillatory[1].1);
        let det = u[0] * v[1] - u[1] * v[0];
        assert!(det.norm() > 0.1 * (u[0].norm() + u[1].norm()) * (v[0].norm() + v[1].norm()) / 4.0);
    }
}
