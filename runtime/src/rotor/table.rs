//! Bearing coefficients tabulated over speed: monotone cubic (PCHIP, as SciPy's
//! `PchipInterpolator`) or piecewise-linear interpolation, with optional extrapolation.

use serde::{Deserialize, Serialize};

/// How a coefficient table is interpolated between its speeds.
/// TOML / JSON: `"pchip"` (the default) or `"linear"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Interpolation {
    /// Monotone piecewise cubic Hermite (Fritsch–Butland slopes, Moler's one-sided end
    /// slopes): the same values as SciPy's `PchipInterpolator`.
    #[default]
    Pchip,
    /// Straight lines between the tabulated points.
    Linear,
}

/// One coefficient tabulated at increasing speeds, ready to evaluate.
///
/// ```
/// use rotorgen::rotor::{CoefficientTable, Interpolation};
/// let t = CoefficientTable::new(vec![0.0, 1.0, 2.0], vec![0.0, 1.0, 4.0], Interpolation::Linear);
/// assert_eq!(t.eval(1.5), 2.5);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CoefficientTable {
    speeds: Vec<f64>,
    values: Vec<f64>,
    /// dy/dx at each speed (the Hermite slopes; the chord slopes for linear).
    slopes: Vec<f64>,
    kind: Interpolation,
}

impl CoefficientTable {
    /// A table of `values` at `speeds`. The caller guarantees at least two strictly
    /// increasing, finite speeds and as many finite values (the rotor builder checks them).
    pub fn new(speeds: Vec<f64>, values: Vec<f64>, kind: Interpolation) -> Self {
        let slopes = match kind {
            Interpolation::Pchip => pchip_slopes(&speeds, &values),
            Interpolation::Linear => Vec::new(),
        };
        CoefficientTable {
            speeds,
            values,
            slopes,
            kind,
        }
    }

    /// The tabulated speeds.
    pub fn speeds(&self) -> &[f64] {
        &self.speeds
    }

    /// The value at `speed`. Outside the table the end piece is continued (the caller decides
    /// whether that is allowed); tables with fewer than two points give their only value (or 0).
    pub fn eval(&self, speed: f64) -> f64 {
        let n = self.speeds.len();
        if n < 2 {
            return self.values.first().copied().unwrap_or(0.0);
        }
        // The interval [x_k, x_{k+1}] holding `speed` (the end intervals beyond the table).
        let k = self.speeds[1..n - 1].partition_point(|&x| x <= speed);
        let (x0, x1) = (self.speeds[k], self.speeds[k + 1]);
        let (y0, y1) = (self.values[k], self.values[k + 1]);
        let h = x1 - x0;
        match self.kind {
            Interpolation::Linear => y0 + (y1 - y0) * (speed - x0) / h,
            Interpolation::Pchip => {
                let (d0, d1) = (self.slopes[k], self.slopes[k + 1]);
                let t = (speed - x0) / h;
                let (t2, t3) = (t * t, t * t * t);
                let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
                let h10 = t3 - 2.0 * t2 + t;
                let h01 = -2.0 * t3 + 3.0 * t2;
                let h11 = t3 - t2;
                h00 * y0 + h10 * h * d0 + h01 * y1 + h11 * h * d1
            }
        }
    }
}

/// The PCHIP slopes of SciPy's `PchipInterpolator._find_derivatives`.
fn pchip_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return vec![0.0; n];
    }
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let m: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
    if n == 2 {
        return vec![m[0], m[0]];
    }
    let mut d = vec![0.0; n];
    for k in 1..n - 1 {
        let (m0, m1) = (m[k - 1], m[k]);
        if m0 == 0.0 || m1 == 0.0 || m0.signum() != m1.signum() {
            continue;
        }
        let w1 = 2.0 * h[k] + h[k - 1];
        let w2 = h[k] + 2.0 * h[k - 1];
        d[k] = (w1 + w2) / (w1 / m0 + w2 / m1);
    }
    d[0] = edge_slope(h[0], h[1], m[0], m[1]);
    d[n - 1] = edge_slope(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
    d
}

/// SciPy's one-sided three-point end slope, limited to preserve shape.
fn edge_slope(h0: f64, h1: f64, m0: f64, m1: f64) -> f64 {
    let d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    if sign(d) != sign(m0) {
        0.0
    } else if sign(m0) != sign(m1) && d.abs() > 3.0 * m0.abs() {
        3.0 * m0
    } else {
        d
    }
}

/// numpy's `sign`: −1, 0 or +1.
fn sign(v: f64) -> i8 {
    if v > 0.0 {
        1
    } else if v < 0.0 {
        -1
    } else {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference values from SciPy 1.17.1: `PchipInterpolator(x, y, extrapolate=True)(s)`
    /// for the two tables below (the second non-monotone, non-uniform, with a sign change),
    /// generated with python3 and checked in as numbers so the test needs no Python.
    #[test]
    fn pchip_matches_scipy() {
        type Case<'a> = (&'a [f64], &'a [f64], &'a [(f64, f64)]);
        let cases: [Case; 2] = [
            (
                &[4000.0, 5000.0, 6000.0, 8000.0, 9000.0],
                &[1.0e6, 1.2e6, 1.1e6, 1.1e6, 2.0e6],
                SCIPY_PCHIP_1,
            ),
            (
                &[0.0, 100.0, 250.0, 300.0],
                &[5.0, -1.0, -2.0, 7.0],
                SCIPY_PCHIP_2,
            ),
        ];
        for (x, y, reference) in cases {
            let t = CoefficientTable::new(x.to_vec(), y.to_vec(), Interpolation::Pchip);
            for &(s, want) in reference {
                let got = t.eval(s);
                assert!(
                    (got - want).abs() <= 1e-12 * want.abs().max(1.0),
                    "pchip({s}) = {got}, scipy {want}"
                );
            }
        }
    }

    #[test]
    fn pchip_two_points_is_linear() {
        let t = CoefficientTable::new(vec![1.0, 3.0], vec![2.0, 6.0], Interpolation::Pchip);
        assert_eq!(t.eval(2.0), 4.0);
        assert_eq!(t.eval(4.0), 8.0);
    }

    #[test]
    fn linear_interpolates_and_extends() {
        let t = CoefficientTable::new(
            vec![0.0, 2.0, 3.0],
            vec![1.0, 5.0, 4.0],
            Interpolation::Linear,
        );
        assert_eq!(t.eval(1.0), 3.0);
        assert_eq!(t.eval(2.5), 4.5);
        assert_eq!(t.eval(4.0), 3.0);
        assert_eq!(t.eval(-1.0), -1.0);
    }

    const SCIPY_PCHIP_1: &[(f64, f64)] = &[
        (3500.0, 806250.0),
        (4000.0, 1000000.0),
        (4250.0, 1080468.75),
        (4500.0, 1143750.0),
        (4999.0, 1199999.75005),
        (5000.0, 1200000.0),
        (5400.0, 1164800.0),
        (6000.0, 1100000.0),
        (7000.0, 1100000.0),
        (8000.0, 1100000.0),
        (8300.0, 1218800.0),
        (8800.0, 1752800.0),
        (9000.0, 2000000.0),
        (9500.0, 2450000.0),
    ];

    const SCIPY_PCHIP_2: &[(f64, f64)] = &[
        (-20.0, 6.587245070422535),
        (0.0, 5.0),
        (30.0, 2.5882591549295775),
        (99.0, -0.9865933971830989),
        (180.0, -1.7707709963484612),
        (260.0, -1.4266666666666667),
        (300.0, 6.999999999999999),
        (320.0, 10.413333333333334),
    ];
}
