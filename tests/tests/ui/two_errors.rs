use rotorgen::Model;

// Both mistakes are reported in one build.
#[derive(Model)]
#[rotorgen(coordinates = [x, y])]
#[rotorgen(kinetic = 0.5 * m * (dot(x).powi(2) + dot(y).powi(2)))]
#[rotorgen(potential = 0.5 * k * (x.powi(2) + y.powi(2)) + m * g * y)]
#[rotorgen(force(x) = -c * dot(x), force(y) = -cc * dot(y))]
struct Jeffcott {
    m: f64,
    k: f64,
    c: f64,
    g: f64,
}

fn main() {}
