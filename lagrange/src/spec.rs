//! A model declaration, as the front ends hand it to the engine.

use crate::ast::{Ast, Loc};

/// A declared name and where it was declared.
#[derive(Debug, Clone, PartialEq)]
pub struct Decl {
    /// The name (`x1`, `theta_x`, `bearing1.kxx`).
    pub name: String,
    /// Its location.
    pub loc: Loc,
}

impl Decl {
    /// A new declaration.
    pub fn new(name: impl Into<String>, loc: Loc) -> Self {
        Decl {
            name: name.into(),
            loc,
        }
    }
}

/// A generalized force `Q_q += value` on coordinate `coordinate`.
#[derive(Debug, Clone, PartialEq)]
pub struct ForceDecl {
    /// The coordinate the force acts on.
    pub coordinate: Decl,
    /// The force (a function of coordinates, velocities, parameters, spin and time).
    pub value: Ast,
}

/// A linear 8-coefficient bearing on an x–y pair:
/// `Q_x += −kxx x − kxy y − cxx ẋ − cxy ẏ`, `Q_y += −kyx x − kyy y − cyx ẋ − cyy ẏ`.
#[derive(Debug, Clone, PartialEq)]
pub struct BearingDecl {
    /// The x coordinate.
    pub x: Decl,
    /// The y coordinate.
    pub y: Decl,
    /// Parameter keys of kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy, in that order.
    pub coefficients: [String; 8],
    /// Where the bearing was declared.
    pub loc: Loc,
    /// Declared as a seal (`seal(x, y, field)`, `kind = "seal"`): its coefficients act on
    /// the rotor like a bearing's, but it is not a support (the undamped critical speed map
    /// leaves it out).
    pub seal: bool,
}

impl BearingDecl {
    /// The coefficient names in the order of [`BearingDecl::coefficients`].
    pub const FIELDS: [&'static str; 8] = ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"];

    /// A bearing whose coefficients are the fields of the nested parameter `prefix`
    /// (`prefix.kxx`, …).
    pub fn with_prefix(x: Decl, y: Decl, prefix: &str, loc: Loc) -> Self {
        let coefficients = Self::FIELDS.map(|f| format!("{prefix}.{f}"));
        BearingDecl {
            x,
            y,
            coefficients,
            loc,
            seal: false,
        }
    }

    /// The same declaration as a seal ([`BearingDecl::seal`]).
    pub fn as_seal(mut self) -> Self {
        self.seal = true;
        self
    }
}

/// The gyroscopic moments of a spinning disk on its tilt pair:
/// `Q_θx += −IP Ω θ̇y`, `Q_θy += +IP Ω θ̇x` (right-handed tilts, spin about +z).
#[derive(Debug, Clone, PartialEq)]
pub struct GyroscopicDecl {
    /// Tilt about x.
    pub theta_x: Decl,
    /// Tilt about y.
    pub theta_y: Decl,
    /// The polar moment of inertia IP (an expression, usually one parameter).
    pub polar_inertia: Ast,
    /// Where it was declared.
    pub loc: Loc,
}

/// One Newton–Euler equation `lhs = rhs` for a coordinate (the direct F = ma form):
/// its residual `lhs − rhs` is that coordinate's equation of motion.
#[derive(Debug, Clone, PartialEq)]
pub struct NewtonDecl {
    /// The coordinate this equation belongs to.
    pub coordinate: Decl,
    /// The inertia side (`m1 * ddot(x1)`).
    pub lhs: Ast,
    /// The sum of forces or moments.
    pub rhs: Ast,
}

/// A named sub-expression (`define(wx = ...)`), usable in later expressions.
#[derive(Debug, Clone, PartialEq)]
pub struct Definition {
    /// The name it binds.
    pub name: Decl,
    /// Its value.
    pub value: Ast,
}

/// A whole model declaration.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelSpec {
    /// The model's name.
    pub name: String,
    /// The generalized coordinates, in order.
    pub coordinates: Vec<Decl>,
    /// The parameters (nonzero reals), in order.
    pub params: Vec<Decl>,
    /// The spin-speed symbol, if any.
    pub spin: Option<Decl>,
    /// The name of the time variable (default `t`).
    pub time: Option<Decl>,
    /// Integration variables (e.g. the axial position `z`), bound by
    /// `integrate(f, z, lo, hi)`.
    pub variables: Vec<Decl>,
    /// Named sub-expressions, in order (each may use the earlier ones).
    pub definitions: Vec<Definition>,
    /// Kinetic energy terms (summed).
    pub kinetic: Vec<Ast>,
    /// Potential energy terms (summed).
    pub potential: Vec<Ast>,
    /// Generalized forces.
    pub forces: Vec<ForceDecl>,
    /// Linear bearings.
    pub bearings: Vec<BearingDecl>,
    /// Gyroscopic disks.
    pub gyroscopic: Vec<GyroscopicDecl>,
    /// Coordinates declared as angles (rad; the others are lengths, m). The coordinates of
    /// every [`GyroscopicDecl`] are angles without being listed here. The analyses read the
    /// result from [`Derivation::angles`](crate::Derivation::angles), never from names.
    pub angles: Vec<Decl>,
    /// Direct Newton–Euler equations (instead of T, V and Q).
    pub newton: Vec<NewtonDecl>,
}
