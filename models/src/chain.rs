//! The N-station chain rotor: [`Chain40`], the 40-station (160-DOF) chain of the benchmarks,
//! generated at build time by `build.rs` with the engine's code generator (what
//! `#[derive(Model)]` emits, for a model too regular to write out by hand), and [`derived`],
//! the chain of any N derived at run time with default parameters (a steel shaft of 50 mm
//! diameter and 0.8 m length, equal station masses, the 8-DOF model's bearings), stations
//! placed along z, and a static unbalance at the middle station. See
//! `rotorgen_lagrange::chain` for its definition.

use rotorgen::Bearing;
use rotorgen::file_model::{DerivedModel, ParamMeta, StationPlace, UnbalanceKind, UnbalanceLoad};
use rotorgen::lagrange::chain::{GyroForm, chain_spec};
use rotorgen::lagrange::{Atom, Decl, Expr, Loc};

include!(concat!(env!("OUT_DIR"), "/chain.rs"));

/// The largest N accepted (the derivation grows with N; 250 stations is 1000 DOFs).
pub const MAX_STATIONS: usize = 250;

/// Why the chain of `n` stations could not be built.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ChainError {
    /// `n` is outside `2..=MAX_STATIONS`.
    #[error("chain: the number of stations must be between 2 and {MAX_STATIONS}, got {0}")]
    Stations(usize),
    /// The engine rejected the declaration (a bug: the chain is fixed).
    #[error("chain:{n}: {message}")]
    Derive {
        /// The number of stations.
        n: usize,
        /// The engine's message.
        message: String,
    },
}

/// Derives the chain of `n` stations at run time, with its default parameters, stations
/// and unbalance (the `chain` built-in of the command line).
pub fn derived(n: usize) -> Result<DerivedModel, ChainError> {
    if !(2..=MAX_STATIONS).contains(&n) {
        return Err(ChainError::Stations(n));
    }
    let mut spec = chain_spec(n, GyroForm::Force);
    spec.params.push(Decl::new("unbalance.static", Loc(0)));
    let length = 0.8;
    let le = length / (n - 1) as f64;
    let mut meta = Vec::new();
    for s in 1..=n {
        meta.push(
            ParamMeta::new(format!("m_{s}"), 40.0 / n as f64, "kg")
                .describe(format!("mass at station {s}")),
        );
        meta.push(
            ParamMeta::new(format!("it_{s}"), 0.17 / n as f64, "kg m^2")
                .describe(format!("transverse inertia at station {s}")),
        );
        meta.push(
            ParamMeta::new(format!("ip_{s}"), 0.34 / n as f64, "kg m^2")
                .describe(format!("polar inertia at station {s}")),
        );
    }
    meta.push(ParamMeta::new("ei", 61359.23151542566, "N m^2").describe("shaft bending stiffness"));
    meta.push(ParamMeta::new("le", le, "m").describe("element length"));
    let bearings = [
        (
            "bearing1",
            [1.0e7, 2.0e6, -2.0e6, 1.5e7, 2000.0, 100.0, 100.0, 2500.0],
        ),
        (
            "bearing2",
            [1.2e7, 1.5e6, -1.5e6, 1.8e7, 2500.0, 50.0, 50.0, 3000.0],
        ),
    ];
    for (b, values) in bearings {
        for (f, v) in Bearing::FIELDS.iter().zip(values) {
            let unit = if f.starts_with('k') { "N/m" } else { "N s/m" };
            meta.push(ParamMeta::new(format!("{b}.{f}"), v, unit));
        }
    }
    meta.push(
        ParamMeta::new("unbalance.static", 1.0e-4, "kg m")
            .describe("static unbalance at the middle station"),
    );
    let model = DerivedModel::from_spec(&spec, meta).map_err(|e| ChainError::Derive {
        n,
        message: e.to_string(),
    })?;
    let names = &model.derivation().names;
    let index = |c: &str| names.coordinates.iter().position(|x| x == c).unwrap_or(0);
    let param = |k: &str| {
        names
            .params
            .iter()
            .position(|x| x == k)
            .map(|i| Expr::atom(Atom::Param(i as u32)))
            .unwrap_or_default()
    };
    let le_expr = param("le");
    let stations = (1..=n)
        .map(|s| StationPlace {
            name: s.to_string(),
            x: index(&format!("x_{s}")),
            y: index(&format!("y_{s}")),
            z: Some(le_expr.scale(&rotorgen::lagrange::Rational::int((s - 1) as i64))),
        })
        .collect();
    let mid = n.div_ceil(2);
    let unbalance = vec![UnbalanceLoad {
        kind: UnbalanceKind::Force,
        first: index(&format!("x_{mid}")),
        second: index(&format!("y_{mid}")),
        amount: param("unbalance.static"),
        phase_deg: Expr::zero(),
    }];
    Ok(model
        .with_description(format!(
            "{n}-station beam rotor on two bearings ({} DOFs)",
            4 * n
        ))
        .with_stations(stations)
        .with_unbalance(unbalance))
}
