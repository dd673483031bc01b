//! Stations: the x–y coordinate pairs at which whirl and orbits are defined.

use super::error::AnalysisError;
use crate::error::ModelError;
use crate::state_space::{DynMatrices, SystemMatrices};
pub(crate) use crate::station::drop_angles;
pub use crate::station::{Station, detect_stations};

/// A model with station axial positions added (for mode-shape plots), delegating everything
/// else to the wrapped model.
///
/// ```
/// # use rotorgen::analysis::{MatrixModel, WithStations};
/// # use rotorgen::DynMatrices;
/// # use nalgebra::DMatrix;
/// let m = DMatrix::<f64>::identity(2, 2);
/// let z = DMatrix::<f64>::zeros(2, 2);
/// let model = MatrixModel::new(vec!["x".into(), "y".into()], m.clone(), z.clone(), z, m * 100.0)?;
/// let placed = WithStations::positions(&model, &[0.25])?;
/// assert_eq!(placed.stations()[0].position, Some(0.25));
/// # Ok::<(), rotorgen::analysis::AnalysisError>(())
/// ```
#[derive(Debug, Clone)]
pub struct WithStations<'a, M: ?Sized> {
    model: &'a M,
    stations: Vec<Station>,
}

impl<'a, M: DynMatrices + ?Sized> WithStations<'a, M> {
    /// Gives the model's stations (in [`DynMatrices::stations`] order) the axial positions
    /// `positions` (m). The counts must agree and the positions be finite.
    pub fn positions(model: &'a M, positions: &[f64]) -> Result<Self, AnalysisError> {
        let mut stations = model.stations();
        if stations.len() != positions.len() {
            return Err(AnalysisError::InvalidInput(format!(
                "{} station positions given for {} stations",
                positions.len(),
                stations.len()
            )));
        }
        for (s, &p) in stations.iter_mut().zip(positions) {
            super::error::finite("station position", p)?;
            s.position = Some(p);
        }
        Ok(WithStations { model, stations })
    }

    /// Uses an explicit list of stations (indices must be valid coordinates).
    pub fn stations(model: &'a M, stations: Vec<Station>) -> Result<Self, AnalysisError> {
        let n = model.dof_names().len();
        if let Some(s) = stations.iter().find(|s| s.x >= n || s.y >= n || s.x == s.y) {
            return Err(AnalysisError::InvalidInput(format!(
                "station `{}` refers to coordinates {} and {} of a {n}-DOF model",
                s.name, s.x, s.y
            )));
        }
        Ok(WithStations { model, stations })
    }
}

impl<M: DynMatrices + ?Sized> DynMatrices for WithStations<'_, M> {
    fn dof_names(&self) -> Vec<String> {
        self.model.dof_names()
    }
    fn matrices_at(&self, spin: f64) -> Result<SystemMatrices, ModelError> {
        self.model.matrices_at(spin)
    }
    fn speed_dependent(&self) -> bool {
        self.model.speed_dependent()
    }
    fn stations(&self) -> Vec<Station> {
        self.stations.clone()
    }
    fn speed_limits(&self) -> Option<(f64, f64)> {
        self.model.speed_limits()
    }
    fn angular_dofs(&self) -> Vec<usize> {
        self.model.angular_dofs()
    }
}
