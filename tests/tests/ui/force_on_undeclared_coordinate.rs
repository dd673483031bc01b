use rotorgen::Model;

#[derive(Model)]
#[rotorgen(coordinates = [x, y])]
#[rotorgen(kinetic = 0.5 * m * (dot(x).powi(2) + dot(y).powi(2)))]
#[rotorgen(potential = 0.5 * k * (x.powi(2) + y.powi(2)))]
#[rotorgen(force(x) = -c * dot(x), force(z) = -c * dot(y))]
struct Jeffcott {
    m: f64,
    k: f64,
    c: f64,
}

fn main() {}
