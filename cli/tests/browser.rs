//! End to end: `rotorgen report eight-dof` (and a small station rotor) renders a page that headless Chromium loads from
//! disk with its inline SVG plots (the rotor sketch, Campbell diagram, log dec, mode shapes,
//! Bode, polar, orbit and time response all in the DOM), and whose whole-page screenshot
//! shows, inside each plot's own box (from the DOM), the colours it draws: the sketch's
//! bearings and disks, the Campbell diagram's forward and backward whirl curves, every
//! plot's coloured curves. The same check is run on the page with its plots emptied, where
//! it must fail.
//!
//! Without Chromium the test fails in CI (`CI=true`, where `.ci/run` installs it) and is
//! skipped with a message elsewhere.

use std::path::{Path, PathBuf};
use std::process::Command;

const CHROMIUM: &str = "/usr/bin/chromium";

fn chromium(profile: &Path, extra: &[&str], url: &str) -> std::process::Output {
    let profile = format!("--user-data-dir={}", profile.display());
    Command::new(CHROMIUM)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            &profile,
            "--hide-scrollbars",
            "--window-size=1280,2000",
        ])
        .args(extra)
        .arg(url)
        .output()
        .expect("run chromium")
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorgen-browser-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The plots of every report, in page order.
const FIGURES: [&str; 8] = [
    "rotor",
    "mode_shapes",
    "campbell",
    "log_dec",
    "bode",
    "polar",
    "orbit",
    "time",
];

/// False (with a message) when Chromium is missing outside CI.
fn have_chromium() -> bool {
    if Path::new(CHROMIUM).exists() {
        return true;
    }
    assert!(
        std::env::var("CI").map_or(true, |v| v != "true"),
        "chromium is missing in CI: .ci/run installs it"
    );
    eprintln!("skipping the browser check: {CHROMIUM} not found (apt-get install chromium)");
    false
}

/// Writes the report of `model` into `dir/report` and returns the page's DOM as Chromium
/// loaded it, after checking its heading and that each figure `(id, text)` is in the DOM
/// with an inline SVG that draws something and contains `text`.
fn report_dom(dir: &Path, model: &str, heading: &str, figures: &[(&str, &str)]) -> String {
    let out = dir.join("report");
    let run = Command::new(env!("CARGO_BIN_EXE_rotorgen"))
        .args(["report", model, "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let url = format!("file://{}", out.join("index.html").display());
    let dom = chromium(&dir.join("profile-dom"), &["--dump-dom"], &url);
    let dom = String::from_utf8_lossy(&dom.stdout).to_string();
    assert!(
        dom.contains(&format!("<h1>{heading}</h1>")),
        "page did not load: {dom:.300}"
    );
    for (id, text) in figures {
        let start = dom
            .find(&format!("<figure id=\"{id}\""))
            .unwrap_or_else(|| panic!("plot `{id}` is not in the DOM"));
        let end = start + dom[start..].find("</figure>").expect("figure closes");
        let fig = &dom[start..end];
        assert!(fig.contains("<svg"), "`{id}` has no inline SVG");
        assert!(fig.contains(text), "`{id}` lacks `{text}`");
        assert!(
            fig.matches("<path").count() + fig.matches("<polyline").count() > 0,
            "`{id}` draws nothing"
        );
    }
    assert!(!dom.contains("http://") || dom.contains("http://www.w3.org/2000/svg"));
    dom
}

/// The colour checks of every plot inside its own box on the whole-page screenshot of the
/// report in `dir/report`, then the same on the page with its plots emptied, where every
/// plot must fail them. The screenshots stay in `dir` with `ROTORGEN_KEEP_SCREENSHOTS`.
fn check_plot_boxes(dir: &Path) {
    let index = dir.join("report").join("index.html");
    let (boxes, shot) = render(dir, &index, "report");
    let (counts, missing) = plot_colours(&boxes, &shot, &FIGURES);
    assert!(missing.is_empty(), "{missing:#?}");
    eprintln!("colour pixels per plot [forward, backward, sketch blue, coloured]: {counts:?}");
    // The same check must fail on the page with every plot emptied (each SVG kept at its
    // size, its drawing removed): headings, captions and text alone do not pass it.
    let html = std::fs::read_to_string(&index).unwrap();
    let emptied = index.with_file_name("emptied.html");
    std::fs::write(&emptied, empty_svgs(&html)).unwrap();
    let (boxes, shot) = render(dir, &emptied, "emptied");
    assert_eq!(
        boxes.len(),
        boxes_len(&html),
        "the emptied page lost plot boxes"
    );
    let (counts, missing) = plot_colours(&boxes, &shot, &FIGURES);
    assert_eq!(
        missing.len(),
        FIGURES.len(),
        "the colour check passes for some emptied plots: {counts:?}"
    );
    if std::env::var_os("ROTORGEN_KEEP_SCREENSHOTS").is_some() {
        eprintln!("screenshots kept in {}", dir.display());
    } else {
        let _ = std::fs::remove_dir_all(dir);
    }
}

#[test]
fn report_renders_in_headless_chromium() {
    if !have_chromium() {
        return;
    }
    let dir = temp_dir("eight-dof");
    let dom = report_dom(
        &dir,
        "eight-dof",
        "EightDof",
        &[
            ("campbell", "Campbell diagram"),
            ("log_dec", "logarithmic decrement"),
            ("mode_shapes", "Mode shapes at"),
            ("bode", "Rotor speed (rpm)"),
            ("polar", "Polar plot of x2"),
            ("orbit", "Orbit at station 2"),
            ("time", "Time response at"),
        ],
    );
    assert!(
        dom.contains("id=\"rotor-sketch\""),
        "no inline SVG in the DOM"
    );
    assert!(dom.contains("1X critical speeds: 3719 rpm (planar)"));
    assert!(dom.contains("stable over 0 to 30000 rpm"));
    assert!(dom.contains("Equations of motion") && dom.contains("3*ei/l^3"));
    assert!(dom.contains("22500 to 30000 rpm (declared by the model)"));
    check_plot_boxes(&dir);
}

/// A station rotor (`tests/data/small_station.toml`: 5 nodes, two bearings, an overhung
/// disk, a declared operating range): the rotor drawn to scale, the mode shapes along the
/// shaft, every plot checked inside its own box.
#[test]
fn station_rotor_report_renders_in_headless_chromium() {
    if !have_chromium() {
        return;
    }
    let dir = temp_dir("station");
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/small_station.toml");
    let dom = report_dom(
        &dir,
        model,
        "SmallFan",
        &[
            ("rotor", "SmallFan: 5 nodes"),
            ("campbell", "Campbell diagram"),
            ("log_dec", "logarithmic decrement"),
            ("mode_shapes", "Mode shapes along the shaft at"),
            ("bode", "0-peak, log)"),
            ("polar", "Polar plot of x4"),
            ("orbit", "Orbit at station 4"),
            ("time", "Time response at"),
        ],
    );
    assert!(dom.contains("6000 to 9000 rpm (declared by the model)"));
    check_plot_boxes(&dir);
}

/// A script appended to a copy of the page: it writes each figure's SVG box (page pixels,
/// `id:x,y,w,h;...`) and the page height into attributes of `<html>`, which `--dump-dom`
/// returns.
const PROBE: &str = "<script>(function(){var o=[];document.querySelectorAll('figure[id]').forEach(function(f){var s=f.querySelector('svg');if(s){var r=s.getBoundingClientRect();o.push(f.id+':'+[r.left+scrollX,r.top+scrollY,r.width,r.height].map(Math.floor).join(','));}});var h=document.documentElement;h.setAttribute('data-boxes',o.join(';'));h.setAttribute('data-height',h.scrollHeight);})();</script>";

/// One figure's SVG box on the page, in pixels.
#[derive(Debug)]
struct PlotBox {
    id: String,
    x: usize,
    y: usize,
    w: usize,
    h: usize,
}

/// A screenshot: width, height, pixels, channels.
type Shot = (u32, u32, Vec<u8>, usize);

/// The figures' SVG boxes of `page` and a screenshot of the whole page (a window as tall as
/// the page, so that the boxes are in the picture).
fn render(dir: &Path, page: &Path, name: &str) -> (Vec<PlotBox>, Shot) {
    let html = std::fs::read_to_string(page).unwrap();
    let probe = page.with_file_name(format!("{name}-probe.html"));
    std::fs::write(&probe, html.replace("</body>", &format!("{PROBE}</body>"))).unwrap();
    let url = format!("file://{}", probe.display());
    let dom = chromium(
        &dir.join(format!("profile-{name}-dom")),
        &["--dump-dom"],
        &url,
    );
    let dom = String::from_utf8_lossy(&dom.stdout);
    let attr = |key: &str| -> String {
        let at = dom
            .find(&format!("{key}=\""))
            .unwrap_or_else(|| panic!("no {key}: {dom:.300}"));
        let rest = &dom[at + key.len() + 2..];
        rest[..rest.find('"').unwrap()].to_string()
    };
    let boxes: Vec<PlotBox> = attr("data-boxes")
        .split(';')
        .filter(|b| !b.is_empty())
        .map(|b| {
            let (id, nums) = b.split_once(':').unwrap();
            let n: Vec<usize> = nums
                .split(',')
                .map(|v| v.parse::<f64>().unwrap().max(0.0) as usize)
                .collect();
            PlotBox {
                id: id.to_string(),
                x: n[0],
                y: n[1],
                w: n[2],
                h: n[3],
            }
        })
        .collect();
    let height: usize = attr("data-height").parse().unwrap();
    let shot = dir.join(format!("{name}.png"));
    let size = format!("--window-size=1280,{}", height.max(2000));
    let arg = format!("--screenshot={}", shot.display());
    let r = chromium(
        &dir.join(format!("profile-{name}-shot")),
        &[&arg, &size],
        &url,
    );
    assert!(
        shot.exists(),
        "no screenshot: {}",
        String::from_utf8_lossy(&r.stderr)
    );
    let png = read_png(&shot);
    assert_eq!(
        png.1 as usize,
        height.max(2000),
        "the screenshot is not the whole page"
    );
    (boxes, png)
}

/// A test on one RGBA pixel.
type PixelClass = dyn Fn(&[u8]) -> bool;

/// How many pixels of each colour class lie inside each figure's box, and what is missing:
/// the sketch must show its red bearings and blue station disks; the Campbell, log-dec,
/// mode-shape, Bode and time plots their blue and red curves (forward and backward whirl, or
/// the first two series); the polar and orbit plots their blue curve.
fn plot_colours(
    boxes: &[PlotBox],
    shot: &Shot,
    figures: &[&str],
) -> (Vec<(String, [usize; 4])>, Vec<String>) {
    let (w, h, px, ch) = shot;
    let (w, h) = (*w as usize, *h as usize);
    // plotters' FORWARD (31, 90, 200) and BACKWARD (205, 40, 40), also the sketch's
    // bearings (#c0392b); the sketch's station disks (#2a6fb0); any saturated colour.
    let classes: [&PixelClass; 4] = [
        &|p| p[2] > 160 && p[0] < 90 && p[1] > 60 && p[1] < 130,
        &|p| p[0] > 170 && p[1] < 80 && p[2] < 80,
        &|p| p[2] > 150 && p[0] < 80 && p[1] > 90 && p[1] < 130,
        &|p| {
            let (hi, lo) = (p[..3].iter().max().unwrap(), p[..3].iter().min().unwrap());
            hi - lo > 80
        },
    ];
    let (mut counts, mut missing) = (Vec::new(), Vec::new());
    for id in figures {
        let Some(b) = boxes.iter().find(|b| b.id == *id) else {
            missing.push(format!("no box for `{id}`"));
            continue;
        };
        let mut n = [0usize; 4];
        for y in b.y..(b.y + b.h).min(h) {
            for x in b.x..(b.x + b.w).min(w) {
                let i = (y * w + x) * ch;
                for (k, f) in classes.iter().enumerate() {
                    n[k] += usize::from(f(&px[i..i + ch]));
                }
            }
        }
        let [fwd, bwd, disk, coloured] = n;
        let ok = match *id {
            "rotor" => bwd > 100 && disk > 100,
            "polar" | "orbit" => fwd > 300,
            _ => fwd > 300 && bwd > 300,
        } && coloured > 300;
        if !ok {
            missing.push(format!(
                "`{id}` (box {}x{} at {},{}) lacks its colours: blue {fwd}, red {bwd}, sketch blue {disk}, coloured {coloured} px",
                b.w, b.h, b.x, b.y
            ));
        }
        counts.push((id.to_string(), n));
    }
    (counts, missing)
}

/// The page with every inline SVG emptied: its opening tag (so its size) kept, its drawing
/// removed.
fn empty_svgs(html: &str) -> String {
    let mut out = String::new();
    let mut rest = html;
    while let Some(i) = rest.find("<svg") {
        let open_end = i + rest[i..].find('>').unwrap() + 1;
        let close = open_end + rest[open_end..].find("</svg>").unwrap();
        out.push_str(&rest[..open_end]);
        out.push_str("</svg>");
        rest = &rest[close + "</svg>".len()..];
    }
    out.push_str(rest);
    out
}

/// The number of figures with an inline SVG.
fn boxes_len(html: &str) -> usize {
    html.matches("<figure id=").count()
}

fn read_png(path: &Path) -> Shot {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf, info.color_type.samples())
}
