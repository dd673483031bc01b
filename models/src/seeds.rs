//! The seed models, declared with `#[derive(Model)]` exactly as a user would.
//!
//! - [`EightDof`]: the 8-DOF rotor of Adams sec. 2.2.3, approach (i) (gyroscopic moments as
//!   generalized forces), Eq. 2.18.
//! - [`EightDofEuler`], [`EightDofSmallAngle`], [`EightDofNewton`], [`EightDofIntegral`]: the
//!   same rotor declared the book's other ways (Euler-angle spin energy, Eq. 2.28 and its
//!   small-angle form Eq. 2.29; direct F = ma, Eq. 2.33; V from the curvature integral,
//!   Eqs. 2.5–2.10). All must give Eq. 2.18.
//! - [`Jeffcott`]: a point mass on a massless shaft with isotropic support.
//! - [`DoublePendulum`]: a planar double pendulum (absolute angles from the downward
//!   vertical, point masses), linearized about the hanging equilibrium.

use rotorgen::{Bearing, Model};

/// The 8-DOF lateral rotor model, approach (i). Coordinates
/// `[x1, y1, x2, y2, theta_x, theta_y, x3, y3]`; SI units.
#[derive(Debug, Clone, Copy, PartialEq, Model)]
#[rotorgen(coordinates = [x1, y1, x2, y2, theta_x, theta_y, x3, y3], spin = omega)]
#[rotorgen(speed_range_rpm = (0, 30000), operating_range_rpm = (22500, 30000))]
#[rotorgen(kinetic = 0.5 * (m1 * (dot(x1).powi(2) + dot(y1).powi(2))
    + m2 * (dot(x2).powi(2) + dot(y2).powi(2))
    + it * (dot(theta_x).powi(2) + dot(theta_y).powi(2))
    + m3 * (dot(x3).powi(2) + dot(y3).powi(2))))]
#[rotorgen(potential = 3.0 * ei / (2.0 * l.powi(3)) * (
    x1 * x1 + 2.0 * x2 * x2 + x3 * x3 - 2.0 * x1 * x2 - 2.0 * x2 * x3
    + 2.0 * l * x1 * theta_y - 2.0 * l * x3 * theta_y + 2.0 * l * l * theta_y * theta_y
    + y1 * y1 + 2.0 * y2 * y2 + y3 * y3 - 2.0 * y1 * y2 - 2.0 * y2 * y3
    - 2.0 * l * y1 * theta_x + 2.0 * l * y3 * theta_x + 2.0 * l * l * theta_x * theta_x))]
#[rotorgen(bearing(x1, y1, bearing1), bearing(x3, y3, bearing2))]
#[rotorgen(gyroscopic(theta_x, theta_y, ip))]
pub struct EightDof {
    /// Mass at bearing 1 (kg).
    pub m1: f64,
    /// Disk mass (kg).
    pub m2: f64,
    /// Mass at bearing 2 (kg).
    pub m3: f64,
    /// Disk transverse moment of inertia (kg m²).
    pub it: f64,
    /// Disk polar moment of inertia (kg m²).
    pub ip: f64,
    /// Shaft bending stiffness EI (N m²).
    pub ei: f64,
    /// Half span L (m).
    pub l: f64,
    /// Bearing 1, on (x1, y1).
    pub bearing1: Bearing,
    /// Bearing 2, on (x3, y3).
    pub bearing2: Bearing,
}

impl Default for EightDof {
    /// The default parameter set of the model doc.
    fn default() -> Self {
        EightDof {
            m1: 5.0,
            m2: 30.0,
            m3: 5.0,
            it: 0.16875,
            ip: 0.3375,
            ei: 61359.23151542566,
            l: 0.4,
            bearing1: Bearing {
                kxx: 1.0e7,
                kxy: 2.0e6,
                kyx: -2.0e6,
                kyy: 1.5e7,
                cxx: 2000.0,
                cxy: 100.0,
                cyx: 100.0,
                cyy: 2500.0,
            },
            bearing2: Bearing {
                kxx: 1.2e7,
                kxy: 1.5e6,
                kyx: -1.5e6,
                kyy: 1.8e7,
                cxx: 2500.0,
                cxy: 50.0,
                cyx: 50.0,
                cyy: 3000.0,
            },
        }
    }
}

/// Declares a struct with the 8-DOF model's parameter fields and a `From<EightDof>`.
macro_rules! eight_dof_params {
    ($(#[$attr:meta])* $name:ident) => {
        $(#[$attr])*
        pub struct $name {
            /// Mass at bearing 1 (kg).
            pub m1: f64,
            /// Disk mass (kg).
            pub m2: f64,
            /// Mass at bearing 2 (kg).
            pub m3: f64,
            /// Disk transverse moment of inertia (kg m²).
            pub it: f64,
            /// Disk polar moment of inertia (kg m²).
            pub ip: f64,
            /// Shaft bending stiffness EI (N m²).
            pub ei: f64,
            /// Half span L (m).
            pub l: f64,
            /// Bearing 1, on (x1, y1).
            pub bearing1: Bearing,
            /// Bearing 2, on (x3, y3).
            pub bearing2: Bearing,
        }

        impl From<EightDof> for $name {
            fn from(p: EightDof) -> Self {
                let EightDof { m1, m2, m3, it, ip, ei, l, bearing1, bearing2 } = p;
                $name { m1, m2, m3, it, ip, ei, l, bearing1, bearing2 }
            }
        }

        impl Default for $name {
            fn default() -> Self {
                EightDof::default().into()
            }
        }
    };
}

eight_dof_params!(
    /// The 8-DOF rotor, approach (ii): the disk's spin energy through Euler angles, in the
    /// full trigonometric form of Eq. 2.28 (φ = Ωt), and no gyroscopic generalized force.
    #[derive(Debug, Clone, Copy, PartialEq, Model)]
    #[rotorgen(coordinates = [x1, y1, x2, y2, theta_x, theta_y, x3, y3], spin = omega)]
    #[rotorgen(speed_range_rpm = (0, 30000), operating_range_rpm = (22500, 30000))]
    #[rotorgen(angles = [theta_x, theta_y])]
    #[rotorgen(define(phi = omega * t))]
    #[rotorgen(define(wx = dot(theta_y) * phi.sin() * theta_x.cos() + dot(theta_x) * phi.cos()))]
    #[rotorgen(define(wy = dot(theta_y) * phi.cos() * theta_x.cos() - dot(theta_x) * phi.sin()))]
    #[rotorgen(define(wz = omega - dot(theta_y) * theta_x.sin()))]
    #[rotorgen(kinetic = 0.5 * (m1 * (dot(x1).powi(2) + dot(y1).powi(2))
        + m2 * (dot(x2).powi(2) + dot(y2).powi(2)) + m3 * (dot(x3).powi(2) + dot(y3).powi(2))))]
    #[rotorgen(kinetic = 0.5 * (it * (wx.powi(2) + wy.powi(2)) + ip * wz.powi(2)))]
    #[rotorgen(potential = 3.0 * ei / (2.0 * l.powi(3)) * (
        x1 * x1 + 2.0 * x2 * x2 + x3 * x3 - 2.0 * x1 * x2 - 2.0 * x2 * x3
        + 2.0 * l * x1 * theta_y - 2.0 * l * x3 * theta_y + 2.0 * l * l * theta_y * theta_y
        + y1 * y1 + 2.0 * y2 * y2 + y3 * y3 - 2.0 * y1 * y2 - 2.0 * y2 * y3
        - 2.0 * l * y1 * theta_x + 2.0 * l * y3 * theta_x + 2.0 * l * l * theta_x * theta_x))]
    #[rotorgen(bearing(x1, y1, bearing1), bearing(x3, y3, bearing2))]
    EightDofEuler
);

eight_dof_params!(
    /// The 8-DOF rotor, approach (ii) in the small-angle form of Eq. 2.29.
    #[derive(Debug, Clone, Copy, PartialEq, Model)]
    #[rotorgen(coordinates = [x1, y1, x2, y2, theta_x, theta_y, x3, y3], spin = omega)]
    #[rotorgen(speed_range_rpm = (0, 30000), operating_range_rpm = (22500, 30000))]
    #[rotorgen(angles = [theta_x, theta_y])]
    #[rotorgen(kinetic = 0.5 * (m1 * (dot(x1).powi(2) + dot(y1).powi(2))
        + m2 * (dot(x2).powi(2) + dot(y2).powi(2)) + m3 * (dot(x3).powi(2) + dot(y3).powi(2))))]
    #[rotorgen(kinetic = 0.5 * (it * (dot(theta_x).powi(2) + dot(theta_y).powi(2))
        + ip * (omega.powi(2) - 2.0 * omega * dot(theta_y) * theta_x)))]
    #[rotorgen(potential = 3.0 * ei / (2.0 * l.powi(3)) * (
        x1 * x1 + 2.0 * x2 * x2 + x3 * x3 - 2.0 * x1 * x2 - 2.0 * x2 * x3
        + 2.0 * l * x1 * theta_y - 2.0 * l * x3 * theta_y + 2.0 * l * l * theta_y * theta_y
        + y1 * y1 + 2.0 * y2 * y2 + y3 * y3 - 2.0 * y1 * y2 - 2.0 * y2 * y3
        - 2.0 * l * y1 * theta_x + 2.0 * l * y3 * theta_x + 2.0 * l * l * theta_x * theta_x))]
    #[rotorgen(bearing(x1, y1, bearing1), bearing(x3, y3, bearing2))]
    EightDofSmallAngle
);

eight_dof_params!(
    /// The 8-DOF rotor in the direct F = ma form: Eq. 2.33 with the beam reactions of
    /// Eq. 2.32 (k = 3EI/L³), bearing forces and gyroscopic moments as in approach (i).
    #[derive(Debug, Clone, Copy, PartialEq, Model)]
    #[rotorgen(coordinates = [x1, y1, x2, y2, theta_x, theta_y, x3, y3], spin = omega)]
    #[rotorgen(speed_range_rpm = (0, 30000), operating_range_rpm = (22500, 30000))]
    #[rotorgen(define(k = 3.0 * ei / l.powi(3)))]
    #[rotorgen(equation(x1) = m1 * ddot(x1) => k * (-x1 + x2 - l * theta_y))]
    #[rotorgen(equation(y1) = m1 * ddot(y1) => k * (-y1 + y2 + l * theta_x))]
    #[rotorgen(equation(x2) = m2 * ddot(x2) => k * (x1 - 2.0 * x2 + x3))]
    #[rotorgen(equation(y2) = m2 * ddot(y2) => k * (y1 - 2.0 * y2 + y3))]
    #[rotorgen(equation(theta_x) = it * ddot(theta_x) => k * (l * y1 - 2.0 * l.powi(2) * theta_x - l * y3))]
    #[rotorgen(equation(theta_y) = it * ddot(theta_y) => k * (-l * x1 - 2.0 * l.powi(2) * theta_y + l * x3))]
    #[rotorgen(equation(x3) = m3 * ddot(x3) => k * (x2 - x3 + l * theta_y))]
    #[rotorgen(equation(y3) = m3 * ddot(y3) => k * (y2 - y3 - l * theta_x))]
    #[rotorgen(bearing(x1, y1, bearing1), bearing(x3, y3, bearing2))]
    #[rotorgen(gyroscopic(theta_x, theta_y, ip))]
    EightDofNewton
);

eight_dof_params!(
    /// The 8-DOF rotor, approach (i), with V built as the book builds it (Eqs. 2.5–2.10): the
    /// curvature of each half shaft, and V = (EI/2)∫(x''² + y''²) dz over [0, L] and [L, 2L].
    #[derive(Debug, Clone, Copy, PartialEq, Model)]
    #[rotorgen(coordinates = [x1, y1, x2, y2, theta_x, theta_y, x3, y3], spin = omega, variables = [z])]
    #[rotorgen(speed_range_rpm = (0, 30000), operating_range_rpm = (22500, 30000))]
    #[rotorgen(kinetic = 0.5 * (m1 * (dot(x1).powi(2) + dot(y1).powi(2))
        + m2 * (dot(x2).powi(2) + dot(y2).powi(2))
        + it * (dot(theta_x).powi(2) + dot(theta_y).powi(2))
        + m3 * (dot(x3).powi(2) + dot(y3).powi(2))))]
    #[rotorgen(define(xl = 3.0 / l.powi(3) * (x1 - x2 + l * theta_y) * z))]
    #[rotorgen(define(yl = 3.0 / l.powi(3) * (y1 - y2 - l * theta_x) * z))]
    #[rotorgen(define(xr = 3.0 / l.powi(3) * (x3 - x2 - l * theta_y) * (2.0 * l - z)))]
    #[rotorgen(define(yr = 3.0 / l.powi(3) * (y3 - y2 + l * theta_x) * (2.0 * l - z)))]
    #[rotorgen(potential = ei / 2.0 * (integrate(xl.powi(2) + yl.powi(2), z, 0.0, l)
        + integrate(xr.powi(2) + yr.powi(2), z, l, 2.0 * l)))]
    #[rotorgen(bearing(x1, y1, bearing1), bearing(x3, y3, bearing2))]
    #[rotorgen(gyroscopic(theta_x, theta_y, ip))]
    EightDofIntegral
);

/// The Jeffcott rotor: mass `m` on a shaft of stiffness `k` with viscous damping `c`.
#[derive(Debug, Clone, Copy, PartialEq, Model)]
#[rotorgen(coordinates = [x, y])]
#[rotorgen(kinetic = 0.5 * m * (dot(x).powi(2) + dot(y).powi(2)))]
#[rotorgen(potential = 0.5 * k * (x.powi(2) + y.powi(2)))]
#[rotorgen(force(x) = -c * dot(x), force(y) = -c * dot(y))]
pub struct Jeffcott {
    /// Mass (kg).
    pub m: f64,
    /// Shaft stiffness (N/m).
    pub k: f64,
    /// Viscous damping (N s/m).
    pub c: f64,
}

/// A planar double pendulum: absolute angles from the downward vertical, point masses.
#[derive(Debug, Clone, Copy, PartialEq, Model)]
#[rotorgen(coordinates = [theta1, theta2], angles = [theta1, theta2])]
#[rotorgen(kinetic = 0.5 * (m1 + m2) * l1.powi(2) * dot(theta1).powi(2)
    + 0.5 * m2 * l2.powi(2) * dot(theta2).powi(2)
    + m2 * l1 * l2 * dot(theta1) * dot(theta2) * (theta1 - theta2).cos())]
#[rotorgen(potential = -(m1 + m2) * g * l1 * theta1.cos() - m2 * g * l2 * theta2.cos())]
pub struct DoublePendulum {
    /// Upper mass (kg).
    pub m1: f64,
    /// Lower mass (kg).
    pub m2: f64,
    /// Upper rod length (m).
    pub l1: f64,
    /// Lower rod length (m).
    pub l2: f64,
    /// Gravity (m/s²).
    pub g: f64,
}

impl Default for Jeffcott {
    /// An arbitrary lightly damped rotor: m = 10 kg, k = 1e6 N/m, c = 100 N s/m (ζ ≈ 0.016).
    fn default() -> Self {
        Jeffcott {
            m: 10.0,
            k: 1.0e6,
            c: 100.0,
        }
    }
}

impl Default for DoublePendulum {
    /// Equal unit masses and lengths, g = 9.81 m/s².
    fn default() -> Self {
        DoublePendulum {
            m1: 1.0,
            m2: 1.0,
            l1: 1.0,
            l2: 1.0,
            g: 9.81,
        }
    }
}
