//! Taylor expansion about the equilibrium `q = q̇ = q̈ = 0`, truncated by total degree in the
//! small quantities.
//!
//! Every `sin`/`cos` atom whose argument depends on a coordinate is expanded: with the
//! argument split as `u = u₀ + u₁` (`u₀` free of small quantities, `u₁` the rest),
//! `sin u = sin u₀ · C(u₁) + cos u₀ · S(u₁)` and `cos u = cos u₀ · C(u₁) − sin u₀ · S(u₁)`,
//! where `S` and `C` are the sine and cosine series truncated at the requested degree. So
//! `sin(Ωt + θ)` keeps `sin Ωt` and `cos Ωt` exact (Ωt is not small) while `θ` is expanded.
//! Products are truncated as they are formed.
//!
//! ```
//! use rotorgen_lagrange::{series::expand, Atom, Expr};
//! let x = Expr::atom(Atom::Coord(0));
//! // cos x ≈ 1 − x²/2 to second order
//! let c = expand(&Expr::cos(&x), 2).unwrap();
//! assert_eq!(c, &Expr::one() - &(&(&x * &x) * &Expr::constant(rotorgen_lagrange::Rational::new(1, 2))));
//! ```

use rustc_hash::FxHashMap as HashMap;

use crate::error::ErrorKind;
use crate::expr::{Atom, Expr, Monomial};
use crate::rational::Rational;

/// Expands `e` about the equilibrium and drops every monomial whose total degree in
/// q, q̇, q̈ exceeds `max_degree`.
///
/// Fails with [`ErrorKind::NonAnalytic`] for a negative power of a small quantity or of a
/// function of one (no Taylor expansion exists at 0).
pub fn expand(e: &Expr, max_degree: i32) -> Result<Expr, ErrorKind> {
    Expander::default().expand(e, max_degree)
}

/// Drops the monomials of `e` whose degree in the small quantities exceeds `max_degree`
/// (without expanding functions).
pub fn truncate(e: &Expr, max_degree: i32) -> Expr {
    e.filter(|m, _| m.small_degree() <= max_degree)
}

/// The product of `a` and `b`, keeping only monomials of small degree `≤ max_degree`.
/// Both factors must already be expanded (no small quantities inside functions).
pub fn mul_truncated(a: &Expr, b: &Expr, max_degree: i32) -> Expr {
    let db: Vec<i32> = b.terms().iter().map(|(m, _)| m.small_degree()).collect();
    let mut out = Vec::new();
    for (m1, c1) in a.terms() {
        let d1 = m1.small_degree();
        if d1 > max_degree {
            continue;
        }
        for ((m2, c2), d2) in b.terms().iter().zip(&db) {
            if d1 + d2 <= max_degree {
                out.push((m1.mul(m2), c1.clone() * c2.clone()));
            }
        }
    }
    Expr::from_terms(out)
}

/// Expansion with a cache of the series of each function atom.
#[derive(Default)]
pub struct Expander {
    cache: HashMap<(Atom, i32), Expr>,
}

impl Expander {
    /// See [`expand`].
    pub fn expand(&mut self, e: &Expr, max_degree: i32) -> Result<Expr, ErrorKind> {
        let mut plain_terms = Vec::new();
        let mut sum = Expr::zero();
        for (mono, coef) in e.terms() {
            let mut plain = Vec::new();
            let mut functions = Vec::new();
            for (a, exp) in mono.factors() {
                let small_inside = a.is_function() && a.depends_on_any(&Atom::is_small);
                if (small_inside || a.is_small()) && *exp < 0 {
                    return Err(ErrorKind::NonAnalytic {
                        what: format!("{a:?}"),
                    });
                }
                if small_inside {
                    functions.push((a, *exp));
                } else {
                    plain.push((a.clone(), *exp));
                }
            }
            let plain = Monomial::from_factors(plain);
            let d0 = plain.small_degree();
            if d0 > max_degree {
                continue;
            }
            if functions.is_empty() {
                plain_terms.push((plain, coef.clone()));
                continue;
            }
            let budget = max_degree - d0;
            let mut product = Expr::term(plain, coef.clone());
            for (a, exp) in functions {
                let series = self.series(a, budget)?;
                for _ in 0..exp {
                    product = mul_truncated(&product, &series, max_degree);
                }
            }
            sum.add_assign(&product);
        }
        Ok(&Expr::from_terms(plain_terms) + &sum)
    }

    /// The series of one function atom to degree `d`.
    fn series(&mut self, a: &Atom, d: i32) -> Result<Expr, ErrorKind> {
        let key = (a.clone(), d);
        if let Some(s) = self.cache.get(&key) {
            return Ok(s.clone());
        }
        let (u, is_sin) = match a {
            Atom::Sin(u) => (u, true),
            Atom::Cos(u) => (u, false),
            _ => return Ok(Expr::atom(a.clone())),
        };
        let u = self.expand(u, d)?;
        let u0 = u.filter(|m, _| m.small_degree() == 0);
        let u1 = u.filter(|m, _| m.small_degree() > 0);
        let (s_series, c_series) = sin_cos_series(&u1, d);
        let (s0, c0) = (Expr::sin(&u0), Expr::cos(&u0));
        let result = if is_sin {
            &mul_truncated(&s0, &c_series, d) + &mul_truncated(&c0, &s_series, d)
        } else {
            &mul_truncated(&c0, &c_series, d) - &mul_truncated(&s0, &s_series, d)
        };
        self.cache.insert(key, result.clone());
        Ok(result)
    }
}

/// `S(u) = u − u³/3! + …` and `C(u) = 1 − u²/2! + …` truncated at degree `d`, for `u` of
/// small degree at least 1.
fn sin_cos_series(u: &Expr, d: i32) -> (Expr, Expr) {
    let mut s = Expr::zero();
    let mut c = Expr::one();
    let mut power = Expr::one();
    let mut factorial = Rational::one();
    let mut k: i64 = 0;
    loop {
        k += 1;
        if k > i64::from(d.max(0)) {
            break;
        }
        power = mul_truncated(&power, u, d);
        if power.is_zero() {
            break;
        }
        factorial = factorial * Rational::int(k);
        let Some(inv) = factorial.recip() else { break };
        let sign = if (k / 2) % 2 == 0 {
            Rational::one()
        } else {
            -Rational::one()
        };
        let term = power.scale(&(sign * inv));
        if k % 2 == 1 {
            s.add_assign(&term);
        } else {
            c.add_assign(&term);
        }
    }
    (s, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(i: u32) -> Expr {
        Expr::atom(Atom::Coord(i))
    }
    fn r(n: i128, d: i128) -> Expr {
        Expr::constant(Rational::new(n, d))
    }

    #[test]
    fn sine_series_to_fifth_order() {
        let x = q(0);
        let s = expand(&Expr::sin(&x), 5).unwrap();
        let expect = &(&x - &(&x.pow_u(3) * &r(1, 6))) + &(&x.pow_u(5) * &r(1, 120));
        assert_eq!(s, expect);
    }

    #[test]
    fn cosine_series_to_fourth_order() {
        let x = q(0);
        let c = expand(&Expr::cos(&x), 4).unwrap();
        let expect = &(&Expr::one() - &(&x.pow_u(2) * &r(1, 2))) + &(&x.pow_u(4) * &r(1, 24));
        assert_eq!(c, expect);
    }

    #[test]
    fn truncation_by_total_degree() {
        let x = q(0);
        let y = Expr::atom(Atom::Vel(1));
        let e = &(&(&x * &y) + &(&x * &(&x * &y))) + &x;
        assert_eq!(truncate(&e, 2), &(&x * &y) + &x);
        assert_eq!(truncate(&e, 0), Expr::zero());
    }

    #[test]
    fn addition_formula_keeps_large_angle_exact() {
        // sin(Ωt + x) ≈ sin Ωt + x cos Ωt to first order
        let wt = &Expr::atom(Atom::Spin) * &Expr::atom(Atom::Time);
        let x = q(0);
        let e = expand(&Expr::sin(&(&wt + &x)), 1).unwrap();
        assert_eq!(e, &Expr::sin(&wt) + &(&x * &Expr::cos(&wt)));
        // cos(Ωt − x) ≈ cos Ωt + x sin Ωt
        let e = expand(&Expr::cos(&(&wt - &x)), 1).unwrap();
        assert_eq!(e, &Expr::cos(&wt) + &(&x * &Expr::sin(&wt)));
    }

    #[test]
    fn products_with_velocities() {
        // θ̇² cos²θ ≈ θ̇² at second order; θ̇ sin θ ≈ θ̇ θ
        let th = q(0);
        let w = Expr::atom(Atom::Vel(0));
        let e = &(&w * &w) * &Expr::cos(&th).pow_u(2);
        assert_eq!(expand(&e, 2).unwrap(), &w * &w);
        let e = &w * &Expr::sin(&th);
        assert_eq!(expand(&e, 2).unwrap(), &w * &th);
    }

    #[test]
    fn nested_functions() {
        // sin(sin x) ≈ x − x³/3 to third order
        let x = q(0);
        let e = expand(&Expr::sin(&Expr::sin(&x)), 3).unwrap();
        assert_eq!(e, &x - &(&x.pow_u(3) * &r(1, 3)));
    }

    #[test]
    fn negative_power_of_coordinate_is_not_analytic() {
        let e = Expr::term(Monomial::power(Atom::Coord(0), -1), Rational::one());
        assert!(matches!(expand(&e, 2), Err(ErrorKind::NonAnalytic { .. })));
    }
}
