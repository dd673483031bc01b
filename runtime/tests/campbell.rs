//! Campbell diagrams, mode tracking, critical speeds and stability onset.

mod common;

use approx::assert_relative_eq;
use common::{EightDof, disk_and_jeffcott, internally_damped_jeffcott, jeffcott};
use nalgebra::DMatrix;
use rotorgen::DynMatrices;
use rotorgen::analysis::*;

#[test]
fn campbell_matches_pointwise_modal_analyses() {
    let model = EightDof::default();
    let speeds = SpeedRange::rpm(0.0, 30_000.0, 31).speeds().unwrap();
    let d = campbell(&model, &speeds).unwrap();
    assert_eq!(d.speeds_rpm.len(), 31);
    assert_eq!(d.tracks.len(), 8);
    for (k, &s) in speeds.iter().enumerate() {
        let m = modal_analysis(&model, s).unwrap();
        assert_eq!(m, d.modal[k]);
        assert_eq!(d.max_real_part[k], m.max_real_part);
    }
    for t in &d.tracks {
        assert_eq!(t.points.len(), 31, "every mode exists at every speed");
        for p in &t.points {
            let mode = &d.modal[p.speed_index].modes[p.mode_index];
            assert_eq!(p.frequency_hz, mode.damped_natural_frequency_hz);
            assert_eq!(p.log_dec, mode.log_dec);
        }
    }
}

#[test]
fn tracking_follows_modes_through_a_crossing() {
    let model = disk_and_jeffcott();
    // From 10 rad/s: at rest the two tilt modes are one double eigenvalue, whose shapes are any
    // combination of forward and backward whirl.
    let speeds = SpeedRange::new(10.0, 3000.0, 301).speeds().unwrap();
    let d = campbell(&model, &speeds).unwrap();
    assert_eq!(d.tracks.len(), 4);
    let mut rising = 0;
    let mut falling = 0;
    let mut flat = 0;
    for t in &d.tracks {
        assert_eq!(t.points.len(), 301);
        let f: Vec<f64> = t.points.iter().map(|p| p.frequency_rad_s).collect();
        let steps: Vec<f64> = f.windows(2).map(|w| w[1] - w[0]).collect();
        if steps.iter().all(|&s| s > 0.0) {
            rising += 1;
        } else if steps.iter().all(|&s| s < 0.0) {
            falling += 1;
        } else if (f[300] - f[0]).abs() < 1e-6 * f[0] {
            flat += 1;
        }
        let low: Vec<(usize, f64)> = t
            .points
            .iter()
            .filter(|p| p.mac <= 0.99)
            .map(|p| (p.speed_index, p.mac))
            .collect();
        assert!(low.is_empty(), "track {} loses its mode: {low:?}", t.id);
    }
    // Forward tilt rises, backward tilt falls through the lower Jeffcott frequency (316 rad/s).
    assert_eq!((rising, falling, flat), (1, 1, 2));
    // Sorting by frequency would have swapped curves: check the falling track crosses them.
    let falling_track = d
        .tracks
        .iter()
        .find(|t| t.points[300].frequency_rad_s < t.points[0].frequency_rad_s)
        .unwrap();
    assert!(
        falling_track.points[0].frequency_rad_s > 320.0
            && falling_track.points[300].frequency_rad_s < 300.0
    );
    assert_eq!(
        falling_track.dominant_whirl(),
        WhirlDirection::None,
        "tilt coordinates are no x–y station"
    );
}

#[test]
fn critical_speeds_of_a_rigid_disk_are_analytic() {
    // Backward tilt mode meets 1X at Ω² = k/(IT + IP); with IT > IP the forward one at k/(IT − IP).
    let (k, ip) = (2.0e4, 0.3375);
    for it in [0.16875, 0.5] {
        let mut g = DMatrix::zeros(2, 2);
        g[(0, 1)] = ip;
        g[(1, 0)] = -ip;
        let eye = DMatrix::<f64>::identity(2, 2);
        let model = MatrixModel::new(
            common::names(&["theta_x", "theta_y"]),
            &eye * it,
            DMatrix::zeros(2, 2),
            g,
            &eye * k,
        )
        .unwrap();
        let speeds = SpeedRange::new(0.0, 800.0, 41).speeds().unwrap();
        let d = campbell(&model, &speeds).unwrap();
        let crit = critical_speeds(&model, &d, &[1.0]).unwrap();
        let mut expected = vec![(k / (it + ip)).sqrt()];
        if it > ip {
            expected.push((k / (it - ip)).sqrt());
        }
        expected.retain(|&s| s < 800.0);
        expected.sort_by(f64::total_cmp);
        assert_eq!(crit.len(), expected.len(), "{crit:?}");
        for (c, e) in crit.iter().zip(&expected) {
            assert_relative_eq!(c.speed_rad_s, *e, max_relative = 1e-6);
            assert_relative_eq!(
                c.frequency_hz * std::f64::consts::TAU,
                c.speed_rad_s,
                max_relative = 1e-6
            );
        }
    }
}

#[test]
fn jeffcott_critical_speed_is_the_damped_frequency() {
    let (m, k, c) = (2.0, 800.0, 4.0);
    let model = jeffcott(m, k, c);
    let d = campbell(&model, &SpeedRange::new(0.0, 50.0, 11).speeds().unwrap()).unwrap();
    let crit = critical_speeds(&model, &d, &[1.0, 2.0]).unwrap();
    let wd = (k / m - (c / (2.0 * m)).powi(2)).sqrt();
    // Two (degenerate) modes, each crossing 1X at ω_d and 2X at ω_d/2.
    assert_eq!(crit.len(), 4);
    for c in &crit {
        assert_relative_eq!(c.speed_rad_s * c.harmonic, wd, max_relative = 1e-6);
    }
}

#[test]
fn eight_dof_critical_speeds_lie_on_the_excitation_lines() {
    let model = EightDof::default();
    let speeds = SpeedRange::rpm(0.0, 30_000.0, 61).speeds().unwrap();
    let d = campbell(&model, &speeds).unwrap();
    for h in [1.0, 2.0] {
        let crit = critical_speeds(&model, &d, &[h]).unwrap();
        assert!(!crit.is_empty());
        for c in &crit {
            // Independent check: the tracked mode at the reported speed has ω_d = nΩ.
            let m = modal_analysis(&model, c.speed_rad_s).unwrap();
            let hit = m.modes.iter().any(|mode| {
                (mode.damped_natural_frequency_rad_s - h * c.speed_rad_s).abs()
                    <= 1e-6 * h * c.speed_rad_s
            });
            assert!(hit, "no mode at {h}× {} rpm", c.speed_rpm);
            assert!(matches!(
                c.whirl,
                WhirlDirection::Forward
                    | WhirlDirection::Backward
                    | WhirlDirection::Mixed
                    | WhirlDirection::Planar
            ));
        }
    }
    // The first 1X critical speeds of the default model (rigid-bearing-like bounce modes).
    let crit = critical_speeds(&model, &d, &[1.0]).unwrap();
    assert!(
        crit[0].speed_rpm > 3000.0 && crit[0].speed_rpm < 4500.0,
        "{}",
        crit[0].speed_rpm
    );
}

#[test]
fn stability_onset_of_internal_damping_is_analytic() {
    let (m, k, cn, cr): (f64, f64, f64, f64) = (1.0, 1.0e4, 1.0, 5.0);
    let threshold = (k / m).sqrt() * (1.0 + cn / cr); // 120 rad/s
    let model = internally_damped_jeffcott(m, k, cn, cr, 400.0);
    let speeds = SpeedRange::new(0.0, 400.0, 41).speeds().unwrap();
    let d = campbell(&model, &speeds).unwrap();
    match stability_onset(&model, &d).unwrap() {
        StabilityOnset::Onset {
            speed_rad_s,
            speed_rpm,
            bracket_rpm,
            whirl,
            track,
            ..
        } => {
            assert!(
                (speed_rpm - rad_s_to_rpm(threshold)).abs() <= 0.01,
                "{speed_rpm} rpm"
            );
            assert!((speed_rad_s - threshold).abs() < 1e-3);
            assert!(bracket_rpm <= 0.01);
            assert_eq!(whirl, WhirlDirection::Forward);
            assert!(track.is_some());
        }
        other => panic!("expected an onset, got {other:?}"),
    }
    let above = campbell(&model, &SpeedRange::new(200.0, 400.0, 5).speeds().unwrap()).unwrap();
    assert!(matches!(
        stability_onset(&model, &above).unwrap(),
        StabilityOnset::UnstableAtStart { .. }
    ));
}

#[test]
fn default_eight_dof_is_stable_over_its_range() {
    let model = EightDof::default();
    let d = campbell(
        &model,
        &SpeedRange::rpm(0.0, 30_000.0, 31).speeds().unwrap(),
    )
    .unwrap();
    match stability_onset(&model, &d).unwrap() {
        StabilityOnset::Stable { max_real_part, .. } => assert!(max_real_part < 0.0),
        other => panic!("{other:?}"),
    }
}

/// Conservative gyroscopic rotors (the 8-DOF rotor without bearing damping or cross-coupling;
/// a 40-DOF beam rotor with symmetric stiffness and no damping): every eigenvalue is
/// imaginary, so they are marginally stable at every speed. Rounding leaves real parts of
/// about 1e-16 ‖A‖ of either sign; they must not read as instability.
#[test]
fn conservative_gyroscopic_rotors_are_marginally_stable_not_unstable() {
    let mut eight = EightDof::default();
    for b in [&mut eight.bearing1, &mut eight.bearing2] {
        b.kxy = 0.0;
        b.kyx = 0.0;
        b.cxx = 0.0;
        b.cxy = 0.0;
        b.cyx = 0.0;
        b.cyy = 0.0;
    }
    let beam = common::beam_model(10);
    let mats = beam.matrices_at(0.0).unwrap();
    let n = mats.ndof();
    let beam = MatrixModel::new(
        beam.dof_names(),
        mats.mass.clone(),
        DMatrix::zeros(n, n),
        mats.gyroscopic.clone(),
        (&mats.stiffness + mats.stiffness.transpose()) * 0.5,
    )
    .unwrap();
    let mut rounding_positive = 0;
    let models: [&dyn DynMatrices; 2] = [&eight, &beam];
    for model in models {
        let d = campbell(model, &SpeedRange::rpm(0.0, 30_000.0, 21).speeds().unwrap()).unwrap();
        for m in &d.modal {
            assert!(
                m.stable,
                "{} rpm: max Re λ = {:e}",
                m.speed_rpm, m.max_real_part
            );
            assert!(m.max_real_part.abs() <= m.marginal_tolerance);
            assert!(m.modes.iter().all(|mode| mode.stable));
            rounding_positive += usize::from(m.max_real_part > 0.0);
        }
        assert!(matches!(
            stability_onset(model, &d).unwrap(),
            StabilityOnset::Stable { .. }
        ));
    }
    // The case the tolerance is for does occur.
    assert!(rounding_positive > 0);
}
