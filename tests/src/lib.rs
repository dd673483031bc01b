//! Cross-checks and independent references of rotorgen. The seed models themselves live in
//! `rotorgen-models`; they are re-exported here as [`models`] and [`chain`] for the tests.

pub mod convert;
pub mod reference;

pub use rotorgen_models as models;
pub use rotorgen_models::chain;
