//! The report's data and views: the page escapes every text a model brings, `results.json`
//! reads back into the typed report, the tables print one number format per column.

use super::progress::Progress;
use super::{Options, Report, build, html, summary};
use crate::model::resolve;

/// The report of the shipped Jeffcott rotor over a short sweep.
fn jeffcott() -> Report {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/models/jeffcott.toml"
    );
    let model = resolve(path, None, None).expect("the shipped Jeffcott rotor loads");
    let opts = Options {
        speeds: Some("0:6000:31"),
        ..Options::default()
    };
    build(&model, &opts, &Progress::new(false, 0)).expect("the report builds")
}

/// The page with its inline SVG documents removed (they are the report's own drawings).
fn without_svgs(html: &str) -> String {
    let mut out = String::new();
    let mut rest = html;
    while let Some(i) = rest.find("<svg") {
        out.push_str(&rest[..i]);
        let end = rest[i..].find("</svg>").map_or(rest.len(), |e| i + e + 6);
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

#[test]
fn the_page_escapes_every_text_of_the_model() {
    let mut r = jeffcott();
    let evil = "<b>bold</b> & <script>alert(1)</script>";
    r.model = format!("label {evil}");
    r.type_name = format!("Type {evil}");
    r.description = format!("description {evil}");
    r.parameters[0].key = format!("key {evil}");
    r.parameters[0].unit = format!("unit {evil}");
    r.parameters[0].description = format!("param {evil}");
    r.summary.push(format!("summary {evil}"));
    r.page.dofs_text = format!("dofs {evil}");
    r.page.equations_text = Some(format!("equations {evil}"));
    r.page.parameter_file = Some(format!("file {evil}"));
    r.page.notes.push(format!("note {evil}"));
    r.page.figures[0].caption = format!("caption {evil}");
    let u = r.unbalance.as_mut().expect("Jeffcott has an unbalance");
    u.forcing.loads[0].dof_a = format!("dof {evil}");
    u.peaks[0].dof = format!("peak {evil}");
    u.stability_note = Some(format!("unstable {evil}"));
    let page = html::page(&r);
    let text = without_svgs(&page);
    assert!(!text.contains("<b>") && !text.contains("<script"), "{text}");
    let escaped = "&lt;b&gt;bold&lt;/b&gt; &amp; &lt;script&gt;alert(1)&lt;/script&gt;";
    for what in [
        "label",
        "Type",
        "description",
        "key",
        "unit",
        "param",
        "summary",
        "dofs",
        "equations",
        "file",
        "note",
        "caption",
        "dof",
        "peak",
        "unstable",
    ] {
        assert!(
            text.contains(&format!("{what} {escaped}")),
            "`{what}` is not on the page, escaped"
        );
    }
    assert!(text.contains("<title>rotorgen report: label &lt;b&gt;"));
}

#[test]
fn results_json_reads_back_into_the_report() {
    let r = jeffcott();
    let text = crate::output::json(&r);
    let back: Report = serde_json::from_str(&text).expect("results.json is a Report");
    assert_eq!(crate::output::json(&back), text);
    assert_eq!(back.summary, r.summary);
    assert_eq!(back.plots, r.plots);
    assert_eq!(back.page.figures.len(), r.page.figures.len());
    assert_eq!(back.version, env!("CARGO_PKG_VERSION"));
    // The date is today's in UTC: YYYY-MM-DD (not compared: tests must not depend on it).
    let d: Vec<&str> = back.date.split('-').collect();
    assert!(
        d.len() == 3 && d.iter().zip([4, 2, 2]).all(|(p, n)| p.len() == n),
        "{}",
        back.date
    );
    assert!(d.iter().all(|p| p.chars().all(|c| c.is_ascii_digit())));
    // Field by field, the views print the same from either.
    let out = std::path::Path::new("out");
    assert_eq!(summary::text(&back, out), summary::text(&r, out));
    let page = without_svgs(&html::page(&r));
    let figures_removed = without_svgs(&html::page(&back));
    assert_eq!(page, figures_removed);
}

#[test]
fn the_page_states_the_version_and_the_date() {
    let r = jeffcott();
    let page = html::page(&r);
    let line = format!("rotorgen {}, {} (UTC)", r.version, r.date);
    assert!(page.contains(&line), "{line}");
}

/// The report of the built-in 8-DOF rotor (it declares `operating_range_rpm = (22500,
/// 30000)`) over `speeds`, with `--operating-rpm` `flag`.
fn eight_dof(speeds: &str, flag: Option<&str>) -> Report {
    let model = resolve("eight-dof", None, None).expect("the built-in 8-DOF rotor loads");
    let opts = Options {
        speeds: Some(speeds),
        operating_rpm: flag,
        ..Options::default()
    };
    build(&model, &opts, &Progress::new(false, 0)).expect("the report builds")
}

#[test]
fn the_report_uses_the_declared_operating_range_and_says_so() {
    use crate::commands::unbalance::OperatingSource;
    let r = eight_dof("0:30000:31", None);
    assert_eq!(r.operating_range_source, OperatingSource::Model);
    assert_eq!(r.operating_range_rpm, (22_500.0, 30_000.0));
    assert!(!r.operating_range_is_default);
    let said = "the operating range 22500 to 30000 rpm (declared by the model)";
    assert!(
        r.summary.iter().any(|l| l.contains(said)),
        "{:?}",
        r.summary
    );
    assert!(html::page(&r).contains(said));
    let bode = r.figure("bode.svg").expect("a Bode plot");
    assert!(bode.caption.contains(said), "{}", bode.caption);
    // A sweep that stops below the declared range: the default, and why.
    let r = eight_dof("0:20000:21", None);
    assert_eq!(r.operating_range_source, OperatingSource::Default);
    assert_eq!(r.operating_range_rpm, (15_000.0, 20_000.0));
    assert_eq!(r.declared_operating_range_rpm, Some((22_500.0, 30_000.0)));
    let why = "declared 22500 to 30000 rpm lies outside the sweep";
    assert!(r.summary.iter().any(|l| l.contains(why)), "{:?}", r.summary);
    // The flag wins.
    let r = eight_dof("0:30000:31", Some("9000:12000"));
    assert_eq!(r.operating_range_source, OperatingSource::Flag);
    assert_eq!(r.operating_range_rpm, (9_000.0, 12_000.0));
    assert!(
        r.summary
            .iter()
            .any(|l| l.contains("12000 rpm (--operating-rpm)"))
    );
}

#[test]
fn the_report_bode_plot_is_logarithmic_with_the_criticals_and_the_operating_range() {
    let r = eight_dof("0:30000:31", None);
    let svg = &r.figure("bode.svg").expect("a Bode plot").svg;
    assert!(svg.contains("0-peak, log)"), "not a log amplitude axis");
    assert!(svg.contains("critical speed") && svg.contains("operating range"));
    // One dotted line per 1X critical speed in each panel (amplitude, phase).
    let dotted = svg.matches("stroke-dasharray=\"3 3\"").count();
    assert!(
        !r.critical_speeds.is_empty() && dotted == 2 * r.critical_speeds.len(),
        "{dotted} dashed lines for {} critical speeds",
        r.critical_speeds.len()
    );
    // The shaded operating band: the green of the marks in both panels and the legend.
    assert!(svg.matches("#28963C").count() >= 3, "no operating band");
}

#[test]
fn wide_tables_scroll_instead_of_breaking_their_numbers() {
    let page = html::page(&jeffcott());
    let tables = page.matches("<table").count();
    assert!(tables > 0);
    assert_eq!(page.matches("<div class=\"wide\"><table").count(), tables);
    assert!(page.contains("white-space:nowrap") && page.contains(".wide{overflow-x:auto"));
}

#[test]
fn the_rotor_sketch_labels_positions_without_trailing_zeros() {
    let r = eight_dof("0:30000:31", None);
    let svg = &r.figure("rotor.svg").expect("a rotor sketch").svg;
    assert!(
        svg.contains("z = 0.4 m") && svg.contains("z = 0.8 m"),
        "{svg}"
    );
    assert!(!svg.contains("0.4000"), "{svg}");
}

/// A station file that declares `[[cross_coupling]]` gets the Level I section (at its
/// declared speed, with q_A), which reads back from `results.json`; a model without the
/// declaration has none.
#[test]
fn the_level1_section_is_there_when_declared() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/level1_rotor.toml"
    );
    let model = resolve(path, None, None).expect("the fixture loads");
    let opts = Options {
        speeds: Some("0:12000:7"),
        ..Options::default()
    };
    let r = build(&model, &opts, &Progress::new(false, 0)).expect("the report builds");
    let l = &r.level1.as_ref().expect("a Level I section").result;
    assert_eq!((l.speed_rpm, l.q_a), (9000.0, Some(3.0e4)));
    let q0 = l.threshold.expect("a threshold");
    assert_eq!(l.ratio, Some(q0 / 3.0e4));
    assert!(r.figure("level1.svg").is_some() && r.plots.iter().any(|p| p == "level1.svg"));
    let line = r
        .summary
        .iter()
        .find(|s| s.starts_with("Level I at 9000 rpm"))
        .expect("a summary line");
    assert!(line.contains("Q0/q_A = "), "{line}");
    let page = html::page(&r);
    assert!(page.contains("id=\"level1-stability\"") && page.contains("id=\"level1-qa\""));
    let back: Report = serde_json::from_str(&crate::output::json(&r)).expect("reads back");
    assert_eq!(back.level1.map(|j| j.result), r.level1.map(|j| j.result));
    assert!(jeffcott().level1.is_none());
}

/// The report of `chain:10` (40 DOFs) over 11 speeds, default or `--all-modes`.
fn chain10(all_modes: bool) -> Report {
    let model = resolve("chain:10", None, None).expect("the built-in chain loads");
    let opts = Options {
        speeds: Some("0:8000:11"),
        all_modes,
        ..Options::default()
    };
    build(&model, &opts, &Progress::new(false, 0)).expect("the report builds")
}

fn close(a: f64, b: f64, rel: f64, abs: f64) -> bool {
    (a - b).abs() <= abs + rel * a.abs().max(b.abs())
}

#[test]
fn a_40_dof_report_tracks_the_window_by_the_partial_solver_as_the_dense_one_does() {
    let (partial, dense) = (chain10(false), chain10(true));
    let (p, d) = (&partial.campbell, &dense.campbell);
    // The partial solver at every speed, proved complete; the dense one tracks every mode.
    assert_eq!(p.window.len(), p.speeds_rpm.len());
    assert!(p.window.iter().all(|w| w.eigenvalues_counted >= 24));
    assert!(d.window.is_empty());
    assert_eq!(d.modes.len(), 40);
    assert!(p.modes.len() >= 12 && p.modes.len() < d.modes.len());
    // Each windowed track is the dense track of the same id, point by point.
    for (tp, td) in p.modes.iter().zip(&d.modes) {
        assert_eq!(tp.id, td.id);
        assert_eq!(tp.whirl, td.whirl, "track {}", tp.id);
        for (k, (fp, fd)) in tp.frequency_hz.iter().zip(&td.frequency_hz).enumerate() {
            let (fp, fd) = (fp.expect("in the window"), fd.expect("tracked"));
            assert!(
                close(fp, fd, 1e-9, 0.0),
                "track {} speed {k}: {fp} {fd}",
                tp.id
            );
            let (lp, ld) = (
                tp.log_dec[k].unwrap_or(f64::NAN),
                td.log_dec[k].unwrap_or(0.0),
            );
            assert!(
                close(lp, ld, 1e-6, 1e-9),
                "track {} speed {k}: {lp} {ld}",
                tp.id
            );
        }
    }
    // The same critical speeds (Brent to 1e-9) and stability onset (bisected to 0.01 rpm; the
    // two solvers' error bounds may move the verdict's zero by about as much).
    let (cp, cd) = (&partial.critical_speeds, &dense.critical_speeds);
    assert_eq!(cp.len(), cd.len());
    assert!(!cp.is_empty());
    for (a, b) in cp.iter().zip(cd) {
        assert!(close(a.rpm, b.rpm, 1e-8, 0.0), "{} {}", a.rpm, b.rpm);
        assert!(close(a.log_dec, b.log_dec, 1e-6, 1e-9));
        assert_eq!((a.track, a.whirl), (b.track, b.whirl));
    }
    let (sp, sd) = (partial.stability.onset_rpm, dense.stability.onset_rpm);
    let (sp, sd) = (
        sp.expect("chain is unstable"),
        sd.expect("chain is unstable"),
    );
    assert!((sp - sd).abs() < 0.05, "{sp} {sd}");
    // The mode tables list every mode either way; the page says what the window covers.
    assert_eq!(partial.modal[0].modes.len(), 40);
    let note = |r: &Report| r.page.notes.iter().any(|n| n.contains("partial solver"));
    assert!(note(&partial) && !note(&dense));
}

#[test]
fn small_models_and_all_modes_keep_the_dense_solver() {
    use rotorgen::analysis::EigenMethod;
    let small = resolve("eight-dof", None, None).expect("the built-in 8-DOF rotor loads");
    assert_eq!(
        super::build::campbell_options(&small, false),
        rotorgen::analysis::ModalOptions::default()
    );
    let chain = resolve("chain:10", None, None).expect("the built-in chain loads");
    assert_eq!(
        super::build::campbell_options(&chain, false).method,
        EigenMethod::Krylov
    );
    assert_eq!(
        super::build::campbell_options(&chain, true).method,
        EigenMethod::Dense
    );
    let r = eight_dof("0:30000:31", None);
    assert!(r.campbell.window.is_empty());
    assert!(!r.page.notes.iter().any(|n| n.contains("partial solver")));
}

/// The `level1` text and the report's summary line word the threshold and q_A with the same
/// fragments (`commands::level1::wording`): both, exactly, with and without a threshold and
/// q_A.
#[test]
fn level1_text_and_summary_line_share_their_wording() {
    use crate::commands::level1::{Level1Json, summary as level1_summary};
    use rotorgen::analysis::level1::Level1;
    let result = |threshold: Option<f64>, q_a: Option<f64>| Level1 {
        speed_rpm: 9000.0,
        sites: Vec::new(),
        curve: Vec::new(),
        threshold,
        q_max: 1.0e10,
        q_a,
        ratio: threshold.zip(q_a).map(|(t, a)| t / a),
        log_dec_at_q_a: q_a.map(|_| 0.125),
    };
    let line = |r: &Level1| {
        let j = Level1Json {
            model: "m".into(),
            result: r.clone(),
        };
        super::level1::summary_line(Some(&j)).expect("a line")
    };
    let first = |r: &Level1| {
        level1_summary(r)
            .lines()
            .take(2)
            .collect::<Vec<_>>()
            .join("|")
    };
    let both = result(Some(6.0e4), Some(3.0e4));
    assert_eq!(
        line(&both),
        "Level I at 9000 rpm: threshold Q0 = 60000 N/m; at q_A = 30000 N/m log dec 0.1250, Q0/q_A = 2.000"
    );
    assert_eq!(
        first(&both),
        "threshold Q0 = 60000 N/m (log dec of the least-damped forward mode 0)|q_A = 30000 N/m: log dec 0.1250, Q0/q_A = 2.000"
    );
    let none = result(None, Some(3.0e4));
    assert_eq!(
        line(&none),
        "Level I at 9000 rpm: no threshold below Q = 1.0000e10 N/m; at q_A = 30000 N/m log dec 0.1250"
    );
    assert_eq!(
        first(&none),
        "no threshold below Q = 1.0000e10 N/m: the least-damped forward mode stays damped|q_A = 30000 N/m: log dec 0.1250"
    );
    let bare = result(Some(6.0e4), None);
    assert_eq!(line(&bare), "Level I at 9000 rpm: threshold Q0 = 60000 N/m");
    assert_eq!(
        first(&bare),
        "threshold Q0 = 60000 N/m (log dec of the least-damped forward mode 0)|"
    );
}

/// `results.json` written section by section in parallel is serde_json's pretty form of the
/// report, byte for byte (a field added to the report but not to the writer fails this).
#[test]
fn results_json_is_serde_json_s_pretty_form() {
    for r in [jeffcott(), eight_dof("0:30000:31", None), chain10(false)] {
        assert_eq!(
            super::json::results_json(&r),
            crate::output::json(&r),
            "{}",
            r.model
        );
    }
}
