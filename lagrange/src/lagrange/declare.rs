//! The symbol table and the generalized forces of a declaration.

use super::{Context, DerivedBearing, Force, has_acceleration, lower_bound};
use crate::BearingDecl;
use crate::error::{Error, ErrorKind};
use crate::expr::{Atom, Expr};
use crate::lower::Symbols;
use crate::rational::Rational;

impl Context<'_> {
    /// Builds the symbol table and lowers the definitions and every generalized force
    /// (explicit forces, bearings, gyroscopic moments).
    pub(super) fn declare(&mut self) -> (Symbols, Vec<Force>) {
        let symbols = self.symbols();
        let mut forces = Vec::new();
        self.explicit_forces(&symbols, &mut forces);
        for b in &self.spec.bearings {
            self.bearing_forces(&symbols, b, &mut forces);
        }
        self.gyroscopic_forces(&symbols, &mut forces);
        for a in &self.spec.angles {
            self.coordinate(&symbols, a);
        }
        self.check_accelerations(&symbols, &forces);
        (symbols, forces)
    }

    /// The coordinates, parameters, spin, integration variables and definitions.
    fn symbols(&mut self) -> Symbols {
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
        symbols
    }

    /// The declared `force(q) = ...` items.
    fn explicit_forces(&mut self, symbols: &Symbols, forces: &mut Vec<Force>) {
        for f in &self.spec.forces {
            let i = self.coordinate(symbols, &f.coordinate);
            let v = lower_bound(symbols, &f.value);
            if let (Some(i), Some(v)) = (i, self.push(v)) {
                forces.push(Force {
                    coordinate: i,
                    value: v,
                    loc: f.value.loc,
                });
            }
        }
    }

    /// A bearing's forces `fx = −kxx x − kxy y − cxx ẋ − cxy ẏ` and `fy` likewise.
    fn bearing_forces(&mut self, symbols: &Symbols, b: &BearingDecl, forces: &mut Vec<Force>) {
        let (x, y) = (
            self.coordinate(symbols, &b.x),
            self.coordinate(symbols, &b.y),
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
            return;
        };
        let (qx, qy) = (Expr::atom(Atom::Coord(x)), Expr::atom(Atom::Coord(y)));
        let (vx, vy) = (Expr::atom(Atom::Vel(x)), Expr::atom(Atom::Vel(y)));
        let fx = -(&(&(kxx * &qx) + &(kxy * &qy)) + &(&(cxx * &vx) + &(cxy * &vy)));
        let fy = -(&(&(kyx * &qx) + &(kyy * &qy)) + &(&(cyx * &vx) + &(cyy * &vy)));
        for (coordinate, value) in [(x, fx), (y, fy)] {
            forces.push(Force {
                coordinate,
                value,
                loc: b.loc,
            });
        }
    }

    /// The disks' gyroscopic moments `−IpΩθ̇y` on θx and `+IpΩθ̇x` on θy.
    fn gyroscopic_forces(&mut self, symbols: &Symbols, forces: &mut Vec<Force>) {
        for g in &self.spec.gyroscopic {
            let tx = self.coordinate(symbols, &g.theta_x);
            let ty = self.coordinate(symbols, &g.theta_y);
            if !symbols.has_spin() {
                self.fail(g.loc, ErrorKind::MissingSpin);
            }
            let ip = lower_bound(symbols, &g.polar_inertia);
            let (Some(tx), Some(ty), Some(ip)) = (tx, ty, self.push(ip)) else {
                continue;
            };
            if !symbols.has_spin() {
                continue;
            }
            let ip_spin = &ip * &Expr::atom(Atom::Spin);
            let mx = -(&ip_spin * &Expr::atom(Atom::Vel(ty)));
            let my = &ip_spin * &Expr::atom(Atom::Vel(tx));
            for (coordinate, value) in [(tx, mx), (ty, my)] {
                forces.push(Force {
                    coordinate,
                    value,
                    loc: g.loc,
                });
            }
        }
    }

    /// Forces may depend on coordinates and velocities, not on accelerations.
    fn check_accelerations(&mut self, symbols: &Symbols, forces: &[Force]) {
        for f in forces {
            if let Some((m, _)) = f.value.terms().iter().find(|(m, _)| has_acceleration(m)) {
                let coordinate = symbols.names().coordinates[f.coordinate as usize].clone();
                let term = symbols.names().monomial_text(m, &Rational::one());
                self.fail(
                    f.loc,
                    ErrorKind::ForceDependsOnAcceleration { coordinate, term },
                );
            }
        }
    }

    /// The angular coordinates: the declared angles and the gyroscopic pairs, ascending
    /// (unknown names were reported by [`declare`](Self::declare)).
    pub(super) fn angles(&self, symbols: &Symbols) -> Vec<usize> {
        let spec = self.spec;
        let pairs = spec
            .gyroscopic
            .iter()
            .flat_map(|g| [&g.theta_x, &g.theta_y]);
        let set: std::collections::BTreeSet<usize> = spec
            .angles
            .iter()
            .chain(pairs)
            .filter_map(|d| symbols.coordinate(&d.name))
            .map(|i| i as usize)
            .collect();
        set.into_iter().collect()
    }

    /// The declared bearings whose coordinates resolved (unknown names were reported by
    /// [`declare`](Self::declare)).
    pub(super) fn bearings(&self, symbols: &Symbols) -> Vec<DerivedBearing> {
        self.spec
            .bearings
            .iter()
            .filter_map(|b| {
                let x = symbols.coordinate(&b.x.name)? as usize;
                let y = symbols.coordinate(&b.y.name)? as usize;
                Some(DerivedBearing {
                    name: bearing_name(&b.coefficients),
                    x,
                    y,
                    coefficients: b.coefficients.clone(),
                    seal: b.seal,
                })
            })
            .collect()
    }
}

/// `p` when every key is `p.<field>` in the order of [`BearingDecl::FIELDS`]; else the
/// first key.
fn bearing_name(keys: &[String; 8]) -> String {
    let first = &keys[0];
    let prefix = first.strip_suffix(".kxx").unwrap_or(first);
    let shared = keys
        .iter()
        .zip(BearingDecl::FIELDS)
        .all(|(k, f)| k.strip_prefix(prefix).and_then(|r| r.strip_prefix('.')) == Some(f));
    if shared { prefix } else { first }.to_string()
}
