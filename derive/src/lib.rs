//! Proc-macro front end of rotorgen (placeholder while the engine is built).
use proc_macro::TokenStream;

/// Derives the equations of motion of a model at compile time.
#[proc_macro_derive(Model, attributes(rotorgen))]
pub fn derive_model(_input: TokenStream) -> TokenStream {
    TokenStream::new()
}
