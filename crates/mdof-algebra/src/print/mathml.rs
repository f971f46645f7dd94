//! Symbols, brackets and signed sums as presentation MathML elements, for the printer's
//! MathML style and expression trees.

use super::symbol_parts;

/// Escape text for XML or HTML content or an attribute value: `&`, `<`, `>` and both quotes
/// as references, control characters other than white space as U+FFFD.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            '\n' | '\t' | '\r' => out.push(c),
            c if c.is_control() => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}

/// The letter of a Greek name, as LaTeX draws it (`phi` is ϕ, `varphi` φ).
pub fn greek_letter(name: &str) -> Option<char> {
    const LETTERS: &[(&str, char)] = &[
        ("alpha", 'α'),
        ("beta", 'β'),
        ("gamma", 'γ'),
        ("delta", 'δ'),
        ("epsilon", 'ϵ'),
        ("zeta", 'ζ'),
        ("eta", 'η'),
        ("theta", 'θ'),
        ("iota", 'ι'),
        ("kappa", 'κ'),
        ("lambda", 'λ'),
        ("mu", 'μ'),
        ("nu", 'ν'),
        ("xi", 'ξ'),
        ("pi", 'π'),
        ("rho", 'ρ'),
        ("sigma", 'σ'),
        ("tau", 'τ'),
        ("upsilon", 'υ'),
        ("phi", 'ϕ'),
        ("chi", 'χ'),
        ("psi", 'ψ'),
        ("omega", 'ω'),
        ("Gamma", 'Γ'),
        ("Delta", 'Δ'),
        ("Theta", 'Θ'),
        ("Lambda", 'Λ'),
        ("Xi", 'Ξ'),
        ("Pi", 'Π'),
        ("Sigma", 'Σ'),
        ("Upsilon", 'Υ'),
        ("Phi", 'Φ'),
        ("Psi", 'Ψ'),
        ("Omega", 'Ω'),
        ("varphi", 'φ'),
        ("vartheta", 'ϑ'),
    ];
    LETTERS.iter().find(|(n, _)| *n == name).map(|(_, c)| *c)
}

/// The stem of a symbol: a Greek letter (capitals upright, as in LaTeX), one italic
/// letter, or a name of several letters set as one italic name (`mB`, as `\mathit` in
/// LaTeX).
fn stem(stem: &str) -> String {
    match greek_letter(stem) {
        Some(c) if c.is_uppercase() => format!(r#"<mi mathvariant="normal">{c}</mi>"#),
        Some(c) => format!("<mi>{c}</mi>"),
        None if stem.chars().count() > 1 => {
            format!(r#"<mi mathvariant="italic">{}</mi>"#, escape(stem))
        }
        None => format!("<mi>{}</mi>", escape(stem)),
    }
}

/// A subscript: numbers as `<mn>`, letters italic one by one (as LaTeX sets `_{ij}`).
pub fn index(s: &str) -> String {
    let mut items: Vec<String> = Vec::new();
    let mut digits = String::new();
    for c in s.chars() {
        if c.is_ascii_digit() {
            digits.push(c);
            continue;
        }
        if !digits.is_empty() {
            items.push(format!("<mn>{digits}</mn>"));
            digits.clear();
        }
        items.push(format!("<mi>{}</mi>", escape(&c.to_string())));
    }
    if !digits.is_empty() {
        items.push(format!("<mn>{digits}</mn>"));
    }
    if items.len() == 1 {
        items.remove(0)
    } else {
        format!("<mrow>{}</mrow>", items.concat())
    }
}

/// The stem with its time derivatives: dots over it, or `(n)` above from the third on.
fn dotted(name: &str, primes: usize) -> String {
    let s = stem(name);
    match primes {
        0 => s,
        1 => format!(r#"<mover accent="true">{s}<mo>&#x2D9;</mo></mover>"#),
        2 => format!(r#"<mover accent="true">{s}<mo>&#xA8;</mo></mover>"#),
        n => format!("<msup>{s}{}</msup>", paren(&format!("<mn>{n}</mn>"))),
    }
}

/// A name of several letters (`EI`, `ka`) with thin spaces either side, so that a product
/// reads `EI L³`, not `EIL³`; other symbols as they are.
fn spaced(stem: &str, symbol: String) -> String {
    if stem.chars().count() > 1 && greek_letter(stem).is_none() {
        format!(r#"<mrow><mspace width="0.1667em"/>{symbol}<mspace width="0.1667em"/></mrow>"#)
    } else {
        symbol
    }
}

/// A symbol in MathML: Greek names as letters, a trailing number or `_x` as a subscript,
/// primes as dots (`theta1'` is θ̇₁), the structure `latex_symbol` gives in LaTeX.
pub fn mathml_symbol(name: &str) -> String {
    let (s, sub, primes) = symbol_parts(name);
    let base = dotted(s, primes);
    let symbol = match sub {
        Some(i) => format!("<msub>{base}{}</msub>", index(i)),
        None => base,
    };
    spaced(s, symbol)
}

/// A symbol raised to `exponent` (one MathML element): `x1^2` and `x1'^2` set the 2 above
/// the 1.
pub fn mathml_power(name: &str, exponent: &str) -> String {
    let (s, sub, primes) = symbol_parts(name);
    let base = dotted(s, primes);
    let power = match sub {
        Some(i) => format!("<msubsup>{base}{}{exponent}</msubsup>", index(i)),
        None => format!("<msup>{base}{exponent}</msup>"),
    };
    spaced(s, power)
}

/// Whether brackets round `inner` should grow with it: round a fraction or a table,
/// not round a line of symbols (where a grown bracket only looks heavy).
pub fn tall(inner: &str) -> bool {
    inner.contains("<mfrac") || inner.contains("<mtable")
}

/// Parentheses, growing with their content when it is tall.
pub(crate) fn paren(inner: &str) -> String {
    if tall(inner) {
        format!("<mrow><mo>(</mo>{inner}<mo>)</mo></mrow>")
    } else {
        format!(r#"<mrow><mo stretchy="false">(</mo>{inner}<mo stretchy="false">)</mo></mrow>"#)
    }
}

/// `a + b - c` from signed pieces: one element (an `<mrow>` when signs are needed).
pub(crate) fn join_signed(pieces: Vec<(bool, String)>) -> String {
    match pieces.as_slice() {
        [] => return "<mn>0</mn>".into(),
        [(false, body)] => return body.clone(),
        _ => {}
    }
    let mut s = String::from("<mrow>");
    for (i, (negative, body)) in pieces.into_iter().enumerate() {
        if negative {
            s.push_str("<mo>&#x2212;</mo>");
        } else if i > 0 {
            s.push_str("<mo>+</mo>");
        }
        s.push_str(&body);
    }
    s.push_str("</mrow>");
    s
}
