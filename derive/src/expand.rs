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
            | ErrorKind::EmptyEquation { .. }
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
        type_name: ident.clone(),
        crate_path: model.crate_path.clone(),
        param_access: model.param_access.clone(),
        metadata: model.metadata.clone(),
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
    if !generic {
        tokens.extend(codegen::wrap(&codegen::stub(&names, &opts), ""));
    }
    tokens
}

/// The generated impls as tokens, with their pretty-printed source embedded.
fn emit(d: &Derivation, opts: &codegen::Options) -> Result<TokenStream, String> {
    let items = codegen::generate(d, opts).map_err(|e| e.to_string())?;
    let pretty = codegen::pretty(&items).map_err(|e| e.to_string())?;
    if let Some(dir) = std::env::var_os(DUMP_VAR) {
        dump(Path::new(&dir), d, &opts.type_name.to_string(), &pretty);
    }
    Ok(codegen::wrap(&items, &pretty))
}

/// Writes the source and the equations; a failure to write is not an error of the model.
fn dump(dir: &Path, d: &Derivation, name: &str, source: &str) {
    let equations = PrintedEquations::new(d).to_text(&d.names.spin);
    let _ = std::fs::create_dir_all(dir)
        .and_then(|()| std::fs::write(dir.join(format!("{name}.rs")), source))
        .and_then(|()| std::fs::write(dir.join(format!("{name}.equations.txt")), equations));
}

#[cfg(test)]
mod tests {
    use super::*;

    fn expand_str(src: &str) -> (syn::File, String) {
        let input: DeriveInput = syn::parse_str(src).unwrap();
        let tokens = derive(&input);
        let text = tokens.to_string();
        (syn::parse2(tokens).unwrap(), text)
    }

    const JEFFCOTT: &str = "
        #[rotorgen(coordinates = [x, y])]
        #[rotorgen(kinetic = 0.5 * m * (dot(x).powi(2) + dot(y).powi(2)))]
        #[rotorgen(potential = 0.5 * k * (x.powi(2) + y.powi(2)))]
        #[rotorgen(force(x) = -c * dot(x), force(y) = -c * dot(y))]
        struct Jeffcott { m: f64, k: f64, c: f64 }";

    #[test]
    fn a_good_model_expands_to_the_impls_in_one_anonymous_const() {
        let (file, text) = expand_str(JEFFCOTT);
        assert_eq!(file.items.len(), 1);
        assert!(matches!(&file.items[0], syn::Item::Const(c) if c.ident == "_"));
        assert!(
            text.contains(":: rotorgen :: LinearModel < 2 > for Jeffcott"),
            "{text}"
        );
        assert!(!text.contains("compile_error"));
        // the embedded source is the pretty-printed impls
        assert!(
            text.contains(r##"const GENERATED_SOURCE : & str = "#[automatically_derived]\nimpl ::rotorgen::LinearModel<2> for Jeffcott {\n"##),
            "{text}"
        );
    }

    #[test]
    fn errors_come_with_stub_impls() {
        let src = JEFFCOTT
            .replace("-c * dot(y)", "-cc * dot(y)")
            .replace("kinetic", "kinetik");
        let (file, text) = expand_str(&src);
        // an unknown key is a declaration error: reported, and the engine is not run
        assert_eq!(text.matches("compile_error").count(), 1, "{text}");
        assert!(text.contains("unknown key `kinetik`"));
        assert!(text.contains("not derived"));
        assert_eq!(file.items.len(), 2);
        // expression errors leave the engine running on the other items
        let src = JEFFCOTT
            .replace("-c * dot(y)", "-cc * dot(y)")
            .replace("x.powi(2) + y", "x.exp() + y");
        let (_, text) = expand_str(&src);
        assert_eq!(text.matches("compile_error").count(), 2, "{text}");
        assert!(
            text.contains("unsupported method `.exp()`") && text.contains("unknown symbol `cc`")
        );
    }

    #[test]
    fn bad_metadata_values_are_errors() {
        let src = JEFFCOTT.replace(
            "struct Jeffcott",
            "#[rotorgen(speed_range_rpm = (0, 30000, 5), operating_range_rpm = (9000, 3000))]
             #[rotorgen(description = 12)]
             struct Jeffcott",
        );
        let (_, text) = expand_str(&src);
        assert_eq!(text.matches("compile_error").count(), 3, "{text}");
        assert!(text.contains("expected two speeds in rpm: `speed_range_rpm = (lo, hi)`"));
        assert!(text.contains(
            "`operating_range_rpm = (9000, 3000)`: the first speed must be below the second"
        ));
        assert!(
            text.contains("expected a string: `description = \\\"...\\\"`"),
            "{text}"
        );
        let src = JEFFCOTT.replace(
            "struct Jeffcott",
            "#[rotorgen(speed_range_rpm = (-100, 3000), operating_range_rpm = (0, \"fast\"))]
             struct Jeffcott",
        );
        let (_, text) = expand_str(&src);
        assert!(text.contains("speeds must not be negative"), "{text}");
        assert!(
            text.contains("expected two speeds in rpm: `operating_range_rpm"),
            "{text}"
        );
        // good values: the generated methods
        let src = JEFFCOTT.replace(
            "struct Jeffcott",
            "#[rotorgen(speed_range_rpm = (0, 1.5e4), description = \"a rotor\")]
             struct Jeffcott",
        );
        let (_, text) = expand_str(&src);
        assert!(!text.contains("compile_error"), "{text}");
        assert!(text.contains("fn speed_range_rpm"), "{text}");
        assert!(text.contains("Some ((0.0 , 15000.0))"), "{text}");
        assert!(!text.contains("fn operating_range_rpm"), "{text}");
    }

    #[test]
    fn not_a_struct() {
        let (_, text) = expand_str("enum E { A }");
        assert!(text.contains("not an enum"), "{text}");
    }
}
