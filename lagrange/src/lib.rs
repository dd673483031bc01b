//! # rotorgen-lagrange
//!
//! The exact symbolic engine of rotorgen. It reads a model declaration ([`ModelSpec`]: the
//! coordinates, parameters, kinetic and potential energies, generalized forces, bearings and
//! gyroscopic terms), applies the Lagrange equations
//! `d/dt(∂T/∂q̇ᵢ) − ∂T/∂qᵢ + ∂V/∂qᵢ = Qᵢ` with exact rational arithmetic, linearizes about
//! `q = q̇ = 0`, and extracts `M`, `C_b`, `G`, `K` and the forcing ([`Derivation`]).
//!
//! It is a plain library: the proc-macro `rotorgen-derive` calls it at compile time, and the
//! command line calls it at run time for model files. One concept per module:
//! - [`rational`]: exact rationals (machine integers, promoted to big integers on overflow);
//! - [`expr`]: the canonical form (sums of monomials over atoms, `sin²u + cos²u = 1` applied);
//! - [`calculus`]: partial and total time derivatives;
//! - [`series`]: Taylor expansion and truncation about the equilibrium;
//! - [`ast`], [`spec`], [`parse`], [`lower`]: the surface syntax and its lowering;
//! - [`lagrange`]: the Lagrange operator, the direct form, and coefficient extraction;
//! - [`print`](mod@print): plain text and LaTeX; [`codegen`]: Rust source for the runtime trait.

#![warn(missing_docs)]

pub mod ast;
pub mod calculus;
pub mod chain;
pub mod codegen;
pub mod error;
pub mod expr;
pub mod lagrange;
pub mod lower;
pub mod parse;
pub mod print;
pub mod rational;
pub mod seed;
pub mod sensitivity;
pub mod series;
pub mod spec;

pub use ast::{Ast, AstKind, BinOp, Loc};
pub use error::{Error, ErrorKind};
pub use expr::{Atom, Expr, Monomial};

pub use lagrange::{Derivation, DerivedBearing, ParamConstraint, SparseMatrix, derive_model};
pub use rational::Rational;
pub use spec::{BearingDecl, Decl, Definition, ForceDecl, GyroscopicDecl, ModelSpec, NewtonDecl};
