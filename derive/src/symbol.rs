//! The keywords of `#[rotorgen(...)]`, as constants (serde's `symbol.rs`).

use std::fmt;

use syn::Ident;

/// One keyword.
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct Symbol(pub &'static str);

/// The attribute's name.
pub const ROTORGEN: Symbol = Symbol("rotorgen");

/// `coordinates = [q1, q2, ...]`
pub const COORDINATES: Symbol = Symbol("coordinates");
/// `variables = [z]`
pub const VARIABLES: Symbol = Symbol("variables");
/// `angles = [theta_x, theta_y]`: the coordinates that are angles (rad).
pub const ANGLES: Symbol = Symbol("angles");
/// `spin = omega`
pub const SPIN: Symbol = Symbol("spin");
/// `time = t`
pub const TIME: Symbol = Symbol("time");
/// `kinetic = expr`
pub const KINETIC: Symbol = Symbol("kinetic");
/// `potential = expr`
pub const POTENTIAL: Symbol = Symbol("potential");
/// `force(q) = expr`
pub const FORCE: Symbol = Symbol("force");
/// `bearing(x, y, field)`
pub const BEARING: Symbol = Symbol("bearing");
/// `seal(x, y, field)`: a support of kind seal (not in the critical speed map).
pub const SEAL: Symbol = Symbol("seal");
/// `gyroscopic(theta_x, theta_y, ip)`
pub const GYROSCOPIC: Symbol = Symbol("gyroscopic");
/// `define(name = expr)`
pub const DEFINE: Symbol = Symbol("define");
/// `equation(q) = lhs => rhs`
pub const EQUATION: Symbol = Symbol("equation");
/// `crate = path`
pub const CRATE: Symbol = Symbol("crate");
/// `description = "..."`
pub const DESCRIPTION: Symbol = Symbol("description");
/// `speed_range_rpm = (lo, hi)`: the default speed range of sweeps.
pub const SPEED_RANGE_RPM: Symbol = Symbol("speed_range_rpm");
/// `operating_range_rpm = (lo, hi)`: the operating speed range.
pub const OPERATING_RANGE_RPM: Symbol = Symbol("operating_range_rpm");
/// `params(a, b)` on a field.
pub const PARAMS: Symbol = Symbol("params");

/// The keys accepted on the struct, with their syntax, in the order they are listed in
/// error messages.
pub const STRUCT_KEYS: [(Symbol, &str); 17] = [
    (COORDINATES, "coordinates = [q1, q2, ...]"),
    (ANGLES, "angles = [q1, ...]"),
    (VARIABLES, "variables = [z, ...]"),
    (SPIN, "spin = omega"),
    (TIME, "time = t"),
    (KINETIC, "kinetic = expr"),
    (POTENTIAL, "potential = expr"),
    (FORCE, "force(q) = expr"),
    (BEARING, "bearing(x, y, field)"),
    (SEAL, "seal(x, y, field)"),
    (GYROSCOPIC, "gyroscopic(theta_x, theta_y, polar_inertia)"),
    (DEFINE, "define(name = expr)"),
    (EQUATION, "equation(q) = lhs => rhs"),
    (CRATE, "crate = path"),
    (DESCRIPTION, "description = \"...\""),
    (SPEED_RANGE_RPM, "speed_range_rpm = (lo, hi)"),
    (OPERATING_RANGE_RPM, "operating_range_rpm = (lo, hi)"),
];

/// The keys accepted on a field.
pub const FIELD_KEYS: [(Symbol, &str); 1] = [(PARAMS, "params(a, b, ...)")];

/// `expected one of: `a`, `b`, ...` for an error message.
pub fn accepted(keys: &[(Symbol, &str)]) -> String {
    keys.iter()
        .map(|(_, s)| format!("`{s}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

impl PartialEq<Symbol> for Ident {
    fn eq(&self, word: &Symbol) -> bool {
        self == word.0
    }
}

impl PartialEq<Symbol> for &Ident {
    fn eq(&self, word: &Symbol) -> bool {
        *self == word.0
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.0)
    }
}
