//! Uniform shafts built from station-rotor elements against closed forms typed by hand from
//! the literature: the element (branch `element`, derived by the engine) and the assembly are
//! checked together, independently of how the element was obtained.

use nalgebra::DMatrix;
use rotorgen::DynMatrices;
use rotorgen::analysis::{Station, modal_analysis, modal_from_matrices, whirl::WhirlDirection};
use rotorgen::rotor::{MaterialSpec, Rotor, ShaftSpec};
use rotorgen::{SystemMatrices, shaft::ShearCoefficient};
use std::f64::consts::PI;

const RHO: f64 = 7800.0;
const E: f64 = 2.0e11;
const NU: f64 = 0.3;

/// A uniform solid shaft of `elements` equal elements, no bearings or disks.
fn uniform(length: f64, od: f64, elements: usize, shear: bool, rotary: bool) -> Rotor {
    let mut b = Rotor::builder().material(MaterialSpec::with_poisson("steel", RHO, E, NU));
    for n in 0..elements {
        b = b.shaft(
            ShaftSpec::new(n, length / elements as f64, od, 0.0, "steel")
                .effects(shear, rotary, rotary),
        );
    }
    b.build().expect("a valid uniform shaft")
}

/// The x–z plane coordinates (x, θy of every node), without those in `fixed`.
fn plane_dofs(nodes: usize, fixed: &[usize]) -> Vec<usize> {
    (0..nodes)
        .flat_map(|n| [4 * n, 4 * n + 3])
        .filter(|i| !fixed.contains(i))
        .collect()
}

fn sub(m: &DMatrix<f64>, keep: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(keep.len(), keep.len(), |i, j| m[(keep[i], keep[j])])
}

/// Natural frequencies (rad/s, ascending) of K v = ω² M v on the coordinates `keep`, at rest.
fn frequencies(rotor: &Rotor, keep: &[usize]) -> Vec<f64> {
    let mats = rotor.matrices_at(0.0).unwrap();
    let m = sub(&mats.mass, keep);
    let k = sub(&mats.stiffness, keep);
    let chol = m.cholesky().expect("M positive definite");
    let l_inv = chol.l().try_inverse().unwrap();
    let a = &l_inv * k * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let mut w2: Vec<f64> = a.symmetric_eigen().eigenvalues.iter().copied().collect();
    w2.sort_by(f64::total_cmp);
    w2.into_iter().map(|v| v.max(0.0).sqrt()).collect()
}

fn section(od: f64) -> (f64, f64) {
    (PI * od * od / 4.0, PI * od.powi(4) / 64.0)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn pinned_pinned_euler_bernoulli_converges_as_h4() {
    let (l, od) = (1.2, 0.04);
    let (a, i) = section(od);
    let exact = |n: usize| (n as f64 * PI / l).powi(2) * (E * i / (RHO * a)).sqrt();
    let mut previous: Option<Vec<f64>> = None;
    for elements in [4usize, 8, 16] {
        let rotor = uniform(l, od, elements, false, false);
        let last = 4 * elements;
        let w = frequencies(&rotor, &plane_dofs(elements + 1, &[0, last]));
        let errors: Vec<f64> = (1..=3).map(|n| rel(w[n - 1], exact(n))).collect();
        // The consistent element overestimates and converges: error ∝ h⁴.
        for (n, e) in errors.iter().enumerate() {
            assert!(w[n] > exact(n + 1), "mode {} below the exact value", n + 1);
            assert!(*e < 0.05, "{elements} elements, mode {}: error {e}", n + 1);
        }
        if let Some(prev) = &previous {
            for n in 0..2 {
                let ratio = prev[n] / errors[n];
                assert!(
                    (13.0..19.0).contains(&ratio),
                    "mode {}: error ratio {ratio} on halving h (h⁴ gives 16)",
                    n + 1
                );
            }
        }
        previous = Some(errors);
    }
    let fine = uniform(l, od, 32, false, false);
    let w = frequencies(&fine, &plane_dofs(33, &[0, 128]));
    assert!(rel(w[0], exact(1)) < 1e-7, "{} vs {}", w[0], exact(1));
}

#[test]
fn free_free_euler_bernoulli_matches_beta_l() {
    // cos βL cosh βL = 1 (roots to 30 digits with mpmath).
    const BETA_L: [f64; 4] = [
        4.730_040_744_862_704,
        7.853_204_624_095_838,
        10.995_607_838_001_671,
        14.137_165_491_257_464,
    ];
    let (l, od) = (2.0, 0.06);
    let (a, i) = section(od);
    let rotor = uniform(l, od, 60, false, false);
    let w = frequencies(&rotor, &plane_dofs(61, &[]));
    // Two rigid-body modes (translation and rotation) per plane.
    assert!(w[0] < 1e-3 && w[1] < 1e-3, "rigid modes {} {}", w[0], w[1]);
    for (k, bl) in BETA_L.iter().enumerate() {
        let exact = (bl / l).powi(2) * (E * i / (RHO * a)).sqrt();
        // The h⁴ error grows as (βL)⁴: 3e-6 bounds mode 4 at 60 elements.
        let err = rel(w[k + 2], exact);
        let bound = 3e-6 * (bl / BETA_L[3]).powi(4);
        assert!(
            err < bound,
            "mode {}: {} vs {exact} (error {err} > {bound})",
            k + 1,
            w[k + 2]
        );
    }
}

/// Cowper's shear coefficient of a solid circle, typed from Cowper (1966).
fn cowper_solid(nu: f64) -> f64 {
    6.0 * (1.0 + nu) / (7.0 + 6.0 * nu)
}

/// The lowest root ω of the Timoshenko frequency equation of a simply supported beam, mode
/// k = nπ/L: (κGA k² − ρAω²)(EI k² + κGA − ρIω²) − (κGA k)² = 0.
fn timoshenko_pinned(l: f64, od: f64, kappa: f64, n: usize) -> f64 {
    let (a, i) = section(od);
    let g = E / (2.0 * (1.0 + NU));
    let k = n as f64 * PI / l;
    let s = kappa * g * a;
    // In ω²: (ρA ρI) ω⁴ − (ρA (EI k² + s) + ρI s k²) ω² + s k² (EI k² + s) − s² k² = 0.
    let qa = RHO * a * RHO * i;
    let qb = -(RHO * a * (E * i * k * k + s) + RHO * i * s * k * k);
    let qc = s * k * k * (E * i * k * k + s) - s * s * k * k;
    let w2 = (-qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
    w2.sqrt()
}

#[test]
fn short_thick_pinned_beam_matches_the_timoshenko_equation() {
    // L/d = 4: shear and rotary inertia lower the first frequency by several per cent. The
    // element's shear strain is constant per element, so the frequencies converge as h²:
    // the limit is the Timoshenko value, and halving h divides the error by 4.
    let (l, od) = (0.4, 0.1);
    let kappa = cowper_solid(NU);
    let (a, i) = section(od);
    let mut previous: Option<Vec<f64>> = None;
    for elements in [20usize, 40, 80] {
        let rotor = uniform(l, od, elements, true, true);
        assert!((rotor.elements()[0].kappa() - kappa).abs() < 1e-14);
        assert!(matches!(
            rotor.elements()[0].shear_coefficient,
            ShearCoefficient::Cowper
        ));
        let w = frequencies(&rotor, &plane_dofs(elements + 1, &[0, 4 * elements]));
        let mut errors = Vec::new();
        for n in 1..=3 {
            let exact = timoshenko_pinned(l, od, kappa, n);
            let euler = (n as f64 * PI / l).powi(2) * (E * i / (RHO * a)).sqrt();
            assert!(exact < 0.95 * euler, "the case must be shear-sensitive");
            assert!(w[n - 1] > exact, "mode {n} below the Timoshenko value");
            errors.push(rel(w[n - 1], exact));
        }
        assert!(
            errors[0] < 1e-4 * (20.0 / elements as f64).powi(2),
            "{elements}: {errors:?}"
        );
        if let Some(prev) = &previous {
            for n in 0..3 {
                let ratio = prev[n] / errors[n];
                assert!((3.8..4.2).contains(&ratio), "mode {}: ratio {ratio}", n + 1);
            }
        }
        previous = Some(errors);
    }
}

fn closest_mode(modes: &[rotorgen::analysis::Mode], w: f64) -> &rotorgen::analysis::Mode {
    modes
        .iter()
        .min_by(|a, b| {
            (a.damped_natural_frequency_rad_s - w)
                .abs()
                .total_cmp(&(b.damped_natural_frequency_rad_s - w).abs())
        })
        .unwrap()
}

#[test]
fn spinning_free_free_shaft_splits_its_conical_mode() {
    // A rigid free-free cylinder spinning at Ω: the conical mode splits into backward
    // precession at 0 and forward nutation at Ω Ip/It, with Ip = 2ρIL and
    // It = ρIL + ρAL³/12 about the centre. The elements represent the rigid tilt exactly; the
    // flexible shaft's bending modes (above 6e4 rad/s here) shift it by O((ω/ω_bend)²).
    let (l, od) = (0.3, 0.2);
    let (a, i) = section(od);
    let ip = 2.0 * RHO * i * l;
    let it = RHO * i * l + RHO * a * l.powi(3) / 12.0;
    let rotor = uniform(l, od, 6, true, true);
    let deviation = |spin: f64| {
        let nutation = spin * ip / it;
        let modal = modal_analysis(&rotor, spin).unwrap();
        let mode = closest_mode(&modal.modes, nutation);
        assert_eq!(
            mode.whirl.direction,
            WhirlDirection::Forward,
            "at {spin} rad/s"
        );
        (mode.damped_natural_frequency_rad_s - nutation) / nutation
    };
    let (slow, fast) = (deviation(200.0), deviation(2000.0));
    assert!(slow.abs() < 1e-5, "nutation off by {slow} at 200 rad/s");
    // The deviation is the bending coupling: it scales as Ω².
    let ratio = fast / slow;
    assert!(
        (95.0..105.0).contains(&ratio),
        "deviation ratio {ratio} for 10× the speed"
    );
    // At rest the conical mode is at zero: nothing near the nutation frequency.
    let rest = modal_analysis(&rotor, 0.0).unwrap();
    let nutation = 2000.0 * ip / it;
    assert!(
        rest.modes
            .iter()
            .all(|m| rel(m.damped_natural_frequency_rad_s, nutation) > 0.5)
    );
}

#[test]
fn spinning_pinned_rayleigh_shaft_splits_forward_and_backward() {
    // Rayleigh shaft (rotary inertia and gyroscopics, no shear), simply supported, mode
    // sin(kz): (ρA + ρIk²) ω² ∓ 2ρIk²Ω ω − EIk⁴ = 0, forward (+) above backward.
    let (l, od, spin) = (0.5, 0.08, 3000.0);
    let (a, i) = section(od);
    let elements = 24;
    let rotor = uniform(l, od, elements, false, true);
    let mats = rotor.matrices_at(spin).unwrap();
    let fixed = [0, 1, 4 * elements, 4 * elements + 1];
    let keep: Vec<usize> = (0..mats.ndof()).filter(|i| !fixed.contains(i)).collect();
    let reduced = SystemMatrices {
        mass: sub(&mats.mass, &keep),
        damping: sub(&mats.damping, &keep),
        gyroscopic: sub(&mats.gyroscopic, &keep),
        stiffness: sub(&mats.stiffness, &keep),
    };
    // A quarter-span node's x, y in the reduced numbering (mode 2 has a node at mid span).
    let mid = elements / 4;
    let pos = |dof: usize| keep.iter().position(|&k| k == dof).unwrap();
    let station = Station {
        name: "mid".into(),
        x: pos(4 * mid),
        y: pos(4 * mid + 1),
        position: None,
    };
    let modal = modal_from_matrices(&reduced, spin, &[station]).unwrap();
    for n in 1..=2 {
        let k = n as f64 * PI / l;
        let (qa, qb, qc) = (
            RHO * a + RHO * i * k * k,
            2.0 * RHO * i * k * k * spin,
            E * i * k.powi(4),
        );
        let forward = (qb + (qb * qb + 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        let backward = (-qb + (qb * qb + 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        assert!(
            forward - backward > 1e-3 * forward,
            "the split must be visible"
        );
        for (w, dir) in [
            (forward, WhirlDirection::Forward),
            (backward, WhirlDirection::Backward),
        ] {
            let mode = closest_mode(&modal.modes, w);
            let err = rel(mode.damped_natural_frequency_rad_s, w);
            assert!(
                err < 1e-5,
                "mode {n} {dir:?}: {} vs {w}",
                mode.damped_natural_frequency_rad_s
            );
            assert_eq!(mode.whirl.direction, dir, "mode {n} at {w}");
        }
    }
}

#[test]
fn a_tube_plus_a_mass_only_sleeve_is_one_element_with_summed_properties() {
    // Tube (ρ, E) od 0.06 id 0.03 plus a sleeve od 0.08 id 0.06 with E = 0 (mass only) on
    // the same nodes, against one element od 0.08 id 0.03 with the tube's EI and the summed
    // ρA and ρI (same ρ): E' = E I_tube / I_total. Euler–Bernoulli, so the sections' Φ agree.
    let (od_t, id_t, od_s) = (0.06, 0.03, 0.08);
    let i_of = |od: f64, id: f64| PI * (od.powi(4) - id.powi(4)) / 64.0;
    let e_equiv = E * i_of(od_t, id_t) / i_of(od_s, id_t);
    let layered = Rotor::builder()
        .material(MaterialSpec::with_poisson("steel", RHO, E, NU))
        .material(MaterialSpec::with_shear_modulus("sleeve", RHO, 0.0, 1.0e9))
        .shaft(ShaftSpec::new(0, 0.15, od_t, id_t, "steel").euler_bernoulli())
        .shaft(ShaftSpec::new(0, 0.15, od_s, od_t, "sleeve").euler_bernoulli())
        .shaft(ShaftSpec::new(1, 0.2, od_t, id_t, "steel").euler_bernoulli())
        .build()
        .unwrap();
    let single = Rotor::builder()
        .material(MaterialSpec::with_poisson("steel", RHO, E, NU))
        .material(MaterialSpec::with_poisson("equivalent", RHO, e_equiv, NU))
        .shaft(ShaftSpec::new(0, 0.15, od_s, id_t, "equivalent").euler_bernoulli())
        .shaft(ShaftSpec::new(1, 0.2, od_t, id_t, "steel").euler_bernoulli())
        .build()
        .unwrap();
    let (a, b) = (layered.shaft_matrices(), single.shaft_matrices());
    for (name, x, y) in [
        ("M", &a.mass, &b.mass),
        ("G", &a.gyroscopic, &b.gyroscopic),
        ("K", &a.stiffness, &b.stiffness),
    ] {
        let scale = y.amax();
        assert!(scale > 0.0);
        let diff = (x - y).amax();
        assert!(
            diff <= 1e-12 * scale,
            "{name}: max difference {diff} of {scale}"
        );
    }
    // The sleeve does add mass: without it M differs.
    let bare = Rotor::builder()
        .material(MaterialSpec::with_poisson("steel", RHO, E, NU))
        .shaft(ShaftSpec::new(0, 0.15, od_t, id_t, "steel").euler_bernoulli())
        .shaft(ShaftSpec::new(1, 0.2, od_t, id_t, "steel").euler_bernoulli())
        .build()
        .unwrap();
    let bare = bare.shaft_matrices();
    assert!((&bare.mass - &a.mass).amax() > 0.1);
    assert_eq!(bare.stiffness, a.stiffness);
}
