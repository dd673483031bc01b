//! Benchmarks of the analyses on the 8-DOF model and on beam models up to 336 DOFs.
//!
//! `cargo bench -p rotorgen --bench analysis -- --warm-up-time 1 --measurement-time 3`
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;

#[path = "../tests/common/mod.rs"]
mod common;

use rotorgen::analysis::*;

fn eight_dof(c: &mut Criterion) {
    let model = common::EightDof::default();
    let spin = rpm_to_rad_s(10_000.0);
    c.bench_function("modal_8dof", |b| {
        b.iter(|| modal_analysis(black_box(&model), black_box(spin)))
    });
    let speeds = SpeedRange::rpm(0.0, 30_000.0, 1000).speeds().unwrap();
    c.bench_function("campbell_8dof_1000_speeds_tracked", |b| {
        b.iter(|| campbell(black_box(&model), black_box(&speeds)))
    });
    let sweep = SpeedRange::rpm(0.0, 30_000.0, 301).speeds().unwrap();
    let forcing = Forcing::model_doc(1.0e-4, 5.0e-5, 0.05, 90.0);
    c.bench_function("unbalance_8dof_301_speeds", |b| {
        b.iter(|| unbalance_response(black_box(&model), &forcing, black_box(&sweep)))
    });
}

fn scaling(c: &mut Criterion) {
    let mut group = c.benchmark_group("modal_vs_dofs");
    group.sample_size(10);
    for nodes in [2usize, 10, 40, 84] {
        let model = common::beam_model(nodes);
        group.bench_with_input(BenchmarkId::from_parameter(4 * nodes), &model, |b, m| {
            b.iter(|| modal_analysis(black_box(m), black_box(1000.0)))
        });
    }
    group.finish();
}

/// The unbalance sweep of the 336-DOF beam (84 nodes), 301 speeds through its first
/// criticals: banded LU (the default) against the dense LU per speed (the previous path,
/// `LinearSolver::Dense`), measured in the same run.
fn unbalance_336(c: &mut Criterion) {
    let model = common::beam_model(84);
    let forcing = Forcing::new(vec![
        RotatingLoad::unbalance("x42", "y42", 1.0e-4, 0.0),
        RotatingLoad::unbalance("x1", "y1", 3.0e-5, 120.0),
    ]);
    let sweep = SpeedRange::rpm(0.0, 30_000.0, 301).speeds().unwrap();
    let mut group = c.benchmark_group("unbalance_336dof_301_speeds");
    group.sample_size(10);
    for (name, choice) in [
        ("banded", LinearSolver::Auto),
        ("dense (baseline)", LinearSolver::Dense),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| unbalance_response_with(black_box(&model), &forcing, &sweep, choice))
        });
    }
    group.finish();
}

criterion_group!(benches, eight_dof, scaling, unbalance_336);
criterion_main!(benches);
