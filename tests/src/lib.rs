//! seed models

pub mod reference;
