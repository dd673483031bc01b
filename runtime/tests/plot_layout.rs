//! What an engineer reads off each plot, checked inside the plot's own box: axis ranges,
//! the unwrapped phase, the log amplitude axis, the δ = 0.1 line, legends that cover no
//! curve, curves at sub-pixel precision, titles and ticks without empty fields, `-0` or
//! silly precision. With `ROTORGEN_WRITE_PLOTS=<dir>` the SVGs are
//! written there (relative to the workspace root).

use rotorgen::DynMatrices;
use rotorgen::analysis::plot::*;
use rotorgen::analysis::*;

mod svg_checks;
use svg_checks::*;

fn write(name: &str, svg: &str) {
    if let Ok(dir) = std::env::var("ROTORGEN_WRITE_PLOTS") {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        write_svg(root.join(dir).join(name), svg).unwrap();
    }
}

fn eight_dof_diagram() -> (CampbellDiagram, Vec<CriticalSpeed>) {
    let model = eight_dof_example();
    let speeds = SpeedRange::rpm(0.0, 30_000.0, 151).speeds().unwrap();
    let d = campbell(&model, &speeds).unwrap();
    let crit = critical_speeds(&model, &d, &[1.0]).unwrap();
    (d, crit)
}

#[test]
fn campbell_axis_spans_the_excitation_not_every_mode() {
    let (d, crit) = eight_dof_diagram();
    // 1X at 30 000 rpm is 500 Hz; the axis ends 25 % above it, not at the top mode (~1100 Hz).
    let top_mode = d
        .tracks
        .iter()
        .flat_map(|t| t.points.iter().map(|p| p.frequency_hz))
        .fold(0.0, f64::max);
    assert!(top_mode > 1000.0, "{top_mode}");
    let limit = campbell_frequency_limit(&d, &[1.0]);
    assert!((limit - 625.0).abs() < 1e-9, "{limit}");
    let svg = campbell_svg(&d, &crit, &[1.0]).unwrap();
    write("campbell_layout.svg", &svg);
    let b = plot_boxes(&svg)[0];
    let ticks = y_tick_values(&svg, b);
    let max_tick = ticks.iter().copied().fold(0.0, f64::max);
    assert!((500.0..=625.0).contains(&max_tick), "{ticks:?}");
    // The 1X critical speeds all lie on the axis, in its lower part no longer squeezed:
    // the highest sits above a third of the axis.
    let highest = crit.iter().map(|c| c.frequency_hz).fold(0.0, f64::max);
    assert!(
        highest <= limit && highest > limit / 3.0,
        "{highest} of {limit}"
    );
    // --max-frequency.
    let svg = campbell_svg_with(
        &d,
        &crit,
        &[1.0],
        &CampbellPlot {
            max_frequency_hz: Some(2000.0),
        },
    )
    .unwrap();
    let ticks = y_tick_values(&svg, plot_boxes(&svg)[0]);
    assert!(ticks.iter().any(|t| *t >= 1500.0), "{ticks:?}");
    assert!(
        campbell_svg_with(
            &d,
            &crit,
            &[1.0],
            &CampbellPlot {
                max_frequency_hz: Some(-1.0)
            }
        )
        .is_err()
    );
}

#[test]
fn campbell_legend_and_labels_cover_nothing() {
    let (d, crit) = eight_dof_diagram();
    let svg = campbell_svg(&d, &crit, &[1.0, 2.0]).unwrap();
    let b = plot_boxes(&svg)[0];
    // The legend entries lie above the plot box.
    for label in [
        "forward whirl",
        "backward whirl",
        "excitation n × speed",
        "critical speed",
    ] {
        let (_, y) = text_at(&svg, label).unwrap_or_else(|| panic!("{label}"));
        assert!(
            y + 16.0 < b.1,
            "{label} at {y} inside the plot box from {}",
            b.1
        );
    }
    // The order labels lie outside the plot box (right of it or above it).
    for label in ["1X", "2X"] {
        let (x, y) = text_at(&svg, label).unwrap();
        assert!(
            x > b.2 || y + 16.0 < b.1,
            "{label} at ({x}, {y}) inside {b:?}"
        );
    }
    // The critical circles lie inside the box (they are marked) and no label sits on one.
    let circles: Vec<(f64, f64)> = tags(&svg, "circle")
        .iter()
        .map(|c| {
            (
                attr(c, "cx").unwrap().parse().unwrap(),
                attr(c, "cy").unwrap().parse().unwrap(),
            )
        })
        .filter(|(x, y)| *x >= b.0 && *x <= b.2 && *y >= b.1 && *y <= b.3)
        .collect();
    assert!(circles.len() >= crit.len().min(3), "{circles:?}");
}

#[test]
fn curves_are_drawn_at_sub_pixel_precision() {
    let (d, crit) = eight_dof_diagram();
    for svg in [
        campbell_svg(&d, &crit, &[1.0]).unwrap(),
        log_dec_svg(&d).unwrap(),
    ] {
        let pts = curve_points(&svg, None);
        assert!(pts.len() > 500, "{}", pts.len());
        let fractional = pts
            .iter()
            .filter(|(x, y)| x.fract() != 0.0 || y.fract() != 0.0)
            .count();
        assert!(fractional * 2 > pts.len(), "{fractional} of {}", pts.len());
        // Clipped to the plot box, and the canvas keeps its size (text sizes unchanged).
        assert!(svg.contains("clip-path=\"url(#"));
        assert!(svg.starts_with("<svg width=\"960\" height=\"640\""));
    }
    // Two different plots inline in one page have different clip ids.
    let a = plot_boxes(&campbell_svg(&d, &crit, &[1.0]).unwrap());
    assert_eq!(a.len(), 1);
    let ida = campbell_svg(&d, &crit, &[1.0]).unwrap();
    let idb = log_dec_svg(&d).unwrap();
    let id = |s: &str| attr(tags(s, "clipPath")[0], "id").unwrap().to_string();
    assert_ne!(id(&ida), id(&idb));
}

#[test]
fn log_dec_names_modes_and_draws_the_acceptance_line() {
    let (d, _) = eight_dof_diagram();
    let svg = log_dec_svg(&d).unwrap();
    write("log_dec_layout.svg", &svg);
    assert!(svg.contains("usual acceptance δ = 0.1"));
    assert!(svg.contains("stability limit δ = 0"));
    let b = plot_boxes(&svg)[0];
    // Every mode is named, in the right margin.
    for k in 1..=d.tracks.len() {
        let (x, _) = text_at(&svg, &format!("mode {k}")).unwrap_or_else(|| panic!("mode {k}"));
        assert!(x > b.2, "mode {k} label inside the box");
    }
    // The δ = 0.1 line is drawn (dashed green, horizontal across the box).
    let line = curve_points(&svg, Some("#1E823C"));
    assert_eq!(line.len(), 2);
    assert!((line[0].1 - line[1].1).abs() < 1e-9);
    assert!(line[0].1 > b.1 && line[0].1 < b.3);
    // The smallest decrement (~5e-4 at 30 000 rpm) lies well apart from δ = 0.
    let smallest = d
        .tracks
        .iter()
        .flat_map(|t| t.points.iter().map(|p| p.log_dec))
        .fold(f64::INFINITY, f64::min);
    assert!(smallest > 0.0 && smallest < 1e-3, "{smallest}");
    let zero = curve_points(&svg, Some("#000000"));
    let zero_y = zero[0].1;
    let lowest_curve_y = curve_points(&svg, Some("#1F5AC8"))
        .iter()
        .map(|p| p.1)
        .fold(0.0, f64::max);
    assert!(
        zero_y - lowest_curve_y > 20.0,
        "{zero_y} vs {lowest_curve_y}"
    );
}

#[test]
fn log_dec_scale() {
    assert_eq!(
        LogDecScale::for_values([0.2, 0.5, 1.0].into_iter()),
        LogDecScale::Linear
    );
    let s = LogDecScale::for_values([5e-4, 0.3, 1.2, -0.01].into_iter());
    assert_eq!(s, LogDecScale::SymLog(1e-4));
    for d in [-0.3, -1e-4, 0.0, 5e-4, 0.1, 2.0] {
        assert!((s.from_axis(s.to_axis(d)) - d).abs() < 1e-12 * (1.0 + d.abs()));
    }
    assert!(s.to_axis(5e-4) / s.to_axis(1.0) > 0.15);
    assert!(s.to_axis(-0.01) < 0.0);
}

#[test]
fn phase_is_unwrapped_and_undefined_at_rest() {
    let speeds = [0.0, 100.0, 200.0, 300.0, 400.0, 500.0];
    let amp = [0.0, 1.0, 2.0, 3.0, 2.0, 1.0];
    let phase = [0.0, -170.0, 175.0, 120.0, -100.0, 100.0];
    let p = unwrapped_phase(&speeds, &amp, &phase);
    assert!(p[0].is_nan());
    assert_eq!(&p[1..], &[-170.0, -185.0, -240.0, -100.0, -260.0]);
    for w in p[1..].windows(2) {
        assert!((w[1] - w[0]).abs() <= 180.0);
    }
}

#[test]
fn bode_log_axis_unwrapped_phase_and_marks() {
    let model = eight_dof_example();
    let forcing = Forcing::model_doc(1.0e-4, 5.0e-5, 0.05, 90.0);
    let sweep = SpeedRange::rpm(0.0, 30_000.0, 301).speeds().unwrap();
    let r = unbalance_response(&model, &forcing, &sweep).unwrap();
    let (_, crit) = eight_dof_diagram();
    let options = BodeOptions {
        log_amplitude: true,
        critical_speeds_rpm: crit.iter().map(|c| c.speed_rpm).collect(),
        operating_range_rpm: Some((22_500.0, 30_000.0)),
    };
    let svg = bode_svg_with(&r, &["x1", "x2", "y2", "x3"], &options).unwrap();
    write("bode_log.svg", &svg);
    assert!(svg.contains("0-peak, log)"));
    assert!(svg.contains("critical speed") && svg.contains("operating range"));
    let boxes = plot_boxes(&svg);
    assert_eq!(boxes.len(), 2);
    // Decade ticks: powers of ten only.
    let ticks = y_tick_values(&svg, boxes[0]);
    // At most three decades below the peak (plus the rounding to whole decades): the
    // near-rest response does not squeeze the peaks.
    assert!(ticks.len() >= 3 && ticks.len() <= 5, "{ticks:?}");
    for t in &ticks {
        let e = t.log10();
        assert!((e - e.round()).abs() < 1e-9, "{ticks:?}");
    }
    // The phase of x2 (second colour) never jumps by a turn: unwrapped, and no point at
    // 0 rpm (the first speed).
    let x2 = curve_points(&svg[svg.rfind("<clipPath").unwrap()..], Some("#CD2828"));
    assert!(x2.len() > 250, "{}", x2.len());
    let b = boxes[1];
    assert!(x2.iter().all(|(x, _)| *x > b.0 + 0.5), "a point at 0 rpm");
    for w in x2.windows(2) {
        assert!((w[1].1 - w[0].1).abs() < 0.5 * (b.3 - b.1), "a jump {w:?}");
    }
    // The default is linear, with the unwrapped phase too.
    let lin = bode_svg(&r, &["x2"]).unwrap();
    assert!(lin.contains("(µm, 0-peak)"));
}

/// The 8-DOF rotor's unbalance response over `lo..hi` rpm.
fn eight_dof_response(lo: f64, hi: f64, count: usize) -> UnbalanceResponse {
    let model = eight_dof_example();
    let forcing = Forcing::model_doc(1.0e-4, 5.0e-5, 0.05, 90.0);
    let sweep = SpeedRange::rpm(lo, hi, count).speeds().unwrap();
    unbalance_response(&model, &forcing, &sweep).unwrap()
}

#[test]
fn orbit_is_sub_pixel_with_a_clean_title_and_its_legend_outside() {
    let model = eight_dof_example();
    let r = eight_dof_response(100.0, 30_000.0, 297);
    let k = 100;
    let svg = orbit_svg(&r, &model.stations(), "2", k).unwrap();
    write("orbit_layout.svg", &svg);
    assert_sub_pixel("orbit", &svg, 300);
    assert_clean_text("orbit", &svg);
    let b = plot_boxes(&svg)[0];
    assert_above("orbit", &svg, "position at t = 0", b);
    assert_above("orbit", &svg, "semi-axes", b);
    // The key phaser and the arrow heads are in the sub-pixel layer too.
    assert_eq!(tags(&svg, "polygon").len(), 4);
    assert!(!tags(&svg, "circle").is_empty());
    // An unnamed station: the title names its coordinates, no empty field.
    let mut unnamed = model.stations();
    unnamed[1].name = "".into();
    let svg = orbit_svg(&r, &unnamed, "", k).unwrap();
    assert_clean_text("orbit of an unnamed station", &svg);
    let title = texts(&svg)
        .into_iter()
        .find(|t| t.starts_with("Orbit"))
        .unwrap();
    assert!(title.starts_with("Orbit at x2, y2, "), "{title}");
}

#[test]
fn polar_plot_is_sub_pixel_with_clean_labels() {
    let r = eight_dof_response(2000.0, 6000.0, 801);
    let svg = polar_svg(&r, "x2").unwrap();
    write("polar_layout.svg", &svg);
    assert_sub_pixel("polar", &svg, 700);
    assert_clean_text("polar", &svg);
    let speeds = texts(&svg)
        .into_iter()
        .filter(|t| t.ends_with(" rpm"))
        .count();
    assert!(speeds >= 3, "{speeds} speed labels");
}

#[test]
fn mode_shapes_are_sub_pixel_with_the_legend_above_the_plot() {
    let model = eight_dof_example();
    let modal = modal_analysis(&model, rpm_to_rad_s(10_000.0)).unwrap();
    let placed = model
        .stations()
        .iter()
        .filter(|s| s.position.is_some())
        .count();
    assert!(placed >= 2);
    for shown in [[0, 1, 2, 3], [4, 5, 6, 7]] {
        let svg = mode_shapes_svg(&modal, &model.stations(), &shown).unwrap();
        write(&format!("mode_shapes_layout_{}.svg", shown[0]), &svg);
        assert_sub_pixel("mode shapes", &svg, 4 * 2 * placed);
        assert_clean_text("mode shapes", &svg);
        assert!(texts(&svg).contains(&"Mode shapes at 10000 rpm".to_string()));
        let b = plot_boxes(&svg)[0];
        for m in shown {
            assert_above("mode shapes", &svg, &format!("mode {}:", m + 1), b);
        }
        assert_above("mode shapes", &svg, "x (solid)", b);
        assert_above("mode shapes", &svg, "y (dashed)", b);
        // The station dots (radius 3) lie on the curves, at sub-pixel positions.
        let dots = tags(&svg, "circle")
            .into_iter()
            .filter(|c| attr(c, "r") == Some("3"))
            .count();
        assert_eq!(dots, 4 * 2 * placed);
    }
}

#[test]
fn the_clean_text_check_catches_what_the_issue_saw() {
    let bad = |t: &str| {
        let svg = format!("<svg><text x=\"1\" y=\"1\">\n{t}\n</text></svg>");
        std::panic::catch_unwind(|| assert_clean_text("t", &svg)).is_err()
    };
    assert!(bad("Orbit at station , 3021 rpm"));
    assert!(bad("-0.000"));
    assert!(bad("z = 0.4000 m") && bad("semi-axes 391.104 / 39.371 µm"));
    assert!(!bad("semi-axes 391.1 / 39.37 µm, inclination -12.5°"));
    assert!(!bad("mode 2: 1093 Hz, forward, δ = 0.0005") && !bad("x2 (µm)"));
}

#[test]
fn an_orbit_of_angles_is_in_microradians() {
    let model = eight_dof_example();
    let r = eight_dof_response(100.0, 30_000.0, 31);
    let names = model.dof_names();
    let at = |n: &str| names.iter().position(|d| d == n).unwrap();
    let tilt = Station {
        name: "disk tilt".into(),
        x: at("theta_x"),
        y: at("theta_y"),
        position: None,
    };
    assert_eq!(r.dofs[tilt.x].unit, "rad");
    let svg = orbit_svg(&r, &[tilt], "disk tilt", 10).unwrap();
    let t = texts(&svg);
    assert!(t.contains(&"theta_x (µrad)".to_string()), "{t:?}");
    assert!(t.contains(&"theta_y (µrad)".to_string()), "{t:?}");
    assert!(
        t.iter()
            .any(|s| s.starts_with("semi-axes") && s.contains(" µrad,"))
    );
    assert!(!t.iter().any(|s| s.contains("µm")), "{t:?}");
}
