use rotorgen::Model;

#[derive(Model)]
#[rotorgen(coordinates = [x], kinetic = 0.5 * m * dot(x).powi(2), potential = 0.5 * k * x * x)]
#[rotorgen(speed_range_rpm = (0, 30000, 5))]
#[rotorgen(operating_range_rpm = (9000, 3000))]
#[rotorgen(description = 12)]
struct NotTwoNumbers {
    m: f64,
    k: f64,
}

#[derive(Model)]
#[rotorgen(coordinates = [x], kinetic = 0.5 * m * dot(x).powi(2), potential = 0.5 * k * x * x)]
#[rotorgen(speed_range_rpm = (-100, 3000), operating_range_rpm = (1000, 1000))]
#[rotorgen(speed_range_rpm = (0, "fast"))]
struct Negative {
    m: f64,
    k: f64,
}

fn main() {}
