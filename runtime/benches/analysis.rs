//! Benchmarks of the analyses on the 8-DOF model and on beam models up to 336 DOFs.
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

#[path = "../tests/common/mod.rs"]
mod common;

use rotorgen::analysis::*;

fn modal(c: &mut Criterion) {
    let model = common::EightDof::default();
    let spin = rpm_to_rad_s(10_000.0);
    c.bench_function("modal_8dof", |b| b.iter(|| modal_analysis(black_box(&model), black_box(spin))));
}

criterion_group!(benches, modal);
criterion_main!(benches);
