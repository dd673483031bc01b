use rotorgen::Model;

// Every metadata mistake at once: each error points at its own value.
#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * m * dot(x).powi(2), potential = 0.5 * k * x.powi(2))]
#[rotorgen(description = 42)]
#[rotorgen(speed_range_rpm = (30000, 0))]
#[rotorgen(operating_range_rpm = (-100, 3000))]
struct Oscillator {
    m: f64,
    k: f64,
}

#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * m * dot(x).powi(2), potential = 0.5 * k * x.powi(2))]
#[rotorgen(speed_range_rpm = (0, 3000))]
#[rotorgen(operating_range_rpm = (0, fast))]
#[rotorgen(description = "one", description = "two")]
#[rotorgen(speed_range_rpm = (0, 1000))]
struct Repeated {
    m: f64,
    k: f64,
}

#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = 0.5 * m * dot(x).powi(2), potential = 0.5 * k * x.powi(2))]
#[rotorgen(speed_range_rpm = (0, 3000, 6000), operating_range_rpm = 3000)]
struct NotPairs {
    m: f64,
    k: f64,
}

fn main() {}
