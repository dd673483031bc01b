//! Every user-facing error of the derivation, with the location it points at.

use rotorgen_lagrange::parse::parse_expr;
use rotorgen_lagrange::{
    Ast, Decl, ErrorKind, ForceDecl, GyroscopicDecl, Loc, ModelSpec, NewtonDecl, derive_model, seed,
};

fn e(src: &str, at: u32) -> Ast {
    // Offsetting every location by `at` lets a test tell which expression an error names.
    rotorgen_lagrange::parse::parse_expr_at(src, at as usize).unwrap()
}

fn oscillator(kinetic: &str, potential: &str) -> ModelSpec {
    ModelSpec {
        name: "Osc".into(),
        coordinates: vec![Decl::new("x", Loc(1)), Decl::new("y", Loc(2))],
        params: vec![Decl::new("m", Loc(3)), Decl::new("k", Loc(4))],
        kinetic: vec![e(kinetic, 100)],
        potential: vec![e(potential, 200)],
        ..ModelSpec::default()
    }
}

const T: &str = "0.5 * m * (dot(x).powi(2) + dot(y).powi(2))";
const V: &str = "0.5 * k * (x.powi(2) + y.powi(2))";

fn only_error(spec: &ModelSpec) -> (Option<Loc>, ErrorKind) {
    let errs = derive_model(spec).expect_err("must fail");
    assert_eq!(errs.len(), 1, "{errs:?}");
    (errs[0].loc, errs[0].kind.clone())
}

#[test]
fn the_oscillator_itself_derives() {
    assert!(derive_model(&oscillator(T, V)).is_ok());
}

#[test]
fn kinetic_energy_not_quadratic_in_velocities() {
    let (loc, kind) = only_error(&oscillator("m * dot(x).powi(3) + m * dot(y).powi(2)", V));
    assert_eq!(loc, Some(Loc(100)));
    assert!(
        matches!(kind, ErrorKind::KineticNotQuadratic { degree: 3, .. }),
        "{kind:?}"
    );
}

#[test]
fn velocity_inside_a_function() {
    let (_, kind) = only_error(&oscillator("m * dot(x).sin() + m * dot(y).powi(2)", V));
    assert!(matches!(kind, ErrorKind::VelocityMisplaced { .. }));
}

#[test]
fn linear_term_in_potential() {
    let (loc, kind) = only_error(&oscillator(T, "0.5 * k * (x.powi(2) + y.powi(2)) + m * x"));
    assert_eq!(loc, Some(Loc(200)));
    assert!(
        matches!(kind, ErrorKind::LinearPotential { ref term } if term == "m*x"),
        "{kind:?}"
    );
}

#[test]
fn acceleration_in_a_force() {
    let mut spec = oscillator(T, V);
    spec.forces.push(ForceDecl {
        coordinate: Decl::new("x", Loc(5)),
        value: e("-m * ddot(x)", 300),
    });
    let (loc, kind) = only_error(&spec);
    assert_eq!(loc, Some(Loc(300)));
    assert!(matches!(kind, ErrorKind::ForceDependsOnAcceleration { .. }));
}

#[test]
fn force_on_an_undeclared_coordinate() {
    let mut spec = oscillator(T, V);
    spec.forces.push(ForceDecl {
        coordinate: Decl::new("z", Loc(5)),
        value: e("k", 300),
    });
    let (loc, kind) = only_error(&spec);
    assert_eq!(loc, Some(Loc(5)));
    assert!(matches!(kind, ErrorKind::NotDeclaredCoordinate { .. }));
}

#[test]
fn gyroscopic_term_without_spin() {
    let mut spec = oscillator(T, V);
    spec.gyroscopic.push(GyroscopicDecl {
        theta_x: Decl::new("x", Loc(0)),
        theta_y: Decl::new("y", Loc(0)),
        polar_inertia: e("m", 0),
        loc: Loc(9),
    });
    let (loc, kind) = only_error(&spec);
    assert_eq!(loc, Some(Loc(9)));
    assert_eq!(kind, ErrorKind::MissingSpin);
}

#[test]
fn time_dependence_in_a_matrix_is_a_parametric_system() {
    let mut spec = oscillator(T, V);
    spec.spin = Some(Decl::new("omega", Loc(0)));
    spec.potential
        .push(e("k * (omega * t).cos() * x.powi(2)", 250));
    let errs = derive_model(&spec).unwrap_err();
    assert!(
        errs.iter()
            .all(|e| matches!(e.kind, ErrorKind::TimeVarying { .. })),
        "{errs:?}"
    );
    assert!(errs[0].to_string().contains("parametric"), "{}", errs[0]);
}

#[test]
fn spin_squared_in_damping_and_spin_in_stiffness() {
    let mut spec = oscillator(T, V);
    spec.spin = Some(Decl::new("omega", Loc(0)));
    spec.forces.push(ForceDecl {
        coordinate: Decl::new("x", Loc(0)),
        value: e("-m * omega.powi(2) * dot(x)", 0),
    });
    spec.forces.push(ForceDecl {
        coordinate: Decl::new("y", Loc(0)),
        value: e("-m * omega * y", 0),
    });
    let errs = derive_model(&spec).unwrap_err();
    assert_eq!(errs.len(), 2, "{errs:?}");
    assert!(
        errs.iter()
            .all(|e| matches!(e.kind, ErrorKind::SpinDependence { .. }))
    );
}

#[test]
fn coordinate_without_inertia_is_massless_and_one_without_any_term_is_an_error() {
    // y has stiffness but no inertia: a massless coordinate, zero row of M.
    let d = derive_model(&oscillator("0.5 * m * dot(x).powi(2)", V)).expect("massless is fine");
    assert!(d.mass.entries.iter().all(|(i, j, _)| *i == 0 && *j == 0));
    assert_eq!(d.mass.entries.len(), 1);
    // y appears nowhere: nothing determines it.
    let (loc, kind) = only_error(&oscillator(
        "0.5 * m * dot(x).powi(2)",
        "0.5 * k * x.powi(2)",
    ));
    assert_eq!(loc, Some(Loc(2)));
    assert!(matches!(kind, ErrorKind::EmptyEquation { ref coordinate } if coordinate == "y"));
}

#[test]
fn all_errors_of_one_model_are_reported() {
    let mut spec = oscillator("0.5 * m * dot(x).powi(2) + q", "k * x + sqrt(k)");
    spec.coordinates.push(Decl::new("x", Loc(7)));
    let errs = derive_model(&spec).unwrap_err();
    let kinds: Vec<_> = errs.iter().map(|e| &e.kind).collect();
    assert!(
        kinds
            .iter()
            .any(|k| matches!(k, ErrorKind::Duplicate { .. })),
        "{kinds:?}"
    );
    assert!(
        kinds
            .iter()
            .any(|k| matches!(k, ErrorKind::UnknownSymbol { .. })),
        "{kinds:?}"
    );
    assert!(
        kinds
            .iter()
            .any(|k| matches!(k, ErrorKind::UnsupportedFunction { .. })),
        "{kinds:?}"
    );
}

#[test]
fn direct_form_checks() {
    let base = seed::try_eight_dof_newton_spec().unwrap();
    // Missing equation.
    let mut spec = base.clone();
    spec.newton.retain(|n| n.coordinate.name != "y2");
    let (_, kind) = only_error(&spec);
    assert!(matches!(kind, ErrorKind::MissingEquation { ref coordinate } if coordinate == "y2"));
    // Given twice.
    let mut spec = base.clone();
    let dup = spec.newton[0].clone();
    spec.newton.push(NewtonDecl {
        coordinate: Decl::new("x1", Loc(11)),
        ..dup
    });
    let (loc, kind) = only_error(&spec);
    assert_eq!(loc, Some(Loc(11)));
    assert!(matches!(kind, ErrorKind::DuplicateEquation { .. }));
    // No term at all.
    let mut spec = base.clone();
    spec.newton[2].lhs = parse_expr("0").unwrap();
    spec.newton[2].rhs = parse_expr("0").unwrap();
    let (_, kind) = only_error(&spec);
    assert!(matches!(kind, ErrorKind::EmptyEquation { ref coordinate } if coordinate == "x2"));
    // Nonlinear.
    let mut spec = base.clone();
    spec.newton[3].rhs = e("k * (y1 - 2 * y2 + y3) - k * y2.powi(3) / l.powi(2)", 400);
    let (loc, kind) = only_error(&spec);
    assert!(matches!(kind, ErrorKind::Nonlinear { .. }), "{kind:?}");
    assert_eq!(loc, Some(Loc(400)), "points at the right-hand side");
    // Energies and direct equations together.
    let mut spec = base;
    spec.kinetic
        .push(parse_expr("m1 * dot(x1).powi(2)").unwrap());
    let errs = derive_model(&spec).unwrap_err();
    assert!(errs.iter().any(|e| e.kind == ErrorKind::MixedForms));
}

#[test]
fn angles_are_declared_coordinates_and_gyroscopic_pairs() {
    // Names make no angle: `x`, `y` of the oscillator are lengths until declared.
    assert!(derive_model(&oscillator(T, V)).unwrap().angles.is_empty());
    let mut spec = oscillator(T, V);
    spec.angles = vec![Decl::new("y", Loc(7)), Decl::new("y", Loc(8))];
    assert_eq!(derive_model(&spec).unwrap().angles, vec![1]);
    spec.angles.push(Decl::new("theta", Loc(9)));
    let (loc, kind) = only_error(&spec);
    assert_eq!(loc, Some(Loc(9)));
    assert!(matches!(kind, ErrorKind::NotDeclaredCoordinate { name } if name == "theta"));
    // The seed rotor declares no `angles`: its tilts are angles through its gyroscopic pair.
    let seed = seed::eight_dof_spec();
    assert!(seed.angles.is_empty());
    assert_eq!(derive_model(&seed).unwrap().angles, vec![4, 5]);
}
