//! Lowering: surface syntax ([`Ast`]) to canonical expressions, resolving symbols.

use rustc_hash::FxHashMap as HashMap;

use crate::ast::{Ast, AstKind, BinOp, Loc};
use crate::error::{Error, ErrorKind};
use crate::expr::{Atom, Expr};
use crate::print::Names;
use crate::rational::Rational;

/// The largest number of terms an intermediate expression may have.
pub const MAX_TERMS: usize = 1_000_000;

/// What a name stands for.
#[derive(Debug, Clone, PartialEq)]
enum Meaning {
    Coordinate(u32),
    Param(u32),
    Spin,
    Time,
    Variable(u32),
    Definition(Expr),
}

impl Meaning {
    fn describe(&self) -> &'static str {
        match self {
            Meaning::Coordinate(_) => "a coordinate",
            Meaning::Param(_) => "a parameter",
            Meaning::Spin => "the spin speed",
            Meaning::Time => "the time",
            Meaning::Variable(_) => "an integration variable",
            Meaning::Definition(_) => "a definition",
        }
    }
}

/// The symbol table of a model.
#[derive(Debug, Clone, Default)]
pub struct Symbols {
    table: HashMap<String, Meaning>,
    names: Names,
}

impl Symbols {
    /// An empty table whose time symbol is `time`.
    pub fn new(time: &str) -> Self {
        let mut s = Symbols::default();
        s.names.time = time.to_string();
        s.table.insert(time.to_string(), Meaning::Time);
        s
    }

    /// The names atoms print as.
    pub fn names(&self) -> &Names {
        &self.names
    }

    fn insert(&mut self, name: &str, meaning: Meaning, loc: Loc) -> Result<(), Error> {
        if let Some(old) = self.table.get(name) {
            return Err(Error::at(
                loc,
                ErrorKind::Duplicate {
                    name: name.to_string(),
                    first: old.describe().to_string(),
                    second: meaning.describe().to_string(),
                },
            ));
        }
        self.table.insert(name.to_string(), meaning);
        Ok(())
    }

    /// Declares the next coordinate.
    pub fn add_coordinate(&mut self, name: &str, loc: Loc) -> Result<u32, Error> {
        let i = self.names.coordinates.len() as u32;
        self.insert(name, Meaning::Coordinate(i), loc)?;
        self.names.coordinates.push(name.to_string());
        Ok(i)
    }

    /// Declares the next parameter.
    pub fn add_param(&mut self, name: &str, loc: Loc) -> Result<u32, Error> {
        let i = self.names.params.len() as u32;
        self.insert(name, Meaning::Param(i), loc)?;
        self.names.params.push(name.to_string());
        Ok(i)
    }

    /// Declares the spin-speed symbol.
    pub fn set_spin(&mut self, name: &str, loc: Loc) -> Result<(), Error> {
        self.insert(name, Meaning::Spin, loc)?;
        self.names.spin = name.to_string();
        Ok(())
    }

    /// Declares an integration variable.
    pub fn add_variable(&mut self, name: &str, loc: Loc) -> Result<u32, Error> {
        let i = self.names.variables.len() as u32;
        self.insert(name, Meaning::Variable(i), loc)?;
        self.names.variables.push(name.to_string());
        Ok(i)
    }

    /// Binds a definition.
    pub fn define(&mut self, name: &str, value: Expr, loc: Loc) -> Result<(), Error> {
        self.insert(name, Meaning::Definition(value), loc)
    }

    /// The index of coordinate `name`.
    pub fn coordinate(&self, name: &str) -> Option<u32> {
        match self.table.get(strip_self(name)) {
            Some(Meaning::Coordinate(i)) => Some(*i),
            _ => None,
        }
    }

    /// The index of parameter `name`.
    pub fn param(&self, name: &str) -> Option<u32> {
        match self.table.get(strip_self(name)) {
            Some(Meaning::Param(i)) => Some(*i),
            _ => None,
        }
    }

    /// True when a spin symbol is declared.
    pub fn has_spin(&self) -> bool {
        !self.names.spin.is_empty()
    }

    fn hint(&self, name: &str) -> String {
        let best = self
            .table
            .keys()
            .map(|k| (edit_distance(k, name), k))
            .filter(|(d, k)| *d <= 2.max(k.len() / 3))
            .min();
        match best {
            Some((_, k)) => format!("; did you mean `{k}`?"),
            None => String::new(),
        }
    }

    /// Lowers an expression.
    pub fn lower(&self, ast: &Ast) -> Result<Expr, Error> {
        let e = self.lower_inner(ast)?;
        if e.len() > MAX_TERMS {
            return Err(Error::at(ast.loc, ErrorKind::TooLarge { limit: MAX_TERMS }));
        }
        Ok(e)
    }

    fn lower_inner(&self, ast: &Ast) -> Result<Expr, Error> {
        let at = |kind| Error::at(ast.loc, kind);
        match &ast.kind {
            AstKind::Number(text) => Rational::parse_decimal(text)
                .map(Expr::constant)
                .ok_or_else(|| at(ErrorKind::BadNumber { text: text.clone() })),
            AstKind::Symbol(name) => match self.table.get(strip_self(name)) {
                Some(Meaning::Coordinate(i)) => Ok(Expr::atom(Atom::Coord(*i))),
                Some(Meaning::Param(i)) => Ok(Expr::atom(Atom::Param(*i))),
                Some(Meaning::Spin) => Ok(Expr::atom(Atom::Spin)),
                Some(Meaning::Time) => Ok(Expr::atom(Atom::Time)),
                Some(Meaning::Variable(i)) => Ok(Expr::atom(Atom::Var(*i))),
                Some(Meaning::Definition(e)) => Ok(e.clone()),
                None => Err(at(ErrorKind::UnknownSymbol {
                    name: name.clone(),
                    hint: self.hint(strip_self(name)),
                })),
            },
            AstKind::Neg(inner) => Ok(-self.lower(inner)?),
            AstKind::Binary(op, lhs, rhs) => {
                let a = self.lower(lhs)?;
                let b = self.lower(rhs)?;
                match op {
                    BinOp::Add => Ok(&a + &b),
                    BinOp::Sub => Ok(&a - &b),
                    BinOp::Mul => {
                        if a.len().saturating_mul(b.len()) > MAX_TERMS {
                            return Err(at(ErrorKind::TooLarge { limit: MAX_TERMS }));
                        }
                        Ok(&a * &b)
                    }
                    BinOp::Div => Ok(&a * &self.reciprocal(&b, rhs.loc)?),
                }
            }
            AstKind::Call(name, args) => self.lower_call(name, args, ast.loc),
        }
    }

    fn reciprocal(&self, e: &Expr, loc: Loc) -> Result<Expr, Error> {
        if e.is_zero() {
            return Err(Error::at(loc, ErrorKind::DivisionByZero));
        }
        if let Some(r) = e.recip() {
            return Ok(r);
        }
        let what = self.names.text(e);
        if e.len() == 1 {
            Err(Error::at(loc, ErrorKind::NonAnalytic { what }))
        } else {
            Err(Error::at(loc, ErrorKind::BadDivision { what }))
        }
    }

    fn lower_call(&self, name: &str, args: &[Ast], loc: Loc) -> Result<Expr, Error> {
        let arity = |expected: usize| {
            if args.len() == expected {
                Ok(())
            } else {
                Err(Error::at(
                    loc,
                    ErrorKind::Arity {
                        name: name.to_string(),
                        expected,
                        got: args.len(),
                    },
                ))
            }
        };
        match name {
            "sin" | "cos" => {
                arity(1)?;
                let u = self.lower(&args[0])?;
                Ok(if name == "sin" {
                    Expr::sin(&u)
                } else {
                    Expr::cos(&u)
                })
            }
            "dot" | "ddot" => {
                arity(1)?;
                let coordinate = match &args[0].kind {
                    AstKind::Symbol(s) => self.coordinate(s),
                    _ => None,
                };
                let Some(i) = coordinate else {
                    let arg = match &args[0].kind {
                        AstKind::Symbol(s) => s.clone(),
                        _ => "an expression".to_string(),
                    };
                    return Err(Error::at(
                        args[0].loc,
                        ErrorKind::NotACoordinate {
                            func: name.to_string(),
                            arg,
                        },
                    ));
                };
                Ok(Expr::atom(if name == "dot" {
                    Atom::Vel(i)
                } else {
                    Atom::Acc(i)
                }))
            }
            "powi" | "powf" => {
                arity(2)?;
                let base = self.lower(&args[0])?;
                let exp = self.lower(&args[1])?;
                let n = exp
                    .as_constant()
                    .and_then(|r| r.to_i32())
                    .filter(|n| n.unsigned_abs() <= 64)
                    .ok_or_else(|| Error::at(args[1].loc, ErrorKind::NonIntegerPower))?;
                let base = if n < 0 {
                    self.reciprocal(&base, args[0].loc)?
                } else {
                    base
                };
                let estimate = (base.len() as f64).powi(n.abs().min(8));
                if base.len() > 1 && estimate > MAX_TERMS as f64 {
                    return Err(Error::at(loc, ErrorKind::TooLarge { limit: MAX_TERMS }));
                }
                Ok(base.pow_u(n.unsigned_abs()))
            }
            "diff" => {
                arity(2)?;
                let var = self.variable_arg(&args[1])?;
                let f = self.lower(&args[0])?;
                Ok(crate::calculus::diff(&f, &var))
            }
            "integrate" => {
                arity(4)?;
                let var = self.variable_arg(&args[1])?;
                let f = self.lower(&args[0])?;
                let lo = self.lower(&args[2])?;
                let hi = self.lower(&args[3])?;
                crate::calculus::integrate(&f, &var, &lo, &hi)
                    .map_err(|k| Error::at(args[0].loc, k))
            }
            _ => Err(Error::at(
                loc,
                ErrorKind::UnsupportedFunction {
                    name: name.to_string(),
                },
            )),
        }
    }
}

impl Symbols {
    /// The integration variable an argument names (`z` in `integrate(f, z, a, b)`).
    fn variable_arg(&self, arg: &Ast) -> Result<Atom, Error> {
        if let AstKind::Symbol(s) = &arg.kind
            && let Some(Meaning::Variable(i)) = self.table.get(strip_self(s))
        {
            return Ok(Atom::Var(*i));
        }
        let name = match &arg.kind {
            AstKind::Symbol(s) => s.clone(),
            _ => "an expression".to_string(),
        };
        Err(Error::at(arg.loc, ErrorKind::NotAVariable { arg: name }))
    }
}

fn strip_self(name: &str) -> &str {
    name.strip_prefix("self.").unwrap_or(name)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let cost = usize::from(ca != *cb);
            cur[j + 1] = (prev[j] + cost).min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sym(s: &str) -> Ast {
        Ast::symbol(s, Loc(7))
    }
    fn num(s: &str) -> Ast {
        Ast::number(s, Loc(0))
    }

    fn table() -> Symbols {
        let mut s = Symbols::new("t");
        s.add_coordinate("x", Loc(0)).unwrap();
        s.add_param("m", Loc(0)).unwrap();
        s.add_param("b.kxx", Loc(0)).unwrap();
        s
    }

    #[test]
    fn symbols_resolve() {
        let s = table();
        assert_eq!(s.lower(&sym("x")).unwrap(), Expr::atom(Atom::Coord(0)));
        assert_eq!(s.lower(&sym("self.m")).unwrap(), Expr::atom(Atom::Param(0)));
        assert_eq!(s.lower(&sym("b.kxx")).unwrap(), Expr::atom(Atom::Param(1)));
        assert_eq!(s.lower(&sym("t")).unwrap(), Expr::atom(Atom::Time));
        let err = s.lower(&sym("xx")).unwrap_err();
        assert_eq!(err.loc, Some(Loc(7)));
        assert!(err.to_string().contains("did you mean `x`"), "{err}");
    }

    #[test]
    fn duplicates_are_rejected() {
        let mut s = table();
        let e = s.add_param("x", Loc(3)).unwrap_err();
        assert_eq!(e.loc, Some(Loc(3)));
        assert!(matches!(e.kind, ErrorKind::Duplicate { .. }));
    }

    #[test]
    fn division_and_powers() {
        let s = table();
        let half_over_m = Ast::binary(BinOp::Div, num("0.5"), sym("m"), Loc(0));
        let e = s.lower(&half_over_m).unwrap();
        let expect = Expr::atom(Atom::Param(0))
            .recip_monomial()
            .unwrap()
            .scale(&Rational::new(1, 2));
        assert_eq!(e, expect);
        let sq = Ast::call("powi", vec![sym("x"), num("2")], Loc(0));
        assert_eq!(s.lower(&sq).unwrap(), Expr::atom(Atom::Coord(0)).pow_u(2));
        let bad = Ast::call("powi", vec![sym("x"), num("0.5")], Loc(0));
        assert!(matches!(
            s.lower(&bad).unwrap_err().kind,
            ErrorKind::NonIntegerPower
        ));
        // A sum of parameters is a divisor (the reciprocal atom); a sum with a coordinate
        // is not.
        let by_sum = Ast::binary(
            BinOp::Div,
            num("1"),
            Ast::binary(BinOp::Add, sym("m"), num("1"), Loc(0)),
            Loc(0),
        );
        let r = s.lower(&by_sum).unwrap();
        let one_plus_m = &Expr::one() + &Expr::atom(Atom::Param(0));
        assert_eq!(r, one_plus_m.recip().unwrap());
        let by_sum_x = Ast::binary(
            BinOp::Div,
            num("1"),
            Ast::binary(BinOp::Add, sym("m"), sym("x"), Loc(0)),
            Loc(0),
        );
        assert!(matches!(
            s.lower(&by_sum_x).unwrap_err().kind,
            ErrorKind::BadDivision { .. }
        ));
        let by_x = Ast::binary(BinOp::Div, num("1"), sym("x"), Loc(0));
        assert!(matches!(
            s.lower(&by_x).unwrap_err().kind,
            ErrorKind::NonAnalytic { .. }
        ));
    }

    #[test]
    fn calls() {
        let s = table();
        let v = Ast::call("dot", vec![sym("x")], Loc(0));
        assert_eq!(s.lower(&v).unwrap(), Expr::atom(Atom::Vel(0)));
        let bad = Ast::call("dot", vec![sym("m")], Loc(0));
        assert!(matches!(
            s.lower(&bad).unwrap_err().kind,
            ErrorKind::NotACoordinate { .. }
        ));
        // diff(f, z): the derivative along an integration variable.
        let mut with_z = table();
        with_z.add_variable("z", Loc(0)).unwrap();
        let z2 = Ast::binary(
            BinOp::Mul,
            sym("m"),
            Ast::call("powi", vec![sym("z"), num("3")], Loc(0)),
            Loc(0),
        );
        let d = with_z
            .lower(&Ast::call("diff", vec![z2, sym("z")], Loc(0)))
            .unwrap();
        let z = Expr::atom(Atom::Var(0));
        assert_eq!(
            d,
            &Expr::int(3) * &(&Expr::atom(Atom::Param(0)) * &(&z * &z))
        );
        let bad = Ast::call("diff", vec![sym("x"), sym("m")], Loc(5));
        assert!(matches!(
            with_z.lower(&bad).unwrap_err().kind,
            ErrorKind::NotAVariable { .. }
        ));
        let f = Ast::call("sqrt", vec![sym("m")], Loc(4));
        let err = s.lower(&f).unwrap_err();
        assert!(matches!(err.kind, ErrorKind::UnsupportedFunction { .. }));
        assert_eq!(err.loc, Some(Loc(4)));
    }
}
