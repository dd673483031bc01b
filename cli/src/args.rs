//! The command-line grammar (clap derive).

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// rotorgen: rotor equations of motion derived symbolically, and their analyses.
#[derive(Debug, Parser)]
#[command(name = "rotorgen", version, about, long_about = None)]
pub struct Cli {
    /// Machine-readable JSON on stdout instead of tables.
    #[arg(long, global = true)]
    pub json: bool,
    /// The command.
    #[command(subcommand)]
    pub command: Command,
}

/// Which model, with which parameters.
#[derive(Debug, Args, Clone)]
pub struct ModelArgs {
    /// A built-in model (`rotorgen models`), a model file `.toml` or a matrix file `.json`.
    pub model: String,
    /// A parameter file (TOML) overriding any subset of the parameters.
    #[arg(long, value_name = "FILE")]
    pub params: Option<PathBuf>,
    /// Number of stations of the `chain` model (also `chain:N`).
    #[arg(long, value_name = "N")]
    pub stations: Option<usize>,
}

/// Output format of `equations`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Plain text.
    Text,
    /// LaTeX.
    Latex,
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// List the built-in models with their coordinates and parameters.
    Models,
    /// Print the model's full default parameter file (TOML, commented with units).
    Params {
        /// The model.
        #[command(flatten)]
        model: ModelArgs,
    },
    /// The symbolic M, C_b, G, K (and forcing) of a model.
    Equations {
        /// The model.
        #[command(flatten)]
        model: ModelArgs,
        /// Text or LaTeX.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
    /// The Rust source the macro generates for the model.
    Generated {
        /// The model.
        #[command(flatten)]
        model: ModelArgs,
    },
    /// The numeric matrices M, C_b, G, K and C = C_b + ΩG at one speed.
    Matrices {
        /// The model.
        #[command(flatten)]
        model: ModelArgs,
        /// Spin speed (rpm).
        #[arg(
            long,
            value_name = "RPM",
            default_value_t = 0.0,
            allow_negative_numbers = true
        )]
        speed_rpm: f64,
    },
    /// The main job: a summary on stdout and a self-contained HTML report in DIR.
    Report {
        /// The model.
        #[command(flatten)]
        model: ModelArgs,
        /// The output directory (created if needed).
        #[arg(long, value_name = "DIR", default_value = "report")]
        out: PathBuf,
    },
}
