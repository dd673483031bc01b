//! End to end: `rotorgen report eight-dof` renders a page that headless Chromium loads from
//! disk with its inline SVG, and whose screenshot is not blank.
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
    assert!(
        dark * 100 > total,
        "screenshot nearly blank: {dark} of {total} pixels not white"
    );
    assert!(
        blue > 100,
        "the SVG sketch is not visible ({blue} blue pixels)"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
