use rotorgen::Model;

#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * m * dot(x).powi(2))]
#[rotorgen(potential = 0.5 * k * x.powi(2))]
#[rotorgen(force(x) = -ma * ddot(x))]
struct AddedMass {
    m: f64,
    ma: f64,
    k: f64,
}

fn main() {}
