//! Whirl labels: the planar band, and the circular modes of a repeated eigenvalue.

mod common;

use approx::assert_relative_eq;
use common::jeffcott;
use num_complex::Complex64;
use rotorgen::analysis::whirl::{
    MIXED_VOTE_FRACTION, PLANAR_TOLERANCE, classify, direction_of_ratio,
};
use rotorgen::analysis::*;

#[test]
fn a_small_whirl_ratio_is_planar_not_forward() {
    assert_eq!(direction_of_ratio(0.026), WhirlDirection::Planar);
    assert_eq!(direction_of_ratio(-0.026), WhirlDirection::Planar);
    assert_eq!(direction_of_ratio(0.5), WhirlDirection::Forward);
    assert_eq!(direction_of_ratio(-0.5), WhirlDirection::Backward);
    assert_eq!(PLANAR_TOLERANCE, 0.1);
}

/// An isotropic Jeffcott rotor at rest has each eigenvalue twice: the modes reported are the
/// backward and the forward circular ones (ratio ∓1), backward first, as once it spins.
#[test]
fn a_repeated_eigenvalue_gives_backward_and_forward_circular_modes() {
    for c in [0.0, 4.0] {
        let model = jeffcott(2.0, 800.0, c);
        let modal = modal_analysis(&model, 0.0).unwrap();
        assert_eq!(modal.modes.len(), 2);
        let (b, f) = (&modal.modes[0], &modal.modes[1]);
        assert_eq!(b.whirl.direction, WhirlDirection::Backward, "c = {c}");
        assert_eq!(f.whirl.direction, WhirlDirection::Forward, "c = {c}");
        assert_relative_eq!(b.whirl.ratio, -1.0, epsilon = 1e-9);
        assert_relative_eq!(f.whirl.ratio, 1.0, epsilon = 1e-9);
        // Still eigenvectors: (K + λC + λ²M) v = 0 to rounding.
        for mode in [b, f] {
            let l = mode.eigenvalue;
            for &v in &mode.shape {
                let r = (800.0 + l * c + l * l * 2.0) * v;
                assert!(r.norm() < 1e-9 * 800.0, "residual {r}");
            }
        }
    }
}

/// The critical speeds of the isotropic Jeffcott rotor: the same speed twice, one backward
/// and one forward (the 1X line excites the forward one).
#[test]
fn the_repeated_critical_speed_of_an_isotropic_rotor_is_labelled_backward_and_forward() {
    let model = jeffcott(10.0, 1e6, 100.0);
    let speeds = SpeedRange::rpm(0.0, 5000.0, 51).speeds().unwrap();
    let d = campbell(&model, &speeds).unwrap();
    let crit = critical_speeds(&model, &d, &[1.0]).unwrap();
    let mut whirls: Vec<WhirlDirection> = crit.iter().map(|c| c.whirl).collect();
    whirls.sort_by_key(|w| format!("{w:?}"));
    assert_eq!(
        whirls,
        vec![WhirlDirection::Backward, WhirlDirection::Forward],
        "{crit:?}"
    );
}

/// A station with a tiny orbit near a nodal point whirling the other way does not make a
/// mode mixed; a station with a comparable orbit does.
#[test]
fn only_stations_with_a_sizeable_orbit_make_a_mode_mixed() {
    let stations: Vec<Station> = (0..2)
        .map(|i| Station {
            name: i.to_string().into(),
            x: 2 * i,
            y: 2 * i + 1,
            position: None,
        })
        .collect();
    // Station 0: backward circular of radius 1; station 1: forward circular of radius r.
    let shape = |r: f64| {
        vec![
            Complex64::new(1.0, 0.0),
            Complex64::new(0.0, 1.0),
            Complex64::new(r, 0.0),
            Complex64::new(0.0, -r),
        ]
    };
    let small = classify(&shape(0.5 * MIXED_VOTE_FRACTION), &stations);
    assert_eq!(small.direction, WhirlDirection::Backward);
    assert_eq!(small.stations[1].direction, WhirlDirection::Forward);
    let big = classify(&shape(2.0 * MIXED_VOTE_FRACTION), &stations);
    assert_eq!(big.direction, WhirlDirection::Mixed);
}
