//! Formulas as presentation MathML (MathML Core, drawn by browsers without a script): one
//! function per construct of `report::math`, the structure `tex` gives them in LaTeX;
//! displays set the rows `Tex::layout` breaks them into. Every `<math>` carries the LaTeX
//! of `tex` in an `<annotation encoding="application/x-tex">`, for copying, and its spoken
//! form (`speech`) in `alttext`.

use super::tex::{bound_exponent, term_sign, visible_width, Cell, Row, Tex};
use crate::block::Line;
use crate::math::{Fence, Math, Notation, NumberStyle, Op};
use crate::number;
use mdof_algebra::print::{
    mathml_index, mathml_symbol, mathml_tall, tree_mathml, xml_escape as escape, Printer, Style,
};
use mdof_algebra::RatFunc;

/// Formulas to MathML, numbers to `digits` significant figures.
pub struct MathMl {
    /// Significant figures of computed numbers.
    pub digits: usize,
}

fn printer(main: Option<mdof_algebra::Var>) -> Printer {
    super::lead(Printer::with_main_opt(Style::MathMl, main))
}

fn mrow(items: &[String]) -> String {
    if items.len() == 1 {
        items[0].clone()
    } else {
        format!("<mrow>{}</mrow>", items.concat())
    }
}

/// What the printer wrote (a sequence of elements) as one element: as it is when it is one,
/// in a row when it is several.
fn one(elements: String) -> String {
    let mut depth = 0usize;
    let mut rest = elements.as_str();
    while let Some(k) = rest.find('<') {
        let end = rest[k..].find('>').map_or(rest.len(), |e| k + e + 1);
        let tag = &rest[k..end];
        if tag.starts_with("</") {
            depth = depth.saturating_sub(1);
        } else if !tag.ends_with("/>") {
            depth += 1;
        }
        rest = &rest[end..];
        if depth == 0 && !rest.is_empty() {
            return format!("<mrow>{elements}</mrow>");
        }
    }
    elements
}

fn mo(s: &str) -> String {
    format!("<mo>{s}</mo>")
}

const MINUS: &str = "&#x2212;";

/// A number as printed (`-3.2`, `1.5e-7`): a true minus, the exponent raised.
fn decimal(s: &str) -> String {
    let (mantissa, exponent) = match s.find('e') {
        Some(i) => (&s[..i], Some(&s[i + 1..])),
        None => (s, None),
    };
    let signed = |t: &str| match t.strip_prefix('-') {
        Some(rest) => format!("<mrow>{}<mn>{}</mn></mrow>", mo(MINUS), escape(rest)),
        None => format!("<mn>{}</mn>", escape(t.trim_start_matches('+'))),
    };
    match exponent {
        None => signed(mantissa),
        Some(e) => format!(
            "<mrow>{}{}<msup><mn>10</mn>{}</msup></mrow>",
            signed(mantissa),
            mo("&#xD7;"),
            signed(e)
        ),
    }
}

/// A unit as typed, upright: `kg m^2` is kg m² with a thin space between the factors.
pub(crate) fn unit(u: &str) -> String {
    let mut items: Vec<String> = Vec::new();
    let mut word = String::new();
    let flush = |word: &mut String, items: &mut Vec<String>| {
        if !word.is_empty() {
            items.push(format!(r#"<mi mathvariant="normal">{}</mi>"#, escape(word)));
            word.clear();
        }
    };
    let mut chars = u.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            ' ' | '*' | '.' | '·' => {
                flush(&mut word, &mut items);
                items.push(r#"<mspace width="0.1667em"/>"#.into());
            }
            '/' => {
                flush(&mut word, &mut items);
                items.push(r#"<mo lspace="0" rspace="0">/</mo>"#.into());
            }
            '^' => {
                flush(&mut word, &mut items);
                let mut exp = String::new();
                while let Some(&d) = chars.peek() {
                    if d.is_ascii_digit() || d == '-' {
                        exp.push(d);
                        chars.next();
                    } else {
                        break;
                    }
                }
                let base = items.pop().unwrap_or_else(|| "<mrow></mrow>".into());
                let exp = match exp.strip_prefix('-') {
                    Some(rest) => format!("<mn>{MINUS}{rest}</mn>"),
                    None => format!("<mn>{exp}</mn>"),
                };
                items.push(format!("<msup>{base}{exp}</msup>"));
            }
            c => word.push(c),
        }
    }
    flush(&mut word, &mut items);
    mrow(&items)
}

/// Upright text inside math: a function's name, a word, or a phrase.
fn words(s: &str) -> String {
    if s.is_empty() {
        return String::new();
    }
    if s.chars().all(|c| c.is_ascii_alphabetic()) {
        let variant = if s.chars().count() == 1 {
            r#" mathvariant="normal""#
        } else {
            ""
        };
        format!("<mi{variant}>{s}</mi>")
    } else {
        format!("<mtext>{}</mtext>", escape(s))
    }
}

fn op(o: Op) -> String {
    match o {
        Op::Eq => mo("="),
        Op::Approx => mo("&#x2248;"),
        Op::Le => mo("&#x2264;"),
        Op::Lt => mo("&lt;"),
        Op::Ge => mo("&#x2265;"),
        Op::Implies => mo("&#x21D2;"),
        Op::Plus => mo("+"),
        Op::Minus => mo(MINUS),
        Op::PlusMinus => mo("&#x2213;"),
        Op::Times => String::new(),
        Op::Partial => "<mi>&#x2202;</mi>".into(),
        Op::Sep => format!("{}{}", mo(","), r#"<mspace width="1em"/>"#),
        Op::Gap => r#"<mspace width="1em"/>"#.into(),
    }
}

/// The opening and closing fences, growing with their content or not.
fn fences(f: Fence, stretchy: bool) -> (String, String) {
    let attr = if stretchy { "" } else { r#" stretchy="false""# };
    let (open, close) = match f {
        Fence::Paren => ("(", ")"),
        Fence::Bracket => ("[", "]"),
        Fence::Brace => ("{", "}"),
        Fence::Bar => ("|", "|"),
    };
    (
        format!("<mo{attr}>{open}</mo>"),
        format!("<mo{attr}>{close}</mo>"),
    )
}

/// Displays wider than this (in LaTeX's visible characters) are also set broken at their
/// relations, the form a phone shows: about what a 390 px column holds.
const PHONE_WIDTH: usize = 36;

/// A stacked determinant wider than this (in LaTeX's visible characters, `stacked_width`)
/// is set at 0.85 of the size on a phone (`mtable.det.dense`).
const DENSE_WIDTH: usize = 44;

impl MathMl {
    fn tex(&self) -> Tex {
        Tex {
            digits: self.digits,
        }
    }

    /// A formula as one MathML element.
    pub fn math(&self, m: &Math) -> String {
        match m {
            // the printer writes a sequence of elements: one row holds them
            Math::Exact { value, main } => one(printer(*main).ratfunc(value)),
            Math::Factored(f) => one(printer(Some(f.var)).factorisation(f)),
            Math::Typed { tree, .. } => tree_mathml(tree),
            Math::Combination(terms) => self.combination(terms),
            Math::Number { value, style } => match style {
                NumberStyle::Sig => decimal(&number::sig(*value, self.digits)),
                NumberStyle::Short => decimal(&number::short(*value, self.digits)),
                NumberStyle::Bound => format!(
                    "<msup><mn>10</mn>{}</msup>",
                    decimal(&bound_exponent(*value).to_string())
                ),
            },
            Math::Int(n) => decimal(&n.to_string()),
            Math::Index(s) => mathml_index(s),
            Math::Literal(s) => decimal(&s.replace('E', "e").replace("e+", "e")),
            Math::Symbol(s) => mathml_symbol(s),
            Math::Text(s) => words(s),
            Math::Unit(u) if u == crate::math::DEGREE => {
                r#"<mo lspace="0" rspace="0">°</mo>"#.to_string()
            }
            Math::Unit(u) => format!(r#"<mrow><mspace width="0.3333em"/>{}</mrow>"#, unit(u)),
            Math::Op(o) => op(*o),
            Math::Row(items) => self.row(items),
            Math::Frac(a, b) => format!("<mfrac>{}{}</mfrac>", self.math(a), self.math(b)),
            Math::Root(a) => format!("<msqrt>{}</msqrt>", self.math(a)),
            Math::Sub(a, b) => format!("<msub>{}{}</msub>", self.math(a), self.math(b)),
            Math::Sup(a, b) => match &**a {
                Math::Sub(x, y) => {
                    format!(
                        "<msubsup>{}{}{}</msubsup>",
                        self.math(x),
                        self.math(y),
                        self.math(b)
                    )
                }
                _ => format!("<msup>{}{}</msup>", self.math(a), self.math(b)),
            },
            Math::Fenced(f, a) => {
                let inner = self.math(a);
                // LaTeX's `[M]` and `\{x\}` keep their size; its `\left(` grows
                let grows = matches!(f, Fence::Paren | Fence::Bar) && mathml_tall(&inner);
                let (open, close) = fences(*f, grows);
                format!("<mrow>{open}{inner}{close}</mrow>")
            }
            Math::List(f, items) => {
                let sep = format!("{}{}", mo(","), r#"<mspace width="0.3333em"/>"#);
                let inner = items
                    .iter()
                    .map(|x| self.math(x))
                    .collect::<Vec<_>>()
                    .join(&sep);
                let (open, close) = fences(*f, mathml_tall(&inner));
                format!("<mrow>{open}{inner}{close}</mrow>")
            }
            Math::Matrix(f, rows) => self.matrix(*f, rows),
            Math::Notation(n) => match n {
                Notation::TimeDerivative => {
                    "<mfrac><mi>d</mi><mrow><mi>d</mi><mi>t</mi></mrow></mfrac>".into()
                }
                Notation::Transpose => "<mi>T</mi>".into(),
                Notation::VDots => mo("&#x22EE;"),
                Notation::HDots => mo("&#x22EF;"),
                Notation::DDots => mo("&#x22F1;"),
                Notation::Sum => r#"<mo largeop="true" movablelimits="true">&#x2211;</mo>"#.into(),
            },
        }
    }

    /// A matrix in its brackets; a determinant's bars are the table's borders (a bar
    /// grows only with a mathematical font, and many systems have none).
    fn matrix(&self, f: Fence, rows: &[Vec<Math>]) -> String {
        let body: String = rows
            .iter()
            .map(|r| {
                let cells: String = r
                    .iter()
                    .map(|x| format!("<mtd>{}</mtd>", self.math(x)))
                    .collect();
                format!("<mtr>{cells}</mtr>")
            })
            .collect();
        if f == Fence::Bar {
            return format!(r#"<mrow><mtable class="det">{body}</mtable></mrow>"#);
        }
        let (open, close) = fences(f, true);
        format!(r#"<mrow>{open}<mtable class="matrix">{body}</mtable>{close}</mrow>"#)
    }

    fn row(&self, items: &[Math]) -> String {
        let parts: Vec<String> = items
            .iter()
            .map(|x| self.math(x))
            .filter(|s| !s.is_empty())
            .collect();
        if parts.is_empty() {
            return "<mrow></mrow>".into();
        }
        mrow(&parts)
    }

    fn combination(&self, terms: &[(RatFunc, Math)]) -> String {
        let mut out = Vec::new();
        for (negative, body) in self.pieces(terms) {
            if negative {
                out.push(mo(MINUS));
            } else if !out.is_empty() {
                out.push(mo("+"));
            }
            out.push(body);
        }
        match out.as_slice() {
            [] => "<mn>0</mn>".into(),
            // one term: its coefficient and factor as one element
            [term] => one(term.clone()),
            _ => mrow(&out),
        }
    }

    /// The signed terms of a combination, zeros left out.
    fn pieces(&self, terms: &[(RatFunc, Math)]) -> Vec<(bool, String)> {
        super::combination_pieces(&printer(None), terms, |x| self.math(x))
    }

    /// The terms of a sum as [`Tex::terms`] orders them, in MathML.
    fn terms(&self, m: &Math) -> Vec<(bool, String)> {
        match m {
            Math::Exact { value, main } if value.den().is_one() && value.num().len() > 1 => {
                printer(*main).signed_terms(value.num())
            }
            Math::Combination(terms) if terms.iter().filter(|t| !t.0.is_zero()).count() > 1 => {
                self.pieces(terms)
            }
            _ => Vec::new(),
        }
    }

    /// The cells of one laid-out row: the left-hand side, and what follows the alignment.
    fn row_cells(&self, row: &Row) -> (String, String) {
        let lhs = row.lhs.map(|m| self.math(m)).unwrap_or_default();
        let mut right = Vec::new();
        for cell in &row.cells {
            match cell {
                Cell::Op(o) => right.push(op(*o)),
                Cell::Math(x) => right.push(self.math(x)),
                Cell::Quad => right.push(r#"<mspace width="1em"/>"#.into()),
                Cell::Terms { of, from, to } => {
                    for (k, (negative, body)) in
                        self.terms(of).into_iter().enumerate().take(*to).skip(*from)
                    {
                        match term_sign(k, k == *from, negative).trim() {
                            "" => {}
                            "-" => right.push(mo(MINUS)),
                            _ => right.push(mo("+")),
                        }
                        right.push(body);
                    }
                }
            }
        }
        (lhs, format!("<mrow>{}</mrow>", right.concat()))
    }

    /// A `<math>` element around `body`, with its spoken form (`alttext`, for screen
    /// readers) and the LaTeX for copying.
    fn wrap(body: &str, tex: &str, block: bool) -> String {
        let display = if block { r#" display="block""# } else { "" };
        format!(
            r#"<math{display} alttext="{}"><semantics>{body}<annotation encoding="application/x-tex">{}</annotation></semantics></math>"#,
            escape(&super::speech::spoken(tex)),
            escape(tex.trim())
        )
    }

    /// An inline formula.
    pub(crate) fn inline(&self, m: &Math) -> String {
        Self::wrap(&self.math(m), &self.tex().math(m), false)
    }

    /// Displayed lines, aligned at their first relation: one row a plain formula, several a
    /// table of right- and left-aligned cells.
    pub fn display(&self, lines: &[Line]) -> String {
        let tex = self.tex();
        let rows: Vec<Row> = tex.layout_all(lines);
        let cells: Vec<(String, String)> = rows.iter().map(|r| self.row_cells(r)).collect();
        let body = match cells.as_slice() {
            [(lhs, right)] => {
                let line = format!("<mrow>{lhs}{right}</mrow>");
                match self.broken(&rows[0], &tex.display(lines)) {
                    Some(broken) => {
                        format!(r#"<mrow><mrow class="line">{line}</mrow>{broken}</mrow>"#)
                    }
                    None => line,
                }
            }
            _ => {
                let body: String = cells
                    .iter()
                    .map(|(l, r)| format!("<mtr><mtd>{l}</mtd><mtd>{r}</mtd></mtr>"))
                    .collect();
                format!(r#"<mtable class="align" columnalign="right left">{body}</mtable>"#)
            }
        };
        Self::wrap(&body, &tex.display(lines), true)
    }

    /// A one-row display wider than a phone's column, set as a phone sets it: a line
    /// broken after each relation and each separator (`det A =` / `|...| =` / `0`), a row
    /// of items (`{x} = ..., {v} = ...`) after each separator, so that a determinant or a
    /// matrix starts a line instead of being pushed off the screen. The stylesheet shows this form (`mtable.broken`) instead of the line
    /// (`mrow.line`) on a narrow screen; one `<math>` holds both, so the formula keeps one
    /// spoken form and one LaTeX. None when the display is narrow or has nothing to break at.
    fn broken(&self, row: &Row, tex: &str) -> Option<String> {
        if visible_width(tex) <= PHONE_WIDTH {
            return None;
        }
        // a row of items (`{x} = (...), {v} = (...)`) breaks after each separator only
        let items: Vec<Cell>;
        let cells: &[Cell] = match (row.lhs, row.cells.as_slice()) {
            (None, [Cell::Math(Math::Row(parts))]) => {
                items = parts
                    .iter()
                    .map(|m| match m {
                        Math::Op(o) => Cell::Op(*o),
                        m => Cell::Math(m),
                    })
                    .collect();
                &items
            }
            (None, _) => return None,
            (Some(_), cells) => cells,
        };
        let mut lines: Vec<Vec<Cell>> = vec![Vec::new()];
        for cell in cells {
            let ends = match cell {
                Cell::Op(Op::Sep) => true,
                Cell::Op(Op::Eq | Op::Approx | Op::Le | Op::Lt | Op::Ge | Op::Implies) => {
                    row.lhs.is_some()
                }
                _ => false,
            };
            lines.last_mut()?.push(cell.clone());
            if ends {
                lines.push(Vec::new());
            }
        }
        lines.retain(|l| !l.is_empty());
        // a short end (`= 0`) stays on the line of what it closes
        let short_end = match lines.last().map(Vec::as_slice) {
            Some([Cell::Math(last)]) => visible_width(&self.tex().math(last)) <= 3,
            _ => false,
        };
        if short_end && lines.len() > 2 {
            if let Some(last) = lines.pop() {
                lines.last_mut()?.extend(last);
            }
        }
        if lines.len() < 2 {
            return None;
        }
        let mut out = String::from(r#"<mtable class="broken" columnalign="left">"#);
        for (i, cells) in lines.into_iter().enumerate() {
            let right = match cells.iter().any(|c| self.wide_det(c).is_some()) {
                // a determinant wider than a phone: its entries stacked, each on two lines
                true => cells
                    .iter()
                    .map(|c| match self.wide_det(c) {
                        Some(rows) => self.stacked_det(rows),
                        None => {
                            self.row_cells(&Row {
                                lhs: None,
                                cells: vec![c.clone()],
                            })
                            .1
                        }
                    })
                    .collect(),
                false => self.row_cells(&Row { lhs: None, cells }).1,
            };
            let first = match row.lhs {
                Some(lhs) if i == 0 => self.math(lhs),
                _ => String::new(),
            };
            out.push_str(&format!("<mtr><mtd>{first}{right}</mtd></mtr>"));
        }
        out.push_str("</mtable>");
        Some(out)
    }

    /// The rows of a determinant wider than a phone's column, if the cell is one.
    fn wide_det<'c>(&self, cell: &'c Cell) -> Option<&'c [Vec<Math>]> {
        match cell {
            Cell::Math(m @ Math::Matrix(Fence::Bar, rows))
                if visible_width(&self.tex().math(m)) > PHONE_WIDTH =>
            {
                Some(rows)
            }
            _ => None,
        }
    }

    /// A determinant as a phone sets it: each entry that is a sum (`k1 + k2 - m1 lambda`)
    /// on two lines, its last term (the lambda term) under the rest, so that every column
    /// is on the screen at once.
    fn stacked_det(&self, rows: &[Vec<Math>]) -> String {
        let body: String = rows
            .iter()
            .map(|r| {
                let cells: String = r
                    .iter()
                    .map(|x| format!("<mtd>{}</mtd>", self.stacked_entry(x)))
                    .collect();
                format!("<mtr>{cells}</mtr>")
            })
            .collect();
        // a wide one (four columns, or long entries) set a little smaller as well
        let class = if rows.len() >= 4 || self.stacked_width(rows) > DENSE_WIDTH {
            "det dense"
        } else {
            "det"
        };
        format!(r#"<mrow><mtable class="{class}">{body}</mtable></mrow>"#)
    }

    /// The width of a stacked determinant in LaTeX's visible characters: each column as
    /// wide as its widest line, and a character of room each side.
    fn stacked_width(&self, rows: &[Vec<Math>]) -> usize {
        let tex = self.tex();
        let width = |x: &Math| match x {
            Math::Combination(terms) if terms.iter().filter(|t| !t.0.is_zero()).count() > 1 => {
                let mut pieces = tex.terms(x).unwrap_or_default();
                let last = pieces.pop().map_or(0, |(_, b)| visible_width(&b) + 1);
                let first: usize = pieces.iter().map(|(_, b)| visible_width(b) + 3).sum();
                first.max(last)
            }
            x => visible_width(&tex.math(x)),
        };
        let columns = rows.first().map_or(0, Vec::len);
        (0..columns)
            .map(|j| {
                rows.iter()
                    .filter_map(|r| r.get(j))
                    .map(width)
                    .max()
                    .unwrap_or(0)
                    + 2
            })
            .sum()
    }

    fn stacked_entry(&self, x: &Math) -> String {
        let Math::Combination(terms) = x else {
            return self.math(x);
        };
        let mut pieces = self.pieces(terms);
        let Some(last) = pieces.pop().filter(|_| !pieces.is_empty()) else {
            return self.math(x);
        };
        let signed = |pieces: Vec<(bool, String)>, lead: bool| {
            let mut out = Vec::new();
            for (negative, body) in pieces {
                if negative {
                    out.push(mo(MINUS));
                } else if lead || !out.is_empty() {
                    out.push(mo("+"));
                }
                out.push(body);
            }
            mrow(&out)
        };
        format!(
            r#"<mtable class="stack" columnalign="left"><mtr><mtd>{}</mtd></mtr><mtr><mtd>{}</mtd></mtr></mtable>"#,
            signed(pieces, false),
            signed(vec![last], true)
        )
    }

    /// A formula typed as TeX in a problem's description, as MathML when it is
    /// one this reads (`\theta_1`, `x^2`, `\frac{k}{m}`; see `report::markup`).
    pub(crate) fn typed_tex(&self, tex: &str) -> Option<String> {
        let m = crate::markup::tex_math(tex)?;
        Some(Self::wrap(&self.math(&m), tex, false))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{frac, int, row, sym};

    #[test]
    fn a_line_wider_than_a_phone_is_also_set_broken_after_its_relations() {
        let long = row((1..=14)
            .map(|i| frac(sym(format!("k{i}")), sym(format!("m{i}"))))
            .collect());
        let out = MathMl { digits: 4 }.display(&[Line::eq(sym("D"), long).then(Op::Eq, int(0))]);
        let (line, broken) = out
            .split_once("<mtable")
            .unwrap_or_else(|| panic!("no broken form: {out}"));
        assert!(line.contains(r#"<semantics><mrow><mrow class="line"><mrow><mi>D</mi>"#));
        // `D =` on the first line, the rest with its short end `= 0` on the second
        assert!(broken.starts_with(
            r#" class="broken" columnalign="left"><mtr><mtd><mi>D</mi><mrow><mo>=</mo></mrow></mtd></mtr><mtr><mtd><mrow><mrow><mfrac>"#
        ));
        assert!(broken.contains(
            "<mo>=</mo><mn>0</mn></mrow></mtd></mtr></mtable></mrow><annotation encoding=\"application/x-tex\">D = \\frac{k_{1}}{m_{1}}"
        ));
        assert!(broken.ends_with("\\frac{k_{14}}{m_{14}} = 0</annotation></semantics></math>"));
        assert_eq!(broken.matches("<mtr>").count(), 2);
        // a narrow line is only the line
        let narrow = MathMl { digits: 4 }.display(&[Line::eq(sym("a"), int(1))]);
        assert!(!narrow.contains("broken") && !narrow.contains("class=\"line\""));
    }
}
