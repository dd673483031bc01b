//! `rotorgen generated MODEL.toml` emits Rust that compiles and agrees with the run-time
//! derivation: its output for `examples/models/eight_dof.toml` is checked in and included
//! here; a second test keeps the checked-in copy equal to what the command prints now.

#![allow(missing_docs)]

mod generated {
    include!("generated/eight_dof_file.rs");
}

use rotorgen::{DynMatrices, LinearModel, ModelInfo};

fn example() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/models/eight_dof.toml")
}

#[test]
fn generated_source_compiles_and_matches_the_run_time_model() {
    let compiled = generated::EightDof::default();
    let derived = rotorgen::file_model::load_model_path(&example()).unwrap();
    let m = derived.matrices_at(0.0).unwrap();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0);
    for (x, y) in [
        (compiled.mass(), &m.mass),
        (compiled.damping(), &m.damping),
        (compiled.gyroscopic(), &m.gyroscopic),
        (compiled.stiffness(), &m.stiffness),
    ] {
        for i in 0..8 {
            for j in 0..8 {
                assert!(
                    close(x[(i, j)], y[(i, j)]),
                    "({i}, {j}): {} vs {}",
                    x[(i, j)],
                    y[(i, j)]
                );
            }
        }
    }
    assert_eq!(compiled.param("unbalance.static").unwrap(), 1.0e-4);
    assert_eq!(compiled.params().len(), derived.params().len());
}

#[test]
fn checked_in_copy_is_current() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rotorgen"))
        .args(["generated", "../examples/models/eight_dof.toml"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let now = String::from_utf8(out.stdout).unwrap();
    let file = include_str!("generated/eight_dof_file.rs");
    // The header names the path as given; compare the code below it.
    let body = |s: &str| s.lines().skip(2).collect::<Vec<_>>().join("\n");
    assert_eq!(
        body(&now),
        body(file),
        "regenerate with `rotorgen generated examples/models/eight_dof.toml > cli/tests/generated/eight_dof_file.rs`"
    );
}
