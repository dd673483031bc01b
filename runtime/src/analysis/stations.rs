//! Stations: the x–y coordinate pairs at which whirl and orbits are defined.

use serde::Serialize;
use std::sync::Arc;

use super::error::AnalysisError;
use crate::error::ModelError;
use crate::state_space::{DynMatrices, SystemMatrices};

/// A point of the shaft with a translational x–y coordinate pair.
///
/// JSON fields: `name` (the coordinate suffix, e.g. `"2"` for `x2`/`y2`), `x` and `y` (indices
/// of the two coordinates in the model's DOF order), `position` (axial position in m, or null).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Station {
    /// The station's name: the common suffix of its coordinates (`"2"` for `x2`, `y2`);
    /// shared, since every mode's whirl refers to it.
    pub name: Arc<str>,
    /// Index of the x coordinate.
    pub x: usize,
    /// Index of the y coordinate.
    pub y: usize,
    /// Axial position (m), when known.
    pub position: Option<f64>,
}

/// Finds the stations of a model from its coordinate names: every `x<s>` that has a `y<s>`
/// with the same suffix `<s>` (`x1`/`y1`, `x`/`y`, `x_disk`/`y_disk`), in the order of the x
/// coordinates. Angle pairs such as `theta_x`/`theta_y` are not stations.
///
/// ```
/// use rotorgen::analysis::detect_stations;
/// let names: Vec<String> = ["x1", "y1", "x2", "y2", "theta_x", "theta_y", "x3", "y3"]
///     .iter().map(|s| s.to_string()).collect();
/// let st = detect_stations(&names);
/// assert_eq!(st.len(), 3);
/// assert_eq!((&*st[1].name, st[1].x, st[1].y), ("2", 2, 3));
/// ```
pub fn detect_stations(dof_names: &[String]) -> Vec<Station> {
    stations_of_names(dof_names)
}

/// [`detect_stations`] over any string slices (the macro models' `&'static str` names).
pub(crate) fn stations_of_names<S: AsRef<str>>(dof_names: &[S]) -> Vec<Station> {
    let mut out = Vec::new();
    for (i, name) in dof_names.iter().enumerate() {
        if let Some(suffix) = name.as_ref().strip_prefix('x') {
            let partner = dof_names
                .iter()
                .position(|n| n.as_ref().strip_prefix('y') == Some(suffix));
            if let Some(j) = partner {
                out.push(Station {
                    name: suffix.into(),
                    x: i,
                    y: j,
                    position: None,
                });
            }
        }
    }
    out
}

/// Removes the stations with an angular coordinate (x–y pairs are translations).
pub(crate) fn drop_angles(stations: &mut Vec<Station>, angles: &[usize]) {
    stations.retain(|s| !angles.contains(&s.x) && !angles.contains(&s.y));
}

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
