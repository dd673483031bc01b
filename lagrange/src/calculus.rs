//! Differentiation: partial derivatives with respect to any atom, and the total time
//! derivative by the chain rule through q, q̇ and the explicit time.
//!
//! Both act term by term: for `c·∏ aₖ^eₖ` the derivative is
//! `Σₖ c·eₖ·aₖ^(eₖ−1)·∏_{j≠k} aⱼ^eⱼ · daₖ`, where `daₖ` is 1 for the variable itself,
//! `cos u · du` for `sin u`, `−sin u · du` for `cos u`, and 0 for anything else.
//!
//! ```
//! use rotorgen_lagrange::{calculus::diff, Atom, Expr};
//! let x = Expr::atom(Atom::Coord(0));
//! let f = Expr::sin(&(&x * &x));
//! // d/dx sin(x²) = 2x cos(x²)
//! let expect = &(&Expr::int(2) * &x) * &Expr::cos(&(&x * &x));
//! assert_eq!(diff(&f, &Atom::Coord(0)), expect);
//! ```

use crate::error::ErrorKind;
use crate::expr::{Atom, Expr, Monomial};
use crate::rational::Rational;

/// `∂e/∂x` for any atom `x` (a coordinate, velocity, acceleration, parameter, Ω or t).
pub fn diff(e: &Expr, x: &Atom) -> Expr {
    derivative(e, &|a| {
        if a == x {
            Some(Expr::one())
        } else {
            match a {
                Atom::Sin(_) | Atom::Cos(_) | Atom::Recip(_) => None,
                _ => Some(Expr::zero()),
            }
        }
    })
    .unwrap_or_default()
}

/// The total time derivative `de/dt = ∂e/∂t + Σ (∂e/∂qᵢ q̇ᵢ + ∂e/∂q̇ᵢ q̈ᵢ)`.
///
/// Parameters and the spin speed are constants. Returns `None` when `e` contains an
/// acceleration (its derivative, the jerk, is not representable).
pub fn time_derivative(e: &Expr) -> Option<Expr> {
    derivative_checked(e, &|a| match a {
        Atom::Coord(i) => Some(Some(Expr::atom(Atom::Vel(*i)))),
        Atom::Vel(i) => Some(Some(Expr::atom(Atom::Acc(*i)))),
        Atom::Acc(_) => Some(None),
        Atom::Time => Some(Some(Expr::one())),
        Atom::Param(_) | Atom::Spin | Atom::Var(_) => Some(Some(Expr::zero())),
        Atom::Sin(_) | Atom::Cos(_) | Atom::Recip(_) => None,
    })
}

/// A derivation `D` given by what it does to the non-function atoms (`base`, which returns
/// `None` for `sin`/`cos`); extended to functions by the chain rule and to products by the
/// Leibniz rule.
fn derivative(e: &Expr, base: &impl Fn(&Atom) -> Option<Expr>) -> Option<Expr> {
    derivative_checked(e, &|a| base(a).map(Some))
}

/// Like [`derivative`], where `base` may also fail (`Some(None)`).
fn derivative_checked(e: &Expr, base: &impl Fn(&Atom) -> Option<Option<Expr>>) -> Option<Expr> {
    let mut simple: Vec<(Monomial, Rational)> = Vec::new();
    let mut compound = Expr::zero();
    for (mono, coef) in e.terms() {
        for (atom, exp) in mono.factors() {
            let d_atom = match base(atom) {
                Some(d) => d?,
                None => {
                    // Chain rule through sin / cos / the reciprocal (d(1/u) = −du/u²).
                    let (u, outer) = match atom {
                        Atom::Sin(u) => (u, Expr::cos(u)),
                        Atom::Cos(u) => (u, -&Expr::sin(u)),
                        Atom::Recip(u) => (
                            u,
                            Expr::term(Monomial::power(atom.clone(), 2), -Rational::one()),
                        ),
                        _ => continue,
                    };
                    let du = derivative_checked(u, base)?;
                    if du.is_zero() {
                        continue;
                    }
                    &outer * &du
                }
            };
            if d_atom.is_zero() {
                continue;
            }
            let rest = mono.with_exponent_delta(atom, -1);
            let c = coef.clone() * Rational::int(i64::from(*exp));
            if let Some(one) = d_atom.as_constant() {
                simple.push((rest, c * one));
            } else {
                compound.add_assign(&d_atom.mul_monomial(&rest, &c));
            }
        }
    }
    Some(&Expr::from_terms(simple) + &compound)
}

/// The definite integral `∫_lo^hi e d(var)` of a polynomial in `var` (any other atoms are
/// constants). `var` may not appear inside a function, nor to the power −1.
///
/// ```
/// use rotorgen_lagrange::{calculus::integrate, Atom, Expr};
/// let z = Expr::atom(Atom::Var(0));
/// let l = Expr::atom(Atom::Param(0));
/// // ∫₀^L z² dz = L³/3
/// let i = integrate(&(&z * &z), &Atom::Var(0), &Expr::zero(), &l).unwrap();
/// assert_eq!(i, l.pow_u(3).scale(&rotorgen_lagrange::Rational::new(1, 3)));
/// ```
pub fn integrate(e: &Expr, var: &Atom, lo: &Expr, hi: &Expr) -> Result<Expr, ErrorKind> {
    // Group by the power of `var`: e = Σₙ cₙ zⁿ, so ∫ = Σₙ cₙ (hiⁿ⁺¹ − loⁿ⁺¹)/(n+1), with each
    // power of the bounds computed once.
    let mut by_power: std::collections::BTreeMap<i32, Vec<(Monomial, Rational)>> =
        std::collections::BTreeMap::new();
    for (mono, coef) in e.terms() {
        if mono
            .factors()
            .iter()
            .any(|(a, _)| a.is_function() && a.depends_on(var))
        {
            return Err(ErrorKind::NonPolynomialIntegrand);
        }
        let n = mono.exponent(var);
        if n == -1 {
            return Err(ErrorKind::NonPolynomialIntegrand);
        }
        by_power
            .entry(n)
            .or_default()
            .push((mono.without(var), coef.clone()));
    }
    let power = |b: &Expr, k: i32| -> Result<Expr, ErrorKind> {
        if k >= 0 {
            Ok(b.pow_u(k.unsigned_abs()))
        } else {
            b.recip_monomial()
                .map(|r| r.pow_u(k.unsigned_abs()))
                .ok_or(ErrorKind::NonPolynomialIntegrand)
        }
    };
    let mut out = Vec::new();
    for (n, terms) in by_power {
        let k = n + 1;
        let inv = Rational::int(i64::from(k))
            .recip()
            .ok_or(ErrorKind::NonPolynomialIntegrand)?;
        let span = &power(hi, k)? - &power(lo, k)?;
        let coef = Expr::from_terms(terms).scale(&inv);
        out.extend(coef.mul(&span).into_terms());
    }
    Ok(Expr::from_terms(out))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(i: u32) -> Expr {
        Expr::atom(Atom::Coord(i))
    }
    fn v(i: u32) -> Expr {
        Expr::atom(Atom::Vel(i))
    }
    fn p(i: u32) -> Expr {
        Expr::atom(Atom::Param(i))
    }

    #[test]
    fn definite_integrals_with_symbolic_bounds() {
        let z = Expr::atom(Atom::Var(0));
        let l = p(0);
        let var = Atom::Var(0);
        // ∫_L^{2L} (2L − z)² dz = L³/3
        let two_l = &Expr::int(2) * &l;
        let f = (&two_l - &z).pow_u(2);
        let third = Rational::new(1, 3);
        assert_eq!(
            integrate(&f, &var, &l, &two_l).unwrap(),
            l.pow_u(3).scale(&third)
        );
        // other atoms are constants: ∫₀^L a z dz = a L²/2
        let f = &q(0) * &z;
        let half = Rational::new(1, 2);
        let expect = (&q(0) * &l.pow_u(2)).scale(&half);
        assert_eq!(integrate(&f, &var, &Expr::zero(), &l).unwrap(), expect);
        // not polynomial
        assert!(integrate(&Expr::sin(&z), &var, &Expr::zero(), &l).is_err());
        let inv = z.recip_monomial().unwrap();
        assert!(integrate(&inv, &var, &Expr::one(), &l).is_err());
    }

    #[test]
    fn power_rule_including_negative_powers() {
        let x = Atom::Param(0);
        let e = p(0).pow_u(3);
        assert_eq!(diff(&e, &x), &Expr::int(3) * &p(0).pow_u(2));
        let inv = p(0).pow_u(2).recip_monomial().unwrap();
        // d/dL L^-2 = -2 L^-3
        let expect = &Expr::int(-2) * &p(0).pow_u(3).recip_monomial().unwrap();
        assert_eq!(diff(&inv, &x), expect);
    }

    #[test]
    fn reciprocal_of_a_sum_is_a_constant_with_the_quotient_rule() {
        // r = 1/(1 + p0): constant in t and in the coordinates; d r/d p0 = −r².
        let r = (&Expr::one() + &p(0)).recip().unwrap();
        let e = &r * &q(0);
        assert_eq!(time_derivative(&e).unwrap(), &r * &v(0));
        assert_eq!(diff(&e, &Atom::Coord(0)), r.clone());
        assert!(diff(&r, &Atom::Param(1)).is_zero());
        assert_eq!(diff(&r, &Atom::Param(0)), -&(&r * &r));
        // d/dp0 (p0/(1 + p0)) = r − p0 r²: checked numerically at p0 = 0.3 (1/1.69).
        let f = &p(0) * &r;
        let at = |a: &Atom| if *a == Atom::Param(0) { 0.3 } else { 0.0 };
        assert!((diff(&f, &Atom::Param(0)).eval(&at) - 1.0 / 1.69).abs() < 1e-15);
    }

    #[test]
    fn product_rule() {
        let f = &q(0) + &(&q(0) * &q(1));
        let g = Expr::sin(&q(0));
        let x = Atom::Coord(0);
        let lhs = diff(&(&f * &g), &x);
        let rhs = &(&diff(&f, &x) * &g) + &(&f * &diff(&g, &x));
        assert_eq!(lhs, rhs);
    }

    #[test]
    fn chain_rule_nested() {
        // d/dx cos(sin x) = -sin(sin x) cos x
        let x = Atom::Coord(0);
        let e = Expr::cos(&Expr::sin(&q(0)));
        let expect = -&(&Expr::sin(&Expr::sin(&q(0))) * &Expr::cos(&q(0)));
        assert_eq!(diff(&e, &x), expect);
    }

    #[test]
    fn partial_ignores_other_atoms() {
        let e = &(&p(0) * &v(0)) * &q(1);
        assert!(diff(&e, &Atom::Coord(0)).is_zero());
        assert_eq!(diff(&e, &Atom::Vel(0)), &p(0) * &q(1));
    }

    #[test]
    fn total_time_derivative_chain_rule() {
        // d/dt (x² sin(Ωt)) = 2x ẋ sin(Ωt) + x² Ω cos(Ωt)
        let w = Expr::atom(Atom::Spin);
        let t = Expr::atom(Atom::Time);
        let phase = &w * &t;
        let e = &(&q(0) * &q(0)) * &Expr::sin(&phase);
        let expect = &(&(&Expr::int(2) * &q(0)) * &(&v(0) * &Expr::sin(&phase)))
            + &(&(&q(0) * &q(0)) * &(&w * &Expr::cos(&phase)));
        assert_eq!(time_derivative(&e).unwrap(), expect);
        // d/dt ẋ = ẍ; accelerations cannot be differentiated.
        assert_eq!(time_derivative(&v(0)).unwrap(), Expr::atom(Atom::Acc(0)));
        assert!(time_derivative(&Expr::atom(Atom::Acc(0))).is_none());
        assert!(time_derivative(&p(0)).unwrap().is_zero());
    }
}
