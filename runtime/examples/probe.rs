#[path = "../tests/common/mod.rs"]
mod common;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors};
use faer::{Mat, Par};
use rotorgen::DynMatrices;
use std::time::Instant;
fn main() {
    let model = common::EightDof::default();
    let n_iter = 20000;
    let t = Instant::now();
    for _ in 0..n_iter { std::hint::black_box(model.matrices_at(1000.0).unwrap()); }
    println!("matrices_at {:?}", t.elapsed() / n_iter);
    let m = model.matrices_at(1000.0).unwrap();
    let t = Instant::now();
    for _ in 0..n_iter { std::hint::black_box(m.state_matrix(1000.0).unwrap()); }
    println!("state_matrix {:?}", t.elapsed() / n_iter);
    let a = m.state_matrix(1000.0).unwrap();
    let n = 16;
    let fa = Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
    let req = evd::evd_scratch::<f64>(n, ComputeEigenvectors::No, ComputeEigenvectors::Yes, Par::Seq, Default::default());
    println!("scratch {:?}", req);
    let mut buf = MemBuffer::new(req);
    let mut s_re = faer::diag::Diag::<f64>::zeros(n);
    let mut s_im = faer::diag::Diag::<f64>::zeros(n);
    let mut u = Mat::<f64>::zeros(n, n);
    for (label, vecs) in [("evd vec", true), ("evd novec", false)] {
    let t = Instant::now();
    for _ in 0..n_iter {
        evd::evd_real(fa.as_ref(), s_re.as_mut(), s_im.as_mut(), None, if vecs {Some(u.as_mut())} else {None}, Par::Seq, MemStack::new(&mut buf), Default::default()).unwrap();
    }
    println!("{label} {:?}", t.elapsed() / n_iter);
    }
    let t = Instant::now();
    for _ in 0..n_iter { std::hint::black_box(a.clone().complex_eigenvalues()); }
    println!("nalgebra eigenvalues {:?}", t.elapsed() / n_iter);
    let t = Instant::now();
    for _ in 0..n_iter { std::hint::black_box(rotorgen::analysis::modal_analysis(&model, 1000.0).unwrap()); }
    println!("modal {:?}", t.elapsed() / n_iter);
}
