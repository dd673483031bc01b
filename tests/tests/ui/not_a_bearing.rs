use rotorgen::{Bearing, Model};

#[derive(Model)]
#[rotorgen(coordinates = [x, y])]
#[rotorgen(kinetic = 0.5 * m * (dot(x).powi(2) + dot(y).powi(2)))]
#[rotorgen(bearing(x, y, k), bearing(x, y, support))]
struct Journal {
    m: f64,
    k: f64,
    bearing: Bearing,
}

fn main() {}
