//! seed models
