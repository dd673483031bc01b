//! The typed input to the engine's [`ModelSpec`].

use quote::ToTokens;
use rotorgen_lagrange::codegen::Metadata;
use rotorgen_lagrange::{
    Ast, BearingDecl, Decl, Definition, ForceDecl, GyroscopicDecl, ModelSpec, NewtonDecl,
};
use syn::{Expr, Ident};

use crate::attr::Item;
use crate::expr::Converter;
use crate::input::{FieldKind, Input};
use crate::spans::{Spans, error_range};
use crate::symbol;

/// A model ready for the engine, and how to generate code for it.
pub struct Model {
    /// The declaration.
    pub spec: ModelSpec,
    /// The runtime crate's path (`::rotorgen`).
    pub crate_path: proc_macro2::TokenStream,
    /// How each parameter is read from `self`.
    pub param_access: Vec<proc_macro2::TokenStream>,
    /// The declared description and speed ranges.
    pub metadata: Metadata,
}

/// The errors found while building, by how much of the model they leave intact.
#[derive(Default)]
pub struct Errors {
    /// Errors in the declarations (names, fields, keys, definitions): the engine cannot
    /// check the rest meaningfully, since its symbol table would be incomplete.
    pub declarations: Vec<syn::Error>,
    /// Errors inside expressions of energies, forces and equations: those items are left
    /// out, and the engine checks the others.
    pub expressions: Vec<syn::Error>,
}

/// Builds the engine's model declaration; every problem is recorded in `errors`.
pub fn build(input: &Input, spans: &mut Spans, errors: &mut Errors) -> Model {
    let mut spec = ModelSpec {
        name: input.ident.to_string(),
        ..ModelSpec::default()
    };
    let mut crate_path: Option<proc_macro2::TokenStream> = None;
    let mut metadata = Metadata::default();
    let mut coordinates_key: Option<&Ident> = None;
    for p in &input.params {
        let loc = spans.span(p.span);
        spec.params.push(Decl::new(p.key.clone(), loc));
    }
    let param_access = input.params.iter().map(|p| p.access.clone()).collect();
    let decl = |spans: &mut Spans, id: &Ident| Decl::new(id.to_string(), spans.span(id.span()));
    let twice =
        |key: &Ident, what: &str| syn::Error::new(key.span(), format!("{what} is declared twice"));
    for item in &input.items {
        match item {
            Item::List { key, names } if key == symbol::VARIABLES => {
                spec.variables.extend(names.iter().map(|n| decl(spans, n)));
            }
            Item::List { key, names } if key == symbol::ANGLES => {
                spec.angles.extend(names.iter().map(|n| decl(spans, n)));
            }
            Item::List { key, names } => {
                if coordinates_key.is_some() {
                    errors.declarations.push(syn::Error::new(
                        key.span(),
                        "`coordinates` is declared twice: list every coordinate, in order, in one `coordinates = [...]`",
                    ));
                    continue;
                }
                coordinates_key = Some(key);
                if names.is_empty() {
                    errors.declarations.push(syn::Error::new(
                        key.span(),
                        "`coordinates = []` declares no coordinates",
                    ));
                }
                spec.coordinates = names.iter().map(|n| decl(spans, n)).collect();
            }
            Item::Name { key, name } => {
                let slot = if key == symbol::SPIN {
                    &mut spec.spin
                } else {
                    &mut spec.time
                };
                if slot.is_some() {
                    errors.declarations.push(twice(key, &format!("`{key}`")));
                    continue;
                }
                *slot = Some(decl(spans, name));
            }
            Item::Energy { key, value } => {
                if let Some(ast) = convert(spans, value, &mut errors.expressions) {
                    if key == symbol::KINETIC {
                        spec.kinetic.push(ast);
                    } else {
                        spec.potential.push(ast);
                    }
                }
            }
            Item::Force { coordinate, value } => {
                let coordinate = decl(spans, coordinate);
                if let Some(value) = convert(spans, value, &mut errors.expressions) {
                    spec.forces.push(ForceDecl { coordinate, value });
                }
            }
            Item::Bearing { x, y, field, span } => {
                let kind = input
                    .fields
                    .iter()
                    .find(|f| f.name == *field)
                    .map(|f| f.kind);
                match kind {
                    Some(FieldKind::Bearing) => {}
                    Some(_) => {
                        errors.declarations.push(syn::Error::new(
                            field.span(),
                            format!("`{field}` is not a `rotorgen::Bearing` field: `bearing(x, y, field)` takes the name of a field of type `Bearing`"),
                        ));
                        continue;
                    }
                    None => {
                        errors.declarations.push(syn::Error::new(
                            field.span(),
                            format!("no field `{field}`: `bearing(x, y, field)` takes the name of a field of type `rotorgen::Bearing`, e.g. `pub {field}: rotorgen::Bearing`"),
                        ));
                        continue;
                    }
                }
                let loc = spans.range(span.0, span.1);
                let (x, y) = (decl(spans, x), decl(spans, y));
                spec.bearings.push(BearingDecl::with_prefix(
                    x,
                    y,
                    field.to_string().trim_start_matches("r#"),
                    loc,
                ));
            }
            Item::Gyroscopic {
                theta_x,
                theta_y,
                polar,
                span,
            } => {
                let loc = spans.range(span.0, span.1);
                let (theta_x, theta_y) = (decl(spans, theta_x), decl(spans, theta_y));
                if let Some(polar_inertia) = convert(spans, polar, &mut errors.expressions) {
                    spec.gyroscopic.push(GyroscopicDecl {
                        theta_x,
                        theta_y,
                        polar_inertia,
                        loc,
                    });
                }
            }
            Item::Define { name, value } => {
                let name = decl(spans, name);
                // A definition that fails would make every use of it an unknown symbol.
                if let Some(value) = convert(spans, value, &mut errors.declarations) {
                    spec.definitions.push(Definition { name, value });
                }
            }
            Item::Equation {
                coordinate,
                lhs,
                rhs,
            } => {
                let coordinate = decl(spans, coordinate);
                let lhs = convert(spans, lhs, &mut errors.expressions);
                let rhs = convert(spans, rhs, &mut errors.expressions);
                if let (Some(lhs), Some(rhs)) = (lhs, rhs) {
                    spec.newton.push(NewtonDecl {
                        coordinate,
                        lhs,
                        rhs,
                    });
                }
            }
            Item::Metadata { key, value } => {
                crate::metadata::record(&mut metadata, key, value, &mut errors.declarations);
            }
            Item::Crate { key, path } => {
                if crate_path.is_some() {
                    errors.declarations.push(twice(key, "`crate`"));
                    continue;
                }
                crate_path = Some(path.to_token_stream());
            }
        }
    }
    if coordinates_key.is_none() {
        errors.declarations.push(error_range(
            input.ident.span(),
            input.ident.span(),
            "the model declares no coordinates: add `#[rotorgen(coordinates = [q1, q2, ...])]`",
        ));
    }
    Model {
        spec,
        crate_path: crate_path.unwrap_or_else(|| quote::quote!(::rotorgen)),
        param_access,
        metadata,
    }
}

fn convert(spans: &mut Spans, e: &Expr, errors: &mut Vec<syn::Error>) -> Option<Ast> {
    match Converter::new(spans).convert(e) {
        Ok(ast) => Some(ast),
        Err(errs) => {
            errors.extend(errs);
            None
        }
    }
}
