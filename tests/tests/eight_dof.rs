//! The macro-derived 8-DOF model (approach (i)) against Eq. 2.18: symbolically (canonical
//! forms), numerically against the hand-typed matrices for random parameter sets, and against
//! the independent num-dual linearization of plain-Rust T, V and Q.

use proptest::prelude::*;
use rotorgen::{LinearModel, ModelError, ModelInfo};
use rotorgen_lagrange::lower::Symbols;
use rotorgen_lagrange::parse::parse_expr;
use rotorgen_lagrange::{Loc, seed};
use rotorgen_tests::models::EightDof;
use rotorgen_tests::reference::{self, EightDofParams, eight_dof as eq218, max_rel_diff, numdual};

/// Eq. 2.18 typed by hand, entry by entry, as expressions; `k` stands for 3EI/L³ and
/// `kb(n, ij)` for k̄ᵢⱼ⁽ⁿ⁾ = kᵢⱼ⁽ⁿ⁾ L³/(3EI).
fn eq_2_18_symbolic() -> [Vec<(usize, usize, String)>; 4] {
    let k = "(3 * ei / l.powi(3))";
    let kb = |b: u8, ij: &str| format!("(bearing{b}.k{ij} * l.powi(3) / (3 * ei))");
    let mass = vec![
        (0, 0, "m1".into()),
        (1, 1, "m1".into()),
        (2, 2, "m2".into()),
        (3, 3, "m2".into()),
        (4, 4, "it".into()),
        (5, 5, "it".into()),
        (6, 6, "m3".into()),
        (7, 7, "m3".into()),
    ];
    let damping = vec![
        (0, 0, "bearing1.cxx".into()),
        (0, 1, "bearing1.cxy".into()),
        (1, 0, "bearing1.cyx".into()),
        (1, 1, "bearing1.cyy".into()),
        (6, 6, "bearing2.cxx".into()),
        (6, 7, "bearing2.cxy".into()),
        (7, 6, "bearing2.cyx".into()),
        (7, 7, "bearing2.cyy".into()),
    ];
    let gyroscopic = vec![(4, 5, "ip".into()), (5, 4, "-ip".into())];
    let rows: [[String; 8]; 8] = [
        [
            format!("1 + {}", kb(1, "xx")),
            kb(1, "xy"),
            "-1".into(),
            "0".into(),
            "0".into(),
            "l".into(),
            "0".into(),
            "0".into(),
        ],
        [
            kb(1, "yx"),
            format!("1 + {}", kb(1, "yy")),
            "0".into(),
            "-1".into(),
            "-l".into(),
            "0".into(),
            "0".into(),
            "0".into(),
        ],
        [
            "-1".into(),
            "0".into(),
            "2".into(),
            "0".into(),
            "0".into(),
            "0".into(),
            "-1".into(),
            "0".into(),
        ],
        [
            "0".into(),
            "-1".into(),
            "0".into(),
            "2".into(),
            "0".into(),
            "0".into(),
            "0".into(),
            "-1".into(),
        ],
        [
            "0".into(),
            "-l".into(),
            "0".into(),
            "0".into(),
            "2 * l.powi(2)".into(),
            "0".into(),
            "0".into(),
            "l".into(),
        ],
        [
            "l".into(),
            "0".into(),
            "0".into(),
            "0".into(),
            "0".into(),
            "2 * l.powi(2)".into(),
            "-l".into(),
            "0".into(),
        ],
        [
            "0".into(),
            "0".into(),
            "-1".into(),
            "0".into(),
            "0".into(),
            "-l".into(),
            format!("1 + {}", kb(2, "xx")),
            kb(2, "xy"),
        ],
        [
            "0".into(),
            "0".into(),
            "0".into(),
            "-1".into(),
            "l".into(),
            "0".into(),
            kb(2, "yx"),
            format!("1 + {}", kb(2, "yy")),
        ],
    ];
    let mut stiffness = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        for (j, entry) in row.iter().enumerate() {
            if entry != "0" {
                stiffness.push((i, j, format!("{k} * ({entry})")));
            }
        }
    }
    [mass, damping, gyroscopic, stiffness]
}

fn symbols() -> Symbols {
    let spec = seed::eight_dof_spec();
    let mut s = Symbols::new("t");
    for c in &spec.coordinates {
        s.add_coordinate(&c.name, Loc(0)).unwrap();
    }
    for p in &spec.params {
        s.add_param(&p.name, Loc(0)).unwrap();
    }
    s.set_spin("omega", Loc(0)).unwrap();
    s
}

#[test]
fn derived_matrices_equal_eq_2_18_in_canonical_form() {
    let s = symbols();
    let eq = EightDof::equations();
    let derived = [
        eq.mass.entries,
        eq.damping.entries,
        eq.gyroscopic.entries,
        eq.stiffness.entries,
    ];
    for (name, (hand, derived)) in ["M", "C_b", "G", "K"]
        .iter()
        .zip(eq_2_18_symbolic().iter().zip(derived))
    {
        let mut hand: Vec<(usize, usize, String)> = hand
            .iter()
            .map(|(i, j, src)| {
                (
                    *i,
                    *j,
                    s.names().text(&s.lower(&parse_expr(src).unwrap()).unwrap()),
                )
            })
            .collect();
        hand.sort();
        let derived: Vec<(usize, usize, String)> = derived
            .iter()
            .map(|(i, j, t)| (*i, *j, t.to_string()))
            .collect();
        assert_eq!(derived, hand, "{name}");
    }
}

#[test]
fn default_parameters_match_the_model_doc() {
    let model = EightDof::default();
    let p = EightDofParams::default();
    assert_eq!(model, EightDof::from(&p));
    assert!(model.validate().is_ok());
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn numerically_equal_to_hand_typed_eq_2_18(p in reference::params::eight_dof_params()) {
        let m = EightDof::from(&p);
        prop_assert!(max_rel_diff(&m.mass(), &eq218::mass(&p)) <= 1e-12);
        prop_assert!(max_rel_diff(&m.damping(), &eq218::damping(&p)) <= 1e-12);
        prop_assert!(max_rel_diff(&m.gyroscopic(), &eq218::gyroscopic(&p)) <= 1e-12);
        prop_assert!(max_rel_diff(&m.stiffness(), &eq218::stiffness(&p)) <= 1e-12);
        prop_assert!(max_rel_diff(&m.damping_at(523.6), &eq218::damping_at(&p, 523.6)) <= 1e-12);
    }

    #[test]
    fn numerically_equal_to_the_num_dual_linearization(p in reference::params::eight_dof_params()) {
        let m = EightDof::from(&p);
        let nd = numdual::eight_dof::matrices(&p);
        prop_assert!(max_rel_diff(&m.mass(), &nd.mass) <= 1e-12);
        prop_assert!(max_rel_diff(&m.damping(), &nd.damping) <= 1e-12);
        prop_assert!(max_rel_diff(&m.gyroscopic(), &nd.gyroscopic) <= 1e-12);
        prop_assert!(max_rel_diff(&m.stiffness(), &nd.stiffness) <= 1e-12);
    }
}

#[test]
fn parameters_by_key_and_validation() {
    let mut m = EightDof::default();
    assert_eq!(m.param("bearing2.kyy").unwrap(), 1.8e7);
    m.set_param("bearing1.kxy", 3.0).unwrap();
    assert_eq!(m.bearing1.kxy, 3.0);
    assert!(matches!(
        m.set_param("bearing3.kxx", 1.0),
        Err(ModelError::UnknownParameter { .. })
    ));
    m.m2 = -1.0;
    assert!(matches!(m.validate(), Err(ModelError::NotPositive { .. })));
    m.m2 = f64::NAN;
    assert!(matches!(m.validate(), Err(ModelError::NonFinite { .. })));
    m.m2 = 30.0;
    m.l = 0.0;
    assert!(m.validate().is_err());
    assert!(m.state_matrix(100.0).is_err());
}

#[test]
fn state_matrix_at_speed() {
    let m = EightDof::default();
    let a = m.state_matrix(1000.0).unwrap();
    assert_eq!(a.nrows(), 16);
    // −M⁻¹C at (θx, θy): −IP Ω / IT
    let expect = -m.ip * 1000.0 / m.it;
    assert!((a[(8 + 4, 8 + 5)] - expect).abs() < 1e-12 * expect.abs());
    assert_eq!(<EightDof as ModelInfo>::dof_names(&m), &eq218::COORDINATES);
}

#[test]
fn every_form_declares_its_speed_ranges() {
    use rotorgen_tests::models::{
        EightDofEuler, EightDofIntegral, EightDofNewton, EightDofSmallAngle,
    };
    let forms: [&dyn ModelInfo; 5] = [
        &EightDof::default(),
        &EightDofEuler::default(),
        &EightDofSmallAngle::default(),
        &EightDofNewton::default(),
        &EightDofIntegral::default(),
    ];
    for m in forms {
        assert_eq!(m.speed_range_rpm(), Some((0.0, 30000.0)), "{}", m.name());
        assert_eq!(
            m.operating_range_rpm(),
            Some((22500.0, 30000.0)),
            "{}",
            m.name()
        );
    }
    // the same through the analyses' trait
    assert_eq!(
        rotorgen::DynMatrices::speed_range_rpm(&EightDof::default()),
        Some((0.0, 30000.0))
    );
    // a model that declares nothing has none
    let j = rotorgen_tests::models::Jeffcott::default();
    assert_eq!(ModelInfo::speed_range_rpm(&j), None);
    assert_eq!(ModelInfo::description(&j), None);
}
