//! The typed report: every analysis result, the summary lines, the plots and the text the
//! views print. [`build`](super::build::build) makes it from a model; it is serialised as
//! `results.json` (the field names are a contract: add fields, never rename); the terminal
//! summary ([`summary`](super::summary)) and the HTML page ([`html`](super::html)) are views
//! of it and read nothing else.

use serde::{Deserialize, Serialize};

use crate::commands::campbell::{CampbellJson, CriticalJson, StabilityJson};
use crate::commands::matrices::MatricesJson;
use crate::commands::modal::ModalJson;
use crate::commands::time::TimeJson;
use crate::commands::unbalance::{OperatingSource, UnbalanceJson};
use crate::model::ParamEntry;
use crate::sweep::SpeedSpec;

/// Everything `rotorgen report` computed, as written to `results.json`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Report {
    /// The model's label (as given on the command line).
    pub model: String,
    /// The model's type name.
    pub type_name: String,
    /// The model's description.
    pub description: String,
    /// Coordinate names.
    pub dofs: Vec<String>,
    /// The parameters (empty for a matrix or station file).
    pub parameters: Vec<ParamEntry>,
    /// The symbolic equations as `equations --json`; null without symbolic equations.
    pub equations: Option<serde_json::Value>,
    /// The matrices as `matrices --json`, at the speed of the page's matrices.
    pub matrices: MatricesJson,
    /// The sweep.
    pub speeds: SpeedSpec,
    /// The operating range of the separation margins (rpm).
    pub operating_range_rpm: (f64, f64),
    /// The operating range is the default (the top quarter of the sweep): neither
    /// `--operating-rpm` nor declared by the model.
    pub operating_range_is_default: bool,
    /// Where the operating range came from: `flag`, `model` or `default`.
    #[serde(default)]
    pub operating_range_source: OperatingSource,
    /// The model's declared operating range (rpm), or null.
    #[serde(default)]
    pub declared_operating_range_rpm: Option<(f64, f64)>,
    /// `modal --json` at the first, middle and last speed.
    pub modal: Vec<ModalJson>,
    /// The Campbell diagram (`campbell --json`).
    pub campbell: CampbellJson,
    /// The 1X critical speeds.
    pub critical_speeds: Vec<CriticalJson>,
    /// The stability onset.
    pub stability: StabilityJson,
    /// The unbalance response, or null when the model declares no unbalance.
    pub unbalance: Option<UnbalanceJson>,
    /// The time response.
    pub time: TimeJson,
    /// The undamped critical speed map (`ucs --json`), or null (no bearings, or too large).
    #[serde(default)]
    pub ucs: Option<crate::commands::ucs::UcsJson>,
    /// The static load under gravity (`static --json`), or null when K is singular.
    #[serde(default)]
    pub static_load: Option<crate::commands::static_load::StaticJson>,
    /// Level I stability (`level1 --json`) for a station or model file that declares
    /// `[[cross_coupling]]`, else null.
    #[serde(default)]
    pub level1: Option<crate::commands::level1::Level1Json>,
    /// "What moves the least-damped mode" at the top of the operating range (null for a model
    /// without parameters).
    #[serde(default)]
    pub sensitivity: Option<super::sensitivity::LeastDampedJson>,
    /// The summary lines (terminal and page).
    pub summary: Vec<String>,
    /// The SVG file names.
    pub plots: Vec<String>,
    /// The version of rotorgen that wrote the report.
    pub version: String,
    /// The UTC date the report was written (`YYYY-MM-DD`).
    pub date: String,
    /// How long the analyses and plots took (ms).
    pub elapsed_ms: f64,
    /// What the views print besides the results.
    pub page: Page,
}

/// The text of the views that is not an analysis result.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Page {
    /// The coordinates for the page's header (a station rotor's: the pattern).
    pub dofs_text: String,
    /// The equations of motion as printed, or null without symbolic equations.
    pub equations_text: Option<String>,
    /// Why there are no symbolic equations (null when there are).
    pub no_equations_note: Option<String>,
    /// The unbalance forcing is not part of the printed R(t) (it is under the unbalance
    /// response).
    pub unbalance_outside_equations: bool,
    /// The model's parameter file (`rotorgen params`), or null without parameters.
    pub parameter_file: Option<String>,
    /// The coordinates of the Bode and polar plots (and of the terminal's peak table).
    pub plot_dofs: Vec<String>,
    /// The plots, in the order of `plots`.
    pub figures: Vec<Figure>,
    /// Notes: what could not be drawn or computed.
    pub notes: Vec<String>,
}

/// One plot.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Figure {
    /// File name (the figure's element id without `.svg`).
    pub file: String,
    /// Caption.
    pub caption: String,
    /// The SVG document (written to `file`, inline on the page; not in `results.json`).
    #[serde(skip)]
    pub svg: String,
}

impl Report {
    /// The figure written to `file`, if the report has it.
    pub fn figure(&self, file: &str) -> Option<&Figure> {
        self.page.figures.iter().find(|f| f.file == file)
    }
}
