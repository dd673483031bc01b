//! Repeats one modal analysis of the benches' 8-DOF model (for profiling with callgrind:
//! `valgrind --tool=callgrind target/release/examples/profile_modal 2000`).
#[path = "../tests/common/mod.rs"]
mod common;

fn main() {
    let model = common::EightDof::default();
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let mut count = 0;
    for i in 0..n {
        let spin = 1047.0 + i as f64 * 1e-3;
        count += rotorgen::analysis::modal_analysis(&model, spin).map_or(0, |m| m.modes.len());
    }
    println!("{count} modes");
}
