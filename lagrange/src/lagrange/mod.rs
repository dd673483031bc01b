//! The derivation: Lagrange operator, direct (Newton–Euler) form, and extraction of
//! M, C_b, G, K and the forcing from the linearized equations.
//!
//! One stage per file: `declare` builds the symbol table and lowers the generalized forces
//! (explicit forces, bearings, gyroscopic moments); `residuals` forms each coordinate's linear
//! residual Eᵢ (from T, V and Q, or from a direct equation); `extract` reads the coefficient
//! matrices off the residuals and checks them.

use crate::ast::Loc;
use crate::error::{Error, ErrorKind};
use crate::expr::{Atom, Expr, Monomial};
use crate::lower::Symbols;
use crate::print::Names;
use crate::series::Expander;
use crate::spec::{Decl, ModelSpec};

mod declare;
mod extract;
mod residuals;

/// A sparse square matrix of canonical expressions, entries sorted by (row, column).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct SparseMatrix {
    /// The dimension.
    pub n: usize,
    /// Nonzero entries `(row, col, value)`, sorted, no zeros.
    pub entries: Vec<(usize, usize, Expr)>,
}

impl SparseMatrix {
    /// An empty `n × n` matrix.
    pub fn zeros(n: usize) -> Self {
        SparseMatrix {
            n,
            entries: Vec::new(),
        }
    }

    /// Builds a matrix from entries in any order, summing duplicates and dropping zeros.
    pub fn from_entries(n: usize, mut entries: Vec<(usize, usize, Expr)>) -> Self {
        entries.sort_by_key(|a| (a.0, a.1));
        let mut out: Vec<(usize, usize, Expr)> = Vec::with_capacity(entries.len());
        for (i, j, e) in entries {
            match out.last_mut() {
                Some(last) if last.0 == i && last.1 == j => last.2.add_assign(&e),
                _ => out.push((i, j, e)),
            }
        }
        out.retain(|(_, _, e)| !e.is_zero());
        SparseMatrix { n, entries: out }
    }

    /// The entry at `(i, j)` (zero when absent).
    pub fn get(&self, i: usize, j: usize) -> Expr {
        self.entries
            .binary_search_by(|(r, c, _)| (*r, *c).cmp(&(i, j)))
            .map(|k| self.entries[k].2.clone())
            .unwrap_or_default()
    }

    /// True when every entry is zero.
    pub fn is_zero(&self) -> bool {
        self.entries.is_empty()
    }
}

/// Whether a parameter must be positive (a mass or inertia) or nonzero (a divisor).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ParamConstraint {
    /// Appears in M: must be `> 0`.
    pub positive: bool,
    /// Appears with a negative power: must be nonzero.
    pub nonzero: bool,
}

/// The derived linear equations `M q̈ + (C_b + Ω G) q̇ + K q = R(t)` of a model.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Derivation {
    /// The model's name.
    pub name: String,
    /// The symbol table: coordinate names, parameter keys, spin and time names.
    pub names: Names,
    /// Whether the model declares a spin speed.
    pub has_spin: bool,
    /// The mass matrix M.
    pub mass: SparseMatrix,
    /// C_b: the part of C independent of Ω.
    pub damping: SparseMatrix,
    /// G: C = C_b + Ω G.
    pub gyroscopic: SparseMatrix,
    /// The stiffness matrix K.
    pub stiffness: SparseMatrix,
    /// The forcing R(t), one entry per coordinate.
    pub forcing: Vec<Expr>,
    /// One constraint per parameter.
    pub constraints: Vec<ParamConstraint>,
    /// The indices of the angular coordinates (rad), ascending: those declared in
    /// [`ModelSpec::angles`] and those of every gyroscopic pair. The others are lengths (m).
    pub angles: Vec<usize>,
    /// The declared bearings, in declaration order, with their coordinate indices.
    pub bearings: Vec<DerivedBearing>,
}

/// A declared bearing as the derivation resolved it: its name, its x–y coordinate pair and
/// the parameter keys of its eight coefficients.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DerivedBearing {
    /// The common prefix of its coefficient keys (`bearing1` for `bearing1.kxx`, …); the
    /// key of `kxx` when the keys share none.
    pub name: String,
    /// The index of its x coordinate.
    pub x: usize,
    /// The index of its y coordinate.
    pub y: usize,
    /// The parameter keys of kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy, in that order.
    pub coefficients: [String; 8],
    /// Declared as a seal ([`BearingDecl::seal`](crate::BearingDecl::seal)).
    pub seal: bool,
}

/// Derives the linear equations of motion of a model declaration.
///
/// Every error found is returned (not only the first), each with the location of the
/// declaration at fault.
///
/// ```
/// use rotorgen_lagrange::{derive_model, parse::parse_expr, Decl, Loc, ModelSpec};
/// // A mass on a spring: T = m ẋ²/2, V = k x²/2.
/// let spec = ModelSpec {
///     name: "Oscillator".into(),
///     coordinates: vec![Decl::new("x", Loc(0))],
///     params: vec![Decl::new("m", Loc(0)), Decl::new("k", Loc(0))],
///     kinetic: vec![parse_expr("0.5 * m * dot(x).powi(2)").unwrap()],
///     potential: vec![parse_expr("k * x * x / 2").unwrap()],
///     ..ModelSpec::default()
/// };
/// let d = derive_model(&spec).unwrap();
/// assert_eq!(d.names.text(&d.mass.get(0, 0)), "m");
/// assert_eq!(d.names.text(&d.stiffness.get(0, 0)), "k");
/// ```
pub fn derive_model(spec: &ModelSpec) -> Result<Derivation, Vec<Error>> {
    let mut cx = Context::new(spec);
    let (symbols, forces) = cx.declare();
    if !cx.errors.is_empty() && symbols.names().coordinates.is_empty() {
        return Err(cx.errors);
    }
    let residuals = if spec.newton.is_empty() {
        cx.lagrange_residuals(&symbols, &forces)
    } else {
        cx.newton_residuals(&symbols, &forces)
    };
    if !cx.errors.is_empty() {
        return Err(cx.errors);
    }
    let derivation = cx.extract(&symbols, residuals);
    if cx.errors.is_empty() {
        Ok(derivation)
    } else {
        Err(cx.errors)
    }
}

/// A generalized force contribution and where it was declared.
struct Force {
    coordinate: u32,
    value: Expr,
    loc: Loc,
}

/// One coordinate's residual `Eᵢ` (linear), and the location to blame for its problems.
struct Residual {
    value: Expr,
    loc: Loc,
}

struct Context<'a> {
    spec: &'a ModelSpec,
    errors: Vec<Error>,
    expander: Expander,
}

impl<'a> Context<'a> {
    fn new(spec: &'a ModelSpec) -> Self {
        Context {
            spec,
            errors: Vec::new(),
            expander: Expander::default(),
        }
    }

    fn push<T>(&mut self, r: Result<T, Error>) -> Option<T> {
        match r {
            Ok(v) => Some(v),
            Err(e) => {
                self.errors.push(e);
                None
            }
        }
    }

    fn fail(&mut self, loc: Loc, kind: ErrorKind) {
        self.errors.push(Error::at(loc, kind));
    }

    fn coordinate(&mut self, symbols: &Symbols, d: &Decl) -> Option<u32> {
        let i = symbols.coordinate(&d.name);
        if i.is_none() {
            self.fail(
                d.loc,
                ErrorKind::NotDeclaredCoordinate {
                    name: d.name.clone(),
                },
            );
        }
        i
    }
}

/// Lowers an expression that must not contain a free integration variable.
fn lower_bound(symbols: &Symbols, ast: &crate::ast::Ast) -> Result<Expr, Error> {
    let e = symbols.lower(ast)?;
    let free = e.terms().iter().find_map(|(m, _)| {
        m.factors().iter().find_map(|(a, _)| match a {
            Atom::Var(i) => Some(*i),
            _ => None,
        })
    });
    match free {
        Some(i) => {
            let name = symbols
                .names()
                .variables
                .get(i as usize)
                .cloned()
                .unwrap_or_default();
            Err(Error::at(ast.loc, ErrorKind::FreeVariable { name }))
        }
        None => Ok(e),
    }
}

/// True when the monomial is of degree ≤ 1 in q, q̇, q̈ with no small quantity inside a
/// function or to a negative power.
fn is_linear_term(m: &Monomial) -> bool {
    m.small_degree() <= 1
        && !m.factors().iter().any(|(a, e)| {
            (a.is_small() && *e < 0) || (a.is_function() && a.depends_on_any(&Atom::is_small))
        })
}

fn is_linear(e: &Expr) -> bool {
    e.terms().iter().all(|(m, _)| is_linear_term(m))
}

fn has_acceleration(m: &Monomial) -> bool {
    m.depends_on_any(&|a| matches!(a, Atom::Acc(_)))
}
