//! End to end: `rotorgen report eight-dof` renders a page that headless Chromium loads from
//! disk with its inline SVG plots (the rotor sketch, Campbell diagram, log dec, mode shapes,
//! Bode, polar, orbit and time response all in the DOM), and whose screenshot is not blank
//! and shows the sketch and the plots' whirl colours.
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

fn temp_dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorgen-browser-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn report_renders_in_headless_chromium() {
    if !Path::new(CHROMIUM).exists() {
        assert!(
            std::env::var("CI").map_or(true, |v| v != "true"),
            "chromium is missing in CI: .ci/run installs it"
        );
        eprintln!("skipping the browser check: {CHROMIUM} not found (apt-get install chromium)");
        return;
    }
    let dir = temp_dir();
    let out = dir.join("report");
    let run = Command::new(env!("CARGO_BIN_EXE_rotorgen"))
        .args(["report", "eight-dof", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let index = out.join("index.html");
    let url = format!("file://{}", index.display());

    let dom = chromium(&dir.join("profile-dom"), &["--dump-dom"], &url);
    let dom = String::from_utf8_lossy(&dom.stdout);
    assert!(
        dom.contains("<h1>EightDof</h1>"),
        "page did not load: {dom:.300}"
    );
    assert!(
        dom.contains("id=\"rotor-sketch\""),
        "no inline SVG in the DOM"
    );
    for (id, text) in [
        ("campbell", "Campbell diagram"),
        ("log_dec", "logarithmic decrement"),
        ("mode_shapes", "Mode shapes at"),
        ("bode", "Rotor speed (rpm)"),
        ("polar", "Polar plot of x2"),
        ("orbit", "Orbit at station 2"),
        ("time", "Time response at"),
    ] {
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
    assert!(dom.contains("1X critical speeds: 3719 rpm (planar)"));
    assert!(dom.contains("stable over 0 to 30000 rpm"));
    assert!(dom.contains("Equations of motion") && dom.contains("3*ei/l^3"));
    assert!(!dom.contains("http://") || dom.contains("http://www.w3.org/2000/svg"));

    let shot = dir.join("shot.png");
    let arg = format!("--screenshot={}", shot.display());
    let r = chromium(&dir.join("profile-shot"), &[&arg], &url);
    assert!(
        shot.exists(),
        "no screenshot: {}",
        String::from_utf8_lossy(&r.stderr)
    );
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&shot).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (1280, 2000));
    let channels = info.color_type.samples();
    let pixels = &buf[..info.buffer_size()];
    let total = pixels.len() / channels;
    let dark = pixels
        .chunks(channels)
        .filter(|p| p.iter().take(3).any(|&c| c < 200))
        .count();
    // The blue station disks of the sketch (#2a6fb0).
    let blue = pixels
        .chunks(channels)
        .filter(|p| p[2] > 150 && p[0] < 80 && p[1] > 90 && p[1] < 130)
        .count();
    // The red bearings (#c0392b) of the sketch.
    let red = pixels
        .chunks(channels)
        .filter(|p| p[0] > 170 && p[1] < 80 && p[2] < 70)
        .count();
    assert!(red > 100, "the bearings are not visible ({red} red pixels)");
    assert!(
        dark * 100 > total,
        "screenshot nearly blank: {dark} of {total} pixels not white"
    );
    assert!(
        blue > 100,
        "the SVG sketch is not visible ({blue} blue pixels)"
    );

    // The plots further down: a wrapper page frames the report scrolled to its Campbell
    // section (a bare `#fragment` URL is not scrolled before headless Chromium's screenshot);
    // the forward (blue) and backward (red) whirl curves must be on screen.
    let wrapper = out.join("view-campbell.html");
    std::fs::write(
        &wrapper,
        "<html><body style=\"margin:0;overflow:hidden\"><iframe src=\"index.html#campbell-diagram\" style=\"position:absolute;left:0;top:0;width:1280px;height:2000px;border:0\"></iframe></body></html>",
    )
    .unwrap();
    let shot2 = dir.join("shot-plots.png");
    let arg = format!("--screenshot={}", shot2.display());
    let url2 = format!("file://{}", wrapper.display());
    let r = chromium(&dir.join("profile-shot2"), &[&arg], &url2);
    assert!(
        shot2.exists(),
        "no screenshot: {}",
        String::from_utf8_lossy(&r.stderr)
    );
    let (w, h, px, ch) = read_png(&shot2);
    assert_eq!((w, h), (1280, 2000));
    let count = |f: &dyn Fn(&[u8]) -> bool| px.chunks(ch).filter(|p| f(p)).count();
    // plotters' FORWARD (31, 90, 200) and BACKWARD (205, 40, 40).
    let fwd = count(&|p| p[2] > 160 && p[0] < 90 && p[1] > 60 && p[1] < 130);
    let bwd = count(&|p| p[0] > 170 && p[1] < 80 && p[2] < 80);
    assert!(fwd > 300, "no forward-whirl curves in the plots ({fwd} px)");
    assert!(
        bwd > 300,
        "no backward-whirl curves in the plots ({bwd} px)"
    );
    if std::env::var_os("ROTORGEN_KEEP_SCREENSHOTS").is_some() {
        eprintln!("screenshots kept in {}", dir.display());
    } else {
        let _ = std::fs::remove_dir_all(&dir);
    }
}

fn read_png(path: &Path) -> (u32, u32, Vec<u8>, usize) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf, info.color_type.samples())
}
