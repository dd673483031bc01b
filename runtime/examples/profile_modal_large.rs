//! One modal analysis of the 336-DOF beam model of the benches (for profiling).
#[path = "../tests/common/mod.rs"]
mod common;
fn main() {
    let model = common::beam_model(84);
    let t = std::time::Instant::now();
    match rotorgen::analysis::modal_analysis(&model, 1000.0) {
        Ok(m) => println!(
            "{} modes, {} real roots, in {:?}",
            m.modes.len(),
            m.real_eigenvalues.len(),
            t.elapsed()
        ),
        Err(e) => println!("error: {e}"),
    }
}
