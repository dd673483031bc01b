//! Repeats one modal analysis of the 8-DOF example (for profiling with callgrind).
fn main() {
    let model = rotorgen::analysis::eight_dof_example();
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let mut count = 0;
    for i in 0..n {
        let spin = 100.0 + i as f64;
        count += rotorgen::analysis::modal_analysis(&model, spin).map_or(0, |m| m.modes.len());
    }
    println!("{count} modes");
}
