//! The model-file path: the shipped examples derive, agree with the engine's own declaration,
//! and bad files give located errors.

use rotorgen::DynMatrices;
use rotorgen::file_model::{FileErrorKind, load_model, load_model_path};
use rotorgen_lagrange::{derive_model, seed::eight_dof_spec};

fn example(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/models")
        .join(name)
}

#[test]
fn eight_dof_file_equals_the_engine_seed_declaration() {
    let model = load_model_path(&example("eight_dof.toml")).unwrap();
    let seed = derive_model(&eight_dof_spec()).unwrap();
    let d = model.derivation();
    // Same symbolic matrices, entry by entry (the file declares extra unbalance parameters
    // after the seed's, so compare printed entries).
    for (a, b) in [
        (&d.mass, &seed.mass),
        (&d.damping, &seed.damping),
        (&d.gyroscopic, &seed.gyroscopic),
        (&d.stiffness, &seed.stiffness),
    ] {
        let pa: Vec<_> = a
            .entries
            .iter()
            .map(|(i, j, e)| (*i, *j, d.names.text(e)))
            .collect();
        let pb: Vec<_> = b
            .entries
            .iter()
            .map(|(i, j, e)| (*i, *j, seed.names.text(e)))
            .collect();
        assert_eq!(pa, pb);
    }
    let m = model.matrices_at(0.0).unwrap();
    assert_eq!(m.mass[(2, 2)], 30.0);
    assert_eq!(m.gyroscopic[(4, 5)], 0.3375);
    assert_eq!(m.gyroscopic[(5, 4)], -0.3375);
    let k = 3.0 * 61359.23151542566 / 0.4f64.powi(3);
    assert!((m.stiffness[(0, 0)] - (k + 1.0e7)).abs() < 1e-6 * k);
    assert_eq!(m.stiffness[(0, 1)], 2.0e6);
    assert_eq!(m.damping[(6, 6)], 2500.0);
    assert_eq!(
        model.station_positions(),
        vec![Some(0.0), Some(0.4), Some(0.8)]
    );
    // F = Ω² [0, 0, U, −iU, i l Ud e^{iφ}, l Ud e^{iφ}, 0, 0] with φ = 90°.
    let f = model.unbalance_forcing(10.0);
    assert!((f[2].re - 1.0e-2).abs() < 1e-15 && f[2].im == 0.0);
    assert!((f[3].im + 1.0e-2).abs() < 1e-15);
    let lud = 100.0 * 0.05 * 5.0e-5;
    assert!((f[5].im - lud).abs() < 1e-15 && f[5].re.abs() < 1e-15);
    assert!((f[4].re + lud).abs() < 1e-15);
}

#[test]
fn parameters_are_validated_on_set() {
    let mut model = load_model_path(&example("eight_dof.toml")).unwrap();
    assert!(model.set_param("m1", -1.0).is_err());
    assert!(model.set_param("l", 0.0).is_err());
    assert!(model.set_param("bearing1.kxx", f64::NAN).is_err());
    assert!(model.set_param("nope", 1.0).is_err());
    model.set_param("bearing1.kxx", 0.0).unwrap();
    assert_eq!(model.param("bearing1.kxx").unwrap(), 0.0);
    assert!(model.constraint("m1").unwrap().positive);
    assert!(model.constraint("ei").unwrap().nonzero || model.constraint("l").unwrap().nonzero);
}

fn err(text: &str) -> String {
    load_model("m.toml", text).unwrap_err().to_string()
}

#[test]
fn errors_are_located() {
    let base = "coordinates = [\"x\"]\nkinetic = \"0.5 * m * dot(x).powi(2)\"\npotential = \"0.5 * k * x * x\"\n[parameters]\nm = 1.0\nk = 2.0\n";
    assert!(load_model("m.toml", base).is_ok());
    assert_eq!(
        err(&base.replace("0.5 * k", "0.5 * kk")),
        "m.toml:3:20: potential: unknown symbol `kk`: it is not a coordinate, a parameter, the spin speed, the time or a definition; did you mean `k`?"
    );
    let e = err(&base.replace("kinetic", "kinetc"));
    assert!(
        e.starts_with("m.toml:2:1: kinetc: unknown key `kinetc`; did you mean `kinetic`?"),
        "{e}"
    );
    let e = err(&base.replace("dot(x).powi(2)", "dot(x).powi(3)"));
    assert!(
        e.starts_with("m.toml:2:12: kinetic: the kinetic energy is not quadratic"),
        "{e}"
    );
    let e = err(&base.replace("x * x", "x ^ 2"));
    assert!(
        e.starts_with(
            "m.toml:3:26: potential: cannot parse the expression: unsupported operator `^`"
        ),
        "{e}"
    );
    let e = err(&base.replace("m = 1.0", "m = -1.0"));
    assert!(
        e.starts_with("m.toml:5:5: parameters.m: parameter `m` is a mass"),
        "{e}"
    );
    let e = err(&base.replace("m = 1.0", "m = nan"));
    assert!(
        e.starts_with("m.toml:5:5: parameters.m: the value `nan` is not a finite number"),
        "{e}"
    );
    let e = err(&base.replace("m = 1.0", "m = \"one\""));
    assert!(
        e.starts_with("m.toml:5:5: parameters.m: expected a number"),
        "{e}"
    );
    let e = err(&base.replace("[parameters]", "[parameters"));
    assert!(e.starts_with("m.toml:4:"), "{e}");
    assert!(e.contains("malformed TOML"), "{e}");
    let e = err("kinetic = \"1\"");
    assert_eq!(e, "m.toml:1:1: missing required key `coordinates`");
    // An error of the model as a whole (found by the fuzz test: it had no position).
    let e = err("coordinates = [\"x\"]\npotential = \"0.5 * k * x * x\"\n[parameters]\nk = 2.0\n");
    assert!(
        e.starts_with("m.toml:1:1: the model has no kinetic energy"),
        "{e}"
    );
    let e = err(&format!(
        "{base}[[bearings]]\nname = \"b\"\nx = \"x\"\ny = \"yy\"\n"
    ));
    assert!(e.contains("`yy` is not a declared coordinate"), "{e}");
    assert!(e.starts_with("m.toml:10:6: bearings[0].y:"), "{e}");
}

#[test]
fn every_shipped_example_loads() {
    for entry in std::fs::read_dir(example("")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let m = load_model_path(&path).unwrap_or_else(|e| panic!("{e}"));
            m.validate().unwrap();
            assert!(!m.description().is_empty(), "{}", path.display());
        }
    }
    let _ = FileErrorKind::Missing(String::new());
}

#[test]
fn the_three_eight_dof_files_agree() {
    let a = load_model_path(&example("eight_dof.toml")).unwrap();
    let text = |m: &rotorgen::DerivedModel| {
        let d = m.derivation();
        [&d.mass, &d.damping, &d.gyroscopic, &d.stiffness]
            .iter()
            .map(|s| {
                s.entries
                    .iter()
                    .map(|(i, j, e)| format!("{i},{j}:{}", d.names.text(e)))
                    .collect::<Vec<_>>()
            })
            .collect::<Vec<_>>()
    };
    for other in ["eight_dof_euler.toml", "eight_dof_newton.toml"] {
        let b = load_model_path(&example(other)).unwrap();
        assert_eq!(text(&a), text(&b), "{other}");
        assert_eq!(a.params(), b.params(), "{other}");
    }
}

#[test]
fn double_pendulum_matches_the_closed_form() {
    let m = load_model_path(&example("double_pendulum.toml"))
        .unwrap()
        .matrices_at(0.0)
        .unwrap();
    assert_eq!(m.mass[(0, 0)], 2.0);
    assert_eq!(m.mass[(0, 1)], 1.0);
    assert_eq!(m.mass[(1, 1)], 1.0);
    assert!((m.stiffness[(0, 0)] - 2.0 * 9.81).abs() < 1e-12);
    assert!((m.stiffness[(1, 1)] - 9.81).abs() < 1e-12);
    assert_eq!(m.stiffness[(0, 1)], 0.0);
}

#[test]
fn speed_ranges_are_read_and_checked() {
    let base = "coordinates = [\"x\"]\nkinetic = \"0.5 * m * dot(x).powi(2)\"\npotential = \"0.5 * k * x * x\"\n[parameters]\nm = 1.0\nk = 2.0\n";
    // none declared: none
    let m = load_model("m.toml", base).unwrap();
    assert_eq!(m.speed_range_rpm(), None);
    assert_eq!(m.operating_range_rpm(), None);
    let with = format!(
        "description = \"an oscillator\"\nspeed_range_rpm = [0, 3000.5]\noperating_range_rpm = [1000, 2000]\n{base}"
    );
    let m = load_model("m.toml", &with).unwrap();
    assert_eq!(m.speed_range_rpm(), Some((0.0, 3000.5)));
    assert_eq!(m.operating_range_rpm(), Some((1000.0, 2000.0)));
    assert_eq!(
        DynMatrices::description(&m).as_deref(),
        Some("an oscillator")
    );
    // bad values: located errors
    let bad = |range: &str| err(&format!("speed_range_rpm = {range}\n{base}"));
    let e = bad("[3000, 1000]");
    assert!(
        e.starts_with("m.toml:1:19: speed_range_rpm: ")
            && e.contains("the first speed must be below the second"),
        "{e}"
    );
    let e = bad("[-5, 1000]");
    assert!(e.contains("must not be negative"), "{e}");
    let e = bad("[0, 1000, 2000]");
    assert!(e.contains("expected two speeds in rpm"), "{e}");
    let e = bad("[0, \"fast\"]");
    assert!(e.contains("a number"), "{e}");
    let e = bad("3000");
    assert!(e.contains("an array"), "{e}");
}

#[test]
fn the_shipped_eight_dof_files_declare_the_sweep_range() {
    for f in [
        "eight_dof.toml",
        "eight_dof_euler.toml",
        "eight_dof_newton.toml",
    ] {
        let m = load_model_path(&example(f)).unwrap();
        assert_eq!(m.speed_range_rpm(), Some((0.0, 30000.0)), "{f}");
        assert_eq!(m.operating_range_rpm(), Some((22500.0, 30000.0)), "{f}");
    }
}
