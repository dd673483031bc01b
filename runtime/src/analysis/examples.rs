//! Small ready-made models for documentation examples and quick checks.

use nalgebra::DMatrix;

use super::matrix_model::MatrixModel;

fn names(n: &[&str]) -> Vec<String> {
    n.iter().map(|s| s.to_string()).collect()
}

fn valid(m: Result<MatrixModel, super::AnalysisError>) -> MatrixModel {
    // The inputs below are fixed and valid; an error here would be a bug in this file.
    m.unwrap_or_else(|e| unreachable!("example model is invalid: {e}"))
}

/// A Jeffcott rotor: point mass `m` (kg) on a shaft of stiffness `k` (N/m) with damping `c`
/// (N s/m), isotropic, coordinates `x`, `y`. Non-positive or non-finite `m` is replaced by 1.
pub fn jeffcott_example(m: f64, k: f64, c: f64) -> MatrixModel {
    let m = if m > 0.0 && m.is_finite() { m } else { 1.0 };
    let (k, c) = (
        if k.is_finite() { k } else { 0.0 },
        if c.is_finite() { c } else { 0.0 },
    );
    let eye = DMatrix::<f64>::identity(2, 2);
    valid(MatrixModel::new(
        names(&["x", "y"]),
        &eye * m,
        &eye * c,
        DMatrix::zeros(2, 2),
        &eye * k,
    ))
}

/// A rigid disk (IT = 0.16875 kg m², IP = 0.3375 kg m²) on an angular spring of 2·10⁴ N m/rad,
/// undamped, coordinates `theta_x`, `theta_y` (declared angles): its two tilt modes split
/// with speed.
pub fn rigid_disk_example() -> MatrixModel {
    let (it, ip, k) = (0.16875, 0.3375, 2.0e4);
    let eye = DMatrix::<f64>::identity(2, 2);
    let mut g = DMatrix::zeros(2, 2);
    g[(0, 1)] = ip;
    g[(1, 0)] = -ip;
    let model = MatrixModel::new(
        names(&["theta_x", "theta_y"]),
        &eye * it,
        DMatrix::zeros(2, 2),
        g,
        &eye * k,
    );
    valid(model.and_then(|m| m.with_angles(&["theta_x", "theta_y"])))
}

/// The 8-DOF rotor of the model doc (Eq. 2.18) at its default parameters, as a matrix model
/// with station positions 0, 0.4, 0.8 m. Coordinates `x1, y1, x2, y2, theta_x, theta_y, x3, y3`,
/// `theta_x`, `theta_y` declared angles.
pub fn eight_dof_example() -> MatrixModel {
    let (m1, m2, m3, it, ip, ei, l) = (5.0, 30.0, 5.0, 0.16875, 0.3375, 61359.23151542566, 0.4);
    let b1 = [1.0e7, 2.0e6, -2.0e6, 1.5e7, 2000.0, 100.0, 100.0, 2500.0];
    let b2 = [1.2e7, 1.5e6, -1.5e6, 1.8e7, 2500.0, 50.0, 50.0, 3000.0];
    let mass = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
        m1, m1, m2, m2, it, it, m3, m3,
    ]));
    let k = 3.0 * ei / (l * l * l);
    #[rustfmt::skip]
    let shaft = DMatrix::from_row_slice(8, 8, &[
        1.0, 0.0, -1.0, 0.0, 0.0, l, 0.0, 0.0,
        0.0, 1.0, 0.0, -1.0, -l, 0.0, 0.0, 0.0,
        -1.0, 0.0, 2.0, 0.0, 0.0, 0.0, -1.0, 0.0,
        0.0, -1.0, 0.0, 2.0, 0.0, 0.0, 0.0, -1.0,
        0.0, -l, 0.0, 0.0, 2.0 * l * l, 0.0, 0.0, l,
        l, 0.0, 0.0, 0.0, 0.0, 2.0 * l * l, -l, 0.0,
        0.0, 0.0, -1.0, 0.0, 0.0, -l, 1.0, 0.0,
        0.0, 0.0, 0.0, -1.0, l, 0.0, 0.0, 1.0,
    ]);
    let mut stiffness = shaft * k;
    let mut damping = DMatrix::zeros(8, 8);
    for (b, o) in [(b1, 0), (b2, 6)] {
        stiffness[(o, o)] += b[0];
        stiffness[(o, o + 1)] += b[1];
        stiffness[(o + 1, o)] += b[2];
        stiffness[(o + 1, o + 1)] += b[3];
        damping[(o, o)] += b[4];
        damping[(o, o + 1)] += b[5];
        damping[(o + 1, o)] += b[6];
        damping[(o + 1, o + 1)] += b[7];
    }
    let mut gyroscopic = DMatrix::zeros(8, 8);
    gyroscopic[(4, 5)] = ip;
    gyroscopic[(5, 4)] = -ip;
    let model = MatrixModel::new(
        names(&["x1", "y1", "x2", "y2", "theta_x", "theta_y", "x3", "y3"]),
        mass,
        damping,
        gyroscopic,
        stiffness,
    );
    valid(model.and_then(|m| {
        m.with_angles(&["theta_x", "theta_y"])?
            .with_station_positions(&[0.0, l, 2.0 * l])
    }))
}
