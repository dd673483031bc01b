//! The surface syntax of model expressions, shared by every front end.
//!
//! The proc-macro converts `syn::Expr` into [`Ast`]; the text parser
//! ([`crate::parse`]) reads the same syntax from strings (model files). Both attach a
//! [`Loc`] to every node, an opaque handle the front end maps back to a source span
//! (the macro: a `proc_macro2::Span`; the file loader: a line and column), so the engine's
//! errors point at the user's own sub-expression.
//!
//! The syntax is a subset of Rust expressions:
//! - numbers: `2`, `0.5`, `1e-3`, `3.0_f64` (read exactly: `0.1` is 1/10);
//! - symbols: coordinates, parameters (`m1`, or `bearing1.kxx` for nested structs), the spin
//!   speed, the time `t`, and names bound with `define`;
//! - `+ - * /`, unary `-`, parentheses;
//! - `dot(q)` and `ddot(q)`: the velocity and acceleration of coordinate `q`;
//! - `x.powi(n)` or `powi(x, n)` with an integer `n`;
//! - `sin(u)`, `cos(u)` or `u.sin()`, `u.cos()`;
//! - `integrate(f, z, lo, hi)` and `diff(f, z)` along a declared integration variable `z`.
//!
//! A divisor may be a product or a sum of parameters and numbers (see [`crate::Expr::recip`]).

/// An opaque source location, assigned by the front end that built the tree.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Loc(pub u32);

/// A binary arithmetic operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BinOp {
    /// `a + b`
    Add,
    /// `a - b`
    Sub,
    /// `a * b`
    Mul,
    /// `a / b`
    Div,
}

/// One node of an expression, with its location.
#[derive(Debug, Clone, PartialEq)]
pub struct Ast {
    /// What the node is.
    pub kind: AstKind,
    /// Where it came from.
    pub loc: Loc,
}

/// The kinds of expression node.
#[derive(Debug, Clone, PartialEq)]
pub enum AstKind {
    /// A numeric literal, as written (`"0.5"`, `"3"`, `"1e-3"`); converted exactly.
    Number(String),
    /// A symbol: an identifier or a dotted path (`"bearing1.kxx"`).
    Symbol(String),
    /// Unary minus.
    Neg(Box<Ast>),
    /// A binary operation.
    Binary(BinOp, Box<Ast>, Box<Ast>),
    /// A function call by name: `sin(u)`, `cos(u)`, `dot(q)`, `ddot(q)`, `powi(x, n)`.
    /// Method calls (`u.sin()`, `x.powi(2)`) are given with the receiver as first argument.
    Call(String, Vec<Ast>),
}

impl Ast {
    /// Builds a node.
    pub fn new(kind: AstKind, loc: Loc) -> Self {
        Ast { kind, loc }
    }

    /// A symbol node.
    pub fn symbol(name: impl Into<String>, loc: Loc) -> Self {
        Ast::new(AstKind::Symbol(name.into()), loc)
    }

    /// A number node.
    pub fn number(text: impl Into<String>, loc: Loc) -> Self {
        Ast::new(AstKind::Number(text.into()), loc)
    }

    /// A binary node.
    pub fn binary(op: BinOp, lhs: Ast, rhs: Ast, loc: Loc) -> Self {
        Ast::new(AstKind::Binary(op, Box::new(lhs), Box::new(rhs)), loc)
    }

    /// A call node.
    pub fn call(name: impl Into<String>, args: Vec<Ast>, loc: Loc) -> Self {
        Ast::new(AstKind::Call(name.into(), args), loc)
    }
}
