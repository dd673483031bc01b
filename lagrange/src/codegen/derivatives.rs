//! Generated code for the parameter derivatives of the matrices (see
//! [`crate::sensitivity`]): one method that writes the value of every nonzero
//! `∂X[i, j]/∂p` into a slice, and `ModelInfo::matrix_derivatives`, which pairs those values
//! with a static table of `(parameter, matrix, row, column)`.
//!
//! The derivative entries share one set of locals (parameters, reciprocals, powers and
//! repeated monomials, as the matrix functions do), and only nonzero entries are emitted.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use super::{CodegenError, Cse, Options, param_locals};
use crate::lagrange::{Derivation, SparseMatrix};
use crate::sensitivity::param_derivatives;

/// The name of the generated method that writes the derivative values.
pub(super) const FILL: &str = "__rotorgen_fill_derivatives";

/// The inherent fill method and the `ModelInfo::matrix_derivatives` method of a derivation.
pub(super) fn derivative_fns(
    d: &Derivation,
    opts: &Options,
) -> Result<(TokenStream, TokenStream), CodegenError> {
    let entries = param_derivatives(d);
    let krate = &opts.crate_path;
    let fill = quote::format_ident!("{FILL}");
    let count = Literal::usize_unsuffixed(entries.len());
    let locals = param_locals(&d.names);
    // The derivatives as one column of a pseudo-matrix, so the matrix functions' shared
    // subexpressions apply unchanged.
    let column = SparseMatrix {
        n: entries.len(),
        entries: entries
            .iter()
            .enumerate()
            .map(|(k, e)| (k, 0, e.expr.clone()))
            .collect(),
    };
    let mut body = TokenStream::new();
    if !entries.is_empty() {
        let cse = Cse::new(&column, "a parameter derivative", &d.names, &locals)?;
        body.extend(cse.lets(&d.names, opts));
        for (k, (_, _, e)) in column.entries.iter().enumerate() {
            let (k, e) = (Literal::usize_unsuffixed(k), cse.entry(e));
            body.extend(quote!(values[#k] = #e;));
        }
    }
    let slots = entries.iter().map(|e| {
        let (p, m, i, j) = (
            Literal::u32_unsuffixed(e.param),
            Literal::u8_unsuffixed(e.matrix.index()),
            Literal::usize_unsuffixed(e.row),
            Literal::usize_unsuffixed(e.col),
        );
        quote!((#p, #m, #i, #j))
    });
    let inherent = quote! {
        #[doc(hidden)]
        #[allow(unused_variables)]
        fn #fill(&self, values: &mut [f64]) {
            #body
        }
    };
    let info = quote! {
        fn matrix_derivatives(&self) -> ::core::option::Option<#krate::MatrixDerivatives> {
            static SLOTS: [(u32, u8, usize, usize); #count] = [#(#slots),*];
            let mut values = ::std::vec![0.0; #count];
            self.#fill(&mut values);
            ::core::option::Option::Some(#krate::__private::matrix_derivatives(self, &SLOTS, values))
        }
    };
    Ok((inherent, info))
}

#[cfg(test)]
mod tests {
    use crate::{Decl, Loc, ModelSpec, derive_model, parse::parse_expr};

    /// `k/(k + c)` in K: the derivatives need the reciprocal (computed once) and are exact.
    fn code() -> String {
        let spec = ModelSpec {
            name: "Osc".into(),
            coordinates: vec![Decl::new("x", Loc(0))],
            params: vec![
                Decl::new("m", Loc(0)),
                Decl::new("k", Loc(0)),
                Decl::new("c", Loc(0)),
            ],
            kinetic: vec![parse_expr("0.5 * m * dot(x).powi(2)").unwrap()],
            potential: vec![parse_expr("0.5 * k * k / (k + c) * x * x").unwrap()],
            ..ModelSpec::default()
        };
        let d = derive_model(&spec).unwrap();
        let items = super::super::generate(&d, &super::super::Options::new("Osc", &d.names));
        super::super::pretty(&items.unwrap()).unwrap()
    }

    #[test]
    fn derivatives_are_a_static_table_and_one_fill_method() {
        let code = code();
        // ∂M/∂m, ∂K/∂k, ∂K/∂c as (param, matrix, row, col), M = 0 and K = 3.
        let table = "static SLOTS: [(u32, u8, usize, usize); 3] = [\n            (0, 0, 0, 0),\n            (1, 3, 0, 0),\n            (2, 3, 0, 0),\n        ];";
        assert!(code.contains(table), "{code}");
        assert!(code.contains("fn __rotorgen_fill_derivatives(&self, values: &mut [f64])"));
        // K = k²/(k + c): ∂/∂k = 2k/(k + c) − k²/(k + c)², ∂/∂c = −k²/(k + c)², the
        // reciprocal computed once.
        assert!(code.contains("let r0 = 1.0 / (k + c);"), "{code}");
        assert!(code.contains("let t0 = k_pow2 * r0_pow2;"), "{code}");
        assert!(code.contains("values[0] = 1.0;"));
        assert!(code.contains("values[1] = 2.0 * k * r0 - t0;"));
        assert!(code.contains("values[2] = -t0;"));
        assert_eq!(code, self::code(), "deterministic");
    }
}
