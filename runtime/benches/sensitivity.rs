//! Eigenvalue sensitivities of the 8-DOF rotor at one speed: every mode × all 23 parameters
//! exactly (the generated derivative matrices and one modal analysis), beside the baseline
//! it replaces, central differences (2 × 23 modal analyses).
//!
//! `cargo bench -p rotorgen --bench sensitivity -- --warm-up-time 1 --measurement-time 3`
use criterion::{Criterion, criterion_group, criterion_main};
use num_complex::Complex64;
use std::hint::black_box;

use rotorgen::analysis::sensitivity::sensitivity_analysis;
use rotorgen::analysis::{modal_analysis, rpm_to_rad_s};
use rotorgen::{Bearing, Model, ModelInfo};

/// The 8-DOF rotor of Adams sec. 2.2.3 as the built-in declares it (`models/src/seeds.rs`).
#[derive(Debug, Clone, Copy, Model)]
#[rotorgen(coordinates = [x1, y1, x2, y2, theta_x, theta_y, x3, y3], spin = omega)]
#[rotorgen(kinetic = 0.5 * (m1 * (dot(x1).powi(2) + dot(y1).powi(2))
    + m2 * (dot(x2).powi(2) + dot(y2).powi(2))
    + it * (dot(theta_x).powi(2) + dot(theta_y).powi(2))
    + m3 * (dot(x3).powi(2) + dot(y3).powi(2))))]
#[rotorgen(potential = 3.0 * ei / (2.0 * l.powi(3)) * (
    x1 * x1 + 2.0 * x2 * x2 + x3 * x3 - 2.0 * x1 * x2 - 2.0 * x2 * x3
    + 2.0 * l * x1 * theta_y - 2.0 * l * x3 * theta_y + 2.0 * l * l * theta_y * theta_y
    + y1 * y1 + 2.0 * y2 * y2 + y3 * y3 - 2.0 * y1 * y2 - 2.0 * y2 * y3
    - 2.0 * l * y1 * theta_x + 2.0 * l * y3 * theta_x + 2.0 * l * l * theta_x * theta_x))]
#[rotorgen(bearing(x1, y1, bearing1), bearing(x3, y3, bearing2))]
#[rotorgen(gyroscopic(theta_x, theta_y, ip))]
struct EightDof {
    m1: f64,
    m2: f64,
    m3: f64,
    it: f64,
    ip: f64,
    ei: f64,
    l: f64,
    bearing1: Bearing,
    bearing2: Bearing,
}

impl Default for EightDof {
    fn default() -> Self {
        EightDof {
            m1: 5.0,
            m2: 30.0,
            m3: 5.0,
            it: 0.16875,
            ip: 0.3375,
            ei: 61359.23151542566,
            l: 0.4,
            bearing1: Bearing::from_array([
                1.0e7, 2.0e6, -2.0e6, 1.5e7, 2000.0, 100.0, 100.0, 2500.0,
            ]),
            bearing2: Bearing::from_array([
                1.2e7, 1.5e6, -1.5e6, 1.8e7, 2500.0, 50.0, 50.0, 3000.0,
            ]),
        }
    }
}

/// dλ/dp of every mode for every parameter by central differences (relative step 1e-6).
fn central_differences(model: &EightDof, spin: f64) -> Vec<Vec<Complex64>> {
    let mut m = *model;
    let keys: Vec<&str> = model.params().iter().map(|p| p.key).collect();
    keys.iter()
        .map(|key| {
            let v = model.param(key).unwrap_or(0.0);
            let h = 1e-6 * v.abs().max(1e-12);
            let _ = m.set_param(key, v + h);
            let hi = modal_analysis(&m, spin)
                .map(|a| a.modes)
                .unwrap_or_default();
            let _ = m.set_param(key, v - h);
            let lo = modal_analysis(&m, spin)
                .map(|a| a.modes)
                .unwrap_or_default();
            let _ = m.set_param(key, v);
            hi.iter()
                .zip(&lo)
                .map(|(a, b)| (a.eigenvalue - b.eigenvalue) / (2.0 * h))
                .collect()
        })
        .collect()
}

fn sensitivity_8dof(c: &mut Criterion) {
    let model = EightDof::default();
    let spin = rpm_to_rad_s(10_000.0);
    let mut group = c.benchmark_group("sensitivity_8dof_all_modes_23_params");
    group.bench_function("exact", |b| {
        b.iter(|| sensitivity_analysis(black_box(&model), black_box(spin)))
    });
    group.bench_function("central differences (baseline)", |b| {
        b.iter(|| central_differences(black_box(&model), black_box(spin)))
    });
    group.finish();
}

criterion_group!(benches, sensitivity_8dof);
criterion_main!(benches);
