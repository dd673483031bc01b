//! Typed errors of the engine, each with the location of the user's source at fault.

use crate::ast::Loc;

/// An engine error: what went wrong, and where (when it can be pinned to a source node).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{kind}")]
pub struct Error {
    /// Where in the user's declaration, if known.
    pub loc: Option<Loc>,
    /// What went wrong.
    pub kind: ErrorKind,
}

impl Error {
    /// An error at a location.
    pub fn at(loc: Loc, kind: ErrorKind) -> Self {
        Error {
            loc: Some(loc),
            kind,
        }
    }

    /// An error without a location.
    pub fn new(kind: ErrorKind) -> Self {
        Error { loc: None, kind }
    }
}

fn describe_twice(first: &str, second: &str) -> String {
    if first == second {
        format!("both times as {first}")
    } else {
        format!("as {first} and as {second}")
    }
}

/// Every kind of engine error.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ErrorKind {
    /// A symbol that is neither a coordinate, a parameter, the spin speed, the time nor a
    /// definition.
    #[error(
        "unknown symbol `{name}`: it is not a coordinate, a parameter, the spin speed, the time or a definition{hint}"
    )]
    UnknownSymbol {
        /// The symbol.
        name: String,
        /// A suggestion (may be empty), e.g. "; did you mean `theta_x`?".
        hint: String,
    },
    /// A name declared twice (two coordinates, a coordinate and a parameter, ...).
    #[error("`{name}` is declared twice ({})", describe_twice(first, second))]
    Duplicate {
        /// The name.
        name: String,
        /// What it was first.
        first: String,
        /// What it was declared as again.
        second: String,
    },
    /// A function the engine does not know.
    #[error("unsupported function `{name}`: the engine knows sin, cos, powi, dot and ddot")]
    UnsupportedFunction {
        /// The function's name.
        name: String,
    },
    /// A function called with the wrong number of arguments.
    #[error("`{name}` takes {expected} argument(s), got {got}")]
    Arity {
        /// The function's name.
        name: String,
        /// How many it takes.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// `dot(...)`/`ddot(...)` of something that is not a coordinate.
    #[error("`{func}` takes a generalized coordinate, and `{arg}` is not one")]
    NotACoordinate {
        /// `dot` or `ddot`.
        func: String,
        /// What was given.
        arg: String,
    },
    /// A numeric literal that cannot be read.
    #[error("cannot read the number `{text}`")]
    BadNumber {
        /// The literal.
        text: String,
    },
    /// A `powi` exponent that is not an integer constant.
    #[error("the exponent of `powi` must be an integer constant")]
    NonIntegerPower,
    /// Division by something that is not built of parameters and numbers.
    #[error(
        "division by `{what}`: only products and sums of parameters and numbers can be divided by (not coordinates, velocities, time or integration variables)"
    )]
    BadDivision {
        /// The divisor, printed.
        what: String,
    },
    /// Division by zero.
    #[error("division by zero")]
    DivisionByZero,
    /// A negative power of a coordinate, velocity or function: not analytic at equilibrium.
    #[error(
        "`{what}` has a negative power: the equations would not be analytic at q = 0, so a linearization does not exist"
    )]
    NonAnalytic {
        /// The atom, printed.
        what: String,
    },
    /// T is not a quadratic form in the velocities.
    #[error(
        "the kinetic energy is not quadratic in the velocities: the term `{term}` has degree {degree} in them"
    )]
    KineticNotQuadratic {
        /// The offending term.
        term: String,
        /// Its degree in the velocities.
        degree: u32,
    },
    /// A velocity inside a function in the kinetic energy, or anywhere in V.
    #[error("the {energy} energy uses a velocity where it cannot: `{term}`")]
    VelocityMisplaced {
        /// "kinetic" or "potential".
        energy: String,
        /// The offending term.
        term: String,
    },
    /// An acceleration in an energy.
    #[error("the {energy} energy depends on an acceleration: `{term}`")]
    AccelerationInEnergy {
        /// "kinetic" or "potential".
        energy: String,
        /// The offending term.
        term: String,
    },
    /// A generalized force that depends on accelerations.
    #[error(
        "the generalized force on `{coordinate}` depends on an acceleration (`{term}`); move inertia terms into the kinetic energy"
    )]
    ForceDependsOnAcceleration {
        /// The coordinate.
        coordinate: String,
        /// The offending term.
        term: String,
    },
    /// V has a term linear in the coordinates: q = 0 is not an equilibrium.
    #[error(
        "the potential energy has a term linear in the coordinates (`{term}`): measure the coordinates from the static equilibrium"
    )]
    LinearPotential {
        /// The offending term.
        term: String,
    },
    /// A term that is not linear in q, q̇, q̈ where linear equations are required.
    #[error(
        "the equation of `{coordinate}` has a nonlinear term `{term}`; the direct form must be linear in q, q̇, q̈"
    )]
    Nonlinear {
        /// The coordinate.
        coordinate: String,
        /// The offending term.
        term: String,
    },
    /// A coefficient of M, C or K depends on time: a parametric system.
    #[error(
        "the {matrix} entry ({row}, {col}) depends on time (`{entry}`): the system is parametric (time-varying), which the linear time-invariant path does not support"
    )]
    TimeVarying {
        /// Which matrix.
        matrix: String,
        /// Row coordinate.
        row: String,
        /// Column coordinate.
        col: String,
        /// The entry, printed.
        entry: String,
    },
    /// A coefficient that depends on the spin speed where that is not supported.
    #[error(
        "the {matrix} entry ({row}, {col}) depends on the spin speed as `{entry}`; only C may, and only linearly (C = C_b + Ω G)"
    )]
    SpinDependence {
        /// Which matrix.
        matrix: String,
        /// Row coordinate.
        row: String,
        /// Column coordinate.
        col: String,
        /// The entry, printed.
        entry: String,
    },
    /// A matrix coefficient that contains `sin`/`cos` of parameters (not supported in
    /// generated code yet).
    #[error(
        "the {matrix} entry ({row}, {col}) contains a function of the parameters (`{entry}`), which generated code does not support; introduce a parameter for it"
    )]
    UnsupportedCoefficient {
        /// Which matrix.
        matrix: String,
        /// Row coordinate.
        row: String,
        /// Column coordinate.
        col: String,
        /// The entry, printed.
        entry: String,
    },
    /// An integral the engine cannot do exactly.
    #[error(
        "`integrate` needs a polynomial in the integration variable (no division by it, and not inside sin/cos)"
    )]
    NonPolynomialIntegrand,
    /// An integration variable used outside an integral.
    #[error("the integration variable `{name}` is used outside `integrate(...)`")]
    FreeVariable {
        /// The variable.
        name: String,
    },
    /// `integrate` over something that is not a declared variable.
    #[error(
        "the second argument of `integrate` or `diff` must be a declared integration variable, and `{arg}` is not one"
    )]
    NotAVariable {
        /// What was given.
        arg: String,
    },
    /// The spin speed is used but not declared.
    #[error("a gyroscopic term needs the spin speed: declare it with `spin = <name>`")]
    MissingSpin,
    /// An x–y pair, gyroscopic pair or force names something that is not a coordinate.
    #[error("`{name}` is not a declared coordinate")]
    NotDeclaredCoordinate {
        /// The name.
        name: String,
    },
    /// A model without coordinates.
    #[error("the model declares no coordinates")]
    NoCoordinates,
    /// A model without kinetic energy (or without Newton equations).
    #[error("the model has no kinetic energy (declare `kinetic = ...`) and no direct equations")]
    NoKinetic,
    /// A coordinate whose linearized equation of motion has no inertia, damping or stiffness
    /// term: nothing determines it. (A coordinate without inertia alone is allowed: a massless
    /// coordinate.)
    #[error(
        "the equation of `{coordinate}` has no inertia, damping or stiffness term: nothing determines the coordinate"
    )]
    EmptyEquation {
        /// The coordinate.
        coordinate: String,
    },
    /// A Newton equation missing for a coordinate.
    #[error("no direct equation is given for coordinate `{coordinate}`")]
    MissingEquation {
        /// The coordinate.
        coordinate: String,
    },
    /// A Newton equation given twice for a coordinate.
    #[error("the direct equation of `{coordinate}` is given twice")]
    DuplicateEquation {
        /// The coordinate.
        coordinate: String,
    },
    /// Both energies and direct equations given.
    #[error(
        "a model gives either energies (kinetic, potential, forces) or direct equations, not both"
    )]
    MixedForms,
    /// Exact arithmetic exceeded the engine's size limits.
    #[error("the expression grew past the engine's limit of {limit} terms")]
    TooLarge {
        /// The limit.
        limit: usize,
    },
}
