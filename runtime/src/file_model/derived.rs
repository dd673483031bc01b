//! [`DerivedModel`]: a model whose equations the engine derived at run time, with parameter
//! values, evaluated into matrices on demand.

use std::sync::Arc;

use nalgebra::{Complex, DMatrix};
use rotorgen_lagrange::{Atom, Derivation, Expr, ModelSpec, ParamConstraint, SparseMatrix};
use serde::Serialize;

use crate::error::ModelError;
use crate::state_space::{DynMatrices, SystemMatrices};

/// One parameter of a run-time model: its key, default value, unit and description.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParamMeta {
    /// The key (`m1`, or `bearing1.kxx` for a nested parameter).
    pub key: String,
    /// The default value (SI units).
    pub default: f64,
    /// The unit, free text (`kg`, `N/m`); empty when dimensionless or not given.
    pub unit: String,
    /// A one-line description; may be empty.
    pub description: String,
}

impl ParamMeta {
    /// A parameter with a default value and a unit.
    pub fn new(key: impl Into<String>, default: f64, unit: impl Into<String>) -> Self {
        ParamMeta {
            key: key.into(),
            default,
            unit: unit.into(),
            description: String::new(),
        }
    }

    /// The same, with a description.
    pub fn describe(mut self, description: impl Into<String>) -> Self {
        self.description = description.into();
        self
    }
}

/// What an unbalance load acts on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum UnbalanceKind {
    /// A rotating force on an x–y pair: `F_x = Ω² A e^{iφ}`, `F_y = −i Ω² A e^{iφ}`
    /// (`f_x = Ω² A cos(Ωt + φ)`, `f_y = Ω² A sin(Ωt + φ)`).
    Force,
    /// A rotating moment on a tilt pair (θx, θy): `M_θy = Ω² A e^{iφ}`, `M_θx = i Ω² A e^{iφ}`
    /// (`m_θx = −Ω² A sin(Ωt + φ)`, `m_θy = Ω² A cos(Ωt + φ)`), e.g. a dynamic (couple)
    /// unbalance with `A = l·Ud`.
    Moment,
}

/// One synchronous unbalance load; its amplitude and phase are functions of the parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct UnbalanceLoad {
    /// Force or moment.
    pub kind: UnbalanceKind,
    /// Index of the x coordinate (force) or θx (moment).
    pub first: usize,
    /// Index of the y coordinate (force) or θy (moment).
    pub second: usize,
    /// The amount `A` (kg m for a force, kg m² for a moment), in the parameters.
    pub amount: Expr,
    /// The phase φ in degrees, in the parameters.
    pub phase_deg: Expr,
}

/// An x–y station and its axial position (a function of the parameters).
#[derive(Debug, Clone, PartialEq)]
pub struct StationPlace {
    /// The station's name.
    pub name: String,
    /// Index of the x coordinate.
    pub x: usize,
    /// Index of the y coordinate.
    pub y: usize,
    /// The axial position z (m), when given.
    pub z: Option<Expr>,
}

/// Why [`DerivedModel::from_spec`] failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DeriveError {
    /// The engine rejected the declaration (every error found).
    #[error("{}", .0.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; "))]
    Engine(Vec<rotorgen_lagrange::Error>),
    /// The parameter metadata does not match the declaration.
    #[error(transparent)]
    Params(#[from] ModelError),
}

/// A model derived at run time by the engine: `M q̈ + (C_b + Ω G) q̇ + K q = R(t)` with
/// symbolic entries, evaluated at the current parameter values.
///
/// It gives the same matrices as the macro-generated model of the same declaration (one
/// engine serves both).
///
/// ```
/// use rotorgen::DynMatrices;
/// use rotorgen::file_model::{DerivedModel, ParamMeta};
/// let spec = rotorgen::lagrange::seed::eight_dof_spec();
/// let mut meta: Vec<ParamMeta> = ["m1", "m2", "m3", "it", "ip", "ei", "l"]
///     .iter().map(|k| ParamMeta::new(*k, 1.0, "")).collect();
/// for b in ["bearing1", "bearing2"] {
///     for f in rotorgen::Bearing::FIELDS {
///         meta.push(ParamMeta::new(format!("{b}.{f}"), 1.0e6, "N/m"));
///     }
/// }
/// let mut model = DerivedModel::from_spec(&spec, meta).unwrap();
/// model.set_param("m2", 30.0)?;
/// let m = model.matrices_at(0.0)?;
/// assert_eq!(m.mass[(2, 2)], 30.0);
/// assert_eq!(m.gyroscopic[(4, 5)], 1.0); // ip
/// # Ok::<(), rotorgen::ModelError>(())
/// ```
#[derive(Debug, Clone)]
pub struct DerivedModel {
    derivation: Arc<Derivation>,
    /// The symbolic parameter derivatives of the matrices, derived on first use.
    derivatives: Arc<std::sync::OnceLock<Vec<rotorgen_lagrange::sensitivity::DerivativeEntry>>>,
    description: String,
    meta: Vec<ParamMeta>,
    values: Vec<f64>,
    stations: Vec<StationPlace>,
    unbalance: Vec<UnbalanceLoad>,
    speed_range_rpm: Option<(f64, f64)>,
    operating_range_rpm: Option<(f64, f64)>,
    /// The names of the bearings declared as seals.
    seals: Vec<String>,
    /// The sites of the file's `[[cross_coupling]]` entries.
    cross_coupling: Vec<crate::analysis::level1::CouplingSite>,
    /// The file's `[level1]`.
    level1: Option<crate::rotor::Level1Spec>,
}

impl DerivedModel {
    /// Derives `spec` and attaches the parameters `meta` (one per parameter of the spec, by
    /// key, in any order; values start at the defaults).
    pub fn from_spec(spec: &ModelSpec, meta: Vec<ParamMeta>) -> Result<Self, DeriveError> {
        let derivation = rotorgen_lagrange::derive_model(spec).map_err(DeriveError::Engine)?;
        Ok(DerivedModel::new(derivation, meta)?)
    }

    /// A model from a finished derivation and the metadata of its parameters. Every
    /// parameter of the derivation needs an entry of `meta` with the same key.
    pub fn new(derivation: Derivation, meta: Vec<ParamMeta>) -> Result<Self, ModelError> {
        let mut ordered = Vec::with_capacity(derivation.names.params.len());
        for key in &derivation.names.params {
            match meta.iter().find(|m| &m.key == key) {
                Some(m) => ordered.push(m.clone()),
                None => {
                    return Err(ModelError::UnknownParameter {
                        name: key.clone(),
                        known: meta
                            .iter()
                            .map(|m| m.key.as_str())
                            .collect::<Vec<_>>()
                            .join(", "),
                    });
                }
            }
        }
        let values = ordered.iter().map(|m| m.default).collect();
        Ok(DerivedModel {
            derivation: Arc::new(derivation),
            derivatives: Arc::default(),
            description: String::new(),
            meta: ordered,
            values,
            stations: Vec::new(),
            unbalance: Vec::new(),
            speed_range_rpm: None,
            operating_range_rpm: None,
            seals: Vec::new(),
            cross_coupling: Vec::new(),
            level1: None,
        })
    }

    /// Declares the Level I cross-coupling: the sites of `[[cross_coupling]]` and `[level1]`.
    pub fn with_cross_coupling(
        mut self,
        sites: Vec<crate::analysis::level1::CouplingSite>,
        level1: Option<crate::rotor::Level1Spec>,
    ) -> Self {
        self.cross_coupling = sites;
        self.level1 = level1;
        self
    }

    /// The sites of the file's `[[cross_coupling]]` entries, in file order, weighted by their
    /// `weight`s, else equally. Empty without entries.
    pub fn cross_coupling_sites(&self) -> &[crate::analysis::level1::CouplingSite] {
        &self.cross_coupling
    }

    /// The speed (rpm) of the declared Level I analysis: `[level1].speed_rpm`, else the top
    /// of `operating_range_rpm`; `None` when the file gives neither, or declares no Level I
    /// analysis (neither `[[cross_coupling]]` nor `[level1]`).
    pub fn level1_speed_rpm(&self) -> Option<f64> {
        if self.cross_coupling.is_empty() && self.level1.is_none() {
            return None;
        }
        self.level1
            .as_ref()
            .and_then(|l| l.speed_rpm)
            .or_else(|| self.operating_range_rpm.map(|(_, hi)| hi))
    }

    /// The declared anticipated cross-coupling q_A (N/m), if any.
    pub fn level1_qa(&self) -> Option<f64> {
        self.level1.as_ref().and_then(|l| l.qa)
    }

    /// Declares the bearings named `seals` as seals ([`BearingKind::Seal`](crate::BearingKind)).
    pub fn with_seals(mut self, seals: Vec<String>) -> Self {
        self.seals = seals;
        self
    }

    /// Sets the one-line description.
    pub fn with_description(mut self, description: impl Into<String>) -> Self {
        self.description = description.into();
        self
    }

    /// Sets the declared default sweep range and operating range (rpm).
    pub fn with_speed_ranges(
        mut self,
        speed_range_rpm: Option<(f64, f64)>,
        operating_range_rpm: Option<(f64, f64)>,
    ) -> Self {
        self.speed_range_rpm = speed_range_rpm;
        self.operating_range_rpm = operating_range_rpm;
        self
    }

    /// Sets the stations and their axial positions.
    pub fn with_stations(mut self, stations: Vec<StationPlace>) -> Self {
        self.stations = stations;
        self
    }

    /// Sets the unbalance loads.
    pub fn with_unbalance(mut self, unbalance: Vec<UnbalanceLoad>) -> Self {
        self.unbalance = unbalance;
        self
    }

    /// The derivation (symbolic M, C_b, G, K, forcing and the symbol table).
    pub fn derivation(&self) -> &Derivation {
        &self.derivation
    }

    /// The model's name.
    pub fn name(&self) -> &str {
        &self.derivation.name
    }

    /// The one-line description (may be empty).
    pub fn description(&self) -> &str {
        &self.description
    }

    /// The coordinate names.
    pub fn coordinates(&self) -> &[String] {
        &self.derivation.names.coordinates
    }

    /// The spin-speed symbol, if declared.
    pub fn spin_symbol(&self) -> Option<&str> {
        self.derivation
            .has_spin
            .then_some(self.derivation.names.spin.as_str())
    }

    /// Every parameter, in declaration order.
    pub fn params(&self) -> &[ParamMeta] {
        &self.meta
    }

    /// The current values, in the order of [`DerivedModel::params`].
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The constraint of parameter `key` (positive for masses, nonzero for divisors).
    pub fn constraint(&self, key: &str) -> Option<ParamConstraint> {
        let i = self.index(key)?;
        Some(
            self.derivation
                .constraints
                .get(i)
                .copied()
                .unwrap_or_default(),
        )
    }

    /// The unbalance loads.
    pub fn unbalance(&self) -> &[UnbalanceLoad] {
        &self.unbalance
    }

    /// The declared stations.
    pub fn station_places(&self) -> &[StationPlace] {
        &self.stations
    }

    fn index(&self, key: &str) -> Option<usize> {
        self.meta.iter().position(|m| m.key == key)
    }

    fn unknown(&self, key: &str) -> ModelError {
        ModelError::UnknownParameter {
            name: key.to_string(),
            known: self
                .meta
                .iter()
                .map(|m| m.key.as_str())
                .collect::<Vec<_>>()
                .join(", "),
        }
    }

    /// The value of parameter `key`.
    pub fn param(&self, key: &str) -> Result<f64, ModelError> {
        self.index(key)
            .map(|i| self.values[i])
            .ok_or_else(|| self.unknown(key))
    }

    /// Checks that `value` is acceptable for parameter `key` (finite; positive for a mass or
    /// inertia; nonzero for a divisor) without setting it.
    pub fn check_param(&self, key: &str, value: f64) -> Result<(), ModelError> {
        let i = self.index(key).ok_or_else(|| self.unknown(key))?;
        let c = self
            .derivation
            .constraints
            .get(i)
            .copied()
            .unwrap_or_default();
        check_value(key, value, c)
    }

    /// Sets parameter `key`, checking the value: finite; positive for a mass or inertia;
    /// nonzero for a divisor. On error the value is unchanged.
    pub fn set_param(&mut self, key: &str, value: f64) -> Result<(), ModelError> {
        let i = self.index(key).ok_or_else(|| self.unknown(key))?;
        let c = self
            .derivation
            .constraints
            .get(i)
            .copied()
            .unwrap_or_default();
        check_value(key, value, c)?;
        self.values[i] = value;
        Ok(())
    }

    /// Checks every parameter against its constraint.
    pub fn validate(&self) -> Result<(), ModelError> {
        for (i, m) in self.meta.iter().enumerate() {
            let c = self
                .derivation
                .constraints
                .get(i)
                .copied()
                .unwrap_or_default();
            check_value(&m.key, self.values[i], c)?;
        }
        for u in rotorgen_lagrange::codegen::denominators(&self.derivation) {
            if self.eval(&u) == 0.0 {
                let denominator = self.derivation.names.display(&u);
                return Err(ModelError::ZeroDenominator { denominator });
            }
        }
        Ok(())
    }

    /// Evaluates an expression of the parameters at the current values (coordinates,
    /// velocities, the spin and time evaluate to zero).
    pub fn eval(&self, e: &Expr) -> f64 {
        e.eval(&|a| match a {
            Atom::Param(i) => self.values.get(*i as usize).copied().unwrap_or(f64::NAN),
            _ => 0.0,
        })
    }

    fn matrix(&self, m: &SparseMatrix) -> DMatrix<f64> {
        let mut out = DMatrix::zeros(m.n, m.n);
        for (i, j, e) in &m.entries {
            out[(*i, *j)] = self.eval(e);
        }
        out
    }

    /// The exact derivatives of M, C_b, G and K with respect to every parameter, at the
    /// current parameters (not validated): the run-time engine differentiates the
    /// derivation's matrices once, on first use.
    pub fn matrix_derivatives(&self) -> crate::MatrixDerivatives {
        let symbolic = self
            .derivatives
            .get_or_init(|| rotorgen_lagrange::sensitivity::param_derivatives(&self.derivation));
        super::derivatives::evaluate(self, symbolic)
    }

    /// M, C_b, G and K at the current parameters (not validated).
    pub fn system_matrices(&self) -> SystemMatrices {
        let d = &self.derivation;
        SystemMatrices {
            mass: self.matrix(&d.mass),
            damping: self.matrix(&d.damping),
            gyroscopic: self.matrix(&d.gyroscopic),
            stiffness: self.matrix(&d.stiffness),
        }
    }

    /// The axial position (m) of each declared station, in declaration order.
    pub fn station_positions(&self) -> Vec<Option<f64>> {
        self.stations
            .iter()
            .map(|s| s.z.as_ref().map(|z| self.eval(z)))
            .collect()
    }

    /// The declared unbalance as the analyses' [`Forcing`](crate::analysis::Forcing), at the
    /// current parameters: a force on (x, y) is a [`RotatingLoad`](crate::analysis::RotatingLoad)
    /// at phase φ; a moment on (θx, θy) one at phase φ + 90° (`M_θx = iΩ²A e^{iφ}`,
    /// `M_θy = Ω²A e^{iφ}`). Both scale with Ω². It gives the same force vector as
    /// [`unbalance_forcing`](Self::unbalance_forcing).
    pub fn forcing(&self) -> crate::analysis::Forcing {
        let names = self.coordinates();
        let name = |i: usize| names.get(i).cloned().unwrap_or_default();
        crate::analysis::Forcing::new(
            self.unbalance
                .iter()
                .map(|u| crate::analysis::RotatingLoad {
                    dof_a: name(u.first),
                    dof_b: name(u.second),
                    magnitude: self.eval(&u.amount),
                    phase_deg: self.eval(&u.phase_deg)
                        + match u.kind {
                            UnbalanceKind::Force => 0.0,
                            UnbalanceKind::Moment => 90.0,
                        },
                    scaling: crate::analysis::LoadScaling::SpeedSquared,
                })
                .collect(),
        )
    }

    /// The complex amplitude `F` of the unbalance forcing `R(t) = Re(F e^{iΩt})` at spin
    /// speed `spin` (rad/s), one entry per coordinate (see [`UnbalanceKind`]).
    pub fn unbalance_forcing(&self, spin: f64) -> Vec<Complex<f64>> {
        let mut f = vec![Complex::new(0.0, 0.0); self.coordinates().len()];
        for u in &self.unbalance {
            let a = spin * spin * self.eval(&u.amount);
            let phase = self.eval(&u.phase_deg).to_radians();
            let base = Complex::from_polar(a, phase);
            let i = Complex::new(0.0, 1.0);
            let (first, second) = match u.kind {
                UnbalanceKind::Force => (base, -i * base),
                UnbalanceKind::Moment => (i * base, base),
            };
            if let Some(x) = f.get_mut(u.first) {
                *x += first;
            }
            if let Some(y) = f.get_mut(u.second) {
                *y += second;
            }
        }
        f
    }
}

fn check_value(key: &str, value: f64, c: ParamConstraint) -> Result<(), ModelError> {
    if !value.is_finite() {
        return Err(ModelError::NonFinite {
            name: key.to_string(),
            value,
        });
    }
    if c.positive && value <= 0.0 {
        return Err(ModelError::NotPositive {
            name: key.to_string(),
            value,
        });
    }
    if c.nonzero && value == 0.0 {
        return Err(ModelError::Zero {
            name: key.to_string(),
        });
    }
    Ok(())
}

impl DynMatrices for DerivedModel {
    fn dof_names(&self) -> Vec<String> {
        self.coordinates().to_vec()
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
        Ok(Some(self.matrix_derivatives()))
    }

    /// The matrices of a derived model do not depend on the speed (Ω multiplies G only).
    fn speed_dependent(&self) -> bool {
        false
    }

    /// The declared `[[stations]]` with their axial positions; without any, the stations
    /// detected from the coordinate names.
    fn stations(&self) -> Vec<crate::analysis::Station> {
        if self.stations.is_empty() {
            let mut st = crate::analysis::detect_stations(self.coordinates());
            crate::analysis::stations::drop_angles(&mut st, &self.derivation().angles);
            return st;
        }
        self.stations
            .iter()
            .zip(self.station_positions())
            .map(|(s, z)| crate::analysis::Station {
                name: s.name.as_str().into(),
                x: s.x,
                y: s.y,
                position: z.filter(|z| z.is_finite()),
            })
            .collect()
    }
    /// The file's `angles = [...]` and the coordinates of its `[[gyroscopic]]` pairs.
    fn angular_dofs(&self) -> Vec<usize> {
        self.derivation().angles.clone()
    }
    /// The file's `[[bearings]]`, with coefficients from the parameters `name.kxx`, … and
    /// their `kind`.
    fn declared_bearings(&self) -> Vec<crate::DeclaredBearing> {
        self.derivation()
            .bearings
            .iter()
            .filter_map(|b| {
                let keys = b.coefficients.clone();
                let d = crate::from_parameters(&b.name, b.x, b.y, keys, |k| self.param(k)).ok()?;
                let seal = self.seals.contains(&b.name);
                Some(d.with_kind(if seal {
                    crate::BearingKind::Seal
                } else {
                    crate::BearingKind::Bearing
                }))
            })
            .collect()
    }
    /// The file's `description`, when not empty.
    fn description(&self) -> Option<String> {
        (!self.description.is_empty()).then(|| self.description.clone())
    }
    /// The file's `speed_range_rpm`.
    fn speed_range_rpm(&self) -> Option<(f64, f64)> {
        self.speed_range_rpm
    }
    /// The file's `operating_range_rpm`.
    fn operating_range_rpm(&self) -> Option<(f64, f64)> {
        self.operating_range_rpm
    }
}
