use rotorgen::Model;

#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * m * dot(x) ^ 2)]
#[rotorgen(potential = k * x.abs() + if true { k } else { m })]
struct Oscillator {
    m: f64,
    k: f64,
}

fn main() {}
