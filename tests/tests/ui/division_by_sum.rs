use rotorgen::Model;

#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * m * dot(x).powi(2))]
#[rotorgen(potential = 0.5 * k1 * k2 / (k1 + k2 * x) * x.powi(2))]
struct SeriesSprings {
    m: f64,
    k1: f64,
    k2: f64,
}

fn main() {}
