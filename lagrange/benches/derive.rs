//! Engine benchmarks: the 8-DOF derivation in each declaration form, and the N-station chain.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use rotorgen_lagrange::chain::{GyroForm, chain_spec};
use rotorgen_lagrange::{ModelSpec, derive_model, seed};
use std::hint::black_box;

fn eight_dof(c: &mut Criterion) {
    let mut g = c.benchmark_group("eight_dof");
    type Build = fn() -> ModelSpec;
    let forms: [(&str, Build); 5] = [
        ("(i) gyroscopic force", seed::eight_dof_spec),
        ("(ii) Euler angles, full trig", || {
            seed::try_eight_dof_euler_spec().unwrap_or_default()
        }),
        ("(ii) small angle", || {
            seed::try_eight_dof_small_angle_spec().unwrap_or_default()
        }),
        ("F = ma", || {
            seed::try_eight_dof_newton_spec().unwrap_or_default()
        }),
        ("(i) V by integration", || {
            seed::try_eight_dof_integral_spec().unwrap_or_default()
        }),
    ];
    for (name, build) in forms {
        let spec = build();
        assert!(derive_model(&spec).is_ok(), "{name}");
        g.bench_function(format!("{name}: derive"), |b| {
            b.iter(|| derive_model(black_box(&spec)))
        });
        g.bench_function(format!("{name}: parse + derive"), |b| {
            b.iter(|| derive_model(&build()))
        });
    }
    g.finish();
}

fn chain(c: &mut Criterion) {
    let mut g = c.benchmark_group("chain");
    g.sample_size(10);
    for n in [10usize, 40, 100, 250] {
        let spec = chain_spec(n, GyroForm::Force);
        g.bench_with_input(BenchmarkId::new("(i) derive", n), &spec, |b, spec| {
            b.iter(|| derive_model(black_box(spec)))
        });
    }
    for n in [10usize, 40] {
        let spec = chain_spec(n, GyroForm::EulerAngles);
        g.bench_with_input(BenchmarkId::new("(ii) derive", n), &spec, |b, spec| {
            b.iter(|| derive_model(black_box(spec)))
        });
    }
    g.finish();
}

criterion_group!(benches, eight_dof, chain);
criterion_main!(benches);
