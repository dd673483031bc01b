//! A parser for the expression syntax of [`crate::ast`] from text (model files, tests).
//!
//! Locations are byte offsets into the parsed string ([`Loc`]`(offset)`), turned into a
//! line and column by [`line_col`]. It reads the same Rust-expression subset the proc-macro
//! accepts, so a model behaves identically declared either way.
//!
//! ```
//! use rotorgen_lagrange::parse::parse_expr;
//! let ast = parse_expr("0.5 * m * dot(x).powi(2) + bearing1.kxx * x.sin()").unwrap();
//! assert!(parse_expr("x ^ 2").unwrap_err().message.contains("powi"));
//! ```

use crate::ast::{Ast, AstKind, BinOp, Loc};

/// A syntax error at a byte offset.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message} (at byte {offset})")]
pub struct ParseError {
    /// Byte offset of the problem in the input.
    pub offset: usize,
    /// What is wrong.
    pub message: String,
}

/// Parses one expression (the whole input).
pub fn parse_expr(src: &str) -> Result<Ast, ParseError> {
    parse_expr_at(src, 0)
}

/// Parses one expression whose locations are offset by `base` (for expressions embedded
/// in a larger file).
pub fn parse_expr_at(src: &str, base: usize) -> Result<Ast, ParseError> {
    let mut p = Parser {
        src: src.as_bytes(),
        text: src,
        pos: 0,
        base,
    };
    let e = p.expr(0)?;
    p.skip_ws();
    if p.pos < p.src.len() {
        return Err(p.error(p.pos, &format!("unexpected `{}`", p.rest_token())));
    }
    Ok(e)
}

/// The 1-based line and column (in characters) of byte `offset` in `src`.
pub fn line_col(src: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(src.len());
    let before = src.get(..offset).unwrap_or(src);
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

const MAX_DEPTH: usize = 200;

struct Parser<'a> {
    src: &'a [u8],
    text: &'a str,
    pos: usize,
    base: usize,
}

impl Parser<'_> {
    fn loc(&self, pos: usize) -> Loc {
        Loc(u32::try_from(self.base + pos).unwrap_or(u32::MAX))
    }

    fn error(&self, pos: usize, message: &str) -> ParseError {
        ParseError {
            offset: self.base + pos,
            message: message.to_string(),
        }
    }

    fn rest_token(&self) -> String {
        self.text
            .get(self.pos..)
            .unwrap_or("")
            .chars()
            .take(12)
            .collect()
    }

    fn skip_ws(&mut self) {
        while self.pos < self.src.len() && self.src[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
    }

    fn peek(&mut self) -> Option<u8> {
        self.skip_ws();
        self.src.get(self.pos).copied()
    }

    fn eat(&mut self, c: u8) -> bool {
        if self.peek() == Some(c) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn expr(&mut self, depth: usize) -> Result<Ast, ParseError> {
        if depth > MAX_DEPTH {
            return Err(self.error(self.pos, "expression nested too deeply"));
        }
        let start = self.peek().map(|_| self.pos).unwrap_or(self.pos);
        let mut lhs = self.term(depth)?;
        loop {
            let op = match self.peek() {
                Some(b'+') => BinOp::Add,
                Some(b'-') => BinOp::Sub,
                _ => break,
            };
            self.pos += 1;
            let rhs = self.term(depth)?;
            lhs = Ast::binary(op, lhs, rhs, self.loc(start));
        }
        if let Some(c @ (b'^' | b'%' | b'&' | b'|' | b'<' | b'>' | b'=' | b'!')) = self.peek() {
            let hint = if c == b'^' {
                ": write powers as `x.powi(2)`"
            } else {
                ""
            };
            return Err(self.error(
                self.pos,
                &format!("unsupported operator `{}`{hint}", c as char),
            ));
        }
        Ok(lhs)
    }

    fn term(&mut self, depth: usize) -> Result<Ast, ParseError> {
        let start = self.peek().map(|_| self.pos).unwrap_or(self.pos);
        let mut lhs = self.unary(depth)?;
        loop {
            let op = match self.peek() {
                Some(b'*') => BinOp::Mul,
                Some(b'/') => BinOp::Div,
                _ => break,
            };
            self.pos += 1;
            let rhs = self.unary(depth)?;
            lhs = Ast::binary(op, lhs, rhs, self.loc(start));
        }
        Ok(lhs)
    }

    fn unary(&mut self, depth: usize) -> Result<Ast, ParseError> {
        if depth > MAX_DEPTH {
            return Err(self.error(self.pos, "expression nested too deeply"));
        }
        if self.peek() == Some(b'-') {
            let start = self.pos;
            self.pos += 1;
            let inner = self.unary(depth + 1)?;
            return Ok(Ast::new(AstKind::Neg(Box::new(inner)), self.loc(start)));
        }
        if self.peek() == Some(b'+') {
            self.pos += 1;
            return self.unary(depth + 1);
        }
        self.postfix(depth)
    }

    fn postfix(&mut self, depth: usize) -> Result<Ast, ParseError> {
        let start = self.peek().map(|_| self.pos).unwrap_or(self.pos);
        let mut e = self.primary(depth)?;
        while self.peek() == Some(b'.') {
            let dot = self.pos;
            self.pos += 1;
            let Some(name) = self.ident() else {
                return Err(self.error(dot, "expected a name after `.`"));
            };
            if self.peek() == Some(b'(') {
                self.pos += 1;
                let mut args = vec![e];
                args.extend(self.args(depth)?);
                e = Ast::call(name, args, self.loc(start));
            } else if let AstKind::Symbol(s) = &e.kind {
                e = Ast::symbol(format!("{s}.{name}"), e.loc);
            } else {
                return Err(self.error(
                    dot,
                    &format!("`.{name}` is a field of something that is not a parameter struct"),
                ));
            }
        }
        Ok(e)
    }

    /// Arguments after an opening `(`, through the closing `)`.
    fn args(&mut self, depth: usize) -> Result<Vec<Ast>, ParseError> {
        let mut args = Vec::new();
        if self.eat(b')') {
            return Ok(args);
        }
        loop {
            args.push(self.expr(depth + 1)?);
            if self.eat(b')') {
                return Ok(args);
            }
            if !self.eat(b',') {
                return Err(self.error(self.pos, "expected `,` or `)`"));
            }
        }
    }

    fn ident(&mut self) -> Option<String> {
        self.skip_ws();
        let start = self.pos;
        let first = *self.src.get(self.pos)?;
        if !(first.is_ascii_alphabetic() || first == b'_') {
            return None;
        }
        while self.pos < self.src.len()
            && (self.src[self.pos].is_ascii_alphanumeric() || self.src[self.pos] == b'_')
        {
            self.pos += 1;
        }
        self.text.get(start..self.pos).map(str::to_string)
    }

    fn primary(&mut self, depth: usize) -> Result<Ast, ParseError> {
        let Some(c) = self.peek() else {
            return Err(self.error(
                self.pos,
                "expected an expression, found the end of the input",
            ));
        };
        let start = self.pos;
        if c == b'(' {
            self.pos += 1;
            let e = self.expr(depth + 1)?;
            if !self.eat(b')') {
                return Err(self.error(self.pos, "expected `)`"));
            }
            return Ok(e);
        }
        if c.is_ascii_digit() || c == b'.' {
            return self.number(start);
        }
        if let Some(name) = self.ident() {
            if self.peek() == Some(b'(') {
                self.pos += 1;
                let args = self.args(depth)?;
                return Ok(Ast::call(name, args, self.loc(start)));
            }
            return Ok(Ast::symbol(name, self.loc(start)));
        }
        Err(self.error(start, &format!("unexpected `{}`", self.rest_token())))
    }

    fn number(&mut self, start: usize) -> Result<Ast, ParseError> {
        let s = self.src;
        let mut i = self.pos;
        let digits = |i: &mut usize| {
            while *i < s.len() && (s[*i].is_ascii_digit() || s[*i] == b'_') {
                *i += 1;
            }
        };
        digits(&mut i);
        // A `.` followed by a letter is a method call on an integer (`2.powi`), not a fraction.
        if i < s.len()
            && s[i] == b'.'
            && !s
                .get(i + 1)
                .is_some_and(|c| c.is_ascii_alphabetic() || *c == b'_')
        {
            i += 1;
            digits(&mut i);
        }
        if i < s.len() && (s[i] == b'e' || s[i] == b'E') {
            let mut j = i + 1;
            if j < s.len() && (s[j] == b'+' || s[j] == b'-') {
                j += 1;
            }
            if j < s.len() && s[j].is_ascii_digit() {
                i = j;
                digits(&mut i);
            }
        }
        // Type suffix such as f64.
        while i < s.len() && (s[i].is_ascii_alphanumeric() || s[i] == b'_') {
            i += 1;
        }
        self.pos = i;
        let text = self.text.get(start..i).unwrap_or("").to_string();
        Ok(Ast::number(text, self.loc(start)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape(a: &Ast) -> String {
        match &a.kind {
            AstKind::Number(n) => n.clone(),
            AstKind::Symbol(s) => s.clone(),
            AstKind::Neg(x) => format!("(-{})", shape(x)),
            AstKind::Binary(op, l, r) => {
                let o = match op {
                    BinOp::Add => "+",
                    BinOp::Sub => "-",
                    BinOp::Mul => "*",
                    BinOp::Div => "/",
                };
                format!("({} {o} {})", shape(l), shape(r))
            }
            AstKind::Call(f, args) => {
                format!(
                    "{f}[{}]",
                    args.iter().map(shape).collect::<Vec<_>>().join(", ")
                )
            }
        }
    }

    #[test]
    fn precedence_and_associativity() {
        assert_eq!(
            shape(&parse_expr("a - b - c * d / e").unwrap()),
            "((a - b) - ((c * d) / e))"
        );
        assert_eq!(shape(&parse_expr("-a * b").unwrap()), "((-a) * b)");
        assert_eq!(shape(&parse_expr("(a + b) * c").unwrap()), "((a + b) * c)");
    }

    #[test]
    fn calls_methods_fields_and_numbers() {
        let e =
            parse_expr("0.5 * m * dot(x).powi(2) + b1.kxx * theta.sin() + 1e-3 + 2.0_f64").unwrap();
        assert_eq!(
            shape(&e),
            "(((((0.5 * m) * powi[dot[x], 2]) + (b1.kxx * sin[theta])) + 1e-3) + 2.0_f64)"
        );
        assert_eq!(shape(&parse_expr("self.m").unwrap()), "self.m");
        assert_eq!(shape(&parse_expr("powi(x, -3)").unwrap()), "powi[x, (-3)]");
    }

    #[test]
    fn locations_are_byte_offsets() {
        let e = parse_expr("a +\n  bb").unwrap();
        let AstKind::Binary(_, _, rhs) = &e.kind else {
            panic!("not binary")
        };
        assert_eq!(rhs.loc, Loc(6));
        assert_eq!(line_col("a +\n  bb", 6), (2, 3));
    }

    #[test]
    fn errors() {
        assert_eq!(parse_expr("a +").unwrap_err().offset, 3);
        assert!(
            parse_expr("f(a b)")
                .unwrap_err()
                .message
                .contains("`,` or `)`")
        );
        assert!(parse_expr("x ^ 2").unwrap_err().message.contains("powi"));
        assert!(parse_expr("(a").is_err());
        assert!(parse_expr("a $").is_err());
        let deep = "(".repeat(1000) + "a" + &")".repeat(1000);
        assert!(parse_expr(&deep).is_err());
    }
}
