//! Code generation: the runtime traits' impls for a [`Derivation`], built as tokens.
//!
//! The generator builds a [`TokenStream`] with `quote` (it works outside a proc-macro too):
//! the proc-macro returns it as it is, and the command line and `build.rs` scripts print it
//! with [`pretty`] (`prettyplease`). Tokens cannot be unbalanced or mis-escaped, and every
//! identifier is a `proc_macro2::Ident` (a keyword field is a raw `r#type`, a local that would
//! be a keyword gets another name). What is generated for a struct `Name` of `N` coordinates:
//! - `impl LinearModel<N> for Name`: `mass`, `damping`, `gyroscopic`, `stiffness` as
//!   straight-line arithmetic that starts from `SMatrix::zeros()` and assigns only the
//!   nonzero entries, one statement per entry (so a 1000-DOF model still compiles).
//!   Each function reads the parameters it needs once, hoists every parameter power
//!   (`l.powi(3)`) and every compound monomial used more than once (`ei / l_pow3`) into a
//!   `let`, and writes rational coefficients as exact `f64` literals (`1.5`), or as an `f64`
//!   division (`(1.0 / 3.0)`) when the value has no exact binary form.
//! - `impl ModelInfo for Name`: name, coordinates, parameters with their constraints,
//!   parameter access by key, the printed equations, the generated source, and the declared
//!   [`Metadata`] (description, speed ranges) when there is any.
//! - an inherent `impl Name` with `DOF_NAMES`, `equations()` and `generated_source()`.
//!
//! Paths are absolute (`::rotorgen::...` by default), impls are `#[automatically_derived]`,
//! and the output is deterministic. `generated_source()` returns a constant named
//! [`SOURCE_CONST`] that [`wrap`] defines, next to the impls, inside `const _: () = { ... };`.
//!
//! ```
//! use rotorgen_lagrange::{codegen, derive_model, parse::parse_expr, Decl, Loc, ModelSpec};
//! let spec = ModelSpec {
//!     name: "Oscillator".into(),
//!     coordinates: vec![Decl::new("x", Loc(0))],
//!     params: vec![Decl::new("m", Loc(0)), Decl::new("k", Loc(0))],
//!     kinetic: vec![parse_expr("0.5 * m * dot(x).powi(2)").unwrap()],
//!     potential: vec![parse_expr("k * x * x / 2").unwrap()],
//!     ..ModelSpec::default()
//! };
//! let d = derive_model(&spec).unwrap();
//! let items = codegen::generate(&d, &codegen::Options::new("Oscillator", &d.names)).unwrap();
//! let code = codegen::pretty(&items).unwrap();
//! assert!(code.contains("impl ::rotorgen::LinearModel<1> for Oscillator"));
//! assert!(code.contains("mat[(0, 0)] = k;"));
//! ```

use std::collections::{BTreeSet, HashMap, HashSet};

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

use crate::expr::{Atom, Expr, Monomial};
use crate::lagrange::{Derivation, ParamConstraint, SparseMatrix};
use crate::print::{Names, PrintedEquations};
use crate::rational::Rational;

mod derivatives;

/// The name of the constant holding the pretty-printed generated source (see [`wrap`]).
pub const SOURCE_CONST: &str = "GENERATED_SOURCE";

/// What a model declares about itself besides its equations; emitted as the `ModelInfo`
/// methods `description`, `speed_range_rpm` and `operating_range_rpm` (only the ones set).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Metadata {
    /// One line saying what the model is.
    pub description: Option<String>,
    /// The default speed range of sweeps, rpm `(lo, hi)`.
    pub speed_range_rpm: Option<(f64, f64)>,
    /// The operating speed range, rpm `(lo, hi)`.
    pub operating_range_rpm: Option<(f64, f64)>,
}

/// Why a speed range `(lo, hi)` in rpm is not one: `None` when it is (finite, `0 ≤ lo < hi`).
///
/// The one rule for every place a range is declared: the macro attribute, model and station
/// files, matrix files.
pub fn range_problem(lo: f64, hi: f64) -> Option<&'static str> {
    if !lo.is_finite() || !hi.is_finite() {
        Some("the speeds must be finite numbers")
    } else if lo < 0.0 || hi < 0.0 {
        Some("speeds must not be negative")
    } else if lo >= hi {
        Some("the first speed must be below the second")
    } else {
        None
    }
}

/// How to generate code for one model.
#[derive(Debug, Clone)]
pub struct Options {
    /// The type the impls are for (`EightDof`).
    pub type_name: Ident,
    /// The path of the runtime crate (`::rotorgen`).
    pub crate_path: TokenStream,
    /// For each parameter, in the derivation's order, a place expression that reads it from
    /// `self` and can be assigned to: `self.m1`, `self.bearing1.kxx`.
    pub param_access: Vec<TokenStream>,
    /// The declared description and speed ranges.
    pub metadata: Metadata,
}

impl Options {
    /// Options for a struct whose parameter `key` is the field path `self.key` (a key
    /// `bearing1.kxx` is `self.bearing1.kxx`; a keyword field is raw, `self.r#type`).
    pub fn new(type_name: &str, names: &Names) -> Self {
        Options {
            type_name: field_ident(type_name),
            crate_path: quote!(::rotorgen),
            param_access: names.params.iter().map(|k| self_path(k)).collect(),
            metadata: Metadata::default(),
        }
    }

    fn access(&self, i: usize, names: &Names) -> TokenStream {
        match self.param_access.get(i) {
            Some(a) => a.clone(),
            None => self_path(names.params.get(i).map_or("_", String::as_str)),
        }
    }
}

/// `self.a.b` for the key `a.b`.
fn self_path(key: &str) -> TokenStream {
    let parts = key.split('.').map(field_ident);
    quote!(self #(. #parts)*)
}

/// Whether `name` is an identifier that is not a keyword (as `syn` parses identifiers).
fn is_plain_ident(name: &str) -> bool {
    syn::parse_str::<syn::Ident>(name).is_ok_and(|i| i == name)
}

/// The identifier naming a field or type `name`: `name` itself, or the raw `r#name` when
/// `name` is a keyword. A name that is not an identifier at all (the declaration's parser
/// rejects those) becomes a fresh sanitized one rather than a panic.
pub fn field_ident(name: &str) -> Ident {
    if is_plain_ident(name) {
        return Ident::new(name, Span::call_site());
    }
    if syn::parse_str::<syn::Ident>(&format!("r#{name}")).is_ok() {
        return Ident::new_raw(name, Span::call_site());
    }
    Ident::new(&fresh(&mut HashSet::new(), name), Span::call_site())
}

/// Why code could not be generated: a derivation the generator cannot express.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CodegenError {
    /// A matrix entry contains an atom other than a parameter (the engine should have
    /// rejected the model).
    #[error(
        "the {matrix} entry ({row}, {col}) contains `{atom}`, which generated code cannot evaluate"
    )]
    UnsupportedAtom {
        /// Which matrix.
        matrix: &'static str,
        /// Row index.
        row: usize,
        /// Column index.
        col: usize,
        /// The atom, printed.
        atom: String,
    },
    /// The generated tokens are not a Rust file (a bug of the generator).
    #[error("the generated code does not parse: {0}")]
    Unparsable(String),
}

/// The impls of a derivation, as tokens (print them with [`pretty`]).
pub fn generate(d: &Derivation, opts: &Options) -> Result<TokenStream, CodegenError> {
    let names = &d.names;
    let n = names.coordinates.len();
    let locals = param_locals(names);
    let krate = &opts.crate_path;
    let ty = &opts.type_name;
    let mut matrix_fns = TokenStream::new();
    let mut fills = TokenStream::new();
    for (fname, label, matrix) in [
        ("mass", "M", &d.mass),
        ("damping", "C_b", &d.damping),
        ("gyroscopic", "G", &d.gyroscopic),
        ("stiffness", "K", &d.stiffness),
    ] {
        matrix_fns.extend(matrix_fn(fname, n, opts));
        fills.extend(fill_fn(fname, label, matrix, names, &locals, opts)?);
    }
    let spin = d.has_spin.then_some(names.spin.as_str());
    let (derivative_fill, derivative_info) = derivatives::derivative_fns(d, opts)?;
    fills.extend(derivative_fill);
    let mut extra = validate_fn(d, opts);
    extra.extend(bearings_fn(&d.bearings, opts));
    extra.extend(derivative_info);
    let info = model_info(
        names,
        spin,
        Some(&d.constraints),
        &d.angles,
        true,
        extra,
        opts,
    );
    let inherent = inherent(names, &PrintedEquations::new(d), opts);
    let n = Literal::usize_unsuffixed(n);
    // The entries are written by one generic method per matrix, so that `system_matrices`
    // fills heap matrices directly: a statically sized matrix of a large model (200 kB at
    // 160 DOF) would otherwise sit on the stack, several times over in a debug build.
    Ok(quote! {
        #[automatically_derived]
        impl #krate::LinearModel<#n> for #ty {
            #matrix_fns
        }
        impl #ty {
            #fills
        }
        #info
        #inherent
    })
}

/// Stand-in impls for a model that failed to derive: zero matrices of the declared size,
/// the declared coordinates and parameters, and equations that say why they are missing.
/// Emitted next to the `compile_error!`s so the rest of the user's crate still type-checks.
pub fn stub(names: &Names, opts: &Options) -> TokenStream {
    let n = Literal::usize_unsuffixed(names.coordinates.len());
    let krate = &opts.crate_path;
    let ty = &opts.type_name;
    let fns = ["mass", "damping", "gyroscopic", "stiffness"].map(|f| {
        let f = format_ident!("{f}");
        quote! {
            fn #f(&self) -> #krate::nalgebra::SMatrix<f64, #n, #n> {
                #krate::nalgebra::SMatrix::<f64, #n, #n>::zeros()
            }
        }
    });
    let spin = (!names.spin.is_empty()).then_some(names.spin.as_str());
    let info = model_info(names, spin, None, &[], false, TokenStream::new(), opts);
    let missing = "(not derived: the model declaration has errors)".to_string();
    let printed = crate::print::Printed {
        text: missing.clone(),
        latex: missing,
        entries: Vec::new(),
    };
    let eq = PrintedEquations {
        mass: printed.clone(),
        damping: printed.clone(),
        gyroscopic: printed.clone(),
        stiffness: printed.clone(),
        forcing: printed,
        coordinates: String::new(),
    };
    let inherent = inherent(names, &eq, opts);
    quote! {
        #[automatically_derived]
        impl #krate::LinearModel<#n> for #ty {
            #(#fns)*
        }
        #info
        #inherent
    }
}

/// Wraps generated impls in `const _: () = { ... };` with the constant [`SOURCE_CONST`]
/// (holding `source`) that their `generated_source()` returns.
pub fn wrap(items: &TokenStream, source: &str) -> TokenStream {
    let name = format_ident!("{SOURCE_CONST}");
    let source = Literal::string(source);
    quote! {
        const _: () = {
            const #name: &str = #source;
            #items
        };
    }
}

/// Items (or any whole file's tokens) pretty-printed by `prettyplease`.
pub fn pretty(items: &TokenStream) -> Result<String, CodegenError> {
    let file: syn::File =
        syn::parse2(items.clone()).map_err(|e| CodegenError::Unparsable(e.to_string()))?;
    Ok(prettyplease::unparse(&file))
}

/// Local names the generated functions use for themselves.
const RESERVED: [&str; 4] = ["mat", "key", "value", "_"];

/// A fresh local identifier based on `want`, not a keyword, not in `used`; records it.
fn fresh(used: &mut HashSet<String>, want: &str) -> String {
    let mut name: String = want
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if name.is_empty() || name.starts_with(|c: char| c.is_ascii_digit()) {
        name.insert_str(0, "p_");
    }
    while !is_plain_ident(&name) || RESERVED.contains(&name.as_str()) || used.contains(&name) {
        name.push('_');
    }
    used.insert(name.clone());
    name
}

/// A local variable's identifier (made by [`fresh`], so never a keyword).
fn local(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

/// The local variable name of each parameter: its key with `.` as `_` (`bearing1_kxx`).
fn param_locals(names: &Names) -> Vec<String> {
    let mut used = HashSet::new();
    names.params.iter().map(|k| fresh(&mut used, k)).collect()
}

/// An `f64` literal with exactly the value `r` (non-negative), or an `f64` division of two
/// exact literals when `r` has no exact binary form.
fn float_literal(r: &Rational) -> TokenStream {
    let (n, d) = r.parts();
    if let (Ok(n), Ok(d)) = (n.parse::<i128>(), d.parse::<i128>()) {
        let exact = |x: i128| x.unsigned_abs() <= 1u128 << 53;
        if d > 0 && d & (d - 1) == 0 && exact(n) {
            return f64_tokens(n as f64 / d as f64);
        }
        if exact(n) && exact(d) {
            let (n, d) = (f64_tokens(n as f64), f64_tokens(d as f64));
            return quote!((#n / #d));
        }
    }
    f64_tokens(r.to_f64())
}

fn f64_tokens(x: f64) -> TokenStream {
    if x.is_finite() {
        let lit = Literal::f64_unsuffixed(x);
        quote!(#lit)
    } else if x.is_nan() {
        quote!(f64::NAN)
    } else if x > 0.0 {
        quote!(f64::INFINITY)
    } else {
        quote!(f64::NEG_INFINITY)
    }
}

/// A `&'static str` literal.
fn str_lit(s: &str) -> Literal {
    Literal::string(s)
}

/// Shared subexpressions of one matrix function.
struct Cse<'a> {
    locals: &'a [String],
    /// Parameters read, by index.
    params: BTreeSet<u32>,
    /// Reciprocal atoms `1/p`, each computed once, and their local names (`r0`).
    recips: Vec<(Atom, String)>,
    /// Powers `(parameter or reciprocal, |exponent| ≥ 2)` and their local names.
    powers: Vec<((Atom, u32), String)>,
    /// Compound monomials used more than once, in order of first use, with their names.
    hoisted: Vec<(Monomial, String)>,
    names_of: HashMap<Monomial, String>,
}

/// What one matrix's entries use: the parameters, reciprocal atoms and powers, and how
/// often each compound monomial occurs (with the order of first use).
struct Uses<'m> {
    params: BTreeSet<u32>,
    recips: Vec<&'m Atom>,
    powers: BTreeSet<(Atom, u32)>,
    counts: HashMap<&'m Monomial, usize>,
    order: Vec<&'m Monomial>,
}

impl<'m> Uses<'m> {
    fn of(
        matrix: &'m SparseMatrix,
        label: &'static str,
        names: &Names,
    ) -> Result<Self, CodegenError> {
        let mut u = Uses {
            params: BTreeSet::new(),
            recips: Vec::new(),
            powers: BTreeSet::new(),
            counts: HashMap::new(),
            order: Vec::new(),
        };
        for (i, j, e) in &matrix.entries {
            for (m, _) in e.terms() {
                for (a, x) in m.factors() {
                    match a {
                        Atom::Param(p) => {
                            u.params.insert(*p);
                        }
                        Atom::Recip(r) if r.terms().iter().all(|(m, _)| params_only(m)) => {
                            let ps = r.terms().iter().flat_map(|(m, _)| param_indices(m));
                            u.params.extend(ps);
                            if !u.recips.contains(&a) {
                                u.recips.push(a);
                            }
                        }
                        _ => {
                            return Err(CodegenError::UnsupportedAtom {
                                matrix: label,
                                row: *i,
                                col: *j,
                                atom: names.atom_text(a),
                            });
                        }
                    }
                    if x.unsigned_abs() >= 2 {
                        u.powers.insert((a.clone(), x.unsigned_abs()));
                    }
                }
                let compound = m.factors().len() >= 2 || m.factors().iter().any(|(_, x)| *x < 0);
                if compound {
                    let count = u.counts.entry(m).or_insert(0);
                    if *count == 0 {
                        u.order.push(m);
                    }
                    *count += 1;
                }
            }
        }
        Ok(u)
    }
}

impl<'a> Cse<'a> {
    fn new(
        matrix: &SparseMatrix,
        label: &'static str,
        names: &Names,
        locals: &'a [String],
    ) -> Result<Self, CodegenError> {
        let uses = Uses::of(matrix, label, names)?;
        let mut used: HashSet<String> = locals.iter().cloned().collect();
        let recips: Vec<(Atom, String)> = uses
            .recips
            .iter()
            .enumerate()
            .map(|(k, a)| ((*a).clone(), fresh(&mut used, &format!("r{k}"))))
            .collect();
        let mut cse = Cse {
            locals,
            params: uses.params,
            recips,
            powers: Vec::new(),
            hoisted: Vec::new(),
            names_of: HashMap::new(),
        };
        for (a, x) in uses.powers {
            let name = fresh(&mut used, &format!("{}_pow{x}", cse.base_name(&a)));
            cse.powers.push(((a, x), name));
        }
        let mut k = 0;
        for m in uses.order {
            if uses.counts[m] >= 2 {
                let name = fresh(&mut used, &format!("t{k}"));
                k += 1;
                cse.names_of.insert(m.clone(), name.clone());
                cse.hoisted.push((m.clone(), name));
            }
        }
        Ok(cse)
    }

    /// The name of the local holding a parameter or a reciprocal.
    fn base_name(&self, a: &Atom) -> &str {
        match a {
            Atom::Param(p) => &self.locals[*p as usize],
            _ => self
                .recips
                .iter()
                .find(|(b, _)| b == a)
                .map_or("", |(_, n)| n.as_str()),
        }
    }

    /// The local holding a parameter or a reciprocal.
    fn base(&self, a: &Atom) -> Ident {
        local(self.base_name(a))
    }

    fn factor(&self, a: &Atom, x: u32) -> TokenStream {
        let base = self.base(a);
        if x == 1 {
            return quote!(#base);
        }
        match self.powers.iter().find(|((b, y), _)| b == a && *y == x) {
            Some((_, name)) => {
                let name = local(name);
                quote!(#name)
            }
            None => {
                let x = Literal::u32_unsuffixed(x);
                quote!(#base.powi(#x))
            }
        }
    }

    /// The monomial computed from the locals, not using the hoisted names.
    fn compute(&self, m: &Monomial) -> TokenStream {
        let mut num = Vec::new();
        let mut den = Vec::new();
        for (a, x) in m.factors() {
            if matches!(a, Atom::Param(_) | Atom::Recip(_)) {
                let f = self.factor(a, x.unsigned_abs());
                if *x > 0 { num.push(f) } else { den.push(f) }
            }
        }
        let num = if num.is_empty() {
            quote!(1.0)
        } else {
            product(num)
        };
        match den.len() {
            0 => num,
            1 => {
                let d = &den[0];
                quote!(#num / #d)
            }
            _ => {
                let d = product(den);
                quote!(#num / (#d))
            }
        }
    }

    /// The monomial as used in an entry: a hoisted name, or computed in place.
    fn monomial(&self, m: &Monomial) -> TokenStream {
        match self.names_of.get(m) {
            Some(name) => {
                let name = local(name);
                quote!(#name)
            }
            None => self.compute(m),
        }
    }

    fn lets(&self, names: &Names, opts: &Options) -> TokenStream {
        let mut s = TokenStream::new();
        for p in &self.params {
            let name = local(&self.locals[*p as usize]);
            let access = opts.access(*p as usize, names);
            s.extend(quote!(let #name = #access;));
        }
        for (a, name) in &self.recips {
            if let Atom::Recip(u) = a {
                let sum = sum_code(u, |m| self.compute(m));
                let name = local(name);
                s.extend(quote!(let #name = 1.0 / (#sum);));
            }
        }
        for ((a, x), name) in &self.powers {
            let (name, base, x) = (local(name), self.base(a), Literal::u32_unsuffixed(*x));
            s.extend(quote!(let #name = #base.powi(#x);));
        }
        for (m, name) in &self.hoisted {
            let (name, value) = (local(name), self.compute(m));
            s.extend(quote!(let #name = #value;));
        }
        s
    }

    /// One entry as a sum of terms.
    fn entry(&self, e: &Expr) -> TokenStream {
        sum_code(e, |m| self.monomial(m))
    }
}

/// The factors multiplied: `a * b * c` (nothing for no factors).
fn product(factors: Vec<TokenStream>) -> TokenStream {
    let mut out = TokenStream::new();
    for (k, f) in factors.into_iter().enumerate() {
        if k > 0 {
            out.extend(quote!(*));
        }
        out.extend(f);
    }
    out
}

/// An expression as a sum of terms, each monomial written by `monomial`.
fn sum_code(e: &Expr, monomial: impl Fn(&Monomial) -> TokenStream) -> TokenStream {
    let mut s = TokenStream::new();
    for (k, (m, c)) in e.terms().iter().enumerate() {
        match (k, c.is_negative()) {
            (_, true) => s.extend(quote!(-)),
            (0, false) => {}
            (_, false) => s.extend(quote!(+)),
        }
        let c = c.abs();
        if m.is_one() {
            s.extend(float_literal(&c));
        } else if c.is_one() {
            s.extend(monomial(m));
        } else {
            let (c, m) = (float_literal(&c), monomial(m));
            s.extend(quote!(#c * #m));
        }
    }
    s
}

fn params_only(m: &Monomial) -> bool {
    m.factors().iter().all(|(a, _)| matches!(a, Atom::Param(_)))
}

fn param_indices(m: &Monomial) -> impl Iterator<Item = u32> + '_ {
    m.factors().iter().filter_map(|(a, _)| match a {
        Atom::Param(p) => Some(*p),
        _ => None,
    })
}

/// The polynomials `p` of the reciprocal atoms `1/p` in a derivation's matrices, sorted.
pub fn denominators(d: &Derivation) -> Vec<Expr> {
    let mut out = BTreeSet::new();
    for matrix in [&d.mass, &d.damping, &d.gyroscopic, &d.stiffness] {
        for (_, _, e) in &matrix.entries {
            for (m, _) in e.terms() {
                for (a, _) in m.factors() {
                    if let Atom::Recip(u) = a {
                        out.insert((**u).clone());
                    }
                }
            }
        }
    }
    out.into_iter().collect()
}

/// `fn validate`, when the matrices have denominators other than parameters: the
/// parameter constraints, then every denominator nonzero (a typed error, not a NaN).
fn validate_fn(d: &Derivation, opts: &Options) -> TokenStream {
    let dens = denominators(d);
    if dens.is_empty() {
        return TokenStream::new();
    }
    let krate = &opts.crate_path;
    let checks = dens.iter().map(|u| {
        let code = sum_code(u, |m| {
            let factors: Vec<TokenStream> = m
                .factors()
                .iter()
                .filter_map(|(a, x)| match a {
                    Atom::Param(p) if *x == 1 => Some(opts.access(*p as usize, &d.names)),
                    Atom::Param(p) => {
                        let (access, x) = (
                            opts.access(*p as usize, &d.names),
                            Literal::i32_unsuffixed(*x),
                        );
                        Some(quote!(#access.powi(#x)))
                    }
                    _ => None,
                })
                .collect();
            product(factors)
        });
        let shown = str_lit(&d.names.display(u));
        quote! {
            if (#code) == 0.0 {
                return ::core::result::Result::Err(#krate::ModelError::ZeroDenominator {
                    denominator: ::std::string::ToString::to_string(#shown),
                });
            }
        }
    });
    quote! {
        fn validate(&self) -> ::core::result::Result<(), #krate::ModelError> {
            #krate::__private::check_params(#krate::ModelInfo::params(self), |key| #krate::ModelInfo::param(self, key))?;
            #(#checks)*
            ::core::result::Result::Ok(())
        }
    }
}

/// The name of the generated method that writes matrix `fname`'s entries.
fn fill_name(fname: &str) -> Ident {
    format_ident!("__rotorgen_fill_{fname}")
}

/// `LinearModel::{fname}`: a zero statically sized matrix, filled.
fn matrix_fn(fname: &str, n: usize, opts: &Options) -> TokenStream {
    let krate = &opts.crate_path;
    let (f, fill, n) = (
        format_ident!("{fname}"),
        fill_name(fname),
        Literal::usize_unsuffixed(n),
    );
    quote! {
        fn #f(&self) -> #krate::nalgebra::SMatrix<f64, #n, #n> {
            let mut mat = #krate::nalgebra::SMatrix::<f64, #n, #n>::zeros();
            self.#fill(&mut mat);
            mat
        }
    }
}

/// The method that writes the nonzero entries of a matrix into any zero-initialized matrix
/// indexed by `(row, column)` (statically or dynamically sized).
fn fill_fn(
    fname: &str,
    label: &'static str,
    matrix: &SparseMatrix,
    names: &Names,
    locals: &[String],
    opts: &Options,
) -> Result<TokenStream, CodegenError> {
    let mut body = TokenStream::new();
    if !matrix.entries.is_empty() {
        let cse = Cse::new(matrix, label, names, locals)?;
        body.extend(cse.lets(names, opts));
        for (i, j, e) in &matrix.entries {
            let (i, j, e) = (
                Literal::usize_unsuffixed(*i),
                Literal::usize_unsuffixed(*j),
                cse.entry(e),
            );
            body.extend(quote!(mat[(#i, #j)] = #e;));
        }
    }
    let fill = fill_name(fname);
    Ok(quote! {
        #[doc(hidden)]
        #[allow(unused_variables)]
        fn #fill<Mat: ::core::ops::IndexMut<(usize, usize), Output = f64>>(&self, mat: &mut Mat) {
            #body
        }
    })
}

/// A speed range as `Option<(f64, f64)>` tokens.
fn range_tokens(range: Option<(f64, f64)>) -> Option<TokenStream> {
    range.map(|(lo, hi)| {
        let (lo, hi) = (f64_tokens(lo), f64_tokens(hi));
        quote!(::core::option::Option::Some((#lo, #hi)))
    })
}

/// The `ModelInfo` methods of the declared [`Metadata`] (only those declared: the trait's
/// defaults say "none" for the others).
fn metadata_fns(meta: &Metadata) -> TokenStream {
    let mut s = TokenStream::new();
    if let Some(d) = &meta.description {
        let d = str_lit(d);
        s.extend(quote! {
            fn description(&self) -> ::core::option::Option<&'static str> {
                ::core::option::Option::Some(#d)
            }
        });
    }
    if let Some(r) = range_tokens(meta.speed_range_rpm) {
        s.extend(quote! {
            fn speed_range_rpm(&self) -> ::core::option::Option<(f64, f64)> { #r }
        });
    }
    if let Some(r) = range_tokens(meta.operating_range_rpm) {
        s.extend(quote! {
            fn operating_range_rpm(&self) -> ::core::option::Option<(f64, f64)> { #r }
        });
    }
    s
}

/// `param` and `set_param`: a `match` on the key.
fn param_fns(names: &Names, opts: &Options) -> TokenStream {
    let krate = &opts.crate_path;
    let keys: Vec<Literal> = names.params.iter().map(|k| str_lit(k)).collect();
    let access: Vec<TokenStream> = (0..names.params.len())
        .map(|i| opts.access(i, names))
        .collect();
    let known = str_lit(&names.params.join(", "));
    let unknown = quote! {
        _ => ::core::result::Result::Err(#krate::ModelError::UnknownParameter {
            name: ::std::string::ToString::to_string(key),
            known: ::std::string::ToString::to_string(#known),
        }),
    };
    quote! {
        fn param(&self, key: &str) -> ::core::result::Result<f64, #krate::ModelError> {
            match key {
                #(#keys => ::core::result::Result::Ok(#access),)*
                #unknown
            }
        }
        fn set_param(&mut self, key: &str, value: f64) -> ::core::result::Result<(), #krate::ModelError> {
            match key {
                #(#keys => {
                    #access = value;
                    ::core::result::Result::Ok(())
                })*
                #unknown
            }
        }
    }
}

/// `system_matrices`: heap matrices filled by the fill methods (`filled`), or converted.
fn system_matrices_fn(n: usize, filled: bool, opts: &Options) -> TokenStream {
    let krate = &opts.crate_path;
    if !filled {
        return quote! {
            fn system_matrices(&self) -> #krate::SystemMatrices {
                #krate::SystemMatrices::from_model(self)
            }
        };
    }
    let n = Literal::usize_unsuffixed(n);
    let fields = ["mass", "damping", "gyroscopic", "stiffness"].map(|f| format_ident!("{f}"));
    let fills = ["mass", "damping", "gyroscopic", "stiffness"].map(fill_name);
    quote! {
        fn system_matrices(&self) -> #krate::SystemMatrices {
            #(
                let mut #fields = #krate::nalgebra::DMatrix::<f64>::zeros(#n, #n);
                self.#fills(&mut #fields);
            )*
            #krate::SystemMatrices { mass, damping, gyroscopic, stiffness }
        }
    }
}

/// `fn bearings`, when the model declares any: each bearing's name, coordinate pair and
/// coefficient keys; and `fn seals`, the names of those declared as seals, when there are any.
fn bearings_fn(bearings: &[crate::DerivedBearing], opts: &Options) -> TokenStream {
    if bearings.is_empty() {
        return TokenStream::new();
    }
    let krate = &opts.crate_path;
    let items = bearings.iter().map(|b| {
        let name = str_lit(&b.name);
        let (x, y) = (
            Literal::usize_unsuffixed(b.x),
            Literal::usize_unsuffixed(b.y),
        );
        let keys = b.coefficients.iter().map(|k| str_lit(k));
        quote!(#krate::BearingInfo { name: #name, x: #x, y: #y, coefficients: [#(#keys),*] },)
    });
    let seals: Vec<Literal> = bearings
        .iter()
        .filter(|b| b.seal)
        .map(|b| str_lit(&b.name))
        .collect();
    let seals_fn = (!seals.is_empty()).then(|| {
        quote! {
            fn seals(&self) -> &'static [&'static str] {
                &[#(#seals),*]
            }
        }
    });
    quote! {
        fn bearings(&self) -> &'static [#krate::BearingInfo] {
            &[#(#items)*]
        }
        #seals_fn
    }
}

/// The `ModelInfo` impl; `filled` when the fill methods of [`generate`] exist (not in stubs);
/// `extra_items` (an overriding `validate`, `matrix_derivatives`, or nothing) go at its end.
fn model_info(
    names: &Names,
    spin: Option<&str>,
    constraints: Option<&[ParamConstraint]>,
    angles: &[usize],
    filled: bool,
    extra_items: TokenStream,
    opts: &Options,
) -> TokenStream {
    let krate = &opts.crate_path;
    let ty = &opts.type_name;
    let np = Literal::usize_unsuffixed(names.params.len());
    let ty_text = ty.to_string();
    let name = str_lit(ty_text.trim_start_matches("r#"));
    let angles = angles.iter().map(|a| Literal::usize_unsuffixed(*a));
    let params = names.params.iter().enumerate().map(|(i, key)| {
        let c = constraints
            .and_then(|c| c.get(i))
            .copied()
            .unwrap_or_default();
        let (key, positive, nonzero) = (str_lit(key), c.positive, c.nonzero);
        quote!(#krate::ParamInfo { key: #key, positive: #positive, nonzero: #nonzero },)
    });
    let spin = match spin {
        Some(w) => {
            let w = str_lit(w);
            quote!(::core::option::Option::Some(#w))
        }
        None => quote!(::core::option::Option::None),
    };
    let params_fns = param_fns(names, opts);
    let system = system_matrices_fn(names.coordinates.len(), filled, opts);
    let meta = metadata_fns(&opts.metadata);
    quote! {
        #[automatically_derived]
        impl #krate::ModelInfo for #ty {
            fn name(&self) -> &'static str { #name }
            fn dof_names(&self) -> &'static [&'static str] { &Self::DOF_NAMES }
            fn angular_dofs(&self) -> &'static [usize] { &[#(#angles),*] }
            fn params(&self) -> &'static [#krate::ParamInfo] {
                static PARAMS: [#krate::ParamInfo; #np] = [#(#params)*];
                &PARAMS
            }
            fn spin_symbol(&self) -> ::core::option::Option<&'static str> { #spin }
            fn equations(&self) -> &'static #krate::Equations { #ty::equations() }
            fn generated_source(&self) -> &'static str { #ty::generated_source() }
            #params_fns
            #system
            #meta
            #extra_items
        }
    }
}

fn inherent(names: &Names, eq: &PrintedEquations, opts: &Options) -> TokenStream {
    let krate = &opts.crate_path;
    let ty = &opts.type_name;
    let n = Literal::usize_unsuffixed(names.coordinates.len());
    let dofs = names.coordinates.iter().map(|c| str_lit(c));
    let matrices = [
        ("mass", &eq.mass),
        ("damping", &eq.damping),
        ("gyroscopic", &eq.gyroscopic),
        ("stiffness", &eq.stiffness),
        ("forcing", &eq.forcing),
    ]
    .map(|(field, p)| {
        let field = format_ident!("{field}");
        let (text, latex) = (str_lit(&p.text), str_lit(&p.latex));
        let entries = p.entries.iter().map(|(i, j, t)| {
            let (i, j, t) = (
                Literal::usize_unsuffixed(*i),
                Literal::usize_unsuffixed(*j),
                str_lit(t),
            );
            quote!((#i, #j, #t))
        });
        quote!(#field: #krate::MatrixEquations { text: #text, latex: #latex, entries: &[#(#entries),*] },)
    });
    let source = format_ident!("{SOURCE_CONST}");
    quote! {
        impl #ty {
            /// The generalized coordinates, in order.
            pub const DOF_NAMES: [&'static str; #n] = [#(#dofs),*];
            /// The symbolic matrices M, C_b, G, K and the forcing R(t), as derived at compile time.
            pub fn equations() -> &'static #krate::Equations {
                static EQUATIONS: #krate::Equations = #krate::Equations {
                    #(#matrices)*
                };
                &EQUATIONS
            }
            /// The Rust source generated for this model, pretty-printed.
            pub fn generated_source() -> &'static str { #source }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lagrange::ParamConstraint;

    fn p(i: u32) -> Expr {
        Expr::atom(Atom::Param(i))
    }
    fn term(f: &[(u32, i32)], c: Rational) -> Expr {
        Expr::term(
            Monomial::from_factors(f.iter().map(|&(p, x)| (Atom::Param(p), x)).collect()),
            c,
        )
    }

    /// A two-coordinate model with the shapes that matter: a shared `ei/l^3`, a power, a
    /// rational, a nested parameter key.
    fn derivation() -> Derivation {
        let names = Names {
            coordinates: vec!["x".into(), "theta".into()],
            params: vec!["m".into(), "ei".into(), "l".into(), "b.kxx".into()],
            spin: "omega".into(),
            time: "t".into(),
            ..Names::default()
        };
        let k = SparseMatrix::from_entries(
            2,
            vec![
                (0, 0, &term(&[(1, 1), (2, -3)], Rational::int(3)) + &p(3)),
                (0, 1, term(&[(1, 1), (2, -3)], Rational::int(-3))),
                (1, 0, term(&[(1, 1), (2, -2)], Rational::new(1, 3))),
                (1, 1, term(&[(1, 1), (2, -2)], Rational::new(3, 2))),
            ],
        );
        Derivation {
            name: "Two".into(),
            names,
            has_spin: true,
            mass: SparseMatrix::from_entries(
                2,
                vec![
                    (0, 0, p(0)),
                    (1, 1, term(&[(0, 1), (2, 2)], Rational::new(1, 12))),
                ],
            ),
            damping: SparseMatrix::zeros(2),
            gyroscopic: SparseMatrix::from_entries(2, vec![(0, 1, p(0)), (1, 0, -&p(0))]),
            stiffness: k,
            forcing: vec![Expr::zero(), Expr::zero()],
            constraints: vec![
                ParamConstraint {
                    positive: true,
                    nonzero: false,
                },
                ParamConstraint::default(),
                ParamConstraint {
                    positive: false,
                    nonzero: true,
                },
                ParamConstraint::default(),
            ],
            angles: vec![1],
            bearings: Vec::new(),
        }
    }

    fn generated() -> String {
        let d = derivation();
        pretty(&generate(&d, &Options::new("Two", &d.names)).unwrap()).unwrap()
    }

    /// The body of method `name` in pretty-printed impls (indented by four spaces).
    fn function<'a>(code: &'a str, name: &str) -> &'a str {
        let start = code
            .find(&format!("fn {name}("))
            .or_else(|| code.find(&format!("fn {name}<")))
            .unwrap();
        let end = code[start..].find("\n    }\n").unwrap();
        &code[start..start + end]
    }

    fn text(tokens: TokenStream) -> String {
        tokens.to_string()
    }

    #[test]
    fn literals_are_exact() {
        assert_eq!(text(float_literal(&Rational::int(3))), "3.0");
        assert_eq!(text(float_literal(&Rational::new(3, 2))), "1.5");
        assert_eq!(text(float_literal(&Rational::new(1, 1024))), "0.0009765625");
        assert_eq!(text(float_literal(&Rational::new(1, 3))), "(1.0 / 3.0)");
        assert_eq!(text(float_literal(&Rational::new(1, 10))), "(1.0 / 10.0)");
        assert_eq!(
            text(float_literal(&Rational::int(10_000_000))),
            "10000000.0"
        );
        // A large value is written out in full; it reads back as the same f64.
        let big = text(float_literal(&Rational::parse_decimal("1e30").unwrap()));
        assert_eq!(big.parse::<f64>().unwrap(), 1e30);
        let small = text(float_literal(&Rational::new(1, 1 << 40)));
        assert_eq!(small.parse::<f64>().unwrap(), 2f64.powi(-40));
    }

    #[test]
    fn stiffness_shares_subexpressions() {
        let code = generated();
        let k = function(&code, "__rotorgen_fill_stiffness");
        let expect = "fn __rotorgen_fill_stiffness<
        Mat: ::core::ops::IndexMut<(usize, usize), Output = f64>,
    >(&self, mat: &mut Mat) {
        let ei = self.ei;
        let l = self.l;
        let b_kxx = self.b.kxx;
        let l_pow2 = l.powi(2);
        let l_pow3 = l.powi(3);
        let t0 = ei / l_pow3;
        let t1 = ei / l_pow2;
        mat[(0, 0)] = 3.0 * t0 + b_kxx;
        mat[(0, 1)] = -3.0 * t0;
        mat[(1, 0)] = (1.0 / 3.0) * t1;
        mat[(1, 1)] = 1.5 * t1;";
        assert_eq!(k, expect);
        assert_eq!(
            function(&code, "stiffness"),
            "fn stiffness(&self) -> ::rotorgen::nalgebra::SMatrix<f64, 2, 2> {
        let mut mat = ::rotorgen::nalgebra::SMatrix::<f64, 2, 2>::zeros();
        self.__rotorgen_fill_stiffness(&mut mat);
        mat"
        );
        // The heap matrices of `system_matrices` are filled by the same methods.
        assert!(code.contains(
            "let mut stiffness = ::rotorgen::nalgebra::DMatrix::<f64>::zeros(2, 2);\n        self.__rotorgen_fill_stiffness(&mut stiffness);"
        ));
    }

    #[test]
    fn single_use_monomials_stay_inline_and_empty_matrices_are_zeros() {
        let code = generated();
        let m = function(&code, "__rotorgen_fill_mass");
        assert!(
            m.contains("mat[(1, 1)] = (1.0 / 12.0) * m * l_pow2;"),
            "{m}"
        );
        assert!(!m.contains("let t0"), "{m}");
        assert!(!m.contains("let ei"), "{m}");
        let damping = code.find("fn __rotorgen_fill_damping").unwrap();
        let c = &code[damping..damping + code[damping..].find("{}").unwrap()];
        assert!(!c.contains("mat["), "{c}");
        let g = function(&code, "__rotorgen_fill_gyroscopic");
        assert!(g.contains("mat[(1, 0)] = -m;"), "{g}");
    }

    #[test]
    fn model_info_lists_parameters_and_keys() {
        let code = generated();
        assert!(code.contains(
            "::rotorgen::ParamInfo {\n                key: \"m\",\n                positive: true,\n                nonzero: false,\n            },"
        ), "{code}");
        assert!(code.contains(
            "key: \"l\",\n                positive: false,\n                nonzero: true,"
        ));
        assert!(code.contains(r#""b.kxx" => ::core::result::Result::Ok(self.b.kxx),"#));
        assert!(code.contains(
            "\"b.kxx\" => {\n                self.b.kxx = value;\n                ::core::result::Result::Ok(())\n            }"
        ));
        assert!(code.contains(r#"known: ::std::string::ToString::to_string("m, ei, l, b.kxx")"#));
        assert!(code.contains(r#"::core::option::Option::Some("omega")"#));
        assert!(code.contains(r#"pub const DOF_NAMES: [&'static str; 2] = ["x", "theta"];"#));
        assert!(code.contains("fn angular_dofs(&self) -> &'static [usize] {\n        &[1]\n    }"));
        assert!(code.contains(
            "pub fn generated_source() -> &'static str {\n        GENERATED_SOURCE\n    }"
        ));
        // no metadata declared: the trait's defaults stay
        assert!(!code.contains("fn speed_range_rpm"));
        assert!(!code.contains("fn description"));
    }

    /// `fn bearings` lists every declared bearing; `fn seals` names those declared as seals,
    /// and is left out (the trait's default: none) when there are none.
    #[test]
    fn seals_are_listed_when_declared() {
        let with = |seal: bool| {
            let mut d = derivation();
            d.bearings = vec![crate::DerivedBearing {
                name: "b".into(),
                x: 0,
                y: 1,
                coefficients: crate::BearingDecl::FIELDS.map(|f| format!("b.{f}")),
                seal,
            }];
            pretty(&generate(&d, &Options::new("Two", &d.names)).unwrap()).unwrap()
        };
        let bearing = with(false);
        assert!(bearing.contains("name: \"b\","), "{bearing}");
        assert!(!bearing.contains("fn seals"), "{bearing}");
        let seal = with(true);
        assert!(seal.contains("name: \"b\","), "{seal}");
        assert!(
            seal.contains("fn seals(&self) -> &'static [&'static str] {\n        &[\"b\"]\n    }"),
            "{seal}"
        );
    }

    #[test]
    fn metadata_is_emitted_when_declared() {
        let d = derivation();
        let mut opts = Options::new("Two", &d.names);
        opts.metadata = Metadata {
            description: Some("two \"quoted\" DOFs".into()),
            speed_range_rpm: Some((0.0, 30000.0)),
            operating_range_rpm: Some((1500.0, 9000.5)),
        };
        let code = pretty(&generate(&d, &opts).unwrap()).unwrap();
        assert!(
            code.contains(
                "fn speed_range_rpm(&self) -> ::core::option::Option<(f64, f64)> {\n        ::core::option::Option::Some((0.0, 30000.0))\n    }"
            ),
            "{code}"
        );
        assert!(code.contains("::core::option::Option::Some((1500.0, 9000.5))"));
        assert!(code.contains(r#"::core::option::Option::Some("two \"quoted\" DOFs")"#));
        assert_eq!(range_problem(0.0, 30000.0), None);
        assert!(range_problem(10.0, 10.0).is_some());
        assert!(range_problem(-1.0, 10.0).is_some());
        assert!(range_problem(0.0, f64::NAN).is_some());
    }

    #[test]
    fn equations_are_embedded_as_literals() {
        let code = generated();
        assert!(
            code.contains(
                r#"stiffness: ::rotorgen::MatrixEquations {
                text: "[ 3*ei/l^3 + b.kxx"#
            ),
            "{code}"
        );
    }

    #[test]
    fn locals_avoid_keywords_and_collisions() {
        let names = Names {
            params: vec![
                "type".into(),
                "a.b".into(),
                "a_b".into(),
                "mat".into(),
                "1x".into(),
                "gen".into(),
            ],
            ..Names::default()
        };
        let locals = param_locals(&names);
        assert_eq!(locals[..5], ["type_", "a_b", "a_b_", "mat_", "p_1x"]);
        // every local is an identifier syn accepts (not a keyword)
        for l in &locals {
            assert!(syn::parse_str::<syn::Ident>(l).is_ok(), "{l}");
        }
        // fields that are keywords are read as raw identifiers
        assert_eq!(self_path("type").to_string(), "self . r#type");
        assert_eq!(self_path("b.kxx").to_string(), "self . b . kxx");
        assert_eq!(field_ident("match").to_string(), "r#match");
    }

    #[test]
    fn custom_access_and_crate_path() {
        let d = derivation();
        let mut opts = Options::new("Two", &d.names);
        opts.crate_path = quote!(::my_rotorgen);
        opts.param_access = (0..4usize).map(|i| quote!(self.values[#i])).collect();
        let code = pretty(&generate(&d, &opts).unwrap()).unwrap();
        assert!(code.contains("impl ::my_rotorgen::LinearModel<2> for Two"));
        assert!(code.contains("let ei = self.values[1usize];"), "{code}");
    }

    #[test]
    fn reciprocals_are_computed_once_and_their_denominators_validated() {
        // K = ei l/(ei + l) and K² = (ei l)²/(ei + l)²: one `r0`, its square hoisted.
        let r = (&p(1) + &p(2)).recip().unwrap();
        let series = &(&p(1) * &p(2)) * &r;
        let mut d = derivation();
        d.stiffness = SparseMatrix::from_entries(
            2,
            vec![
                (0, 0, series.clone()),
                (1, 1, &series * &series),
                (0, 1, &r * &r),
            ],
        );
        let code = pretty(&generate(&d, &Options::new("Beam", &d.names)).unwrap()).unwrap();
        let k = function(&code, "__rotorgen_fill_stiffness");
        assert!(k.contains("let r0 = 1.0 / (ei + l);"), "{k}");
        assert!(k.contains("let r0_pow2 = r0.powi(2);"), "{k}");
        assert_eq!(k.matches("1.0 / (").count(), 1, "{k}");
        let v = function(&code, "validate");
        assert!(v.contains("check_params("), "{v}");
        assert!(v.contains("if (self.ei + self.l) == 0.0"), "{v}");
        assert!(v.contains("ZeroDenominator"), "{v}");
        assert_eq!(denominators(&d), vec![&p(1) + &p(2)]);
        // Without reciprocals the trait's default `validate` stays.
        assert!(!generated().contains("fn validate("));
    }

    #[test]
    fn non_parameter_atoms_are_rejected() {
        let mut d = derivation();
        d.stiffness = SparseMatrix::from_entries(2, vec![(0, 0, Expr::atom(Atom::Spin))]);
        let err = generate(&d, &Options::new("Two", &d.names)).unwrap_err();
        assert!(
            err.to_string().contains("K entry (0, 0) contains `omega`"),
            "{err}"
        );
    }

    #[test]
    fn stub_has_the_declared_size_and_zero_matrices() {
        let d = derivation();
        let stub = stub(&d.names, &Options::new("Two", &d.names));
        let code = pretty(&stub).unwrap();
        assert!(code.contains("impl ::rotorgen::LinearModel<2> for Two"));
        assert_eq!(code.matches("::zeros()").count(), 4);
        assert!(code.contains("not derived"));
        let wrapped = pretty(&wrap(&stub, "src \"quoted\"")).unwrap();
        assert!(
            wrapped.starts_with(
                "const _: () = {\n    const GENERATED_SOURCE: &str = \"src \\\"quoted\\\"\";\n"
            ),
            "{wrapped}"
        );
        assert!(wrapped.ends_with("};\n"));
    }

    #[test]
    fn chain_model_code_is_one_short_statement_per_entry() {
        use crate::chain::{GyroForm, chain_spec};
        let d = crate::derive_model(&chain_spec(10, GyroForm::Force)).unwrap();
        let code = pretty(&generate(&d, &Options::new("Chain10", &d.names)).unwrap()).unwrap();
        let k = function(&code, "__rotorgen_fill_stiffness");
        let statements = k
            .lines()
            .filter(|l| l.trim_start().starts_with("mat["))
            .count();
        assert_eq!(statements, d.stiffness.entries.len());
        assert!(k.lines().skip(1).all(|l| l.len() < 120), "{k}");
        // 3EI/L³-type monomials are computed once
        assert_eq!(k.matches("/ le_pow3").count(), 1, "{k}");
    }

    #[test]
    fn output_is_deterministic() {
        assert_eq!(generated(), generated());
    }
}
