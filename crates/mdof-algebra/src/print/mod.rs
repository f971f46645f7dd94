//! Printing exact expressions the way a lecturer writes them: in the problem-file
//! syntax (`96*E*I*(17 - 5*sqrt(11))/(7*L^3*m)`, parses back to the same value) and in
//! LaTeX (`\frac{96 E I \left(17 - 5 \sqrt{11}\right)}{7 L^{3} m}`) and presentation MathML
//! (the same structure as elements: `<mfrac>`, `<msqrt>`, `<msup>`, ...).

mod collect;
mod mathml;
mod tree;

pub use collect::{collect, combination, piece, Collected};

pub use mathml::{
    escape as xml_escape, greek_letter, index as mathml_index, mathml_power, mathml_symbol,
    tall as mathml_tall,
};
pub use tree::{tree_latex, tree_mathml};

use crate::poly::{Monomial, Poly, Q};
use crate::ratfunc::RatFunc;
use crate::var::{Func, Var};
use num_traits::One;
use std::cmp::Ordering;

/// The output syntaxes.
#[derive(Copy, Clone, PartialEq, Eq, Debug)]
pub enum Style {
    /// The problem-file syntax: parses back to the same value.
    Text,
    /// LaTeX math, without delimiters.
    Latex,
    /// Presentation MathML elements, without the `<math>` element around them.
    MathMl,
}

/// Problem-file syntax.
pub fn text(f: &RatFunc) -> String {
    Printer::new(Style::Text).ratfunc(f)
}

/// Problem-file syntax with a sum led by a positive term (`b*k2 - a*k1`), as a coefficient
/// of the equations of motion is written: the form of a key's matrix entries and strings.
pub fn text_led(f: &RatFunc) -> String {
    Printer::new(Style::Text).positive_first().ratfunc(f)
}

/// LaTeX math (without delimiters).
pub fn latex(f: &RatFunc) -> String {
    Printer::new(Style::Latex).ratfunc(f)
}

/// A polynomial in the problem-file syntax, as a plain sum.
pub fn poly_text(p: &Poly) -> String {
    Printer::new(Style::Text).poly(p)
}

/// A printer, optionally with a main variable whose powers lead each term.
#[derive(Clone, Debug)]
pub struct Printer {
    /// The output syntax.
    pub style: Style,
    /// The variable whose descending powers order the terms, if any.
    pub main: Option<Var>,
    /// Whether a sum leads with a positive term (`b*k2 - a*k1`), as a coefficient is
    /// written; the terms keep their order otherwise.
    positive_first: bool,
}

/// Natural order of names: by character code (capitals first, as is usual in CAS output),
/// digit runs by value (`k2` before `k10`). Variables sort by this order of their names.
pub fn compare_names(a: &str, b: &str) -> Ordering {
    crate::var::sort_key(a).cmp(&crate::var::sort_key(b))
}

/// The rank of a variable within a printed term: numbers first, then symbols, then functions.
fn rank(v: Var) -> u8 {
    if v.is_numeric() {
        0
    } else if v.is_kernel() {
        2
    } else {
        1
    }
}

/// Print order of the variables of a term: by rank, then by name.
fn compare_vars(a: Var, b: Var) -> Ordering {
    rank(a).cmp(&rank(b)).then_with(|| a.cmp_by_name(b))
}

/// A monomial's pairs in print order. A monomial holds its symbols, then its kernels,
/// each by name, so only the numeric ones (`pi`, `sqrt(2)`) move: to the front.
fn sorted_pairs(m: &Monomial) -> Vec<(Var, u32)> {
    let mut v = m.pairs().to_vec();
    if v.iter().any(|p| p.0.is_numeric()) {
        v.sort_by(|a, b| compare_vars(a.0, b.0));
    }
    v
}

impl Printer {
    /// A printer without a main variable.
    pub fn new(style: Style) -> Self {
        Printer {
            style,
            main: None,
            positive_first: false,
        }
    }
    /// A printer with a main variable, or none.
    pub fn with_main_opt(style: Style, main: Option<Var>) -> Self {
        Printer {
            style,
            main,
            positive_first: false,
        }
    }
    /// The same printer, its sums led by a positive term where they have one.
    pub fn positive_first(&self) -> Self {
        Printer {
            positive_first: true,
            ..self.clone()
        }
    }
    /// A printer whose terms go by descending powers of `main`, which closes each term.
    pub fn with_main(style: Style, main: Var) -> Self {
        Printer {
            style,
            main: Some(main),
            positive_first: false,
        }
    }

    /// Print order of terms: main variable's power descending, then the symbols
    /// lexicographically (by name), then numeric kernels ascending.
    fn compare_terms(&self, a: &Monomial, b: &Monomial) -> Ordering {
        if let Some(v) = self.main {
            let o = b.degree(v).cmp(&a.degree(v));
            if o != Ordering::Equal {
                return o;
            }
        }
        let main = self.main;
        // a monomial's non-numeric variables are already in print order
        let keep = |p: &&(Var, u32)| !p.0.is_numeric() && Some(p.0) != main;
        let (mut sa, mut sb) = (a.pairs().iter().filter(keep), b.pairs().iter().filter(keep));
        loop {
            match (sa.next(), sb.next()) {
                (None, None) => break,
                (Some(_), None) => return Ordering::Less,
                (None, Some(_)) => return Ordering::Greater,
                (Some(x), Some(y)) => {
                    if x.0 != y.0 {
                        return compare_vars(x.0, y.0);
                    }
                    if x.1 != y.1 {
                        return y.1.cmp(&x.1);
                    }
                }
            }
        }
        let numeric = |m: &Monomial| {
            m.pairs()
                .iter()
                .filter(|p| p.0.is_numeric())
                .map(|p| p.1)
                .sum::<u32>()
        };
        numeric(a).cmp(&numeric(b))
    }

    fn ordered_terms<'p>(&self, p: &'p Poly) -> Vec<&'p (Monomial, Q)> {
        let mut terms: Vec<&(Monomial, Q)> = p.terms().iter().collect();
        let has_numeric = terms
            .iter()
            .any(|t| t.0.pairs().iter().any(|p| p.0.is_numeric()));
        if has_numeric {
            terms.sort_by(|x, y| self.compare_terms(&x.0, &y.0));
        } else if let Some(v) = self.main {
            // without numbers the polynomial's own (lexicographic, by name) order is the
            // print order once the main variable's powers lead
            terms.sort_by_key(|t| std::cmp::Reverse(t.0.degree(v)));
        }
        if self.positive_first && terms.len() > 1 && terms[0].1.is_negative() {
            // the positive terms first, each part in its order: `b*k2 - a*k1`; terms with
            // a kernel (`sqrt(Delta)`) stay at the end where the symbols alone have a
            // positive term to lead
            let kernel = |t: &&(Monomial, Q)| t.0.pairs().iter().any(|p| p.0.is_kernel());
            let plain_leads = terms.iter().any(|t| !kernel(t) && !t.1.is_negative());
            let (tail, rest): (Vec<_>, Vec<_>) =
                terms.into_iter().partition(|t| plain_leads && kernel(t));
            let (mut plus, minus): (Vec<_>, Vec<_>) =
                rest.into_iter().partition(|t| !t.1.is_negative());
            plus.extend(minus);
            plus.extend(tail);
            return plus;
        }
        // among purely numeric terms, a positive one leads: `sqrt(2) - 1`, not `-1 + sqrt(2)`
        let numeric = |m: &Monomial| m.pairs().iter().all(|p| p.0.is_numeric());
        if terms.len() > 1 && terms.iter().all(|t| numeric(&t.0)) && terms[0].1.is_negative() {
            if let Some(i) = terms.iter().position(|t| !t.1.is_negative()) {
                let t = terms.remove(i);
                terms.insert(0, t);
            }
        }
        terms
    }

    /// A variable: its name (LaTeX: Greek letters, subscripts, dots), or its kernel.
    pub fn name(&self, v: Var) -> String {
        match v.as_kernel() {
            Some(k) => {
                let arg = self.ratfunc(&k.arg);
                match self.style {
                    Style::Text => format!("{}({})", k.func.name(), arg),
                    Style::Latex => match k.func {
                        Func::Sqrt => format!("\\sqrt{{{arg}}}"),
                        Func::Exp => format!("e^{{{arg}}}"),
                        f => format!("\\{}\\left({}\\right)", f.name(), arg),
                    },
                    Style::MathMl => match k.func {
                        Func::Sqrt => format!("<msqrt>{arg}</msqrt>"),
                        Func::Exp => format!("<msup><mi>e</mi><mrow>{arg}</mrow></msup>"),
                        f => format!(
                            "<mrow><mi>{}</mi><mo>&#x2061;</mo>{}</mrow>",
                            f.name(),
                            mathml::paren(&arg)
                        ),
                    },
                }
            }
            None => {
                let n = v.name();
                match self.style {
                    Style::Text => n.to_string(),
                    Style::Latex => latex_symbol(n),
                    Style::MathMl => mathml_symbol(n),
                }
            }
        }
    }

    fn power(&self, v: Var, e: u32) -> String {
        if e == 1 {
            return self.name(v);
        }
        match self.style {
            Style::Text => format!("{}^{e}", self.name(v)),
            Style::Latex => {
                let base = self.name(v);
                if v.as_kernel().is_some_and(|k| k.func != Func::Sqrt) {
                    format!("\\left({base}\\right)^{{{e}}}")
                } else if base.contains('^')
                    || base.starts_with("\\dot")
                    || base.starts_with("\\ddot")
                {
                    format!("{{{base}}}^{{{e}}}")
                } else {
                    format!("{base}^{{{e}}}")
                }
            }
            Style::MathMl => {
                let exponent = format!("<mn>{e}</mn>");
                match v.as_kernel() {
                    Some(k) if k.func != Func::Sqrt => {
                        format!("<msup>{}{exponent}</msup>", mathml::paren(&self.name(v)))
                    }
                    Some(_) => format!("<msup>{}{exponent}</msup>", self.name(v)),
                    None => mathml_power(v.name(), &exponent),
                }
            }
        }
    }

    /// The factors of a monomial, joined.
    pub fn monomial(&self, m: &Monomial) -> String {
        let mut s = String::new();
        self.push_monomial(&mut s, m);
        s
    }

    fn push_monomial(&self, out: &mut String, m: &Monomial) {
        let sep = self.times();
        let plain = self.main.is_none() && !m.pairs().iter().any(|p| p.0.is_numeric());
        if plain {
            // already in print order
            for (i, &(v, e)) in m.pairs().iter().enumerate() {
                if i > 0 {
                    out.push_str(sep);
                }
                self.push_power(out, v, e);
            }
            return;
        }
        let mut pairs = sorted_pairs(m);
        if let Some(main) = self.main {
            // the main variable closes the term: 12*M^2*k*lambda^2
            pairs.sort_by_key(|p| p.0 == main);
        }
        for (i, &(v, e)) in pairs.iter().enumerate() {
            if i > 0 {
                out.push_str(sep);
            }
            self.push_power(out, v, e);
        }
    }

    fn push_power(&self, out: &mut String, v: Var, e: u32) {
        // in text, a symbol (and without a main variable, a kernel) is its stored name
        if self.style == Style::Text && (!v.is_kernel() || self.main.is_none()) {
            out.push_str(v.name());
            if e != 1 {
                use std::fmt::Write;
                // writing to a String cannot fail
                let _ = write!(out, "^{e}");
            }
        } else {
            out.push_str(&self.power(v, e));
        }
    }

    /// A term with a non-negative coefficient, the sign printed by the caller.
    fn unsigned_term(&self, m: &Monomial, c: &Q) -> String {
        let c = c.abs();
        let (p, q) = (c.numer(), c.denom());
        match self.style {
            Style::Text => {
                let mut s = String::new();
                if m.is_one() {
                    s.push_str(&p.to_string());
                } else {
                    if !p.is_one() {
                        s.push_str(&p.to_string());
                        s.push('*');
                    }
                    self.push_monomial(&mut s, m);
                }
                if !q.is_one() {
                    s.push('/');
                    s.push_str(&q.to_string());
                }
                s
            }
            Style::Latex | Style::MathMl => {
                let factors = self.monomial(m);
                let top = if factors.is_empty() {
                    self.number(p)
                } else if p.is_one() {
                    factors
                } else {
                    format!("{}{}{factors}", self.number(p), self.times())
                };
                if q.is_one() {
                    top
                } else if self.style == Style::Latex {
                    format!("\\frac{{{top}}}{{{q}}}")
                } else {
                    format!("<mfrac><mrow>{top}</mrow><mn>{q}</mn></mfrac>")
                }
            }
        }
    }

    /// A number of the style: `<mn>` in MathML, as is otherwise.
    fn number(&self, n: impl std::fmt::Display) -> String {
        match self.style {
            Style::MathMl => format!("<mn>{n}</mn>"),
            _ => n.to_string(),
        }
    }

    /// `-s`, a negated term or quotient.
    fn negated(&self, s: &str) -> String {
        match self.style {
            Style::MathMl => format!("<mrow><mo>&#x2212;</mo>{s}</mrow>"),
            _ => format!("-{s}"),
        }
    }

    /// Join signed pieces: `a + b - c`.
    fn join_signed(&self, pieces: Vec<(bool, String)>) -> String {
        if self.style == Style::MathMl {
            return mathml::join_signed(pieces);
        }
        let mut s = String::new();
        for (i, (negative, body)) in pieces.into_iter().enumerate() {
            if i == 0 {
                if negative {
                    s.push('-');
                }
            } else {
                s.push_str(if negative { " - " } else { " + " });
            }
            s.push_str(&body);
        }
        if s.is_empty() {
            s.push('0');
        }
        s
    }

    /// The terms of a polynomial in print order, each with its sign apart.
    pub fn signed_terms(&self, p: &Poly) -> Vec<(bool, String)> {
        self.ordered_terms(p)
            .into_iter()
            .map(|(m, c)| (c.is_negative(), self.unsigned_term(m, c)))
            .collect()
    }

    /// A polynomial as a signed sum of terms in print order.
    pub fn poly(&self, p: &Poly) -> String {
        let pieces = self
            .ordered_terms(p)
            .into_iter()
            .map(|(m, c)| (c.is_negative(), self.unsigned_term(m, c)))
            .collect();
        self.join_signed(pieces)
    }

    fn paren(&self, s: &str) -> String {
        match self.style {
            Style::Text => format!("({s})"),
            Style::Latex => format!("\\left({s}\\right)"),
            Style::MathMl => mathml::paren(s),
        }
    }

    /// A polynomial as a factor of a product: parenthesised when it is a sum.
    pub fn poly_factor(&self, p: &Poly) -> String {
        if p.len() > 1 {
            self.paren(&self.poly(p))
        } else {
            self.poly(p)
        }
    }

    /// A rational function: the numerator's content factored out over the denominator.
    pub fn ratfunc(&self, f: &RatFunc) -> String {
        let (num, den) = (f.num(), f.den());
        if num.is_zero() {
            return self.number(0);
        }
        let numeric = |p: &Poly| {
            p.terms()
                .iter()
                .any(|(m, _)| m.pairs().iter().any(|x| x.0.is_numeric()))
        };
        if den.is_one() && !(num.len() > 1 && numeric(num)) {
            if self.positive_first && num.len() > 1 {
                if let Some(s) = content_out(self, num) {
                    return s;
                }
            }
            return self.poly(num);
        }
        let den_monomial = den.is_monomial();
        if num.is_monomial() && den_monomial {
            let (m, c) = &num.terms()[0];
            let s = self.fraction(&Poly::term(m.clone(), c.abs()), den);
            return if c.is_negative() { self.negated(&s) } else { s };
        }
        let content = num.content();
        let mono = num.monomial_content();
        let trivial = content.is_one() && mono.is_one();
        if den_monomial && trivial {
            let pieces = self
                .ordered_terms(num)
                .into_iter()
                .map(|(m, c)| {
                    let t = RatFunc::new(Poly::term(m.clone(), c.abs()), den.clone());
                    (c.is_negative(), self.ratfunc(&t))
                })
                .collect();
            return self.join_signed(pieces);
        }
        // factor the numerator's content out: g*(pp)/den
        let mono_poly = Poly::term(mono.clone(), Q::one());
        let mut pp = num
            .exact_div(&mono_poly)
            .expect("monomial content divides")
            .scale(&content.recip());
        let mut g = content;
        let lead_negative = self
            .ordered_terms(&pp)
            .first()
            .is_some_and(|t| t.1.is_negative());
        if lead_negative {
            pp = pp.neg();
            g = -g;
        }
        let negative = g.is_negative();
        let g = g.abs();
        let head = self.unsigned_term(&mono, &Q::from_integer(g.numer()));
        // a fraction bar groups its numerator: `\frac{\sqrt{17} - 3}{4}`, not
        // `\frac{\left(\sqrt{17} - 3\right)}{4}` (text keeps the brackets `/` needs)
        let bottom = den.scale(&Q::from_integer(g.denom()));
        let alone_over_bar =
            self.style != Style::Text && head == self.number(1) && !bottom.is_one();
        let inner = if pp.is_one() {
            String::new()
        } else if alone_over_bar {
            self.poly(&pp)
        } else {
            self.poly_factor(&pp)
        };
        let top = if inner.is_empty() {
            head
        } else if head == self.number(1) {
            inner
        } else {
            format!("{head}{}{inner}", self.times())
        };
        let s = self.quotient(top, &bottom);
        if negative {
            self.negated(&s)
        } else {
            s
        }
    }

    /// top/den for a non-negative single-term numerator.
    fn fraction(&self, top: &Poly, den: &Poly) -> String {
        let (m, c) = &top.terms()[0];
        let head = self.unsigned_term(m, &Q::from_integer(c.numer()));
        self.quotient(head, &den.scale(&Q::from_integer(c.denom())))
    }

    /// The multiplication sign of the style.
    fn times(&self) -> &'static str {
        match self.style {
            Style::Text => "*",
            Style::Latex => " ",
            Style::MathMl => "",
        }
    }

    /// top / bottom, or just top when bottom is 1.
    fn quotient(&self, top: String, bottom: &Poly) -> String {
        if bottom.is_one() {
            return top;
        }
        match self.style {
            Style::Text => format!("{}/{}", top, self.text_denominator(bottom)),
            Style::Latex => format!("\\frac{{{}}}{{{}}}", top, self.poly(bottom)),
            Style::MathMl => format!(
                "<mfrac><mrow>{top}</mrow><mrow>{}</mrow></mfrac>",
                self.poly(bottom)
            ),
        }
    }

    fn text_denominator(&self, den: &Poly) -> String {
        let needs_paren = den.len() > 1 || {
            let (m, c) = &den.terms()[0];
            m.pairs().len() + usize::from(!c.is_one()) > 1
        };
        let s = self.poly(den);
        if needs_paren {
            format!("({s})")
        } else {
            s
        }
    }
}

impl Printer {
    /// A factorisation as its content times its factors.
    pub fn factorisation(&self, f: &crate::factor::Factorisation) -> String {
        let factors: Vec<(Poly, u32)> = f
            .factors
            .iter()
            .map(|x| (x.poly.clone(), x.multiplicity))
            .collect();
        self.product(&f.content, &factors)
    }

    /// coefficient * f1^e1 * f2^e2 ...: `-M*lambda*(2*M*lambda - k)*(2*M*lambda - 5*k)`.
    pub fn product(&self, coefficient: &RatFunc, factors: &[(Poly, u32)]) -> String {
        if factors.is_empty() {
            return self.ratfunc(coefficient);
        }
        let only = factors.len() == 1 && factors[0].1 == 1;
        let mut parts: Vec<String> = Vec::new();
        let num = coefficient.num();
        let g = num.content();
        let negative = num.leading_coeff().is_negative();
        let rest = num.scale(&g.recip());
        let rest = if negative { rest.neg() } else { rest };
        if !g.numer().is_one() {
            parts.push(self.number(g.numer()));
        }
        if !rest.is_one() {
            let mono = rest.monomial_content();
            if !mono.is_one() {
                parts.push(self.monomial(&mono));
            }
            let pp = rest
                .exact_div(&Poly::term(mono, Q::one()))
                .expect("monomial content divides");
            if !pp.is_one() {
                parts.push(self.poly_factor(&pp));
            }
        }
        let bare =
            parts.is_empty() && !negative && coefficient.den().is_one() && g.denom().is_one();
        for (f, e) in factors {
            let body = if only && bare {
                self.poly(f)
            } else {
                self.poly_factor(f)
            };
            parts.push(match (e, self.style) {
                (1, _) => body,
                (e, Style::Text) => format!("{body}^{e}"),
                (e, Style::Latex) => format!("{body}^{{{e}}}"),
                (e, Style::MathMl) => format!("<msup><mrow>{body}</mrow><mn>{e}</mn></msup>"),
            });
        }
        let den = coefficient.den().scale(&Q::from_integer(g.denom()));
        let s = self.quotient(parts.join(self.times()), &den);
        if negative {
            self.negated(&s)
        } else {
            s
        }
    }
}

const GREEK: &[&str] = &[
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
    "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi",
    "Omega", "varphi", "vartheta",
];

/// A symbol's parts: its stem, its subscript (a trailing number or what follows `_`) and
/// its number of primes (`theta1'` is `theta`, `1`, 1).
pub(crate) fn symbol_parts(name: &str) -> (&str, Option<&str>, usize) {
    let primes = name.chars().rev().take_while(|&c| c == '\'').count();
    let base = &name[..name.len() - primes];
    let (stem, sub) = match base.find('_') {
        Some(i) => (&base[..i], Some(&base[i + 1..])),
        None => {
            let digits = base
                .chars()
                .rev()
                .take_while(|c| c.is_ascii_digit())
                .count();
            if digits > 0 && digits < base.len() {
                (
                    &base[..base.len() - digits],
                    Some(&base[base.len() - digits..]),
                )
            } else {
                (base, None)
            }
        }
    };
    (stem, sub.filter(|s| !s.is_empty()), primes)
}

/// A symbol in LaTeX: Greek names as letters, a trailing number or `_x` as a subscript,
/// primes as dots (`theta1'` is `\dot{\theta}_{1}`).
pub fn latex_symbol(name: &str) -> String {
    let (stem, sub, primes) = symbol_parts(name);
    let stem_tex = if GREEK.contains(&stem) {
        format!("\\{stem}")
    } else if stem.chars().count() > 1 {
        // one name of several letters, italic like a one-letter name (`64 \mathit{ma}`
        // reads as the parameter ma, not m times a, and not as an upright word)
        format!("\\mathit{{{stem}}}")
    } else {
        stem.to_string()
    };
    let dotted = match primes {
        0 => stem_tex,
        1 => format!("\\dot{{{stem_tex}}}"),
        2 => format!("\\ddot{{{stem_tex}}}"),
        n => format!("{stem_tex}^{{({n})}}"),
    };
    match sub {
        Some(s) => {
            let s = if s.chars().all(|c| c.is_ascii_alphanumeric()) {
                s.to_string()
            } else {
                s.replace('_', "\\_")
            };
            format!("{dotted}_{{{s}}}")
        }
        None => dotted,
    }
}

/// `sum_j c_j * name_j`, the coefficients printed as factors: `m1*x1'' + (k1 + k2)*x1 - k2*x2`.
pub fn linear_combination(printer: &Printer, terms: &[(RatFunc, String)]) -> String {
    combination(printer, terms)
}

/// A coefficient as a factor: None for 1, its sign apart (a single term's, or a sum's
/// whose terms are all negative: `-(k1 + k2)`); sums parenthesised, led by a positive
/// term (`(b*k2 - a*k1)`).
pub fn signed_coefficient(printer: &Printer, c: &RatFunc) -> (bool, Option<String>) {
    let printer = printer.positive_first();
    let single = c.num().is_monomial();
    let negative = c.num().terms().iter().all(|(_, q)| q.is_negative());
    let c = if negative { c.neg() } else { c.clone() };
    if c.is_one() {
        return (negative, None);
    }
    if !single && led_as_product(&c) {
        if let Some(s) = content_out(&printer, c.num()) {
            return (negative, Some(s));
        }
    }
    let s = printer.ratfunc(&c);
    (negative, Some(if single { s } else { printer.paren(&s) }))
}

/// What the terms of a sum have in common in its symbols, and the rest: `L1^2*(m1 + m2)`,
/// `-L1^2*(m1 + m2)` when every term is negative (with an integer content too,
/// `2*L*(k1 + k2)`). None when they share no symbol, when a number (`sqrt(2)`) is among
/// them, or when the rest would have fractions (`L*(L*k*x^2/2 - ...)` reads worse than
/// the sum).
fn content_split(p: &Poly) -> Option<(Poly, Poly)> {
    let common = p.monomial_content();
    if p.len() < 2 || common.is_one() || common.pairs().iter().any(|(v, _)| v.is_numeric()) {
        return None;
    }
    let k = p.content();
    if !k.is_integer() {
        return None;
    }
    // every term negative: the sign goes with the factor in front
    let k = if p.terms().iter().all(|(_, c)| c.is_negative()) {
        -k
    } else {
        k
    };
    let outside = Poly::term(common, k);
    let rest = p.exact_div(&outside)?;
    Some((outside, rest))
}

/// Whether a sum prints as a product (`L1^2*(m1 + m2)`), so needs no brackets as a factor.
pub fn led_as_product(f: &RatFunc) -> bool {
    let numeric = f
        .num()
        .terms()
        .iter()
        .any(|(m, _)| m.pairs().iter().any(|x| x.0.is_numeric()));
    f.den().is_one() && !numeric && content_split(f.num()).is_some()
}

/// A sum with what its terms have in common in front (`content_split`).
fn content_out(printer: &Printer, p: &Poly) -> Option<String> {
    let (outside, rest) = content_split(p)?;
    let rest = printer.paren(&printer.poly(&rest));
    Some(format!(
        "{}{}{rest}",
        printer.poly(&outside),
        printer.times()
    ))
}
