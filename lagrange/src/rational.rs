//! Exact rational numbers: `i64` fractions, promoted to big integers only on overflow.
//!
//! The representation is canonical (lowest terms, positive denominator, the small form
//! whenever the value fits), so structural equality is numeric equality.

use std::cmp::Ordering;
use std::fmt;

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// An exact rational number.
///
/// ```
/// use rotorgen_lagrange::Rational;
/// let half = Rational::parse_decimal("0.5").unwrap();
/// assert_eq!(half.clone() + half, Rational::one());
/// assert_eq!(Rational::parse_decimal("1e-3").unwrap(), Rational::new(1, 1000));
/// ```
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Rational(Repr);

#[derive(Clone, PartialEq, Eq, Hash)]
enum Repr {
    Small(i64, i64),
    Big(Box<BigRational>),
}

fn gcd_i64(a: i64, b: i64) -> i64 {
    a.gcd(&b)
}

impl Rational {
    /// `num/den` in lowest terms. Panics never: `den == 0` gives zero (callers check).
    pub fn new(num: i128, den: i128) -> Self {
        match (i64::try_from(num), i64::try_from(den)) {
            (Ok(n), Ok(d)) => Self::from_parts(n, d).unwrap_or_else(Self::zero),
            _ if den == 0 => Self::zero(),
            _ => Self::from_big(BigRational::new(num.into(), den.into())),
        }
    }

    fn from_parts(num: i64, den: i64) -> Option<Self> {
        if den == 0 {
            return None;
        }
        if num == 0 {
            return Some(Self::zero());
        }
        let g = gcd_i64(num, den);
        let (mut n, mut d) = (num / g, den / g);
        if d < 0 {
            match (n.checked_neg(), d.checked_neg()) {
                (Some(a), Some(b)) => {
                    n = a;
                    d = b;
                }
                _ => return Some(Self::from_big(BigRational::new(n.into(), d.into()))),
            }
        }
        Some(Rational(Repr::Small(n, d)))
    }

    fn from_big(b: BigRational) -> Self {
        if let (Some(n), Some(d)) = (b.numer().to_i64(), b.denom().to_i64()) {
            return Rational(Repr::Small(n, d));
        }
        Rational(Repr::Big(Box::new(b)))
    }

    fn to_big(&self) -> BigRational {
        match &self.0 {
            Repr::Small(n, d) => BigRational::new_raw(BigInt::from(*n), BigInt::from(*d)),
            Repr::Big(b) => (**b).clone(),
        }
    }

    /// Zero.
    pub fn zero() -> Self {
        Rational(Repr::Small(0, 1))
    }

    /// One.
    pub fn one() -> Self {
        Rational(Repr::Small(1, 1))
    }

    /// An integer.
    pub fn int(n: i64) -> Self {
        Rational(Repr::Small(n, 1))
    }

    /// True for zero.
    pub fn is_zero(&self) -> bool {
        matches!(self.0, Repr::Small(0, _))
    }

    /// True for one.
    pub fn is_one(&self) -> bool {
        matches!(self.0, Repr::Small(1, 1))
    }

    /// True for a value below zero.
    pub fn is_negative(&self) -> bool {
        match &self.0 {
            Repr::Small(n, _) => *n < 0,
            Repr::Big(b) => b.is_negative(),
        }
    }

    /// True for an integer.
    pub fn is_integer(&self) -> bool {
        match &self.0 {
            Repr::Small(_, d) => *d == 1,
            Repr::Big(b) => b.is_integer(),
        }
    }

    /// The value as an `i32`, if it is an integer in range.
    pub fn to_i32(&self) -> Option<i32> {
        match &self.0 {
            Repr::Small(n, 1) => i32::try_from(*n).ok(),
            _ => None,
        }
    }

    /// The absolute value.
    pub fn abs(&self) -> Self {
        if self.is_negative() {
            -self.clone()
        } else {
            self.clone()
        }
    }

    /// The numerator and denominator as decimal strings.
    pub fn parts(&self) -> (String, String) {
        match &self.0 {
            Repr::Small(n, d) => (n.to_string(), d.to_string()),
            Repr::Big(b) => (b.numer().to_string(), b.denom().to_string()),
        }
    }

    /// The nearest `f64` (for emitted code and numeric checks).
    pub fn to_f64(&self) -> f64 {
        match &self.0 {
            Repr::Small(n, d) => *n as f64 / *d as f64,
            Repr::Big(b) => b.to_f64().unwrap_or(f64::NAN),
        }
    }

    /// The reciprocal, or `None` for zero.
    pub fn recip(&self) -> Option<Self> {
        match &self.0 {
            Repr::Small(0, _) => None,
            Repr::Small(n, d) => Self::from_parts(*d, *n),
            Repr::Big(b) => Some(Self::from_big(b.recip())),
        }
    }

    /// `self` to an integer power (negative powers of zero give `None`).
    pub fn pow(&self, exp: i32) -> Option<Self> {
        let base = if exp < 0 { self.recip()? } else { self.clone() };
        let mut result = Rational::one();
        for _ in 0..exp.unsigned_abs() {
            result = result * base.clone();
        }
        Some(result)
    }

    /// The greatest common divisor of two rationals: the largest positive `g` with
    /// `self/g` and `other/g` both integers (`gcd(a/b, c/d) = gcd(a, c)/lcm(b, d)`); zero
    /// when both are zero.
    pub fn gcd(&self, other: &Self) -> Self {
        let (a, b) = (self.to_big(), other.to_big());
        let num = a.numer().gcd(b.numer());
        let den = a.denom().lcm(b.denom());
        if num.is_zero() {
            return Self::zero();
        }
        Self::from_big(BigRational::new(num, den))
    }

    /// The quotient, or `None` when dividing by zero.
    pub fn checked_div(&self, other: &Self) -> Option<Self> {
        Some(self.clone() * other.recip()?)
    }

    /// Reads a decimal literal exactly: `3`, `0.5`, `2.`, `1e-3`, `6.02E23`, `1_000.0`, with
    /// an optional Rust type suffix (`f64`, `f32`, `i32`, ...).
    pub fn parse_decimal(text: &str) -> Option<Self> {
        let mut s: String = text.chars().filter(|c| *c != '_').collect();
        for suffix in [
            "f64", "f32", "i64", "i32", "u64", "u32", "i128", "u8", "usize", "isize",
        ] {
            if s.len() > suffix.len() && s.ends_with(suffix) {
                s.truncate(s.len() - suffix.len());
                break;
            }
        }
        let (mantissa, exponent) = match s.find(['e', 'E']) {
            Some(i) => (&s[..i], s[i + 1..].parse::<i32>().ok()?),
            None => (&s[..], 0),
        };
        let (int_part, frac_part) = match mantissa.find('.') {
            Some(i) => (&mantissa[..i], &mantissa[i + 1..]),
            None => (mantissa, ""),
        };
        if int_part.is_empty() && frac_part.is_empty() {
            return None;
        }
        if !int_part
            .chars()
            .chain(frac_part.chars())
            .all(|c| c.is_ascii_digit())
        {
            return None;
        }
        if exponent == 0 && int_part.len() + frac_part.len() <= 18 {
            let digits_only = |t: &str| {
                if t.is_empty() {
                    Some(0)
                } else {
                    t.parse::<i64>().ok()
                }
            };
            let (i, f) = (digits_only(int_part)?, digits_only(frac_part)?);
            let scale = 10i64.pow(frac_part.len() as u32);
            return Self::from_parts(i * scale + f, scale);
        }
        let digits = format!("{int_part}{frac_part}");
        let n: BigInt = digits.parse().ok()?;
        let scale = exponent.checked_sub(i32::try_from(frac_part.len()).ok()?)?;
        if scale.unsigned_abs() > 4000 {
            return None;
        }
        let ten = BigInt::from(10);
        let value = if scale >= 0 {
            BigRational::from_integer(n * num_traits::pow(ten, scale as usize))
        } else {
            BigRational::new(n, num_traits::pow(ten, scale.unsigned_abs() as usize))
        };
        Some(Self::from_big(value))
    }
}

impl Default for Rational {
    fn default() -> Self {
        Self::zero()
    }
}

impl From<i64> for Rational {
    fn from(n: i64) -> Self {
        Rational::int(n)
    }
}

impl std::ops::Add for Rational {
    type Output = Rational;
    fn add(self, rhs: Rational) -> Rational {
        if let (Repr::Small(a, b), Repr::Small(c, d)) = (&self.0, &rhs.0) {
            if *b == 1 && *d == 1 {
                if let Some(n) = a.checked_add(*c) {
                    return Rational(Repr::Small(n, 1));
                }
            } else if b == d {
                if let Some(n) = a.checked_add(*c) {
                    return Rational::from_parts(n, *b).unwrap_or_default();
                }
            } else if let (Some(ad), Some(cb), Some(bd)) =
                (a.checked_mul(*d), c.checked_mul(*b), b.checked_mul(*d))
                && let Some(n) = ad.checked_add(cb)
            {
                return Rational::from_parts(n, bd).unwrap_or_default();
            }
        }
        Rational::from_big(self.to_big() + rhs.to_big())
    }
}

impl std::ops::Sub for Rational {
    type Output = Rational;
    fn sub(self, rhs: Rational) -> Rational {
        self + (-rhs)
    }
}

impl std::ops::Mul for Rational {
    type Output = Rational;
    fn mul(self, rhs: Rational) -> Rational {
        if let (Repr::Small(a, b), Repr::Small(c, d)) = (&self.0, &rhs.0) {
            if *a == 0 || *c == 0 {
                return Rational::zero();
            }
            if *b == 1
                && *d == 1
                && let Some(n) = a.checked_mul(*c)
            {
                return Rational(Repr::Small(n, 1));
            }
            // Cross-reduce first to keep the numbers small.
            let g1 = gcd_i64(*a, *d);
            let g2 = gcd_i64(*c, *b);
            if let (Some(n), Some(m)) = ((a / g1).checked_mul(c / g2), (b / g2).checked_mul(d / g1))
            {
                return Rational(Repr::Small(n, m));
            }
        }
        Rational::from_big(self.to_big() * rhs.to_big())
    }
}

impl std::ops::Neg for Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        match self.0 {
            Repr::Small(n, d) => match n.checked_neg() {
                Some(m) => Rational(Repr::Small(m, d)),
                None => Rational::from_big(-BigRational::new_raw(n.into(), d.into())),
            },
            Repr::Big(b) => Rational::from_big(-*b),
        }
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Rational {
    fn cmp(&self, other: &Self) -> Ordering {
        if let (Repr::Small(a, b), Repr::Small(c, d)) = (&self.0, &other.0)
            && let (Some(x), Some(y)) = (a.checked_mul(*d), c.checked_mul(*b))
        {
            return x.cmp(&y);
        }
        self.to_big().cmp(&other.to_big())
    }
}

impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (n, d) = self.parts();
        if d == "1" {
            write!(f, "{n}")
        } else {
            write!(f, "{n}/{d}")
        }
    }
}

impl fmt::Debug for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl One for Rational {
    fn one() -> Self {
        Rational::one()
    }
}

impl Zero for Rational {
    fn zero() -> Self {
        Rational::zero()
    }
    fn is_zero(&self) -> bool {
        Rational::is_zero(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gcd_of_fractions() {
        // gcd(4/3, 6/5) = gcd(4, 6)/lcm(3, 5) = 2/15, and both quotients are integers.
        let g = Rational::new(4, 3).gcd(&Rational::new(6, 5));
        assert_eq!(g, Rational::new(2, 15));
        assert!((Rational::new(4, 3).checked_div(&g).unwrap()).is_integer());
        assert_eq!(
            Rational::new(-6, 1).gcd(&Rational::int(4)),
            Rational::int(2)
        );
        assert_eq!(
            Rational::zero().gcd(&Rational::new(3, 7)),
            Rational::new(3, 7)
        );
        assert_eq!(Rational::zero().gcd(&Rational::zero()), Rational::zero());
    }

    #[test]
    fn lowest_terms_and_sign() {
        assert_eq!(Rational::new(2, -4), Rational::new(-1, 2));
        assert_eq!(Rational::new(6, 3), Rational::int(2));
        assert_eq!(Rational::new(0, -5), Rational::zero());
    }

    #[test]
    fn decimal_literals_are_exact() {
        assert_eq!(
            Rational::parse_decimal("0.1").unwrap(),
            Rational::new(1, 10)
        );
        assert_eq!(Rational::parse_decimal("2.").unwrap(), Rational::int(2));
        assert_eq!(
            Rational::parse_decimal("1_000.0_f64").unwrap(),
            Rational::int(1000)
        );
        assert_eq!(
            Rational::parse_decimal("2.5e2").unwrap(),
            Rational::int(250)
        );
        assert_eq!(
            Rational::parse_decimal("3E-2").unwrap(),
            Rational::new(3, 100)
        );
        assert!(Rational::parse_decimal("abc").is_none());
        assert!(Rational::parse_decimal(".").is_none());
    }

    #[test]
    fn overflow_promotes_and_demotes() {
        let big = Rational::int(i64::MAX) * Rational::int(i64::MAX) * Rational::int(i64::MAX);
        assert!(matches!(
            (Rational::int(i64::MAX) + Rational::int(1)).0,
            Repr::Big(_)
        ));
        assert!(matches!(big.0, Repr::Big(_)));
        let back = big.clone() * big.recip().unwrap();
        assert_eq!(back, Rational::one());
        assert!(matches!(back.0, Repr::Small(1, 1)));
        let sum = big.clone() - big;
        assert!(sum.is_zero());
    }

    #[test]
    fn arithmetic() {
        let a = Rational::new(1, 3);
        let b = Rational::new(1, 6);
        assert_eq!(a.clone() + b.clone(), Rational::new(1, 2));
        assert_eq!(a.clone() - b.clone(), Rational::new(1, 6));
        assert_eq!(a.clone() * b.clone(), Rational::new(1, 18));
        assert_eq!(a.checked_div(&b).unwrap(), Rational::int(2));
        assert_eq!(a.pow(-2).unwrap(), Rational::int(9));
        assert!(Rational::zero().recip().is_none());
        assert!(Rational::new(-1, 2) < Rational::new(1, 3));
    }
}
