//! Rust expressions of a declaration to the engine's [`Ast`].
//!
//! The accepted subset (see `rotorgen_lagrange::ast`): numbers, names (`m1`,
//! `bearing1.kxx`, `self.m1`), `+ - * /`, unary `-`, parentheses, function calls `f(a, b)`
//! by a plain name (`dot`, `ddot`, `sin`, `cos`, `powi`; the engine checks the name), and the
//! methods `.powi(n)`, `.powf(n)`, `.sin()`, `.cos()`. Everything else is a spanned error
//! that says what is allowed; every unsupported sub-expression of one expression is reported.

use quote::ToTokens;
use rotorgen_lagrange::{Ast, AstKind, BinOp};
use syn::{Expr, Lit, Member, UnOp};

use crate::spans::Spans;

/// What a model expression may contain, for error messages.
const ALLOWED: &str = "a model expression may use numbers, parameters, coordinates, `dot(q)`, `ddot(q)`, `+ - * /`, parentheses, `.powi(n)`, `sin(u)`/`u.sin()` and `cos(u)`/`u.cos()`";

/// The methods that have a meaning in a model expression.
const METHODS: [&str; 4] = ["powi", "powf", "sin", "cos"];

/// Converts expressions, recording the span of every node and every error.
pub struct Converter<'a> {
    spans: &'a mut Spans,
    errors: Vec<syn::Error>,
}

impl<'a> Converter<'a> {
    /// A converter that records spans in `spans`.
    pub fn new(spans: &'a mut Spans) -> Self {
        Converter {
            spans,
            errors: Vec::new(),
        }
    }

    /// Converts one expression: the tree, or every error found in it.
    pub fn convert(mut self, e: &Expr) -> Result<Ast, Vec<syn::Error>> {
        let ast = self.expr(e);
        match ast {
            Some(ast) if self.errors.is_empty() => Ok(ast),
            _ => Err(self.errors),
        }
    }

    fn fail<T>(&mut self, tokens: &impl ToTokens, message: impl std::fmt::Display) -> Option<T> {
        self.errors.push(syn::Error::new_spanned(tokens, message));
        None
    }

    fn node(&mut self, e: &Expr, kind: AstKind) -> Ast {
        let loc = self.spans.tokens(e);
        Ast::new(kind, loc)
    }

    fn expr(&mut self, e: &Expr) -> Option<Ast> {
        match e {
            Expr::Paren(p) => self.expr(&p.expr),
            Expr::Group(g) => self.expr(&g.expr),
            Expr::Lit(lit) => match &lit.lit {
                Lit::Int(i) => Some(self.node(e, AstKind::Number(i.to_string()))),
                Lit::Float(f) => Some(self.node(e, AstKind::Number(f.to_string()))),
                _ => self.fail(
                    e,
                    "expected a number: only numeric literals can appear in a model expression",
                ),
            },
            Expr::Path(_) | Expr::Field(_) => {
                let name = self.name(e)?;
                Some(self.node(e, AstKind::Symbol(name)))
            }
            Expr::Unary(u) => match u.op {
                UnOp::Neg(_) => {
                    let inner = self.expr(&u.expr)?;
                    Some(self.node(e, AstKind::Neg(Box::new(inner))))
                }
                _ => self.fail(
                    &u.op,
                    format!(
                        "unsupported operator `{}`: {ALLOWED}",
                        u.op.to_token_stream()
                    ),
                ),
            },
            Expr::Binary(b) => {
                use syn::BinOp as B;
                let op = match b.op {
                    B::Add(_) => Some(BinOp::Add),
                    B::Sub(_) => Some(BinOp::Sub),
                    B::Mul(_) => Some(BinOp::Mul),
                    B::Div(_) => Some(BinOp::Div),
                    _ => None,
                };
                let lhs = self.expr(&b.left);
                let rhs = self.expr(&b.right);
                let Some(op) = op else {
                    let text = b.op.to_token_stream().to_string();
                    return if text == "^" {
                        self.fail(
                            &b.op,
                            "`^` is exclusive or in Rust, not a power: write `x.powi(n)`",
                        )
                    } else {
                        self.fail(&b.op, format!("unsupported operator `{text}`: {ALLOWED}"))
                    };
                };
                let (lhs, rhs) = (lhs?, rhs?);
                Some(self.node(e, AstKind::Binary(op, Box::new(lhs), Box::new(rhs))))
            }
            Expr::MethodCall(m) => {
                let method = m.method.to_string();
                if !METHODS.contains(&method.as_str()) {
                    return self.fail(
                        &m.method,
                        format!("unsupported method `.{method}()`: the methods a model expression may call are `.powi(n)`, `.sin()` and `.cos()`"),
                    );
                }
                if let Some(t) = &m.turbofish {
                    return self.fail(t, "remove the type arguments: every quantity is an `f64`");
                }
                let mut args = Vec::with_capacity(m.args.len() + 1);
                let receiver = self.expr(&m.receiver);
                let rest: Vec<Option<Ast>> = m.args.iter().map(|a| self.expr(a)).collect();
                args.push(receiver?);
                for a in rest {
                    args.push(a?);
                }
                Some(self.node(e, AstKind::Call(method, args)))
            }
            Expr::Call(c) => {
                let name = match &*c.func {
                    Expr::Path(p) if p.qself.is_none() => {
                        p.path.get_ident().map(ToString::to_string)
                    }
                    _ => None,
                };
                let Some(name) = name else {
                    return self.fail(&c.func, "call a function by its plain name: `sin(u)`, `cos(u)`, `dot(q)`, `ddot(q)`, `powi(x, n)`");
                };
                let args: Vec<Option<Ast>> = c.args.iter().map(|a| self.expr(a)).collect();
                let args: Option<Vec<Ast>> = args.into_iter().collect();
                Some(self.node(e, AstKind::Call(name, args?)))
            }
            Expr::Cast(c) => self.fail(
                &c.as_token,
                "casts are not needed in a model expression: every quantity is a real number",
            ),
            other => {
                let what = describe(other);
                self.fail(
                    other,
                    format!("{what} cannot appear in a model expression: {ALLOWED}"),
                )
            }
        }
    }

    /// The name of a path or field access: `m1`, `bearing1.kxx` (a leading `self.` dropped).
    fn name(&mut self, e: &Expr) -> Option<String> {
        match e {
            Expr::Path(p) => {
                if p.qself.is_some() {
                    return self.fail(e, "qualified paths cannot appear in a model expression; write the name of a parameter or coordinate");
                }
                match p.path.get_ident() {
                    Some(id) => Some(id.to_string()),
                    None => self.fail(
                        e,
                        "paths cannot appear in a model expression; write the name of a parameter or coordinate (constants such as `PI` are not exact: declare a parameter)",
                    ),
                }
            }
            Expr::Field(f) => {
                let Member::Named(member) = &f.member else {
                    return self.fail(
                        &f.member,
                        "tuple fields cannot be parameters; name the field",
                    );
                };
                let base = match &*f.base {
                    Expr::Path(p) if p.path.is_ident("self") => None,
                    other => Some(self.name(other)?),
                };
                Some(match base {
                    Some(b) => format!("{b}.{member}"),
                    None => member.to_string(),
                })
            }
            Expr::Paren(p) => self.name(&p.expr),
            Expr::Group(g) => self.name(&g.expr),
            other => self.fail(other, "expected a name here (`field` or `field.sub`)"),
        }
    }
}

/// A short description of an unsupported expression.
fn describe(e: &Expr) -> &'static str {
    match e {
        Expr::Array(_) => "an array",
        Expr::Assign(_) => "an assignment",
        Expr::Async(_) | Expr::Await(_) => "async code",
        Expr::Block(_) | Expr::Unsafe(_) | Expr::Const(_) => "a block",
        Expr::Closure(_) => "a closure",
        Expr::ForLoop(_) | Expr::Loop(_) | Expr::While(_) => "a loop",
        Expr::If(_) => "an `if`",
        Expr::Match(_) => "a `match`",
        Expr::Index(_) => "indexing",
        Expr::Macro(_) => "a macro call",
        Expr::Range(_) => "a range",
        Expr::Reference(_) | Expr::RawAddr(_) => "a reference",
        Expr::Struct(_) => "a struct literal",
        Expr::Tuple(_) => "a tuple",
        Expr::Try(_) => "`?`",
        Expr::Let(_) => "`let`",
        Expr::Return(_) | Expr::Break(_) | Expr::Continue(_) => "control flow",
        _ => "this expression",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn convert(src: &str) -> Result<Ast, Vec<String>> {
        let e: Expr = syn::parse_str(src).unwrap();
        let mut spans = Spans::default();
        Converter::new(&mut spans)
            .convert(&e)
            .map_err(|v| v.iter().map(ToString::to_string).collect())
    }

    fn shape(a: &Ast) -> String {
        match &a.kind {
            AstKind::Number(n) => n.clone(),
            AstKind::Symbol(s) => s.clone(),
            AstKind::Neg(x) => format!("(-{})", shape(x)),
            AstKind::Binary(op, l, r) => {
                let op = match op {
                    BinOp::Add => "+",
                    BinOp::Sub => "-",
                    BinOp::Mul => "*",
                    BinOp::Div => "/",
                };
                format!("({} {op} {})", shape(l), shape(r))
            }
            AstKind::Call(f, args) => format!(
                "{f}[{}]",
                args.iter().map(shape).collect::<Vec<_>>().join(", ")
            ),
        }
    }

    #[test]
    fn accepted_syntax() {
        let ok = |s: &str| shape(&convert(s).unwrap());
        assert_eq!(
            ok("0.5 * m * dot(x).powi(2)"),
            "((0.5 * m) * powi[dot[x], 2])"
        );
        assert_eq!(ok("-(a + b) / 2.0_f64"), "((-(a + b)) / 2.0_f64)");
        assert_eq!(ok("self.bearing1.kxx * x"), "(bearing1.kxx * x)");
        assert_eq!(ok("self.m1"), "m1");
        assert_eq!(
            ok("(omega * t).sin() + cos(u)"),
            "(sin[(omega * t)] + cos[u])"
        );
        assert_eq!(ok("l.powf(3)"), "powf[l, 3]");
    }

    #[test]
    fn rejected_syntax_names_what_is_allowed() {
        let err = |s: &str| convert(s).unwrap_err();
        assert!(err("x ^ 2")[0].contains("write `x.powi(n)`"));
        assert!(err("x.exp()")[0].contains("unsupported method `.exp()`"));
        assert!(err("if a { b } else { c }")[0].starts_with("an `if` cannot appear"));
        assert!(err("|a| a")[0].starts_with("a closure cannot appear"));
        assert!(err("x as f64")[0].contains("casts are not needed"));
        assert!(err("std::f64::consts::PI * x")[0].contains("paths cannot appear"));
        assert!(err("f::g(x)")[0].contains("plain name"));
        assert!(err("\"s\"")[0].contains("expected a number"));
        assert!(err("!x")[0].contains("unsupported operator `!`"));
        // every error of one expression
        assert_eq!(err("x.exp() + y.sqrt() * (z ^ 2)").len(), 3);
    }
}
