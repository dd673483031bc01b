//! The linear 8-coefficient bearing.

/// A linear bearing (or seal) acting on one x–y pair of coordinates.
///
/// The force it applies to the journal is
/// `fx = −kxx x − kxy y − cxx ẋ − cxy ẏ`, `fy = −kyx x − kyy y − cyx ẋ − cyy ẏ`.
/// Declared on a model with `#[rotorgen(bearing(x1, y1, field))]`, where `field: Bearing`.
///
/// ```
/// let b = rotorgen::Bearing::isotropic(1.0e7, 2000.0);
/// assert_eq!(b.kyy, 1.0e7);
/// assert_eq!(b.kxy, 0.0);
/// ```
///
/// With the `serde` feature, `Serialize` and `Deserialize` (the eight coefficients by name).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Bearing {
    /// Direct stiffness x (N/m).
    pub kxx: f64,
    /// Cross-coupled stiffness, x force per y displacement (N/m).
    pub kxy: f64,
    /// Cross-coupled stiffness, y force per x displacement (N/m).
    pub kyx: f64,
    /// Direct stiffness y (N/m).
    pub kyy: f64,
    /// Direct damping x (N s/m).
    pub cxx: f64,
    /// Cross-coupled damping, x force per y velocity (N s/m).
    pub cxy: f64,
    /// Cross-coupled damping, y force per x velocity (N s/m).
    pub cyx: f64,
    /// Direct damping y (N s/m).
    pub cyy: f64,
}

impl Bearing {
    /// The names of the eight coefficients, in declaration order.
    pub const FIELDS: [&'static str; 8] = ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"];

    /// An isotropic bearing: equal direct stiffness `k` and damping `c`, no cross-coupling.
    pub fn isotropic(k: f64, c: f64) -> Self {
        Bearing {
            kxx: k,
            kyy: k,
            cxx: c,
            cyy: c,
            ..Bearing::default()
        }
    }

    /// The coefficients as an array in the order of [`Bearing::FIELDS`].
    pub fn to_array(&self) -> [f64; 8] {
        [
            self.kxx, self.kxy, self.kyx, self.kyy, self.cxx, self.cxy, self.cyx, self.cyy,
        ]
    }

    /// The bearing with the coefficients `c`, in the order of [`Bearing::FIELDS`] (the inverse
    /// of [`to_array`](Bearing::to_array)).
    pub fn from_array(c: [f64; 8]) -> Self {
        let [kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy] = c;
        Bearing {
            kxx,
            kxy,
            kyx,
            kyy,
            cxx,
            cxy,
            cyx,
            cyy,
        }
    }

    /// A mutable reference to the coefficient named `name` (one of [`Bearing::FIELDS`]).
    pub fn field_mut(&mut self, name: &str) -> Option<&mut f64> {
        Some(match name {
            "kxx" => &mut self.kxx,
            "kxy" => &mut self.kxy,
            "kyx" => &mut self.kyx,
            "kyy" => &mut self.kyy,
            "cxx" => &mut self.cxx,
            "cxy" => &mut self.cxy,
            "cyx" => &mut self.cyx,
            "cyy" => &mut self.cyy,
            _ => return None,
        })
    }
}

#[cfg(all(test, feature = "serde", feature = "analysis"))]
mod serde_tests {
    use super::Bearing;

    #[test]
    fn round_trips_through_json_by_coefficient_name() {
        let b = Bearing {
            kxy: 2.0e6,
            cyx: -30.0,
            ..Bearing::isotropic(1.0e7, 2000.0)
        };
        let json = serde_json::to_string(&b).expect("serializable");
        assert!(json.contains("\"kxy\":2000000.0"), "{json}");
        let back: Bearing = serde_json::from_str(&json).expect("deserializable");
        assert_eq!(back, b);
    }
}
