use rotorgen::Model;

// `angles = [...]` names coordinates; a name that is none (here a parameter and a typo) is an
// error at that name.
#[derive(Model)]
#[rotorgen(coordinates = [x3, y3, tx3, ty3], angles = [tx3, ip, ty])]
#[rotorgen(kinetic = 0.5 * m * (dot(x3).powi(2) + dot(y3).powi(2)))]
#[rotorgen(kinetic = 0.5 * ip * (dot(tx3).powi(2) + dot(ty3).powi(2)))]
#[rotorgen(potential = 0.5 * k * (x3.powi(2) + y3.powi(2) + tx3.powi(2) + ty3.powi(2)))]
struct Tilted {
    m: f64,
    ip: f64,
    k: f64,
}

fn main() {}
