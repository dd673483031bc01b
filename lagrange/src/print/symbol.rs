//! LaTeX names: Greek letters, subscripts, bearing superscripts.

use std::fmt::Write;

/// A name split into LaTeX parts: base, subscript, superscript.
pub(super) struct Symbol {
    base: String,
    sub: Option<String>,
    sup: Option<String>,
}

const GREEK: [&str; 35] = [
    "alpha",
    "beta",
    "gamma",
    "delta",
    "epsilon",
    "varepsilon",
    "zeta",
    "eta",
    "theta",
    "vartheta",
    "iota",
    "kappa",
    "lambda",
    "mu",
    "nu",
    "xi",
    "pi",
    "rho",
    "sigma",
    "tau",
    "upsilon",
    "phi",
    "varphi",
    "chi",
    "psi",
    "omega",
    "Gamma",
    "Delta",
    "Theta",
    "Lambda",
    "Xi",
    "Pi",
    "Sigma",
    "Phi",
    "Omega",
];

fn latex_head(head: &str) -> String {
    if GREEK.contains(&head) {
        format!("\\{head}")
    } else if head.chars().count() == 1 {
        head.to_string()
    } else {
        format!("\\mathit{{{head}}}")
    }
}

impl Symbol {
    pub(super) fn parse(name: &str) -> Symbol {
        let (prefix, field) = match name.rsplit_once('.') {
            Some((p, f)) => (Some(p), f),
            None => (None, name),
        };
        let sup = prefix.map(|p| {
            let digits: String = p.chars().rev().take_while(char::is_ascii_digit).collect();
            if digits.is_empty() {
                format!("(\\mathrm{{{}}})", p.replace(['.', '_'], "\\_"))
            } else {
                format!("({})", digits.chars().rev().collect::<String>())
            }
        });
        let bearing_like = field.len() == 3
            && matches!(field.as_bytes()[0], b'k' | b'c')
            && field.bytes().skip(1).all(|b| b == b'x' || b == b'y');
        let trailing: String = field
            .chars()
            .rev()
            .take_while(char::is_ascii_digit)
            .collect();
        let (base, sub) = if let Some((head, tail)) = field
            .split_once('_')
            .filter(|(h, t)| !h.is_empty() && !t.is_empty())
        {
            (latex_head(head), Some(tail.replace('_', ",")))
        } else if bearing_like {
            (field[..1].to_string(), Some(field[1..].to_string()))
        } else if !trailing.is_empty() && trailing.len() < field.len() {
            let head = &field[..field.len() - trailing.len()];
            (latex_head(head), Some(trailing.chars().rev().collect()))
        } else {
            (latex_head(&field.replace('_', "\\_")), None)
        };
        Symbol { base, sub, sup }
    }

    pub(super) fn render(&self, accent: Option<&str>) -> String {
        let mut s = match accent {
            Some(a) => format!("\\{a}{{{}}}", self.base),
            None => self.base.clone(),
        };
        if let Some(sub) = &self.sub {
            let _ = write!(s, "_{{{sub}}}");
        }
        if let Some(sup) = &self.sup {
            let _ = write!(s, "^{{{sup}}}");
        }
        s
    }
}

/// The LaTeX of a name: `theta_x` → `\theta_{x}`, `m1` → `m_{1}`, `ei` → `\mathit{ei}`,
/// `omega` → `\omega`, `bearing1.kxx` → `k_{xx}^{(1)}`, `disk.m` → `m^{(\mathrm{disk})}`.
pub fn latex_symbol(name: &str) -> String {
    Symbol::parse(name).render(None)
}
