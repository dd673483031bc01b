//! Benchmarks of the analyses on the 8-DOF model, on beam models up to 336 DOFs and on a
//! 1000-DOF chain rotor: the dense solver (every mode) beside the partial one (a window).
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
            b.iter(|| {
                modal_analysis_with(black_box(m), black_box(1000.0), &ModalOptions::all_modes())
            })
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

/// The lowest 12 modes of the 336-DOF beam at one speed: partial against dense.
fn partial_modal(c: &mut Criterion) {
    let model = common::beam_model(84);
    let mut group = c.benchmark_group("lowest_12_modes_336");
    group.sample_size(10);
    let partial = ModalOptions {
        method: EigenMethod::Krylov,
        window: ModeWindow::lowest(12),
        ..Default::default()
    };
    group.bench_function("krylov", |b| {
        b.iter(|| modal_analysis_with(black_box(&model), black_box(1000.0), &partial))
    });
    group.bench_function("dense", |b| {
        b.iter(|| {
            modal_analysis_with(
                black_box(&model),
                black_box(1000.0),
                &ModalOptions::all_modes(),
            )
        })
    });
    group.finish();
}

/// 61-speed tracked Campbell diagrams: the 336-DOF beam (4775 to 10504 rpm, the issue's
/// sweep; default window: the lowest 12 modes and every mode up to 2.5 × the top speed) and
/// the 1000-DOF chain of `rotorgen campbell chain:250`; dense beside them (for the chain, one
/// dense modal analysis: the whole dense sweep takes minutes).
fn partial_campbell(c: &mut Criterion) {
    let beam = common::beam_model(84);
    let speeds = SpeedRange::rpm(4775.0, 10504.0, 61).speeds().unwrap();
    let mut group = c.benchmark_group("campbell_61_speeds");
    group.sample_size(10);
    group.bench_function("krylov_336", |b| {
        b.iter(|| campbell(black_box(&beam), black_box(&speeds)))
    });
    group.bench_function("dense_336", |b| {
        b.iter(|| {
            campbell_with(
                black_box(&beam),
                black_box(&speeds),
                &ModalOptions::all_modes(),
            )
        })
    });
    let chain = common::chain_model(250);
    let chain_speeds = SpeedRange::rpm(0.0, 30_000.0, 61).speeds().unwrap();
    group.bench_function("krylov_chain250", |b| {
        b.iter(|| campbell(black_box(&chain), black_box(&chain_speeds)))
    });
    group.bench_function("dense_chain250_one_speed", |b| {
        b.iter(|| {
            modal_analysis_with(
                black_box(&chain),
                black_box(1000.0),
                &ModalOptions::all_modes(),
            )
        })
    });
    group.finish();
}

criterion_group!(
    benches,
    eight_dof,
    scaling,
    unbalance_336,
    partial_modal,
    partial_campbell
);
criterion_main!(benches);
