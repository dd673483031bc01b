//! The plots of the default 8-DOF model. With `ROTORGEN_WRITE_PLOTS=<dir>` the SVGs are also
//! written there, a relative `<dir>` taken from the workspace root (the repository's copies
//! live in `docs/plots/`).

use rotorgen::DynMatrices;
use rotorgen::analysis::plot::*;
use rotorgen::analysis::*;

fn check(name: &str, svg: &str, texts: &[&str]) {
    assert!(
        svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
        "{name} is an SVG document"
    );
    for t in texts {
        assert!(svg.contains(t), "{name} lacks `{t}`");
    }
    if let Ok(dir) = std::env::var("ROTORGEN_WRITE_PLOTS") {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        write_svg(root.join(dir).join(name), svg).unwrap();
    }
}

#[test]
fn default_eight_dof_plots() {
    let model = eight_dof_example();
    let speeds = SpeedRange::rpm(0.0, 30_000.0, 301).speeds().unwrap();
    let d = campbell(&model, &speeds).unwrap();
    let crit = critical_speeds(&model, &d, &[1.0, 2.0]).unwrap();
    let svg = campbell_svg(&d, &crit, &[1.0, 2.0]).unwrap();
    check(
        "campbell.svg",
        &svg,
        &[
            "Rotor speed (rpm)",
            "Damped natural frequency (Hz)",
            "1X",
            "2X",
            "forward whirl",
            "backward whirl",
            "critical speed",
        ],
    );
    check(
        "log_dec.svg",
        &log_dec_svg(&d).unwrap(),
        &["Logarithmic decrement", "stability limit"],
    );

    let forcing = Forcing::model_doc(1.0e-4, 5.0e-5, 0.05, 90.0);
    let sweep = SpeedRange::rpm(100.0, 30_000.0, 301).speeds().unwrap();
    let r = unbalance_response(&model, &forcing, &sweep).unwrap();
    check(
        "bode.svg",
        &bode_svg(&r, &["x1", "x2", "y2", "x3"]).unwrap(),
        &["Amplitude (µm, 0-peak)", "Phase (deg)", "x2"],
    );
    // The polar plot through the first critical speed, finely resolved.
    let fine = unbalance_response(
        &model,
        &forcing,
        &SpeedRange::rpm(2000.0, 6000.0, 801).speeds().unwrap(),
    )
    .unwrap();
    check(
        "polar.svg",
        &polar_svg(&fine, "x2").unwrap(),
        &["Re Q (µm)", "Im Q (µm)", "rpm"],
    );
    let first = crit.iter().find(|c| c.harmonic == 1.0).unwrap();
    let k = r
        .speeds_rpm
        .iter()
        .enumerate()
        .min_by(|a, b| {
            (a.1 - first.speed_rpm)
                .abs()
                .total_cmp(&(b.1 - first.speed_rpm).abs())
        })
        .unwrap()
        .0;
    check(
        "orbit.svg",
        &orbit_svg(&r, &model.stations(), "2", k).unwrap(),
        &["x2 (µm)", "y2 (µm)", "key phaser"],
    );
    let modal = modal_analysis(&model, rpm_to_rad_s(10_000.0)).unwrap();
    check(
        "mode_shapes.svg",
        &mode_shapes_svg(&modal, &model.stations(), &[0, 1, 2, 3]).unwrap(),
        &["Axial position z (m)", "mode 1"],
    );
    check(
        "mode_shapes_high.svg",
        &mode_shapes_svg(&modal, &model.stations(), &[4, 5, 6, 7]).unwrap(),
        &["mode 8"],
    );
}

#[test]
fn plot_input_errors_are_typed() {
    let model = eight_dof_example();
    let r = unbalance_response(
        &model,
        &Forcing::model_doc(1e-4, 5e-5, 0.05, 90.0),
        &[100.0, 200.0],
    )
    .unwrap();
    assert!(matches!(
        bode_svg(&r, &["nope"]),
        Err(AnalysisError::UnknownDof { .. })
    ));
    assert!(matches!(
        bode_svg(&r, &[]),
        Err(AnalysisError::InvalidInput(_))
    ));
    assert!(orbit_svg(&r, &model.stations(), "9", 0).is_err());
    assert!(orbit_svg(&r, &model.stations(), "2", 5).is_err());
    let modal = modal_analysis(&model, 0.0).unwrap();
    let unplaced = detect_stations(&model.dof_names());
    assert!(matches!(
        mode_shapes_svg(&modal, &unplaced, &[0]),
        Err(AnalysisError::InvalidInput(_))
    ));
    assert!(mode_shapes_svg(&modal, &model.stations(), &[99]).is_err());
}
