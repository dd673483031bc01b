//! Algebraic laws of the canonical form and the calculus, on random expressions (proptest).

use proptest::prelude::*;
use rotorgen_lagrange::calculus::{diff, time_derivative};
use rotorgen_lagrange::series::{expand, mul_truncated};
use rotorgen_lagrange::{Atom, Expr, Rational};

fn leaf() -> impl Strategy<Value = Expr> {
    prop_oneof![
        (0u32..3).prop_map(|i| Expr::atom(Atom::Coord(i))),
        (0u32..2).prop_map(|i| Expr::atom(Atom::Vel(i))),
        (0u32..3).prop_map(|i| Expr::atom(Atom::Param(i))),
        Just(Expr::atom(Atom::Spin)),
        Just(Expr::atom(Atom::Time)),
        (-4i64..5, 1i64..4).prop_map(|(n, d)| Expr::constant(Rational::new(n.into(), d.into()))),
    ]
}

fn expr() -> impl Strategy<Value = Expr> {
    leaf().prop_recursive(3, 24, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| &a + &b),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| &a - &b),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| &a * &b),
            inner.clone().prop_map(|a| Expr::sin(&a)),
            inner.prop_map(|a| Expr::cos(&a)),
        ]
    })
}

/// A small polynomial in the coordinates only (for Taylor checks).
fn small_expr() -> impl Strategy<Value = Expr> {
    let leaf = prop_oneof![
        (0u32..2).prop_map(|i| Expr::atom(Atom::Coord(i))),
        Just(Expr::atom(Atom::Param(0))),
        (-3i64..4).prop_map(Expr::int),
    ];
    leaf.prop_recursive(3, 16, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| &a + &b),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| &a * &b),
            inner.clone().prop_map(|a| Expr::sin(&a)),
            inner.prop_map(|a| Expr::cos(&a)),
        ]
    })
}

/// A polynomial of parameters (possibly with negative powers) with at least two terms.
fn param_sum() -> impl Strategy<Value = Expr> {
    let term = (0u32..3, -2i32..3, 1i64..5, any::<bool>()).prop_map(|(i, e, c, neg)| {
        let m = rotorgen_lagrange::Monomial::power(Atom::Param(i), e);
        Expr::term(m, Rational::int(if neg { -c } else { c }))
    });
    proptest::collection::vec(term, 2..5)
        .prop_map(|ts| ts.iter().fold(Expr::zero(), |a, t| &a + t))
        .prop_filter("a sum", |e| e.len() >= 2)
}

fn value(a: &Atom) -> f64 {
    match a {
        Atom::Coord(i) => 0.3 + 0.17 * f64::from(*i),
        Atom::Vel(i) => -0.4 + 0.23 * f64::from(*i),
        Atom::Acc(i) => 0.11 * f64::from(*i + 1),
        Atom::Param(i) => 1.3 + 0.5 * f64::from(*i),
        Atom::Spin => 0.7,
        Atom::Time => 0.45,
        Atom::Var(_) => 0.8,
        Atom::Sin(_) | Atom::Cos(_) | Atom::Recip(_) => f64::NAN,
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn canonical_form_is_idempotent(e in expr()) {
        prop_assert_eq!(Expr::from_terms(e.terms().to_vec()), e.clone());
        prop_assert_eq!(&e + &Expr::zero(), e.clone());
        prop_assert_eq!(&e * &Expr::one(), e);
    }

    #[test]
    fn canonical_form_is_order_independent(e in expr(), seed in any::<u64>()) {
        let mut terms = e.terms().to_vec();
        // A deterministic shuffle.
        let mut s = seed;
        for i in (1..terms.len()).rev() {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            terms.swap(i, (s >> 33) as usize % (i + 1));
        }
        let mut sum = Expr::zero();
        for (m, c) in terms {
            sum = &sum + &Expr::term(m, c);
        }
        prop_assert_eq!(sum, e);
    }

    #[test]
    fn ring_laws(a in expr(), b in expr(), c in expr()) {
        prop_assert_eq!(&a + &b, &b + &a);
        prop_assert_eq!(&a * &b, &b * &a);
        prop_assert_eq!(&(&a + &b) + &c, &a + &(&b + &c));
        prop_assert_eq!(&(&a * &b) * &c, &a * &(&b * &c));
        prop_assert_eq!(&a * &(&b + &c), &(&a * &b) + &(&a * &c));
        prop_assert!((&a - &a).is_zero());
    }

    #[test]
    fn canonical_form_agrees_with_numeric_evaluation(a in expr(), b in expr()) {
        let (va, vb) = (a.eval(&value), b.eval(&value));
        prop_assert!(close((&a * &b).eval(&value), va * vb));
        prop_assert!(close((&a + &b).eval(&value), va + vb));
        prop_assert!(close(Expr::sin(&a).eval(&value), va.sin()));
    }

    #[test]
    fn pythagorean_identity(u in expr()) {
        let (s, c) = (Expr::sin(&u), Expr::cos(&u));
        prop_assert_eq!(&(&s * &s) + &(&c * &c), Expr::one());
    }

    #[test]
    fn product_rule(f in expr(), g in expr(), i in 0u32..3) {
        let x = Atom::Coord(i);
        let lhs = diff(&(&f * &g), &x);
        let rhs = &(&diff(&f, &x) * &g) + &(&f * &diff(&g, &x));
        prop_assert_eq!(lhs, rhs);
    }

    #[test]
    fn chain_rule(f in expr(), i in 0u32..2) {
        let x = Atom::Vel(i);
        prop_assert_eq!(diff(&Expr::sin(&f), &x), &Expr::cos(&f) * &diff(&f, &x));
        prop_assert_eq!(diff(&Expr::cos(&f), &x), -&(&Expr::sin(&f) * &diff(&f, &x)));
    }

    #[test]
    fn derivative_matches_finite_difference(f in expr()) {
        // ∂f/∂q0 against a central difference of the numeric evaluation.
        let h = 1e-5;
        let shifted = |d: f64| f.eval(&|a: &Atom| if *a == Atom::Coord(0) { value(a) + d } else { value(a) });
        let fd = (shifted(h) - shifted(-h)) / (2.0 * h);
        let exact = diff(&f, &Atom::Coord(0)).eval(&value);
        prop_assert!((fd - exact).abs() <= 1e-4 * (1.0 + exact.abs()), "fd {} exact {}", fd, exact);
    }

    #[test]
    fn time_derivative_is_a_derivation(f in expr(), g in expr()) {
        let (df, dg) = (time_derivative(&f).unwrap(), time_derivative(&g).unwrap());
        prop_assert_eq!(time_derivative(&(&f * &g)).unwrap(), &(&df * &g) + &(&f * &dg));
        prop_assert_eq!(time_derivative(&(&f + &g)).unwrap(), &df + &dg);
    }

    #[test]
    fn taylor_expansion_is_multiplicative(f in small_expr(), g in small_expr(), d in 0i32..4) {
        let lhs = expand(&(&f * &g), d).unwrap();
        let rhs = mul_truncated(&expand(&f, d).unwrap(), &expand(&g, d).unwrap(), d);
        prop_assert_eq!(lhs, rhs);
    }

    #[test]
    fn taylor_expansion_is_accurate_near_zero(f in small_expr()) {
        // The degree-3 expansion differs from f by O(ε⁴) at q = ε·(1, 1).
        let e3 = expand(&f, 3).unwrap();
        let at = |eps: f64| move |a: &Atom| match a { Atom::Coord(_) => eps, _ => value(a) };
        {
            let eps = 1e-2f64;
            let err = (f.eval(&at(eps)) - e3.eval(&at(eps))).abs();
            let scale = 1.0 + f.eval(&at(eps)).abs();
            prop_assert!(err <= 1e3 * eps.powi(4) * scale, "err {}", err);
        }
    }

    #[test]
    fn reciprocal_of_a_sum_is_its_inverse_and_scale_invariant(p in param_sum(), n in 1i64..7, d in 1i64..5) {
        let r = p.recip().unwrap();
        prop_assert!(close(r.eval(&value) * p.eval(&value), 1.0));
        // 1/(c p) = (1/c)(1/p): the rational content is pulled out, the atom is shared.
        let c = Rational::new(n.into(), d.into());
        let inv_c = c.recip().unwrap();
        prop_assert_eq!(p.scale(&c).recip().unwrap(), r.scale(&inv_c));
        prop_assert_eq!(p.scale(&-c).recip().unwrap(), r.scale(&-inv_c));
        prop_assert_eq!(r.recip().unwrap(), p);
    }
}
