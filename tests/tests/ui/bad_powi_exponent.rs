use rotorgen::Model;

#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * m * dot(x).powi(2))]
#[rotorgen(potential = k * x.powi(2) + k4 * x.powi(1.5))]
struct Oscillator {
    m: f64,
    k: f64,
    k4: f64,
}

fn main() {}
