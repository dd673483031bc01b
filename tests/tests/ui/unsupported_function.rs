use rotorgen::Model;

#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * m * dot(x).powi(2))]
#[rotorgen(potential = k * (1.0 - exp(-x.powi(2))))]
struct Well {
    m: f64,
    k: f64,
}

fn main() {}
