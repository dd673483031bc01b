//! The `chain` built-in: `rotorgen_models::chain::derived`, with the command line's errors.

use rotorgen::file_model::DerivedModel;
use rotorgen_models::chain::{ChainError, derived};

use crate::error::{CliError, Result};

/// Derives the chain of `n` stations.
pub fn load(n: usize) -> Result<DerivedModel> {
    derived(n).map_err(|e| match e {
        ChainError::Stations(_) => CliError::Argument(e.to_string()),
        ChainError::Derive { n, message } => CliError::Builtin(format!("chain:{n}"), message),
    })
}
