//! Engine benchmarks: the 8-DOF derivation and the N-station chain.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use rotorgen_lagrange::chain::{GyroForm, chain_spec};
use rotorgen_lagrange::{derive_model, seed};
use std::hint::black_box;

fn eight_dof(c: &mut Criterion) {
    let spec = seed::eight_dof_spec();
    let mut g = c.benchmark_group("eight_dof");
    g.bench_function("derive (parse excluded)", |b| {
        b.iter(|| derive_model(black_box(&spec)))
    });
    g.bench_function("parse + derive", |b| {
        b.iter(|| derive_model(&seed::eight_dof_spec()))
    });
    g.finish();
}

fn chain(c: &mut Criterion) {
    let mut g = c.benchmark_group("chain");
    g.sample_size(10);
    for n in [10usize, 40, 100, 250] {
        let spec = chain_spec(n, GyroForm::Force);
        g.bench_with_input(BenchmarkId::new("derive (i)", n), &spec, |b, spec| {
            b.iter(|| derive_model(black_box(spec)))
        });
    }
    g.finish();
}

criterion_group!(benches, eight_dof, chain);
criterion_main!(benches);
