//! The typed builder of station rotors and the validation of a [`RotorSpec`] into a
//! [`Rotor`].

use super::assemble::assemble;
use super::error::{Place, RotorError, RotorErrorKind, Section};
use super::spec::{
    BearingSpec, Coefficient, CrossCouplingSpec, DiskSpec, Level1Spec, MaterialSpec, RotorSpec,
    ShaftSpec, ShearCoefficientSpec, ShearFormula, UnbalanceSpec,
};
use super::table::CoefficientTable;
use super::{BearingTables, Rotor, RotorBearing, TableCoefficient};
use crate::Bearing;
use crate::file_model::closest;
use crate::shaft::{ElementMatrices, ShaftElement, ShearCoefficient};

/// Builds a [`Rotor`] entry by entry; [`RotorBuilder::build`] validates it.
///
/// ```
/// use rotorgen::rotor::{MaterialSpec, Rotor, ShaftSpec};
/// use rotorgen::{Bearing, DynMatrices};
/// let rotor = Rotor::builder()
///     .material(MaterialSpec::with_poisson("steel", 7810.0, 2.11e11, 0.3))
///     .shaft(ShaftSpec::new(0, 0.25, 0.05, 0.0, "steel"))
///     .shaft(ShaftSpec::new(1, 0.25, 0.05, 0.0, "steel"))
///     .disk(1, 32.0, 0.18, 0.33)
///     .bearing(0, &Bearing { kxx: 1e6, kyy: 1e6, ..Bearing::default() })
///     .bearing(2, &Bearing { kxx: 1e6, kyy: 1e6, ..Bearing::default() })
///     .unbalance(1, 1e-4, 0.0)
///     .build()?;
/// assert_eq!(rotor.dof_names()[4..8], ["x1", "y1", "theta_x1", "theta_y1"]);
/// assert_eq!(rotor.node_positions(), &[0.0, 0.25, 0.5]);
/// # Ok::<(), rotorgen::rotor::RotorError>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct RotorBuilder {
    spec: RotorSpec,
}

impl RotorBuilder {
    /// Sets the name.
    pub fn name(mut self, name: &str) -> Self {
        self.spec.name = name.into();
        self
    }

    /// Sets the one-line description.
    pub fn description(mut self, description: &str) -> Self {
        self.spec.description = description.into();
        self
    }

    /// Sets the axial position of node 0 (m).
    pub fn z0(mut self, z0: f64) -> Self {
        self.spec.z0 = z0;
        self
    }

    /// Adds a material.
    pub fn material(mut self, material: MaterialSpec) -> Self {
        self.spec.materials.push(material);
        self
    }

    /// Adds a shaft element (or a layer of one).
    pub fn shaft(mut self, element: ShaftSpec) -> Self {
        self.spec.shaft.push(element);
        self
    }

    /// Adds a rigid disk of mass `m`, transverse inertia `it` and polar inertia `ip` at node `n`.
    pub fn disk(mut self, n: usize, m: f64, it: f64, ip: f64) -> Self {
        self.spec.disks.push(DiskSpec {
            n,
            name: None,
            m,
            it,
            ip,
        });
        self
    }

    /// Adds a bearing with constant coefficients at node `n`.
    pub fn bearing(self, n: usize, bearing: &Bearing) -> Self {
        self.bearing_spec(BearingSpec::constant(n, bearing))
    }

    /// Adds a bearing given in full (tables over speed, name, interpolation).
    pub fn bearing_spec(mut self, bearing: BearingSpec) -> Self {
        self.spec.bearings.push(bearing);
        self
    }

    /// Adds a static unbalance `magnitude` (kg m) at node `n`, phase `phase_deg`.
    pub fn unbalance(mut self, n: usize, magnitude: f64, phase_deg: f64) -> Self {
        self.spec.unbalance.push(UnbalanceSpec {
            n,
            magnitude,
            phase_deg,
        });
        self
    }

    /// Adds a node that carries the Level I cross-coupling, with its share `weight` (`None`:
    /// by disk mass; see [`CrossCouplingSpec::weight`]).
    pub fn cross_coupling(mut self, n: usize, weight: Option<f64>) -> Self {
        self.spec
            .cross_coupling
            .push(CrossCouplingSpec { n, weight });
        self
    }

    /// Sets the Level I analysis's anticipated cross-coupling and speed.
    pub fn level1(mut self, level1: Level1Spec) -> Self {
        self.spec.level1 = Some(level1);
        self
    }

    /// The rotor as data so far.
    pub fn spec(&self) -> &RotorSpec {
        &self.spec
    }

    /// Validates and assembles the rotor.
    pub fn build(self) -> Result<Rotor, RotorError> {
        self.spec.build()
    }
}

impl RotorSpec {
    /// Validates the rotor and assembles its matrices.
    pub fn build(&self) -> Result<Rotor, RotorError> {
        if !self.z0.is_finite() {
            return Err(RotorError::whole(RotorErrorKind::NonFiniteZ0(self.z0)));
        }
        let elements = self.elements()?;
        let z = self.node_positions()?;
        let last = z.len() - 1;
        for (i, d) in self.disks.iter().enumerate() {
            check_disk(i, d, last)?;
        }
        for (i, u) in self.unbalance.iter().enumerate() {
            check_node(Place::field(Section::Unbalance, i, "n"), u.n, last)?;
            finite_field(
                Place::field(Section::Unbalance, i, "magnitude"),
                u.magnitude,
            )?;
            finite_field(
                Place::field(Section::Unbalance, i, "phase_deg"),
                u.phase_deg,
            )?;
        }
        check_cross_coupling(&self.cross_coupling, self.level1.as_ref(), last)?;
        let bearings = self
            .bearings
            .iter()
            .enumerate()
            .map(|(i, b)| bearing(i, b, last))
            .collect::<Result<Vec<_>, _>>()?;
        let limits = common_limits(&bearings)?;
        let matrices = element_matrices(&self.shaft, &elements)?;
        let assembled = assemble(z.len(), &matrices, &self.disks);
        Ok(Rotor {
            spec: self.clone(),
            z,
            elements,
            bearings,
            limits,
            assembled,
        })
    }

    /// The shaft elements, validated, in declaration order.
    fn elements(&self) -> Result<Vec<ShaftElement>, RotorError> {
        if self.shaft.is_empty() {
            return Err(RotorError::whole(RotorErrorKind::NoShaft));
        }
        let materials = self.materials()?;
        self.shaft
            .iter()
            .enumerate()
            .map(|(i, s)| element(i, s, &self.materials, &materials))
            .collect()
    }

    /// (ρ, E, G) of each material, validated; names are unique.
    fn materials(&self) -> Result<Vec<(f64, f64, f64)>, RotorError> {
        let mut out = Vec::with_capacity(self.materials.len());
        for (i, m) in self.materials.iter().enumerate() {
            if self.materials[..i].iter().any(|o| o.name == m.name) {
                return Err(RotorError::at(
                    Place::field(Section::Materials, i, "name"),
                    RotorErrorKind::DuplicateMaterial(m.name.clone()),
                ));
            }
            out.push(material(i, m)?);
        }
        Ok(out)
    }

    /// The axial positions of the nodes: node 0 at `z0`, node n + 1 at node n plus the length
    /// of element n. Every node up to the last is reached by an element, and layers agree on
    /// their length.
    fn node_positions(&self) -> Result<Vec<f64>, RotorError> {
        let mut order: Vec<usize> = (0..self.shaft.len()).collect();
        order.sort_by_key(|&i| self.shaft[i].n);
        let mut z = vec![self.z0];
        let mut first = 0;
        for &i in &order {
            let s = &self.shaft[i];
            let node = z.len() - 1;
            if node > 0 && s.n == node - 1 {
                if s.length != self.shaft[first].length {
                    return Err(RotorError::at(
                        Place::field(Section::Shaft, i, "length"),
                        RotorErrorKind::LayerLength {
                            n: s.n,
                            length: s.length,
                            first: self.shaft[first].length,
                        },
                    ));
                }
            } else if s.n == node {
                first = i;
                z.push(z[node] + s.length);
            } else {
                return Err(RotorError::at(
                    Place::field(Section::Shaft, i, "n"),
                    RotorErrorKind::Gap {
                        node,
                        next: node + 1,
                    },
                ));
            }
        }
        Ok(z)
    }
}

/// The matrices of the validated `elements` of the entries `shaft`, `(n, matrices)` in
/// declaration order (what [`assemble`] takes).
pub(super) fn element_matrices(
    shaft: &[ShaftSpec],
    elements: &[ShaftElement],
) -> Result<Vec<(usize, ElementMatrices)>, RotorError> {
    shaft
        .iter()
        .zip(elements)
        .enumerate()
        .map(|(i, (s, e))| {
            e.matrices().map(|m| (s.n, m)).map_err(|err| {
                RotorError::at(
                    Place::entry(Section::Shaft, i),
                    RotorErrorKind::Element(err.to_string()),
                )
            })
        })
        .collect()
}

fn finite_field(place: Place, v: f64) -> Result<f64, RotorError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(RotorError::at(place, RotorErrorKind::NonFinite(v)))
    }
}

fn positive(place: Place, what: &'static str, v: f64) -> Result<f64, RotorError> {
    finite_field(place, v)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(RotorError::at(
            place,
            RotorErrorKind::NotPositive { what, value: v },
        ))
    }
}

fn non_negative(place: Place, what: &'static str, v: f64) -> Result<f64, RotorError> {
    finite_field(place, v)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(RotorError::at(
            place,
            RotorErrorKind::Negative { what, value: v },
        ))
    }
}

fn check_node(place: Place, n: usize, last: usize) -> Result<(), RotorError> {
    if n > last {
        return Err(RotorError::at(
            place,
            RotorErrorKind::NodeOutOfRange { n, last },
        ));
    }
    Ok(())
}

/// (ρ, E, G) of material `i`.
fn material(i: usize, m: &MaterialSpec) -> Result<(f64, f64, f64), RotorError> {
    let at = |f| Place::field(Section::Materials, i, f);
    let rho = non_negative(at("rho"), "the density", m.rho)?;
    let e = non_negative(at("e"), "Young's modulus", m.e)?;
    let g = match (m.g, m.poisson) {
        (Some(g), None) => positive(at("g"), "the shear modulus", g)?,
        (None, Some(nu)) => {
            finite_field(at("poisson"), nu)?;
            if !(nu > -1.0 && nu <= 0.5) {
                return Err(RotorError::at(at("poisson"), RotorErrorKind::Poisson(nu)));
            }
            e / (2.0 * (1.0 + nu))
        }
        (Some(_), Some(_)) => {
            return Err(RotorError::at(
                at("poisson"),
                RotorErrorKind::ShearModulus("not both"),
            ));
        }
        (None, None) => {
            return Err(RotorError::at(
                Place::entry(Section::Materials, i),
                RotorErrorKind::ShearModulus("one of them is required"),
            ));
        }
    };
    Ok((rho, e, g))
}

/// Shaft entry `i` as an element.
fn element(
    i: usize,
    s: &ShaftSpec,
    specs: &[MaterialSpec],
    materials: &[(f64, f64, f64)],
) -> Result<ShaftElement, RotorError> {
    let at = |f| Place::field(Section::Shaft, i, f);
    let length = positive(at("length"), "the length", s.length)?;
    let od = positive(at("od"), "the outer diameter", s.od)?;
    let id = non_negative(at("id"), "the inner diameter", s.id)?;
    if id >= od {
        return Err(RotorError::at(
            at("id"),
            RotorErrorKind::IdNotBelowOd { id, od },
        ));
    }
    let Some(k) = specs.iter().position(|m| m.name == s.material) else {
        let names: Vec<&str> = specs.iter().map(|m| m.name.as_str()).collect();
        let hint = match closest(&s.material, names.iter().copied()) {
            Some(c) => format!("; did you mean `{c}`?"),
            None if names.is_empty() => "; no `[[materials]]` are defined".into(),
            None => format!("; defined: {}", names.join(", ")),
        };
        return Err(RotorError::at(
            at("material"),
            RotorErrorKind::UnknownMaterial {
                name: s.material.clone(),
                hint,
            },
        ));
    };
    let (rho, e, g) = materials[k];
    let shear_coefficient = match s.shear_coefficient {
        ShearCoefficientSpec::Formula(ShearFormula::Cowper) => ShearCoefficient::Cowper,
        ShearCoefficientSpec::Formula(ShearFormula::Hutchinson) => ShearCoefficient::Hutchinson,
        ShearCoefficientSpec::Value(v) => ShearCoefficient::Value(positive(
            at("shear_coefficient"),
            "the shear coefficient",
            v,
        )?),
    };
    Ok(ShaftElement {
        length,
        od,
        id,
        rho,
        e,
        g,
        shear_coefficient,
        // Φ = 12EI/(κGAL²) is 0 for a mass-only layer (E = 0) whatever κ (ν = −1 there).
        shear: s.shear && e > 0.0,
        rotary_inertia: s.rotary_inertia,
        gyroscopic: s.gyroscopic,
    })
}

fn check_disk(i: usize, d: &DiskSpec, last: usize) -> Result<(), RotorError> {
    let at = |f| Place::field(Section::Disks, i, f);
    check_node(at("n"), d.n, last)?;
    non_negative(at("m"), "the mass", d.m)?;
    non_negative(at("it"), "the transverse inertia", d.it)?;
    non_negative(at("ip"), "the polar inertia", d.ip)?;
    Ok(())
}

/// The `[[cross_coupling]]` entries (nodes in range, one entry per node, weights finite and
/// positive on every entry or on none) and `[level1]` (q_A positive, the speed finite and
/// not negative, with entries to act at).
fn check_cross_coupling(
    sites: &[CrossCouplingSpec],
    level1: Option<&Level1Spec>,
    last: usize,
) -> Result<(), RotorError> {
    let weights: Vec<Option<f64>> = sites.iter().map(|c| c.weight).collect();
    for (i, c) in sites.iter().enumerate() {
        let at = |f| Place::field(Section::CrossCoupling, i, f);
        check_node(at("n"), c.n, last)?;
        if let Some(first) = sites[..i].iter().position(|o| o.n == c.n) {
            return Err(RotorError::at(
                at("n"),
                RotorErrorKind::DuplicateCrossCoupling { n: c.n, first },
            ));
        }
        check_weight(&weights, i)?;
    }
    match level1 {
        Some(l) => check_level1(l, !sites.is_empty()),
        None => Ok(()),
    }
}

/// The `weight` of `[[cross_coupling]]` entry `i` of entries weighted `weights`: finite and
/// positive, and given on every entry or on none (station and model files alike).
pub(crate) fn check_weight(weights: &[Option<f64>], i: usize) -> Result<(), RotorError> {
    let weighted = weights.first().is_some_and(Option::is_some);
    match weights.get(i).copied().flatten() {
        Some(w) => {
            let at = Place::field(Section::CrossCoupling, i, "weight");
            positive(at, "the weight", w)?;
            if !weighted {
                return Err(RotorError::at(at, RotorErrorKind::SomeWeights(0)));
            }
        }
        None if weighted => {
            return Err(RotorError::at(
                Place::entry(Section::CrossCoupling, i),
                RotorErrorKind::SomeWeights(i),
            ));
        }
        None => {}
    }
    Ok(())
}

/// `[level1]`: q_A positive, the speed finite and not negative, and `has_sites`
/// (`[[cross_coupling]]` entries to act at).
pub(crate) fn check_level1(l: &Level1Spec, has_sites: bool) -> Result<(), RotorError> {
    let at = |f| Place::field(Section::Level1, 0, f);
    if let Some(qa) = l.qa {
        positive(at("qa"), "the anticipated cross-coupling q_A", qa)?;
    }
    if let Some(s) = l.speed_rpm {
        non_negative(at("speed_rpm"), "the speed", s)?;
    }
    if !has_sites {
        return Err(RotorError::at(
            Place::entry(Section::Level1, 0),
            RotorErrorKind::Level1WithoutSites,
        ));
    }
    Ok(())
}

/// Bearing entry `i`, validated, with its tables built.
fn bearing(i: usize, b: &BearingSpec, last: usize) -> Result<RotorBearing, RotorError> {
    let at = |f| Place::field(Section::Bearings, i, f);
    check_node(at("n"), b.n, last)?;
    let speeds = bearing_speeds(i, b)?;
    let mut constant = [0.0; 8];
    let mut tables = Vec::new();
    for (k, (key, c)) in Bearing::FIELDS.iter().zip(b.coefficients()).enumerate() {
        match c {
            Coefficient::Constant(v) => constant[k] = finite_field(at(key), *v)?,
            Coefficient::Table(values) => {
                let Some(speeds) = &speeds else {
                    return Err(RotorError::at(
                        at(key),
                        RotorErrorKind::TableWithoutSpeeds(key),
                    ));
                };
                if values.len() != speeds.len() {
                    return Err(RotorError::at(
                        at(key),
                        RotorErrorKind::TableLength {
                            key,
                            len: values.len(),
                            speeds: speeds.len(),
                        },
                    ));
                }
                for v in values {
                    finite_field(at(key), *v)?;
                }
                tables.push(TableCoefficient {
                    index: k,
                    table: CoefficientTable::new(speeds.clone(), values.clone(), b.interpolation),
                });
            }
        }
    }
    let tables = speeds.map(|s| BearingTables {
        range: (s[0], s[s.len() - 1]),
        extrapolate: b.extrapolate,
        coefficients: tables,
    });
    Ok(RotorBearing {
        n: b.n,
        name: b.name.clone().unwrap_or_else(|| format!("bearings[{i}]")),
        kind: b.kind,
        constant,
        tables,
    })
}

/// The bearing's speeds in rad/s, validated, if it has any.
fn bearing_speeds(i: usize, b: &BearingSpec) -> Result<Option<Vec<f64>>, RotorError> {
    let (key, speeds, scale) = match (&b.speeds_rpm, &b.speeds_rad_s) {
        (None, None) => return Ok(None),
        (Some(_), Some(_)) => {
            return Err(RotorError::at(
                Place::field(Section::Bearings, i, "speeds_rad_s"),
                RotorErrorKind::BothSpeedLists,
            ));
        }
        (Some(s), None) => ("speeds_rpm", s, std::f64::consts::PI / 30.0),
        (None, Some(s)) => ("speeds_rad_s", s, 1.0),
    };
    let at = Place::field(Section::Bearings, i, key);
    if speeds.len() < 2 {
        return Err(RotorError::at(
            at,
            RotorErrorKind::TooFewSpeeds(speeds.len()),
        ));
    }
    for (j, &s) in speeds.iter().enumerate() {
        finite_field(at, s)?;
        if s < 0.0 {
            return Err(RotorError::at(at, RotorErrorKind::NegativeSpeed(s)));
        }
        if j > 0 && s <= speeds[j - 1] {
            return Err(RotorError::at(
                at,
                RotorErrorKind::SpeedsNotIncreasing {
                    previous: speeds[j - 1],
                    value: s,
                },
            ));
        }
    }
    Ok(Some(speeds.iter().map(|s| s * scale).collect()))
}

/// The speeds (rad/s) at which every bearing table without `extrapolate` is defined.
fn common_limits(bearings: &[RotorBearing]) -> Result<Option<(f64, f64)>, RotorError> {
    let ranges: Vec<(&str, (f64, f64))> = bearings
        .iter()
        .filter_map(|b| {
            let t = b.tables.as_ref()?;
            (!t.extrapolate).then_some((b.name.as_str(), t.range))
        })
        .collect();
    let Some(lo) = ranges.iter().map(|r| r.1.0).reduce(f64::max) else {
        return Ok(None);
    };
    let hi = ranges.iter().map(|r| r.1.1).fold(f64::INFINITY, f64::min);
    if lo > hi {
        let list: Vec<String> = ranges
            .iter()
            .map(|(name, (a, b))| format!("{name}: {a:.6}..{b:.6} rad/s"))
            .collect();
        return Err(RotorError::whole(RotorErrorKind::NoCommonSpeed(
            list.join(", "),
        )));
    }
    Ok(Some((lo, hi)))
}
