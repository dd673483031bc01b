use rotorgen::Model;

/// A hanging spring-mass whose coordinate is measured from the unstretched length.
#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * m * dot(x).powi(2))]
#[rotorgen(potential = 0.5 * k * x.powi(2) - m * g * x)]
struct Hanging {
    m: f64,
    k: f64,
    g: f64,
}

fn main() {}
