//! The `rotorgen` command line: built-in models, model files derived at run time, parameter
//! files, the symbolic and numeric matrices, and (with the analyses) the report.
//!
//! The binary is a thin wrapper around [`run`], which returns the text for stdout, so tests
//! and benchmarks drive it in-process.

pub mod args;
pub mod backend;
pub mod builtin;
pub mod commands;
pub mod error;
pub mod model;
pub mod output;
pub mod svg;
pub mod sweep;

use std::ffi::OsString;

use clap::Parser;

use args::{Cli, Command};
pub use error::{CliError, Result};

/// The completion script of `shell` for the `rotorgen` command line.
pub fn completions(shell: clap_complete::Shell) -> String {
    use clap::CommandFactory;
    let mut out = Vec::new();
    clap_complete::generate(shell, &mut Cli::command(), "rotorgen", &mut out);
    String::from_utf8_lossy(&out).into_owned()
}

/// Parses `args` (program name first) and runs the command; returns what goes to stdout.
/// Usage errors are returned as clap errors.
pub fn run_cli(cli: Cli) -> Result<String> {
    let json = cli.json;
    match cli.command {
        Command::Models => commands::models::run(json),
        Command::Completions { shell } => Ok(completions(shell)),
        Command::Params { model } => commands::params::run(&load(&model)?, json),
        Command::Equations { model, format } => {
            commands::equations::run(&load(&model)?, format, json)
        }
        Command::Element { latex } => commands::element::run(latex, json),
        Command::Generated { model } => commands::generated::run(&load(&model)?, json),
        Command::Matrices(a) => commands::matrices::run_args(&a, json),
        Command::Modal(a) => commands::modal::run_args(&a, json),
        Command::Campbell(a) => commands::campbell::run_args(&a, json),
        Command::Critical {
            model,
            speeds,
            order,
        } => commands::campbell::run_critical(&load(&model)?, speeds.as_deref(), &order, json),
        Command::Stability { model, speeds } => {
            commands::campbell::run_stability(&load(&model)?, speeds.as_deref(), json)
        }
        Command::Unbalance(a) => commands::unbalance::run_args(&a, json),
        Command::Time(a) => commands::time::run_args(&a, json),
        Command::Ucs {
            model,
            stiffness,
            plot,
        } => commands::ucs::run(&load(&model)?, Some(&stiffness), plot.as_deref(), json),
        Command::Level1(a) => commands::level1::run_args(&a, json),
        Command::Static(a) => commands::static_load::run_args(&a, json),
        Command::Sensitivity(a) => commands::sensitivity::run_args(&a, json),
        Command::Import { file, out } => commands::import::run(&file, &out, json),
        Command::Report(a) => commands::report::run_args(&a, json),
    }
}

/// Loads the model of `a` (name or file, `--stations`, `--params`).
pub(crate) fn load(a: &args::ModelArgs) -> Result<model::Loaded> {
    model::resolve(&a.model, a.stations, a.params.as_deref())
}

/// Parses and runs; `Err(clap::Error)` for usage errors (help and version included).
pub fn run<I, T>(args: I) -> std::result::Result<Result<String>, clap::Error>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = Cli::try_parse_from(args)?;
    Ok(run_cli(cli))
}
