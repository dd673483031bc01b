//! Matrix models (JSON, speed tables, large sizes), bad input, serde and the macro's trait.

mod common;

use common::{EightDof, beam_model};
use nalgebra::DMatrix;
use rotorgen::analysis::*;
use rotorgen::{
    DynMatrices, Equations, MatrixEquations, ModelError, ModelInfo, ParamInfo, SystemMatrices,
};

#[test]
fn json_round_trip_and_flat_matrices() {
    let model = EightDof::default().matrix_model();
    let json = model.to_json_string().unwrap();
    let back = MatrixModel::from_json_str(&json).unwrap();
    assert_eq!(back, model);
    assert_eq!(back.stations()[2].position, Some(0.8));
    let flat =
        r#"{"dof_names": ["x", "y"], "mass": [2, 0, 0, 2], "stiffness": [[800, 0], [0, 800]]}"#;
    let m = MatrixModel::from_json_str(flat).unwrap();
    assert_eq!(m.matrices().mass[(1, 1)], 2.0);
    assert_eq!(m.matrices().damping, DMatrix::zeros(2, 2));
    let modal = modal_analysis(&m, 0.0).unwrap();
    assert!((modal.modes[0].undamped_natural_frequency_rad_s - 20.0).abs() < 1e-12);
}

#[test]
fn matrix_model_gives_the_same_results_as_the_trait_model() {
    let a = EightDof::default();
    let b = a.matrix_model();
    let s = rpm_to_rad_s(12_345.0);
    assert_eq!(
        modal_analysis(&a, s).unwrap(),
        modal_analysis(&b, s).unwrap()
    );
}

#[test]
fn speed_table_interpolates_linearly_and_rejects_speeds_outside() {
    let eye = DMatrix::<f64>::identity(2, 2);
    let model = MatrixModel::new(
        common::names(&["x", "y"]),
        eye.clone(),
        &eye * 0.1,
        DMatrix::zeros(2, 2),
        &eye * 100.0,
    )
    .unwrap()
    .with_speed_table(
        vec![100.0, 200.0],
        Some(vec![&eye * 100.0, &eye * 400.0]),
        Some(vec![&eye * 1.0, &eye * 3.0]),
    )
    .unwrap();
    let mid = model.matrices_at(150.0).unwrap();
    assert_eq!(mid.stiffness[(0, 0)], 250.0);
    assert_eq!(mid.damping[(1, 1)], 2.0);
    assert!(model.speed_dependent());
    let err = modal_analysis(&model, 250.0).unwrap_err();
    assert_eq!(
        err,
        AnalysisError::SpeedOutsideTable {
            speed: 250.0,
            min: 100.0,
            max: 200.0
        }
    );
    let speeds = SpeedRange::new(50.0, 150.0, 3).speeds().unwrap();
    assert!(matches!(
        campbell(&model, &speeds),
        Err(AnalysisError::SpeedOutsideTable { .. })
    ));
    let forcing = Forcing::new(vec![RotatingLoad::unbalance("x", "y", 1e-3, 0.0)]);
    assert!(matches!(
        unbalance_response(&model, &forcing, &[300.0]),
        Err(AnalysisError::SpeedOutsideTable { .. })
    ));
    // Through the trait itself: a typed model error.
    assert!(matches!(
        model.matrices_at(10.0),
        Err(ModelError::SpeedOutsideTable { .. })
    ));
}

#[test]
fn bad_matrix_input_is_a_typed_error() {
    let eye = DMatrix::<f64>::identity(2, 2);
    let z = DMatrix::<f64>::zeros(2, 2);
    let names = common::names(&["x", "y"]);
    let mut nan = eye.clone();
    nan[(1, 1)] = f64::NAN;
    assert!(matches!(
        MatrixModel::new(names.clone(), nan, z.clone(), z.clone(), eye.clone()),
        Err(AnalysisError::Model(ModelError::NonFiniteMatrix { .. }))
    ));
    let mut negative = eye.clone();
    negative[(0, 0)] = -1.0;
    assert!(matches!(
        MatrixModel::new(names.clone(), negative, z.clone(), z.clone(), eye.clone()),
        Err(AnalysisError::Model(ModelError::NotPositive { .. }))
    ));
    let singular = DMatrix::from_element(2, 2, 1.0);
    assert_eq!(
        MatrixModel::new(names.clone(), singular, z.clone(), z.clone(), eye.clone()).unwrap_err(),
        AnalysisError::Model(ModelError::SingularMass)
    );
    let wide = DMatrix::<f64>::zeros(2, 3);
    assert!(matches!(
        MatrixModel::new(names.clone(), eye.clone(), z.clone(), z.clone(), wide),
        Err(AnalysisError::Shape {
            rows: 2,
            cols: 3,
            ..
        })
    ));
    let mut inf = eye.clone();
    inf[(0, 1)] = f64::INFINITY;
    assert!(MatrixModel::new(names, eye, z.clone(), z, inf).is_err());
}

/// A model implementing the trait by hand whose G has the wrong shape.
struct BadShapes;

impl DynMatrices for BadShapes {
    fn dof_names(&self) -> Vec<String> {
        common::names(&["x", "y"])
    }
    fn matrices_at(&self, _spin: f64) -> Result<SystemMatrices, ModelError> {
        let eye = DMatrix::<f64>::identity(2, 2);
        Ok(SystemMatrices {
            mass: eye.clone(),
            damping: DMatrix::zeros(2, 2),
            gyroscopic: DMatrix::zeros(3, 3),
            stiffness: eye * 100.0,
        })
    }
}

#[test]
fn inconsistent_matrices_from_a_trait_implementation_are_a_typed_error() {
    let shape = |r: Result<ModalAnalysis, AnalysisError>| {
        matches!(
            r,
            Err(AnalysisError::Model(ModelError::Shape { ref name, rows: 3, cols: 3, expected: 2 }))
                if name == "G"
        )
    };
    assert!(shape(modal_analysis(&BadShapes, 0.0)));
    assert!(shape(modal_analysis(&BadShapes, 10.0)));
    let mats = BadShapes.matrices_at(0.0).unwrap();
    assert!(matches!(
        mats.state_matrix(1.0),
        Err(ModelError::Shape { .. })
    ));
}

#[test]
fn mismatched_matrix_file_is_a_typed_error() {
    let rows = r#"{"dof_names": ["x", "y"], "mass": [[1, 0], [0, 1], [0, 0]], "stiffness": [[1, 0], [0, 1]]}"#;
    assert!(
        matches!(MatrixModel::from_json_str(rows), Err(AnalysisError::MatrixFile(m)) if m.contains("3 rows"))
    );
    let cols =
        r#"{"dof_names": ["x", "y"], "mass": [[1, 0], [0, 1]], "stiffness": [[1, 0, 0], [0, 1]]}"#;
    assert!(
        matches!(MatrixModel::from_json_str(cols), Err(AnalysisError::MatrixFile(m)) if m.contains("row 0"))
    );
    let flat = r#"{"dof_names": ["x", "y"], "mass": [1, 0, 0], "stiffness": [1, 0, 0, 1]}"#;
    assert!(matches!(
        MatrixModel::from_json_str(flat),
        Err(AnalysisError::MatrixFile(_))
    ));
    let table = r#"{"dof_names": ["x"], "mass": [[1]], "stiffness": [[1]],
        "speed_table": {"speeds_rad_s": [0, 10], "stiffness": [[[1]]]}}"#;
    assert!(
        matches!(MatrixModel::from_json_str(table), Err(AnalysisError::MatrixFile(m)) if m.contains("1 matrices for 2 speeds"))
    );
    let unknown = r#"{"dof_names": ["x"], "mass": [[1]], "stiffnes": [[1]]}"#;
    assert!(matches!(
        MatrixModel::from_json_str(unknown),
        Err(AnalysisError::MatrixFile(_))
    ));
    let reversed = r#"{"dof_names": ["x"], "mass": [[1]], "speed_table": {"speeds_rad_s": [10, 0], "stiffness": [[[1]], [[2]]]}}"#;
    assert!(matches!(
        MatrixModel::from_json_str(reversed),
        Err(AnalysisError::ReversedSpeedRange { .. })
    ));
    assert!(matches!(
        MatrixModel::from_json_file("/nonexistent/model.json"),
        Err(AnalysisError::MatrixFile(_))
    ));
}

#[test]
fn bad_speeds_and_names_are_typed_errors() {
    let model = EightDof::default();
    assert_eq!(
        SpeedRange::new(0.0, 100.0, 0).speeds().unwrap_err(),
        AnalysisError::EmptySpeedRange
    );
    assert!(matches!(
        SpeedRange::new(100.0, 0.0, 5).speeds(),
        Err(AnalysisError::ReversedSpeedRange { .. })
    ));
    assert!(matches!(
        SpeedRange::new(1.0, 1.0, 5).speeds(),
        Err(AnalysisError::ReversedSpeedRange { .. })
    ));
    assert_eq!(
        campbell(&model, &[]).unwrap_err(),
        AnalysisError::EmptySpeedRange
    );
    assert!(matches!(
        campbell(&model, &[10.0, 5.0]),
        Err(AnalysisError::ReversedSpeedRange { .. })
    ));
    assert!(matches!(
        unbalance_response(&model, &Forcing::default(), &[]),
        Err(AnalysisError::EmptySpeedRange)
    ));
    assert!(matches!(
        modal_analysis(&model, f64::NAN),
        Err(AnalysisError::NonFiniteInput { .. })
    ));
    let bad = Forcing::new(vec![RotatingLoad::unbalance("x9", "y2", 1e-4, 0.0)]);
    assert!(
        matches!(unbalance_response(&model, &bad, &[100.0]), Err(AnalysisError::UnknownDof { name, .. }) if name == "x9")
    );
    let d = campbell(&model, &[0.0, 100.0]).unwrap();
    assert!(matches!(
        critical_speeds(&model, &d, &[]),
        Err(AnalysisError::InvalidInput(_))
    ));
    assert!(matches!(
        critical_speeds(&model, &d, &[-1.0]),
        Err(AnalysisError::InvalidInput(_))
    ));
}

#[test]
fn bad_model_parameters_are_typed_errors() {
    let model = EightDof {
        m1: -5.0,
        ..EightDof::default()
    };
    assert!(matches!(
        modal_analysis(&model, 0.0),
        Err(AnalysisError::Model(ModelError::NotPositive { .. }))
    ));
    let model = EightDof {
        it: f64::NAN,
        ..EightDof::default()
    };
    assert!(matches!(
        campbell(&model, &[0.0, 1.0]),
        Err(AnalysisError::Model(ModelError::NonFinite { .. }))
    ));
}

#[test]
fn eigen_solver_failure_and_singular_dynamic_stiffness_are_typed_errors() {
    // M⁻¹K overflows to infinity: the eigen-solver cannot run.
    let eye = DMatrix::<f64>::identity(2, 2);
    let model = MatrixModel::new(
        common::names(&["x", "y"]),
        &eye * 1e-300,
        DMatrix::zeros(2, 2),
        DMatrix::zeros(2, 2),
        &eye * 1e300,
    )
    .unwrap();
    assert!(matches!(
        modal_analysis(&model, 0.0),
        Err(AnalysisError::EigenSolver { .. })
    ));
    // Undamped Jeffcott exactly at resonance: K − Ω²M = 0. A sweep lists the speed as a
    // resonance; the steady state there (a time response's start) is a typed error.
    let model = common::jeffcott(1.0, 100.0, 0.0);
    let forcing = Forcing::new(vec![RotatingLoad::unbalance("x", "y", 1e-3, 0.0)]);
    let r = unbalance_response(&model, &forcing, &[10.0]).unwrap();
    assert_eq!(r.resonance_speeds_rad_s, vec![10.0]);
    assert!(r.speeds_rad_s.is_empty());
    assert_eq!(
        steady_state_initial_conditions(&model, &forcing, 10.0).unwrap_err(),
        AnalysisError::SingularDynamicStiffness { speed: 10.0 }
    );
}

#[test]
fn a_forty_dof_beam_model_works() {
    let model = beam_model(10);
    assert_eq!(model.dof_names().len(), 40);
    assert_eq!(model.stations().len(), 10);
    let d = campbell(&model, &SpeedRange::rpm(0.0, 20_000.0, 5).speeds().unwrap()).unwrap();
    assert_eq!(d.modal[0].modes.len(), 40);
    let forcing = Forcing::new(vec![RotatingLoad::unbalance("x5", "y5", 1e-4, 0.0)]);
    let r = unbalance_response(
        &model,
        &forcing,
        &SpeedRange::rpm(100.0, 20_000.0, 11).speeds().unwrap(),
    )
    .unwrap();
    assert_eq!(r.stations.len(), 10);
}

#[test]
fn results_serialize_with_documented_field_names() {
    let model = EightDof::default();
    let modal = modal_analysis(&model, 500.0).unwrap();
    let v = serde_json::to_value(&modal).unwrap();
    for key in [
        "speed_rad_s",
        "speed_rpm",
        "modes",
        "real_eigenvalues",
        "max_real_part",
        "marginal_tolerance",
        "stability_margin",
        "stable",
        "eigen_solver",
    ] {
        assert!(v.get(key).is_some(), "{key}");
    }
    assert_eq!(v["eigen_solver"], "small");
    let mode = &v["modes"][0];
    for key in [
        "eigenvalue",
        "damped_natural_frequency_hz",
        "damped_natural_frequency_rad_s",
        "undamped_natural_frequency_hz",
        "undamped_natural_frequency_rad_s",
        "damping_ratio",
        "log_dec",
        "error_bound",
        "stable",
        "whirl",
        "shape",
    ] {
        assert!(mode.get(key).is_some(), "{key}");
    }
    assert!(
        mode["eigenvalue"].as_array().is_some_and(|a| a.len() == 2),
        "complex as [re, im]"
    );
    assert!(
        ["forward", "backward", "planar", "mixed", "none"]
            .contains(&mode["whirl"]["direction"].as_str().unwrap())
    );
    let d = campbell(
        &model,
        &SpeedRange::rpm(0.0, 30_000.0, 11).speeds().unwrap(),
    )
    .unwrap();
    let v = serde_json::to_value(&d).unwrap();
    assert!(v.get("modal").is_none());
    assert!(v["tracks"][0]["points"][0].get("log_dec").is_some());
    let c = critical_speeds(&model, &d, &[1.0]).unwrap();
    assert!(
        serde_json::to_value(&c).unwrap()[0]
            .get("speed_rpm")
            .is_some()
    );
    let s = serde_json::to_value(stability_onset(&model, &d).unwrap()).unwrap();
    assert_eq!(s["kind"], "stable");
    let forcing = Forcing::model_doc(1e-4, 5e-5, 0.05, 90.0);
    let f = serde_json::to_string(&forcing).unwrap();
    assert_eq!(serde_json::from_str::<Forcing>(&f).unwrap(), forcing);
    let r = unbalance_response(
        &model,
        &forcing,
        &SpeedRange::rpm(100.0, 30_000.0, 31).speeds().unwrap(),
    )
    .unwrap();
    let v = serde_json::to_value(&r).unwrap();
    assert!(
        v["dofs"][0].get("phase_deg").is_some()
            && v["stations"][0]["orbits"][0].get("semi_major").is_some()
    );
    let p = find_peaks(&model, &forcing, &r, &PeakOptions::default()).unwrap();
    assert!(
        serde_json::to_value(&p).unwrap()[0]
            .get("amplification_factor")
            .is_some()
    );
}

/// What `#[derive(Model)]` generates, written by hand: the analyses reach it through the
/// blanket `DynMatrices` impl for every `ModelInfo`.
struct MacroLike {
    inner: EightDof,
}

static EQ: MatrixEquations = MatrixEquations {
    text: "",
    latex: "",
    entries: &[],
};
static EQUATIONS: Equations = Equations {
    mass: EQ,
    damping: EQ,
    gyroscopic: EQ,
    stiffness: EQ,
    forcing: EQ,
};
static PARAMS: [ParamInfo; 1] = [ParamInfo {
    key: "m1",
    positive: true,
    nonzero: true,
}];

impl ModelInfo for MacroLike {
    fn name(&self) -> &'static str {
        "EightDof"
    }
    fn dof_names(&self) -> &'static [&'static str] {
        &common::EIGHT_DOF_NAMES
    }
    fn params(&self) -> &'static [ParamInfo] {
        &PARAMS
    }
    fn spin_symbol(&self) -> Option<&'static str> {
        Some("omega")
    }
    fn equations(&self) -> &'static Equations {
        &EQUATIONS
    }
    fn generated_source(&self) -> &'static str {
        ""
    }
    fn param(&self, key: &str) -> Result<f64, ModelError> {
        match key {
            "m1" => Ok(self.inner.m1),
            _ => Err(ModelError::UnknownParameter {
                name: key.into(),
                known: "m1".into(),
            }),
        }
    }
    fn set_param(&mut self, key: &str, value: f64) -> Result<(), ModelError> {
        match key {
            "m1" => {
                self.inner.m1 = value;
                Ok(())
            }
            _ => Err(ModelError::UnknownParameter {
                name: key.into(),
                known: "m1".into(),
            }),
        }
    }
    fn system_matrices(&self) -> SystemMatrices {
        self.inner.system()
    }
}

#[test]
fn analyses_run_on_a_model_info_implementation() {
    let mut model = MacroLike {
        inner: EightDof::default(),
    };
    assert!(!DynMatrices::speed_dependent(&model));
    assert_eq!(model.stations().len(), 3);
    let speeds = SpeedRange::rpm(0.0, 30_000.0, 31).speeds().unwrap();
    let d = campbell(&model, &speeds).unwrap();
    let reference = campbell(&EightDof::default(), &speeds).unwrap();
    assert_eq!(d.tracks, reference.tracks);
    let forcing = Forcing::model_doc(1e-4, 5e-5, 0.05, 90.0);
    assert!(unbalance_response(&model, &forcing, &speeds[1..]).is_ok());
    let placed = WithStations::positions(&model, &[0.0, 0.4, 0.8]).unwrap();
    assert_eq!(placed.stations()[1].position, Some(0.4));
    model.set_param("m1", -1.0).unwrap();
    assert!(matches!(
        modal_analysis(&model, 0.0),
        Err(AnalysisError::Model(ModelError::NotPositive { .. }))
    ));
}

/// Badly scaled models (beam elements: `M⁻¹K` up to ~1e15 next to the identity block) with no
/// damping, no gyroscopic term and symmetric stiffness: every eigenvalue is `±iω` with `ω²` an
/// eigenvalue of the symmetric-definite `K φ = ω² M φ`, computed here independently (Cholesky
/// of M and a symmetric eigen-solver). 16 DOFs = 32 states (the small solver) and 160 DOFs =
/// 320 states (faer).
#[test]
fn conservative_beam_models_have_every_mode_and_the_right_frequencies() {
    for nodes in [4, 40] {
        conservative_beam(nodes);
    }
}

fn conservative_beam(nodes: usize) {
    let beam = beam_model(nodes);
    let mats = beam.matrices_at(0.0).unwrap();
    let n = mats.ndof();
    let k = (&mats.stiffness + mats.stiffness.transpose()) * 0.5;
    let z = DMatrix::<f64>::zeros(n, n);
    let model =
        MatrixModel::new(beam.dof_names(), mats.mass.clone(), z.clone(), z, k.clone()).unwrap();
    let l_inv = mats
        .mass
        .clone()
        .cholesky()
        .unwrap()
        .l()
        .try_inverse()
        .unwrap();
    let s = &l_inv * &k * l_inv.transpose();
    let mut omega: Vec<f64> = ((&s + s.transpose()) * 0.5)
        .symmetric_eigenvalues()
        .iter()
        .map(|w2| w2.sqrt())
        .collect();
    omega.sort_by(f64::total_cmp);
    // Every mode: the dense solver (a model this size would get a window by default).
    let modal = modal_analysis_with(&model, 0.0, &ModalOptions::all_modes()).unwrap();
    assert!(
        modal.real_eigenvalues.is_empty(),
        "{:?}",
        modal.real_eigenvalues
    );
    assert_eq!(modal.modes.len(), n);
    // The reference's own error: ε‖S‖ in ω², i.e. ε ω_max²/2ω in ω (the low modes of a
    // stiff model are the least accurate in the ω² form).
    let w_max = omega[n - 1];
    for (mode, w) in modal.modes.iter().zip(&omega) {
        let f = mode.damped_natural_frequency_rad_s;
        let tol = 1e-8 * w + 16.0 * f64::EPSILON * w_max * w_max / (2.0 * w);
        assert!((f - w).abs() <= tol, "{f} vs {w}");
        assert!(mode.eigenvalue.re.abs() <= 1e-8 * w, "{}", mode.eigenvalue);
    }
}

/// The 336-DOF beam model (672 states): every mode's residual. Slow in debug builds; run with
/// `cargo test --release -p rotorgen --test matrix_model -- --ignored`.
#[test]
#[ignore]
fn a_336_dof_model_has_small_residuals() {
    use nalgebra::DVector;
    use num_complex::Complex64;
    let model = beam_model(84);
    let spin = 1000.0;
    let modal = modal_analysis(&model, spin).unwrap();
    // Lightly damped everywhere: every root oscillates.
    assert!(modal.real_eigenvalues.is_empty());
    assert_eq!(modal.modes.len(), 336);
    let a = model.matrices_at(spin).unwrap().state_matrix(spin).unwrap();
    let ac = a.map(|v| Complex64::new(v, 0.0));
    for mode in &modal.modes {
        let v = mode.state_vector();
        let r: DVector<Complex64> = &ac * &v - &v * mode.eigenvalue;
        assert!(r.norm() <= 1e-10 * a.norm() * v.norm());
    }
}

#[test]
fn matrix_file_angles_are_declared_by_name_and_round_trip() {
    let model = eight_dof_example();
    assert_eq!(model.angular_dofs(), vec![4, 5]);
    let json = model.to_json_string().unwrap();
    assert!(json.contains("\"angles\""), "{json:.200}");
    let back = MatrixModel::from_json_str(&json).unwrap();
    assert_eq!(back.angular_dofs(), vec![4, 5]);
    // Names do not make angles: `tx`, `ty` are translations until declared.
    let two = |extra: &str| {
        format!(
            r#"{{"dof_names": ["tx", "ty"], {extra} "mass": [1, 0, 0, 1], "stiffness": [1, 0, 0, 1]}}"#
        )
    };
    let plain = MatrixModel::from_json_str(&two("")).unwrap();
    assert!(plain.angular_dofs().is_empty());
    let declared = MatrixModel::from_json_str(&two(r#""angles": ["ty", "tx"],"#)).unwrap();
    assert_eq!(declared.angular_dofs(), vec![0, 1]);
    let r = unbalance_response(
        &declared,
        &Forcing::new(vec![RotatingLoad::unbalance("tx", "ty", 1e-3, 0.0)]),
        &[0.5, 2.0],
    )
    .unwrap();
    assert!(r.dofs.iter().all(|d| d.unit == "rad"));
    let e = MatrixModel::from_json_str(&two(r#""angles": ["tz"],"#)).unwrap_err();
    assert!(e.to_string().contains("`tz`"), "{e}");
    // An x–y pair declared angular is no station.
    let xy = r#"{"dof_names": ["x", "y"], "angles": ["x", "y"], "mass": [1, 0, 0, 1], "stiffness": [1, 0, 0, 1]}"#;
    assert!(
        MatrixModel::from_json_str(xy)
            .unwrap()
            .stations()
            .is_empty()
    );
}

#[test]
fn matrix_files_carry_the_model_metadata() {
    let flat = r#"{"dof_names": ["x", "y"], "mass": [2, 0, 0, 2], "stiffness": [[800, 0], [0, 800]],
        "description": "two masses", "speed_range_rpm": [0, 500], "operating_range_rpm": [100, 200]}"#;
    let m = MatrixModel::from_json_str(flat).unwrap();
    assert_eq!(m.speed_range_rpm(), Some((0.0, 500.0)));
    assert_eq!(m.operating_range_rpm(), Some((100.0, 200.0)));
    assert_eq!(m.description().as_deref(), Some("two masses"));
    // written back and read again
    let back = MatrixModel::from_json_str(&m.to_json_string().unwrap()).unwrap();
    assert_eq!(back, m);
    // optional: absent is none
    let plain = r#"{"dof_names": ["x"], "mass": [1], "stiffness": [1]}"#;
    assert_eq!(
        MatrixModel::from_json_str(plain).unwrap().speed_range_rpm(),
        None
    );
    let bad = flat.replace("[0, 500]", "[500, 0]");
    assert!(
        matches!(MatrixModel::from_json_str(&bad), Err(AnalysisError::MatrixFile(m)) if m.contains("speed_range_rpm") && m.contains("below")),
    );
}
