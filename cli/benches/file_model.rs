//! Run-time derivation of a model file against the engine's derivation of the same model
//! (the declaration the macro hands the engine at compile time).

use criterion::{Criterion, criterion_group, criterion_main};
use rotorgen_lagrange::{derive_model, seed};
use std::hint::black_box;

const EIGHT_DOF: &str = include_str!("../../examples/models/eight_dof.toml");
const EULER: &str = include_str!("../../examples/models/eight_dof_euler.toml");

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("eight_dof");
    g.bench_function("engine: parse + derive (seed declaration)", |b| {
        b.iter(|| derive_model(&seed::eight_dof_spec()))
    });
    g.bench_function("macro path: parse + derive + codegen + pretty-print", |b| {
        b.iter(|| {
            let d = derive_model(&seed::eight_dof_spec()).ok()?;
            let opts = rotorgen_lagrange::codegen::Options::new("EightDof", &d.names);
            let items = rotorgen_lagrange::codegen::generate(&d, &opts).ok()?;
            rotorgen_lagrange::codegen::pretty(&items).ok()
        })
    });
    g.bench_function("model file: TOML + parse + derive + metadata", |b| {
        b.iter(|| rotorgen::file_model::load_model("eight_dof.toml", black_box(EIGHT_DOF)))
    });
    g.bench_function("model file: TOML + parse only", |b| {
        b.iter(|| rotorgen::file_model::ModelFile::parse("eight_dof.toml", black_box(EIGHT_DOF)))
    });
    let file = rotorgen::file_model::ModelFile::parse("eight_dof.toml", EIGHT_DOF).unwrap();
    g.bench_function(
        "model file: derive only (engine on the file's declaration)",
        |b| b.iter(|| derive_model(black_box(&file.spec))),
    );
    g.bench_function("model file: derive + metadata (ModelFile::derive)", |b| {
        b.iter(|| black_box(&file).derive())
    });
    g.bench_function("toml only (DeTable::parse)", |b| {
        b.iter(|| toml::de::DeTable::parse(black_box(EIGHT_DOF)).map(|_| ()))
    });
    g.bench_function("engine: parse + derive (seed Euler declaration)", |b| {
        b.iter(|| seed::try_eight_dof_euler_spec().map(|s| derive_model(&s)))
    });
    g.bench_function("model file: Euler form", |b| {
        b.iter(|| rotorgen::file_model::load_model("eight_dof_euler.toml", black_box(EULER)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
