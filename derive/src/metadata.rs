//! The metadata items `description = "..."`, `speed_range_rpm = (lo, hi)` and
//! `operating_range_rpm = (lo, hi)`: checked values for the generated `ModelInfo` methods.

use rotorgen_lagrange::codegen::{Metadata, range_problem};
use syn::{Expr, Ident, Lit, UnOp};

use crate::symbol;

/// Records one metadata item in `meta`; a bad or repeated value is a spanned error.
pub fn record(meta: &mut Metadata, key: &Ident, value: &Expr, errors: &mut Vec<syn::Error>) {
    let twice = || syn::Error::new(key.span(), format!("`{key}` is declared twice"));
    if key == symbol::DESCRIPTION {
        match value {
            Expr::Lit(l) if matches!(&l.lit, Lit::Str(_)) => {
                if meta.description.is_some() {
                    return errors.push(twice());
                }
                if let Lit::Str(s) = &l.lit {
                    meta.description = Some(s.value());
                }
            }
            _ => errors.push(syn::Error::new_spanned(
                value,
                "expected a string: `description = \"...\"`",
            )),
        }
        return;
    }
    let slot = if key == symbol::SPEED_RANGE_RPM {
        &mut meta.speed_range_rpm
    } else {
        &mut meta.operating_range_rpm
    };
    if slot.is_some() {
        return errors.push(twice());
    }
    match range(key, value) {
        Ok(r) => *slot = Some(r),
        Err(e) => errors.push(e),
    }
}

/// `(lo, hi)`: two numbers in rpm, `0 ≤ lo < hi`.
fn range(key: &Ident, value: &Expr) -> syn::Result<(f64, f64)> {
    let expected = || {
        syn::Error::new_spanned(
            value,
            format!("expected two speeds in rpm: `{key} = (lo, hi)`, such as `{key} = (0, 30000)`"),
        )
    };
    let Expr::Tuple(t) = value else {
        return Err(expected());
    };
    if t.elems.len() != 2 {
        return Err(expected());
    }
    let lo = number(&t.elems[0]).ok_or_else(expected)?;
    let hi = number(&t.elems[1]).ok_or_else(expected)?;
    if let Some(problem) = range_problem(lo, hi) {
        return Err(syn::Error::new_spanned(
            value,
            format!("`{key} = ({lo}, {hi})`: {problem}"),
        ));
    }
    Ok((lo, hi))
}

/// A numeric literal, possibly negated (so that a negative speed gets its own message).
fn number(e: &Expr) -> Option<f64> {
    match e {
        Expr::Lit(l) => match &l.lit {
            Lit::Int(i) if i.suffix().is_empty() => i.base10_digits().parse().ok(),
            Lit::Float(f) if f.suffix().is_empty() => f.base10_digits().parse().ok(),
            _ => None,
        },
        Expr::Unary(u) if matches!(u.op, UnOp::Neg(_)) => number(&u.expr).map(|x| -x),
        _ => None,
    }
}
