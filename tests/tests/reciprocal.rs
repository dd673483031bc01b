//! Division by a sum of parameters: exact reciprocal atoms, in the macro and in model files.

use rotorgen::{DynMatrices, LinearModel, Model, ModelError, ModelInfo};

/// Two springs in series: k = k1 k2/(k1 + k2).
#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * m * dot(x).powi(2))]
#[rotorgen(potential = 0.5 * k1 * k2 / (k1 + k2) * x.powi(2))]
struct SeriesSprings {
    m: f64,
    k1: f64,
    k2: f64,
}

#[test]
fn series_springs_divide_by_a_sum_exactly() {
    let s = SeriesSprings {
        m: 1.0,
        k1: 300.0,
        k2: 600.0,
    };
    assert_eq!(s.stiffness()[(0, 0)], 300.0 * 600.0 / 900.0);
    let eq = SeriesSprings::equations();
    assert_eq!(eq.stiffness.entries, &[(0, 0, "k1*k2*1/(k1 + k2)")]);
    assert_eq!(eq.stiffness.text, "[ k1*k2/(k1 + k2) ]");
    assert!(
        eq.stiffness
            .latex
            .contains(r"\frac{k_{1} k_{2}}{\left(k_{1} + k_{2}\right)}"),
        "{}",
        eq.stiffness.latex
    );
    assert!(s.validate().is_ok());
}

#[test]
fn a_zero_denominator_is_a_typed_error() {
    let s = SeriesSprings {
        m: 1.0,
        k1: 300.0,
        k2: -300.0,
    };
    assert_eq!(
        s.validate(),
        Err(ModelError::ZeroDenominator {
            denominator: "k1 + k2".into()
        })
    );
    assert!(s.state_matrix(0.0).is_err());
    // The parameter checks still come first.
    let s = SeriesSprings {
        m: f64::NAN,
        k1: 1.0,
        k2: 1.0,
    };
    assert!(matches!(s.validate(), Err(ModelError::NonFinite { .. })));
}

#[test]
fn model_files_divide_by_sums_too() {
    let text = "coordinates = [\"x\"]\nkinetic = \"0.5 * m * dot(x).powi(2)\"\npotential = \"0.5 * k1 * k2 / (2 * k1 + 2 * k2) * x * x\"\n[parameters]\nm = 1.0\nk1 = 300.0\nk2 = 600.0\n";
    let mut model = rotorgen::file_model::load_model("series.toml", text).unwrap();
    let m = model.matrices_at(0.0).unwrap();
    assert!((m.stiffness[(0, 0)] - 100.0).abs() < 1e-12);
    model.set_param("k2", -300.0).unwrap();
    assert_eq!(
        model.validate(),
        Err(ModelError::ZeroDenominator {
            denominator: "k1 + k2".into()
        })
    );
}
