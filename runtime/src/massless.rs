//! Massless coordinates: coordinates without inertia, and the state form of a model that has
//! them.
//!
//! A coordinate is *massless* when its row and its column of M are zero (entries at most
//! [`MASSLESS_TOLERANCE`] × max |M_ij| count as zero): the end rotations of a shaft element of
//! zero density, a bearing housing or a damped support without mass. M is then singular and the
//! usual state matrix `[[0, I], [−M⁻¹K, −M⁻¹C]]` does not exist, but the equations still
//! determine the motion:
//!
//! - a massless coordinate whose rows and columns of C_b and G are zero as well (*condensed*)
//!   obeys a static equation, `K_uu q_u + K_ur q_r = F_u`. It is eliminated exactly (static or
//!   Guyan condensation, exact here because it carries no inertia and no damping):
//!   `K_red = K_rr − K_ru K_uu⁻¹ K_ur` on the retained coordinates r, and recovered as
//!   `q_u = −K_uu⁻¹ K_ur q_r + K_uu⁻¹ F_u` ([`Condensation`]);
//! - a massless coordinate with damping or gyroscopic coupling (*damped*) obeys a first-order
//!   equation and stays a state: on the retained coordinates r (massive a, damped d) the state
//!   is `z = [q_r; q̇_a]`, of dimension `n_r + n_a`, and `ż = A z` with A from the descriptor
//!   form `E ż = F z` ([`StateForm`]). E is invertible when the massive block M_aa and the
//!   damped block C_dd = (C_b + ΩG)_dd are.
//!
//! The finite eigenvalues of this state matrix are exactly the roots of
//! `det(λ²M + λC + K) = 0`: e.g. a disk on a shaft whose end sits on a massless damped support
//! has, per direction, a complex pair and one real root.
//!
//! ```
//! use nalgebra::DMatrix;
//! use rotorgen::{SystemMatrices, massless};
//! // A mass m on a spring k to a massless point, held by a spring kb to the ground.
//! let (m, k, kb) = (2.0, 300.0, 600.0);
//! let mats = SystemMatrices {
//!     mass: DMatrix::from_row_slice(2, 2, &[m, 0.0, 0.0, 0.0]),
//!     damping: DMatrix::zeros(2, 2),
//!     gyroscopic: DMatrix::zeros(2, 2),
//!     stiffness: DMatrix::from_row_slice(2, 2, &[k, -k, -k, k + kb]),
//! };
//! let cond = massless::condense(&mats)?;
//! assert_eq!(cond.partition.condensed, vec![1]);
//! // Springs in series: k kb / (k + kb).
//! assert!((cond.reduced.stiffness[(0, 0)] - k * kb / (k + kb)).abs() < 1e-12);
//! // The massless point follows: q1 = k/(k + kb) q0.
//! let q = cond.expand(&[1.0]);
//! assert!((q[1] - k / (k + kb)).abs() < 1e-15);
//! # Ok::<(), rotorgen::ModelError>(())
//! ```

use nalgebra::DMatrix;

use crate::error::ModelError;
use crate::state_space::SystemMatrices;

/// Relative size (to the largest |entry| of the same matrix) at or under which an entry of M,
/// C_b or G counts as zero when looking for massless coordinates.
pub const MASSLESS_TOLERANCE: f64 = 1e-14;

/// Relative pivot size (to the largest |entry| of the block) under which K_uu, M_aa or C_dd
/// counts as singular.
const PIVOT_TOLERANCE: f64 = 1e-13;

/// The coordinates of a model sorted by their inertia (indices into the model's coordinates,
/// ascending).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Partition {
    /// Coordinates with inertia.
    pub massive: Vec<usize>,
    /// Massless coordinates without damping or gyroscopic coupling: condensed statically.
    pub condensed: Vec<usize>,
    /// Massless coordinates with damping or gyroscopic coupling: first-order states.
    pub damped: Vec<usize>,
}

impl Partition {
    /// True when no coordinate is massless.
    pub fn is_regular(&self) -> bool {
        self.condensed.is_empty() && self.damped.is_empty()
    }

    /// The coordinates left after static condensation (massive and damped), ascending.
    pub fn retained(&self) -> Vec<usize> {
        let mut r: Vec<usize> = self.massive.iter().chain(&self.damped).copied().collect();
        r.sort_unstable();
        r
    }
}

/// Sorts the coordinates of `mats` into massive, condensed and damped ones (see the
/// [module docs](self)). Matrices of different shapes or with non-finite entries are an error.
pub fn partition(mats: &SystemMatrices) -> Result<Partition, ModelError> {
    mats.check_shapes()?;
    mats.check_finite()?;
    let tolerance = |x: &DMatrix<f64>| MASSLESS_TOLERANCE * x.amax();
    let (tm, tc, tg) = (
        tolerance(&mats.mass),
        tolerance(&mats.damping),
        tolerance(&mats.gyroscopic),
    );
    let mut p = Partition::default();
    for i in 0..mats.ndof() {
        if !zero_line(&mats.mass, i, tm) {
            p.massive.push(i);
        } else if zero_line(&mats.damping, i, tc) && zero_line(&mats.gyroscopic, i, tg) {
            p.condensed.push(i);
        } else {
            p.damped.push(i);
        }
    }
    Ok(p)
}

/// Row `i` and column `i` of `x` have no entry above `tol` in magnitude.
fn zero_line(x: &DMatrix<f64>, i: usize, tol: f64) -> bool {
    x.row(i)
        .iter()
        .chain(x.column(i).iter())
        .all(|v| v.abs() <= tol)
}

/// The static condensation of a model's undamped massless coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct Condensation {
    /// How the coordinates were sorted.
    pub partition: Partition,
    /// The retained coordinates (massive and damped), ascending: the order of
    /// [`reduced`](Condensation::reduced).
    pub retained: Vec<usize>,
    /// M, C_b and G restricted to the retained coordinates, and the condensed stiffness
    /// `K_rr − K_ru K_uu⁻¹ K_ur`.
    pub reduced: SystemMatrices,
    /// `R = −K_uu⁻¹ K_ur` (condensed × retained): `q_u = R q_r` without forces on them.
    pub recovery: DMatrix<f64>,
    /// `K_uu⁻¹` (condensed × condensed): a force F_u on the condensed coordinates adds
    /// `K_uu⁻¹ F_u` to q_u.
    pub compliance: DMatrix<f64>,
    /// `−K_ru K_uu⁻¹` (retained × condensed): a force F_u on the condensed coordinates acts on
    /// the retained ones as `F_r + T F_u`.
    pub transfer: DMatrix<f64>,
    ndof: usize,
}

/// Condenses the undamped massless coordinates of `mats` exactly (see the
/// [module docs](self)). Damped massless coordinates are retained.
///
/// A massless coordinate that its static equations do not determine (K_uu singular) is a
/// [`ModelError::MasslessUndetermined`] naming it (by index; see [`ModelError::named`]).
pub fn condense(mats: &SystemMatrices) -> Result<Condensation, ModelError> {
    let partition = partition(mats)?;
    let retained = partition.retained();
    let u = &partition.condensed;
    let k = &mats.stiffness;
    let k_uu = select(k, u, u);
    let k_ur = select(k, u, &retained);
    let k_ru = select(k, &retained, u);
    let compliance = match inverse(&k_uu) {
        Some(inv) => inv,
        None => {
            let index = u[dependent_column(&k_uu)];
            return Err(ModelError::MasslessUndetermined {
                coordinate: format!("q[{index}]"),
                index,
            });
        }
    };
    let recovery = -(&compliance * &k_ur);
    let transfer = -(&k_ru * &compliance);
    let reduced = SystemMatrices {
        mass: select(&mats.mass, &retained, &retained),
        damping: select(&mats.damping, &retained, &retained),
        gyroscopic: select(&mats.gyroscopic, &retained, &retained),
        stiffness: select(k, &retained, &retained) + &transfer * &k_ur,
    };
    Ok(Condensation {
        partition,
        retained,
        reduced,
        recovery,
        compliance,
        transfer,
        ndof: mats.ndof(),
    })
}

impl Condensation {
    /// The number of coordinates of the full model.
    pub fn ndof(&self) -> usize {
        self.ndof
    }

    /// All `n` coordinates from the retained ones (in [`retained`](Condensation::retained)
    /// order), without forces on the condensed coordinates: `q_u = R q_r`.
    pub fn expand<T>(&self, q_r: &[T]) -> Vec<T>
    where
        T: Copy + Default + std::ops::AddAssign + std::ops::Mul<f64, Output = T>,
    {
        let mut q = vec![T::default(); self.ndof];
        for (&i, &v) in self.retained.iter().zip(q_r) {
            q[i] = v;
        }
        for (row, &i) in self.partition.condensed.iter().enumerate() {
            let mut acc = T::default();
            for (col, &v) in q_r.iter().enumerate() {
                acc += v * self.recovery[(row, col)];
            }
            q[i] = acc;
        }
        q
    }

    /// Forces on all `n` coordinates (`n × cols`) as forces on the retained ones:
    /// `F_r + T F_u`.
    pub fn reduce_force(&self, f: &DMatrix<f64>) -> DMatrix<f64> {
        let all: Vec<usize> = (0..f.ncols()).collect();
        select(f, &self.retained, &all)
            + &self.transfer * select(f, &self.partition.condensed, &all)
    }
}

/// `x[rows, cols]`.
fn select(x: &DMatrix<f64>, rows: &[usize], cols: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), cols.len(), |i, j| x[(rows[i], cols[j])])
}

/// The inverse of `x` by LU, or `None` when a pivot is below [`PIVOT_TOLERANCE`] × max |x_ij|.
fn inverse(x: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    if x.is_empty() {
        return Some(x.clone());
    }
    let lu = x.clone().lu();
    nonsingular(&lu.u(), x.amax()).then(|| lu.try_inverse())?
}

/// Whether `x` is empty or its LU has no pivot below [`PIVOT_TOLERANCE`] × max |x_ij|.
fn invertible(x: &DMatrix<f64>) -> bool {
    x.is_empty() || nonsingular(&x.clone().lu().u(), x.amax())
}

fn nonsingular(u: &DMatrix<f64>, scale: f64) -> bool {
    (0..u.nrows()).all(|i| u[(i, i)].abs() > PIVOT_TOLERANCE * scale)
}

/// The first column of a singular `x` that depends on the columns before it (rank test by
/// SVD; only on the error path).
fn dependent_column(x: &DMatrix<f64>) -> usize {
    let scale = x.amax();
    (0..x.ncols())
        .find(|&j| {
            let sv = x.columns(0, j + 1).into_owned().singular_values();
            sv.min() <= PIVOT_TOLERANCE * scale * (x.nrows() as f64)
        })
        .unwrap_or(0)
}

/// The first-order form `ż = A z` of a model with massless coordinates, on the state
/// `z = [q_r; q̇_a]` (retained coordinates, then the velocities of the massive ones).
#[derive(Debug, Clone, PartialEq)]
pub struct StateForm {
    /// The state matrix A (`(n_r + n_a)` square).
    pub matrix: DMatrix<f64>,
    /// The static condensation of the undamped massless coordinates.
    pub condensation: Condensation,
    /// `E⁻¹`-part of the input: `N⁻¹` with `N = [C_r,d | M_r,a]` (retained × retained).
    n_inverse: DMatrix<f64>,
    /// Positions of the damped and the massive coordinates within the retained ones.
    damped_local: Vec<usize>,
    massive_local: Vec<usize>,
}

/// The state form of `mats` at spin speed `spin` (rad/s): undamped massless coordinates
/// condensed, damped ones kept as first-order states (see the [module docs](self)).
///
/// For a model without massless coordinates this is the usual state matrix. Errors: a singular
/// M that has no zero row and column ([`ModelError::SingularMass`]), an undetermined massless
/// coordinate ([`ModelError::MasslessUndetermined`]), damped massless coordinates whose
/// damping block C_dd is singular ([`ModelError::MasslessSingularDamping`]).
///
/// ```
/// use nalgebra::DMatrix;
/// use rotorgen::{SystemMatrices, massless};
/// // A mass on a spring k to a massless point held by a damper c (a Maxwell element).
/// let (m, k, c) = (1.0, 100.0, 5.0);
/// let mats = SystemMatrices {
///     mass: DMatrix::from_row_slice(2, 2, &[m, 0.0, 0.0, 0.0]),
///     damping: DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, c]),
///     gyroscopic: DMatrix::zeros(2, 2),
///     stiffness: DMatrix::from_row_slice(2, 2, &[k, -k, -k, k]),
/// };
/// let form = massless::state_form(&mats, 0.0)?;
/// assert_eq!(form.matrix.nrows(), 3); // [x0, x1, ẋ0]
/// # Ok::<(), rotorgen::ModelError>(())
/// ```
pub fn state_form(mats: &SystemMatrices, spin: f64) -> Result<StateForm, ModelError> {
    let condensation = condense(mats)?;
    let r = &condensation.reduced;
    let (nr, retained) = (condensation.retained.len(), &condensation.retained);
    let local = |set: &[usize]| -> Vec<usize> {
        set.iter()
            .filter_map(|i| retained.iter().position(|r| r == i))
            .collect()
    };
    let massive_local = local(&condensation.partition.massive);
    let damped_local = local(&condensation.partition.damped);
    let m_aa = select(&r.mass, &massive_local, &massive_local);
    if !invertible(&m_aa) {
        return Err(ModelError::SingularMass);
    }
    let c = r.damping_at(spin);
    let c_dd = select(&c, &damped_local, &damped_local);
    if !invertible(&c_dd) {
        let index = condensation.partition.damped[dependent_column(&c_dd)];
        return Err(ModelError::MasslessSingularDamping {
            coordinate: format!("q[{index}]"),
            index,
        });
    }
    // E ż = F z: rows q̇_a = v_a, then N [q̇_d; v̇_a] = −K_r q_r − C_r,a v_a with
    // N = [C_r,d | M_r,a].
    let (nd, na) = (damped_local.len(), massive_local.len());
    let n_mat = DMatrix::from_fn(nr, nr, |i, j| {
        if j < nd {
            c[(i, damped_local[j])]
        } else {
            r.mass[(i, massive_local[j - nd])]
        }
    });
    let n_inverse = n_mat.try_inverse().ok_or(ModelError::SingularMass)?;
    let rhs = DMatrix::from_fn(nr, nr + na, |i, j| {
        if j < nr {
            -r.stiffness[(i, j)]
        } else {
            -c[(i, massive_local[j - nr])]
        }
    });
    let w = &n_inverse * rhs;
    let mut a = DMatrix::zeros(nr + na, nr + na);
    for (k, &i) in massive_local.iter().enumerate() {
        a[(i, nr + k)] = 1.0;
    }
    for (row, &i) in damped_local.iter().enumerate() {
        a.row_mut(i).copy_from(&w.row(row));
    }
    for k in 0..na {
        a.row_mut(nr + k).copy_from(&w.row(nd + k));
    }
    Ok(StateForm {
        matrix: a,
        condensation,
        n_inverse,
        damped_local,
        massive_local,
    })
}

impl StateForm {
    /// The state dimension `n_r + n_a`.
    pub fn dim(&self) -> usize {
        self.matrix.nrows()
    }

    /// The number of retained coordinates n_r (the displacement part of the state).
    pub fn retained(&self) -> usize {
        self.condensation.retained.len()
    }

    /// The input matrix times forces on all `n` coordinates (`n × cols`): the term `B f` of
    /// `ż = A z + B f` (`dim × cols`).
    pub fn input(&self, f: &DMatrix<f64>) -> DMatrix<f64> {
        let w = &self.n_inverse * self.condensation.reduce_force(f);
        let nr = self.retained();
        let mut b = DMatrix::zeros(self.dim(), f.ncols());
        let rows = self.damped_local.iter().copied();
        let rows = rows.chain((0..self.massive_local.len()).map(|k| nr + k));
        for (row, i) in rows.enumerate() {
            b.row_mut(i).copy_from(&w.row(row));
        }
        b
    }
}
