//! The station file: a [`RotorSpec`] as TOML, read with spans so every error names the file,
//! line, column and key (the model files' [`FileError`] machinery).
//!
//! # The station-file schema
//!
//! | key | type | meaning |
//! | --- | --- | --- |
//! | `name`, `description` | string | the rotor's name and one line about it |
//! | `speed_range_rpm`, `operating_range_rpm` | array of two numbers | `[lo, hi]` in rpm, `0 ≤ lo < hi`: the default speed range of sweeps (`--speeds`), and the operating range; the same keys as the macro's `#[rotorgen(speed_range_rpm = (lo, hi))]` |
//! | `z0` | number | axial position of node 0 (m, default 0) |
//! | `[[materials]]` | array of tables | `name`, `rho` (kg/m³), `e` (Pa), and `g` (Pa) or `poisson` |
//! | `[[shaft]]` | array of tables | one element from node `n` to `n + 1`: `length`, `od`, `id` (default 0) in m, `material`; `shear`, `rotary_inertia`, `gyroscopic` (default true); `shear_coefficient` (`"cowper"`, `"hutchinson"` or a number). Several with the same `n` are layers |
//! | `[[disks]]` | array of tables | `n`, `m` (kg), `it`, `ip` (kg m²), optional `name` |
//! | `[[bearings]]` | array of tables | `n`, optional `name`, `kind` (`"bearing"` default, or `"seal"`), `kxx kxy kyx kyy` (N/m), `cxx cxy cyx cyy` (N s/m) each a number or a list over `speeds_rpm` / `speeds_rad_s`; `interpolation` (`"pchip"` default, or `"linear"`), `extrapolate` (default false) |
//! | `[[unbalance]]` | array of tables | `n`, `magnitude` (kg m), `phase_deg` (default 0) |
//! | `[[cross_coupling]]` | array of tables | the nodes of the Level I cross-coupling: `n`, optional `weight` (> 0, on every entry or none; default: shared by disk mass) |
//! | `[level1]` | table | the Level I analysis: `qa` (N/m, the anticipated cross-coupling q_A), `speed_rpm` (default: the top of `operating_range_rpm`) |
//!
//! A file with `[[shaft]]` is a station file, one with `coordinates` a model file
//! ([`file_kind`]).
//!
//! ```
//! let text = r#"
//! name = "Jeffcott"
//! [[materials]]
//! name = "steel"
//! rho = 7810.0
//! e = 2.11e11
//! poisson = 0.3
//! [[shaft]]
//! n = 0
//! length = 0.5
//! od = 0.02
//! material = "steel"
//! [[disks]]
//! n = 1
//! m = 10.0
//! [[bearings]]
//! n = 0
//! kxx = 1e7
//! kyy = 1e7
//! "#;
//! use rotorgen::DynMatrices;
//! let rotor = rotorgen::rotor::load_station_file("jeffcott.toml", text)?;
//! assert_eq!(rotor.dof_names().len(), 8);
//! let bad = text.replace("\"steel\"\n[[disks]]", "\"steal\"\n[[disks]]");
//! let err = rotorgen::rotor::load_station_file("jeffcott.toml", &bad).unwrap_err();
//! assert_eq!(
//!     err.to_string(),
//!     "jeffcott.toml:12:12: shaft[0].material: unknown material `steal`; did you mean `steel`?"
//! );
//! # Ok::<(), rotorgen::FileErrors>(())
//! ```

use std::collections::HashMap;
use std::path::Path;

use toml::de::{DeTable, DeValue};

use super::Rotor;
use super::error::{Place, RotorError, Section};
use super::spec::{
    BearingSpec, Coefficient, CrossCouplingSpec, DiskSpec, Level1Spec, MaterialSpec, RotorSpec,
    ShaftSpec, ShearCoefficientSpec, ShearFormula, UnbalanceSpec,
};
use super::table::Interpolation;
use crate::BearingKind;
use crate::file_model::walk::{Source, Table, Value, type_name};
use crate::file_model::{FileError, FileErrorKind, FileErrors, closest, read_text};

/// The top-level keys of a station file.
pub const STATION_KEYS: [&str; 12] = [
    "name",
    "description",
    "speed_range_rpm",
    "operating_range_rpm",
    "z0",
    "materials",
    "shaft",
    "disks",
    "bearings",
    "unbalance",
    "cross_coupling",
    "level1",
];
const MATERIAL_KEYS: [&str; 5] = ["name", "rho", "e", "g", "poisson"];
const SHAFT_KEYS: [&str; 9] = [
    "n",
    "length",
    "od",
    "id",
    "material",
    "shear",
    "rotary_inertia",
    "gyroscopic",
    "shear_coefficient",
];
const DISK_KEYS: [&str; 5] = ["n", "name", "m", "it", "ip"];
const BEARING_KEYS: [&str; 15] = [
    "n",
    "name",
    "kind",
    "kxx",
    "kxy",
    "kyx",
    "kyy",
    "cxx",
    "cxy",
    "cyx",
    "cyy",
    "speeds_rpm",
    "speeds_rad_s",
    "interpolation",
    "extrapolate",
];
const UNBALANCE_KEYS: [&str; 3] = ["n", "magnitude", "phase_deg"];
const LEVEL1_KEYS: [&str; 2] = ["qa", "speed_rpm"];

/// The largest node index a file may name (keeps a typo from allocating a huge rotor).
pub const MAX_NODE: usize = 100_000;

/// What a `.toml` file declares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// A station rotor (`[[shaft]]` entries).
    Station,
    /// A model of coordinates and energies (`coordinates`), see [`crate::file_model`].
    Model,
    /// A rotor saved by ROSS (a top-level `ross_version`), see [`super::ross`].
    Ross,
}

/// Whether `text` is a ROSS rotor file (it has `ross_version`), a station file (it has
/// `[[shaft]]`) or a model file (anything else: `coordinates`, or text that does not parse,
/// which the model loader then reports).
///
/// ```
/// use rotorgen::rotor::{FileKind, file_kind};
/// assert_eq!(file_kind("[[shaft]]\nn = 0"), FileKind::Station);
/// assert_eq!(file_kind("coordinates = [\"x\"]"), FileKind::Model);
/// assert_eq!(file_kind("ross_version = \"3.1.0\""), FileKind::Ross);
/// ```
pub fn file_kind(text: &str) -> FileKind {
    match DeTable::parse(text) {
        Ok(doc) if super::ross::is_ross_document(doc.get_ref()) => FileKind::Ross,
        Ok(doc) if doc.get_ref().contains_key("shaft") => FileKind::Station,
        _ => FileKind::Model,
    }
}

/// Reads a station file from disk and builds its rotor.
pub fn load_station_path(path: &Path) -> Result<Rotor, FileErrors> {
    let (file, text) = read_text(path)?;
    load_station_file(&file, &text)
}

/// Reads a station file (`file` names it in errors; `text` is its content) and builds its
/// rotor. Every error is one line, `file:line:col: key: message`.
pub fn load_station_file(file: &str, text: &str) -> Result<Rotor, FileErrors> {
    let src = Source { file, text };
    let (spec, spans) = read_spec(src)?;
    spec.build()
        .map_err(|e| FileErrors(vec![locate(src, &spans, &e)]))
}

/// Reads a station file into its [`RotorSpec`] without validating or assembling it (errors of
/// syntax, keys and types only).
pub fn read_station_spec(file: &str, text: &str) -> Result<RotorSpec, FileErrors> {
    read_spec(Source { file, text }).map(|(spec, _)| spec)
}

/// Byte offsets of entries (`field: None`) and of their values.
type Spans = HashMap<Place, usize>;

/// A rotor error placed at the value (or entry) it names.
fn locate(src: Source<'_>, spans: &Spans, e: &RotorError) -> FileError {
    let kind = FileErrorKind::Invalid(e.kind.to_string());
    let Some(place) = e.place else {
        return src.error_nowhere(None, kind);
    };
    let key = place.to_string();
    let offset = spans
        .get(&place)
        .or_else(|| spans.get(&Place::entry(place.section, place.index)));
    match offset {
        Some(&at) => src.error(at, Some(&key), kind),
        None => src.error_nowhere(Some(&key), kind),
    }
}

fn read_spec(src: Source<'_>) -> Result<(RotorSpec, Spans), FileErrors> {
    let doc = src.parse()?;
    let root = Table::new(src, doc.get_ref(), String::new(), doc.span());
    let mut r = Reader {
        spans: Spans::new(),
        errors: Vec::new(),
    };
    let mut spec = RotorSpec::default();
    let has_shaft = doc.get_ref().contains_key("shaft");
    if let Some(e) = model_file_keys(src, doc.get_ref(), has_shaft) {
        r.errors.push(e);
        if !has_shaft {
            return Err(FileErrors(r.errors));
        }
    }
    let header = (|| {
        spec.name = root.string("name")?.map(|s| s.0).unwrap_or_default();
        spec.description = root.string("description")?.map(|s| s.0).unwrap_or_default();
        spec.speed_range_rpm = root.with("speed_range_rpm", |v| v.as_range_rpm())?;
        spec.operating_range_rpm = root.with("operating_range_rpm", |v| v.as_range_rpm())?;
        spec.z0 = root.with("z0", |v| v.as_number())?.unwrap_or(0.0);
        Ok(())
    })();
    r.push(header);
    spec.materials = r.section(&root, Section::Materials, &MATERIAL_KEYS, material);
    spec.shaft = r.section(&root, Section::Shaft, &SHAFT_KEYS, shaft);
    if !has_shaft {
        r.push(root.required("shaft", |_| Ok(())));
    }
    spec.disks = r.section(&root, Section::Disks, &DISK_KEYS, disk);
    spec.bearings = r.section(&root, Section::Bearings, &BEARING_KEYS, bearing);
    spec.unbalance = r.section(&root, Section::Unbalance, &UNBALANCE_KEYS, unbalance);
    let (sites, level1) = r.coupling(&root, "n", node);
    spec.cross_coupling = sites
        .into_iter()
        .map(|(n, weight)| CrossCouplingSpec { n, weight })
        .collect();
    spec.level1 = level1;
    let _ = root.with("coordinates", |_| Ok(()));
    r.push(root.finish(&STATION_KEYS));
    if r.errors.is_empty() {
        Ok((spec, r.spans))
    } else {
        Err(FileErrors(r.errors))
    }
}

/// The error of a file with `coordinates` (a model file's key), if it has them.
fn model_file_keys(src: Source<'_>, doc: &DeTable<'_>, has_shaft: bool) -> Option<FileError> {
    let v = doc.get("coordinates")?;
    let msg = if has_shaft {
        "`coordinates` belongs to a model file, `[[shaft]]` to a station file: a file is one or the other"
    } else {
        "this is a model file (it has `coordinates`), not a station file (`[[shaft]]` entries); load it as a model"
    };
    Some(src.error(
        v.span().start,
        Some("coordinates"),
        FileErrorKind::Invalid(msg.into()),
    ))
}

struct Reader {
    spans: Spans,
    errors: Vec<FileError>,
}

/// One entry being read: its table and its place in the rotor.
struct Entry<'t, 'a, 's> {
    table: &'t Table<'a, 's>,
    section: Section,
    index: usize,
    spans: &'t mut Spans,
}

impl Reader {
    fn push(&mut self, res: Result<(), FileError>) {
        if let Err(e) = res {
            self.errors.push(e);
        }
    }

    /// Reads the array of tables `section` with `read`, collecting every entry's errors.
    fn section<T>(
        &mut self,
        root: &Table<'_, '_>,
        section: Section,
        known: &[&str],
        read: impl Fn(&mut Entry<'_, '_, '_>) -> Result<T, FileError>,
    ) -> Vec<T> {
        let mut out = Vec::new();
        let res = root.with(section.key(), |v| {
            for (index, item) in v.as_array()?.iter().enumerate() {
                let path = format!("{}[{index}]", section.key());
                let item = Value {
                    src: v.src,
                    path: &path,
                    v: item,
                };
                let table = match item.as_table() {
                    Ok(t) => t,
                    Err(e) => {
                        self.errors.push(e);
                        continue;
                    }
                };
                self.spans
                    .insert(Place::entry(section, index), table.span().start);
                let mut entry = Entry {
                    table: &table,
                    section,
                    index,
                    spans: &mut self.spans,
                };
                match read(&mut entry) {
                    Ok(t) => out.push(t),
                    Err(e) => {
                        self.errors.push(e);
                        // Keys after the failed one were not read: only truly unknown keys
                        // are reported.
                        for key in known {
                            let _ = table.with(key, |_| Ok(()));
                        }
                    }
                }
                if let Err(e) = table.finish(known) {
                    self.errors.push(e);
                }
            }
            Ok(())
        });
        self.push(res.map(|_| ()));
        out
    }
}

/// The `[[cross_coupling]]` and `[level1]` of a station or model file, read and checked
/// (weights positive, on every entry or none; `[level1]` values in range, with entries to act
/// at), each entry's site read from its key `site_key` by `site` (a station file's node `n`, a
/// model file's `station` name). Every error is located at the value at fault.
pub(crate) fn read_cross_coupling<S>(
    src: Source<'_>,
    root: &Table<'_, '_>,
    site_key: &'static str,
    site: impl Fn(Value<'_, '_>) -> Result<S, FileError>,
) -> Result<Coupling<S>, Vec<FileError>> {
    let mut r = Reader {
        spans: Spans::new(),
        errors: Vec::new(),
    };
    let (sites, level1) = r.coupling(root, site_key, site);
    if r.errors.is_empty() {
        let weights: Vec<Option<f64>> = sites.iter().map(|(_, w)| *w).collect();
        let checked = (0..sites.len())
            .try_for_each(|i| super::builder::check_weight(&weights, i))
            .and_then(|()| match &level1 {
                Some(l) => super::builder::check_level1(l, !sites.is_empty()),
                None => Ok(()),
            });
        if let Err(e) = checked {
            r.errors.push(locate(src, &r.spans, &e));
        }
    }
    if !r.errors.is_empty() {
        return Err(r.errors);
    }
    let offsets = (0..sites.len())
        .map(|i| {
            let entry = Place::entry(Section::CrossCoupling, i);
            let at = r
                .spans
                .get(&Place::field(Section::CrossCoupling, i, site_key));
            at.or_else(|| r.spans.get(&entry)).copied().unwrap_or(0)
        })
        .collect();
    Ok(Coupling {
        sites,
        level1,
        offsets,
    })
}

/// A file's `[[cross_coupling]]` entries and `[level1]` ([`read_cross_coupling`]).
#[derive(Debug, Clone)]
pub(crate) struct Coupling<S> {
    /// Each entry's site and `weight`, in file order.
    pub sites: Vec<(S, Option<f64>)>,
    /// The `[level1]` table.
    pub level1: Option<Level1Spec>,
    /// The byte offset of each entry's site value, parallel to `sites`.
    pub offsets: Vec<usize>,
}

impl Reader {
    /// The `[[cross_coupling]]` entries (site from `site_key`, and `weight`) and `[level1]`.
    fn coupling<S>(
        &mut self,
        root: &Table<'_, '_>,
        site_key: &'static str,
        site: impl Fn(Value<'_, '_>) -> Result<S, FileError>,
    ) -> (Vec<(S, Option<f64>)>, Option<Level1Spec>) {
        let known = [site_key, "weight"];
        let sites = self.section(root, Section::CrossCoupling, &known, |e| {
            Ok((
                e.required(site_key, &site)?,
                e.value("weight", |v| v.as_number())?,
            ))
        });
        let level1 = self.single(root, Section::Level1, &LEVEL1_KEYS, level1);
        (sites, level1)
    }

    /// Reads the single table `section` (`[level1]`) with `read`, if the file has it.
    fn single<T>(
        &mut self,
        root: &Table<'_, '_>,
        section: Section,
        known: &[&str],
        read: impl Fn(&mut Entry<'_, '_, '_>) -> Result<T, FileError>,
    ) -> Option<T> {
        let mut out = None;
        let res = root.with(section.key(), |v| {
            let table = v.as_table()?;
            self.spans
                .insert(Place::entry(section, 0), table.span().start);
            let mut entry = Entry {
                table: &table,
                section,
                index: 0,
                spans: &mut self.spans,
            };
            match read(&mut entry) {
                Ok(t) => out = Some(t),
                Err(e) => {
                    self.errors.push(e);
                    for key in known {
                        let _ = table.with(key, |_| Ok(()));
                    }
                }
            }
            table.finish(known)
        });
        self.push(res.map(|_| ()));
        out
    }
}

impl Entry<'_, '_, '_> {
    /// Reads `key` with `f`, remembering where its value is.
    fn value<T>(
        &mut self,
        key: &'static str,
        f: impl FnOnce(Value<'_, '_>) -> Result<T, FileError>,
    ) -> Result<Option<T>, FileError> {
        let place = Place::field(self.section, self.index, key);
        let spans = &mut *self.spans;
        self.table.with(key, |v| {
            spans.insert(place, v.span().start);
            f(v)
        })
    }

    fn required<T>(
        &mut self,
        key: &'static str,
        f: impl FnOnce(Value<'_, '_>) -> Result<T, FileError>,
    ) -> Result<T, FileError> {
        let place = Place::field(self.section, self.index, key);
        let spans = &mut *self.spans;
        self.table.required(key, |v| {
            spans.insert(place, v.span().start);
            f(v)
        })
    }

    fn number(&mut self, key: &'static str) -> Result<f64, FileError> {
        self.required(key, |v| v.as_number())
    }

    fn number_or(&mut self, key: &'static str, default: f64) -> Result<f64, FileError> {
        Ok(self.value(key, |v| v.as_number())?.unwrap_or(default))
    }

    fn node(&mut self) -> Result<usize, FileError> {
        self.required("n", node)
    }

    fn string(&mut self, key: &'static str) -> Result<Option<String>, FileError> {
        self.value(key, |v| v.as_str().map(|s| s.0.to_string()))
    }

    fn boolean(&mut self, key: &'static str) -> Result<bool, FileError> {
        Ok(self.value(key, boolean)?.unwrap_or(true))
    }
}

fn type_error(v: &Value<'_, '_>, expected: &'static str) -> FileError {
    v.error(FileErrorKind::Type {
        expected,
        found: type_name(v.v.get_ref()),
    })
}

fn boolean(v: Value<'_, '_>) -> Result<bool, FileError> {
    match v.v.get_ref() {
        DeValue::Boolean(b) => Ok(*b),
        _ => Err(type_error(&v, "a boolean")),
    }
}

/// A node index: a non-negative integer up to [`MAX_NODE`].
fn node(v: Value<'_, '_>) -> Result<usize, FileError> {
    let DeValue::Integer(_) = v.v.get_ref() else {
        return Err(type_error(&v, "an integer node index"));
    };
    let x = v.as_number()?;
    if x < 0.0 || x > MAX_NODE as f64 {
        return Err(v.error(FileErrorKind::Invalid(format!(
            "a node index is an integer from 0 to {MAX_NODE}, got {x}"
        ))));
    }
    Ok(x as usize)
}

/// A name among `known`, with a suggestion when it is not.
fn choice<'k>(v: Value<'_, '_>, known: &[&'k str]) -> Result<&'k str, FileError> {
    let (s, _) = v.as_str()?;
    known.iter().find(|k| **k == s).copied().ok_or_else(|| {
        let hint = match closest(s, known.iter().copied()) {
            Some(c) => format!("; did you mean `{c}`?"),
            None => format!("; expected one of: {}", known.join(", ")),
        };
        v.error(FileErrorKind::Invalid(format!("unknown value `{s}`{hint}")))
    })
}

/// An array of finite numbers.
fn numbers(v: Value<'_, '_>) -> Result<Vec<f64>, FileError> {
    let items = v.as_array()?;
    let mut out = Vec::with_capacity(items.len());
    for (i, item) in items.iter().enumerate() {
        let path = format!("{}[{i}]", v.path);
        out.push(
            Value {
                src: v.src,
                path: &path,
                v: item,
            }
            .as_number()?,
        );
    }
    Ok(out)
}

fn material(e: &mut Entry<'_, '_, '_>) -> Result<MaterialSpec, FileError> {
    let name = e.required("name", |v| v.as_str().map(|s| s.0.to_string()))?;
    Ok(MaterialSpec {
        name,
        rho: e.number("rho")?,
        e: e.number("e")?,
        g: e.value("g", |v| v.as_number())?,
        poisson: e.value("poisson", |v| v.as_number())?,
    })
}

fn shaft(e: &mut Entry<'_, '_, '_>) -> Result<ShaftSpec, FileError> {
    let mut s = ShaftSpec::new(
        e.node()?,
        e.number("length")?,
        e.number("od")?,
        e.number_or("id", 0.0)?,
        &e.required("material", |v| v.as_str().map(|s| s.0.to_string()))?,
    );
    s.shear = e.boolean("shear")?;
    s.rotary_inertia = e.boolean("rotary_inertia")?;
    s.gyroscopic = e.boolean("gyroscopic")?;
    let kappa = e.value("shear_coefficient", |v| {
        if v.is_number() {
            return v.as_number().map(ShearCoefficientSpec::Value);
        }
        Ok(ShearCoefficientSpec::Formula(
            match choice(v, &["cowper", "hutchinson"])? {
                "cowper" => ShearFormula::Cowper,
                _ => ShearFormula::Hutchinson,
            },
        ))
    })?;
    s.shear_coefficient = kappa.unwrap_or_default();
    Ok(s)
}

fn disk(e: &mut Entry<'_, '_, '_>) -> Result<DiskSpec, FileError> {
    Ok(DiskSpec {
        n: e.node()?,
        name: e.string("name")?,
        m: e.number("m")?,
        it: e.number_or("it", 0.0)?,
        ip: e.number_or("ip", 0.0)?,
    })
}

/// A coefficient: a number, or a list of numbers (one per speed).
fn coefficient(v: Value<'_, '_>) -> Result<Coefficient, FileError> {
    if v.is_number() {
        v.as_number().map(Coefficient::Constant)
    } else {
        numbers(v).map(Coefficient::Table)
    }
}

fn bearing(e: &mut Entry<'_, '_, '_>) -> Result<BearingSpec, FileError> {
    let mut c = |key| Ok::<_, FileError>(e.value(key, coefficient)?.unwrap_or_default());
    let mut b = BearingSpec {
        kxx: c("kxx")?,
        kxy: c("kxy")?,
        kyx: c("kyx")?,
        kyy: c("kyy")?,
        cxx: c("cxx")?,
        cxy: c("cxy")?,
        cyx: c("cyx")?,
        cyy: c("cyy")?,
        ..BearingSpec::default()
    };
    b.n = e.node()?;
    b.name = e.string("name")?;
    if let Some(kind) = e.value("kind", |v| choice(v, &BearingKind::NAMES))? {
        b.kind = BearingKind::from_name(kind).unwrap_or_default();
    }
    b.speeds_rpm = e.value("speeds_rpm", numbers)?;
    b.speeds_rad_s = e.value("speeds_rad_s", numbers)?;
    if let Some(kind) = e.value("interpolation", |v| choice(v, &["pchip", "linear"]))? {
        b.interpolation = match kind {
            "linear" => Interpolation::Linear,
            _ => Interpolation::Pchip,
        };
    }
    b.extrapolate = e.value("extrapolate", boolean)?.unwrap_or(false);
    Ok(b)
}

fn level1(e: &mut Entry<'_, '_, '_>) -> Result<Level1Spec, FileError> {
    Ok(Level1Spec {
        qa: e.value("qa", |v| v.as_number())?,
        speed_rpm: e.value("speed_rpm", |v| v.as_number())?,
    })
}

fn unbalance(e: &mut Entry<'_, '_, '_>) -> Result<UnbalanceSpec, FileError> {
    Ok(UnbalanceSpec {
        n: e.node()?,
        magnitude: e.number("magnitude")?,
        phase_deg: e.number_or("phase_deg", 0.0)?,
    })
}
