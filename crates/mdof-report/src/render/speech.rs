//! Formulas in words, for the `alttext` of every `<math>` (what a screen reader says when
//! it does not read MathML): read from the LaTeX the formula is written in, e.g.
//! `\frac{1}{2} \left(2 M\right) \dot{x}_{1}^{2}` as "one half times 2 M times x 1 dot
//! squared" and `\ddot{x}_{1}` as "x 1 double dot". Derivative dots and primes are said
//! after the subscript, as a lecturer reads them; a fraction of small whole numbers is said
//! as one ("two thirds"); matrices row by row.

/// A formula's LaTeX in words.
pub fn spoken(tex: &str) -> String {
    let tokens = tokenize(tex);
    let mut p = Parser {
        tokens,
        at: 0,
        matrix: 0,
    };
    let words = p.sequence(None);
    tidy(&words.join(" "))
}

#[derive(Clone, Debug, PartialEq)]
enum Token {
    Command(String),
    Open,
    Close,
    Sup,
    Sub,
    Amp,
    Newline,
    Char(char),
    Number(String),
}

fn tokenize(tex: &str) -> Vec<Token> {
    let chars: Vec<char> = tex.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        match c {
            '\\' => {
                let mut j = i + 1;
                while j < chars.len() && chars[j].is_ascii_alphabetic() {
                    j += 1;
                }
                if j == i + 1 {
                    // a one-character command: \\ \, \; \{ \} \  ...
                    let next = chars.get(i + 1).copied().unwrap_or(' ');
                    out.push(match next {
                        '\\' => Token::Newline,
                        '{' => Token::Char('{'),
                        '}' => Token::Char('}'),
                        _ => Token::Char(' '),
                    });
                    i += 2;
                    // a row's spacing: \\[4pt]
                    if next == '\\' && chars.get(i) == Some(&'[') {
                        while i < chars.len() && chars[i] != ']' {
                            i += 1;
                        }
                        i += 1;
                    }
                    continue;
                }
                out.push(Token::Command(chars[i + 1..j].iter().collect()));
                i = j;
            }
            '{' => {
                out.push(Token::Open);
                i += 1;
            }
            '}' => {
                out.push(Token::Close);
                i += 1;
            }
            '^' => {
                out.push(Token::Sup);
                i += 1;
            }
            '_' => {
                out.push(Token::Sub);
                i += 1;
            }
            '&' => {
                out.push(Token::Amp);
                i += 1;
            }
            c if c.is_ascii_digit()
                || (c == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit)) =>
            {
                let mut j = i;
                while j < chars.len() && (chars[j].is_ascii_digit() || chars[j] == '.') {
                    j += 1;
                }
                out.push(Token::Number(chars[i..j].iter().collect()));
                i = j;
            }
            c => {
                out.push(Token::Char(c));
                i += 1;
            }
        }
    }
    out
}

/// What a spoken atom is, for the `times` between factors.
#[derive(Copy, Clone, PartialEq)]
enum Kind {
    /// A letter, a symbol or a number.
    Plain,
    /// A fraction, a bracketed group, a root: said "times" when a factor follows.
    Group,
    /// An operator or a relation.
    Operator,
}

struct Parser {
    tokens: Vec<Token>,
    at: usize,
    /// How many matrices the parser is in (there `&` is said as a comma).
    matrix: usize,
}

/// A group's words in parentheses when it is a sum (so that a product of sums is heard as
/// one), as they are otherwise.
fn grouped(inner: &[String]) -> String {
    let words = inner.join(" ");
    if inner.iter().any(|w| w == "plus" || w == "minus") && inner.len() > 2 {
        format!("({words})")
    } else {
        words
    }
}

fn ordinal(d: u32, plural: bool) -> Option<String> {
    let base = match d {
        2 => return Some(if plural { "halves" } else { "half" }.into()),
        3 => "third",
        4 => "quarter",
        5 => "fifth",
        6 => "sixth",
        7 => "seventh",
        8 => "eighth",
        9 => "ninth",
        10 => "tenth",
        _ => return None,
    };
    Some(if plural {
        format!("{base}s")
    } else {
        base.into()
    })
}

fn cardinal(n: u32) -> &'static str {
    [
        "zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine",
    ][n as usize % 10]
}

fn greek(name: &str) -> Option<&'static str> {
    const NAMES: &[&str] = &[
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
        "Psi",
        "Omega",
    ];
    NAMES.iter().find(|n| **n == name).map(|n| {
        let n: &'static str = n;
        n.strip_prefix("var").unwrap_or(n)
    })
}

fn operator(c: char) -> Option<&'static str> {
    Some(match c {
        '+' => "plus",
        '-' | '\u{2212}' => "minus",
        '=' => "equals",
        '<' => "is less than",
        '>' => "is greater than",
        '/' => "over",
        '*' => "times",
        ',' => ",",
        ';' => ";",
        '!' => "factorial",
        _ => return None,
    })
}

impl Parser {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.at)
    }

    fn next(&mut self) -> Option<Token> {
        let t = self.tokens.get(self.at).cloned();
        self.at += 1;
        t
    }

    /// Atoms until the end, a closing brace, or the command `end` (`\right`, `\end`).
    fn sequence(&mut self, until: Option<&str>) -> Vec<String> {
        self.until(until, None)
    }

    /// Atoms until the end, a closing brace, the command `until` or the character `closer`
    /// (which is taken).
    fn until(&mut self, until: Option<&str>, closer: Option<char>) -> Vec<String> {
        let mut words: Vec<String> = Vec::new();
        let mut last = Kind::Operator;
        while let Some(t) = self.peek().cloned() {
            match &t {
                Token::Char(c) if Some(*c) == closer => {
                    self.at += 1;
                    break;
                }
                Token::Close => break,
                Token::Command(c) if Some(c.as_str()) == until => break,
                Token::Command(c) if c == "end" || c == "right" => break,
                _ => {}
            }
            let (said, kind) = self.atom();
            if said.is_empty() {
                continue;
            }
            if kind != Kind::Operator
                && last != Kind::Operator
                && (kind == Kind::Group || last == Kind::Group)
            {
                words.push("times".into());
            }
            words.push(said);
            last = kind;
        }
        words
    }

    /// A braced group's words (or the next atom's when there are no braces).
    fn argument(&mut self) -> String {
        if self.peek() == Some(&Token::Open) {
            self.at += 1;
            let w = self.sequence(None);
            if self.peek() == Some(&Token::Close) {
                self.at += 1;
            }
            w.join(" ")
        } else {
            self.atom().0
        }
    }

    /// The raw text of a braced group (for `\mathrm{kg}`, `\text{...}`).
    fn text_argument(&mut self) -> String {
        if self.peek() != Some(&Token::Open) {
            return self.atom().0;
        }
        self.at += 1;
        let mut depth = 0;
        let mut out = String::new();
        while let Some(t) = self.next() {
            match t {
                Token::Open => depth += 1,
                Token::Close if depth == 0 => break,
                Token::Close => depth -= 1,
                Token::Char(c) => out.push(c),
                Token::Number(n) => out.push_str(&n),
                Token::Command(c) => out.push_str(&c),
                Token::Sup => out.push('^'),
                _ => out.push(' '),
            }
        }
        out.replace("^2", " squared")
            .replace("^3", " cubed")
            .replace('^', " to the power ")
            .replace('/', " per ")
    }

    /// One atom with its subscript, accents and superscript, said in that order.
    fn atom(&mut self) -> (String, Kind) {
        let Some(t) = self.next() else {
            return (String::new(), Kind::Operator);
        };
        let (base, accent, kind) = match t {
            Token::Number(n) => (n, String::new(), Kind::Plain),
            Token::Char(c) if c.is_whitespace() || c == '&' => {
                return (String::new(), Kind::Operator)
            }
            Token::Char(c) => match operator(c) {
                Some(w) => return (w.into(), Kind::Operator),
                None => match c {
                    '(' | '[' => {
                        let inner = self.until(None, Some(if c == '(' { ')' } else { ']' }));
                        (grouped(&inner), String::new(), Kind::Group)
                    }
                    ')' | ']' | '|' | '{' | '}' => return (String::new(), Kind::Operator),
                    '\'' => ("prime".into(), String::new(), Kind::Plain),
                    c => (c.to_string(), String::new(), Kind::Plain),
                },
            },
            Token::Open => {
                let inner = self.sequence(None);
                if self.peek() == Some(&Token::Close) {
                    self.at += 1;
                }
                (inner.join(" "), String::new(), Kind::Plain)
            }
            Token::Close | Token::Sup | Token::Sub => return (String::new(), Kind::Operator),
            Token::Amp if self.matrix > 0 => return (",".into(), Kind::Operator),
            Token::Amp => return (String::new(), Kind::Operator),
            Token::Newline => return (";".into(), Kind::Operator),
            Token::Command(c) => match self.command(&c) {
                Some(r) => r,
                None => return (String::new(), Kind::Operator),
            },
        };
        let mut sub = String::new();
        let mut sup = String::new();
        loop {
            match self.peek() {
                Some(Token::Sub) => {
                    self.at += 1;
                    sub = self.argument();
                }
                Some(Token::Sup) => {
                    self.at += 1;
                    sup = power(&self.argument());
                }
                Some(Token::Char('\'')) => {
                    self.at += 1;
                    sup = if sup.is_empty() {
                        "prime".into()
                    } else {
                        format!("{sup} prime")
                    };
                }
                _ => break,
            }
        }
        let words: Vec<&str> = [base.as_str(), sub.as_str(), accent.as_str(), sup.as_str()]
            .into_iter()
            .filter(|w| !w.is_empty())
            .collect();
        (words.join(" "), kind)
    }

    /// A command's words, its accent apart (said after the subscript), and its kind; None
    /// for a command that says nothing.
    fn command(&mut self, c: &str) -> Option<(String, String, Kind)> {
        let plain = |s: &str| Some((s.to_string(), String::new(), Kind::Plain));
        match c {
            "frac" | "dfrac" | "tfrac" => {
                let (n, d) = (self.argument(), self.argument());
                let said = match (n.parse::<u32>(), d.parse::<u32>()) {
                    (Ok(n), Ok(d)) if n < 10 => match ordinal(d, n != 1) {
                        Some(o) => format!("{} {o}", cardinal(n)),
                        None => format!("{n} over {d}"),
                    },
                    _ if n.contains(' ') || d.contains(' ') => {
                        format!("the fraction {n} over {d} end fraction")
                    }
                    _ => format!("{n} over {d}"),
                };
                Some((said, String::new(), Kind::Group))
            }
            "sqrt" => {
                let root = self.argument();
                Some((
                    format!("the square root of {root} end root"),
                    String::new(),
                    Kind::Group,
                ))
            }
            "dot" => Some((self.argument(), "dot".into(), Kind::Plain)),
            "ddot" => Some((self.argument(), "double dot".into(), Kind::Plain)),
            "dddot" => Some((self.argument(), "triple dot".into(), Kind::Plain)),
            "hat" => Some((self.argument(), "hat".into(), Kind::Plain)),
            "bar" | "overline" => Some((self.argument(), "bar".into(), Kind::Plain)),
            "tilde" => Some((self.argument(), "tilde".into(), Kind::Plain)),
            "vec" => Some((self.argument(), "vector".into(), Kind::Plain)),
            "mathrm" | "text" | "textrm" | "operatorname" | "mathit" => {
                plain(&self.text_argument())
            }
            "mathbf" | "boldsymbol" | "mathcal" | "mathbb" => plain(&self.argument()),
            "left" => {
                // the delimiter, then the group to \right and its delimiter
                let open = self.next();
                let inner = self.sequence(Some("right"));
                if matches!(self.peek(), Some(Token::Command(r)) if r == "right") {
                    self.at += 2;
                }
                let said = match open {
                    Some(Token::Char('|')) => format!(
                        "the absolute value of {} end absolute value",
                        inner.join(" ")
                    ),
                    _ => grouped(&inner),
                };
                Some((said, String::new(), Kind::Group))
            }
            "begin" => {
                let env = self.text_argument();
                let matrix = env.ends_with("matrix");
                self.matrix += usize::from(matrix);
                let inner = self.sequence(Some("end"));
                self.matrix -= usize::from(matrix);
                if matches!(self.peek(), Some(Token::Command(e)) if e == "end") {
                    self.at += 1;
                    self.text_argument();
                }
                let body = inner.join(" ");
                let said = match env.as_str() {
                    "bmatrix" | "pmatrix" | "matrix" => format!("the matrix {body} end matrix"),
                    "vmatrix" => format!("the determinant {body} end determinant"),
                    "Bmatrix" => format!("the column {body} end column"),
                    _ => body,
                };
                Some((said, String::new(), Kind::Group))
            }
            "cdot" | "times" => Some(("times".into(), String::new(), Kind::Operator)),
            "le" | "leq" => Some((
                "is less than or equal to".into(),
                String::new(),
                Kind::Operator,
            )),
            "ge" | "geq" => Some((
                "is greater than or equal to".into(),
                String::new(),
                Kind::Operator,
            )),
            "approx" => Some(("is approximately".into(), String::new(), Kind::Operator)),
            "ne" | "neq" => Some(("is not equal to".into(), String::new(), Kind::Operator)),
            "pm" => Some(("plus or minus".into(), String::new(), Kind::Operator)),
            "mp" => Some(("minus or plus".into(), String::new(), Kind::Operator)),
            "Rightarrow" | "implies" => Some(("hence".into(), String::new(), Kind::Operator)),
            "to" | "rightarrow" => Some(("tends to".into(), String::new(), Kind::Operator)),
            "partial" => plain("partial"),
            "infty" => plain("infinity"),
            "sum" => plain("the sum"),
            "int" => plain("the integral"),
            "det" => plain("the determinant of"),
            "sin" => plain("sine"),
            "cos" => plain("cosine"),
            "tan" => plain("tangent"),
            "exp" => plain("exp"),
            "ln" => plain("the natural log of"),
            "log" => plain("log"),
            "max" | "min" | "arg" | "Re" | "Im" => plain(c),
            "prime" => plain("prime"),
            "ldots" | "cdots" | "dots" => plain("dot dot dot"),
            "quad" | "qquad" => Some((",".into(), String::new(), Kind::Operator)),
            "displaystyle" | "textstyle" | "limits" | "nolimits" | "right" | "middle" | "big"
            | "Big" | "bigl" | "bigr" | "Bigl" | "Bigr" | "phantom" => None,
            name => match greek(name) {
                Some(g) => plain(g),
                None => plain(name),
            },
        }
    }
}

/// A superscript's words: squared, cubed, transpose, inverse, prime, or to the power.
fn power(p: &str) -> String {
    match p.trim() {
        "2" => "squared".into(),
        "3" => "cubed".into(),
        "T" => "transpose".into(),
        "circ" => "degrees".into(),
        "minus 1" => "inverse".into(),
        "prime" => "prime".into(),
        "" => String::new(),
        other => format!("to the power {other}"),
    }
}

/// Spaces collapsed, none before a comma or semicolon, no doubled punctuation.
fn tidy(s: &str) -> String {
    let mut out = String::new();
    for w in s.split_whitespace() {
        if w == "," || w == ";" {
            if out.ends_with(',') || out.ends_with(';') || out.is_empty() {
                continue;
            }
            out.push_str(w);
        } else {
            if !out.is_empty() {
                out.push(' ');
            }
            out.push_str(w);
        }
    }
    out.trim_end_matches([',', ';']).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formulas_are_said_as_a_lecturer_reads_them() {
        assert_eq!(
            spoken(r"\frac{1}{2} \left(2 M\right) \dot{x}_{1}^{2}"),
            "one half times 2 M times x 1 dot squared"
        );
        assert_eq!(spoken(r"\ddot{x}_{1}"), "x 1 double dot");
        assert_eq!(
            spoken(r"2 M \ddot{x}_{1} + k x_{1} - k x_{2} = 0"),
            "2 M x 1 double dot plus k x 1 minus k x 2 equals 0"
        );
        assert_eq!(
            spoken(r"\lambda_{3} = \frac{5 k}{2 M}"),
            "lambda 3 equals the fraction 5 k over 2 M end fraction"
        );
        assert_eq!(
            spoken(r"\omega_{r}^{2} = \frac{K_{rr}}{M_{rr}}"),
            "omega r squared equals the fraction K r r over M r r end fraction"
        );
        assert_eq!(spoken(r"\frac{2}{3}"), "two thirds");
        assert_eq!(spoken(r"1\ \mathrm{N/m}"), "1 N per m");
        assert_eq!(
            spoken(r"[\Phi]^{T} [K] [\Phi]"),
            "Phi transpose times K times Phi"
        );
        assert_eq!(
            spoken(r"k \begin{bmatrix} 1 & -1 \\[4pt] -1 & 2 \end{bmatrix}"),
            "k times the matrix 1, minus 1; minus 1, 2 end matrix"
        );
        assert_eq!(
            spoken(r"s = -\zeta \omega \mp j \omega_{d}"),
            "s equals minus zeta omega minus or plus j omega d"
        );
        assert_eq!(
            spoken(r"m \ddot{x} = -k x \quad \Rightarrow \quad m \ddot{x} + k x = 0"),
            "m x double dot equals minus k x, hence, m x double dot plus k x equals 0"
        );
        assert_eq!(
            spoken(r"\sqrt{\frac{k}{m}}"),
            "the square root of k over m end root"
        );
    }
}
