use rotorgen::{LinearModel, Model};

#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * mass * dot(x).powi(2))]
#[rotorgen(potential = 0.5 * k * x.powi(2))]
struct Oscillator {
    m: f64,
    k: f64,
}

fn main() {
    // The stub impls keep the rest of the crate type-checking.
    let o = Oscillator { m: 1.0, k: 2.0 };
    let _ = o.mass();
}
