//! The state-space form and dynamically sized system matrices.

use nalgebra::{DMatrix, Dim, Matrix, Storage};

use crate::error::ModelError;
use crate::station::{self, Station};

/// M, C_b, G and K of a model at one set of parameters, dynamically sized.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemMatrices {
    /// Mass matrix M.
    pub mass: DMatrix<f64>,
    /// Damping C_b.
    pub damping: DMatrix<f64>,
    /// Gyroscopic G.
    pub gyroscopic: DMatrix<f64>,
    /// Stiffness K.
    pub stiffness: DMatrix<f64>,
}

impl SystemMatrices {
    /// The number of degrees of freedom.
    pub fn ndof(&self) -> usize {
        self.mass.nrows()
    }

    /// `C_b + Ω G` at spin speed `spin` (rad/s). C_b and G must have the same shape (nalgebra
    /// panics otherwise); [`state_matrix`](SystemMatrices::state_matrix) and the analyses check
    /// it first.
    pub fn damping_at(&self, spin: f64) -> DMatrix<f64> {
        &self.damping + &self.gyroscopic * spin
    }

    /// Checks that M, C_b, G and K are all square of the same size (a [`ModelError::Shape`]
    /// naming the first that is not).
    ///
    /// ```
    /// use nalgebra::DMatrix;
    /// let eye = DMatrix::<f64>::identity(2, 2);
    /// let mats = rotorgen::SystemMatrices {
    ///     mass: eye.clone(), damping: eye.clone(), gyroscopic: DMatrix::zeros(3, 3), stiffness: eye,
    /// };
    /// assert!(matches!(mats.check_shapes(), Err(rotorgen::ModelError::Shape { .. })));
    /// ```
    pub fn check_shapes(&self) -> Result<(), ModelError> {
        let n = self.ndof();
        check_square("M", &self.mass, n)?;
        check_square("C", &self.damping, n)?;
        check_square("G", &self.gyroscopic, n)?;
        check_square("K", &self.stiffness, n)
    }

    /// Checks that every entry of M, C_b, G and K is finite: the first that is not is a
    /// [`ModelError::NonFiniteMatrix`] naming its matrix (`M`, `C`, `G`, `K`, in that order)
    /// and its row and column.
    ///
    /// ```
    /// use nalgebra::DMatrix;
    /// let eye = DMatrix::<f64>::identity(2, 2);
    /// let mut mats = rotorgen::SystemMatrices {
    ///     mass: eye.clone(), damping: eye.clone(), gyroscopic: DMatrix::zeros(2, 2), stiffness: eye,
    /// };
    /// assert!(mats.check_finite().is_ok());
    /// mats.gyroscopic[(1, 0)] = f64::NAN;
    /// let e = mats.check_finite().unwrap_err();
    /// assert!(matches!(e, rotorgen::ModelError::NonFiniteMatrix { ref name, row: 1, col: 0 } if name == "G"));
    /// ```
    pub fn check_finite(&self) -> Result<(), ModelError> {
        check_finite("M", &self.mass)?;
        check_finite("C", &self.damping)?;
        check_finite("G", &self.gyroscopic)?;
        check_finite("K", &self.stiffness)
    }

    /// The state matrix at spin speed `spin` (rad/s); see [`state_matrix`]. Matrices of
    /// different shapes are a [`ModelError::Shape`].
    pub fn state_matrix(&self, spin: f64) -> Result<DMatrix<f64>, ModelError> {
        self.check_shapes()?;
        state_matrix(&self.mass, &self.damping_at(spin), &self.stiffness)
    }
}

/// `m` (called `name` in the error) is `n × n`.
pub(crate) fn check_square<R: Dim, C: Dim, S: Storage<f64, R, C>>(
    name: &str,
    m: &Matrix<f64, R, C, S>,
    n: usize,
) -> Result<(), ModelError> {
    if m.nrows() != n || m.ncols() != n {
        return Err(ModelError::Shape {
            name: name.to_string(),
            rows: m.nrows(),
            cols: m.ncols(),
            expected: n,
        });
    }
    Ok(())
}

/// Every entry of `m` (called `name` in the error) is finite.
pub(crate) fn check_finite<R: Dim, C: Dim, S: Storage<f64, R, C>>(
    name: &str,
    m: &Matrix<f64, R, C, S>,
) -> Result<(), ModelError> {
    let rows = m.nrows().max(1);
    match m.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(ModelError::NonFiniteMatrix {
            name: name.to_string(),
            row: i % rows,
            col: i / rows,
        }),
        None => Ok(()),
    }
}

/// Anything the analyses can run on: matrices of `n` DOFs at a given spin speed.
///
/// Implemented for every [`ModelInfo`](crate::ModelInfo) (macro-generated models), and by
/// matrix models whose coefficients may depend on speed.
pub trait DynMatrices: Send + Sync {
    /// The coordinate names, in order.
    fn dof_names(&self) -> Vec<String>;
    /// M, C_b, G and K at spin speed `spin` (rad/s).
    fn matrices_at(&self, spin: f64) -> Result<SystemMatrices, ModelError>;

    /// The exact derivatives of M, C_b, G and K at spin speed `spin` (rad/s) with respect to
    /// every parameter (see [`MatrixDerivatives`](crate::MatrixDerivatives)). Default: not
    /// available (`Ok(None)`).
    fn matrix_derivatives_at(
        &self,
        _spin: f64,
    ) -> Result<Option<crate::MatrixDerivatives>, ModelError> {
        Ok(None)
    }

    /// Whether [`matrices_at`](DynMatrices::matrices_at) depends on the speed (speed-dependent
    /// bearing coefficients). When false, sweeps fetch the matrices once. Default: true.
    fn speed_dependent(&self) -> bool {
        true
    }

    /// The x–y coordinate pairs at which whirl and orbits are evaluated. Default: detected from
    /// the coordinate names (`x<s>` with `y<s>`), see
    /// [`detect_stations`](crate::station::detect_stations), leaving out pairs with an
    /// [angle](DynMatrices::angular_dofs); no axial positions.
    fn stations(&self) -> Vec<Station> {
        let mut st = station::detect_stations(&self.dof_names());
        station::drop_angles(&mut st, &self.angular_dofs());
        st
    }

    /// The closed range of speeds (rad/s) at which the model is defined, if limited (a
    /// coefficient table). Default: unlimited.
    fn speed_limits(&self) -> Option<(f64, f64)> {
        None
    }

    /// The indices (into [`dof_names`](DynMatrices::dof_names)) of the coordinates that are
    /// angles, in rad; every other coordinate is a translation, in m. Results print angles
    /// in rad/µrad and translations in m/µm, and only translations count as displacements
    /// (peak amplitudes, station orbits).
    ///
    /// This must come from the model's declaration, never from coordinate names: macro
    /// models generate it from `#[rotorgen(angles = [...])]` and their `gyroscopic` pairs,
    /// model files from `angles = [...]` and `[[gyroscopic]]`, matrix files from their
    /// `angles` field; a shaft-line model returns the tilt DOFs `theta_x`, `theta_y` of
    /// every node. Ascending, no duplicates. Default: none (all translations).
    fn angular_dofs(&self) -> Vec<usize> {
        Vec::new()
    }

    /// Whether coordinate `dof` is an angle (see [`angular_dofs`](DynMatrices::angular_dofs)).
    fn is_angle(&self, dof: usize) -> bool {
        self.angular_dofs().contains(&dof)
    }

    /// The bearings the model declares, in declaration order: name, x–y DOF pair and
    /// coefficients (see [`DeclaredBearing`](crate::DeclaredBearing) and
    /// [`replace_bearings`](crate::replace_bearings)). From the declaration, never from
    /// names: macro models generate it from `bearing(x, y, field)`, model files from
    /// `[[bearings]]`, station rotors from their bearings. Default: none.
    fn declared_bearings(&self) -> Vec<crate::DeclaredBearing> {
        Vec::new()
    }

    /// One line saying what the model is, if its declaration says. Default: none.
    fn description(&self) -> Option<String> {
        None
    }
    /// The default speed range of sweeps, rpm `(lo, hi)`, if the model declares one
    /// (`speed_range_rpm`). Default: none.
    fn speed_range_rpm(&self) -> Option<(f64, f64)> {
        None
    }
    /// The operating speed range, rpm `(lo, hi)`, if the model declares one
    /// (`operating_range_rpm`). Default: none.
    fn operating_range_rpm(&self) -> Option<(f64, f64)> {
        None
    }
}

impl<T: crate::ModelInfo + Send + Sync> DynMatrices for T {
    fn dof_names(&self) -> Vec<String> {
        crate::ModelInfo::dof_names(self)
            .iter()
            .map(|s| s.to_string())
            .collect()
    }
    fn matrices_at(&self, _spin: f64) -> Result<SystemMatrices, ModelError> {
        self.validate()?;
        Ok(self.system_matrices())
    }
    fn matrix_derivatives_at(
        &self,
        _spin: f64,
    ) -> Result<Option<crate::MatrixDerivatives>, ModelError> {
        self.validate()?;
        Ok(crate::ModelInfo::matrix_derivatives(self))
    }
    fn speed_dependent(&self) -> bool {
        false
    }
    fn stations(&self) -> Vec<Station> {
        let mut st = station::stations_of_names(crate::ModelInfo::dof_names(self));
        station::drop_angles(&mut st, crate::ModelInfo::angular_dofs(self));
        st
    }
    fn angular_dofs(&self) -> Vec<usize> {
        crate::ModelInfo::angular_dofs(self).to_vec()
    }
    fn declared_bearings(&self) -> Vec<crate::DeclaredBearing> {
        crate::declared_bearing::bearings_of_model(self)
    }
    fn description(&self) -> Option<String> {
        crate::ModelInfo::description(self).map(str::to_string)
    }
    fn speed_range_rpm(&self) -> Option<(f64, f64)> {
        crate::ModelInfo::speed_range_rpm(self)
    }
    fn operating_range_rpm(&self) -> Option<(f64, f64)> {
        crate::ModelInfo::operating_range_rpm(self)
    }
}

/// Builds `A = [[0, I], [−M⁻¹K, −M⁻¹C]]` for the state `[q; q̇]`.
///
/// M⁻¹K and M⁻¹C are computed by one LU factorization of M (no explicit inverse).
///
/// ```
/// use nalgebra::Matrix1;
/// let a = rotorgen::state_matrix(&Matrix1::new(2.0), &Matrix1::new(4.0), &Matrix1::new(8.0))?;
/// assert_eq!(a[(1, 0)], -4.0); // −k/m
/// assert_eq!(a[(1, 1)], -2.0); // −c/m
/// # Ok::<(), rotorgen::ModelError>(())
/// ```
pub fn state_matrix<R: Dim, S: Storage<f64, R, R>>(
    mass: &Matrix<f64, R, R, S>,
    damping: &Matrix<f64, R, R, S>,
    stiffness: &Matrix<f64, R, R, S>,
) -> Result<DMatrix<f64>, ModelError> {
    let n = mass.nrows();
    for (name, m) in [("M", mass), ("C", damping), ("K", stiffness)] {
        check_square(name, m, n)?;
        check_finite(name, m)?;
    }
    let m = DMatrix::from_fn(n, n, |i, j| mass[(i, j)]);
    let lu = m.lu();
    // Reject a singular or numerically singular M: pivots tiny relative to the largest entry.
    let scale = mass.amax();
    let u = lu.u();
    let min_pivot = (0..n)
        .map(|i| u[(i, i)].abs())
        .fold(f64::INFINITY, f64::min);
    if n > 0 && (scale == 0.0 || min_pivot.is_nan() || min_pivot <= scale * 1e-14) {
        return Err(ModelError::SingularMass);
    }
    let mut rhs = DMatrix::zeros(n, 2 * n);
    for i in 0..n {
        for j in 0..n {
            rhs[(i, j)] = -stiffness[(i, j)];
            rhs[(i, n + j)] = -damping[(i, j)];
        }
    }
    let sol = lu.solve(&rhs).ok_or(ModelError::SingularMass)?;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        for j in 0..2 * n {
            a[(n + i, j)] = sol[(i, j)];
        }
    }
    Ok(a)
}
