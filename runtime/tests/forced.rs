//! Unbalance response, orbits, peaks (API 684) and time response.

mod common;

use approx::assert_relative_eq;
use common::{EightDof, internally_damped_jeffcott, jeffcott};
use nalgebra::DMatrix;
use num_complex::Complex64;
use rotorgen::DynMatrices;
use rotorgen::analysis::*;

fn doc_forcing() -> Forcing {
    Forcing::model_doc(1.0e-4, 5.0e-5, 0.05, 90.0)
}

#[test]
fn jeffcott_unbalance_response_is_analytic() {
    let (m, k, c, u) = (2.0, 800.0, 4.0, 1e-3);
    let model = jeffcott(m, k, c);
    let forcing = Forcing::new(vec![RotatingLoad::unbalance("x", "y", u, 30.0)]);
    let speeds = SpeedRange::new(1.0, 60.0, 60).speeds().unwrap();
    let r = unbalance_response(&model, &forcing, &speeds).unwrap();
    for (k_, &w) in speeds.iter().enumerate() {
        let qx = Complex64::from_polar(u * w * w, 30f64.to_radians())
            / Complex64::new(k - m * w * w, c * w);
        let qy = -Complex64::i() * qx;
        assert_relative_eq!(r.dofs[0].amplitude[k_], qx.norm(), max_relative = 1e-12);
        assert!((r.dofs[0].phase_deg[k_] - qx.arg().to_degrees()).abs() < 1e-9);
        assert!((r.complex[k_][1] - qy).norm() <= 1e-12 * qy.norm());
        // A circular forward orbit: both axes |Q|.
        let o = r.stations[0].orbits[k_];
        assert_eq!(o.direction, WhirlDirection::Forward);
        assert_relative_eq!(o.semi_major, qx.norm(), max_relative = 1e-12);
        assert_relative_eq!(o.semi_minor, o.semi_major, max_relative = 1e-12);
    }
}

#[test]
fn eight_dof_response_solves_the_dynamic_stiffness_system() {
    let model = EightDof::default();
    let s = model.system();
    let speeds = SpeedRange::rpm(100.0, 30_000.0, 31).speeds().unwrap();
    let r = unbalance_response(&model, &doc_forcing(), &speeds).unwrap();
    for (k, &w) in speeds.iter().enumerate() {
        // The model doc's F, written out independently.
        let (u, ud, l, phi) = (1.0e-4, 5.0e-5, 0.05, 90f64.to_radians());
        let e = Complex64::from_polar(1.0, phi);
        let i = Complex64::i();
        let mut f = vec![Complex64::default(); 8];
        f[2] = Complex64::new(u, 0.0) * w * w;
        f[3] = -i * u * w * w;
        f[4] = i * l * ud * e * w * w;
        f[5] = l * ud * e * w * w;
        let d = DMatrix::<Complex64>::from_fn(8, 8, |a, b| {
            Complex64::new(
                s.stiffness[(a, b)] - w * w * s.mass[(a, b)],
                w * (s.damping[(a, b)] + w * s.gyroscopic[(a, b)]),
            )
        });
        let q = nalgebra::DVector::from_vec(r.complex[k].clone());
        let res = &d * &q - nalgebra::DVector::from_vec(f.clone());
        assert!(res.norm() <= 1e-12 * d.norm() * q.norm(), "at {w} rad/s");
        let fv = forcing_vector(&model, &doc_forcing(), w).unwrap();
        for (a, b) in fv.iter().zip(&f) {
            assert!((a - b).norm() <= 1e-15 * b.norm().max(1e-30));
        }
    }
}

#[test]
fn orbit_ellipses_of_simple_motions() {
    let i = Complex64::i();
    // x = 2 cos θ, y = sin θ: forward, major along x.
    let o = OrbitEllipse::from_amplitudes(Complex64::new(2.0, 0.0), -i);
    assert_eq!(o.direction, WhirlDirection::Forward);
    assert_relative_eq!(o.semi_major, 2.0, max_relative = 1e-14);
    assert_relative_eq!(o.semi_minor, 1.0, max_relative = 1e-14);
    assert!(o.inclination_deg.abs() < 1e-12);
    // x = cos θ, y = −3 sin θ: backward, major along y.
    let o = OrbitEllipse::from_amplitudes(Complex64::new(1.0, 0.0), 3.0 * i);
    assert_eq!(o.direction, WhirlDirection::Backward);
    assert_relative_eq!(o.semi_major, 3.0, max_relative = 1e-14);
    assert!((o.inclination_deg.abs() - 90.0).abs() < 1e-9);
    // x = y = cos θ: a line at 45°.
    let o = OrbitEllipse::from_amplitudes(Complex64::new(1.0, 0.0), Complex64::new(1.0, 0.0));
    assert_eq!(o.direction, WhirlDirection::Planar);
    assert_relative_eq!(o.semi_major, 2f64.sqrt(), max_relative = 1e-14);
    assert!(o.semi_minor < 1e-14);
    assert!((o.inclination_deg - 45.0).abs() < 1e-9);
}

#[test]
fn peak_and_half_power_amplification_factor_of_a_jeffcott_rotor() {
    let (m, k, c, u): (f64, f64, f64, f64) = (2.0, 800.0, 1.6, 1e-3); // ζ = 0.02
    let model = jeffcott(m, k, c);
    let forcing = Forcing::new(vec![RotatingLoad::unbalance("x", "y", u, 0.0)]);
    let speeds = SpeedRange::new(5.0, 40.0, 141).speeds().unwrap();
    let r = unbalance_response(&model, &forcing, &speeds).unwrap();
    let options = PeakOptions {
        dofs: Some(vec!["x".into()]),
        operating_range_rad_s: Some((24.0, 30.0)),
        ..PeakOptions::default()
    };
    let peaks = find_peaks(&model, &forcing, &r, &options).unwrap();
    assert_eq!(peaks.len(), 1);
    let p = &peaks[0];
    // Independent: |Q|(Ω) = uΩ²/|k − mΩ² + icΩ|, peak at ω_n/√(1 − 2ζ²).
    let amp = |w: f64| u * w * w / Complex64::new(k - m * w * w, c * w).norm();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wn = (k / m).sqrt();
    let wpeak = wn / (1.0 - 2.0 * zeta * zeta).sqrt();
    assert_relative_eq!(p.speed_rad_s, wpeak, max_relative = 1e-6);
    assert_relative_eq!(p.amplitude, amp(wpeak), max_relative = 1e-9);
    let level = amp(wpeak) / 2f64.sqrt();
    let bisect = |mut lo: f64, mut hi: f64, rising: bool| {
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if (amp(mid) < level) == rising {
                lo = mid
            } else {
                hi = mid
            }
        }
        0.5 * (lo + hi)
    };
    let n1 = bisect(5.0, wpeak, true);
    let n2 = bisect(wpeak, 40.0, false);
    let af = p.amplification_factor.unwrap();
    assert_relative_eq!(af, wpeak / (n2 - n1), max_relative = 1e-6);
    assert!(
        (af - 1.0 / (2.0 * zeta)).abs() < 0.05 * af,
        "AF {af} ≈ 1/2ζ"
    );
    let (h1, h2) = p.half_power_rpm.unwrap();
    assert_relative_eq!(h1, rad_s_to_rpm(n1), max_relative = 1e-6);
    assert_relative_eq!(h2, rad_s_to_rpm(n2), max_relative = 1e-6);
    // Peak at 20 rad/s below the 24–30 rad/s range: SM = 100(24 − Nc)/24.
    let sm = p.separation_margin.unwrap();
    assert_eq!(sm.side, RangeSide::Below);
    assert_relative_eq!(
        sm.actual_percent,
        100.0 * (24.0 - wpeak) / 24.0,
        max_relative = 1e-6
    );
    // API 617: below the range, min(16, 17(1 − 1/(AF − 1.5))) %.
    assert_relative_eq!(
        sm.required_percent,
        (17.0 * (1.0 - 1.0 / (af - 1.5))).min(16.0),
        max_relative = 1e-12
    );
    assert!(sm.required);
    assert_eq!(p.separation_margin_required, Some(sm.required_percent));
    assert!(!p.critically_damped);
    assert_eq!(sm.meets, sm.actual_percent >= sm.required_percent);
}

#[test]
fn api_617_separation_margin_rules() {
    // Values typed by hand from API 617 (7th/8th ed.): SM = 17(1 − 1/(AF − 1.5)) below
    // (at most 16 %), 10 + 17(1 − 1/(AF − 1.5)) above (at most 26 %), none for AF < 2.5.
    assert_eq!(
        required_separation_margin(Some(2.0), RangeSide::Below),
        None
    );
    assert_eq!(
        required_separation_margin(Some(2.49), RangeSide::Above),
        None
    );
    assert_eq!(required_separation_margin(None, RangeSide::Above), None);
    assert_relative_eq!(
        required_separation_margin(Some(3.0), RangeSide::Below).unwrap(),
        17.0 / 3.0,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        required_separation_margin(Some(3.0), RangeSide::Above).unwrap(),
        10.0 + 17.0 / 3.0,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        required_separation_margin(Some(10.0), RangeSide::Below).unwrap(),
        15.0,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        required_separation_margin(Some(10.0), RangeSide::Above).unwrap(),
        25.0,
        max_relative = 1e-12
    );
    assert_eq!(
        required_separation_margin(Some(100.0), RangeSide::Below),
        Some(16.0)
    );
    assert_eq!(
        required_separation_margin(Some(f64::INFINITY), RangeSide::Above),
        Some(26.0)
    );
    let sm = separation_margin(1100.0, (500.0, 1000.0), Some(5.0));
    assert_eq!(sm.side, RangeSide::Above);
    assert_relative_eq!(sm.actual_percent, 10.0);
    assert!(!sm.meets);
    let inside = separation_margin(600.0, (500.0, 1000.0), Some(5.0));
    assert_eq!(inside.side, RangeSide::Inside);
    assert_relative_eq!(inside.actual_percent, -20.0);
    assert!(!inside.meets);
    // Critically damped: no margin required, even inside the range.
    let damped = separation_margin(600.0, (500.0, 1000.0), Some(1.2));
    assert!(damped.meets && !damped.required);
    assert_eq!(damped.required_percent, 0.0);
}

/// A Jeffcott rotor with ζ = 0.4: the unbalance response rises to 1.36 u/m and settles on
/// u/m above the peak, never below peak/√2 = 0.96 u/m: no upper half-power point.
#[test]
fn a_peak_without_half_power_points_is_critically_damped_and_needs_no_margin() {
    let (m, k, u): (f64, f64, f64) = (2.0, 800.0, 1e-3);
    let c = 0.4 * 2.0 * (k * m).sqrt();
    let model = jeffcott(m, k, c);
    let forcing = Forcing::new(vec![RotatingLoad::unbalance("x", "y", u, 0.0)]);
    let speeds = SpeedRange::new(5.0, 40.0, 141).speeds().unwrap();
    let r = unbalance_response(&model, &forcing, &speeds).unwrap();
    let wpeak = 20.0f64 / (1.0f64 - 2.0 * 0.16).sqrt();
    let options = PeakOptions {
        dofs: Some(vec!["x".into()]),
        // Just above the peak: a margin of a few percent, far below 26 %.
        operating_range_rad_s: Some((wpeak / 1.05, wpeak / 1.02)),
        ..PeakOptions::default()
    };
    let peaks = find_peaks(&model, &forcing, &r, &options).unwrap();
    assert_eq!(peaks.len(), 1);
    let p = &peaks[0];
    assert_relative_eq!(p.speed_rad_s, wpeak, max_relative = 1e-6);
    assert_eq!(p.amplification_factor, None);
    assert!(p.critically_damped);
    assert!(
        p.amplification_factor_note
            .as_deref()
            .is_some_and(|n| n.contains("above the peak")),
        "{:?}",
        p.amplification_factor_note
    );
    let sm = p.separation_margin.unwrap();
    assert_eq!(sm.side, RangeSide::Above);
    assert!(sm.actual_percent < 5.0);
    assert!(sm.meets && !sm.required);
    assert_eq!(p.separation_margin_required, None);
    assert!(
        p.separation_margin_reason
            .as_deref()
            .is_some_and(|r| r.contains("critically damped"))
    );
}

/// A peak whose upper half-power point lies beyond the last sweep speed: found by exact
/// evaluations past the sweep, the same AF as with a wider sweep.
#[test]
fn half_power_points_beyond_the_sweep_are_found() {
    let (m, k, c, u): (f64, f64, f64, f64) = (2.0, 800.0, 1.6, 1e-3);
    let model = jeffcott(m, k, c);
    let forcing = Forcing::new(vec![RotatingLoad::unbalance("x", "y", u, 0.0)]);
    let options = PeakOptions {
        dofs: Some(vec!["x".into()]),
        ..PeakOptions::default()
    };
    let af = |lo: f64, hi: f64, n: usize| {
        let speeds = SpeedRange::new(lo, hi, n).speeds().unwrap();
        let r = unbalance_response(&model, &forcing, &speeds).unwrap();
        let p = find_peaks(&model, &forcing, &r, &options).unwrap();
        p[0].amplification_factor.unwrap()
    };
    let wide = af(5.0, 40.0, 141);
    // The peak is at 20.008 rad/s, the upper half-power speed near 20.4.
    let narrow = af(19.0, 20.1, 12);
    assert_relative_eq!(narrow, wide, max_relative = 1e-6);
}

/// An undamped Jeffcott rotor whose natural frequency (400 rad/s, k − mΩ² = 0 exactly) is a
/// sweep speed: that speed is reported as a resonance and the sweep goes on.
#[test]
fn an_undamped_rotor_reports_a_resonance_met_exactly_and_goes_on() {
    let (m, k, u) = (1.0, 160_000.0, 1e-4);
    let model = jeffcott(m, k, 0.0);
    let forcing = Forcing::new(vec![RotatingLoad::unbalance("x", "y", u, 0.0)]);
    let speeds: Vec<f64> = (1..=8).map(|i| 100.0 * i as f64).collect();
    let r = unbalance_response(&model, &forcing, &speeds).unwrap();
    assert_eq!(r.resonance_speeds_rad_s, vec![400.0]);
    assert_relative_eq!(r.resonance_speeds_rpm[0], rad_s_to_rpm(400.0));
    assert_eq!(r.speeds_rad_s.len(), 7);
    assert!(!r.speeds_rad_s.contains(&400.0));
    for (j, &w) in r.speeds_rad_s.iter().enumerate() {
        let exact = u * w * w / (k - m * w * w).abs();
        assert_relative_eq!(r.dofs[0].amplitude[j], exact, max_relative = 1e-12);
    }
    let peaks = find_peaks(
        &model,
        &forcing,
        &r,
        &PeakOptions {
            dofs: Some(vec!["x".into()]),
            operating_range_rad_s: Some((600.0, 800.0)),
            ..PeakOptions::default()
        },
    )
    .unwrap();
    assert_eq!(peaks.len(), 1);
    let p = &peaks[0];
    assert!(p.resonance && !p.critically_damped);
    assert_eq!(p.speed_rad_s, 400.0);
    assert!(p.amplitude.is_infinite());
    // Unbounded: the API 617 limit below the range, 16 %.
    assert_eq!(p.separation_margin_required, Some(16.0));
}

/// A resonance met to rounding (k = m Ω² in floating point, not exactly): also a resonance.
#[test]
fn a_resonance_met_to_rounding_is_a_resonance() {
    let w = 412.07;
    let (m, u) = (3.3, 1e-4);
    let model = jeffcott(m, m * w * w, 0.0);
    let forcing = Forcing::new(vec![RotatingLoad::unbalance("x", "y", u, 0.0)]);
    let r = unbalance_response(&model, &forcing, &[300.0, w, 500.0]).unwrap();
    assert_eq!(r.resonance_speeds_rad_s, vec![w]);
}

/// diag(1e16, 1e16, 1, 1) as the dynamic stiffness (M = 0 at rest, no damping): exactly
/// solvable, whatever the spread of its entries.
#[test]
fn a_scaled_diagonal_dynamic_stiffness_solves_exactly() {
    let names: Vec<String> = ["x1", "y1", "x2", "y2"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let k = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![1e16, 1e16, 1.0, 1.0]));
    let model = MatrixModel::new(
        names,
        DMatrix::identity(4, 4),
        DMatrix::zeros(4, 4),
        DMatrix::zeros(4, 4),
        k,
    )
    .unwrap();
    let load = |a: &str, b: &str, f: f64| RotatingLoad {
        dof_a: a.into(),
        dof_b: b.into(),
        magnitude: f,
        phase_deg: 0.0,
        scaling: LoadScaling::Constant,
    };
    let forcing = Forcing::new(vec![load("x1", "y1", 3e16), load("x2", "y2", 2.0)]);
    let r = unbalance_response(&model, &forcing, &[0.0]).unwrap();
    assert!(r.resonance_speeds_rad_s.is_empty());
    for (i, expected) in [3.0, 3.0, 2.0, 2.0].into_iter().enumerate() {
        assert_relative_eq!(r.dofs[i].amplitude[0], expected, max_relative = 1e-15);
    }
}

/// A free-free rotor (K = 0) with an unbalance: at 0 rpm the load is zero and so is the
/// response; above, |Q| = u/m.
#[test]
fn a_free_free_rotor_with_speed_squared_loads_has_zero_response_at_rest() {
    let eye = DMatrix::<f64>::identity(2, 2);
    let model = MatrixModel::new(
        vec!["x".into(), "y".into()],
        &eye * 2.0,
        DMatrix::zeros(2, 2),
        DMatrix::zeros(2, 2),
        DMatrix::zeros(2, 2),
    )
    .unwrap();
    let forcing = Forcing::new(vec![RotatingLoad::unbalance("x", "y", 1e-3, 0.0)]);
    let r = unbalance_response(&model, &forcing, &[0.0, 10.0, 100.0]).unwrap();
    assert!(r.resonance_speeds_rad_s.is_empty());
    assert_eq!(r.dofs[0].amplitude[0], 0.0);
    assert_relative_eq!(r.dofs[0].amplitude[1], 0.5e-3, max_relative = 1e-14);
    assert_relative_eq!(r.dofs[0].amplitude[2], 0.5e-3, max_relative = 1e-14);
}

#[test]
fn peaks_above_the_stability_onset_get_no_margin_verdict() {
    let (m, k, c, u): (f64, f64, f64, f64) = (2.0, 800.0, 1.6, 1e-3);
    let model = jeffcott(m, k, c);
    let forcing = Forcing::new(vec![RotatingLoad::unbalance("x", "y", u, 0.0)]);
    let speeds = SpeedRange::new(5.0, 40.0, 141).speeds().unwrap();
    let r = unbalance_response(&model, &forcing, &speeds).unwrap();
    let options = |onset: Option<f64>| PeakOptions {
        dofs: Some(vec!["x".into()]),
        operating_range_rad_s: Some((30.0, 35.0)),
        stability_onset_rad_s: onset,
        ..PeakOptions::default()
    };
    let stable = &find_peaks(&model, &forcing, &r, &options(None)).unwrap()[0];
    assert!(stable.separation_margin.unwrap().meets && !stable.above_stability_onset);
    let unstable = &find_peaks(&model, &forcing, &r, &options(Some(15.0))).unwrap()[0];
    assert!(unstable.above_stability_onset);
    assert!(!unstable.separation_margin.unwrap().meets);
    assert_eq!(unstable.separation_margin_required, None);
    assert!(
        unstable
            .separation_margin_reason
            .as_deref()
            .is_some_and(|r| r.contains("stability onset"))
    );
    // An onset above the peak changes nothing.
    let below = &find_peaks(&model, &forcing, &r, &options(Some(25.0))).unwrap()[0];
    assert_eq!(below, stable);
}

#[test]
fn eight_dof_peaks_match_its_critical_speeds() {
    let model = EightDof::default();
    let speeds = SpeedRange::rpm(100.0, 30_000.0, 301).speeds().unwrap();
    let forcing = doc_forcing();
    let r = unbalance_response(&model, &forcing, &speeds).unwrap();
    let peaks = find_peaks(
        &model,
        &forcing,
        &r,
        &PeakOptions {
            dofs: Some(vec!["x2".into()]),
            ..Default::default()
        },
    )
    .unwrap();
    assert!(!peaks.is_empty());
    let d = campbell(&model, &speeds).unwrap();
    let crit = critical_speeds(&model, &d, &[1.0]).unwrap();
    // The lightly damped first peak sits near a 1X critical speed.
    let first = &peaks[0];
    let nearest = crit
        .iter()
        .map(|c| (c.speed_rpm - first.speed_rpm).abs())
        .fold(f64::INFINITY, f64::min);
    assert!(
        nearest < 0.05 * first.speed_rpm,
        "peak {} rpm, criticals {:?}",
        first.speed_rpm,
        crit.iter().map(|c| c.speed_rpm).collect::<Vec<_>>()
    );
    assert!(first.amplification_factor.unwrap() > 2.5);
}

#[test]
fn time_response_started_on_the_steady_state_stays_there() {
    let model = EightDof::default();
    let spin = rpm_to_rad_s(10_000.0);
    let forcing = doc_forcing();
    let (q0, v0) = steady_state_initial_conditions(&model, &forcing, spin).unwrap();
    let h = 2.0e-5;
    let steps = 3000;
    let opts = TimeResponseOptions {
        speed_rad_s: spin,
        time_step: h,
        steps,
        initial_displacement: Some(q0),
        initial_velocity: Some(v0),
    };
    let tr = time_response(&model, Some(&forcing), &opts).unwrap();
    let r = unbalance_response(&model, &forcing, &[spin]).unwrap();
    let q = &r.complex[0];
    let scale = q.iter().map(|c| c.norm()).fold(0.0, f64::max);
    let mut worst: f64 = 0.0;
    for (k, &t) in tr.times.iter().enumerate() {
        for (i, qi) in q.iter().enumerate() {
            let exact = (qi * Complex64::from_polar(1.0, spin * t)).re;
            worst = worst.max((tr.displacements[i][k] - exact).abs());
        }
    }
    assert!(
        worst <= 1e-8 * scale,
        "relative deviation {}",
        worst / scale
    );
}

#[test]
fn unstable_envelope_grows_at_the_largest_real_part() {
    let model = internally_damped_jeffcott(1.0, 1.0e4, 1.0, 5.0, 400.0);
    let spin = 200.0; // above the 120 rad/s threshold
    let sigma = modal_analysis(&model, spin).unwrap().max_real_part;
    assert!(sigma > 0.0);
    let h = 1e-3;
    let steps = 4000;
    let opts = TimeResponseOptions {
        speed_rad_s: spin,
        time_step: h,
        steps,
        initial_displacement: Some(vec![1e-6, 0.0]),
        initial_velocity: None,
    };
    let tr = time_response(&model, None, &opts).unwrap();
    // Radius of the (forward, circular) whirl over the last half: ln r = σ t + const.
    let (mut sx, mut sy, mut sxx, mut sxy, mut n) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for k in steps / 2..=steps {
        let r = (tr.displacements[0][k].powi(2) + tr.displacements[1][k].powi(2)).sqrt();
        let (x, y) = (tr.times[k], r.ln());
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        n += 1.0;
    }
    let slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    assert_relative_eq!(slope, sigma, max_relative = 1e-3);
}

#[test]
fn free_vibration_of_a_damped_jeffcott_is_exact() {
    let (m, k, c): (f64, f64, f64) = (2.0, 800.0, 4.0);
    let model = jeffcott(m, k, c);
    let opts = TimeResponseOptions {
        speed_rad_s: 0.0,
        time_step: 0.013,
        steps: 200,
        initial_displacement: Some(vec![1.0, 0.0]),
        initial_velocity: None,
    };
    let tr = time_response(&model, None, &opts).unwrap();
    let (s, wd) = (-c / (2.0 * m), (k / m - (c / (2.0 * m)).powi(2)).sqrt());
    for (k_, &t) in tr.times.iter().enumerate() {
        let exact = (s * t).exp() * ((wd * t).cos() - s / wd * (wd * t).sin());
        assert!((tr.displacements[0][k_] - exact).abs() < 1e-11);
    }
    let _ = model.dof_names();
}
