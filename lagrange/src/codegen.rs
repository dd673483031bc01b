//! Code generation: the Rust source of the runtime traits' impls, from a [`Derivation`].
//!
//! The proc-macro parses the returned text into tokens; the command line can write the same
//! text for a model file. What is generated for a struct `Name` of `N` coordinates:
//! - `impl LinearModel<N> for Name`: `mass`, `damping`, `gyroscopic`, `stiffness` as
//!   straight-line arithmetic that starts from `SMatrix::zeros()` and assigns only the
//!   nonzero entries, one statement per entry (so a 1000-DOF model still compiles).
//!   Each function reads the parameters it needs once, hoists every parameter power
//!   (`l.powi(3)`) and every compound monomial used more than once (`ei / l_pow3`) into a
//!   `let`, and writes rational coefficients as exact `f64` literals (`1.5`), or as an `f64`
//!   division (`(1.0 / 3.0)`) when the value has no exact binary form.
//! - `impl ModelInfo for Name`: name, coordinates, parameters with their constraints,
//!   parameter access by key, the printed equations and the generated source.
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
//! let code = codegen::generate(&d, &codegen::Options::new("Oscillator", &d.names)).unwrap();
//! assert!(code.contains("impl ::rotorgen::LinearModel<1> for Oscillator"));
//! assert!(code.contains("mat[(0, 0)] = k;"));
//! ```

use std::collections::{BTreeSet, HashMap, HashSet};
use std::fmt::Write;

use crate::expr::{Atom, Expr, Monomial};
use crate::lagrange::{Derivation, ParamConstraint, SparseMatrix};
use crate::print::{Names, PrintedEquations};
use crate::rational::Rational;

/// The name of the constant holding the pretty-printed generated source (see [`wrap`]).
pub const SOURCE_CONST: &str = "GENERATED_SOURCE";

/// How to generate code for one model.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Options {
    /// The type the impls are for (`EightDof`).
    pub type_name: String,
    /// The path of the runtime crate (`::rotorgen`).
    pub crate_path: String,
    /// For each parameter, in the derivation's order, an expression that reads it from
    /// `self` and can be assigned to: `self.m1`, `self.bearing1.kxx`.
    pub param_access: Vec<String>,
}

impl Options {
    /// Options for a struct whose parameter `key` is the field path `self.key`.
    pub fn new(type_name: impl Into<String>, names: &Names) -> Self {
        Options {
            type_name: type_name.into(),
            crate_path: "::rotorgen".to_string(),
            param_access: names.params.iter().map(|k| format!("self.{k}")).collect(),
        }
    }

    fn access(&self, i: usize, names: &Names) -> String {
        match self.param_access.get(i) {
            Some(a) => a.clone(),
            None => format!("self.{}", names.params.get(i).map_or("_", String::as_str)),
        }
    }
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
}

/// The impls of a derivation, as Rust source (not pretty-printed).
pub fn generate(d: &Derivation, opts: &Options) -> Result<String, CodegenError> {
    let names = &d.names;
    let n = names.coordinates.len();
    let locals = param_locals(names);
    let krate = &opts.crate_path;
    let mut out = String::new();
    let _ = writeln!(out, "#[automatically_derived]");
    let _ = writeln!(
        out,
        "impl {krate}::LinearModel<{n}> for {} {{",
        opts.type_name
    );
    let mut fills = String::new();
    for (fname, label, matrix) in [
        ("mass", "M", &d.mass),
        ("damping", "C_b", &d.damping),
        ("gyroscopic", "G", &d.gyroscopic),
        ("stiffness", "K", &d.stiffness),
    ] {
        out.push_str(&matrix_fn(fname, n, opts));
        fills.push_str(&fill_fn(fname, label, matrix, names, &locals, opts)?);
    }
    out.push_str("}\n");
    // The entries are written by one generic method per matrix, so that `system_matrices`
    // fills heap matrices directly: a statically sized matrix of a large model (200 kB at
    // 160 DOF) would otherwise sit on the stack, several times over in a debug build.
    let _ = writeln!(out, "impl {} {{\n{fills}}}", opts.type_name);
    let spin = d.has_spin.then_some(names.spin.as_str());
    let validate = validate_fn(d, opts);
    out.push_str(&model_info(
        names,
        spin,
        Some(&d.constraints),
        true,
        &validate,
        opts,
    ));
    out.push_str(&inherent(names, &PrintedEquations::new(d), opts));
    Ok(out)
}

/// Stand-in impls for a model that failed to derive: zero matrices of the declared size,
/// the declared coordinates and parameters, and equations that say why they are missing.
/// Emitted next to the `compile_error!`s so the rest of the user's crate still type-checks.
pub fn stub(names: &Names, opts: &Options) -> String {
    let n = names.coordinates.len();
    let krate = &opts.crate_path;
    let mut out = String::new();
    let _ = writeln!(out, "#[automatically_derived]");
    let _ = writeln!(
        out,
        "impl {krate}::LinearModel<{n}> for {} {{",
        opts.type_name
    );
    for f in ["mass", "damping", "gyroscopic", "stiffness"] {
        let _ = writeln!(
            out,
            "fn {f}(&self) -> {krate}::nalgebra::SMatrix<f64, {n}, {n}> {{ {krate}::nalgebra::SMatrix::<f64, {n}, {n}>::zeros() }}"
        );
    }
    out.push_str("}\n");
    let spin = (!names.spin.is_empty()).then_some(names.spin.as_str());
    out.push_str(&model_info(names, spin, None, false, "", opts));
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
    out.push_str(&inherent(names, &eq, opts));
    out
}

/// Wraps generated impls in `const _: () = { ... };` with the constant [`SOURCE_CONST`]
/// that their `generated_source()` returns.
pub fn wrap(items: &str, source: &str) -> String {
    format!("const _: () = {{\nconst {SOURCE_CONST}: &str = {source:?};\n{items}}};\n")
}

/// Rust keywords (strict, reserved and the 2024 `gen`), which cannot name a local.
const KEYWORDS: [&str; 52] = [
    "as", "break", "const", "continue", "crate", "else", "enum", "extern", "false", "fn", "for",
    "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return",
    "self", "Self", "static", "struct", "super", "trait", "true", "type", "unsafe", "use", "where",
    "while", "async", "await", "dyn", "abstract", "become", "box", "do", "final", "macro",
    "override", "priv", "typeof", "unsized", "virtual", "yield", "try", "gen",
];

/// Local names the generated functions use for themselves.
const RESERVED: [&str; 4] = ["mat", "key", "value", "_"];

/// A fresh identifier based on `want`, not in `used`; records it.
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
    while KEYWORDS.contains(&name.as_str())
        || RESERVED.contains(&name.as_str())
        || used.contains(&name)
    {
        name.push('_');
    }
    used.insert(name.clone());
    name
}

/// The local variable name of each parameter: its key with `.` as `_` (`bearing1_kxx`).
fn param_locals(names: &Names) -> Vec<String> {
    let mut used = HashSet::new();
    names.params.iter().map(|k| fresh(&mut used, k)).collect()
}

/// An `f64` literal with exactly the value `r` (non-negative), or an `f64` division of two
/// exact literals when `r` has no exact binary form.
fn float_literal(r: &Rational) -> String {
    let (n, d) = r.parts();
    if let (Ok(n), Ok(d)) = (n.parse::<i128>(), d.parse::<i128>()) {
        let exact = |x: i128| x.unsigned_abs() <= 1u128 << 53;
        if d > 0 && d & (d - 1) == 0 && exact(n) {
            return f64_text(n as f64 / d as f64);
        }
        if exact(n) && exact(d) {
            return format!("({} / {})", f64_text(n as f64), f64_text(d as f64));
        }
    }
    f64_text(r.to_f64())
}

fn f64_text(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else if x.is_nan() {
        "f64::NAN".to_string()
    } else if x > 0.0 {
        "f64::INFINITY".to_string()
    } else {
        "f64::NEG_INFINITY".to_string()
    }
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

impl<'a> Cse<'a> {
    fn new(
        matrix: &SparseMatrix,
        label: &'static str,
        names: &Names,
        locals: &'a [String],
    ) -> Result<Self, CodegenError> {
        let mut params = BTreeSet::new();
        let mut recip_atoms: Vec<&Atom> = Vec::new();
        let mut pows = BTreeSet::new();
        let mut uses: HashMap<&Monomial, usize> = HashMap::new();
        let mut order: Vec<&Monomial> = Vec::new();
        for (i, j, e) in &matrix.entries {
            for (m, _) in e.terms() {
                for (a, x) in m.factors() {
                    match a {
                        Atom::Param(p) => {
                            params.insert(*p);
                        }
                        Atom::Recip(u) if u.terms().iter().all(|(m, _)| params_only(m)) => {
                            params.extend(u.terms().iter().flat_map(|(m, _)| param_indices(m)));
                            if !recip_atoms.contains(&a) {
                                recip_atoms.push(a);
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
                        pows.insert((a.clone(), x.unsigned_abs()));
                    }
                }
                let compound = m.factors().len() >= 2 || m.factors().iter().any(|(_, x)| *x < 0);
                if compound {
                    let count = uses.entry(m).or_insert(0);
                    if *count == 0 {
                        order.push(m);
                    }
                    *count += 1;
                }
            }
        }
        let mut used: HashSet<String> = locals.iter().cloned().collect();
        let recips: Vec<(Atom, String)> = recip_atoms
            .into_iter()
            .enumerate()
            .map(|(k, a)| (a.clone(), fresh(&mut used, &format!("r{k}"))))
            .collect();
        let base_name = |a: &Atom| match a {
            Atom::Param(p) => locals[*p as usize].clone(),
            _ => recips
                .iter()
                .find(|(b, _)| b == a)
                .map_or_else(String::new, |(_, n)| n.clone()),
        };
        let powers = pows
            .into_iter()
            .map(|(a, x)| {
                let name = fresh(&mut used, &format!("{}_pow{x}", base_name(&a)));
                ((a, x), name)
            })
            .collect();
        let mut cse = Cse {
            locals,
            params,
            recips,
            powers,
            hoisted: Vec::new(),
            names_of: HashMap::new(),
        };
        let mut k = 0;
        for m in order {
            if uses[m] >= 2 {
                let name = fresh(&mut used, &format!("t{k}"));
                k += 1;
                cse.names_of.insert(m.clone(), name.clone());
                cse.hoisted.push((m.clone(), name));
            }
        }
        Ok(cse)
    }

    /// The local holding a parameter or a reciprocal.
    fn base(&self, a: &Atom) -> String {
        match a {
            Atom::Param(p) => self.locals[*p as usize].clone(),
            _ => self
                .recips
                .iter()
                .find(|(b, _)| b == a)
                .map_or_else(String::new, |(_, n)| n.clone()),
        }
    }

    fn factor(&self, a: &Atom, x: u32) -> String {
        if x == 1 {
            return self.base(a);
        }
        self.powers
            .iter()
            .find(|((b, y), _)| b == a && *y == x)
            .map_or_else(
                || format!("{}.powi({x})", self.base(a)),
                |(_, name)| name.clone(),
            )
    }

    /// The monomial computed from the locals, not using the hoisted names.
    fn compute(&self, m: &Monomial) -> String {
        let mut num = Vec::new();
        let mut den = Vec::new();
        for (a, x) in m.factors() {
            if matches!(a, Atom::Param(_) | Atom::Recip(_)) {
                let f = self.factor(a, x.unsigned_abs());
                if *x > 0 { num.push(f) } else { den.push(f) }
            }
        }
        let num = if num.is_empty() {
            "1.0".to_string()
        } else {
            num.join(" * ")
        };
        match den.len() {
            0 => num,
            1 => format!("{num} / {}", den[0]),
            _ => format!("{num} / ({})", den.join(" * ")),
        }
    }

    /// The monomial as used in an entry: a hoisted name, or computed in place.
    fn monomial(&self, m: &Monomial) -> String {
        self.names_of
            .get(m)
            .cloned()
            .unwrap_or_else(|| self.compute(m))
    }

    fn lets(&self, names: &Names, opts: &Options) -> String {
        let mut s = String::new();
        for p in &self.params {
            let _ = writeln!(
                s,
                "let {} = {};",
                self.locals[*p as usize],
                opts.access(*p as usize, names)
            );
        }
        for (a, name) in &self.recips {
            if let Atom::Recip(u) = a {
                let sum = sum_code(u, |m| self.compute(m));
                let _ = writeln!(s, "let {name} = 1.0 / ({sum});");
            }
        }
        for ((a, x), name) in &self.powers {
            let _ = writeln!(s, "let {name} = {}.powi({x});", self.base(a));
        }
        for (m, name) in &self.hoisted {
            let _ = writeln!(s, "let {name} = {};", self.compute(m));
        }
        s
    }

    /// One entry as a sum of terms.
    fn entry(&self, e: &Expr) -> String {
        sum_code(e, |m| self.monomial(m))
    }
}

/// An expression as a sum of terms, each monomial written by `monomial`.
fn sum_code(e: &Expr, monomial: impl Fn(&Monomial) -> String) -> String {
    let mut s = String::new();
    for (k, (m, c)) in e.terms().iter().enumerate() {
        match (k, c.is_negative()) {
            (0, true) => s.push('-'),
            (0, false) => {}
            (_, true) => s.push_str(" - "),
            (_, false) => s.push_str(" + "),
        }
        let c = c.abs();
        if m.is_one() {
            s.push_str(&float_literal(&c));
        } else if c.is_one() {
            s.push_str(&monomial(m));
        } else {
            let _ = write!(s, "{} * {}", float_literal(&c), monomial(m));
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
fn validate_fn(d: &Derivation, opts: &Options) -> String {
    let dens = denominators(d);
    if dens.is_empty() {
        return String::new();
    }
    let krate = &opts.crate_path;
    let mut s = format!(
        "fn validate(&self) -> ::core::result::Result<(), {krate}::ModelError> {{
         {krate}::__private::check_params({krate}::ModelInfo::params(self), |key| {krate}::ModelInfo::param(self, key))?;
"
    );
    for u in &dens {
        let code = sum_code(u, |m| {
            let factors: Vec<String> = m
                .factors()
                .iter()
                .filter_map(|(a, x)| match a {
                    Atom::Param(p) if *x == 1 => Some(opts.access(*p as usize, &d.names)),
                    Atom::Param(p) => {
                        Some(format!("{}.powi({x})", opts.access(*p as usize, &d.names)))
                    }
                    _ => None,
                })
                .collect();
            factors.join(" * ")
        });
        let _ = writeln!(
            s,
            "if ({code}) == 0.0 {{ return ::core::result::Result::Err({krate}::ModelError::ZeroDenominator {{ denominator: ::std::string::ToString::to_string({}) }}); }}",
            str_lit(&d.names.display(u))
        );
    }
    s.push_str(
        "::core::result::Result::Ok(())
}
",
    );
    s
}

/// The name of the generated method that writes matrix `fname`'s entries.
fn fill_name(fname: &str) -> String {
    format!("__rotorgen_fill_{fname}")
}

/// `LinearModel::{fname}`: a zero statically sized matrix, filled.
fn matrix_fn(fname: &str, n: usize, opts: &Options) -> String {
    let krate = &opts.crate_path;
    format!(
        "fn {fname}(&self) -> {krate}::nalgebra::SMatrix<f64, {n}, {n}> {{\n\
         let mut mat = {krate}::nalgebra::SMatrix::<f64, {n}, {n}>::zeros();\n\
         self.{}(&mut mat);\nmat\n}}\n",
        fill_name(fname)
    )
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
) -> Result<String, CodegenError> {
    let mut s = format!(
        "#[doc(hidden)]\n#[allow(unused_variables)]\nfn {}<Mat: ::core::ops::IndexMut<(usize, usize), Output = f64>>(&self, mat: &mut Mat) {{\n",
        fill_name(fname)
    );
    if !matrix.entries.is_empty() {
        let cse = Cse::new(matrix, label, names, locals)?;
        s.push_str(&cse.lets(names, opts));
        for (i, j, e) in &matrix.entries {
            let _ = writeln!(s, "mat[({i}, {j})] = {};", cse.entry(e));
        }
    }
    s.push_str("}\n");
    Ok(s)
}

fn str_lit(s: &str) -> String {
    format!("{s:?}")
}

/// The `ModelInfo` impl; `filled` when the fill methods of [`generate`] exist (not in stubs);
/// `extra_items` (an overriding `validate`, or nothing) go at its end.
fn model_info(
    names: &Names,
    spin: Option<&str>,
    constraints: Option<&[ParamConstraint]>,
    filled: bool,
    extra_items: &str,
    opts: &Options,
) -> String {
    let krate = &opts.crate_path;
    let ty = &opts.type_name;
    let np = names.params.len();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "#[automatically_derived]\nimpl {krate}::ModelInfo for {ty} {{"
    );
    let _ = writeln!(s, "fn name(&self) -> &'static str {{ {} }}", str_lit(ty));
    let _ = writeln!(
        s,
        "fn dof_names(&self) -> &'static [&'static str] {{ &Self::DOF_NAMES }}"
    );
    let _ = writeln!(s, "fn params(&self) -> &'static [{krate}::ParamInfo] {{");
    let _ = writeln!(s, "static PARAMS: [{krate}::ParamInfo; {np}] = [");
    for (i, key) in names.params.iter().enumerate() {
        let c = constraints
            .and_then(|c| c.get(i))
            .copied()
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "{krate}::ParamInfo {{ key: {}, positive: {}, nonzero: {} }},",
            str_lit(key),
            c.positive,
            c.nonzero
        );
    }
    s.push_str("];\n&PARAMS\n}\n");
    match spin {
        Some(w) => {
            let _ = writeln!(
                s,
                "fn spin_symbol(&self) -> ::core::option::Option<&'static str> {{ ::core::option::Option::Some({}) }}",
                str_lit(w)
            );
        }
        None => {
            let _ = writeln!(
                s,
                "fn spin_symbol(&self) -> ::core::option::Option<&'static str> {{ ::core::option::Option::None }}"
            );
        }
    }
    let _ = writeln!(
        s,
        "fn equations(&self) -> &'static {krate}::Equations {{ {ty}::equations() }}"
    );
    let _ = writeln!(
        s,
        "fn generated_source(&self) -> &'static str {{ {ty}::generated_source() }}"
    );
    let known = str_lit(&names.params.join(", "));
    let unknown = format!(
        "_ => ::core::result::Result::Err({krate}::ModelError::UnknownParameter {{ name: ::std::string::ToString::to_string(key), known: ::std::string::ToString::to_string({known}) }}),"
    );
    let _ = writeln!(
        s,
        "fn param(&self, key: &str) -> ::core::result::Result<f64, {krate}::ModelError> {{\nmatch key {{"
    );
    for (i, key) in names.params.iter().enumerate() {
        let _ = writeln!(
            s,
            "{} => ::core::result::Result::Ok({}),",
            str_lit(key),
            opts.access(i, names)
        );
    }
    let _ = writeln!(s, "{unknown}\n}}\n}}");
    let _ = writeln!(
        s,
        "fn set_param(&mut self, key: &str, value: f64) -> ::core::result::Result<(), {krate}::ModelError> {{\nmatch key {{"
    );
    for (i, key) in names.params.iter().enumerate() {
        let _ = writeln!(
            s,
            "{} => {{ {} = value; ::core::result::Result::Ok(()) }}",
            str_lit(key),
            opts.access(i, names)
        );
    }
    let _ = writeln!(s, "{unknown}\n}}\n}}");
    if filled {
        let n = names.coordinates.len();
        let _ = writeln!(s, "fn system_matrices(&self) -> {krate}::SystemMatrices {{");
        for f in ["mass", "damping", "gyroscopic", "stiffness"] {
            let _ = writeln!(
                s,
                "let mut {f} = {krate}::nalgebra::DMatrix::<f64>::zeros({n}, {n});\nself.{}(&mut {f});",
                fill_name(f)
            );
        }
        let _ = writeln!(
            s,
            "{krate}::SystemMatrices {{ mass, damping, gyroscopic, stiffness }}\n}}"
        );
    } else {
        let _ = writeln!(
            s,
            "fn system_matrices(&self) -> {krate}::SystemMatrices {{ {krate}::SystemMatrices::from_model(self) }}"
        );
    }
    s.push_str(extra_items);
    s.push_str("}\n");
    s
}

fn inherent(names: &Names, eq: &PrintedEquations, opts: &Options) -> String {
    let krate = &opts.crate_path;
    let n = names.coordinates.len();
    let mut s = String::new();
    let _ = writeln!(s, "impl {} {{", opts.type_name);
    let dofs: Vec<String> = names.coordinates.iter().map(|c| str_lit(c)).collect();
    let _ = writeln!(s, "/// The generalized coordinates, in order.");
    let _ = writeln!(
        s,
        "pub const DOF_NAMES: [&'static str; {n}] = [{}];",
        dofs.join(", ")
    );
    let _ = writeln!(
        s,
        "/// The symbolic matrices M, C_b, G, K and the forcing R(t), as derived at compile time."
    );
    let _ = writeln!(s, "pub fn equations() -> &'static {krate}::Equations {{");
    let _ = writeln!(
        s,
        "static EQUATIONS: {krate}::Equations = {krate}::Equations {{"
    );
    for (field, p) in [
        ("mass", &eq.mass),
        ("damping", &eq.damping),
        ("gyroscopic", &eq.gyroscopic),
        ("stiffness", &eq.stiffness),
        ("forcing", &eq.forcing),
    ] {
        let entries: Vec<String> = p
            .entries
            .iter()
            .map(|(i, j, t)| format!("({i}, {j}, {})", str_lit(t)))
            .collect();
        let _ = writeln!(
            s,
            "{field}: {krate}::MatrixEquations {{ text: {}, latex: {}, entries: &[{}] }},",
            str_lit(&p.text),
            str_lit(&p.latex),
            entries.join(", ")
        );
    }
    s.push_str("};\n&EQUATIONS\n}\n");
    let _ = writeln!(
        s,
        "/// The Rust source generated for this model, pretty-printed."
    );
    let _ = writeln!(
        s,
        "pub fn generated_source() -> &'static str {{ {SOURCE_CONST} }}"
    );
    s.push_str("}\n");
    s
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
        }
    }

    fn generated() -> String {
        let d = derivation();
        generate(&d, &Options::new("Two", &d.names)).unwrap()
    }

    fn function<'a>(code: &'a str, name: &str) -> &'a str {
        let start = code
            .find(&format!("fn {name}("))
            .or_else(|| code.find(&format!("fn {name}<")))
            .unwrap();
        let end = code[start..].find("\n}\n").unwrap();
        &code[start..start + end]
    }

    #[test]
    fn literals_are_exact() {
        assert_eq!(float_literal(&Rational::int(3)), "3.0");
        assert_eq!(float_literal(&Rational::new(3, 2)), "1.5");
        assert_eq!(float_literal(&Rational::new(1, 1024)), "0.0009765625");
        assert_eq!(float_literal(&Rational::new(1, 3)), "(1.0 / 3.0)");
        assert_eq!(float_literal(&Rational::new(1, 10)), "(1.0 / 10.0)");
        assert_eq!(float_literal(&Rational::int(10_000_000)), "10000000.0");
        assert_eq!(
            float_literal(&Rational::parse_decimal("1e30").unwrap()),
            "1e30"
        );
    }

    #[test]
    fn stiffness_shares_subexpressions() {
        let code = generated();
        let k = function(&code, "__rotorgen_fill_stiffness");
        let expect = "fn __rotorgen_fill_stiffness<Mat: ::core::ops::IndexMut<(usize, usize), Output = f64>>(&self, mat: &mut Mat) {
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
            "let mut stiffness = ::rotorgen::nalgebra::DMatrix::<f64>::zeros(2, 2);\nself.__rotorgen_fill_stiffness(&mut stiffness);"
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
        let c = function(&code, "__rotorgen_fill_damping");
        assert!(!c.contains("mat["), "{c}");
        let g = function(&code, "__rotorgen_fill_gyroscopic");
        assert!(g.contains("mat[(1, 0)] = -m;"), "{g}");
    }

    #[test]
    fn model_info_lists_parameters_and_keys() {
        let code = generated();
        assert!(
            code.contains(r#"::rotorgen::ParamInfo { key: "m", positive: true, nonzero: false },"#)
        );
        assert!(
            code.contains(r#"::rotorgen::ParamInfo { key: "l", positive: false, nonzero: true },"#)
        );
        assert!(code.contains(r#""b.kxx" => ::core::result::Result::Ok(self.b.kxx),"#));
        assert!(
            code.contains(r#""b.kxx" => { self.b.kxx = value; ::core::result::Result::Ok(()) }"#)
        );
        assert!(code.contains(r#"known: ::std::string::ToString::to_string("m, ei, l, b.kxx")"#));
        assert!(code.contains(r#"::core::option::Option::Some("omega")"#));
        assert!(code.contains(r#"pub const DOF_NAMES: [&'static str; 2] = ["x", "theta"];"#));
        assert!(code.contains("pub fn generated_source() -> &'static str { GENERATED_SOURCE }"));
    }

    #[test]
    fn equations_are_embedded_as_literals() {
        let code = generated();
        assert!(
            code.contains(r#"stiffness: ::rotorgen::MatrixEquations { text: "[ 3*ei/l^3 + b.kxx"#),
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
            ],
            ..Names::default()
        };
        assert_eq!(
            param_locals(&names),
            ["type_", "a_b", "a_b_", "mat_", "p_1x"]
        );
    }

    #[test]
    fn custom_access_and_crate_path() {
        let d = derivation();
        let mut opts = Options::new("Two", &d.names);
        opts.crate_path = "::my_rotorgen".into();
        opts.param_access = (0..4).map(|i| format!("self.values[{i}]")).collect();
        let code = generate(&d, &opts).unwrap();
        assert!(code.contains("impl ::my_rotorgen::LinearModel<2> for Two"));
        assert!(code.contains("let ei = self.values[1];"));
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
        let code = generate(&d, &Options::new("Beam", &d.names)).unwrap();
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
        let code = stub(&d.names, &Options::new("Two", &d.names));
        assert!(code.contains("impl ::rotorgen::LinearModel<2> for Two"));
        assert_eq!(code.matches("::zeros()").count(), 4);
        assert!(code.contains("not derived"));
        let wrapped = wrap(&code, "src \"quoted\"");
        assert!(wrapped.starts_with(
            "const _: () = {\nconst GENERATED_SOURCE: &str = \"src \\\"quoted\\\"\";\n"
        ));
        assert!(wrapped.ends_with("};\n"));
    }

    #[test]
    fn chain_model_code_is_one_short_statement_per_entry() {
        use crate::chain::{GyroForm, chain_spec};
        let d = crate::derive_model(&chain_spec(10, GyroForm::Force)).unwrap();
        let code = generate(&d, &Options::new("Chain10", &d.names)).unwrap();
        let k = function(&code, "__rotorgen_fill_stiffness");
        let statements = k.lines().filter(|l| l.starts_with("mat[")).count();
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
