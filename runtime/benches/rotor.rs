//! Station rotors: loading and assembling a 56-node, 91-element rotor (issue 9: < 1 ms),
//! assembly alone (the global node-block M, G, K from the element matrices and disks: < 50 µs),
//! the element matrices, the whole build from a parsed spec, and the dense matrices at a speed,
//! against the baselines they replace:
//! the hand-typed Euler–Bernoulli beam chain of the benches (`common::beam_model`, same 224
//! DOFs) and reading the same rotor's matrices as a JSON matrix model.
//!
//! `cargo bench -p rotorgen --bench rotor -- --warm-up-time 1 --measurement-time 3`
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

#[path = "../tests/common/mod.rs"]
mod common;

use rotorgen::DynMatrices;
use rotorgen::analysis::MatrixModel;
use rotorgen::rotor::{assemble, load_station_file, read_station_spec};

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

criterion_group!(benches, station);
criterion_main!(benches);
