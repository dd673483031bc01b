//! Seed models and cross-check references of rotorgen.

pub mod models;
pub mod reference;
