//! Seed models and cross-check references of rotorgen.

pub mod chain;
pub mod models;
pub mod reference;
