//! `rotorgen report MODEL --out DIR`: the main job. Runs every analysis at sensible defaults
//! (modes at a few speeds, the Campbell diagram with 1X critical speeds, the stability onset,
//! the unbalance sweep with its peaks, a short time response), prints a short summary, and
//! writes `DIR/index.html` (one self-contained page: equations, tables, every plot inline as
//! SVG; no scripts, no links), each plot as `DIR/*.svg`, and `DIR/results.json`.
//!
//! Data first, then views: [`build::build`] runs the analyses once and returns the typed
//! [`Report`] (every result, the summary lines, the plots), which is `results.json`; the
//! terminal summary ([`summary::text`]) and the page ([`html::page`]) are functions of the
//! report alone.
//!
//! The page is rendered with [maud](https://maud.lambda.xyz): its `html!` templates are Rust
//! code checked at compile time, and every spliced value is HTML-escaped unless wrapped in
//! `PreEscaped` (used only for the style sheet and the SVG the report drew itself). Maud was
//! chosen over askama because the page is a composition of small sections, each a function
//! of typed report data: with maud each is a plain Rust function returning `Markup`, with
//! the report's own types and helpers in scope, no template files or a template language
//! beside the code, and fewer dependencies (maud and its macro crate).
//!
//! Tables print one number format per column ([`table`]): all fixed-point with the same
//! decimals, or all scientific.

pub mod build;
pub mod data;
pub mod html;
pub mod json;
mod level1;
mod plots;
pub mod progress;
pub mod sensitivity;
mod sketch;
mod static_load;
pub mod summary;
pub mod table;
pub mod tables;
mod ucs;

use std::path::Path;

pub use build::{Options, SPEEDS, build};
pub use data::{Figure, Page, Report};
pub use sketch::rotor_svg;

use crate::error::{CliError, Result};
use crate::model::Loaded;

/// Runs the command: builds the report, writes the SVG plots, `results.json` and
/// `index.html` to `out`, and returns `results.json` (`json`) or the terminal summary.
pub fn run(model: &Loaded, out: &Path, opts: &Options<'_>, json: bool) -> Result<String> {
    std::fs::create_dir_all(out).map_err(|e| CliError::io(out.display(), e))?;
    let progress = progress::Progress::new(opts.progress, 8);
    let report = build(model, opts, &progress)?;
    progress.stage("writing");
    let write = |name: &str, text: &str| {
        let p = out.join(name);
        std::fs::write(&p, text).map_err(|e| CliError::io(p.display(), e))
    };
    // `results.json` (megabytes of numbers) beside the page and the plots.
    let (results, page) = rayon::join(
        || -> Result<String> {
            let results = json::results_json(&report);
            write("results.json", &results)?;
            Ok(results)
        },
        || -> Result<()> {
            for f in &report.page.figures {
                write(&f.file, &f.svg)?;
            }
            write("index.html", &html::page(&report))
        },
    );
    page?;
    let results = results?;
    progress.done();
    Ok(if json {
        results
    } else {
        summary::text(&report, out)
    })
}

/// Runs `rotorgen report` on its parsed arguments: prepares the output directory, loads the
/// model, and writes the report.
pub fn run_args(a: &crate::args::ReportArgs, json: bool) -> Result<String> {
    crate::commands::prepare_out_dir(&a.out)?;
    let m = crate::load(&a.model)?;
    let opts = Options {
        speeds: a.speeds.as_deref(),
        operating_rpm: a.operating_rpm.as_deref(),
        progress: !json && std::io::IsTerminal::is_terminal(&std::io::stdout()),
        all_modes: a.all_modes,
    };
    run(&m, &a.out, &opts, json)
}

#[cfg(test)]
mod tests;
