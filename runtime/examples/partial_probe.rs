#[path = "../tests/common/mod.rs"]
#[allow(dead_code)]
mod common;
use num_complex::Complex64;
use rotorgen::DynMatrices;
use rotorgen::analysis::*;
use std::time::Instant;

fn resid(model: &dyn DynMatrices, spin: f64, l: Complex64, x: &[Complex64]) -> f64 {
    let m = model.matrices_at(spin).unwrap();
    let n = x.len();
    let mut r = 0.0f64;
    let mut s = 0.0f64;
    for i in 0..n {
        let mut acc = Complex64::new(0.0, 0.0);
        for j in 0..n {
            let p = l * l * m.mass[(i, j)] + l * (m.damping[(i, j)] + spin * m.gyroscopic[(i, j)]) + m.stiffness[(i, j)];
            acc += p * x[j];
            s = s.max((l*l).norm() * m.mass[(i,j)].abs() + l.norm()*(m.damping[(i,j)]+spin*m.gyroscopic[(i,j)]).abs() + m.stiffness[(i,j)].abs());
        }
        r = r.max(acc.norm());
    }
    r / s
}

fn main() {
    let model = common::beam_model(84);
    let spin = 300.0;
    let t = Instant::now();
    let dense = modal_analysis_with(&model, spin, &ModalOptions::all_modes()).unwrap();
    println!("dense {:?}", t.elapsed());
    let opts = ModalOptions { method: EigenMethod::Krylov, window: ModeWindow::lowest(12), ..Default::default() };
    let t = Instant::now();
    let mut p = modal_analysis_with(&model, spin, &opts).unwrap();
    for _ in 0..9 { p = modal_analysis_with(&model, spin, &opts).unwrap(); }
    println!("krylov {:?} per call; window {:?}", t.elapsed() / 10, p.window);
    for pm in p.modes.iter() {
        let d = dense.modes.iter().min_by(|a, b| (a.eigenvalue - pm.eigenvalue).norm().total_cmp(&(b.eigenvalue - pm.eigenvalue).norm())).unwrap();
        println!("{:.12} rel {:.2e} resid_p {:.2e} resid_d {:.2e} bound_p {:?} bound_d {:?}", pm.eigenvalue, (pm.eigenvalue - d.eigenvalue).norm() / d.eigenvalue.norm(),
          resid(&model, spin, pm.eigenvalue, &pm.shape), resid(&model, spin, d.eigenvalue, &d.shape), pm.error_bound, d.error_bound);
    }
    let speeds: Vec<f64> = (0..61).map(|i| 500.0 + 10.0 * i as f64).collect();
    let t = Instant::now();
    let c = campbell_with(&model, &speeds, &ModalOptions::default()).unwrap();
    println!("campbell default {:?}, tracks {} modes@0 {} window {:?}", t.elapsed(), c.tracks.len(), c.modal[0].modes.len(), c.modal[0].window);
}
