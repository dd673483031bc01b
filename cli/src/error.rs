//! The command line's errors: each displays as one line per problem, naming the file, line,
//! key or argument at fault.

use rotorgen::ModelError;
use rotorgen::file_model::FileErrors;

/// Everything a command can fail with.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// A MODEL argument that is neither a built-in, a `.toml` nor a `.json` file.
    #[error(
        "unknown model `{name}`{hint}; known models: {known} (or a model file `.toml`, or a matrix file `.json`)"
    )]
    UnknownModel {
        /// What was given.
        name: String,
        /// "; did you mean `eight-dof`?" for a near miss, else empty.
        hint: String,
        /// The built-in names.
        known: String,
    },
    /// A model or parameter file with problems.
    #[error(transparent)]
    File(#[from] FileErrors),
    /// A file that cannot be read or written.
    #[error("{path}: {message}")]
    Io {
        /// The path.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// A model whose parameters or matrices are invalid.
    #[error("{model}: {source}")]
    Model {
        /// The model's label.
        model: String,
        /// The problem.
        source: ModelError,
    },
    /// A bad command-line value.
    #[error("{0}")]
    Argument(String),
    /// A built-in model that failed to derive (a bug).
    #[error("built-in model `{0}` failed: {1}")]
    Builtin(String, String),
    /// An analysis failed (bad input or a numerical failure).
    #[error("{model}: {source}")]
    Analysis {
        /// The model's label.
        model: String,
        /// The problem.
        source: rotorgen::analysis::AnalysisError,
    },
    /// A matrix file with a problem (one line, located).
    #[error("{0}")]
    MatrixFile(String),
    /// What the command asks for does not apply to this model.
    #[error("{0}")]
    Unsupported(String),
}

impl CliError {
    /// An I/O error on `path`.
    pub fn io(path: impl std::fmt::Display, e: std::io::Error) -> Self {
        CliError::Io {
            path: path.to_string(),
            message: e.to_string(),
        }
    }
}

/// The result of a command.
pub type Result<T, E = CliError> = std::result::Result<T, E>;
