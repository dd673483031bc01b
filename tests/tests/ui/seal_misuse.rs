use rotorgen::{Bearing, Model};

#[derive(Model)]
#[rotorgen(coordinates = [x, y, u, v])]
#[rotorgen(kinetic = 0.5 * m * (dot(x).powi(2) + dot(y).powi(2) + dot(u).powi(2) + dot(v).powi(2)))]
#[rotorgen(bearing(x, y, journal), seal(u, v, journal))]
#[rotorgen(seal(x, y, m), seal(u, v, ring), seal(u))]
#[rotorgen(seal(u, v, lip), seal(x, y, lip))]
struct Seals {
    m: f64,
    journal: Bearing,
    lip: Bearing,
}

fn main() {}
