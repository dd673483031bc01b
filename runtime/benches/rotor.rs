//! Station rotors: loading and assembling a 56-node, 91-element rotor (issue 9: < 1 ms),
//! assembly alone (the global node-block M, G, K from the element matrices and disks: < 50 µs),
//! the element matrices, the whole build from a parsed spec, and the dense matrices at a speed,
//! against the baselines they replace:
//! the hand-typed Euler–Bernoulli beam chain of the benches (`common::beam_model`, same 224
//! DOFs) and reading the same rotor's matrices as a JSON matrix model.
//!
//!
//! And the sensitivities of the same rotor's lowest 12 modes (partial solver) to all its
//! parameters at one speed (issue 11: < 20 ms), beside the modal analysis alone and the
//! baseline they replace, central differences: two partial modal analyses per parameter
//! (timed for one parameter; all of them take that × the parameter count).
//!
//! `cargo bench -p rotorgen --bench rotor -- --warm-up-time 1 --measurement-time 3`
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

#[path = "../tests/common/mod.rs"]
mod common;

use rotorgen::DynMatrices;
use rotorgen::analysis::sensitivity::sensitivity_analysis_with;
use rotorgen::analysis::{
    EigenMethod, MatrixModel, ModalOptions, ModeWindow, modal_analysis_with, rpm_to_rad_s,
};
use rotorgen::rotor::{Coefficient, RotorSpec, assemble, load_station_file, read_station_spec};

fn station(c: &mut Criterion) {
    let text = common::station_rotor_56();
    let spec = read_station_spec("bench.toml", &text).unwrap();
    let rotor = spec.build().unwrap();
    assert_eq!((rotor.node_count(), rotor.elements().len()), (56, 91));
    let spin = 600.0;
    let mats = rotor.matrices_at(spin).unwrap();
    let json = MatrixModel::new(
        rotor.dof_names(),
        mats.mass.clone(),
        mats.damping.clone(),
        mats.gyroscopic.clone(),
        mats.stiffness.clone(),
    )
    .and_then(|m| m.to_json_string())
    .unwrap();

    c.bench_function("station_56_nodes_load_and_assemble", |b| {
        b.iter(|| load_station_file("bench.toml", black_box(&text)).unwrap())
    });
    c.bench_function("station_56_nodes_toml_parse_only", |b| {
        b.iter(|| toml::de::DeTable::parse(black_box(&text)).unwrap())
    });
    c.bench_function("station_56_nodes_read_spec", |b| {
        b.iter(|| read_station_spec("bench.toml", black_box(&text)).unwrap())
    });
    let elements = rotor.element_matrices().unwrap();
    c.bench_function("station_56_nodes_assemble", |b| {
        b.iter(|| assemble(56, black_box(&elements), &spec.disks))
    });
    c.bench_function("station_56_nodes_element_matrices", |b| {
        b.iter(|| black_box(&rotor).element_matrices().unwrap())
    });
    c.bench_function("station_56_nodes_build_from_spec", |b| {
        b.iter(|| black_box(&spec).build().unwrap())
    });
    c.bench_function("station_56_nodes_matrices_at", |b| {
        b.iter(|| rotor.matrices_at(black_box(spin)).unwrap())
    });
    c.bench_function("baseline_beam_model_56_nodes_hand_typed", |b| {
        b.iter(|| common::beam_model(black_box(56)))
    });
    c.bench_function("baseline_matrix_json_224_dofs_load", |b| {
        b.iter(|| MatrixModel::from_json_str(black_box(&json)).unwrap())
    });
}

/// The lowest 12 modes' dλ/dp for one parameter (the seal's kxy) by central differences of
/// two partial modal analyses (relative step 1e-6).
fn central_difference_one(
    spec: &RotorSpec,
    spin: f64,
    options: &ModalOptions,
) -> Vec<num_complex::Complex64> {
    let Coefficient::Constant(v) = spec.bearings[2].kxy else {
        return Vec::new();
    };
    common::eigenvalue_central_differences(spec, spin, options, (v, 1e-6 * v), |s, x| {
        s.bearings[2].kxy = Coefficient::Constant(x)
    })
}

fn station_sensitivity(c: &mut Criterion) {
    let spec = read_station_spec("bench.toml", &common::station_rotor_56()).unwrap();
    let rotor = spec.build().unwrap();
    let spin = rpm_to_rad_s(6000.0);
    let options = ModalOptions {
        method: EigenMethod::Krylov,
        window: ModeWindow::lowest(12),
        ..Default::default()
    };
    let s = sensitivity_analysis_with(&rotor, spin, &options).unwrap();
    let params = rotor.matrix_derivatives(spin).unwrap().keys.len();
    eprintln!(
        "station_56: {} modes × {params} parameters ({} shaft keys)",
        s.modes.len(),
        rotor
            .matrix_derivatives(spin)
            .unwrap()
            .keys
            .iter()
            .filter(|k| k.starts_with("shaft["))
            .count()
    );
    let mut group = c.benchmark_group("sensitivity_station_56_lowest_12_modes");
    group.bench_function("exact_all_parameters", |b| {
        b.iter(|| sensitivity_analysis_with(black_box(&rotor), black_box(spin), &options).unwrap())
    });
    group.bench_function("modal_analysis_alone", |b| {
        b.iter(|| modal_analysis_with(black_box(&rotor), black_box(spin), &options).unwrap())
    });
    group.bench_function("matrix_derivatives_alone", |b| {
        b.iter(|| {
            black_box(&rotor)
                .matrix_derivatives(black_box(spin))
                .unwrap()
        })
    });
    group.bench_function("baseline_central_differences_one_parameter", |b| {
        b.iter(|| central_difference_one(black_box(&spec), black_box(spin), &options))
    });
    group.finish();
}

criterion_group!(benches, station, station_sensitivity);
criterion_main!(benches);
