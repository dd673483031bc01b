//! The undamped critical speed map of the 8-DOF rotor: 51 stiffnesses (issue 11: < 2 ms).
//!
//! `cargo bench -p rotorgen --bench ucs -- --warm-up-time 1 --measurement-time 3`
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

#[path = "../tests/common/mod.rs"]
mod common;

use rotorgen::analysis::ucs::{StiffnessRange, ucs_map};

fn ucs_8dof(c: &mut Criterion) {
    let model = common::EightDof::default();
    let range = StiffnessRange::new(1.0e5, 1.0e10, 51).expect("a valid range");
    c.bench_function("ucs_8dof_51_stiffnesses", |b| {
        b.iter(|| ucs_map(black_box(&model), black_box(&range)))
    });
}

criterion_group!(benches, ucs_8dof);
criterion_main!(benches);
