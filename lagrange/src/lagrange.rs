//! The derivation: Lagrange operator, direct (Newton–Euler) form, and extraction of
//! M, C_b, G, K and the forcing from the linearized equations.

use rustc_hash::FxHashMap as HashMap;

use crate::ast::Loc;
use crate::calculus::{diff, time_derivative};
use crate::error::{Error, ErrorKind};
use crate::expr::Expr;
use crate::expr::{Atom, Monomial};
use crate::lower::Symbols;
use crate::print::Names;
use crate::rational::Rational;
use crate::series::Expander;
use crate::spec::Decl;
use crate::spec::ModelSpec;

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

    /// Builds the symbol table and lowers the definitions and every generalized force
    /// (explicit forces, bearings, gyroscopic moments).
    fn declare(&mut self) -> (Symbols, Vec<Force>) {
        let spec = self.spec;
        let time = spec.time.as_ref().map_or("t", |d| d.name.as_str());
        let mut symbols = Symbols::new(time);
        if spec.coordinates.is_empty() {
            self.errors.push(Error::new(ErrorKind::NoCoordinates));
        }
        for d in &spec.coordinates {
            let r = symbols.add_coordinate(&d.name, d.loc);
            self.push(r);
        }
        for d in &spec.params {
            let r = symbols.add_param(&d.name, d.loc);
            self.push(r);
        }
        if let Some(d) = &spec.spin {
            let r = symbols.set_spin(&d.name, d.loc);
            self.push(r);
        }
        for d in &spec.variables {
            let r = symbols.add_variable(&d.name, d.loc);
            self.push(r);
        }
        for def in &spec.definitions {
            let value = symbols.lower(&def.value);
            if let Some(v) = self.push(value) {
                let r = symbols.define(&def.name.name, v, def.name.loc);
                self.push(r);
            }
        }
        let mut forces = Vec::new();
        for f in &spec.forces {
            let i = self.coordinate(&symbols, &f.coordinate);
            let v = lower_bound(&symbols, &f.value);
            if let (Some(i), Some(v)) = (i, self.push(v)) {
                forces.push(Force {
                    coordinate: i,
                    value: v,
                    loc: f.value.loc,
                });
            }
        }
        for b in &spec.bearings {
            let (x, y) = (
                self.coordinate(&symbols, &b.x),
                self.coordinate(&symbols, &b.y),
            );
            let mut k = Vec::with_capacity(8);
            for key in &b.coefficients {
                match symbols.param(key) {
                    Some(p) => k.push(Expr::atom(Atom::Param(p))),
                    None => self.fail(
                        b.loc,
                        ErrorKind::UnknownSymbol {
                            name: key.clone(),
                            hint: String::new(),
                        },
                    ),
                }
            }
            let (Some(x), Some(y), [kxx, kxy, kyx, kyy, cxx, cxy, cyx, cyy]) = (x, y, k.as_slice())
            else {
                continue;
            };
            let (qx, qy) = (Expr::atom(Atom::Coord(x)), Expr::atom(Atom::Coord(y)));
            let (vx, vy) = (Expr::atom(Atom::Vel(x)), Expr::atom(Atom::Vel(y)));
            let fx = -(&(&(kxx * &qx) + &(kxy * &qy)) + &(&(cxx * &vx) + &(cxy * &vy)));
            let fy = -(&(&(kyx * &qx) + &(kyy * &qy)) + &(&(cyx * &vx) + &(cyy * &vy)));
            forces.push(Force {
                coordinate: x,
                value: fx,
                loc: b.loc,
            });
            forces.push(Force {
                coordinate: y,
                value: fy,
                loc: b.loc,
            });
        }
        for g in &spec.gyroscopic {
            let tx = self.coordinate(&symbols, &g.theta_x);
            let ty = self.coordinate(&symbols, &g.theta_y);
            if !symbols.has_spin() {
                self.fail(g.loc, ErrorKind::MissingSpin);
            }
            let ip = lower_bound(&symbols, &g.polar_inertia);
            let (Some(tx), Some(ty), Some(ip)) = (tx, ty, self.push(ip)) else {
                continue;
            };
            if !symbols.has_spin() {
                continue;
            }
            let ip_spin = &ip * &Expr::atom(Atom::Spin);
            let mx = -(&ip_spin * &Expr::atom(Atom::Vel(ty)));
            let my = &ip_spin * &Expr::atom(Atom::Vel(tx));
            forces.push(Force {
                coordinate: tx,
                value: mx,
                loc: g.loc,
            });
            forces.push(Force {
                coordinate: ty,
                value: my,
                loc: g.loc,
            });
        }
        for f in &forces {
            if let Some((m, _)) = f.value.terms().iter().find(|(m, _)| has_acceleration(m)) {
                let coordinate = symbols.names().coordinates[f.coordinate as usize].clone();
                let term = symbols.names().monomial_text(m, &Rational::one());
                self.fail(
                    f.loc,
                    ErrorKind::ForceDependsOnAcceleration { coordinate, term },
                );
            }
        }
        (symbols, forces)
    }

    /// Eᵢ = d/dt(∂L/∂q̇ᵢ) − ∂L/∂qᵢ − Qᵢ, linearized, for L = T − V.
    fn lagrange_residuals(&mut self, symbols: &Symbols, forces: &[Force]) -> Vec<Residual> {
        let spec = self.spec;
        let names = symbols.names();
        if spec.kinetic.is_empty() {
            self.errors.push(Error::new(ErrorKind::NoKinetic));
        }
        let mut lagrangian_terms: Vec<(Monomial, Rational)> = Vec::new();
        for ast in &spec.kinetic {
            let lowered = lower_bound(symbols, ast);
            let Some(t) = self.push(lowered) else {
                continue;
            };
            if let Some(kind) = check_kinetic(&t, names) {
                self.fail(ast.loc, kind);
                continue;
            }
            match self.expander.expand(&t, 2) {
                Ok(t2) => lagrangian_terms.extend(t2.into_terms()),
                Err(kind) => self.fail(ast.loc, kind),
            }
        }
        for ast in &spec.potential {
            let lowered = lower_bound(symbols, ast);
            let Some(v) = self.push(lowered) else {
                continue;
            };
            if let Some((m, _)) = v
                .terms()
                .iter()
                .find(|(m, _)| m.depends_on_any(&|a| matches!(a, Atom::Vel(_) | Atom::Acc(_))))
            {
                let term = names.monomial_text(m, &Rational::one());
                let energy = "potential".to_string();
                let kind = if has_acceleration(m) {
                    ErrorKind::AccelerationInEnergy { energy, term }
                } else {
                    ErrorKind::VelocityMisplaced { energy, term }
                };
                self.fail(ast.loc, kind);
                continue;
            }
            match self.expander.expand(&v, 2) {
                Ok(v2) => {
                    if let Some((m, c)) = v2.terms().iter().find(|(m, _)| m.small_degree() == 1) {
                        let term = names.monomial_text(m, &c.abs());
                        self.fail(ast.loc, ErrorKind::LinearPotential { term });
                    }
                    lagrangian_terms.extend((-v2).into_terms());
                }
                Err(kind) => self.fail(ast.loc, kind),
            }
        }
        let lagrangian = Expr::from_terms(lagrangian_terms);
        // Index the monomials of L by the small atoms they contain, so each partial
        // derivative touches only the terms that can contribute.
        let mut buckets: HashMap<Atom, Vec<(Monomial, Rational)>> = HashMap::default();
        for (m, c) in lagrangian.terms() {
            for (a, _) in m.factors() {
                if a.is_small() {
                    buckets
                        .entry(a.clone())
                        .or_default()
                        .push((m.clone(), c.clone()));
                }
            }
        }
        let mut bucket = |a: &Atom| Expr::from_terms(buckets.remove(a).unwrap_or_default());
        let n = names.coordinates.len();
        let mut forces_on: Vec<Vec<&Force>> = vec![Vec::new(); n];
        for f in forces {
            forces_on[f.coordinate as usize].push(f);
        }
        let mut residuals = Vec::with_capacity(n);
        for i in 0..n as u32 {
            let (q, v) = (Atom::Coord(i), Atom::Vel(i));
            let momentum = diff(&bucket(&v), &v);
            let Some(dp) = time_derivative(&momentum) else {
                // T was checked to contain no accelerations.
                continue;
            };
            let mut e = &dp - &diff(&bucket(&q), &q);
            let loc = spec.coordinates[i as usize].loc;
            for f in &forces_on[i as usize] {
                match self.expander.expand(&f.value, 1) {
                    Ok(q1) => e = &e - &q1,
                    Err(kind) => self.fail(f.loc, kind),
                }
            }
            residuals.push(Residual { value: e, loc });
        }
        residuals
    }

    /// The direct form: Eᵢ = lhsᵢ − rhsᵢ − Qᵢ, required to be linear.
    fn newton_residuals(&mut self, symbols: &Symbols, forces: &[Force]) -> Vec<Residual> {
        let spec = self.spec;
        let names = symbols.names();
        if !spec.kinetic.is_empty() || !spec.potential.is_empty() {
            let loc = spec
                .kinetic
                .first()
                .or(spec.potential.first())
                .map(|a| a.loc);
            self.errors.push(Error {
                loc,
                kind: ErrorKind::MixedForms,
            });
        }
        let n = names.coordinates.len();
        let mut forces_on: Vec<Vec<&Force>> = vec![Vec::new(); n];
        for f in forces {
            forces_on[f.coordinate as usize].push(f);
        }
        let mut slots: Vec<Option<Residual>> = (0..n).map(|_| None).collect();
        for eq in &spec.newton {
            let Some(i) = self.coordinate(symbols, &eq.coordinate) else {
                continue;
            };
            let (lhs, rhs) = (lower_bound(symbols, &eq.lhs), lower_bound(symbols, &eq.rhs));
            let (Some(lhs), Some(rhs)) = (self.push(lhs), self.push(rhs)) else {
                continue;
            };
            let slot = &mut slots[i as usize];
            if slot.is_some() {
                let coordinate = eq.coordinate.name.clone();
                self.fail(
                    eq.coordinate.loc,
                    ErrorKind::DuplicateEquation { coordinate },
                );
                continue;
            }
            // Blame the side that holds a nonlinear term, if one does.
            let loc = if is_linear(&rhs) || !is_linear(&lhs) {
                eq.lhs.loc
            } else {
                eq.rhs.loc
            };
            *slot = Some(Residual {
                value: &lhs - &rhs,
                loc,
            });
        }
        let mut residuals = Vec::with_capacity(n);
        for (i, slot) in slots.into_iter().enumerate() {
            let Some(mut r) = slot else {
                let coordinate = names.coordinates[i].clone();
                let loc = spec.coordinates[i].loc;
                self.fail(loc, ErrorKind::MissingEquation { coordinate });
                continue;
            };
            for f in forces_on[i].iter() {
                r.value = &r.value - &f.value;
            }
            let nonlinear = r.value.terms().iter().find(|(m, _)| !is_linear_term(m));
            if let Some((m, c)) = nonlinear {
                let coordinate = names.coordinates[i].clone();
                let term = names.monomial_text(m, &c.abs());
                self.fail(r.loc, ErrorKind::Nonlinear { coordinate, term });
                continue;
            }
            residuals.push(r);
        }
        residuals
    }

    /// Reads M, C, K and the forcing off the linear residuals and checks them.
    fn extract(&mut self, symbols: &Symbols, residuals: Vec<Residual>) -> Derivation {
        let names = symbols.names().clone();
        let n = names.coordinates.len();
        let (mut m, mut c, mut k) = (Vec::new(), Vec::new(), Vec::new());
        let mut forcing = vec![Expr::zero(); n];
        for (i, r) in residuals.iter().enumerate() {
            for (mono, coef) in r.value.terms() {
                let small: Vec<&(Atom, i32)> = mono
                    .factors()
                    .iter()
                    .filter(|(a, _)| a.is_small())
                    .collect();
                match small.as_slice() {
                    [] => forcing[i].add_assign(&Expr::term(mono.clone(), -coef.clone())),
                    [(a, 1)] => {
                        let entry = Expr::term(mono.without(a), coef.clone());
                        match a {
                            Atom::Acc(j) => m.push((i, *j as usize, entry)),
                            Atom::Vel(j) => c.push((i, *j as usize, entry)),
                            Atom::Coord(j) => k.push((i, *j as usize, entry)),
                            _ => {}
                        }
                    }
                    _ => {
                        let coordinate = names.coordinates[i].clone();
                        let term = names.monomial_text(mono, &coef.abs());
                        self.fail(r.loc, ErrorKind::Nonlinear { coordinate, term });
                    }
                }
            }
        }
        let mass = SparseMatrix::from_entries(n, m);
        let full_damping = SparseMatrix::from_entries(n, c);
        let stiffness = SparseMatrix::from_entries(n, k);
        let mut has_inertia = vec![false; n];
        for (r, _, _) in &mass.entries {
            has_inertia[*r] = true;
        }
        for (i, has) in has_inertia.iter().enumerate() {
            if !has {
                let coordinate = names.coordinates[i].clone();
                self.fail(
                    self.spec.coordinates[i].loc,
                    ErrorKind::NoInertia { coordinate },
                );
            }
        }
        let (mut cb, mut g) = (Vec::new(), Vec::new());
        for (i, j, e) in &full_damping.entries {
            for (mono, coef) in e.terms() {
                match mono.exponent(&Atom::Spin) {
                    0 => cb.push((*i, *j, Expr::term(mono.clone(), coef.clone()))),
                    1 => g.push((*i, *j, Expr::term(mono.without(&Atom::Spin), coef.clone()))),
                    _ => self.matrix_error(&names, "C", *i, *j, e, true),
                }
            }
        }
        let damping = SparseMatrix::from_entries(n, cb);
        let gyroscopic = SparseMatrix::from_entries(n, g);
        for (label, matrix, spin_ok) in [
            ("M", &mass, false),
            ("C", &full_damping, true),
            ("K", &stiffness, false),
        ] {
            for (i, j, e) in &matrix.entries {
                if e.contains(&Atom::Time) {
                    self.matrix_error(&names, label, *i, *j, e, false);
                } else if !spin_ok && e.contains(&Atom::Spin) {
                    self.matrix_error(&names, label, *i, *j, e, true);
                } else if e.contains_any(&Atom::is_function) {
                    let entry = names.text(e);
                    let (row, col) = (names.coordinates[*i].clone(), names.coordinates[*j].clone());
                    let matrix = label.to_string();
                    self.errors
                        .push(Error::new(ErrorKind::UnsupportedCoefficient {
                            matrix,
                            row,
                            col,
                            entry,
                        }));
                }
            }
        }
        let constraints = constraints(
            names.params.len(),
            &mass,
            [&damping, &gyroscopic, &stiffness, &mass],
        );
        Derivation {
            name: self.spec.name.clone(),
            has_spin: symbols.has_spin(),
            names,
            mass,
            damping,
            gyroscopic,
            stiffness,
            forcing,
            constraints,
        }
    }

    fn matrix_error(
        &mut self,
        names: &Names,
        matrix: &str,
        i: usize,
        j: usize,
        e: &Expr,
        spin: bool,
    ) {
        let (row, col) = (names.coordinates[i].clone(), names.coordinates[j].clone());
        let entry = names.text(e);
        let matrix = matrix.to_string();
        let kind = if spin {
            ErrorKind::SpinDependence {
                matrix,
                row,
                col,
                entry,
            }
        } else {
            ErrorKind::TimeVarying {
                matrix,
                row,
                col,
                entry,
            }
        };
        let loc = self.spec.coordinates.get(i).map(|d| d.loc);
        self.errors.push(Error { loc, kind });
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

/// T must be a polynomial of degree ≤ 2 in the velocities, with no velocity inside a
/// function and no acceleration.
fn check_kinetic(t: &Expr, names: &Names) -> Option<ErrorKind> {
    let energy = || "kinetic".to_string();
    for (m, c) in t.terms() {
        let term = || names.monomial_text(m, &c.abs());
        if has_acceleration(m) {
            return Some(ErrorKind::AccelerationInEnergy {
                energy: energy(),
                term: term(),
            });
        }
        let inside = m
            .factors()
            .iter()
            .any(|(a, _)| a.is_function() && a.depends_on_any(&|b| matches!(b, Atom::Vel(_))));
        if inside {
            return Some(ErrorKind::VelocityMisplaced {
                energy: energy(),
                term: term(),
            });
        }
        let degree = m.degree_in(|a| matches!(a, Atom::Vel(_)));
        if degree > 2
            || m.factors()
                .iter()
                .any(|(a, e)| matches!(a, Atom::Vel(_)) && *e < 0)
        {
            return Some(ErrorKind::KineticNotQuadratic {
                term: term(),
                degree: degree.max(0) as u32,
            });
        }
    }
    None
}

/// Parameters on the diagonal of M must be positive; those with negative powers in any
/// matrix, nonzero.
fn constraints<'m>(
    count: usize,
    mass: &SparseMatrix,
    all: impl IntoIterator<Item = &'m SparseMatrix>,
) -> Vec<ParamConstraint> {
    let mut out = vec![ParamConstraint::default(); count];
    for (i, j, e) in &mass.entries {
        if i != j {
            continue;
        }
        for (mono, _) in e.terms() {
            for (a, _) in mono.factors() {
                if let Atom::Param(p) = a {
                    out[*p as usize].positive = true;
                }
            }
        }
    }
    for matrix in all {
        for (_, _, e) in &matrix.entries {
            for (mono, _) in e.terms() {
                for (a, exp) in mono.factors() {
                    if let (Atom::Param(p), true) = (a, *exp < 0) {
                        out[*p as usize].nonzero = true;
                    }
                }
            }
        }
    }
    out
}
