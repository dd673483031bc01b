//! The built-in models compiled with `#[derive(rotorgen::Model)]`. Each declares the same
//! model as its file in `examples/models/` (a test proves the matrices agree); the file
//! still supplies what the macro does not know: defaults, units, descriptions, unbalance
//! and station positions.

#![allow(missing_docs)]

use rotorgen::{Bearing, Model};

/// The 8-DOF rotor of Adams sec. 2.2.3, approach (i): gyroscopic moments as generalized forces.
#[derive(Model, Debug, Clone, Default)]
#[rotorgen(coordinates = [x1, y1, x2, y2, theta_x, theta_y, x3, y3], spin = omega)]
#[rotorgen(kinetic = 0.5 * (m1 * (dot(x1).powi(2) + dot(y1).powi(2)) + m2 * (dot(x2).powi(2) + dot(y2).powi(2))
    + it * (dot(theta_x).powi(2) + dot(theta_y).powi(2)) + m3 * (dot(x3).powi(2) + dot(y3).powi(2))))]
#[rotorgen(potential = 3.0 * ei / (2.0 * l.powi(3)) * (x1 * x1 + 2.0 * x2 * x2 + x3 * x3 - 2.0 * x1 * x2 - 2.0 * x2 * x3
    + 2.0 * l * x1 * theta_y - 2.0 * l * x3 * theta_y + 2.0 * l * l * theta_y * theta_y
    + y1 * y1 + 2.0 * y2 * y2 + y3 * y3 - 2.0 * y1 * y2 - 2.0 * y2 * y3
    - 2.0 * l * y1 * theta_x + 2.0 * l * y3 * theta_x + 2.0 * l * l * theta_x * theta_x))]
#[rotorgen(bearing(x1, y1, bearing1), bearing(x3, y3, bearing2))]
#[rotorgen(gyroscopic(theta_x, theta_y, ip))]
pub struct EightDof {
    pub m1: f64,
    pub m2: f64,
    pub m3: f64,
    pub it: f64,
    pub ip: f64,
    pub ei: f64,
    pub l: f64,
    pub bearing1: Bearing,
    pub bearing2: Bearing,
}

/// The same rotor, approach (ii): the spin energy through Euler angles, full trigonometric form.
#[derive(Model, Debug, Clone, Default)]
#[rotorgen(coordinates = [x1, y1, x2, y2, theta_x, theta_y, x3, y3], spin = omega)]
#[rotorgen(define(phi = omega * t))]
#[rotorgen(define(wx = dot(theta_y) * sin(phi) * cos(theta_x) + dot(theta_x) * cos(phi)))]
#[rotorgen(define(wy = dot(theta_y) * cos(phi) * cos(theta_x) - dot(theta_x) * sin(phi)))]
#[rotorgen(define(wz = omega - dot(theta_y) * sin(theta_x)))]
#[rotorgen(kinetic = 0.5 * (m1 * (dot(x1).powi(2) + dot(y1).powi(2)) + m2 * (dot(x2).powi(2) + dot(y2).powi(2))
    + m3 * (dot(x3).powi(2) + dot(y3).powi(2))))]
#[rotorgen(kinetic = 0.5 * (it * (wx.powi(2) + wy.powi(2)) + ip * wz.powi(2)))]
#[rotorgen(potential = 3.0 * ei / (2.0 * l.powi(3)) * (x1 * x1 + 2.0 * x2 * x2 + x3 * x3 - 2.0 * x1 * x2 - 2.0 * x2 * x3
    + 2.0 * l * x1 * theta_y - 2.0 * l * x3 * theta_y + 2.0 * l * l * theta_y * theta_y
    + y1 * y1 + 2.0 * y2 * y2 + y3 * y3 - 2.0 * y1 * y2 - 2.0 * y2 * y3
    - 2.0 * l * y1 * theta_x + 2.0 * l * y3 * theta_x + 2.0 * l * l * theta_x * theta_x))]
#[rotorgen(bearing(x1, y1, bearing1), bearing(x3, y3, bearing2))]
pub struct EightDofEuler {
    pub m1: f64,
    pub m2: f64,
    pub m3: f64,
    pub it: f64,
    pub ip: f64,
    pub ei: f64,
    pub l: f64,
    pub bearing1: Bearing,
    pub bearing2: Bearing,
}

/// The same rotor as direct Newton–Euler equations (F = m a).
#[derive(Model, Debug, Clone, Default)]
#[rotorgen(coordinates = [x1, y1, x2, y2, theta_x, theta_y, x3, y3], spin = omega)]
#[rotorgen(define(k = 3.0 * ei / l.powi(3)))]
#[rotorgen(equation(x1) = m1 * ddot(x1) => k * (-x1 + x2 - l * theta_y))]
#[rotorgen(equation(y1) = m1 * ddot(y1) => k * (-y1 + y2 + l * theta_x))]
#[rotorgen(equation(x2) = m2 * ddot(x2) => k * (x1 - 2.0 * x2 + x3))]
#[rotorgen(equation(y2) = m2 * ddot(y2) => k * (y1 - 2.0 * y2 + y3))]
#[rotorgen(equation(theta_x) = it * ddot(theta_x) => k * (l * y1 - 2.0 * l * l * theta_x - l * y3))]
#[rotorgen(equation(theta_y) = it * ddot(theta_y) => k * (-l * x1 - 2.0 * l * l * theta_y + l * x3))]
#[rotorgen(equation(x3) = m3 * ddot(x3) => k * (x2 - x3 + l * theta_y))]
#[rotorgen(equation(y3) = m3 * ddot(y3) => k * (y2 - y3 - l * theta_x))]
#[rotorgen(bearing(x1, y1, bearing1), bearing(x3, y3, bearing2))]
#[rotorgen(gyroscopic(theta_x, theta_y, ip))]
pub struct EightDofNewton {
    pub m1: f64,
    pub m2: f64,
    pub m3: f64,
    pub it: f64,
    pub ip: f64,
    pub ei: f64,
    pub l: f64,
    pub bearing1: Bearing,
    pub bearing2: Bearing,
}

/// The Jeffcott rotor.
#[derive(Model, Debug, Clone, Default)]
#[rotorgen(coordinates = [x, y], spin = omega)]
#[rotorgen(kinetic = 0.5 * m * (dot(x).powi(2) + dot(y).powi(2)))]
#[rotorgen(potential = 0.5 * k * (x.powi(2) + y.powi(2)))]
#[rotorgen(force(x) = -c * dot(x), force(y) = -c * dot(y))]
pub struct Jeffcott {
    pub m: f64,
    pub k: f64,
    pub c: f64,
}

/// The planar double pendulum.
#[derive(Model, Debug, Clone, Default)]
#[rotorgen(coordinates = [theta1, theta2])]
#[rotorgen(kinetic = 0.5 * (m1 + m2) * l1.powi(2) * dot(theta1).powi(2)
    + 0.5 * m2 * l2.powi(2) * dot(theta2).powi(2)
    + m2 * l1 * l2 * cos(theta1 - theta2) * dot(theta1) * dot(theta2))]
#[rotorgen(potential = (m1 + m2) * g * l1 * (1.0 - cos(theta1)) + m2 * g * l2 * (1.0 - cos(theta2)))]
pub struct DoublePendulum {
    pub m1: f64,
    pub m2: f64,
    pub l1: f64,
    pub l2: f64,
    pub g: f64,
}
