//! A problem's `description`, written in a small Markdown subset, as blocks: paragraphs
//! (blank lines between), bullet lists (`- `, `* `), numbered lists (`1. `), **bold**,
//! *emphasis* or _emphasis_, `code` and $math$ (TeX, as in Markdown). Anything else is text.

use super::block::{Block, Inline};
use super::math::{self, Math, Op};

/// The description as paragraphs and lists.
pub fn blocks(description: &str) -> Vec<Block> {
    let mut out = Vec::new();
    for chunk in description.split("\n\n") {
        let mut text: Vec<&str> = Vec::new();
        let mut items: Vec<String> = Vec::new();
        let mut ordered = false;
        let flush_text = |text: &mut Vec<&str>, out: &mut Vec<Block>| {
            let joined = text.join(" ");
            if !joined.trim().is_empty() {
                out.push(Block::Para(inlines(&joined)));
            }
            text.clear();
        };
        let flush_items = |items: &mut Vec<String>, ordered: bool, out: &mut Vec<Block>| {
            if items.is_empty() {
                return;
            }
            let list = items.iter().map(|i| inlines(i)).collect();
            out.push(if ordered {
                Block::Numbered(list)
            } else {
                Block::Bullets(list)
            });
            items.clear();
        };
        for line in chunk.lines() {
            let trimmed = line.trim_start();
            if let Some((is_ordered, rest)) = list_item(trimmed) {
                flush_text(&mut text, &mut out);
                if !items.is_empty() && is_ordered != ordered {
                    flush_items(&mut items, ordered, &mut out);
                }
                ordered = is_ordered;
                items.push(rest.to_string());
            } else if let (Some(last), false) = (items.last_mut(), trimmed.is_empty()) {
                // a continuation line of the item
                last.push(' ');
                last.push_str(trimmed);
            } else {
                text.push(trimmed);
            }
        }
        flush_text(&mut text, &mut out);
        flush_items(&mut items, ordered, &mut out);
    }
    out
}

/// `- item`, `* item` or `3. item`: whether it is numbered, and the item.
fn list_item(line: &str) -> Option<(bool, &str)> {
    for marker in ["- ", "* ", "+ "] {
        if let Some(rest) = line.strip_prefix(marker) {
            return Some((false, rest.trim()));
        }
    }
    let digits = line.chars().take_while(char::is_ascii_digit).count();
    if digits > 0 && digits <= 3 {
        if let Some(rest) = line[digits..].strip_prefix(". ") {
            return Some((true, rest.trim()));
        }
    }
    None
}

/// Inline markup: bold, emphasis, code and math; unclosed markers are text.
pub(crate) fn inlines(s: &str) -> Vec<Inline> {
    let s: String = s.split_whitespace().collect::<Vec<_>>().join(" ");
    let mut out = Vec::new();
    let mut text = String::new();
    let chars: Vec<char> = s.chars().collect();
    let mut i = 0;
    let flush = |text: &mut String, out: &mut Vec<Inline>| {
        if !text.is_empty() {
            out.push(Inline::Text(std::mem::take(text)));
        }
    };
    while i < chars.len() {
        let c = chars[i];
        if c == '\\' && matches!(chars.get(i + 1), Some('$' | '*' | '_' | '`' | '\\')) {
            text.push(chars[i + 1]);
            i += 2;
            continue;
        }
        let closing = |marker: &[char], from: usize| -> Option<usize> {
            (from..chars.len().saturating_sub(marker.len() - 1))
                .find(|&j| chars[j..j + marker.len()] == *marker && chars[j - 1] != ' ')
        };
        let span = match c {
            '*' if chars.get(i + 1) == Some(&'*') => {
                closing(&['*', '*'], i + 3).map(|j| (2, j, Kind::Bold))
            }
            '*' => closing(&['*'], i + 2).map(|j| (1, j, Kind::Emph)),
            '_' if i == 0 || !chars[i - 1].is_alphanumeric() => closing(&['_'], i + 2)
                .filter(|&j| chars.get(j + 1).is_none_or(|n| !n.is_alphanumeric()))
                .map(|j| (1, j, Kind::Emph)),
            '`' => closing(&['`'], i + 2).map(|j| (1, j, Kind::Code)),
            '$' => (i + 2..chars.len())
                .find(|&j| chars[j] == '$' && chars[j - 1] != '\\')
                .map(|j| (1, j, Kind::Tex)),
            _ => None,
        };
        match span {
            Some((open, end, kind)) if chars.get(i + open).is_some_and(|n| *n != ' ') => {
                flush(&mut text, &mut out);
                let inner: String = chars[i + open..end].iter().collect();
                out.push(match kind {
                    Kind::Bold => Inline::Bold(inner),
                    Kind::Emph => Inline::Emph(inner),
                    Kind::Code => Inline::Code(inner),
                    Kind::Tex => Inline::Tex(inner),
                });
                i = end + open;
            }
            _ => {
                text.push(c);
                i += 1;
            }
        }
    }
    flush(&mut text, &mut out);
    out
}

enum Kind {
    Bold,
    Emph,
    Code,
    Tex,
}

/// TeX commands a description's math may not use: they read or write files or redefine.
const UNSAFE_TEX: &[&str] = &[
    "input",
    "include",
    "write",
    "openout",
    "openin",
    "read",
    "def",
    "edef",
    "gdef",
    "xdef",
    "let",
    "catcode",
    "csname",
    "immediate",
    "newcommand",
    "renewcommand",
    "providecommand",
    "usepackage",
    "begin",
    "end",
    "special",
    "href",
    "url",
];

/// Whether TeX from a description is safe to pass to the clients: balanced braces, no
/// command that reads, writes or redefines.
pub(crate) fn safe_tex(tex: &str) -> bool {
    let mut depth = 0i32;
    let chars: Vec<char> = tex.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        match chars[i] {
            '{' => depth += 1,
            '}' => depth -= 1,
            '\\' => {
                let name: String = chars[i + 1..]
                    .iter()
                    .take_while(|c| c.is_ascii_alphabetic())
                    .collect();
                if UNSAFE_TEX.contains(&name.as_str()) {
                    return false;
                }
                i += name.len().max(1);
            }
            '%' | '#' => return false,
            _ => {}
        }
        if depth < 0 {
            return false;
        }
        i += 1;
    }
    depth == 0
}

/// TeX as plain text: `\theta_1` is `theta_1`; TeX with an environment (a matrix) as typed,
/// which stripped of its commands would not read.
pub(crate) fn tex_as_text(tex: &str) -> String {
    if tex.contains("\\begin") {
        return format!("${}$", tex.trim());
    }
    tex.replace(['\\', '{', '}'], "")
}

/// The environments a description's math may use: amsmath's and KaTeX's alike.
const TEX_ENVIRONMENTS: &[&str] = &[
    "matrix",
    "pmatrix",
    "bmatrix",
    "Bmatrix",
    "vmatrix",
    "Vmatrix",
    "smallmatrix",
    "cases",
    "aligned",
    "gathered",
];

/// Commands a description's math may use besides the Greek letters, with the number of
/// arguments each takes: what pdflatex with amsmath and KaTeX both know.
const TEX_COMMANDS: &[(&str, usize)] = &[
    ("frac", 2),
    ("dfrac", 2),
    ("tfrac", 2),
    ("sqrt", 1),
    ("dot", 1),
    ("ddot", 1),
    ("hat", 1),
    ("bar", 1),
    ("vec", 1),
    ("tilde", 1),
    ("overline", 1),
    ("mathrm", 1),
    ("mathbf", 1),
    ("mathit", 1),
    ("left", 0),
    ("right", 0),
    ("begin", 0),
    ("end", 0),
    ("cdot", 0),
    ("times", 0),
    ("div", 0),
    ("pm", 0),
    ("mp", 0),
    ("le", 0),
    ("leq", 0),
    ("ge", 0),
    ("geq", 0),
    ("ne", 0),
    ("neq", 0),
    ("approx", 0),
    ("sim", 0),
    ("simeq", 0),
    ("equiv", 0),
    ("propto", 0),
    ("infty", 0),
    ("partial", 0),
    ("nabla", 0),
    ("sin", 0),
    ("cos", 0),
    ("tan", 0),
    ("cot", 0),
    ("sec", 0),
    ("csc", 0),
    ("sinh", 0),
    ("cosh", 0),
    ("tanh", 0),
    ("exp", 0),
    ("log", 0),
    ("ln", 0),
    ("det", 0),
    ("max", 0),
    ("min", 0),
    ("quad", 0),
    ("qquad", 0),
    ("ldots", 0),
    ("cdots", 0),
    ("vdots", 0),
    ("ddots", 0),
    ("dots", 0),
    ("sum", 0),
    ("prod", 0),
    ("int", 0),
    ("lvert", 0),
    ("rvert", 0),
    ("lVert", 0),
    ("rVert", 0),
    ("langle", 0),
    ("rangle", 0),
    ("lbrace", 0),
    ("rbrace", 0),
    ("to", 0),
    ("rightarrow", 0),
    ("leftarrow", 0),
    ("Rightarrow", 0),
    ("mid", 0),
    ("circ", 0),
    ("prime", 0),
    ("ell", 0),
];

/// The characters that may follow a backslash: spaces, braces, the escaped symbols.
const TEX_ESCAPES: &[char] = &[',', ';', ':', '!', ' ', '{', '}', '&', '_', '|', '\\'];

/// Where the argument of a command or script starting at `i` ends: a group, a command or one
/// character; None when there is none (the end, or `}`, `&`, `^`, `_`).
fn argument_end(chars: &[char], mut i: usize) -> Option<usize> {
    while chars.get(i).is_some_and(|c| c.is_whitespace()) {
        i += 1;
    }
    match *chars.get(i)? {
        '{' => {
            let mut depth = 0;
            for (j, c) in chars.iter().enumerate().skip(i) {
                match c {
                    '{' if j == i || chars[j - 1] != '\\' => depth += 1,
                    '}' if chars[j - 1] != '\\' => {
                        depth -= 1;
                        if depth == 0 {
                            return Some(j + 1);
                        }
                    }
                    _ => {}
                }
            }
            None
        }
        '\\' => {
            let name = chars[i + 1..]
                .iter()
                .take_while(|c| c.is_ascii_alphabetic())
                .count();
            Some(i + 1 + name.max(1))
        }
        '}' | '&' | '^' | '_' => None,
        _ => Some(i + 1),
    }
}

/// TeX from a description as the TeX engines read it (pdflatex, KaTeX), or None when it
/// would not compile or is not safe ([`safe_tex`]), to be shown as typed: ASCII only, known
/// commands (`TEX_COMMANDS` with their arguments, Greek letters, `TEX_ESCAPES`),
/// environments of `TEX_ENVIRONMENTS` properly nested, `\left` and `\right` paired with
/// delimiters, one subscript and one superscript per base, each with its argument. An `&`
/// outside an environment, where TeX reads an alignment tab, is `\&`.
pub(crate) fn engine_tex(tex: &str) -> Option<String> {
    let tex = tex.trim();
    if !tex.is_ascii() || !safe_tex(&tex.replace("\\begin", "").replace("\\end", "")) {
        return None;
    }
    let chars: Vec<char> = tex.chars().collect();
    let mut out = String::new();
    let mut environments: Vec<String> = Vec::new();
    let mut fences = 0i32;
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        match c {
            '\\' => {
                let name: String = chars[i + 1..]
                    .iter()
                    .take_while(|c| c.is_ascii_alphabetic())
                    .collect();
                if name.is_empty() {
                    let next = *chars.get(i + 1)?;
                    if !TEX_ESCAPES.contains(&next) {
                        return None;
                    }
                    out.extend([c, next]);
                    i += 2;
                    continue;
                }
                let greek = mdof_algebra::print::latex_symbol(&name) == format!("\\{name}");
                let arguments = match TEX_COMMANDS.iter().find(|(n, _)| *n == name) {
                    Some((_, k)) => *k,
                    None if greek => 0,
                    None => return None,
                };
                i += 1 + name.len();
                let mut end = i;
                for _ in 0..arguments {
                    end = argument_end(&chars, end)?;
                }
                out.push(c);
                out.push_str(&name);
                match name.as_str() {
                    "begin" | "end" => {
                        let rest: String = chars[i..].iter().collect();
                        let env = rest.strip_prefix('{')?.split('}').next()?.to_string();
                        if !TEX_ENVIRONMENTS.contains(&env.as_str()) {
                            return None;
                        }
                        if name == "begin" {
                            environments.push(env.clone());
                        } else if environments.pop()? != env {
                            return None;
                        }
                        out.push_str(&format!("{{{env}}}"));
                        i += env.chars().count() + 2;
                    }
                    "left" | "right" => {
                        fences += if name == "left" { 1 } else { -1 };
                        let delimiter = argument_end(&chars, i)?;
                        let d: String = chars[i..delimiter].iter().collect();
                        let known = ["(", ")", "[", "]", ".", "|", "\\{", "\\}", "\\|"];
                        let named = [
                            "\\langle", "\\rangle", "\\lvert", "\\rvert", "\\lVert", "\\rVert",
                        ];
                        if fences < 0 || !(known.contains(&d.trim()) || named.contains(&d.trim())) {
                            return None;
                        }
                    }
                    _ => {}
                }
            }
            '&' if environments.is_empty() => {
                out.push_str("\\&");
                i += 1;
            }
            '^' | '_' => {
                let end = argument_end(&chars, i + 1)?;
                // a second script of the same kind on one base does not compile
                let mut next = end;
                while chars.get(next).is_some_and(|c| c.is_whitespace()) {
                    next += 1;
                }
                match chars.get(next) {
                    Some(&d) if d == c => return None,
                    Some('^' | '_') => {
                        let after = argument_end(&chars, next + 1)?;
                        let rest = chars[after..].iter().find(|c| !c.is_whitespace());
                        if rest.is_some_and(|d| matches!(d, '^' | '_')) {
                            return None;
                        }
                    }
                    _ => {}
                }
                out.push(c);
                i += 1;
            }
            _ => {
                out.push(c);
                i += 1;
            }
        }
    }
    (environments.is_empty() && fences == 0).then_some(out)
}

/// TeX typed in a description as a formula, when it uses only what a formula of the
/// report has: letters, Greek letters (`\theta`), numbers, `+ - = <`, parentheses, braces,
/// `_` and `^`, `\frac` and `\sqrt`. None for anything else, which the HTML shows as typed.
pub(crate) fn tex_math(tex: &str) -> Option<Math> {
    let mut p = TexReader {
        chars: tex.chars().collect(),
        at: 0,
    };
    let m = p.sequence(None)?;
    (p.at == p.chars.len()).then_some(m)
}

struct TexReader {
    chars: Vec<char>,
    at: usize,
}

impl TexReader {
    fn peek(&mut self) -> Option<char> {
        while self.chars.get(self.at).is_some_and(|c| c.is_whitespace()) {
            self.at += 1;
        }
        self.chars.get(self.at).copied()
    }

    /// Items up to `close` (consumed), or to the end without one.
    fn sequence(&mut self, close: Option<char>) -> Option<Math> {
        let mut items = Vec::new();
        loop {
            match self.peek() {
                None => return close.is_none().then_some(math::row(items)),
                Some(c) if Some(c) == close => {
                    self.at += 1;
                    return Some(math::row(items));
                }
                Some(c @ ('_' | '^')) => {
                    self.at += 1;
                    let script = self.argument()?;
                    let base = items.pop()?;
                    items.push(if c == '_' {
                        math::sub(base, script)
                    } else {
                        math::sup(base, script)
                    });
                }
                Some(_) => items.push(self.atom()?),
            }
        }
    }

    fn argument(&mut self) -> Option<Math> {
        if self.peek()? == '{' {
            self.at += 1;
            self.sequence(Some('}'))
        } else {
            self.atom()
        }
    }

    fn atom(&mut self) -> Option<Math> {
        let c = self.peek()?;
        self.at += 1;
        Some(match c {
            '\\' => {
                let name: String = self.chars[self.at..]
                    .iter()
                    .take_while(|c| c.is_ascii_alphabetic())
                    .collect();
                self.at += name.len();
                match name.as_str() {
                    "frac" => math::frac(self.argument()?, self.argument()?),
                    "sqrt" => Math::Root(Box::new(self.argument()?)),
                    // a Greek letter is the one name LaTeX writes as its own command
                    g if !g.is_empty()
                        && mdof_algebra::print::latex_symbol(g) == format!("\\{g}") =>
                    {
                        math::sym(g)
                    }
                    _ => return None,
                }
            }
            c if c.is_ascii_alphabetic() => math::sym(c.to_string()),
            c if c.is_ascii_digit() => {
                let mut digits = c.to_string();
                while let Some(&d) = self.chars.get(self.at) {
                    if !(d.is_ascii_digit() || d == '.') {
                        break;
                    }
                    digits.push(d);
                    self.at += 1;
                }
                Math::Literal(digits)
            }
            '+' => math::op(Op::Plus),
            '-' => math::op(Op::Minus),
            '=' => math::op(Op::Eq),
            '<' => math::op(Op::Lt),
            '(' => math::paren(self.sequence(Some(')'))?),
            '{' => self.sequence(Some('}'))?,
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use Inline::*;

    #[test]
    fn tex_for_the_engines_escapes_a_stray_alignment_tab() {
        let engine = |s: &str| engine_tex(s);
        assert_eq!(engine("x < y > z & w").as_deref(), Some("x < y > z \\& w"));
        let matrix = "[M] = \\begin{bmatrix} m & 0 \\\\ 0 & m \\end{bmatrix}";
        assert_eq!(engine(matrix).as_deref(), Some(matrix));
        assert_eq!(
            engine("\\left( \\frac{k}{m} \\right)^{1/2} = \\omega_1").as_deref(),
            Some("\\left( \\frac{k}{m} \\right)^{1/2} = \\omega_1")
        );
        for bad in [
            "\\begin{tabular} a \\end{tabular}",
            "\\begin{bmatrix} a \\end{pmatrix}",
            "\\begin{bmatrix} a",
            "\\foo",
            "\\endinput",
            "\\frac{a}",
            "\\sqrt",
            "x^",
            "x_1_2",
            "x_1^2_3",
            "\\left( x",
            "\\left x \\right)",
            "\\href{javascript:alert(1)}{k}",
            "α",
            "x % y",
        ] {
            assert_eq!(engine(bad), None, "{bad}");
        }
        assert_eq!(tex_as_text(matrix), format!("${matrix}$"));
        assert_eq!(tex_as_text("\\theta_1"), "theta_1");
    }

    #[test]
    fn inline_markup() {
        assert_eq!(
            inlines("the angle $\\theta$ of *the* rod, **1.2 m** long, `k1`"),
            vec![
                Text("the angle ".into()),
                Tex("\\theta".into()),
                Text(" of ".into()),
                Emph("the".into()),
                Text(" rod, ".into()),
                Bold("1.2 m".into()),
                Text(" long, ".into()),
                Code("k1".into()),
            ]
        );
    }

    #[test]
    fn unclosed_markers_and_snake_case_are_text() {
        assert_eq!(
            inlines("a * b and k_1_2"),
            vec![Text("a * b and k_1_2".into())]
        );
        assert_eq!(inlines("costs \\$5"), vec![Text("costs $5".into())]);
    }

    #[test]
    fn paragraphs_and_lists() {
        let b = blocks(
            "Find:\n\n1. the frequencies\n2. the modes,\n   normalised\n\n- one\n- two\nthen text",
        );
        assert_eq!(
            b,
            vec![
                Block::Para(vec![Text("Find:".into())]),
                Block::Numbered(vec![
                    vec![Text("the frequencies".into())],
                    vec![Text("the modes, normalised".into())],
                ]),
                Block::Bullets(vec![
                    vec![Text("one".into())],
                    vec![Text("two then text".into())]
                ]),
            ]
        );
    }

    #[test]
    fn unsafe_tex_is_refused() {
        assert!(safe_tex("\\frac{k}{m}"));
        assert!(!safe_tex("\\input{/etc/passwd}"));
        assert!(!safe_tex("x}{"));
        assert!(!safe_tex("\\def\\x{1}"));
    }

    #[test]
    fn simple_tex_is_read_as_a_formula() {
        use crate::math::{sub, sym, Math as Formula};
        assert_eq!(
            tex_math("\\theta_1"),
            Some(Formula::Row(vec![sub(
                sym("theta"),
                Formula::Literal("1".into())
            )]))
        );
        assert!(tex_math("\\frac{k}{m} + x^{2}").is_some());
        assert_eq!(tex_math("\\begin{matrix}"), None);
        assert_eq!(tex_math("\\mathrm{x}"), None);
        assert_eq!(tex_math("x}"), None);
        assert_eq!(tex_math("(x"), None);
    }
}
