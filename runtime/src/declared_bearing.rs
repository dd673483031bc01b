//! The bearings a model declares, as data: their names, coordinate pairs and coefficients,
//! and how to replace those coefficients in the system matrices.
//!
//! Every kind of model reports its bearings through
//! [`DynMatrices::declared_bearings`](crate::DynMatrices::declared_bearings): macro models
//! from `#[rotorgen(bearing(x, y, field))]` and `seal(x, y, field)` (generated as
//! [`ModelInfo::bearings`] and [`ModelInfo::seals`]), model files from `[[bearings]]`,
//! station rotors from their bearings. A bearing enters the equations only as its 2×2
//! stiffness and damping on its x–y pair, so replacing its coefficients is exact on the
//! matrices: subtract what it contributes, add the new ones ([`replace_bearings`]).
//!
//! [`ModelInfo::bearings`]: crate::ModelInfo::bearings
//! [`ModelInfo::seals`]: crate::ModelInfo::seals

use std::fmt;
use std::sync::Arc;

use crate::Bearing;
use crate::error::ModelError;
use crate::state_space::SystemMatrices;

/// A bearing as `#[derive(Model)]` generates it: name, coordinate pair, coefficient keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BearingInfo {
    /// Its name: the parameter prefix (`bearing1` for `bearing1.kxx`, …).
    pub name: &'static str,
    /// The index of its x coordinate.
    pub x: usize,
    /// The index of its y coordinate.
    pub y: usize,
    /// The parameter keys of its coefficients, in the order of [`Bearing::FIELDS`].
    pub coefficients: [&'static str; 8],
}

/// What a declared support is: a bearing (it holds the rotor) or a seal (an annular seal,
/// whose linear coefficients act on the rotor but which is not a support). The undamped
/// critical speed map (`analysis::ucs`) replaces bearings by springs and leaves seals out.
/// Station files and JSON: `"bearing"`, `"seal"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum BearingKind {
    /// A bearing (the default).
    #[default]
    Bearing,
    /// A seal.
    Seal,
}

impl BearingKind {
    /// The names as written in files: `"bearing"`, `"seal"`.
    pub const NAMES: [&'static str; 2] = ["bearing", "seal"];

    /// Its name as written in files.
    pub fn name(self) -> &'static str {
        match self {
            BearingKind::Bearing => "bearing",
            BearingKind::Seal => "seal",
        }
    }

    /// The kind of a name of [`NAMES`](BearingKind::NAMES).
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "bearing" => Some(BearingKind::Bearing),
            "seal" => Some(BearingKind::Seal),
            _ => None,
        }
    }
}

/// The coefficients of one bearing as a function of the spin speed (rad/s).
pub type CoefficientsAt = Arc<dyn Fn(f64) -> Result<Bearing, ModelError> + Send + Sync>;

/// One bearing a model declares.
///
/// ```
/// use rotorgen::{Bearing, DeclaredBearing};
/// let b = DeclaredBearing::constant("b1", 0, 1, Bearing::isotropic(1.0e6, 10.0));
/// assert_eq!(b.coefficients_at(100.0).unwrap().kyy, 1.0e6);
/// assert!(b.parameters.is_none());
/// ```
#[derive(Clone)]
pub struct DeclaredBearing {
    /// Its name: the parameter prefix of a macro or file model (`bearing1`), the `name` of a
    /// station rotor's bearing (or `bearings[i]` when it has none).
    pub name: String,
    /// The index of its x coordinate (into the model's DOF names).
    pub x: usize,
    /// The index of its y coordinate.
    pub y: usize,
    /// The parameter keys of its eight coefficients (order of [`Bearing::FIELDS`]) when they
    /// are parameters of the model (macro and file models): setting them replaces the
    /// coefficients in the model itself. `None` for station rotors (their bearings are
    /// changed through the rotor's spec and builder).
    pub parameters: Option<[String; 8]>,
    /// Its coefficients at a speed.
    pub coefficients: CoefficientsAt,
    /// A bearing or a seal, as declared (`kind = "seal"` in a station file); a bearing when
    /// the declaration does not say.
    pub kind: BearingKind,
}

impl DeclaredBearing {
    /// A bearing whose coefficients do not depend on the speed.
    pub fn constant(name: &str, x: usize, y: usize, coefficients: Bearing) -> Self {
        DeclaredBearing {
            name: name.to_string(),
            x,
            y,
            parameters: None,
            coefficients: Arc::new(move |_| Ok(coefficients)),
            kind: BearingKind::Bearing,
        }
    }

    /// The same support declared as `kind`.
    pub fn with_kind(mut self, kind: BearingKind) -> Self {
        self.kind = kind;
        self
    }

    /// Whether it is a seal ([`BearingKind::Seal`]).
    pub fn is_seal(&self) -> bool {
        self.kind == BearingKind::Seal
    }

    /// Its coefficients at spin speed `spin` (rad/s).
    pub fn coefficients_at(&self, spin: f64) -> Result<Bearing, ModelError> {
        (self.coefficients)(spin)
    }
}

impl fmt::Debug for DeclaredBearing {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("DeclaredBearing")
            .field("name", &self.name)
            .field("x", &self.x)
            .field("y", &self.y)
            .field("parameters", &self.parameters)
            .field("kind", &self.kind)
            .finish_non_exhaustive()
    }
}

/// Adds `sign` times the bearing `b` on the pair `(x, y)` to K and C_b.
fn add_pair(mats: &mut SystemMatrices, x: usize, y: usize, b: &Bearing, sign: f64) {
    let k = &mut mats.stiffness;
    k[(x, x)] += sign * b.kxx;
    k[(x, y)] += sign * b.kxy;
    k[(y, x)] += sign * b.kyx;
    k[(y, y)] += sign * b.kyy;
    let c = &mut mats.damping;
    c[(x, x)] += sign * b.cxx;
    c[(x, y)] += sign * b.cxy;
    c[(y, x)] += sign * b.cyx;
    c[(y, y)] += sign * b.cyy;
}

/// Replaces, in `mats` (the model's matrices at `spin`, rad/s), the coefficients of each of
/// `bearings` by `with(i, bearing)`: K and C_b lose what the bearing contributes at `spin`
/// and gain the new coefficients. A bearing whose DOFs are outside the matrices is a
/// [`ModelError::Shape`].
///
/// ```
/// use nalgebra::DMatrix;
/// use rotorgen::{Bearing, DeclaredBearing, SystemMatrices, replace_bearings};
/// let old = Bearing::isotropic(5.0, 1.0);
/// let mut mats = SystemMatrices {
///     mass: DMatrix::identity(2, 2),
///     damping: DMatrix::from_diagonal_element(2, 2, 1.0),
///     gyroscopic: DMatrix::zeros(2, 2),
///     stiffness: DMatrix::from_diagonal_element(2, 2, 7.0), // 2 of shaft + 5 of bearing
/// };
/// let b = [DeclaredBearing::constant("b", 0, 1, old)];
/// replace_bearings(&mut mats, 0.0, &b, |_, _| Bearing::isotropic(100.0, 0.0))?;
/// assert_eq!((mats.stiffness[(0, 0)], mats.damping[(1, 1)]), (102.0, 0.0));
/// # Ok::<(), rotorgen::ModelError>(())
/// ```
pub fn replace_bearings(
    mats: &mut SystemMatrices,
    spin: f64,
    bearings: &[DeclaredBearing],
    mut with: impl FnMut(usize, &DeclaredBearing) -> Bearing,
) -> Result<(), ModelError> {
    let n = mats.ndof();
    for (i, b) in bearings.iter().enumerate() {
        if b.x >= n || b.y >= n {
            return Err(ModelError::Shape {
                name: format!("bearing {}", b.name),
                rows: b.x.max(b.y) + 1,
                cols: b.x.max(b.y) + 1,
                expected: n,
            });
        }
        let old = b.coefficients_at(spin)?;
        add_pair(mats, b.x, b.y, &old, -1.0);
        let new = with(i, b);
        add_pair(mats, b.x, b.y, &new, 1.0);
    }
    Ok(())
}

/// The declared bearings of a macro model ([`ModelInfo::bearings`](crate::ModelInfo::bearings)),
/// with coefficients read from its parameters now, each a seal when
/// [`ModelInfo::seals`](crate::ModelInfo::seals) names it. (Every generated key is a
/// parameter of the model, so none is left out in practice.)
pub fn bearings_of_model<T: crate::ModelInfo + ?Sized>(model: &T) -> Vec<DeclaredBearing> {
    let seals = model.seals();
    model
        .bearings()
        .iter()
        .filter_map(|b| {
            let keys = b.coefficients.map(str::to_string);
            let d = from_parameters(b.name, b.x, b.y, keys, |k| model.param(k)).ok()?;
            Some(d.with_kind(if seals.contains(&b.name) {
                BearingKind::Seal
            } else {
                BearingKind::Bearing
            }))
        })
        .collect()
}

/// A bearing whose coefficients are the parameters `keys`, read with `value` now.
pub fn from_parameters(
    name: &str,
    x: usize,
    y: usize,
    keys: [String; 8],
    mut value: impl FnMut(&str) -> Result<f64, ModelError>,
) -> Result<DeclaredBearing, ModelError> {
    let mut c = [0.0; 8];
    for (v, k) in c.iter_mut().zip(&keys) {
        *v = value(k)?;
    }
    let mut b = DeclaredBearing::constant(name, x, y, Bearing::from_array(c));
    b.parameters = Some(keys);
    Ok(b)
}

#[cfg(all(test, feature = "files"))]
mod tests {
    use super::*;
    use crate::DynMatrices;
    use crate::rotor::{MaterialSpec, Rotor, ShaftSpec};

    /// A station rotor's declared bearings sit on (x, y) of their nodes, and replacing them
    /// by nothing leaves exactly the shaft matrices.
    #[test]
    fn a_station_rotors_bearings_replaced_by_nothing_leave_the_shaft() {
        let b = Bearing {
            kxy: 3.0e5,
            cyx: 7.0,
            ..Bearing::isotropic(2.0e7, 400.0)
        };
        let rotor = Rotor::builder()
            .material(MaterialSpec::with_poisson("steel", 7800.0, 2.0e11, 0.3))
            .shaft(ShaftSpec::new(0, 0.3, 0.05, 0.0, "steel"))
            .shaft(ShaftSpec::new(1, 0.3, 0.05, 0.0, "steel"))
            .bearing(0, &b)
            .bearing(2, &b)
            .build()
            .unwrap();
        let declared = rotor.declared_bearings();
        let pairs: Vec<(usize, usize)> = declared.iter().map(|d| (d.x, d.y)).collect();
        assert_eq!(pairs, [(0, 1), (8, 9)]);
        assert!(declared.iter().all(|d| d.parameters.is_none()));
        let mut m = rotor.matrices_at(100.0).unwrap();
        replace_bearings(&mut m, 100.0, &declared, |_, _| Bearing::default()).unwrap();
        let shaft = rotor.shaft_matrices();
        assert!((&m.stiffness - &shaft.stiffness).amax() <= 1e-9 * shaft.stiffness.amax());
        assert_eq!(m.damping.amax(), 0.0);
    }
}
