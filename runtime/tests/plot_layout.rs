//! What an engineer reads off each plot, checked inside the plot's own box: axis ranges,
//! the unwrapped phase, the log amplitude axis, the δ = 0.1 line, legends that cover no
//! curve, curves at sub-pixel precision. With `ROTORGEN_WRITE_PLOTS=<dir>` the SVGs are
//! written there (relative to the workspace root).

use rotorgen::analysis::plot::*;
use rotorgen::analysis::*;

fn write(name: &str, svg: &str) {
    if let Ok(dir) = std::env::var("ROTORGEN_WRITE_PLOTS") {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        write_svg(root.join(dir).join(name), svg).unwrap();
    }
}

/// The value of attribute `name` in the tag `tag`.
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let i = tag.find(&key)? + key.len();
    Some(&tag[i..i + tag[i..].find('"')?])
}

/// Every tag `<name ...>` of the document.
fn tags<'a>(svg: &'a str, name: &str) -> Vec<&'a str> {
    let open = format!("<{name} ");
    svg.match_indices(&open)
        .map(|(i, _)| &svg[i..i + svg[i..].find('>').unwrap()])
        .collect()
}

/// The clip rectangles of the sub-pixel layers: (left, top, right, bottom).
fn plot_boxes(svg: &str) -> Vec<(f64, f64, f64, f64)> {
    let defs: Vec<&str> = svg.split("<clipPath ").skip(1).collect();
    defs.iter()
        .map(|d| {
            let r = &d[d.find("<rect ").unwrap()..];
            let f = |k| attr(r, k).unwrap().parse::<f64>().unwrap();
            let (x, y) = (f("x"), f("y"));
            (x, y, x + f("width"), y + f("height"))
        })
        .collect()
}

/// The points of the sub-pixel polylines of colour `stroke` (any colour: `None`).
fn curve_points(svg: &str, stroke: Option<&str>) -> Vec<(f64, f64)> {
    tags(svg, "polyline")
        .into_iter()
        .filter(|t| t.contains("stroke-linejoin=\"round\""))
        .filter(|t| stroke.is_none_or(|s| attr(t, "stroke") == Some(s)))
        .flat_map(|t| {
            attr(t, "points")
                .unwrap()
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

/// The (x, y) of the `<text>` whose content is `content`.
fn text_at(svg: &str, content: &str) -> Option<(f64, f64)> {
    let i = svg.find(&format!(">\n{content}\n</text>"))?;
    let tag = &svg[svg[..i].rfind("<text ")?..i];
    Some((attr(tag, "x")?.parse().ok()?, attr(tag, "y")?.parse().ok()?))
}

/// Numbers of the tick labels left of the plot box `b` (the y axis).
fn y_tick_values(svg: &str, b: (f64, f64, f64, f64)) -> Vec<f64> {
    svg.split("<text ")
        .skip(1)
        .filter_map(|t| {
            let t = &format!(" {t}");
            let x: f64 = attr(t, "x")?.parse().ok()?;
            let y: f64 = attr(t, "y")?.parse().ok()?;
            let body = t[t.find('>')? + 1..].trim();
            let body = body.split('<').next()?.trim();
            (x < b.0 && y >= b.1 - 10.0 && y <= b.3 + 10.0)
                .then(|| body.parse::<f64>().ok())
                .flatten()
        })
        .collect()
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
    assert!(ticks.len() >= 3, "{ticks:?}");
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
