//! The typed input to the engine's [`ModelSpec`].

use proc_macro2::Span;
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
    let mut b = Builder {
        spec: ModelSpec {
            name: input.ident.to_string(),
            ..ModelSpec::default()
        },
        crate_path: None,
        metadata: Metadata::default(),
        coordinates_key: None,
        supports: Vec::new(),
        spans,
        errors,
    };
    for p in &input.params {
        let loc = b.spans.span(p.span);
        b.spec.params.push(Decl::new(p.key.clone(), loc));
    }
    for item in &input.items {
        b.item(input, item);
    }
    if b.coordinates_key.is_none() {
        b.errors.declarations.push(error_range(
            input.ident.span(),
            input.ident.span(),
            "the model declares no coordinates: add `#[rotorgen(coordinates = [q1, q2, ...])]`",
        ));
    }
    Model {
        spec: b.spec,
        crate_path: b.crate_path.unwrap_or_else(|| quote::quote!(::rotorgen)),
        param_access: input.params.iter().map(|p| p.access.clone()).collect(),
        metadata: b.metadata,
    }
}

/// The declaration being built from the attribute items, with the errors found so far.
struct Builder<'a, 'i> {
    spec: ModelSpec,
    crate_path: Option<proc_macro2::TokenStream>,
    metadata: Metadata,
    /// The `coordinates` key, once seen (a second one is an error).
    coordinates_key: Option<&'i Ident>,
    /// The fields declared as supports so far, with their key (`bearing` or `seal`).
    supports: Vec<(&'i Ident, &'i Ident)>,
    spans: &'a mut Spans,
    errors: &'a mut Errors,
}

impl<'i> Builder<'_, 'i> {
    fn decl(&mut self, id: &Ident) -> Decl {
        Decl::new(id.to_string(), self.spans.span(id.span()))
    }

    fn twice(&mut self, key: &Ident, what: &str) {
        let message = format!("{what} is declared twice");
        self.errors
            .declarations
            .push(syn::Error::new(key.span(), message));
    }

    /// An expression of an energy, force or equation (an error leaves the item out).
    fn expression(&mut self, e: &Expr) -> Option<Ast> {
        convert(self.spans, e, &mut self.errors.expressions)
    }

    fn item(&mut self, input: &Input, item: &'i Item) {
        match item {
            Item::List { key, names } if key == symbol::VARIABLES => {
                let decls: Vec<Decl> = names.iter().map(|n| self.decl(n)).collect();
                self.spec.variables.extend(decls);
            }
            Item::List { key, names } if key == symbol::ANGLES => {
                let decls: Vec<Decl> = names.iter().map(|n| self.decl(n)).collect();
                self.spec.angles.extend(decls);
            }
            Item::List { key, names } => self.coordinates(key, names),
            Item::Name { key, name } => self.name(key, name),
            Item::Energy { key, value } => {
                if let Some(ast) = self.expression(value) {
                    if key == symbol::KINETIC {
                        self.spec.kinetic.push(ast);
                    } else {
                        self.spec.potential.push(ast);
                    }
                }
            }
            Item::Force { coordinate, value } => {
                let coordinate = self.decl(coordinate);
                if let Some(value) = self.expression(value) {
                    self.spec.forces.push(ForceDecl { coordinate, value });
                }
            }
            Item::Bearing {
                key,
                x,
                y,
                field,
                span,
            } => self.bearing(input, key, (x, y), field, *span),
            Item::Gyroscopic {
                theta_x,
                theta_y,
                polar,
                span,
            } => {
                let loc = self.spans.range(span.0, span.1);
                let (theta_x, theta_y) = (self.decl(theta_x), self.decl(theta_y));
                if let Some(polar_inertia) = self.expression(polar) {
                    self.spec.gyroscopic.push(GyroscopicDecl {
                        theta_x,
                        theta_y,
                        polar_inertia,
                        loc,
                    });
                }
            }
            Item::Define { name, value } => {
                let name = self.decl(name);
                // A definition that fails would make every use of it an unknown symbol.
                if let Some(value) = convert(self.spans, value, &mut self.errors.declarations) {
                    self.spec.definitions.push(Definition { name, value });
                }
            }
            Item::Equation {
                coordinate,
                lhs,
                rhs,
            } => {
                let coordinate = self.decl(coordinate);
                let lhs = self.expression(lhs);
                let rhs = self.expression(rhs);
                if let (Some(lhs), Some(rhs)) = (lhs, rhs) {
                    self.spec.newton.push(NewtonDecl {
                        coordinate,
                        lhs,
                        rhs,
                    });
                }
            }
            Item::Metadata { key, value } => {
                crate::metadata::record(
                    &mut self.metadata,
                    key,
                    value,
                    &mut self.errors.declarations,
                );
            }
            Item::Crate { key, path } => {
                if self.crate_path.is_some() {
                    self.twice(key, "`crate`");
                    return;
                }
                self.crate_path = Some(path.to_token_stream());
            }
        }
    }

    /// `coordinates = [...]`: once, and not empty.
    fn coordinates(&mut self, key: &'i Ident, names: &[Ident]) {
        if self.coordinates_key.is_some() {
            self.errors.declarations.push(syn::Error::new(
                key.span(),
                "`coordinates` is declared twice: list every coordinate, in order, in one `coordinates = [...]`",
            ));
            return;
        }
        self.coordinates_key = Some(key);
        if names.is_empty() {
            self.errors.declarations.push(syn::Error::new(
                key.span(),
                "`coordinates = []` declares no coordinates",
            ));
        }
        self.spec.coordinates = names.iter().map(|n| self.decl(n)).collect();
    }

    /// `spin = omega` or `time = t`: once each.
    fn name(&mut self, key: &Ident, name: &Ident) {
        let taken = if key == symbol::SPIN {
            self.spec.spin.is_some()
        } else {
            self.spec.time.is_some()
        };
        if taken {
            self.twice(key, &format!("`{key}`"));
            return;
        }
        let decl = Some(self.decl(name));
        if key == symbol::SPIN {
            self.spec.spin = decl;
        } else {
            self.spec.time = decl;
        }
    }

    /// `bearing(x, y, field)` or `seal(x, y, field)`: `field` must be a `rotorgen::Bearing`
    /// field of the struct, declared as one support only.
    fn bearing(
        &mut self,
        input: &Input,
        key: &'i Ident,
        (x, y): (&Ident, &Ident),
        field: &'i Ident,
        span: (Span, Span),
    ) {
        if let Some(message) = self.support_problem(input, key, field) {
            self.errors
                .declarations
                .push(syn::Error::new(field.span(), message));
            return;
        }
        self.supports.push((field, key));
        let loc = self.spans.range(span.0, span.1);
        let (x, y) = (self.decl(x), self.decl(y));
        let decl = BearingDecl::with_prefix(x, y, field.to_string().trim_start_matches("r#"), loc);
        self.spec.bearings.push(if key == symbol::SEAL {
            decl.as_seal()
        } else {
            decl
        });
    }

    /// Why `field` cannot be the support `key(x, y, field)`, if it cannot.
    fn support_problem(&self, input: &Input, key: &Ident, field: &Ident) -> Option<String> {
        let kind = input
            .fields
            .iter()
            .find(|f| f.name == *field)
            .map(|f| f.kind);
        match kind {
            Some(FieldKind::Bearing) => {}
            Some(_) => {
                return Some(format!(
                    "`{field}` is not a `rotorgen::Bearing` field: `{key}(x, y, field)` takes the name of a field of type `Bearing`"
                ));
            }
            None => {
                return Some(format!(
                    "no field `{field}`: `{key}(x, y, field)` takes the name of a field of type `rotorgen::Bearing`, e.g. `pub {field}: rotorgen::Bearing`"
                ));
            }
        }
        let (_, first) = self.supports.iter().find(|(f, _)| *f == field)?;
        Some(format!(
            "`{field}` is already declared as a support by `{first}(..., {field})`: each `Bearing` field is one bearing or one seal"
        ))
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
