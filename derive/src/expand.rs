//! The expansion: derive, generate, and turn the result (or every error) into tokens.

use std::panic::{self, AssertUnwindSafe};
use std::path::Path;

use proc_macro2::TokenStream;
use rotorgen_lagrange::print::{Names, PrintedEquations};
use rotorgen_lagrange::{Derivation, ErrorKind, codegen, derive_model};
use syn::DeriveInput;

use crate::input;
use crate::model::{self, Errors};
use crate::spans::Spans;

/// The environment variable naming a directory to write each model's generated source
/// (`<Name>.rs`) and printed equations (`<Name>.equations.txt`) to, at expansion time.
const DUMP_VAR: &str = "ROTORGEN_DUMP";

/// Expands `#[derive(Model)]`. Never panics: a panic in the expansion becomes an
/// "internal error" compile error.
pub fn derive(input: &DeriveInput) -> TokenStream {
    match panic::catch_unwind(AssertUnwindSafe(|| expand(input))) {
        Ok(tokens) => tokens,
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            let message = format!(
                "internal error in rotorgen, please report: the expansion of this model panicked ({what})"
            );
            syn::Error::new(input.ident.span(), message).to_compile_error()
        }
    }
}

/// Engine errors that can be consequences of an item left out because of a syntax error.
fn is_cascade(kind: &ErrorKind) -> bool {
    matches!(
        kind,
        ErrorKind::NoKinetic
            | ErrorKind::NoInertia { .. }
            | ErrorKind::MissingEquation { .. }
            | ErrorKind::NoCoordinates
    )
}

fn expand(input: &DeriveInput) -> TokenStream {
    let mut spans = Spans::default();
    let mut errors = Errors::default();
    let typed = input::parse(input, &mut errors.declarations);
    let model = model::build(&typed, &mut spans, &mut errors);
    let ident = &typed.ident;
    let opts = codegen::Options {
        type_name: ident.to_string(),
        crate_path: model.crate_path.clone(),
        param_access: model.param_access.clone(),
    };
    let syntax_ok = errors.declarations.is_empty() && errors.expressions.is_empty();
    let mut all: Vec<syn::Error> = errors.declarations.drain(..).collect();
    let declarations_ok = all.is_empty();
    all.append(&mut errors.expressions);
    if declarations_ok {
        match derive_model(&model.spec) {
            Ok(derivation) if syntax_ok => match emit(&derivation, &opts) {
                Ok(tokens) => return tokens,
                Err(message) => all.push(syn::Error::new(
                    ident.span(),
                    format!("internal error in rotorgen, please report: {message}"),
                )),
            },
            Ok(_) => {}
            Err(engine) => {
                for e in engine {
                    if syntax_ok || !is_cascade(&e.kind) {
                        all.push(spans.error(e.loc, ident.span(), &e));
                    }
                }
            }
        }
    }
    let mut tokens = TokenStream::new();
    for e in &all {
        tokens.extend(e.to_compile_error());
    }
    let spec = &model.spec;
    let names = Names {
        coordinates: spec.coordinates.iter().map(|d| d.name.clone()).collect(),
        params: spec.params.iter().map(|d| d.name.clone()).collect(),
        spin: spec
            .spin
            .as_ref()
            .map(|d| d.name.clone())
            .unwrap_or_default(),
        time: spec
            .time
            .as_ref()
            .map_or_else(|| "t".to_string(), |d| d.name.clone()),
        variables: spec.variables.iter().map(|d| d.name.clone()).collect(),
    };
    // A generic struct is itself an error; stub impls without its generics would only add
    // the compiler's own follow-on errors.
    let generic = !input.generics.params.is_empty() || input.generics.where_clause.is_some();
    let stub = codegen::wrap(&codegen::stub(&names, &opts), "");
    if let (false, Ok(stub)) = (generic, stub.parse::<TokenStream>()) {
        tokens.extend(stub);
    }
    tokens
}

/// The generated impls as tokens, with their pretty-printed source embedded.
fn emit(d: &Derivation, opts: &codegen::Options) -> Result<TokenStream, String> {
    let items = codegen::generate(d, opts).map_err(|e| e.to_string())?;
    let file =
        syn::parse_file(&items).map_err(|e| format!("the generated code does not parse: {e}"))?;
    let pretty = prettyplease::unparse(&file);
    if let Some(dir) = std::env::var_os(DUMP_VAR) {
        dump(Path::new(&dir), d, &opts.type_name, &pretty);
    }
    codegen::wrap(&items, &pretty)
        .parse::<TokenStream>()
        .map_err(|e| format!("the generated code does not lex: {e}"))
}

/// Writes the source and the equations; a failure to write is not an error of the model.
fn dump(dir: &Path, d: &Derivation, name: &str, source: &str) {
    let equations = PrintedEquations::new(d).to_text(&d.names.spin);
    let _ = std::fs::create_dir_all(dir)
        .and_then(|()| std::fs::write(dir.join(format!("{name}.rs")), source))
        .and_then(|()| std::fs::write(dir.join(format!("{name}.equations.txt")), equations));
}
