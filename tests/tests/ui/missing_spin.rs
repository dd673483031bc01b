use rotorgen::Model;

#[derive(Model)]
#[rotorgen(coordinates = [theta_x, theta_y])]
#[rotorgen(kinetic = 0.5 * it * (dot(theta_x).powi(2) + dot(theta_y).powi(2)))]
#[rotorgen(potential = 0.5 * k * (theta_x.powi(2) + theta_y.powi(2)))]
#[rotorgen(gyroscopic(theta_x, theta_y, ip))]
struct Disk {
    it: f64,
    ip: f64,
    k: f64,
}

fn main() {}
