#[path = "../tests/common/mod.rs"]
mod common;
fn main() {
    let model = common::EightDof::default();
    let t = std::time::Instant::now();
    for _ in 0..50000 {
        std::hint::black_box(rotorgen::analysis::modal_analysis(&model, 1000.0).unwrap());
    }
    println!("{:?}", t.elapsed() / 50000);
}
