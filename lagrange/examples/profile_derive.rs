//! Repeats the 8-DOF derivation (for profiling with callgrind or perf).
fn main() {
    let spec = rotorgen_lagrange::seed::eight_dof_spec();
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let mut ok = 0;
    for _ in 0..n {
        ok += usize::from(rotorgen_lagrange::derive_model(&spec).is_ok());
    }
    println!("{ok} derivations");
}
