//! Formulas as LaTeX math (without delimiters), shared by the Markdown and LaTeX renderers:
//! only commands that KaTeX, MathJax and amsmath all know.

use crate::block::Line;
use crate::math::{Fence, Math, Notation, NumberStyle, Op};
use crate::number;
use mdof_algebra::print::{latex_symbol, tree_latex, Printer, Style};
use mdof_algebra::RatFunc;

/// The widest display line, in visible characters, before a sum is broken.
pub const LINE_WIDTH: usize = 64;

/// Formulas as LaTeX math.
pub struct Tex {
    /// Significant figures of computed numbers.
    pub digits: usize,
}

fn printer(main: Option<mdof_algebra::Var>) -> Printer {
    super::lead(Printer::with_main_opt(Style::Latex, main))
}

/// `1.5 \times 10^{-7}` for `1.5e-7`.
fn scientific(s: &str) -> String {
    match s.find('e') {
        Some(i) => format!("{} \\times 10^{{{}}}", &s[..i], &s[i + 1..]),
        None => s.to_string(),
    }
}

/// The power of ten above a residual: 1.9e-16 is below 1e-15.
pub(crate) fn bound_exponent(x: f64) -> i32 {
    if x <= 0.0 || !x.is_finite() {
        return -16;
    }
    (x.log10().floor() as i32 + 1).max(-16)
}

/// A unit as typed, upright: `kg m^2` is `\mathrm{kg\,m^{2}}`.
pub(crate) fn unit(u: &str) -> String {
    let mut out = String::new();
    let mut chars = u.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            ' ' | '*' | '.' | '·' => out.push_str("\\,"),
            '^' => {
                let mut exp = String::new();
                while let Some(&d) = chars.peek() {
                    if d.is_ascii_digit() || d == '-' {
                        exp.push(d);
                        chars.next();
                    } else {
                        break;
                    }
                }
                out.push_str(&format!("^{{{exp}}}"));
            }
            c => out.push(c),
        }
    }
    format!("\\mathrm{{{out}}}")
}

/// Upright text inside math.
fn words(s: &str) -> String {
    if s.is_empty() {
        return String::new();
    }
    if matches!(s, "det" | "sin" | "cos" | "tan" | "exp") {
        return format!("\\{s}");
    }
    if s.chars().all(|c| c.is_ascii_alphabetic()) {
        format!("\\mathrm{{{s}}}")
    } else {
        let escaped = s
            .replace('\\', "\\backslash ")
            .replace(['{', '}'], "")
            .replace('%', "\\%")
            .replace('&', "\\&")
            .replace('#', "\\#")
            .replace('_', "\\_")
            .replace('$', "\\$");
        format!("\\text{{{escaped}}}")
    }
}

fn op(o: Op) -> &'static str {
    match o {
        Op::Eq => "=",
        Op::Approx => "\\approx",
        Op::Le => "\\le",
        Op::Lt => "<",
        Op::Ge => "\\ge",
        Op::Implies => "\\Rightarrow",
        Op::Plus => "+",
        Op::Minus => "-",
        Op::PlusMinus => "\\mp",
        Op::Times => "",
        Op::Partial => "\\partial",
        Op::Sep => ",\\quad",
        Op::Gap => "\\quad",
    }
}

/// Whether a base needs braces before a superscript (`{\dot{x}_{1}}^{2}`).
fn braced_base(s: &str) -> String {
    if s.contains('^') || s.contains('_') || s.starts_with("\\dot") || s.starts_with("\\ddot") {
        format!("{{{s}}}")
    } else {
        s.to_string()
    }
}

impl Tex {
    /// A formula as LaTeX math (without delimiters).
    pub(crate) fn math(&self, m: &Math) -> String {
        match m {
            Math::Exact { value, main } => printer(*main).ratfunc(value),
            Math::Factored(f) => printer(Some(f.var)).factorisation(f),
            Math::Typed { tree, .. } => tree_latex(tree),
            Math::Combination(terms) => self.combination(terms),
            Math::Number { value, style } => match style {
                NumberStyle::Sig => scientific(&number::sig(*value, self.digits)),
                NumberStyle::Short => scientific(&number::short(*value, self.digits)),
                NumberStyle::Bound => format!("10^{{{}}}", bound_exponent(*value)),
            },
            Math::Int(n) => n.to_string(),
            Math::Index(s) => s.clone(),
            Math::Literal(s) => scientific(&s.replace('E', "e").replace("e+", "e")),
            Math::Symbol(s) => latex_symbol(s),
            Math::Text(s) => words(s),
            Math::Unit(u) if u == crate::math::DEGREE => "^{\\circ}".to_string(),
            Math::Unit(u) => format!("\\ {}", unit(u)),
            Math::Op(o) => op(*o).to_string(),
            Math::Row(items) => self.row(items),
            Math::Frac(a, b) => format!("\\frac{{{}}}{{{}}}", self.math(a), self.math(b)),
            Math::Root(a) => format!("\\sqrt{{{}}}", self.math(a)),
            Math::Sub(a, b) => format!("{}_{{{}}}", self.math(a), self.math(b)),
            Math::Sup(a, b) => match &**a {
                Math::Sub(x, y) if !matches!(**x, Math::Symbol(ref n) if n.ends_with('\'')) => {
                    format!("{}_{{{}}}^{{{}}}", self.math(x), self.math(y), self.math(b))
                }
                _ => format!("{}^{{{}}}", braced_base(&self.math(a)), self.math(b)),
            },
            Math::Fenced(f, a) => {
                let inner = self.math(a);
                match f {
                    Fence::Paren => format!("\\left({inner}\\right)"),
                    Fence::Bracket => format!("[{inner}]"),
                    Fence::Brace => format!("\\{{{inner}\\}}"),
                    Fence::Bar => format!("\\left\\lvert {inner} \\right\\rvert"),
                }
            }
            Math::List(f, items) => {
                let inner = items
                    .iter()
                    .map(|x| self.math(x))
                    .collect::<Vec<_>>()
                    .join(",\\ ");
                match f {
                    Fence::Paren => format!("\\left({inner}\\right)"),
                    Fence::Bracket => format!("\\left[{inner}\\right]"),
                    Fence::Brace => format!("\\left\\{{{inner}\\right\\}}"),
                    Fence::Bar => format!("\\left\\lvert {inner} \\right\\rvert"),
                }
            }
            Math::Matrix(f, rows) => {
                let env = match f {
                    Fence::Paren => "pmatrix",
                    Fence::Bracket => "bmatrix",
                    Fence::Brace => "Bmatrix",
                    Fence::Bar => "vmatrix",
                };
                let body: Vec<String> = rows
                    .iter()
                    .map(|r| {
                        r.iter()
                            .map(|x| self.math(x))
                            .collect::<Vec<_>>()
                            .join(" & ")
                    })
                    .collect();
                // rows of fractions need air between them (KaTeX sets them touching)
                let separator = if body.iter().any(|r| r.contains("\\frac")) {
                    " \\\\[4pt] "
                } else {
                    " \\\\ "
                };
                format!("\\begin{{{env}}} {} \\end{{{env}}}", body.join(separator))
            }
            Math::Notation(n) => match n {
                Notation::TimeDerivative => "\\frac{d}{dt}".into(),
                Notation::Transpose => "T".into(),
                Notation::VDots => "\\vdots".into(),
                Notation::HDots => "\\cdots".into(),
                Notation::DDots => "\\ddots".into(),
                Notation::Sum => "\\sum".into(),
            },
        }
    }

    fn row(&self, items: &[Math]) -> String {
        let mut out = String::new();
        for (i, x) in items.iter().enumerate() {
            let s = self.math(x);
            if s.is_empty() {
                continue;
            }
            let glue = match x {
                Math::Op(Op::Sep) | Math::Unit(_) => "",
                _ if i == 0 || out.is_empty() => "",
                _ => " ",
            };
            out.push_str(glue);
            out.push_str(&s);
        }
        out
    }

    fn combination(&self, terms: &[(RatFunc, Math)]) -> String {
        super::joined(self.pieces(terms))
    }

    /// The signed terms of a combination, zeros left out.
    fn pieces(&self, terms: &[(RatFunc, Math)]) -> Vec<(bool, String)> {
        super::combination_pieces(&printer(None), terms, |x| self.math(x))
    }

    /// The signed terms of a sum to break across lines, when the formula is one.
    pub(crate) fn terms(&self, m: &Math) -> Option<Vec<(bool, String)>> {
        match m {
            Math::Exact { value, main } if value.den().is_one() && value.num().len() > 1 => {
                Some(printer(*main).signed_terms(value.num()))
            }
            Math::Combination(terms) if terms.iter().filter(|t| !t.0.is_zero()).count() > 1 => {
                Some(self.pieces(terms))
            }
            _ => None,
        }
    }

    /// The lines of a display laid out as rows ([`Tex::layout`]): a long combination on
    /// the left of its relation is broken only in a display of one line (aligned with
    /// others, its rows would start where their left sides end).
    pub(crate) fn layout_all<'a>(&self, lines: &'a [Line]) -> Vec<Row<'a>> {
        let alone = lines.len() == 1;
        lines.iter().flat_map(|l| self.layout(l, alone)).collect()
    }

    /// A display line laid out as rows of an aligned display (`lhs &= rhs ...`), a sum at
    /// its end broken at + and - where the line is too wide (a combination on the left
    /// only where the line is `alone` in its display). The widths are measured in LaTeX;
    /// every format sets the same rows.
    pub(crate) fn layout<'a>(&self, line: &'a Line, alone: bool) -> Vec<Row<'a>> {
        let lhs = self.math(&line.lhs);
        let Some(((first_op, _), _)) = line.chain.split_first() else {
            return vec![Row {
                lhs: None,
                cells: vec![Cell::Math(&line.lhs)],
            }];
        };
        // a long sum on the left of `= 0`: break the sum, the relation closes the last row
        let breaks = alone || !matches!(line.lhs, Math::Combination(_));
        if visible_width(&lhs) > LINE_WIDTH && breaks {
            if let Some(pieces) = self.terms(&line.lhs) {
                let mut rows = break_sum(
                    Row {
                        lhs: None,
                        cells: Vec::new(),
                    },
                    (0, 0),
                    &line.lhs,
                    &pieces,
                );
                if let Some(last) = rows.last_mut() {
                    for (o, x) in &line.chain {
                        last.cells.push(Cell::Op(*o));
                        last.cells.push(Cell::Math(x));
                    }
                }
                return rows;
            }
        }
        let mut head = Row {
            lhs: Some(&line.lhs),
            cells: vec![Cell::Op(*first_op)],
        };
        let mut width = visible_width(&lhs) + visible_width(op(*first_op));
        let last = line.chain.len() - 1;
        for (k, (o, x)) in line.chain.iter().enumerate() {
            if k > 0 {
                head.cells.push(Cell::Op(*o));
                width += visible_width(op(*o));
            }
            let rendered = self.math(x);
            // breaking helps only when the left-hand side leaves room for the pieces; a wide
            // left-hand side keeps its line whole, to be scaled to the text width
            let room = visible_width(&lhs) + 16 <= LINE_WIDTH;
            if k == last && room && width + visible_width(&rendered) > LINE_WIDTH {
                if let Some(pieces) = self.terms(x) {
                    return break_sum(head, (width, visible_width(&lhs) + 2), x, &pieces);
                }
            }
            head.cells.push(Cell::Math(x));
            width += visible_width(&rendered);
        }
        vec![head]
    }

    /// Displayed lines as one formula: a single row as it is, several in an `aligned`
    /// environment (what Markdown shows, and what MathML carries for copying).
    pub fn display(&self, lines: &[Line]) -> String {
        let rows: Vec<String> = self.lines(lines);
        if rows.len() == 1 {
            strip_alignment(&rows[0])
        } else {
            format!(
                "\\begin{{aligned}}\n{}\n\\end{{aligned}}",
                rows.join(" \\\\\n")
            )
        }
    }

    /// The lines of a display as rows of an aligned environment (`lhs &= rhs ...`).
    pub fn lines(&self, lines: &[Line]) -> Vec<String> {
        self.layout_all(lines)
            .iter()
            .map(|r| self.row_tex(r))
            .collect()
    }

    fn row_tex(&self, row: &Row) -> String {
        let mut out = match row.lhs {
            Some(lhs) => {
                let lhs = self.math(lhs);
                // a `[` at the start of an aligned row is read as an optional argument by
                // MathJax
                if lhs.starts_with('[') {
                    format!("{{{lhs}}} &")
                } else {
                    format!("{lhs} &")
                }
            }
            None => "&".to_string(),
        };
        for (i, cell) in row.cells.iter().enumerate() {
            match cell {
                Cell::Op(o) => {
                    if i > 0 && *o != Op::Sep {
                        out.push(' ');
                    }
                    out.push_str(op(*o));
                }
                Cell::Math(x) => {
                    out.push(' ');
                    out.push_str(&self.math(x));
                }
                Cell::Quad => out.push_str("\\quad"),
                Cell::Terms { of, from, to } => {
                    let pieces = self.terms(of).unwrap_or_default();
                    out.push(' ');
                    for (k, (negative, body)) in pieces.iter().enumerate().take(*to).skip(*from) {
                        out.push_str(term_sign(k, k == *from, *negative));
                        out.push_str(body);
                    }
                }
            }
        }
        out
    }
}

/// The sign before the `k`-th term of a broken sum, `first` in its row: none or `-` for
/// the sum's first term, `+ ` or `- ` at the start of a continuation row, ` + ` or ` - `
/// between terms.
pub(crate) fn term_sign(k: usize, first: bool, negative: bool) -> &'static str {
    match (k, first, negative) {
        (0, _, true) => "-",
        (0, _, false) => "",
        (_, true, true) => "- ",
        (_, true, false) => "+ ",
        (_, false, true) => " - ",
        (_, false, false) => " + ",
    }
}

/// One row of a laid-out display: the left-hand side before the alignment point, the
/// cells after it.
#[derive(Clone, Debug, PartialEq)]
pub struct Row<'a> {
    /// The left-hand side; None on a continuation row.
    pub(crate) lhs: Option<&'a Math>,
    /// What follows the alignment point.
    pub(crate) cells: Vec<Cell<'a>>,
}

/// What a row sets after its alignment point.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Cell<'a> {
    /// A relation or operator.
    Op(Op),
    /// A formula.
    Math(&'a Math),
    /// The indent of a continuation row.
    Quad,
    /// Terms `from..to` of a sum (in the printer's order; see [`Tex::terms`]).
    Terms {
        /// The sum.
        of: &'a Math,
        /// The first term set.
        from: usize,
        /// One past the last term set.
        to: usize,
    },
}

/// `head t1 + t2 - ...` over several aligned rows.
fn break_sum<'a>(
    head: Row<'a>,
    (mut width, indent): (usize, usize),
    of: &'a Math,
    pieces: &[(bool, String)],
) -> Vec<Row<'a>> {
    let mut rows = Vec::new();
    let mut current = head;
    let mut from = 0;
    let close = |row: &mut Row<'a>, from: usize, to: usize| {
        row.cells.push(Cell::Terms { of, from, to });
    };
    for (i, (_, body)) in pieces.iter().enumerate() {
        let w = visible_width(body) + 2;
        if i > 0 && width + w > LINE_WIDTH {
            close(&mut current, from, i);
            rows.push(std::mem::replace(
                &mut current,
                Row {
                    lhs: None,
                    cells: vec![Cell::Quad],
                },
            ));
            from = i;
            width = indent + 4 + w;
            continue;
        }
        width += w;
    }
    close(&mut current, from, pieces.len());
    rows.push(current);
    rows
}

/// Visible width of LaTeX math, roughly in characters.
pub fn visible_width(latex: &str) -> usize {
    let mut n = 0;
    let mut chars = latex.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' => {
                let mut name = String::new();
                while let Some(&d) = chars.peek() {
                    if d.is_ascii_alphabetic() {
                        name.push(d);
                        chars.next();
                    } else {
                        break;
                    }
                }
                if name.is_empty() {
                    chars.next();
                }
                // a name of several letters in text italic sets wider than its letters
                // counted one by one (pdflatex: 7 of `\mathit{mB}` in a line of 54
                // counted letters overran it by 6 pt): two letters more per name
                if name == "mathit" {
                    n += 2;
                }
                if !matches!(
                    name.as_str(),
                    "left"
                        | "right"
                        | "frac"
                        | "dfrac"
                        | "tfrac"
                        | "mathrm"
                        | "mathit"
                        | "text"
                        | "begin"
                        | "end"
                        | "dot"
                        | "ddot"
                        | "quad"
                        | "qquad"
                        | "sqrt"
                        | ""
                ) {
                    n += 1;
                }
            }
            '{' | '}' | '^' | '_' | '&' | ' ' => {}
            _ => n += 1,
        }
    }
    n
}

/// Remove the alignment `&` outside environments (a single display line needs none).
pub(crate) fn strip_alignment(line: &str) -> String {
    let mut depth = 0i32;
    let mut out = String::with_capacity(line.len());
    let mut rest = line;
    while let Some(c) = rest.chars().next() {
        if rest.starts_with("\\begin{") {
            depth += 1;
        } else if rest.starts_with("\\end{") {
            depth -= 1;
        }
        if c == '&' && depth == 0 && !out.ends_with('\\') {
            rest = &rest[1..];
            continue;
        }
        out.push(c);
        rest = &rest[c.len_utf8()..];
    }
    out.trim().to_string()
}
