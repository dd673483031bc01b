//! Reading a model file into an engine declaration ([`ModelSpec`]) plus parameter metadata,
//! stations and unbalance, then deriving it ([`load_model`]).

use rotorgen_lagrange::lower::Symbols;
use rotorgen_lagrange::parse::parse_expr_at;
use rotorgen_lagrange::{
    Ast, Atom, BearingDecl, Decl, Definition, Derivation, ForceDecl, GyroscopicDecl, Loc,
    ModelSpec, NewtonDecl,
};

use super::derived::{DerivedModel, ParamMeta, StationPlace, UnbalanceKind, UnbalanceLoad};
use super::error::{FileError, FileErrorKind, FileErrors, closest};
use super::walk::{Source, Table, Value};

/// The top-level keys of a model file.
pub const MODEL_KEYS: [&str; 21] = [
    "name",
    "description",
    "speed_range_rpm",
    "operating_range_rpm",
    "coordinates",
    "angles",
    "spin",
    "time",
    "variables",
    "parameters",
    "definitions",
    "kinetic",
    "potential",
    "forces",
    "bearings",
    "gyroscopic",
    "equations",
    "unbalance",
    "stations",
    "cross_coupling",
    "level1",
];

/// Units of the bearing coefficients, in the order of [`BearingDecl::FIELDS`].
const BEARING_UNITS: [&str; 8] = [
    "N/m", "N/m", "N/m", "N/m", "N s/m", "N s/m", "N s/m", "N s/m",
];

/// A station as declared, before lowering.
#[derive(Debug, Clone, PartialEq)]
pub struct StationDecl {
    /// The station's name.
    pub name: String,
    /// The x coordinate.
    pub x: Decl,
    /// The y coordinate.
    pub y: Decl,
    /// The axial position, if given.
    pub z: Option<Ast>,
}

/// An unbalance load as declared, before lowering.
#[derive(Debug, Clone, PartialEq)]
pub struct UnbalanceDecl {
    /// Force (on x, y) or moment (on θx, θy).
    pub kind: UnbalanceKind,
    /// x or θx.
    pub first: Decl,
    /// y or θy.
    pub second: Decl,
    /// The amount.
    pub amount: Ast,
    /// The phase in degrees.
    pub phase_deg: Option<Ast>,
}

/// A parsed model file: the engine declaration and everything the engine does not need.
#[derive(Debug, Clone)]
pub struct ModelFile {
    /// The engine declaration.
    pub spec: ModelSpec,
    /// The one-line description.
    pub description: String,
    /// `speed_range_rpm = [lo, hi]`: the default speed range of sweeps.
    pub speed_range_rpm: Option<(f64, f64)>,
    /// `operating_range_rpm = [lo, hi]`: the operating speed range.
    pub operating_range_rpm: Option<(f64, f64)>,
    /// Every parameter with its default, unit and description (bearing coefficients
    /// included), in file order.
    pub params: Vec<ParamMeta>,
    /// Where each parameter's default is written (byte offset), parallel to `params`.
    pub param_offsets: Vec<usize>,
    /// Stations.
    pub stations: Vec<StationDecl>,
    /// Unbalance loads.
    pub unbalance: Vec<UnbalanceDecl>,
    /// The names of the `[[bearings]]` declared `kind = "seal"`.
    pub seals: Vec<String>,
    /// The `[[cross_coupling]]` entries: each one's `station` (a station's name or its x
    /// coordinate, as `--at` takes them) and `weight`, checked when the model is derived.
    pub cross_coupling: Vec<(String, Option<f64>)>,
    /// The `[level1]` table (q_A and the speed of the Level I analysis).
    pub level1: Option<crate::rotor::Level1Spec>,
    /// Where each `[[cross_coupling]]` entry's `station` is written (byte offset).
    cross_coupling_offsets: Vec<usize>,
    file: String,
    text: String,
    regions: Vec<(usize, usize, String)>,
}

/// Reads and derives a model file. `file` names it in errors; `text` is its content.
///
/// ```
/// let text = r#"
/// coordinates = ["x"]
/// kinetic = "0.5 * m * dot(x).powi(2)"
/// potential = "0.5 * k * x.powi(2)"
/// [parameters]
/// m = { value = 2.0, unit = "kg" }
/// k = { value = 800.0, unit = "N/m" }
/// "#;
/// let model = rotorgen::file_model::load_model("osc.toml", text).unwrap();
/// assert_eq!(model.system_matrices().stiffness[(0, 0)], 800.0);
/// let bad = text.replace("0.5 * k", "0.5 * kk");
/// let err = rotorgen::file_model::load_model("osc.toml", &bad).unwrap_err();
/// assert!(err.to_string().starts_with("osc.toml:4:20: potential: unknown symbol `kk`"), "{err}");
/// ```
pub fn load_model(file: &str, text: &str) -> Result<DerivedModel, FileErrors> {
    ModelFile::parse(file, text)?.derive()
}

/// `eight_dof` → `EightDof` (a type name from a file stem).
pub fn type_name_from_stem(stem: &str) -> String {
    let mut out = String::new();
    for part in stem.split(|c: char| !c.is_ascii_alphanumeric()) {
        let mut chars = part.chars();
        if let Some(c) = chars.next() {
            out.push(c.to_ascii_uppercase());
            out.extend(chars);
        }
    }
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert_str(0, "Model");
    }
    out
}

fn is_ident(s: &str) -> bool {
    let mut chars = s.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Whether a parameter's table is one parameter `{ value, unit, description }` (a key of
/// those, or a typo of `value` such as `valu`) rather than a group of nested parameters.
fn is_leaf_param(t: &Table<'_, '_>) -> bool {
    const LEAF: [&str; 3] = ["value", "unit", "description"];
    t.keys()
        .any(|k| LEAF.contains(&k) || closest(k, ["value"]).is_some())
}

/// A bearing's `kind`: `"bearing"` or `"seal"`, with a suggestion otherwise.
fn bearing_kind(v: Value<'_, '_>) -> Result<crate::BearingKind, FileError> {
    let (s, _) = v.as_str()?;
    crate::BearingKind::from_name(s).ok_or_else(|| {
        let names = crate::BearingKind::NAMES;
        let hint = match closest(s, names) {
            Some(c) => format!("; did you mean `{c}`?"),
            None => format!("; expected one of: {}", names.join(", ")),
        };
        v.error(FileErrorKind::Invalid(format!("unknown value `{s}`{hint}")))
    })
}

fn loc(offset: usize) -> Loc {
    Loc(u32::try_from(offset).unwrap_or(u32::MAX))
}

struct Reader<'s> {
    src: Source<'s>,
    file: ModelFile,
}

impl ModelFile {
    /// Parses a model file (no derivation yet). The model's name defaults to the file stem
    /// in CamelCase.
    pub fn parse(file: &str, text: &str) -> Result<ModelFile, FileErrors> {
        let src = Source { file, text };
        let doc = src.parse()?;
        let stem = std::path::Path::new(file)
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("model");
        let mut r = Reader {
            src,
            file: ModelFile {
                spec: ModelSpec {
                    name: type_name_from_stem(stem),
                    ..ModelSpec::default()
                },
                description: String::new(),
                speed_range_rpm: None,
                operating_range_rpm: None,
                params: Vec::new(),
                param_offsets: Vec::new(),
                stations: Vec::new(),
                unbalance: Vec::new(),
                seals: Vec::new(),
                cross_coupling: Vec::new(),
                level1: None,
                cross_coupling_offsets: Vec::new(),
                file: file.to_string(),
                text: text.to_string(),
                regions: Vec::new(),
            },
        };
        let root = Table::new(src, doc.get_ref(), String::new(), doc.span());
        if let Some(v) = doc.get_ref().get("shaft") {
            // `[[shaft]]` makes a station file (crate::rotor), whose tables differ.
            let _ = root.with("shaft", |_| Ok(()));
            return Err(src
                .error(
                    v.span().start,
                    Some("shaft"),
                    FileErrorKind::Invalid(
                        "`[[shaft]]` entries make a station file, `coordinates` a model file: \
                         load this file as a station rotor (rotorgen::rotor), or remove `[[shaft]]`"
                            .into(),
                    ),
                )
                .into());
        }
        let mut errors = Vec::new();
        let mut step = |res: Result<(), FileError>| {
            if let Err(e) = res {
                errors.push(e);
            }
        };
        step(r.header(&root));
        step(r.parameters(&root));
        step(r.bearings(&root));
        step(r.expressions(&root));
        step(r.forces(&root));
        step(r.gyroscopic(&root));
        step(r.equations(&root));
        step(r.unbalance(&root));
        step(r.stations(&root));
        let station = |v: Value<'_, '_>| v.as_str().map(|(s, _)| s.to_string());
        let coupling = crate::rotor::file::read_cross_coupling(src, &root, "station", station);
        step(root.finish(&MODEL_KEYS));
        match coupling {
            Ok(c) => {
                r.file.cross_coupling = c.sites;
                r.file.level1 = c.level1;
                r.file.cross_coupling_offsets = c.offsets;
            }
            Err(es) => errors.extend(es),
        }
        if errors.is_empty() {
            Ok(r.file)
        } else {
            Err(FileErrors(errors))
        }
    }

    /// The file's name.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// An error at byte `offset`, keyed by the innermost declared region around it.
    fn located(&self, offset: usize, kind: FileErrorKind) -> FileError {
        let key = self
            .regions
            .iter()
            .filter(|(s, end, _)| *s <= offset && offset <= *end)
            .min_by_key(|(s, end, _)| end - s)
            .map(|(_, _, k)| k.as_str());
        self.source().error(offset, key, kind)
    }

    fn engine_error(&self, e: &rotorgen_lagrange::Error) -> FileError {
        let kind = FileErrorKind::Engine(Box::new(e.kind.clone()));
        match e.loc {
            Some(Loc(offset)) => self.located(offset as usize, kind),
            // An error of the model as a whole (no kinetic energy, no coordinates) points at
            // the top of the file, where its top-level keys go.
            None => self.source().error(0, None, kind),
        }
    }

    /// Derives the model and lowers stations and unbalance.
    pub fn derive(&self) -> Result<DerivedModel, FileErrors> {
        let derivation = rotorgen_lagrange::derive_model(&self.spec)
            .map_err(|es| FileErrors(es.iter().map(|e| self.engine_error(e)).collect()))?;
        let mut errors = Vec::new();
        let (stations, unbalance) = self.places(&derivation, &mut errors);
        let model = match DerivedModel::new(derivation, self.params.clone()) {
            Ok(m) => m,
            Err(e) => {
                errors.push(
                    self.source()
                        .error_nowhere(None, FileErrorKind::Param(Box::new(e))),
                );
                return Err(FileErrors(errors));
            }
        };
        self.check_defaults(&model, &mut errors);
        if !errors.is_empty() {
            return Err(FileErrors(errors));
        }
        let model = model
            .with_description(self.description.clone())
            .with_speed_ranges(self.speed_range_rpm, self.operating_range_rpm)
            .with_stations(stations)
            .with_unbalance(unbalance)
            .with_seals(self.seals.clone());
        let sites = self.coupling_sites(&model)?;
        Ok(model.with_cross_coupling(sites, self.level1.clone()))
    }

    /// The `[[cross_coupling]]` entries on the model's stations (each named once), weighted
    /// by their `weight`s, else equally.
    fn coupling_sites(
        &self,
        model: &DerivedModel,
    ) -> Result<Vec<crate::analysis::level1::CouplingSite>, FileErrors> {
        let mut sites: Vec<crate::analysis::level1::CouplingSite> = Vec::new();
        let mut errors = Vec::new();
        for (i, ((name, weight), offset)) in self
            .cross_coupling
            .iter()
            .zip(&self.cross_coupling_offsets)
            .enumerate()
        {
            let key = format!("cross_coupling[{i}].station");
            let invalid = |msg: String| {
                self.source()
                    .error(*offset, Some(&key), FileErrorKind::Invalid(msg))
            };
            let weight = weight.unwrap_or(1.0);
            match crate::analysis::level1::sites_at(model, &[name.as_str()], |_| weight) {
                Ok(found) => {
                    for s in found {
                        if let Some(first) = sites.iter().position(|o| o.x == s.x) {
                            errors.push(invalid(format!(
                                "station `{name}` already carries cross-coupling (cross_coupling[{first}])"
                            )));
                        } else {
                            sites.push(s);
                        }
                    }
                }
                Err(crate::analysis::AnalysisError::InvalidInput(msg)) => errors.push(invalid(msg)),
                Err(e) => errors.push(invalid(e.to_string())),
            }
        }
        if errors.is_empty() {
            Ok(sites)
        } else {
            Err(FileErrors(errors))
        }
    }

    /// The file's name and text, to locate errors.
    fn source(&self) -> Source<'_> {
        Source {
            file: &self.file,
            text: &self.text,
        }
    }

    /// The stations and unbalance loads on the derived coordinates, their expressions
    /// lowered (parameters only); every coordinate they name must be declared.
    fn places(
        &self,
        derivation: &Derivation,
        errors: &mut Vec<FileError>,
    ) -> (Vec<StationPlace>, Vec<UnbalanceLoad>) {
        let symbols = self.param_symbols();
        let mut lower = |ast: &Ast| self.lower_param_value(&symbols, ast, errors);
        let coord = |d: &Decl| {
            derivation
                .names
                .coordinates
                .iter()
                .position(|c| *c == d.name)
        };
        let mut stations = Vec::new();
        for s in &self.stations {
            let z = s.z.as_ref().map(&mut lower);
            if let (Some(x), Some(y)) = (coord(&s.x), coord(&s.y)) {
                stations.push(StationPlace {
                    name: s.name.clone(),
                    x,
                    y,
                    z: z.flatten(),
                });
            }
        }
        let mut unbalance = Vec::new();
        for u in &self.unbalance {
            let amount = lower(&u.amount);
            let phase = match &u.phase_deg {
                Some(p) => lower(p),
                None => Some(rotorgen_lagrange::Expr::zero()),
            };
            if let (Some(first), Some(second), Some(amount), Some(phase_deg)) =
                (coord(&u.first), coord(&u.second), amount, phase)
            {
                unbalance.push(UnbalanceLoad {
                    kind: u.kind,
                    first,
                    second,
                    amount,
                    phase_deg,
                });
            }
        }
        let named = self.stations.iter().flat_map(|s| [&s.x, &s.y]);
        let loaded = self.unbalance.iter().flat_map(|u| [&u.first, &u.second]);
        for d in named.chain(loaded) {
            if coord(d).is_none() {
                errors.push(self.located(
                    d.loc.0 as usize,
                    FileErrorKind::Engine(Box::new(
                        rotorgen_lagrange::ErrorKind::NotDeclaredCoordinate {
                            name: d.name.clone(),
                        },
                    )),
                ));
            }
        }
        (stations, unbalance)
    }

    /// A station's or unbalance load's value, which may depend on the parameters only.
    fn lower_param_value(
        &self,
        symbols: &Symbols,
        ast: &Ast,
        errors: &mut Vec<FileError>,
    ) -> Option<rotorgen_lagrange::Expr> {
        match symbols.lower(ast) {
            Ok(e) if e.contains_any(&|a: &Atom| !matches!(a, Atom::Param(_))) => {
                errors.push(self.located(
                    ast.loc.0 as usize,
                    FileErrorKind::Invalid(
                        "this value may depend on the parameters only (not on coordinates, the spin or time)"
                            .into(),
                    ),
                ));
                None
            }
            Ok(e) => Some(e),
            Err(e) => {
                errors.push(self.engine_error(&e));
                None
            }
        }
    }

    /// The defaults must satisfy the constraints the derivation found.
    fn check_defaults(&self, model: &DerivedModel, errors: &mut Vec<FileError>) {
        for (meta, offset) in self.params.iter().zip(&self.param_offsets) {
            if let Err(e) = model.check_param(&meta.key, meta.default) {
                errors.push(self.source().error(
                    *offset,
                    Some(&format!("parameters.{}", meta.key)),
                    FileErrorKind::Param(Box::new(e)),
                ));
            }
        }
    }

    /// A symbol table with the coordinates, parameters, spin and time (to lower station and
    /// unbalance expressions; only parameters are accepted in them).
    fn param_symbols(&self) -> Symbols {
        let spec = &self.spec;
        let mut s = Symbols::new(spec.time.as_ref().map_or("t", |d| d.name.as_str()));
        for d in &spec.coordinates {
            let _ = s.add_coordinate(&d.name, d.loc);
        }
        for d in &spec.params {
            let _ = s.add_param(&d.name, d.loc);
        }
        if let Some(d) = &spec.spin {
            let _ = s.set_spin(&d.name, d.loc);
        }
        s
    }
}

impl<'s> Reader<'s> {
    fn region(&mut self, start: usize, len: usize, key: &str) {
        self.file
            .regions
            .push((start, start + len, key.to_string()));
    }

    /// An expression at `v` (a string), parsed with file offsets.
    fn expr_str(&mut self, text: &str, offset: usize, key: &str) -> Result<Ast, FileError> {
        self.region(offset, text.len(), key);
        parse_expr_at(text, offset).map_err(|e| {
            self.src
                .error(e.offset, Some(key), FileErrorKind::Expression(e.message))
        })
    }

    fn expr(&mut self, v: Value<'_, 's>) -> Result<Ast, FileError> {
        let (text, offset) = v.as_str()?;
        self.expr_str(text, offset, v.path)
    }

    /// A name (a string that is an identifier) as a declaration.
    fn name(&mut self, v: Value<'_, 's>) -> Result<Decl, FileError> {
        let (text, offset) = v.as_str()?;
        if !is_ident(text) {
            return Err(v.error(FileErrorKind::Invalid(format!(
                "`{text}` is not a valid name (letters, digits and `_`, not starting with a digit)"
            ))));
        }
        self.region(offset, text.len(), v.path);
        Ok(Decl::new(text, loc(offset)))
    }

    /// The `x` or `y` of a bearing: one coordinate. A combination (`x1 - xp`, a bearing
    /// between a shaft station and a pedestal) is an error that shows how to write it.
    fn bearing_coordinate(&mut self, v: Value<'_, 's>) -> Result<Decl, FileError> {
        let (text, _) = v.as_str()?;
        if is_ident(text) {
            return self.name(v);
        }
        let d = text.split('-').map(str::trim).collect::<Vec<_>>();
        let (a, b) = match d.as_slice() {
            [a, b] if is_ident(a) && is_ident(b) => (*a, *b),
            _ => ("x1", "xp"),
        };
        Err(v.error(FileErrorKind::Invalid(format!(
            "`{text}`: a bearing acts on one coordinate; for a bearing between two coordinates \
             (the relative displacement {a} − {b}) write its stiffness in `potential` \
             (\"0.5 * kb * ({a} - {b}).powi(2)\") and its damping in `[forces]` \
             ({a} = \"-cb * (dot({a}) - dot({b}))\", {b} = \"cb * (dot({a}) - dot({b}))\"), \
             with kb, cb in `[parameters]`"
        ))))
    }

    fn names(&mut self, v: Value<'_, 's>) -> Result<Vec<Decl>, FileError> {
        let items = v.as_array()?;
        let mut out = Vec::with_capacity(items.len());
        for (i, item) in items.iter().enumerate() {
            let path = format!("{}[{i}]", v.path);
            out.push(self.name(Value {
                src: self.src,
                path: &path,
                v: item,
            })?);
        }
        Ok(out)
    }

    fn header(&mut self, root: &Table<'_, 's>) -> Result<(), FileError> {
        if let Some((name, _)) = root.string("name")? {
            if !is_ident(&name) {
                return root
                    .with("name", |v| {
                        Err::<(), _>(v.error(FileErrorKind::Invalid(format!(
                            "`{name}` is not a valid type name"
                        ))))
                    })
                    .map(|_| ());
            }
            self.file.spec.name = name;
        }
        if let Some((d, _)) = root.string("description")? {
            self.file.description = d;
        }
        self.file.speed_range_rpm = root.with("speed_range_rpm", |v| v.as_range_rpm())?;
        self.file.operating_range_rpm = root.with("operating_range_rpm", |v| v.as_range_rpm())?;
        self.file.spec.coordinates = root.required("coordinates", |v| self.names(v))?;
        self.file.spec.spin = root.with("spin", |v| self.name(v))?;
        self.file.spec.time = root.with("time", |v| self.name(v))?;
        self.file.spec.variables = root
            .with("variables", |v| self.names(v))?
            .unwrap_or_default();
        self.file.spec.angles = root.with("angles", |v| self.names(v))?.unwrap_or_default();
        Ok(())
    }

    fn add_param(&mut self, meta: ParamMeta, offset: usize) {
        self.file
            .spec
            .params
            .push(Decl::new(&meta.key, loc(offset)));
        self.region(offset, 0, &format!("parameters.{}", meta.key));
        self.file.params.push(meta);
        self.file.param_offsets.push(offset);
    }

    fn parameters(&mut self, root: &Table<'_, 's>) -> Result<(), FileError> {
        root.with("parameters", |v| {
            let t = v.as_table()?;
            self.param_group(&t, "")
        })
        .map(|_| ())
    }

    fn param_group(&mut self, t: &Table<'_, 's>, prefix: &str) -> Result<(), FileError> {
        for (key, key_offset, value) in t.entries() {
            let path = t.key_path(key);
            let v = Value {
                src: self.src,
                path: &path,
                v: value,
            };
            let full = format!("{prefix}{key}");
            if !is_ident(key) {
                return Err(self.src.error(
                    key_offset,
                    Some(&path),
                    FileErrorKind::Invalid(format!("`{key}` is not a valid parameter name")),
                ));
            }
            if v.is_number() {
                let x = v.as_number()?;
                self.add_param(ParamMeta::new(full, x, ""), v.span().start);
            } else if v.is_table() {
                let sub = v.as_table()?;
                if is_leaf_param(&sub) {
                    let mut offset = 0;
                    // `valu = 5e7` is named as the unknown key, not as a missing `value`.
                    const LEAF: [&str; 3] = ["value", "unit", "description"];
                    for k in LEAF {
                        sub.with(k, |_| Ok(()))?;
                    }
                    sub.finish(&LEAF)?;
                    let x = sub.required("value", |v| {
                        offset = v.span().start;
                        v.as_number()
                    })?;
                    let unit = sub.string("unit")?.map(|s| s.0).unwrap_or_default();
                    let description = sub.string("description")?.map(|s| s.0).unwrap_or_default();
                    sub.finish(&["value", "unit", "description"])?;
                    self.add_param(ParamMeta::new(full, x, unit).describe(description), offset);
                } else {
                    self.param_group(&sub, &format!("{full}."))?;
                }
            } else {
                return Err(v.error(FileErrorKind::Type {
                    expected: "a number, a table { value, unit, description } or a group of parameters",
                    found: super::walk::type_name(value.get_ref()),
                }));
            }
        }
        Ok(())
    }

    /// Calls `f` with each `key = value` of the table `section` of `root` (absent: nothing),
    /// the key's offset and the value with its dotted path.
    fn each_entry(
        &mut self,
        root: &Table<'_, 's>,
        section: &str,
        mut f: impl FnMut(&mut Self, &str, usize, Value<'_, 's>) -> Result<(), FileError>,
    ) -> Result<(), FileError> {
        root.with(section, |v| {
            let t = v.as_table()?;
            for (key, key_offset, value) in t.entries() {
                let path = t.key_path(key);
                let v = Value {
                    src: self.src,
                    path: &path,
                    v: value,
                };
                f(self, key, key_offset, v)?;
            }
            Ok(())
        })
        .map(|_| ())
    }

    fn each_table(
        &mut self,
        root: &Table<'_, 's>,
        key: &str,
        mut f: impl FnMut(&mut Self, &Table<'_, 's>) -> Result<(), FileError>,
    ) -> Result<(), FileError> {
        root.with(key, |v| {
            for (i, item) in v.as_array()?.iter().enumerate() {
                let path = format!("{key}[{i}]");
                let t = Value {
                    src: self.src,
                    path: &path,
                    v: item,
                }
                .as_table()?;
                f(self, &t)?;
            }
            Ok(())
        })
        .map(|_| ())
    }

    fn bearings(&mut self, root: &Table<'_, 's>) -> Result<(), FileError> {
        self.each_table(root, "bearings", |r, t| {
            let mut known = vec!["name", "x", "y", "description", "kind"];
            known.extend(BearingDecl::FIELDS);
            t.expect(&known);
            let name = t.required("name", |v| r.name(v))?;
            let x = t.required("x", |v| r.bearing_coordinate(v))?;
            let y = t.required("y", |v| r.bearing_coordinate(v))?;
            let description = t.string("description")?.map(|s| s.0).unwrap_or_default();
            let seal = t.with("kind", bearing_kind)? == Some(crate::BearingKind::Seal);
            if seal {
                r.file.seals.push(name.name.clone());
            }
            for (field, unit) in BearingDecl::FIELDS.iter().zip(BEARING_UNITS) {
                let mut offset = t.span().start;
                let value = t
                    .with(field, |v| {
                        offset = v.span().start;
                        v.as_number()
                    })?
                    .unwrap_or(0.0);
                let what = if field.starts_with('k') {
                    "stiffness"
                } else {
                    "damping"
                };
                let desc = format!("{} {what} {}", name.name, &field[1..]);
                r.add_param(
                    ParamMeta::new(format!("{}.{field}", name.name), value, unit).describe(desc),
                    offset,
                );
            }
            let span = t.span();
            r.region(span.start, span.len(), t.path());
            t.finish(&known)?;
            let _ = description;
            let decl = BearingDecl::with_prefix(x, y, &name.name, loc(span.start));
            r.file
                .spec
                .bearings
                .push(if seal { decl.as_seal() } else { decl });
            Ok(())
        })
    }

    fn expressions(&mut self, root: &Table<'_, 's>) -> Result<(), FileError> {
        for (key, is_kinetic) in [("kinetic", true), ("potential", false)] {
            let terms = root.with(key, |v| {
                let mut out = Vec::new();
                for (i, (text, offset)) in v.as_strings()?.into_iter().enumerate() {
                    let path = if v.as_array().is_ok() {
                        format!("{key}[{i}]")
                    } else {
                        key.to_string()
                    };
                    out.push(self.expr_str(text, offset, &path)?);
                }
                Ok(out)
            })?;
            let terms = terms.unwrap_or_default();
            if is_kinetic {
                self.file.spec.kinetic = terms;
            } else {
                self.file.spec.potential = terms;
            }
        }
        self.each_entry(root, "definitions", |r, key, key_offset, v| {
            let ast = r.expr(v)?;
            r.region(key_offset, key.len(), v.path);
            r.file.spec.definitions.push(Definition {
                name: Decl::new(key, loc(key_offset)),
                value: ast,
            });
            Ok(())
        })
    }

    fn forces(&mut self, root: &Table<'_, 's>) -> Result<(), FileError> {
        self.each_entry(root, "forces", |r, key, key_offset, v| {
            r.region(key_offset, key.len(), v.path);
            for (text, offset) in v.as_strings()? {
                let ast = r.expr_str(text, offset, v.path)?;
                r.file.spec.forces.push(ForceDecl {
                    coordinate: Decl::new(key, loc(key_offset)),
                    value: ast,
                });
            }
            Ok(())
        })
    }

    fn gyroscopic(&mut self, root: &Table<'_, 's>) -> Result<(), FileError> {
        self.each_table(root, "gyroscopic", |r, t| {
            t.expect(&["theta_x", "theta_y", "polar_inertia"]);
            let theta_x = t.required("theta_x", |v| r.name(v))?;
            let theta_y = t.required("theta_y", |v| r.name(v))?;
            let polar_inertia = t.required("polar_inertia", |v| r.expr(v))?;
            let span = t.span();
            r.region(span.start, span.len(), t.path());
            t.finish(&["theta_x", "theta_y", "polar_inertia"])?;
            r.file.spec.gyroscopic.push(GyroscopicDecl {
                theta_x,
                theta_y,
                polar_inertia,
                loc: loc(span.start),
            });
            Ok(())
        })
    }

    fn equations(&mut self, root: &Table<'_, 's>) -> Result<(), FileError> {
        self.each_entry(root, "equations", |r, key, key_offset, v| {
            let (text, offset) = v.as_str()?;
            let Some(eq) = text.find('=') else {
                return Err(v.error(FileErrorKind::Expression(
                    "a direct equation is written `inertia = forces`, e.g. `m * ddot(x) = -k * x`"
                        .into(),
                )));
            };
            let lhs = r.expr_str(&text[..eq], offset, v.path)?;
            let rhs = r.expr_str(&text[eq + 1..], offset + eq + 1, v.path)?;
            r.region(key_offset, key.len(), v.path);
            r.file.spec.newton.push(NewtonDecl {
                coordinate: Decl::new(key, loc(key_offset)),
                lhs,
                rhs,
            });
            Ok(())
        })
    }

    fn unbalance(&mut self, root: &Table<'_, 's>) -> Result<(), FileError> {
        self.each_table(root, "unbalance", |r, t| {
            let has = |k: &str| t.with(k, |_| Ok(())).map(|o| o.is_some());
            let (kind, a, b) = if has("theta_x")? || has("theta_y")? {
                (UnbalanceKind::Moment, "theta_x", "theta_y")
            } else {
                (UnbalanceKind::Force, "x", "y")
            };
            t.expect(&[a, b, "amount", "phase_deg"]);
            let first = t.required(a, |v| r.name(v))?;
            let second = t.required(b, |v| r.name(v))?;
            let amount = t.required("amount", |v| r.number_or_expr(v))?;
            let phase_deg = t.with("phase_deg", |v| r.number_or_expr(v))?;
            t.finish(&[a, b, "amount", "phase_deg"])?;
            r.file.unbalance.push(UnbalanceDecl {
                kind,
                first,
                second,
                amount,
                phase_deg,
            });
            Ok(())
        })
    }

    /// A number, or an expression string in the parameters.
    fn number_or_expr(&mut self, v: Value<'_, 's>) -> Result<Ast, FileError> {
        if v.is_number() {
            let x = v.as_number()?;
            // `{:e}` prints the shortest decimal that round-trips, which the engine reads exactly.
            return Ok(Ast::number(format!("{x:e}"), loc(v.span().start)));
        }
        self.expr(v)
    }

    fn stations(&mut self, root: &Table<'_, 's>) -> Result<(), FileError> {
        self.each_table(root, "stations", |r, t| {
            t.expect(&["x", "y", "z", "name"]);
            let x = t.required("x", |v| r.name(v))?;
            let y = t.required("y", |v| r.name(v))?;
            let z = t.with("z", |v| r.number_or_expr(v))?;
            let name = match t.string("name")? {
                Some((n, _)) => n,
                None => x.name.strip_prefix('x').unwrap_or(&x.name).to_string(),
            };
            t.finish(&["x", "y", "z", "name"])?;
            r.file.stations.push(StationDecl { name, x, y, z });
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stem_to_type_name() {
        assert_eq!(type_name_from_stem("eight_dof"), "EightDof");
        assert_eq!(type_name_from_stem("double-pendulum"), "DoublePendulum");
        assert_eq!(type_name_from_stem("3x"), "Model3x");
    }
}
