//! # rotorgen-derive
//!
//! The proc-macro front end of rotorgen: `#[derive(Model)]` with `#[rotorgen(...)]`
//! attributes. A thin layer, in typed stages, one module each:
//!
//! 1. `input` and `attr`: the struct and its attributes to a typed `Input`;
//! 2. `expr`: each Rust expression of the declaration to the engine's `Ast`, every node
//!    located by a `Spans` table (the engine's `Loc` is an index into it);
//! 3. `model`: the typed input to the engine's `ModelSpec`;
//! 4. `expand`: the engine's derivation and code generator, and the tokens: the generated
//!    impls, or every error as a spanned `compile_error!` next to stub impls.
//!
//! All algebra is in `rotorgen-lagrange`; the user-facing documentation of the attribute
//! syntax is on the re-export `rotorgen::Model`.

mod attr;
mod expand;
mod expr;
mod input;
mod metadata;
mod model;
mod spans;
mod symbol;

use proc_macro::TokenStream;

/// Derives the linear equations of motion of a model at compile time.
///
/// ```ignore
/// #[derive(rotorgen::Model)]
/// #[rotorgen(coordinates = [x, y])]
/// #[rotorgen(kinetic = 0.5 * m * (dot(x).powi(2) + dot(y).powi(2)))]
/// #[rotorgen(potential = 0.5 * k * (x.powi(2) + y.powi(2)))]
/// #[rotorgen(force(x) = -c * dot(x), force(y) = -c * dot(y))]
/// struct Jeffcott { m: f64, k: f64, c: f64 }
/// ```
///
/// Keys of `#[rotorgen(...)]` on the struct (any number of attributes, comma-separated
/// items): `coordinates = [q1, q2, ...]`, `angles = [q, ...]` (the coordinates that are
/// angles, in rad: results print their units by it, never by name; the coordinates of every
/// `gyroscopic` pair are angles without being listed), `variables = [z, ...]` (integration
/// variables of `integrate(f, z, lo, hi)`), `spin = ident`, `time = ident` (default `t`),
/// `kinetic = expr`, `potential = expr` (each may repeat: the terms are summed),
/// `force(q) = expr`, `bearing(x, y, field)` (a linear 8-coefficient bearing on the pair
/// (x, y), its coefficients those of the `rotorgen::Bearing` field `field`), `seal(x, y,
/// field)` (the same forces, declared as a seal: `DeclaredBearing::kind` is
/// `BearingKind::Seal`, so the critical speed map leaves it out, as it does a station file's
/// `kind = "seal"`; each `Bearing` field is one bearing or one seal),
/// `gyroscopic(theta_x, theta_y, polar_inertia)`,
/// `define(name = expr)`, `equation(q) = lhs => rhs` (the direct form) and
/// `crate = path` (where the `rotorgen` crate is, default `::rotorgen`), and the model's
/// metadata `description = "..."`, `speed_range_rpm = (lo, hi)` (the default speed range of
/// sweeps) and `operating_range_rpm = (lo, hi)` (rpm, `0 ≤ lo < hi`; read back through
/// `ModelInfo`). On a field of a
/// nested parameter struct: `#[rotorgen(params(a, b, ...))]`.
///
/// Errors are spanned at the sub-expression at fault, all of them in one build, next to
/// stub impls (zero matrices) so the rest of the crate still type-checks. With the
/// environment variable `ROTORGEN_DUMP=<dir>` set at build time, each expansion also writes
/// `<dir>/<Name>.rs` (the generated source) and `<dir>/<Name>.equations.txt`.
#[proc_macro_derive(Model, attributes(rotorgen))]
pub fn derive_model(input: TokenStream) -> TokenStream {
    let input = syn::parse_macro_input!(input as syn::DeriveInput);
    expand::derive(&input).into()
}
