//! The engineering description of a shaft element and its section properties.

use std::f64::consts::PI;

use super::error::ShaftError;

/// The shear coefficient κ of the hollow circular section.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum ShearCoefficient {
    /// Cowper (1966), the default: κ = 6(1+ν)(1+r²)² / ((7+6ν)(1+r²)² + (20+12ν)r²), r = id/od.
    #[default]
    Cowper,
    /// Hutchinson (2001): κ = 6(1+ν)(1+r²)² / ((1+r²)²(7+12ν+4ν²) + 4r²(5+6ν+2ν²)), the form
    /// the issue specifies and ROSS 3.1's 8-DOF `ShaftElement` uses (Hutchinson's paper has
    /// (1+ν)² in the numerator).
    Hutchinson,
    /// κ given directly.
    Value(f64),
}

impl std::str::FromStr for ShearCoefficient {
    type Err = ShaftError;

    /// `"cowper"`, `"hutchinson"` (any case) or a number (κ itself).
    fn from_str(s: &str) -> Result<Self, ShaftError> {
        match s.trim().to_ascii_lowercase().as_str() {
            "cowper" => Ok(ShearCoefficient::Cowper),
            "hutchinson" => Ok(ShearCoefficient::Hutchinson),
            other => other
                .parse::<f64>()
                .map(ShearCoefficient::Value)
                .map_err(|_| ShaftError::UnknownShearCoefficient {
                    given: s.to_string(),
                }),
        }
    }
}

/// A uniform hollow circular shaft element (SI units), node 0 at z = 0 and node 1 at z = L.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShaftElement {
    /// Length L (m).
    pub length: f64,
    /// Outer diameter (m).
    pub od: f64,
    /// Inner diameter (m); 0 for a solid shaft.
    pub id: f64,
    /// Density ρ (kg/m³).
    pub rho: f64,
    /// Young's modulus E (Pa).
    pub e: f64,
    /// Shear modulus G (Pa); ν = E/(2G) − 1.
    pub g: f64,
    /// How κ is obtained.
    pub shear_coefficient: ShearCoefficient,
    /// Shear deformation (Timoshenko); `false` sets Φ = 0 (Euler–Bernoulli).
    pub shear: bool,
    /// The rotary inertia ρI of the sections in M.
    pub rotary_inertia: bool,
    /// The gyroscopic matrix G of the spinning sections.
    pub gyroscopic: bool,
}

impl ShaftElement {
    /// The cross-section area A = π(od² − id²)/4.
    pub fn area(&self) -> f64 {
        PI * (self.od.powi(2) - self.id.powi(2)) / 4.0
    }

    /// The diametral second moment of area I = π(od⁴ − id⁴)/64.
    pub fn second_moment(&self) -> f64 {
        PI * (self.od.powi(4) - self.id.powi(4)) / 64.0
    }

    /// The shear modulus G = E/(2(1+ν)) of a material given by E and Poisson's ratio ν.
    pub fn shear_modulus(e: f64, poisson: f64) -> f64 {
        e / (2.0 * (1.0 + poisson))
    }

    /// Poisson's ratio ν = E/(2G) − 1 (negative for a mass-only sleeve material with G = E).
    pub fn poisson(&self) -> f64 {
        self.e / (2.0 * self.g) - 1.0
    }

    /// The shear coefficient κ of the section (see [`ShearCoefficient`]).
    pub fn kappa(&self) -> f64 {
        let nu = self.poisson();
        let r2 = (self.id / self.od).powi(2);
        let s2 = (1.0 + r2).powi(2);
        match self.shear_coefficient {
            ShearCoefficient::Cowper => {
                6.0 * (1.0 + nu) * s2 / ((7.0 + 6.0 * nu) * s2 + (20.0 + 12.0 * nu) * r2)
            }
            ShearCoefficient::Hutchinson => {
                let a = 7.0 + 12.0 * nu + 4.0 * nu * nu;
                let b = 5.0 + 6.0 * nu + 2.0 * nu * nu;
                6.0 * (1.0 + nu) * s2 / (s2 * a + 4.0 * r2 * b)
            }
            ShearCoefficient::Value(k) => k,
        }
    }

    /// The shear parameter Φ = 12EI/(κGAL²); 0 when `shear` is off.
    pub fn phi(&self) -> f64 {
        if !self.shear {
            return 0.0;
        }
        12.0 * self.e * self.second_moment()
            / (self.kappa() * self.g * self.area() * self.length.powi(2))
    }

    /// Checks the geometry and material: finite values, positive length, outer diameter and
    /// shear modulus, non-negative density and Young's modulus, `0 ≤ id < od`, and (with
    /// shear) a positive shear coefficient.
    pub fn check(&self) -> Result<(), ShaftError> {
        let fields = [
            ("length", self.length),
            ("od", self.od),
            ("id", self.id),
            ("rho", self.rho),
            ("e", self.e),
            ("g", self.g),
        ];
        for (name, value) in fields {
            if !value.is_finite() {
                return Err(ShaftError::NonFinite { name, value });
            }
        }
        for (name, value) in fields {
            // ρ = 0 (a massless shaft, the seed rotor) and E = 0 (a mass-only layer) are valid.
            let zero_ok = matches!(name, "rho" | "e");
            if name != "id" && (value < 0.0 || (value == 0.0 && !zero_ok)) {
                return Err(ShaftError::NotPositive { name, value });
            }
        }
        if self.id < 0.0 || self.id >= self.od {
            return Err(ShaftError::BadDiameters {
                od: self.od,
                id: self.id,
            });
        }
        if self.shear {
            let kappa = self.kappa();
            if !(kappa.is_finite() && kappa > 0.0) {
                return Err(ShaftError::BadShearCoefficient {
                    kappa,
                    poisson: self.poisson(),
                });
            }
        }
        Ok(())
    }
}
