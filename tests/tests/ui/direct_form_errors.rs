use rotorgen::Model;

// The direct (F = ma) form: one equation per coordinate, linear in q, q', q''.
#[derive(Model)]
#[rotorgen(coordinates = [x, y])]
#[rotorgen(equation(x) = m * ddot(x) => -k * x.powi(3))]
#[rotorgen(equation(x) = m * ddot(x) => -k * x)]
struct Direct {
    m: f64,
    k: f64,
}

fn main() {}
