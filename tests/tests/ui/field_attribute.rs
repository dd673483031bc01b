use rotorgen::Model;

#[derive(Clone, Copy)]
struct Disk {
    m: f64,
}

#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * disk.m * dot(x).powi(2))]
#[rotorgen(potential = 0.5 * k * x.powi(2))]
struct Oscillator {
    #[rotorgen(param(m))]
    disk: Disk,
    #[rotorgen(params(k))]
    k: f64,
}

fn main() {}
