//! Every form of the `#[rotorgen(...)]` syntax, on small models whose matrices are known.

use rotorgen::{LinearModel, Model, ModelInfo};

/// The Jeffcott rotor in the direct form, `m ẍ = −k x − c ẋ`.
#[derive(Model)]
#[rotorgen(coordinates = [x, y])]
#[rotorgen(
    equation(x) = m * ddot(x) => -k * x - c * dot(x),
    equation(y) = m * ddot(y) => -k * y - c * dot(y),
)]
struct DirectJeffcott {
    m: f64,
    k: f64,
    c: f64,
}

#[test]
fn direct_form() {
    let j = DirectJeffcott {
        m: 2.0,
        k: 800.0,
        c: 4.0,
    };
    assert_eq!(j.mass()[(1, 1)], 2.0);
    assert_eq!(j.stiffness()[(0, 0)], 800.0);
    assert_eq!(j.damping()[(1, 1)], 4.0);
    assert_eq!(j.stiffness()[(0, 1)], 0.0);
    assert_eq!(j.spin_symbol(), None);
}

/// A disk on a shaft: a nested parameter struct, a definition, `self.` paths, repeated
/// energies (summed), and a renamed time with a harmonic force.
#[derive(Clone, Copy)]
struct Disk {
    m: f64,
    it: f64,
}

#[derive(Model)]
#[rotorgen(coordinates = [x, theta], spin = w, time = tau)]
#[rotorgen(define(v2 = dot(x).powi(2)))]
#[rotorgen(kinetic = 0.5 * disk.m * v2, kinetic = 0.5 * self.disk.it * dot(theta).powi(2))]
#[rotorgen(potential = 0.5 * k * x.powi(2), potential = 0.5 * kt * (theta - a * x).powi(2))]
#[rotorgen(force(x) = u * w.powi(2) * (w * tau).cos())]
#[rotorgen(crate = ::rotorgen)]
struct WithDisk {
    #[rotorgen(params(m, it))]
    disk: Disk,
    k: f64,
    kt: f64,
    a: f64,
    u: f64,
}

#[test]
fn nested_parameters_definitions_and_forcing() {
    let d = WithDisk {
        disk: Disk { m: 3.0, it: 0.5 },
        k: 10.0,
        kt: 4.0,
        a: 0.25,
        u: 1e-3,
    };
    assert_eq!(d.mass()[(0, 0)], 3.0);
    assert_eq!(d.mass()[(1, 1)], 0.5);
    let k = d.stiffness();
    assert_eq!(k[(0, 0)], 10.0 + 4.0 * 0.25 * 0.25);
    assert_eq!(k[(0, 1)], -4.0 * 0.25);
    assert_eq!(k[(1, 0)], k[(0, 1)]);
    assert_eq!(d.param("disk.it"), Ok(0.5));
    let keys: Vec<&str> = d.params().iter().map(|p| p.key).collect();
    assert_eq!(keys, ["disk.m", "disk.it", "k", "kt", "a", "u"]);
    assert!(d.params()[0].positive && d.params()[1].positive);
    let forcing = WithDisk::equations().forcing;
    assert_eq!(forcing.entries.len(), 1);
    assert!(
        forcing.entries[0].2.contains("cos(w*tau)"),
        "{:?}",
        forcing.entries
    );
    assert!(
        forcing.text.starts_with("[ u*w^2*cos(w*tau) ]"),
        "{}",
        forcing.text
    );
    assert!(
        forcing.latex.contains(r"\cos\left(w \tau\right)"),
        "{}",
        forcing.latex
    );
}

/// The potential as an integral over an integration variable.
#[derive(Model)]
#[rotorgen(coordinates = [x], variables = [z])]
#[rotorgen(kinetic = 0.5 * m * dot(x).powi(2))]
#[rotorgen(potential = integrate(0.5 * k * (x * z / l).powi(2), z, 0, l) * 3 / l)]
struct Integrated {
    m: f64,
    k: f64,
    l: f64,
}

#[test]
fn integration_variables() {
    let s = Integrated {
        m: 1.0,
        k: 7.0,
        l: 0.3,
    };
    // ∫₀ˡ (z/l)² dz = l/3
    assert_eq!(s.stiffness()[(0, 0)], 7.0);
}

/// Large numbers, negative and rational coefficients survive exactly into the code.
#[derive(Model)]
#[rotorgen(coordinates = [x])]
#[rotorgen(kinetic = m * dot(x).powi(2) / 6)]
#[rotorgen(potential = 1.0e7 * x.powi(2) / 3.0 + k / 1e-3 * x.powi(2))]
struct Rationals {
    m: f64,
    k: f64,
}

#[test]
fn exact_coefficients() {
    let r = Rationals { m: 3.0, k: 2.0 };
    assert_eq!(r.mass()[(0, 0)], 1.0);
    let expected = 2.0e7 / 3.0 + 4000.0;
    assert!((r.stiffness()[(0, 0)] - expected).abs() <= 1e-9 * expected);
    assert!(
        Rationals::generated_source().contains("(20000000.0 / 3.0)"),
        "{}",
        Rationals::generated_source()
    );
}
