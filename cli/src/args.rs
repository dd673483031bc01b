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

/// Which modes `modal` and `campbell` compute. Without options, models of 100 DOFs or more
/// get the lowest 12 modes and every mode up to 2.5 × the top speed (partial solver), smaller
/// ones every mode (dense solver).
#[derive(Debug, Args, Clone, Default)]
pub struct WindowArgs {
    /// Every mode, by the dense solver (slow for large models).
    #[arg(long, conflicts_with_all = ["modes", "max_frequency_hz"])]
    pub all_modes: bool,
    /// At least the lowest K modes (by undamped natural frequency), by the partial solver.
    #[arg(long, value_name = "K")]
    pub modes: Option<usize>,
    /// Every mode with undamped natural frequency below HZ, by the partial solver.
    #[arg(long, value_name = "HZ")]
    pub max_frequency_hz: Option<f64>,
}

/// Which model, with which parameters.
#[derive(Debug, Args, Clone)]
pub struct ModelArgs {
    /// A built-in model (`rotorgen models`), a model file, station file or ROSS rotor file
    /// `.toml`, or a matrix file `.json`.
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
    /// The rotating Timoshenko shaft element's M, G and K in closed form.
    Element {
        /// LaTeX instead of plain text.
        #[arg(long)]
        latex: bool,
    },
    /// The Rust source the macro generates for the model.
    Generated {
        /// The model.
        #[command(flatten)]
        model: ModelArgs,
    },
    /// The numeric matrices M, C_b, G, K and C = C_b + ΩG at one speed.
    Matrices(MatricesArgs),
    /// The modes at one speed: frequency, damping, log dec, whirl.
    Modal(ModalArgs),
    /// The Campbell diagram: tracked modes over a speed sweep.
    Campbell(CampbellArgs),
    /// Critical speeds: where a tracked mode meets the excitation line N × speed.
    Critical {
        /// The model.
        #[command(flatten)]
        model: ModelArgs,
        /// Speeds in rpm, START:STOP:COUNT (default: the model's range, 301 speeds).
        #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true)]
        speeds: Option<String>,
        /// Excitation order(s) N, comma separated (1 = synchronous unbalance).
        #[arg(
            long,
            value_name = "N[,N...]",
            default_value = "1",
            allow_hyphen_values = true
        )]
        order: String,
    },
    /// The onset speed of instability and the largest real part per speed.
    Stability {
        /// The model.
        #[command(flatten)]
        model: ModelArgs,
        /// Speeds in rpm, START:STOP:COUNT (default: the model's range, 301 speeds).
        #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true)]
        speeds: Option<String>,
    },
    /// The steady-state unbalance response over a sweep, its peaks, AF and separation margin.
    Unbalance(UnbalanceArgs),
    /// The time response at constant speed to the model's unbalance.
    Time(TimeArgs),
    /// The undamped critical speed map: every bearing an isotropic spring k, the synchronous
    /// critical speeds against k (API 684).
    Ucs {
        /// The model.
        #[command(flatten)]
        model: ModelArgs,
        /// Bearing stiffness LO:HI:COUNT (N/m), log-spaced.
        #[arg(
            long,
            value_name = "LO:HI:COUNT",
            default_value = "1e5:1e10:51",
            allow_hyphen_values = true
        )]
        stiffness: String,
        /// Also write the map as SVG (log–log axes, with the real bearings' kxx and kyy).
        #[arg(long, value_name = "FILE.svg", alias = "svg")]
        plot: Option<PathBuf>,
    },
    /// Level I stability (API 617 style): cross-coupled stiffness Q at the named stations,
    /// swept to the threshold Q0 where the least-damped forward mode reaches log dec 0.
    Level1(Level1Args),
    /// Static load under gravity: deflection, bearing reactions, and along a station rotor's
    /// shaft the shear force and bending moment.
    Static(StaticArgs),
    /// Exact sensitivities of every mode (eigenvalue, frequency, log dec) to every parameter
    /// at one speed, ranked by their effect on the log dec.
    Sensitivity(SensitivityArgs),
    /// Write a rotor saved by ROSS (`Rotor.save`, a TOML file with `ross_version`) as a
    /// station file, which any command then takes as MODEL.
    Import {
        /// The ROSS rotor file (`.toml`).
        file: PathBuf,
        /// The station file to write (replaced if it exists).
        #[arg(long, value_name = "FILE")]
        out: PathBuf,
    },
    /// The main job: every analysis at sensible defaults, a summary on stdout and a
    /// self-contained HTML report (plots inline), the SVGs and results.json in DIR.
    Report(ReportArgs),
    /// Print a shell completion script for `rotorgen` (e.g. `rotorgen completions bash >
    /// ~/.local/share/bash-completion/completions/rotorgen`).
    Completions {
        /// The shell.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
}

/// The arguments of `rotorgen matrices`.
#[derive(Debug, Args)]
pub struct MatricesArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArgs,
    /// Spin speed (rpm); default 0, or the lowest speed of the model's coefficient
    /// tables (their common range) for a model with speed-dependent bearings.
    #[arg(long, value_name = "RPM", allow_negative_numbers = true)]
    pub speed_rpm: Option<f64>,
    /// Also write the model as a matrix file (`.json`, M, C_b, G, K with station
    /// positions and unbalance), which any command then takes as MODEL.
    #[arg(long, value_name = "FILE")]
    pub export: Option<PathBuf>,
}

/// The arguments of `rotorgen modal`.
#[derive(Debug, Args)]
pub struct ModalArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArgs,
    /// Spin speed (rpm); default 0, or the lowest speed of the model's coefficient
    /// tables (their common range) for a model with speed-dependent bearings.
    #[arg(long, value_name = "RPM", allow_negative_numbers = true)]
    pub speed_rpm: Option<f64>,
    /// Which modes (large models: a frequency window by default).
    #[command(flatten)]
    pub window: WindowArgs,
}

/// The arguments of `rotorgen campbell`.
#[derive(Debug, Args)]
pub struct CampbellArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArgs,
    /// Speeds in rpm, START:STOP:COUNT (default: the model's range, 301 speeds).
    #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true)]
    pub speeds: Option<String>,
    /// Also write the diagram as SVG.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Which modes (large models: a frequency window by default).
    #[command(flatten)]
    pub window: WindowArgs,
    /// Top of the SVG's frequency axis (Hz); default: 1X at the top speed + 25 %.
    #[arg(long, value_name = "HZ", requires = "svg")]
    pub max_frequency: Option<f64>,
}

/// The arguments of `rotorgen unbalance`.
#[derive(Debug, Args)]
pub struct UnbalanceArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArgs,
    /// Speeds in rpm, START:STOP:COUNT (default: the model's range, 301 speeds).
    #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true)]
    pub speeds: Option<String>,
    /// Coordinates to report and plot, comma separated (default: all; the plot shows the
    /// station with the largest response).
    #[arg(long, value_name = "DOF[,DOF...]")]
    pub dofs: Option<String>,
    /// Operating speed range MIN:MAX (rpm) of the separation margin (default: the top
    /// quarter of the sweep).
    #[arg(long, value_name = "MIN:MAX", allow_hyphen_values = true)]
    pub operating_rpm: Option<String>,
    /// Also write a Bode plot as SVG.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// A logarithmic amplitude axis in the Bode plot (small peaks beside large ones).
    #[arg(long, requires = "svg")]
    pub log_amplitude: bool,
}

/// The arguments of `rotorgen time`.
#[derive(Debug, Args)]
pub struct TimeArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArgs,
    /// Spin speed (rpm).
    #[arg(long, value_name = "RPM", allow_negative_numbers = true)]
    pub speed_rpm: f64,
    /// Duration (s); default 20 revolutions (1 s at 0 rpm).
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Time step (s); default duration/2000. The integration is exact for any step.
    #[arg(long, value_name = "DT", allow_negative_numbers = true)]
    pub dt: Option<f64>,
    /// Start at rest or on the steady-state response.
    #[arg(long, value_enum, default_value_t = crate::commands::time::Initial::Rest)]
    pub initial: crate::commands::time::Initial,
    /// Initial displacements, e.g. `x2=1e-4,theta_x=0.001` (with `--initial rest`).
    #[arg(long, value_name = "DOF=VALUE[,...]", allow_hyphen_values = true)]
    pub q0: Option<String>,
    /// Also write the history as CSV (`t,dof1,dof2,...`).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

/// The arguments of `rotorgen level1`.
#[derive(Debug, Args)]
pub struct Level1Args {
    /// The model.
    #[command(flatten)]
    pub model: ModelArgs,
    /// The operating speed (rpm); default: a station or model file's `[level1].speed_rpm`,
    /// else the top of its `operating_range_rpm`.
    #[arg(long, value_name = "RPM", allow_negative_numbers = true)]
    pub speed_rpm: Option<f64>,
    /// The stations Q acts at, comma separated (shared by their disk masses on a station
    /// rotor, else equally); default: a station or model file's
    /// `[[cross_coupling]]` entries.
    #[arg(long, value_name = "STATION[,STATION...]")]
    pub at: Option<String>,
    /// The anticipated cross-coupling q_A (N/m): gives Q0/q_A and the log dec at q_A;
    /// default: a station or model file's `[level1].qa`.
    #[arg(long, value_name = "N_PER_M", allow_negative_numbers = true)]
    pub qa: Option<f64>,
    /// The largest Q searched (N/m): without a threshold below it, "no threshold below Q".
    #[arg(
        long,
        value_name = "N_PER_M",
        default_value_t = 1.0e10,
        allow_negative_numbers = true
    )]
    pub q_max: f64,
    /// Also write log dec against Q as SVG.
    #[arg(long, value_name = "FILE.svg", alias = "svg")]
    pub plot: Option<PathBuf>,
}

/// The arguments of `rotorgen static`.
#[derive(Debug, Args)]
pub struct StaticArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArgs,
    /// The speed of the bearing coefficients (rpm); default 0, or the lowest speed of the
    /// model's coefficient tables.
    #[arg(long, value_name = "RPM", allow_negative_numbers = true)]
    pub speed_rpm: Option<f64>,
    /// Gravity (m/s², along −y).
    #[arg(
        long,
        value_name = "G",
        default_value_t = 9.80665,
        allow_negative_numbers = true
    )]
    pub gravity: f64,
    /// Also write the deflection (and a station rotor's bending moment) as SVG.
    #[arg(long, value_name = "FILE.svg", alias = "svg")]
    pub plot: Option<PathBuf>,
}

/// The arguments of `rotorgen sensitivity`.
#[derive(Debug, Args)]
pub struct SensitivityArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArgs,
    /// Spin speed (rpm).
    #[arg(long, value_name = "RPM", allow_negative_numbers = true)]
    pub speed_rpm: f64,
    /// Only mode K, numbered as the `modal` table numbers them (1 = lowest; JSON
    /// `index` + 1).
    #[arg(long, value_name = "K")]
    pub mode: Option<usize>,
    /// Only these parameters (keys as `rotorgen params` prints them).
    #[arg(long, value_name = "KEY[,KEY...]")]
    pub parameter: Option<String>,
}

/// The arguments of `rotorgen report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// The model.
    #[command(flatten)]
    pub model: ModelArgs,
    /// The output directory (created if needed).
    #[arg(long, value_name = "DIR", default_value = "report")]
    pub out: PathBuf,
    /// Speeds in rpm, START:STOP:COUNT (default: the model's `speed_range_rpm`,
    /// else from the first modes; 301 speeds).
    #[arg(long, value_name = "START:STOP:COUNT", allow_hyphen_values = true)]
    pub speeds: Option<String>,
    /// Operating speed range MIN:MAX (rpm) of the separation margins (default: the top
    /// quarter of the sweep).
    #[arg(long, value_name = "MIN:MAX", allow_hyphen_values = true)]
    pub operating_rpm: Option<String>,
    /// Every mode in the Campbell diagram, the critical speeds and the stability onset, by
    /// the dense solver (default from 40 DOFs: the lowest 12 modes and every mode up to
    /// 3.5 × the top speed, by the partial solver; much faster).
    #[arg(long)]
    pub all_modes: bool,
}
