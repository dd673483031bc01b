//! The canonical form: an expression is a sum of monomials with exact rational coefficients.
//!
//! A monomial is a product of [`Atom`]s to integer powers. Atoms are parameters, the spin
//! speed Ω, the time t, coordinates qᵢ, velocities q̇ᵢ, accelerations q̈ᵢ, and `sin u`,
//! `cos u` of canonical sub-expressions `u`. The form is canonical, so equal expressions
//! compare equal structurally:
//! - terms are sorted by monomial, atoms within a monomial sorted, no zero coefficients and no
//!   zero exponents;
//! - `cos²u` is always rewritten as `1 − sin²u` (so every monomial has `cos u` to at most the
//!   first power); the monomials `sinᵃu` and `sinᵃu·cos u` are a basis of the polynomials in
//!   `sin u`, `cos u` modulo `sin²u + cos²u = 1`, which makes the form unique;
//! - the argument of `sin`/`cos` is made to start with a positive coefficient, using
//!   `sin(−u) = −sin u` and `cos(−u) = cos u`; `sin 0 = 0`, `cos 0 = 1`.
//!
//! ```
//! use rotorgen_lagrange::{Atom, Expr};
//! let u = Expr::atom(Atom::Coord(0));
//! let s = Expr::sin(&u);
//! let c = Expr::cos(&u);
//! assert_eq!(&(&s * &s) + &(&c * &c), Expr::one());
//! assert_eq!(Expr::sin(&-&u), -&s);
//! ```

use std::cmp::Ordering;
use std::sync::Arc;

use smallvec::SmallVec;

use crate::rational::Rational;

/// An indivisible factor of a monomial.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Atom {
    /// A parameter (index into the model's parameter list). A nonzero real.
    Param(u32),
    /// The spin speed Ω (a constant).
    Spin,
    /// The time t.
    Time,
    /// A declared integration variable (e.g. the axial position z), bound by `integrate`.
    Var(u32),
    /// Generalized coordinate qᵢ.
    Coord(u32),
    /// Velocity q̇ᵢ.
    Vel(u32),
    /// Acceleration q̈ᵢ.
    Acc(u32),
    /// `sin u` of a canonical expression.
    Sin(Arc<Expr>),
    /// `cos u` of a canonical expression.
    Cos(Arc<Expr>),
    /// `1/p` for a canonical polynomial `p` of parameters with at least two terms,
    /// normalised (see [`Expr::recip`]): nonnegative exponents, no common monomial factor,
    /// coprime integer coefficients, a positive leading term. A nonzero constant: calculus,
    /// series and extraction treat it like a parameter. `Recip(p)^k` is `p^-k`.
    Recip(Arc<Expr>),
}

impl Atom {
    /// True for qᵢ, q̇ᵢ, q̈ᵢ: the quantities that are small about the equilibrium.
    pub fn is_small(&self) -> bool {
        matches!(self, Atom::Coord(_) | Atom::Vel(_) | Atom::Acc(_))
    }

    /// True for `sin`/`cos`.
    pub fn is_function(&self) -> bool {
        matches!(self, Atom::Sin(_) | Atom::Cos(_))
    }

    /// The argument of a `sin`/`cos` atom.
    pub fn argument(&self) -> Option<&Expr> {
        match self {
            Atom::Sin(u) | Atom::Cos(u) => Some(u),
            _ => None,
        }
    }

    /// True when the atom is `a` or is a function whose argument contains `a`.
    pub fn depends_on(&self, a: &Atom) -> bool {
        if self == a {
            return true;
        }
        match self {
            Atom::Sin(u) | Atom::Cos(u) | Atom::Recip(u) => u.contains(a),
            _ => false,
        }
    }

    /// True when the atom is, or is a function of, something that satisfies `pred`.
    pub fn depends_on_any(&self, pred: &impl Fn(&Atom) -> bool) -> bool {
        if pred(self) {
            return true;
        }
        match self {
            Atom::Sin(u) | Atom::Cos(u) | Atom::Recip(u) => u.contains_any(pred),
            _ => false,
        }
    }
}

/// A product of atoms to nonzero integer powers, atoms sorted and distinct.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Monomial(SmallVec<[(Atom, i32); 4]>);

impl Monomial {
    /// The empty product, 1.
    pub fn one() -> Self {
        Monomial(SmallVec::new())
    }

    /// One atom to a power (the power must be nonzero for a non-trivial monomial).
    pub fn power(atom: Atom, exp: i32) -> Self {
        if exp == 0 {
            Monomial::one()
        } else {
            Monomial(smallvec::smallvec![(atom, exp)])
        }
    }

    /// Builds a monomial from factors in any order, merging repeated atoms.
    pub fn from_factors(mut factors: Vec<(Atom, i32)>) -> Self {
        factors.sort_by(|a, b| a.0.cmp(&b.0));
        let mut out: SmallVec<[(Atom, i32); 4]> = SmallVec::with_capacity(factors.len());
        for (a, e) in factors {
            match out.last_mut() {
                Some(last) if last.0 == a => last.1 += e,
                _ => out.push((a, e)),
            }
        }
        out.retain(|(_, e)| *e != 0);
        Monomial(out)
    }

    /// The factors, sorted by atom.
    pub fn factors(&self) -> &[(Atom, i32)] {
        &self.0
    }

    /// True for the empty product.
    pub fn is_one(&self) -> bool {
        self.0.is_empty()
    }

    /// The exponent of `atom` (0 when absent).
    pub fn exponent(&self, atom: &Atom) -> i32 {
        self.0
            .iter()
            .find(|(a, _)| a == atom)
            .map_or(0, |(_, e)| *e)
    }

    /// The product of two monomials (before the `cos²` reduction).
    pub fn mul(&self, other: &Monomial) -> Monomial {
        let (a, b) = (&self.0, &other.0);
        if a.is_empty() {
            return other.clone();
        }
        if b.is_empty() {
            return self.clone();
        }
        let mut out: SmallVec<[(Atom, i32); 4]> = SmallVec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                Ordering::Less => {
                    out.push(a[i].clone());
                    i += 1;
                }
                Ordering::Greater => {
                    out.push(b[j].clone());
                    j += 1;
                }
                Ordering::Equal => {
                    let e = a[i].1 + b[j].1;
                    if e != 0 {
                        out.push((a[i].0.clone(), e));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend(a[i..].iter().cloned());
        out.extend(b[j..].iter().cloned());
        Monomial(out)
    }

    /// This monomial with `atom`'s exponent changed by `delta`.
    pub fn with_exponent_delta(&self, atom: &Atom, delta: i32) -> Monomial {
        self.mul(&Monomial::power(atom.clone(), delta))
    }

    /// This monomial without `atom`.
    pub fn without(&self, atom: &Atom) -> Monomial {
        Monomial(self.0.iter().filter(|(a, _)| a != atom).cloned().collect())
    }

    /// The total degree in the small quantities q, q̇, q̈ (function atoms count 0).
    pub fn small_degree(&self) -> i32 {
        self.0
            .iter()
            .filter(|(a, _)| a.is_small())
            .map(|(_, e)| *e)
            .sum()
    }

    /// The degree in the atoms that satisfy `pred`.
    pub fn degree_in(&self, pred: impl Fn(&Atom) -> bool) -> i32 {
        self.0
            .iter()
            .filter(|(a, _)| pred(a))
            .map(|(_, e)| *e)
            .sum()
    }

    /// True when some factor is, or is a function of, an atom satisfying `pred`.
    pub fn depends_on_any(&self, pred: &impl Fn(&Atom) -> bool) -> bool {
        self.0.iter().any(|(a, _)| a.depends_on_any(pred))
    }
}

/// A canonical expression: a sorted sum of `coefficient × monomial` terms.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Expr {
    terms: Vec<(Monomial, Rational)>,
}

impl Expr {
    /// Zero.
    pub fn zero() -> Self {
        Expr { terms: Vec::new() }
    }

    /// One.
    pub fn one() -> Self {
        Expr::constant(Rational::one())
    }

    /// A rational constant.
    pub fn constant(r: Rational) -> Self {
        if r.is_zero() {
            Expr::zero()
        } else {
            Expr {
                terms: vec![(Monomial::one(), r)],
            }
        }
    }

    /// An integer constant.
    pub fn int(n: i64) -> Self {
        Expr::constant(Rational::int(n))
    }

    /// A single atom. `sin`/`cos` atoms should be built with [`Expr::sin`], [`Expr::cos`].
    pub fn atom(a: Atom) -> Self {
        Expr::term(Monomial::power(a, 1), Rational::one())
    }

    /// `coef × mono`, with the `cos²` reduction applied.
    pub fn term(mono: Monomial, coef: Rational) -> Self {
        let mut out = Vec::new();
        push_reduced(&mut out, mono, coef);
        Expr::from_terms(out)
    }

    /// Sums a list of terms in any order (merging equal monomials, reducing `cos²`).
    pub fn from_terms(mut terms: Vec<(Monomial, Rational)>) -> Self {
        if terms.iter().any(|(m, _)| needs_reduction(m)) {
            let raw = std::mem::take(&mut terms);
            for (m, c) in raw {
                push_reduced(&mut terms, m, c);
            }
        }
        terms.sort_by(|a, b| a.0.cmp(&b.0));
        let mut out: Vec<(Monomial, Rational)> = Vec::with_capacity(terms.len());
        for (m, c) in terms {
            match out.last_mut() {
                Some(last) if last.0 == m => {
                    let sum = std::mem::take(&mut last.1) + c;
                    last.1 = sum;
                }
                _ => out.push((m, c)),
            }
        }
        out.retain(|(_, c)| !c.is_zero());
        Expr { terms: out }
    }

    /// The terms, sorted by monomial.
    pub fn terms(&self) -> &[(Monomial, Rational)] {
        &self.terms
    }

    /// Consumes the expression, returning its terms.
    pub fn into_terms(self) -> Vec<(Monomial, Rational)> {
        self.terms
    }

    /// True for zero.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// True when there are no terms (the expression is zero).
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// The value if the expression is a rational constant.
    pub fn as_constant(&self) -> Option<Rational> {
        match self.terms.as_slice() {
            [] => Some(Rational::zero()),
            [(m, c)] if m.is_one() => Some(c.clone()),
            _ => None,
        }
    }

    /// The single term, if the expression has exactly one.
    pub fn as_term(&self) -> Option<(&Monomial, &Rational)> {
        match self.terms.as_slice() {
            [(m, c)] => Some((m, c)),
            _ => None,
        }
    }

    /// True when some atom of the expression is, or contains, `a`.
    pub fn contains(&self, a: &Atom) -> bool {
        self.terms
            .iter()
            .any(|(m, _)| m.factors().iter().any(|(b, _)| b.depends_on(a)))
    }

    /// True when some atom satisfies `pred` (looking inside function arguments).
    pub fn contains_any(&self, pred: &impl Fn(&Atom) -> bool) -> bool {
        self.terms.iter().any(|(m, _)| m.depends_on_any(pred))
    }

    /// Multiplies by a rational.
    pub fn scale(&self, r: &Rational) -> Expr {
        if r.is_zero() {
            return Expr::zero();
        }
        Expr {
            terms: self
                .terms
                .iter()
                .map(|(m, c)| (m.clone(), c.clone() * r.clone()))
                .collect(),
        }
    }

    /// Multiplies by a monomial (with the `cos²` reduction).
    pub fn mul_monomial(&self, mono: &Monomial, coef: &Rational) -> Expr {
        let terms = self
            .terms
            .iter()
            .map(|(m, c)| (m.mul(mono), c.clone() * coef.clone()));
        Expr::from_terms(terms.collect())
    }

    /// The product of two expressions.
    pub fn mul(&self, other: &Expr) -> Expr {
        if let Some(c) = self.as_constant() {
            return other.scale(&c);
        }
        if let Some(c) = other.as_constant() {
            return self.scale(&c);
        }
        let mut out = Vec::with_capacity(self.terms.len() * other.terms.len());
        for (m1, c1) in &self.terms {
            for (m2, c2) in &other.terms {
                out.push((m1.mul(m2), c1.clone() * c2.clone()));
            }
        }
        Expr::from_terms(out)
    }

    /// The sum of two expressions.
    pub fn add(&self, other: &Expr) -> Expr {
        self.add_signed(other, false)
    }

    /// The difference of two expressions.
    pub fn sub(&self, other: &Expr) -> Expr {
        self.add_signed(other, true)
    }

    fn add_signed(&self, other: &Expr, negate: bool) -> Expr {
        let sign = |c: &Rational| if negate { -c.clone() } else { c.clone() };
        let (a, b) = (&self.terms, &other.terms);
        let mut out = Vec::with_capacity(a.len() + b.len());
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                Ordering::Less => {
                    out.push(a[i].clone());
                    i += 1;
                }
                Ordering::Greater => {
                    out.push((b[j].0.clone(), sign(&b[j].1)));
                    j += 1;
                }
                Ordering::Equal => {
                    let c = a[i].1.clone() + sign(&b[j].1);
                    if !c.is_zero() {
                        out.push((a[i].0.clone(), c));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend(b[j..].iter().map(|(m, c)| (m.clone(), sign(c))));
        Expr { terms: out }
    }

    /// Adds `other` into `self`.
    pub fn add_assign(&mut self, other: &Expr) {
        *self = self.add(other);
    }

    /// `self` to a non-negative integer power (by repeated squaring).
    pub fn pow_u(&self, exp: u32) -> Expr {
        let mut result = Expr::one();
        let mut base = self.clone();
        let mut e = exp;
        while e > 0 {
            if e & 1 == 1 {
                result = result.mul(&base);
            }
            e >>= 1;
            if e > 0 {
                base = base.mul(&base);
            }
        }
        result
    }

    /// The reciprocal of a single term whose atoms may take negative powers, or `None`
    /// (zero, a sum, or a term with a function or small atom). A factor `Recip(p)^k`
    /// becomes the polynomial `p^k`.
    pub fn recip_monomial(&self) -> Option<Expr> {
        let (m, c) = self.as_term()?;
        if m.factors()
            .iter()
            .any(|(a, _)| a.is_small() || a.is_function())
        {
            return None;
        }
        let mut polys = Vec::new();
        let mut inv: SmallVec<[(Atom, i32); 4]> = SmallVec::with_capacity(m.factors().len());
        for (a, e) in m.factors() {
            match a {
                Atom::Recip(p) if *e > 0 => polys.push(p.pow_u(e.unsigned_abs())),
                _ => inv.push((a.clone(), -e)),
            }
        }
        let mut out = Expr::term(Monomial(inv), c.recip()?);
        for p in &polys {
            out = out.mul(p);
        }
        Some(out)
    }

    /// The reciprocal of a nonzero expression free of coordinates, velocities,
    /// accelerations, time, integration variables and functions: a term (see
    /// [`recip_monomial`](Self::recip_monomial)), or a sum of terms of parameters, which
    /// becomes `c · m · Recip(p)` with `p` normalised: the common monomial factor `m⁻¹`
    /// (including negative powers) and the rational content `1/c` (making the
    /// coefficients coprime integers with a positive leading one) are pulled out, so
    /// `1/(2 + 2φ) = ½·Recip(1 + φ)` and equal denominators are one atom. `None` for zero
    /// and for anything else (a sum with a non-parameter atom or a `Recip` inside).
    ///
    /// ```
    /// use rotorgen_lagrange::{Atom, Expr, Rational};
    /// let phi = Expr::atom(Atom::Param(0));
    /// let r = (&Expr::one() + &phi).recip().unwrap();
    /// let r2 = (&Expr::int(2) + &(&Expr::int(2) * &phi)).recip().unwrap();
    /// assert_eq!(r2, r.scale(&Rational::new(1, 2)));
    /// assert_eq!(r.recip().unwrap(), &Expr::one() + &phi);
    /// ```
    pub fn recip(&self) -> Option<Expr> {
        if self.len() <= 1 {
            return self.recip_monomial();
        }
        let plain = self
            .terms
            .iter()
            .all(|(m, _)| m.factors().iter().all(|(a, _)| matches!(a, Atom::Param(_))));
        if !plain {
            return None;
        }
        // The common monomial factor: each parameter's lowest exponent over the terms.
        let mut common: Vec<(Atom, i32)> = Vec::new();
        for (a, _) in self.terms.iter().flat_map(|(m, _)| m.factors()) {
            if common.iter().any(|(b, _)| b == a) {
                continue;
            }
            let low = self.terms.iter().map(|(m, _)| m.exponent(a)).min();
            if let Some(e) = low.filter(|e| *e != 0) {
                common.push((a.clone(), e));
            }
        }
        let common = Monomial::from_factors(common);
        let inv_common = Monomial(common.0.iter().map(|(a, e)| (a.clone(), -e)).collect());
        let content = self
            .terms
            .iter()
            .fold(Rational::zero(), |g, (_, c)| g.gcd(c));
        let lead_negative = self.terms.first().is_some_and(|(_, c)| c.is_negative());
        let content = if lead_negative { -content } else { content };
        let inv_content = content.recip()?;
        let p = self
            .mul_monomial(&inv_common, &Rational::one())
            .scale(&inv_content);
        Some(Expr::term(
            inv_common.with_exponent_delta(&Atom::Recip(Arc::new(p)), 1),
            inv_content,
        ))
    }

    /// `sin u`, canonical.
    pub fn sin(u: &Expr) -> Expr {
        if u.is_zero() {
            return Expr::zero();
        }
        if leading_negative(u) {
            return -&Expr::atom(Atom::Sin(Arc::new(-u)));
        }
        Expr::atom(Atom::Sin(Arc::new(u.clone())))
    }

    /// `cos u`, canonical.
    pub fn cos(u: &Expr) -> Expr {
        if u.is_zero() {
            return Expr::one();
        }
        if leading_negative(u) {
            return Expr::atom(Atom::Cos(Arc::new(-u)));
        }
        Expr::atom(Atom::Cos(Arc::new(u.clone())))
    }

    /// The part of the expression made of the terms that satisfy `keep`.
    pub fn filter(&self, keep: impl Fn(&Monomial, &Rational) -> bool) -> Expr {
        Expr {
            terms: self
                .terms
                .iter()
                .filter(|(m, c)| keep(m, c))
                .cloned()
                .collect(),
        }
    }

    /// Evaluates numerically, given the value of every non-function atom.
    pub fn eval(&self, value: &impl Fn(&Atom) -> f64) -> f64 {
        self.terms
            .iter()
            .map(|(m, c)| {
                let prod: f64 = m
                    .factors()
                    .iter()
                    .map(|(a, e)| {
                        let base = match a {
                            Atom::Sin(u) => u.eval(value).sin(),
                            Atom::Cos(u) => u.eval(value).cos(),
                            Atom::Recip(u) => 1.0 / u.eval(value),
                            _ => value(a),
                        };
                        base.powi(*e)
                    })
                    .product();
                c.to_f64() * prod
            })
            .sum()
    }

    /// Applies `f` to every atom (a substitution), rebuilding the canonical form.
    pub fn map_atoms(&self, f: &impl Fn(&Atom) -> Option<Expr>) -> Expr {
        let mut out: Vec<(Monomial, Rational)> = Vec::with_capacity(self.terms.len());
        for (m, c) in &self.terms {
            // Factors left alone stay in the monomial; the others multiply it.
            let mut kept: Vec<(Atom, i32)> = Vec::with_capacity(m.factors().len());
            let mut replaced: Vec<Expr> = Vec::new();
            for (a, e) in m.factors() {
                let base = match f(a) {
                    Some(x) => x,
                    None => match a {
                        Atom::Sin(u) => Expr::sin(&u.map_atoms(f)),
                        Atom::Cos(u) => Expr::cos(&u.map_atoms(f)),
                        Atom::Recip(u) => {
                            let mapped = u.map_atoms(f);
                            match mapped.recip() {
                                Some(r) if mapped != **u => r,
                                _ => {
                                    kept.push((a.clone(), *e));
                                    continue;
                                }
                            }
                        }
                        _ => {
                            kept.push((a.clone(), *e));
                            continue;
                        }
                    },
                };
                let factor = if *e >= 0 {
                    base.pow_u(e.unsigned_abs())
                } else {
                    match base.recip_monomial() {
                        Some(r) => r.pow_u(e.unsigned_abs()),
                        None => Expr::term(Monomial::power(a.clone(), *e), Rational::one()),
                    }
                };
                replaced.push(factor);
            }
            let mut prod = Expr::term(Monomial::from_factors(kept), c.clone());
            for factor in &replaced {
                prod = prod.mul(factor);
            }
            out.extend(prod.terms);
        }
        Expr::from_terms(out)
    }
}

fn leading_negative(u: &Expr) -> bool {
    u.terms.first().is_some_and(|(_, c)| c.is_negative())
}

fn needs_reduction(m: &Monomial) -> bool {
    m.factors()
        .iter()
        .any(|(a, e)| matches!(a, Atom::Cos(_)) && *e >= 2)
}

/// Pushes `coef × mono` with every `cos^k u` (k ≥ 2) rewritten through `cos²u = 1 − sin²u`.
fn push_reduced(out: &mut Vec<(Monomial, Rational)>, mono: Monomial, coef: Rational) {
    let found = mono
        .factors()
        .iter()
        .find(|(a, e)| matches!(a, Atom::Cos(_)) && *e >= 2)
        .map(|(a, _)| a.clone());
    let Some(cos_atom) = found else {
        out.push((mono, coef));
        return;
    };
    let Atom::Cos(u) = &cos_atom else {
        out.push((mono, coef));
        return;
    };
    let sin_atom = Atom::Sin(u.clone());
    let lowered = mono.with_exponent_delta(&cos_atom, -2);
    let with_sin = lowered.with_exponent_delta(&sin_atom, 2);
    push_reduced(out, lowered, coef.clone());
    push_reduced(out, with_sin, -coef);
}

impl std::ops::Add for &Expr {
    type Output = Expr;
    fn add(self, rhs: &Expr) -> Expr {
        Expr::add(self, rhs)
    }
}

impl std::ops::Sub for &Expr {
    type Output = Expr;
    fn sub(self, rhs: &Expr) -> Expr {
        Expr::sub(self, rhs)
    }
}

impl std::ops::Mul for &Expr {
    type Output = Expr;
    fn mul(self, rhs: &Expr) -> Expr {
        Expr::mul(self, rhs)
    }
}

impl std::ops::Neg for &Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        Expr {
            terms: self
                .terms
                .iter()
                .map(|(m, c)| (m.clone(), -c.clone()))
                .collect(),
        }
    }
}

impl std::ops::Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        -&self
    }
}

impl std::ops::Add for Expr {
    type Output = Expr;
    fn add(self, rhs: Expr) -> Expr {
        Expr::add(&self, &rhs)
    }
}

impl std::ops::Sub for Expr {
    type Output = Expr;
    fn sub(self, rhs: Expr) -> Expr {
        &self - &rhs
    }
}

impl std::ops::Mul for Expr {
    type Output = Expr;
    fn mul(self, rhs: Expr) -> Expr {
        Expr::mul(&self, &rhs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(i: u32) -> Expr {
        Expr::atom(Atom::Coord(i))
    }
    fn p(i: u32) -> Expr {
        Expr::atom(Atom::Param(i))
    }

    #[test]
    fn like_terms_merge_and_cancel() {
        let e = &(&q(0) + &q(1)) - &q(0);
        assert_eq!(e, q(1));
        assert!((&q(0) - &q(0)).is_zero());
    }

    #[test]
    fn order_independent() {
        let a = &(&q(0) * &p(1)) + &p(0);
        let b = &p(0) + &(&p(1) * &q(0));
        assert_eq!(a, b);
    }

    #[test]
    fn pythagorean_identity() {
        let u = &Expr::atom(Atom::Spin) * &Expr::atom(Atom::Time);
        let s = Expr::sin(&u);
        let c = Expr::cos(&u);
        assert_eq!(&(&s * &s) + &(&c * &c), Expr::one());
        // cos³u = cos u − sin²u cos u
        let c3 = c.pow_u(3);
        assert_eq!(c3, &c - &(&(&s * &s) * &c));
        // cos⁴u − sin⁴u = cos²u − sin²u = 1 − 2 sin²u
        let lhs = &c.pow_u(4) - &s.pow_u(4);
        assert_eq!(lhs, &Expr::one() - &(&Expr::int(2) * &(&s * &s)));
    }

    #[test]
    fn parity_of_sin_and_cos() {
        let u = &q(0) - &q(1);
        assert_eq!(Expr::sin(&-&u), -&Expr::sin(&u));
        assert_eq!(Expr::cos(&-&u), Expr::cos(&u));
        assert_eq!(Expr::sin(&Expr::zero()), Expr::zero());
        assert_eq!(Expr::cos(&Expr::zero()), Expr::one());
    }

    #[test]
    fn negative_powers_of_parameters() {
        let l = p(0);
        let inv = l.pow_u(3).recip_monomial().unwrap();
        assert_eq!(&inv * &l.pow_u(3), Expr::one());
        assert!((&q(0) + &p(0)).recip_monomial().is_none());
        assert!(q(0).recip_monomial().is_none());
    }

    fn recip_atom(poly: &Expr) -> Expr {
        Expr::atom(Atom::Recip(Arc::new(poly.clone())))
    }

    #[test]
    fn reciprocal_of_a_sum_pulls_out_the_rational_content() {
        // 1/(2 + 2φ) = ½ · 1/(1 + φ); 1/(−3/2 − 3/2 φ) = −⅔ · 1/(1 + φ)
        let one_phi = &Expr::one() + &p(0);
        let atom = recip_atom(&one_phi);
        assert_eq!(
            one_phi.scale(&Rational::int(2)).recip().unwrap(),
            atom.scale(&Rational::new(1, 2))
        );
        let neg = one_phi.scale(&Rational::new(-3, 2));
        assert_eq!(neg.recip().unwrap(), atom.scale(&Rational::new(-2, 3)));
        // 1/(4a + 6b) = ½ · 1/(2a + 3b): coprime integer coefficients.
        let s = &(&Expr::int(4) * &p(1)) + &(&Expr::int(6) * &p(2));
        let inner = &(&Expr::int(2) * &p(1)) + &(&Expr::int(3) * &p(2));
        assert_eq!(
            s.recip().unwrap(),
            recip_atom(&inner).scale(&Rational::new(1, 2))
        );
    }

    #[test]
    fn reciprocal_of_a_sum_pulls_out_the_common_monomial() {
        // 1/(a² + a b) = a⁻¹ · 1/(a + b)
        let s = &(&p(0) * &p(0)) + &(&p(0) * &p(1));
        let inv_a = p(0).recip_monomial().unwrap();
        assert_eq!(s.recip().unwrap(), &inv_a * &recip_atom(&(&p(0) + &p(1))));
        // 1/(1 + b/a) = a · 1/(a + b): negative powers are cleared.
        let s = &Expr::one() + &(&p(1) * &inv_a);
        assert_eq!(s.recip().unwrap(), &p(0) * &recip_atom(&(&p(0) + &p(1))));
    }

    #[test]
    fn reciprocal_of_a_reciprocal_is_the_polynomial() {
        let one_phi = &Expr::one() + &p(0);
        let r = one_phi.recip().unwrap();
        assert_eq!(r.recip().unwrap(), one_phi);
        // (3 / (a (1 + φ)²))⁻¹ = a (1 + φ)² / 3, expanded.
        let e = r
            .pow_u(2)
            .mul_monomial(&Monomial::power(Atom::Param(1), -1), &Rational::int(3));
        let expect = (&p(1) * &one_phi.pow_u(2)).scale(&Rational::new(1, 3));
        assert_eq!(e.recip().unwrap(), expect);
        // Equal denominators are one atom: r · r = r², one factor.
        let r2 = &r * &r;
        assert_eq!(r2.terms()[0].0.factors().len(), 1);
    }

    #[test]
    fn only_sums_of_parameters_have_reciprocals() {
        assert!((&Expr::one() + &q(0)).recip().is_none());
        assert!((&Expr::one() + &Expr::atom(Atom::Time)).recip().is_none());
        assert!((&Expr::one() + &Expr::atom(Atom::Var(0))).recip().is_none());
        let r = (&Expr::one() + &p(0)).recip().unwrap();
        assert!((&Expr::one() + &r).recip().is_none());
        assert!(Expr::zero().recip().is_none());
    }

    #[test]
    fn reciprocal_atom_evaluates_and_substitutes() {
        let r = (&Expr::int(2) + &(&Expr::int(2) * &p(0))).recip().unwrap();
        let at = |a: &Atom| if *a == Atom::Param(0) { 0.25 } else { 0.0 };
        assert!((r.eval(&at) - 1.0 / 2.5).abs() < 1e-16);
        // φ → 2a: 1/(2 + 2φ) → 1/(2 + 4a) = ½ · 1/(1 + 2a)
        let sub = r.map_atoms(&|a| (*a == Atom::Param(0)).then(|| &Expr::int(2) * &p(1)));
        let expect = (&Expr::one() + &(&Expr::int(2) * &p(1))).recip().unwrap();
        assert_eq!(sub, expect.scale(&Rational::new(1, 2)));
        assert!(r.contains(&Atom::Param(0)));
    }

    #[test]
    fn powers_by_squaring_match_repeated_product() {
        let e = &(&q(0) + &p(1)) + &Expr::int(2);
        let mut manual = Expr::one();
        for _ in 0..5 {
            manual = &manual * &e;
        }
        assert_eq!(e.pow_u(5), manual);
        assert_eq!(e.pow_u(0), Expr::one());
    }

    #[test]
    fn substitution() {
        // x -> (a + b), then (x)^2 = a² + 2ab + b²
        let x = q(0);
        let e = &x * &x;
        let sub = e.map_atoms(&|a| (*a == Atom::Coord(0)).then(|| &p(0) + &p(1)));
        let expect = &(&(&p(0) * &p(0)) + &(&Expr::int(2) * &(&p(0) * &p(1)))) + &(&p(1) * &p(1));
        assert_eq!(sub, expect);
    }
}
