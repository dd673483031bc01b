use rotorgen::Model;

#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * m * dot(x).powi(2))]
#[rotorgen(potential = 0.5 * k * x.powi(2))]
struct Oscillator<T> {
    m: f64,
    k: f64,
    tag: std::marker::PhantomData<T>,
}

fn main() {}
