use rotorgen::Model;

// A mass that varies with the rotation angle: a parametric (time-varying) system, which the
// linear time-invariant path rejects instead of returning a wrong matrix.
#[derive(Model)]
#[rotorgen(coordinates = [x], spin = omega)]
#[rotorgen(kinetic = 0.5 * m * (2.0 + (omega * t).cos()) * dot(x).powi(2))]
#[rotorgen(potential = 0.5 * k * x.powi(2))]
struct Parametric {
    m: f64,
    k: f64,
}

fn main() {}
