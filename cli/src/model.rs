//! Resolving a MODEL argument (a built-in name, a `.toml` model file or a `.json` matrix
//! file) into one [`Loaded`] model, and applying a parameter file to it.

use std::path::Path;

use nalgebra::Complex;
use rotorgen::file_model::{DerivedModel, apply_param_file, load_model_path};
use rotorgen::lagrange::Derivation;
use rotorgen::{DynMatrices, SystemMatrices};

use crate::builtin;
use crate::error::{CliError, Result};

/// The implementations behind a model. Every command goes through this enum, so a built-in
/// can switch from its run-time derivation to its macro-compiled form in one place.
#[derive(Debug, Clone)]
pub enum Backend {
    /// Derived at run time by the engine (model files, and built-ins until compiled).
    Derived(DerivedModel),
}

/// One parameter as the commands show it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ParamEntry {
    /// The key (`m1`, `bearing1.kxx`).
    pub key: String,
    /// Current value.
    pub value: f64,
    /// Default value.
    pub default: f64,
    /// Unit (may be empty).
    pub unit: String,
    /// Description (may be empty).
    pub description: String,
    /// A mass or inertia: must be positive.
    pub positive: bool,
    /// A divisor: must be nonzero.
    pub nonzero: bool,
}

/// A model ready for the commands.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// What the user called it (`eight-dof`, `examples/models/jeffcott.toml`).
    pub label: String,
    /// The implementation.
    pub backend: Backend,
}

impl Loaded {
    /// The model's type name.
    pub fn name(&self) -> &str {
        match &self.backend {
            Backend::Derived(m) => m.name(),
        }
    }

    /// One line.
    pub fn description(&self) -> &str {
        match &self.backend {
            Backend::Derived(m) => m.description(),
        }
    }

    /// The coordinate names.
    pub fn dofs(&self) -> Vec<String> {
        self.as_dyn().dof_names()
    }

    /// The spin symbol, if the model declares one.
    pub fn spin_symbol(&self) -> Option<&str> {
        match &self.backend {
            Backend::Derived(m) => m.spin_symbol(),
        }
    }

    /// The model as the analyses see it.
    pub fn as_dyn(&self) -> &dyn DynMatrices {
        match &self.backend {
            Backend::Derived(m) => m,
        }
    }

    /// The symbolic derivation, when the model has one.
    pub fn derivation(&self) -> Option<&Derivation> {
        match &self.backend {
            Backend::Derived(m) => Some(m.derivation()),
        }
    }

    /// Every parameter.
    pub fn params(&self) -> Vec<ParamEntry> {
        match &self.backend {
            Backend::Derived(m) => m
                .params()
                .iter()
                .zip(m.values())
                .map(|(p, v)| {
                    let c = m.constraint(&p.key).unwrap_or_default();
                    ParamEntry {
                        key: p.key.clone(),
                        value: *v,
                        default: p.default,
                        unit: p.unit.clone(),
                        description: p.description.clone(),
                        positive: c.positive,
                        nonzero: c.nonzero,
                    }
                })
                .collect(),
        }
    }

    /// Sets a parameter (validated).
    pub fn set_param(&mut self, key: &str, value: f64) -> Result<(), rotorgen::ModelError> {
        match &mut self.backend {
            Backend::Derived(m) => m.set_param(key, value),
        }
    }

    /// M, C_b, G, K at spin speed `spin` (rad/s), validated.
    pub fn matrices_at(&self, spin: f64) -> Result<SystemMatrices> {
        self.as_dyn()
            .matrices_at(spin)
            .map_err(|source| CliError::Model {
                model: self.label.clone(),
                source,
            })
    }

    /// The complex unbalance forcing amplitude at `spin`, if the model declares unbalance.
    pub fn unbalance_forcing(&self, spin: f64) -> Option<Vec<Complex<f64>>> {
        match &self.backend {
            Backend::Derived(m) if !m.unbalance().is_empty() => Some(m.unbalance_forcing(spin)),
            Backend::Derived(_) => None,
        }
    }

    /// Axial positions of the declared stations: (name, x index, y index, z).
    pub fn stations(&self) -> Vec<(String, usize, usize, Option<f64>)> {
        match &self.backend {
            Backend::Derived(m) => m
                .station_places()
                .iter()
                .zip(m.station_positions())
                .map(|(s, z)| (s.name.clone(), s.x, s.y, z))
                .collect(),
        }
    }
}

/// Resolves MODEL: a built-in name (`chain:N` or `stations` for the chain), a `.toml` model
/// file or a `.json` matrix file; then applies the parameter file, if any.
pub fn resolve(model: &str, stations: Option<usize>, params: Option<&Path>) -> Result<Loaded> {
    let backend = if let Some(b) = builtin::load_builtin(model, stations) {
        b?
    } else {
        let path = Path::new(model);
        match path.extension().and_then(|e| e.to_str()) {
            Some("toml") => Backend::Derived(load_model_path(path)?),
            Some("json") => {
                return Err(CliError::Unsupported(format!(
                    "{model}: matrix files need the analyses, which this build does not have yet"
                )));
            }
            _ => {
                return Err(CliError::UnknownModel {
                    name: model.to_string(),
                    known: builtin::known_names(),
                });
            }
        }
    };
    let mut loaded = Loaded {
        label: model.to_string(),
        backend,
    };
    if let Some(p) = params {
        apply_params(&mut loaded, p)?;
    }
    Ok(loaded)
}

/// Applies a parameter file.
pub fn apply_params(model: &mut Loaded, path: &Path) -> Result<()> {
    let text = std::fs::read_to_string(path).map_err(|e| CliError::io(path.display(), e))?;
    let keys: Vec<String> = model.params().into_iter().map(|p| p.key).collect();
    apply_param_file(&path.display().to_string(), &text, &keys, |k, v| {
        model.set_param(k, v)
    })?;
    Ok(())
}
