#[path = "../tests/common/mod.rs"]
mod common;
fn main() {
    let model = common::EightDof::default();
    let mut count = 0;
    for i in 0..2000 {
        let spin = 1047.0 + i as f64 * 1e-3;
        count += rotorgen::analysis::modal_analysis(&model, spin).map_or(0, |m| m.modes.len());
    }
    println!("{count}");
}
