//! ROSS 3.1's `rotor_example()` as a station file against ROSS's own eigenvalues
//! (`tests/data/ross_rotor_example_eigen.json`, copied from shared/fixtures/ross: ROSS's
//! lateral M, K, C, G, Im λ > 0 ascending, at 0, 3000 and 10 000 rpm).

use rotorgen::analysis::{modal_analysis, rpm_to_rad_s};
use rotorgen::rotor::load_station_path;

#[test]
fn ross_rotor_example_eigenvalues() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/rotors/ross_rotor_example.toml");
    let rotor = load_station_path(&path).unwrap();
    let fixture: serde_json::Value =
        serde_json::from_str(include_str!("data/ross_rotor_example_eigen.json")).unwrap();
    let positions: Vec<f64> = fixture["nodes_pos"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(rotor.node_positions(), &positions[..]);
    for speed in fixture["speeds"].as_array().unwrap() {
        let rpm = speed["speed_rpm"].as_f64().unwrap();
        let modal = modal_analysis(&rotor, rpm_to_rad_s(rpm)).unwrap();
        let ross = speed["eigenvalues"].as_array().unwrap();
        assert_eq!(modal.modes.len(), ross.len(), "{rpm} rpm");
        for (k, (mode, l)) in modal.modes.iter().zip(ross).enumerate() {
            let (re, im) = (l[0].as_f64().unwrap(), l[1].as_f64().unwrap());
            let scale = re.hypot(im);
            let err = (mode.eigenvalue - num_complex::Complex64::new(re, im)).norm() / scale;
            assert!(
                err < 1e-9,
                "{rpm} rpm, mode {k}: {} vs {re} + {im}i ({err})",
                mode.eigenvalue
            );
        }
    }
}
