//! Nelson's (1980) Timoshenko shape functions, for drawing the deflected shaft.

use nalgebra::Complex;

type Complex64 = Complex<f64>;

use super::element::ShaftElement;

/// The translation shape functions `[N1, N2, N3, N4]` at ξ = z/L for shear parameter Φ and
/// length L: `x(ξ) = N1 x0 + N2 θy0 + N3 x1 + N4 θy1`.
pub fn translation(xi: f64, phi: f64, length: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    let d = 1.0 + phi;
    [
        (1.0 - 3.0 * x2 + 2.0 * x3 + phi * (1.0 - xi)) / d,
        length * (xi - 2.0 * x2 + x3 + 0.5 * phi * (xi - x2)) / d,
        (3.0 * x2 - 2.0 * x3 + phi * xi) / d,
        length * (-x2 + x3 + 0.5 * phi * (x2 - xi)) / d,
    ]
}

impl ShaftElement {
    /// The lateral displacement `(x, y)` at ξ ∈ [0, 1] from the nodal values
    /// `[x0, y0, θx0, θy0, x1, y1, θx1, θy1]` (the y–z plane is the x–z plane with
    /// (x, θy) → (y, −θx)).
    pub fn interpolate(&self, q: &[f64; 8], xi: f64) -> (f64, f64) {
        let n = translation(xi, self.phi(), self.length);
        let x = n[0] * q[0] + n[1] * q[3] + n[2] * q[4] + n[3] * q[7];
        let y = n[0] * q[1] - n[1] * q[2] + n[2] * q[5] - n[3] * q[6];
        (x, y)
    }

    /// [`interpolate`](Self::interpolate) for complex nodal values (a mode shape).
    pub fn interpolate_complex(&self, q: &[Complex64; 8], xi: f64) -> (Complex64, Complex64) {
        let n = translation(xi, self.phi(), self.length);
        let x = q[0] * n[0] + q[3] * n[1] + q[4] * n[2] + q[7] * n[3];
        let y = q[1] * n[0] - q[2] * n[1] + q[5] * n[2] - q[6] * n[3];
        (x, y)
    }
}
