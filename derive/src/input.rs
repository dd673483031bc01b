//! The derive input: the struct's fields (its parameters) and its attribute items.

use proc_macro2::Span;
use quote::ToTokens;
use syn::{Data, DeriveInput, Fields, Ident, Type};

use crate::attr::{self, Item};

/// A parameter of the model.
pub struct Param {
    /// Its key: the field name, or `field.sub` (`bearing1.kxx`).
    pub key: String,
    /// The field that declares it.
    pub span: Span,
    /// The place expression that reads it (`self.bearing1.kxx`).
    pub access: proc_macro2::TokenStream,
}

/// What a field of the struct is.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum FieldKind {
    /// An `f64` parameter.
    Scalar,
    /// A `rotorgen::Bearing`: eight parameters.
    Bearing,
    /// A nested struct of parameters listed by `#[rotorgen(params(...))]`.
    Nested,
}

/// A field and what it is.
pub struct Field {
    /// The field's name.
    pub name: Ident,
    /// Its kind.
    pub kind: FieldKind,
}

/// The typed derive input.
pub struct Input {
    /// The struct's name.
    pub ident: Ident,
    /// Every parameter, in field order.
    pub params: Vec<Param>,
    /// The parameter fields.
    pub fields: Vec<Field>,
    /// The items of the struct's `#[rotorgen(...)]` attributes, in order.
    pub items: Vec<Item>,
}

/// The coefficient names of a `Bearing` (kept in step with `rotorgen::Bearing::FIELDS`).
const BEARING_FIELDS: [&str; 8] = rotorgen_lagrange::BearingDecl::FIELDS;

/// Reads the struct; every problem is pushed to `errors` and reading goes on.
pub fn parse(input: &DeriveInput, errors: &mut Vec<syn::Error>) -> Input {
    let mut out = Input {
        ident: input.ident.clone(),
        params: Vec::new(),
        fields: Vec::new(),
        items: Vec::new(),
    };
    let generics = &input.generics;
    if !generics.params.is_empty() || generics.where_clause.is_some() {
        errors.push(syn::Error::new_spanned(
            generics,
            "a model cannot be generic: its parameters are `f64` fields of a plain struct",
        ));
    }
    match &input.data {
        Data::Struct(s) => match &s.fields {
            Fields::Named(named) => {
                for f in &named.named {
                    if let Some(name) = &f.ident {
                        field(&mut out, name, &f.ty, &f.attrs, errors);
                    }
                }
            }
            other => errors.push(syn::Error::new_spanned(
                other,
                "a model must be a struct with named fields (its parameters)",
            )),
        },
        Data::Enum(e) => errors.push(syn::Error::new_spanned(
            e.enum_token,
            "`#[derive(Model)]` needs a struct with named fields of parameters, not an enum",
        )),
        Data::Union(u) => errors.push(syn::Error::new_spanned(
            u.union_token,
            "`#[derive(Model)]` needs a struct with named fields of parameters, not a union",
        )),
    }
    for a in input.attrs.iter().filter(|a| attr::is_ours(a)) {
        out.items.extend(attr::struct_items(a, errors));
    }
    out
}

fn field(
    out: &mut Input,
    name: &Ident,
    ty: &Type,
    attrs: &[syn::Attribute],
    errors: &mut Vec<syn::Error>,
) {
    let mut nested: Option<Vec<Ident>> = None;
    for a in attrs.iter().filter(|a| attr::is_ours(a)) {
        for list in attr::field_params(a, errors) {
            nested.get_or_insert_with(Vec::new).extend(list);
        }
    }
    let span = name.span();
    let raw = name.to_string();
    let field_name = raw.trim_start_matches("r#").to_string();
    let kind = match (classify(ty), nested) {
        (Some(FieldKind::Scalar), None) => {
            out.params.push(Param {
                access: quote::quote!(self.#name),
                key: field_name,
                span,
            });
            FieldKind::Scalar
        }
        (Some(FieldKind::Bearing | FieldKind::Nested), None) => {
            for f in BEARING_FIELDS {
                out.params.push(Param {
                    key: format!("{field_name}.{f}"),
                    span,
                    access: {
                        let f = quote::format_ident!("{f}");
                        quote::quote!(self.#name.#f)
                    },
                });
            }
            FieldKind::Bearing
        }
        (Some(_), Some(_)) => {
            errors.push(syn::Error::new_spanned(
                ty,
                format!("`params(...)` lists the fields of a nested parameter struct; `{field_name}` is already a parameter of its own"),
            ));
            return;
        }
        (None, Some(list)) => {
            if list.is_empty() {
                errors.push(syn::Error::new(span, "`params()` lists no parameters"));
            }
            for sub in list {
                out.params.push(Param {
                    key: format!("{field_name}.{}", sub.to_string().trim_start_matches("r#")),
                    span: sub.span(),
                    access: quote::quote!(self.#name.#sub),
                });
            }
            FieldKind::Nested
        }
        (None, None) => {
            let shown = ty.to_token_stream().to_string().replace(' ', "");
            errors.push(syn::Error::new_spanned(
                ty,
                format!(
                    "wrong field type: `{field_name}` has type `{shown}`, but a model's fields must be `f64` parameters, `rotorgen::Bearing`s, or nested parameter structs marked `#[rotorgen(params(a, b, ...))]`"
                ),
            ));
            return;
        }
    };
    out.fields.push(Field {
        name: name.clone(),
        kind,
    });
}

/// `f64` or `Bearing` (`Bearing`, `rotorgen::Bearing`, `::rotorgen::Bearing`).
fn classify(ty: &Type) -> Option<FieldKind> {
    match ty {
        Type::Group(g) => classify(&g.elem),
        Type::Paren(p) => classify(&p.elem),
        Type::Path(p) if p.qself.is_none() => {
            let segments: Vec<String> = p
                .path
                .segments
                .iter()
                .map(|s| s.ident.to_string())
                .collect();
            if p.path.segments.iter().any(|s| !s.arguments.is_none()) {
                return None;
            }
            match segments
                .iter()
                .map(String::as_str)
                .collect::<Vec<_>>()
                .as_slice()
            {
                ["f64"] if p.path.leading_colon.is_none() => Some(FieldKind::Scalar),
                ["Bearing"] if p.path.leading_colon.is_none() => Some(FieldKind::Bearing),
                ["rotorgen", "Bearing"] => Some(FieldKind::Bearing),
                _ => None,
            }
        }
        _ => None,
    }
}
