//! A model given as matrices (directly or from a JSON file), optionally with speed-dependent
//! bearing coefficients.
//!
//! # JSON schema
//!
//! ```json
//! {
//!   "dof_names": ["x1", "y1", "x2", "y2"],
//!   "angles": [],
//!   "station_positions": [0.0, 0.4],
//!   "mass":       [[5, 0, 0, 0], [0, 5, 0, 0], [0, 0, 30, 0], [0, 0, 0, 30]],
//!   "damping":    [[...], ...],
//!   "gyroscopic": [[...], ...],
//!   "stiffness":  [[...], ...],
//!   "speed_table": {
//!     "speeds_rad_s": [0.0, 1000.0, 3200.0],
//!     "stiffness": [ [[...], ...], [[...], ...], [[...], ...] ],
//!     "damping":   [ [[...], ...], [[...], ...], [[...], ...] ]
//!   }
//! }
//! ```
//!
//! - `dof_names` (required): the n coordinate names. Stations (x–y pairs for whirl and orbits)
//!   are detected from them: `x<s>` with `y<s>` (see
//!   [`detect_stations`]).
//! - `angles` (optional, default none): the names of the coordinates that are angles (rad);
//!   the others are translations (m). Results label units by it (see
//!   [`DynMatrices::angular_dofs`]); names are never used to guess it.
//! - `station_positions` (optional): axial position (m) of each detected station, in station
//!   order (the order of the x coordinates), used by mode-shape plots.
//! - `mass` (required), `damping` (C_b, optional, default zero), `gyroscopic` (G, optional,
//!   default zero), `stiffness` (K; required unless `speed_table.stiffness` is given): each an
//!   n×n matrix, **row-major**, either as an array of n rows or as a flat array of n² numbers.
//!   The equations are `M q̈ + (C_b + Ω G) q̇ + K q = F`, Ω in rad/s.
//! - `unbalance` (optional): the rotating loads of the model's unbalance, as a
//!   [`Forcing`] (`{"loads": [{"dof_a", "dof_b", "magnitude", "phase_deg",
//!   "scaling"}]}`); the analyses do not use it themselves, but a caller can take it from
//!   [`MatrixModel::unbalance`] (the command line does).
//! - `speed_table` (optional): bearing coefficients that depend on speed. `speeds_rad_s` is
//!   strictly increasing; `stiffness` and `damping` (each optional) hold one full n×n matrix per
//!   speed and **replace** the top-level `stiffness`/`damping`. Between tabulated speeds each
//!   entry is interpolated linearly; a speed outside `[first, last]` is an error
//!   ([`AnalysisError::SpeedOutsideTable`]).
//! - `description` (optional): one line saying what the model is; `speed_range_rpm` and
//!   `operating_range_rpm` (optional): `[lo, hi]` in rpm, `0 ≤ lo < hi`, the default speed
//!   range of sweeps and the operating range (see [`DynMatrices::speed_range_rpm`]).

use std::path::Path;

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use super::error::AnalysisError;
use super::stations::{Station, detect_stations};
use super::unbalance::Forcing;
use crate::error::ModelError;
use crate::metadata::{ModelMetadata as Metadata, range_problem};
use crate::state_space::{DynMatrices, SystemMatrices};

/// Tabulated speed-dependent K and C_b (full matrices, linearly interpolated).
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedTable {
    speeds: Vec<f64>,
    stiffness: Option<Vec<DMatrix<f64>>>,
    damping: Option<Vec<DMatrix<f64>>>,
}

/// A linear rotor model given by its matrices M, C_b, G, K.
#[derive(Debug, Clone, PartialEq)]
pub struct MatrixModel {
    dof_names: Vec<String>,
    angles: Vec<usize>,
    stations: Vec<Station>,
    mats: SystemMatrices,
    table: Option<SpeedTable>,
    unbalance: Option<Forcing>,
    metadata: Metadata,
}

impl MatrixModel {
    /// A model from its matrices. Checks: every matrix n×n with n = `dof_names.len()`, finite
    /// entries, positive diagonal of M (masses and inertias), M not singular.
    pub fn new(
        dof_names: Vec<String>,
        mass: DMatrix<f64>,
        damping: DMatrix<f64>,
        gyroscopic: DMatrix<f64>,
        stiffness: DMatrix<f64>,
    ) -> Result<Self, AnalysisError> {
        let n = dof_names.len();
        if n == 0 {
            return Err(AnalysisError::InvalidInput(
                "a model needs at least one coordinate".into(),
            ));
        }
        for (name, m) in [
            ("M", &mass),
            ("C_b", &damping),
            ("G", &gyroscopic),
            ("K", &stiffness),
        ] {
            check_matrix(name, m, n)?;
        }
        check_mass(&mass, &dof_names)?;
        let stations = detect_stations(&dof_names);
        Ok(MatrixModel {
            dof_names,
            angles: Vec::new(),
            stations,
            mats: SystemMatrices {
                mass,
                damping,
                gyroscopic,
                stiffness,
            },
            table: None,
            unbalance: None,
            metadata: Metadata::default(),
        })
    }

    /// Declares the coordinates named `angles` as angles (rad; see
    /// [`DynMatrices::angular_dofs`]). Every name must be a coordinate; stations made of an
    /// angle are dropped.
    pub fn with_angles<S: AsRef<str>>(mut self, angles: &[S]) -> Result<Self, AnalysisError> {
        let mut idx = Vec::with_capacity(angles.len());
        for a in angles {
            let a = a.as_ref();
            let i = self.dof_names.iter().position(|n| n == a).ok_or_else(|| {
                AnalysisError::MatrixFile(format!(
                    "`angles` names `{a}`, which is not one of the coordinates `{}`",
                    self.dof_names.join(", ")
                ))
            })?;
            idx.push(i);
        }
        idx.sort_unstable();
        idx.dedup();
        super::stations::drop_angles(&mut self.stations, &idx);
        self.angles = idx;
        Ok(self)
    }

    /// Sets the axial positions (m) of the detected stations, in station order.
    pub fn with_station_positions(mut self, positions: &[f64]) -> Result<Self, AnalysisError> {
        if positions.len() != self.stations.len() {
            return Err(AnalysisError::InvalidInput(format!(
                "{} station positions given for {} stations",
                positions.len(),
                self.stations.len()
            )));
        }
        for (s, &p) in self.stations.iter_mut().zip(positions) {
            super::error::finite("station position", p)?;
            s.position = Some(p);
        }
        Ok(self)
    }

    /// Adds speed-dependent K and/or C_b, one full matrix per speed (rad/s, strictly
    /// increasing), replacing the constant ones; linear interpolation in between.
    pub fn with_speed_table(
        mut self,
        speeds: Vec<f64>,
        stiffness: Option<Vec<DMatrix<f64>>>,
        damping: Option<Vec<DMatrix<f64>>>,
    ) -> Result<Self, AnalysisError> {
        super::speeds::check_speeds(&speeds)?;
        let n = self.dof_names.len();
        for (name, list) in [
            ("speed_table.stiffness", &stiffness),
            ("speed_table.damping", &damping),
        ] {
            if let Some(list) = list {
                if list.len() != speeds.len() {
                    return Err(AnalysisError::MatrixFile(format!(
                        "`{name}` has {} matrices for {} speeds",
                        list.len(),
                        speeds.len()
                    )));
                }
                for (k, m) in list.iter().enumerate() {
                    check_matrix(&format!("{name}[{k}]"), m, n)?;
                }
            }
        }
        self.table = Some(SpeedTable {
            speeds,
            stiffness,
            damping,
        });
        Ok(self)
    }

    /// Reads a model from a JSON string (schema in the [module docs](self)).
    pub fn from_json_str(json: &str) -> Result<Self, AnalysisError> {
        let file: MatrixFile =
            serde_json::from_str(json).map_err(|e| AnalysisError::MatrixFile(e.to_string()))?;
        file.into_model()
    }

    /// Reads a model from a JSON file (schema in the [module docs](self)).
    pub fn from_json_file(path: impl AsRef<Path>) -> Result<Self, AnalysisError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path)
            .map_err(|e| AnalysisError::MatrixFile(format!("{}: {e}", path.display())))?;
        Self::from_json_str(&text)
    }

    /// Writes the model as JSON (schema in the [module docs](self)), matrices as arrays of rows.
    pub fn to_json_string(&self) -> Result<String, AnalysisError> {
        let rows = |m: &DMatrix<f64>| MatrixJson::Rows(to_rows(m));
        let positions: Option<Vec<f64>> = self.stations.iter().map(|s| s.position).collect();
        let file = MatrixFile {
            dof_names: self.dof_names.clone(),
            angles: self
                .angles
                .iter()
                .map(|&i| self.dof_names[i].clone())
                .collect(),
            station_positions: positions.filter(|p| !p.is_empty()),
            mass: rows(&self.mats.mass),
            damping: Some(rows(&self.mats.damping)),
            gyroscopic: Some(rows(&self.mats.gyroscopic)),
            stiffness: Some(rows(&self.mats.stiffness)),
            speed_table: self.table.as_ref().map(|t| SpeedTableJson {
                speeds_rad_s: t.speeds.clone(),
                stiffness: t.stiffness.as_ref().map(|l| l.iter().map(rows).collect()),
                damping: t.damping.as_ref().map(|l| l.iter().map(rows).collect()),
            }),
            unbalance: self.unbalance.clone(),
            description: self.metadata.description.clone(),
            speed_range_rpm: self.metadata.speed_range_rpm,
            operating_range_rpm: self.metadata.operating_range_rpm,
        };
        serde_json::to_string_pretty(&file).map_err(|e| AnalysisError::MatrixFile(e.to_string()))
    }

    /// Attaches the model's description and speed ranges (rpm); a range must have
    /// `0 ≤ lo < hi`.
    pub fn with_metadata(mut self, metadata: Metadata) -> Result<Self, AnalysisError> {
        for (key, r) in [
            ("speed_range_rpm", metadata.speed_range_rpm),
            ("operating_range_rpm", metadata.operating_range_rpm),
        ] {
            if let Some(problem) = r.and_then(|(lo, hi)| range_problem(lo, hi)) {
                return Err(AnalysisError::MatrixFile(format!("`{key}`: {problem}")));
            }
        }
        self.metadata = metadata;
        Ok(self)
    }

    /// Attaches the model's unbalance (kept with the model and written to its JSON).
    pub fn with_unbalance(mut self, unbalance: Forcing) -> Self {
        self.unbalance = Some(unbalance);
        self
    }

    /// The unbalance given with the model (the file's `unbalance`), if any.
    pub fn unbalance(&self) -> Option<&Forcing> {
        self.unbalance.as_ref()
    }

    /// The constant matrices (K and C_b as given at the top level).
    pub fn matrices(&self) -> &SystemMatrices {
        &self.mats
    }
}

impl DynMatrices for MatrixModel {
    fn dof_names(&self) -> Vec<String> {
        self.dof_names.clone()
    }

    fn matrices_at(&self, spin: f64) -> Result<SystemMatrices, ModelError> {
        let Some(t) = &self.table else {
            return Ok(self.mats.clone());
        };
        let (min, max) = (t.speeds[0], t.speeds[t.speeds.len() - 1]);
        if !(spin >= min && spin <= max) {
            return Err(ModelError::SpeedOutsideTable {
                speed: spin,
                min,
                max,
            });
        }
        // Interval k with speeds[k] <= spin <= speeds[k+1].
        let k = t
            .speeds
            .partition_point(|&s| s <= spin)
            .saturating_sub(1)
            .min(t.speeds.len().saturating_sub(2));
        let interp = |list: &Vec<DMatrix<f64>>| -> DMatrix<f64> {
            if t.speeds.len() == 1 {
                return list[0].clone();
            }
            let (s0, s1) = (t.speeds[k], t.speeds[k + 1]);
            let w = ((spin - s0) / (s1 - s0)).clamp(0.0, 1.0);
            &list[k] * (1.0 - w) + &list[k + 1] * w
        };
        let mut m = self.mats.clone();
        if let Some(list) = &t.stiffness {
            m.stiffness = interp(list);
        }
        if let Some(list) = &t.damping {
            m.damping = interp(list);
        }
        Ok(m)
    }

    fn speed_dependent(&self) -> bool {
        self.table.is_some()
    }

    fn stations(&self) -> Vec<Station> {
        self.stations.clone()
    }

    fn angular_dofs(&self) -> Vec<usize> {
        self.angles.clone()
    }

    fn description(&self) -> Option<String> {
        self.metadata.description.clone()
    }

    fn speed_range_rpm(&self) -> Option<(f64, f64)> {
        self.metadata.speed_range_rpm
    }

    fn operating_range_rpm(&self) -> Option<(f64, f64)> {
        self.metadata.operating_range_rpm
    }

    fn speed_limits(&self) -> Option<(f64, f64)> {
        self.table
            .as_ref()
            .map(|t| (t.speeds[0], t.speeds[t.speeds.len() - 1]))
    }
}

fn check_matrix(name: &str, m: &DMatrix<f64>, n: usize) -> Result<(), AnalysisError> {
    if m.nrows() != n || m.ncols() != n {
        return Err(AnalysisError::Shape {
            name: name.to_string(),
            rows: m.nrows(),
            cols: m.ncols(),
            expected_rows: n,
            expected_cols: n,
        });
    }
    for i in 0..n {
        for j in 0..n {
            if !m[(i, j)].is_finite() {
                return Err(ModelError::NonFiniteMatrix {
                    name: name.to_string(),
                    row: i,
                    col: j,
                }
                .into());
            }
        }
    }
    Ok(())
}

fn check_mass(mass: &DMatrix<f64>, names: &[String]) -> Result<(), AnalysisError> {
    for (i, name) in names.iter().enumerate() {
        let v = mass[(i, i)];
        if v <= 0.0 {
            return Err(ModelError::NotPositive {
                name: format!("M[{name}, {name}]"),
                value: v,
            }
            .into());
        }
    }
    let lu = mass.clone().lu();
    let scale = mass.amax();
    let u = lu.u();
    let min_pivot = (0..mass.nrows())
        .map(|i| u[(i, i)].abs())
        .fold(f64::INFINITY, f64::min);
    if !super::error::above(min_pivot, scale * 1e-14) {
        return Err(ModelError::SingularMass.into());
    }
    Ok(())
}

fn to_rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

/// A matrix in the file: rows, or a flat row-major list.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(untagged)]
enum MatrixJson {
    Rows(Vec<Vec<f64>>),
    Flat(Vec<f64>),
}

impl MatrixJson {
    fn into_matrix(self, name: &str, n: usize) -> Result<DMatrix<f64>, AnalysisError> {
        match self {
            MatrixJson::Rows(rows) => {
                if rows.len() != n {
                    return Err(AnalysisError::MatrixFile(format!(
                        "`{name}` has {} rows, expected {n} (one per DOF)",
                        rows.len()
                    )));
                }
                if let Some((i, r)) = rows.iter().enumerate().find(|(_, r)| r.len() != n) {
                    return Err(AnalysisError::MatrixFile(format!(
                        "`{name}` row {i} has {} entries, expected {n}",
                        r.len()
                    )));
                }
                Ok(DMatrix::from_fn(n, n, |i, j| rows[i][j]))
            }
            MatrixJson::Flat(v) => {
                if v.len() != n * n {
                    return Err(AnalysisError::MatrixFile(format!(
                        "`{name}` has {} entries, expected {n}×{n} = {}",
                        v.len(),
                        n * n
                    )));
                }
                Ok(DMatrix::from_row_slice(n, n, &v))
            }
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SpeedTableJson {
    speeds_rad_s: Vec<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    stiffness: Option<Vec<MatrixJson>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    damping: Option<Vec<MatrixJson>>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct MatrixFile {
    dof_names: Vec<String>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    angles: Vec<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    station_positions: Option<Vec<f64>>,
    mass: MatrixJson,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    damping: Option<MatrixJson>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    gyroscopic: Option<MatrixJson>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    stiffness: Option<MatrixJson>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    speed_table: Option<SpeedTableJson>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    unbalance: Option<Forcing>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    description: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    speed_range_rpm: Option<(f64, f64)>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    operating_range_rpm: Option<(f64, f64)>,
}

impl MatrixFile {
    fn into_model(self) -> Result<MatrixModel, AnalysisError> {
        let n = self.dof_names.len();
        let opt = |m: Option<MatrixJson>, name: &str| -> Result<DMatrix<f64>, AnalysisError> {
            m.map_or_else(|| Ok(DMatrix::zeros(n, n)), |m| m.into_matrix(name, n))
        };
        let has_table_k = self
            .speed_table
            .as_ref()
            .is_some_and(|t| t.stiffness.is_some());
        if self.stiffness.is_none() && !has_table_k {
            return Err(AnalysisError::MatrixFile(
                "`stiffness` is required unless `speed_table.stiffness` is given".into(),
            ));
        }
        let mass = self.mass.into_matrix("mass", n)?;
        let damping = opt(self.damping, "damping")?;
        let gyroscopic = opt(self.gyroscopic, "gyroscopic")?;
        let table = match self.speed_table {
            None => None,
            Some(t) => {
                let list = |l: Option<Vec<MatrixJson>>,
                            name: &str|
                 -> Result<Option<Vec<DMatrix<f64>>>, AnalysisError> {
                    l.map(|l| {
                        l.into_iter()
                            .enumerate()
                            .map(|(k, m)| m.into_matrix(&format!("speed_table.{name}[{k}]"), n))
                            .collect()
                    })
                    .transpose()
                };
                Some((
                    t.speeds_rad_s,
                    list(t.stiffness, "stiffness")?,
                    list(t.damping, "damping")?,
                ))
            }
        };
        let stiffness = match self.stiffness {
            Some(k) => k.into_matrix("stiffness", n)?,
            None => table
                .as_ref()
                .and_then(|t| t.1.as_ref())
                .and_then(|l| l.first().cloned())
                .unwrap_or_else(|| DMatrix::zeros(n, n)),
        };
        let mut model = MatrixModel::new(self.dof_names, mass, damping, gyroscopic, stiffness)?
            .with_angles(&self.angles)?;
        if let Some(p) = self.station_positions {
            model = model.with_station_positions(&p)?;
        }
        if let Some((speeds, k, c)) = table {
            model = model.with_speed_table(speeds, k, c)?;
        }
        if let Some(u) = self.unbalance {
            model = model.with_unbalance(u);
        }
        model.with_metadata(Metadata {
            description: self.description,
            speed_range_rpm: self.speed_range_rpm,
            operating_range_rpm: self.operating_range_rpm,
        })
    }
}
