use rotorgen::Model;

#[derive(Model)]
#[rotorgen(kinetic = 0.5 * m * dot(x).powi(2))]
struct Oscillator {
    m: f64,
}

fn main() {}
