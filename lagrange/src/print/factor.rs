//! The common factor pulled out in front of a matrix (as Eq. 2.18 pulls out 3EI/L³).

use std::collections::HashMap;

use crate::expr::{Atom, Expr, Monomial};
use crate::rational::Rational;

/// A factor `coef × monomial` pulled out in front of a matrix.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Factor {
    /// The monomial part (parameters and the spin speed only).
    pub monomial: Monomial,
    /// The positive rational part.
    pub coef: Rational,
}

impl Factor {
    /// The factor as an expression.
    pub fn to_expr(&self) -> Expr {
        Expr::term(self.monomial.clone(), self.coef.clone())
    }

    /// `e / factor`.
    pub fn divide(&self, e: &Expr) -> Expr {
        let inv = Monomial::from_factors(
            self.monomial
                .factors()
                .iter()
                .map(|(a, x)| (a.clone(), -x))
                .collect(),
        );
        match self.coef.recip() {
            Some(r) => e.mul_monomial(&inv, &r),
            None => e.clone(),
        }
    }
}

/// How hard a term is to read: one point per factor (two for a power, three for a negative
/// power) and per non-unit coefficient part.
fn term_cost(m: &Monomial, coef: &Rational) -> usize {
    let (n, d) = coef.parts();
    let mut cost = usize::from(n != "1" && n != "-1") + usize::from(d != "1");
    for (_, e) in m.factors() {
        cost += match *e {
            1 => 1,
            e if e > 1 => 2,
            _ => 3,
        };
    }
    cost
}

/// The factor to pull out in front of a set of entries, if one makes them simpler.
///
/// Candidates are the most frequent monomials of parameters (and the spin speed) among the
/// entries' terms, each with its most frequent coefficient. A candidate is taken when at
/// least three terms are multiples of it and pulling it out cuts the printed complexity
/// (one point per factor, more for powers and quotients) by at least a third; the best such
/// candidate wins. For the 8-DOF rotor's K this is `3*ei/l^3`, as in Eq. 2.18.
pub fn common_factor<'a>(entries: impl IntoIterator<Item = &'a Expr> + Clone) -> Option<Factor> {
    let constant_atom = |a: &Atom| matches!(a, Atom::Param(_) | Atom::Spin | Atom::Recip(_));
    let mut freq: HashMap<&Monomial, HashMap<Rational, usize>> = HashMap::new();
    let mut baseline = 0usize;
    let mut terms = 0usize;
    for e in entries.clone() {
        for (m, c) in e.terms() {
            baseline += term_cost(m, c);
            terms += 1;
            if !m.is_one() && m.factors().iter().all(|(a, _)| constant_atom(a)) {
                *freq.entry(m).or_default().entry(c.abs()).or_default() += 1;
            }
        }
    }
    if terms < 3 {
        return None;
    }
    let mut candidates: Vec<(usize, &Monomial, Rational)> = freq
        .into_iter()
        .map(|(m, coefs)| {
            let total = coefs.values().sum();
            let best = coefs
                .into_iter()
                .max_by(|(c1, n1), (c2, n2)| n1.cmp(n2).then(c2.cmp(c1)))
                .map(|(c, _)| c)
                .unwrap_or_else(Rational::one);
            (total, m, best)
        })
        .collect();
    candidates.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(b.1)));
    candidates.truncate(8);
    let mut best: Option<(usize, Factor)> = None;
    for (_, m, c) in candidates {
        let factor = Factor {
            monomial: m.clone(),
            coef: c,
        };
        let mut clean = 0;
        let mut cost = term_cost(&factor.monomial, &factor.coef);
        for e in entries.clone() {
            for (mq, cq) in factor.divide(e).terms() {
                cost += term_cost(mq, cq);
                if mq.factors().iter().all(|(_, x)| *x > 0) {
                    clean += 1;
                }
            }
        }
        if clean >= 3 && cost * 3 <= baseline * 2 && best.as_ref().is_none_or(|(b, _)| cost < *b) {
            best = Some((cost, factor));
        }
    }
    best.map(|(_, f)| f)
}
