//! Each coordinate's linear residual: Eᵢ = d/dt(∂L/∂q̇ᵢ) − ∂L/∂qᵢ − Qᵢ, or lhsᵢ − rhsᵢ − Qᵢ.

use rustc_hash::FxHashMap as HashMap;

use super::{Context, Force, Residual, has_acceleration, is_linear, is_linear_term, lower_bound};
use crate::calculus::{diff, time_derivative};
use crate::error::{Error, ErrorKind};
use crate::expr::{Atom, Expr, Monomial};
use crate::lower::Symbols;
use crate::print::Names;
use crate::rational::Rational;

impl Context<'_> {
    /// Eᵢ = d/dt(∂L/∂q̇ᵢ) − ∂L/∂qᵢ − Qᵢ, linearized, for L = T − V.
    pub(super) fn lagrange_residuals(
        &mut self,
        symbols: &Symbols,
        forces: &[Force],
    ) -> Vec<Residual> {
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
    pub(super) fn newton_residuals(
        &mut self,
        symbols: &Symbols,
        forces: &[Force],
    ) -> Vec<Residual> {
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
