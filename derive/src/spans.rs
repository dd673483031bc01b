//! Source locations: the engine's opaque [`Loc`] is an index into a table of spans.

use proc_macro2::{Punct, Spacing, Span, TokenStream, TokenTree};
use quote::ToTokens;
use rotorgen_lagrange::Loc;

/// The spans of the nodes handed to the engine, indexed by [`Loc`].
///
/// Each entry is the first and last token of the user's sub-expression, so an error covers
/// all of it (on stable Rust a span cannot be joined, but an error can start at one token
/// and end at another).
#[derive(Default)]
pub struct Spans {
    spans: Vec<(Span, Span)>,
}

impl Spans {
    /// A location for a range of tokens.
    pub fn range(&mut self, first: Span, last: Span) -> Loc {
        let loc = Loc(u32::try_from(self.spans.len()).unwrap_or(u32::MAX));
        self.spans.push((first, last));
        loc
    }

    /// A location for one span.
    pub fn span(&mut self, span: Span) -> Loc {
        self.range(span, span)
    }

    /// A location covering all of `tokens`.
    pub fn tokens(&mut self, tokens: &impl ToTokens) -> Loc {
        let (first, last) = first_last(tokens.to_token_stream());
        self.range(first, last)
    }

    /// An error at `loc`, or at `fallback` when there is none (or it is unknown).
    pub fn error(
        &self,
        loc: Option<Loc>,
        fallback: Span,
        message: impl std::fmt::Display,
    ) -> syn::Error {
        let (first, last) = loc
            .and_then(|l| self.spans.get(l.0 as usize).copied())
            .unwrap_or((fallback, fallback));
        error_range(first, last, message)
    }
}

/// The spans of the first and last token.
fn first_last(tokens: TokenStream) -> (Span, Span) {
    let mut iter = tokens.into_iter();
    let first = iter.next().map_or_else(Span::call_site, |t| t.span());
    let last = iter.last().map_or(first, |t| t.span());
    (first, last)
}

/// An error from the token at `first` to the token at `last`.
pub fn error_range(first: Span, last: Span, message: impl std::fmt::Display) -> syn::Error {
    let mut a = Punct::new('#', Spacing::Alone);
    a.set_span(first);
    let mut b = Punct::new('#', Spacing::Alone);
    b.set_span(last);
    let tokens: TokenStream = [TokenTree::Punct(a), TokenTree::Punct(b)]
        .into_iter()
        .collect();
    syn::Error::new_spanned(tokens, message)
}
