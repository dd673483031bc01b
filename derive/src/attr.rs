//! The items of `#[rotorgen(...)]` attributes, parsed into typed values.
//!
//! An attribute holds comma-separated items. A malformed item is reported and skipped (up to
//! the next top-level comma) so the items after it are still read and checked.

use proc_macro2::Span;
use syn::ext::IdentExt;
use syn::parse::ParseStream;
use syn::punctuated::Punctuated;
use syn::{Attribute, Expr, Ident, Token, bracketed, parenthesized};

use crate::symbol::{self, Symbol};

/// One item of a struct-level `#[rotorgen(...)]`.
pub enum Item {
    /// `coordinates = [q1, q2, ...]`, `variables = [z, ...]` or `angles = [q, ...]`.
    List {
        /// `coordinates`, `variables` or `angles`.
        key: Ident,
        /// The names, in order.
        names: Vec<Ident>,
    },
    /// `spin = omega` or `time = t`.
    Name {
        /// `spin` or `time`.
        key: Ident,
        /// The name.
        name: Ident,
    },
    /// `kinetic = expr` or `potential = expr`.
    Energy {
        /// `kinetic` or `potential`.
        key: Ident,
        /// The energy term.
        value: Expr,
    },
    /// `force(q) = expr`.
    Force {
        /// The coordinate.
        coordinate: Ident,
        /// The generalized force.
        value: Expr,
    },
    /// `bearing(x, y, field)` or `seal(x, y, field)`.
    Bearing {
        /// `bearing` or `seal`.
        key: Ident,
        /// The x coordinate.
        x: Ident,
        /// The y coordinate.
        y: Ident,
        /// The `Bearing` field.
        field: Ident,
        /// From the key to the closing parenthesis.
        span: (Span, Span),
    },
    /// `gyroscopic(theta_x, theta_y, ip)`.
    Gyroscopic {
        /// Tilt about x.
        theta_x: Ident,
        /// Tilt about y.
        theta_y: Ident,
        /// The polar moment of inertia.
        polar: Expr,
        /// From the key to the closing parenthesis.
        span: (Span, Span),
    },
    /// `define(name = expr)`.
    Define {
        /// The name bound.
        name: Ident,
        /// Its value.
        value: Expr,
    },
    /// `equation(q) = lhs => rhs`.
    Equation {
        /// The coordinate.
        coordinate: Ident,
        /// The inertia side.
        lhs: Expr,
        /// The forces.
        rhs: Expr,
    },
    /// `description = "..."`, `speed_range_rpm = (lo, hi)` or `operating_range_rpm = (lo, hi)`:
    /// metadata, checked when the model is built.
    Metadata {
        /// The key.
        key: Ident,
        /// The value as written.
        value: Expr,
    },
    /// `crate = path`.
    Crate {
        /// The `crate` key.
        key: Ident,
        /// The path of the runtime crate.
        path: syn::Path,
    },
}

/// True for a `#[rotorgen(...)]` attribute.
pub fn is_ours(attr: &Attribute) -> bool {
    attr.path().is_ident(symbol::ROTORGEN.0)
}

/// Parses every item of one struct-level attribute; malformed items become errors.
pub fn struct_items(attr: &Attribute, errors: &mut Vec<syn::Error>) -> Vec<Item> {
    parse_list(attr, errors, struct_item)
}

/// Parses the `params(a, b, ...)` items of one field-level attribute.
pub fn field_params(attr: &Attribute, errors: &mut Vec<syn::Error>) -> Vec<Vec<Ident>> {
    parse_list(attr, errors, |input| {
        let key = input.call(Ident::parse_any)?;
        if key != symbol::PARAMS {
            return Err(unknown_key(&key, "on a field", &symbol::FIELD_KEYS));
        }
        let content;
        parenthesized!(content in input);
        let names = Punctuated::<Ident, Token![,]>::parse_terminated(&content)?;
        Ok(names.into_iter().collect())
    })
}

fn parse_list<T>(
    attr: &Attribute,
    errors: &mut Vec<syn::Error>,
    item: impl Fn(ParseStream) -> syn::Result<T>,
) -> Vec<T> {
    let parser = |input: ParseStream| -> syn::Result<(Vec<T>, Vec<syn::Error>)> {
        let mut items = Vec::new();
        let mut errs = Vec::new();
        while !input.is_empty() {
            match item(input) {
                Ok(it) => {
                    items.push(it);
                    if !input.is_empty() && !input.peek(Token![,]) {
                        errs.push(input.error("expected `,` between items"));
                        skip_item(input)?;
                    }
                }
                Err(e) => {
                    errs.push(e);
                    skip_item(input)?;
                }
            }
            if input.peek(Token![,]) {
                input.parse::<Token![,]>()?;
            }
        }
        Ok((items, errs))
    };
    match attr.parse_args_with(parser) {
        Ok((items, errs)) => {
            errors.extend(errs);
            items
        }
        Err(e) => {
            errors.push(e);
            Vec::new()
        }
    }
}

/// Skips tokens up to (not including) the next top-level comma.
fn skip_item(input: ParseStream) -> syn::Result<()> {
    input.step(|cursor| {
        let mut rest = *cursor;
        while let Some((tt, next)) = rest.token_tree() {
            if let proc_macro2::TokenTree::Punct(p) = &tt
                && p.as_char() == ','
            {
                return Ok(((), rest));
            }
            rest = next;
        }
        Ok(((), rest))
    })
}

fn unknown_key(key: &Ident, place: &str, keys: &[(Symbol, &str)]) -> syn::Error {
    syn::Error::new(
        key.span(),
        format!(
            "unknown key `{key}` in `#[rotorgen(...)]` {place}; expected one of: {}",
            symbol::accepted(keys)
        ),
    )
}

fn struct_item(input: ParseStream) -> syn::Result<Item> {
    let key = input.call(Ident::parse_any)?;
    let k = &key;
    if k == symbol::COORDINATES || k == symbol::VARIABLES || k == symbol::ANGLES {
        input.parse::<Token![=]>()?;
        let content;
        bracketed!(content in input);
        let names = Punctuated::<Ident, Token![,]>::parse_terminated(&content)?;
        Ok(Item::List {
            key,
            names: names.into_iter().collect(),
        })
    } else if k == symbol::SPIN || k == symbol::TIME {
        input.parse::<Token![=]>()?;
        let name: Ident = input.parse()?;
        Ok(Item::Name { key, name })
    } else if k == symbol::KINETIC || k == symbol::POTENTIAL {
        input.parse::<Token![=]>()?;
        let value: Expr = input.parse()?;
        Ok(Item::Energy { key, value })
    } else if k == symbol::FORCE {
        force_item(input)
    } else if k == symbol::BEARING || k == symbol::SEAL {
        let content;
        let paren = parenthesized!(content in input);
        let (x, y, field) = three(&content, &format!("{key}(x, y, field)"), |c| c.parse())?;
        let span = (key.span(), paren.span.close());
        Ok(Item::Bearing {
            key,
            x,
            y,
            field,
            span,
        })
    } else if k == symbol::GYROSCOPIC {
        let content;
        let paren = parenthesized!(content in input);
        let (theta_x, theta_y, polar) = three(
            &content,
            "gyroscopic(theta_x, theta_y, polar_inertia)",
            |c| c.parse(),
        )?;
        Ok(Item::Gyroscopic {
            theta_x,
            theta_y,
            polar,
            span: (key.span(), paren.span.close()),
        })
    } else if k == symbol::DEFINE {
        define_item(input)
    } else if k == symbol::EQUATION {
        equation_item(input)
    } else if k == symbol::DESCRIPTION
        || k == symbol::SPEED_RANGE_RPM
        || k == symbol::OPERATING_RANGE_RPM
    {
        input.parse::<Token![=]>()?;
        let value: Expr = input.parse()?;
        Ok(Item::Metadata { key, value })
    } else if k == symbol::CRATE {
        input.parse::<Token![=]>()?;
        let path = input.call(syn::Path::parse_mod_style)?;
        Ok(Item::Crate { key, path })
    } else {
        Err(unknown_key(&key, "on a model", &symbol::STRUCT_KEYS))
    }
}

/// `force(q) = expr`, after the key.
fn force_item(input: ParseStream) -> syn::Result<Item> {
    let content;
    parenthesized!(content in input);
    let coordinate: Ident = content.parse()?;
    let _ = content.parse::<Option<Token![,]>>()?;
    if !content.is_empty() {
        return Err(content.error("expected one coordinate: `force(q) = expr`"));
    }
    input.parse::<Token![=]>()?;
    let value: Expr = input.parse()?;
    Ok(Item::Force { coordinate, value })
}

/// `define(name = expr)`, after the key.
fn define_item(input: ParseStream) -> syn::Result<Item> {
    let content;
    parenthesized!(content in input);
    let name: Ident = content.parse()?;
    content.parse::<Token![=]>()?;
    let value: Expr = content.parse()?;
    let _ = content.parse::<Option<Token![,]>>()?;
    if !content.is_empty() {
        return Err(content.error("expected one definition: `define(name = expr)`"));
    }
    Ok(Item::Define { name, value })
}

/// `equation(q) = lhs => rhs`, after the key.
fn equation_item(input: ParseStream) -> syn::Result<Item> {
    let content;
    parenthesized!(content in input);
    let coordinate: Ident = content.parse()?;
    if !content.is_empty() {
        return Err(content.error("expected one coordinate: `equation(q) = lhs => rhs`"));
    }
    input.parse::<Token![=]>()?;
    let lhs: Expr = input.parse()?;
    if !input.peek(Token![=>]) {
        return Err(input.error("expected `=>` between the two sides: `equation(q) = lhs => rhs`"));
    }
    input.parse::<Token![=>]>()?;
    let rhs: Expr = input.parse()?;
    Ok(Item::Equation {
        coordinate,
        lhs,
        rhs,
    })
}

/// Three comma-separated parts: two coordinates and a third of type `T`.
fn three<T>(
    content: ParseStream,
    syntax: &str,
    third: impl Fn(ParseStream) -> syn::Result<T>,
) -> syn::Result<(Ident, Ident, T)> {
    let expected = |c: ParseStream| c.error(format!("expected `{syntax}`"));
    let a: Ident = content.parse().map_err(|_| expected(content))?;
    content
        .parse::<Token![,]>()
        .map_err(|_| expected(content))?;
    let b: Ident = content.parse().map_err(|_| expected(content))?;
    content
        .parse::<Token![,]>()
        .map_err(|_| expected(content))?;
    let c = third(content)?;
    let _ = content.parse::<Option<Token![,]>>()?;
    if !content.is_empty() {
        return Err(expected(content));
    }
    Ok((a, b, c))
}
