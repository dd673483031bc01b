//! Prints the 8-DOF model's equations of motion, derived at compile time, in the layout of
//! Eq. 2.18, and their values at the default parameters.
//!
//! `cargo run --release -p rotorgen-tests --example eight_dof`

use rotorgen::LinearModel;
use rotorgen_tests::models::EightDof;

fn print_matrix<const N: usize>(name: &str, m: &nalgebra::SMatrix<f64, N, N>) {
    println!("{name} at the default parameters:");
    for i in 0..N {
        let row: Vec<String> = (0..N).map(|j| format!("{:>11.4e}", m[(i, j)])).collect();
        println!("  [{}]", row.join(" "));
    }
    println!();
}

fn main() {
    let eq = EightDof::equations();
    println!(
        "8-DOF rotor (Adams sec. 2.2.3), q = {:?}",
        EightDof::DOF_NAMES
    );
    println!("M q'' + (C_b + Omega G) q' + K q = R(t)\n");
    for (name, m) in [
        ("M", eq.mass),
        ("C_b", eq.damping),
        ("G", eq.gyroscopic),
        ("K", eq.stiffness),
    ] {
        println!("{name} =\n{}\n", m.text);
    }
    let model = EightDof::default();
    print_matrix("M", &model.mass());
    print_matrix("C_b", &model.damping());
    print_matrix("G", &model.gyroscopic());
    print_matrix("K", &model.stiffness());
}
