//! The N-station chain rotor of the benchmarks, generated at build time by `build.rs` with the
//! engine's code generator (what `#[derive(Model)]` emits, for a model too regular to write
//! out by hand). See `rotorgen_lagrange::chain` for its definition.

include!(concat!(env!("OUT_DIR"), "/chain.rs"));
