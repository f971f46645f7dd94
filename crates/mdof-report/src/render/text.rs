//! Plain text for the terminal: formulas in the problem-file syntax (the same strings as
//! the JSON, never wrapped), matrices laid out on several lines, tables in columns.

use crate::block::{Block, Inline, Line, Table};
use crate::math::{Fence, Math, Notation, NumberStyle, Op};
use crate::number;
use mdof_algebra::print::{Printer, Style};
use mdof_algebra::RatFunc;
use std::fmt::Write;

/// The plain-text renderer.
pub struct Text {
    /// Significant figures of computed numbers.
    pub digits: usize,
}

fn printer(main: Option<mdof_algebra::Var>) -> Printer {
    super::lead(Printer::with_main_opt(Style::Text, main))
}

fn op(o: Op) -> &'static str {
    match o {
        Op::Eq => " = ",
        Op::Approx => " ~ ",
        Op::Le => " <= ",
        Op::Lt => "< ",
        Op::Ge => " >= ",
        Op::Implies => " => ",
        Op::Plus => " + ",
        Op::Minus => " - ",
        Op::PlusMinus => " -+ ",
        Op::Times => "*",
        Op::Partial => "d",
        Op::Sep => ", ",
        Op::Gap => "  ",
    }
}

/// Whether a piece of text needs parentheses as an operand of `/` or `^`.
fn compound(s: &str) -> bool {
    let mut depth = 0i32;
    for (i, c) in s.char_indices() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            ' ' | '+' | '*' | '/' if depth == 0 => return true,
            '-' if depth == 0 && i > 0 => return true,
            _ => {}
        }
    }
    false
}

fn wrap(s: String) -> String {
    if compound(&s) {
        format!("({s})")
    } else {
        s
    }
}

/// The longest line of a display, its indent included (README: every line within 240
/// characters).
pub(crate) const MAX_LINE: usize = 240;

/// A one-line display too long for `MAX_LINE` (with the display's indent of four), broken
/// before a `+` or `-` of a sum or after the comma of a list, outside every bracket; each
/// continuation indented by `indent` (past the relation; four when that is far in). A
/// line with no such place is left whole.
fn break_line(line: &str, indent: usize) -> Vec<String> {
    let limit = MAX_LINE - 4;
    let chars: Vec<char> = line.chars().collect();
    if chars.len() <= limit {
        return vec![line.to_string()];
    }
    // where a continuation may start: at `+ x` / `- x` of " + ", or after ", "
    let mut starts = Vec::new();
    let mut depth = 0i32;
    for i in 0..chars.len() {
        match chars[i] {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            ' ' if depth == 0
                && i + 2 < chars.len()
                && matches!(chars[i + 1], '+' | '-')
                && chars[i + 2] == ' '
                && i > 0 =>
            {
                starts.push((i, i + 1));
            }
            ',' if depth == 0 && chars.get(i + 1) == Some(&' ') => starts.push((i + 1, i + 2)),
            _ => {}
        }
    }
    // past the relation, or four columns in when the left-hand side is itself long
    let pad = if indent <= limit / 2 { indent } else { 4 };
    let mut out = Vec::new();
    let (mut from, mut used) = (0usize, 0usize);
    let mut last: Option<(usize, usize)> = None;
    for &(end, next) in &starts {
        if end - from + used > limit {
            if let Some((e, n)) = last.take() {
                out.push(chars[from..e].iter().collect::<String>());
                from = n;
                used = pad;
            }
        }
        if end - from + used <= limit {
            last = Some((end, next));
        }
    }
    if chars.len() - from + used > limit {
        if let Some((e, n)) = last {
            out.push(chars[from..e].iter().collect::<String>());
            from = n;
        }
    }
    out.push(chars[from..].iter().collect::<String>());
    let mut lines = out.into_iter();
    let first = lines.next().unwrap_or_default();
    std::iter::once(first)
        .chain(lines.map(|l| format!("{}{l}", " ".repeat(pad))))
        .collect()
}

/// A block of text lines with a baseline, for formulas that span several lines.
struct TextBox {
    lines: Vec<String>,
    base: usize,
}

impl TextBox {
    fn single(s: String) -> TextBox {
        TextBox {
            lines: vec![s],
            base: 0,
        }
    }
    fn width(&self) -> usize {
        self.lines
            .iter()
            .map(|l| l.chars().count())
            .max()
            .unwrap_or(0)
    }
}

fn hconcat(boxes: Vec<TextBox>) -> TextBox {
    let above = boxes.iter().map(|b| b.base).max().unwrap_or(0);
    let below = boxes
        .iter()
        .map(|b| b.lines.len() - b.base - 1)
        .max()
        .unwrap_or(0);
    let height = above + below + 1;
    let mut lines = vec![String::new(); height];
    for b in &boxes {
        let w = b.width();
        let top = above - b.base;
        for (i, line) in lines.iter_mut().enumerate() {
            let content = i
                .checked_sub(top)
                .and_then(|k| b.lines.get(k))
                .map_or("", String::as_str);
            let pad = w - content.chars().count();
            line.push_str(content);
            line.push_str(&" ".repeat(pad));
        }
    }
    for l in &mut lines {
        let trimmed = l.trim_end().len();
        l.truncate(trimmed);
    }
    TextBox { lines, base: above }
}

impl Text {
    /// A formula on one line.
    pub(crate) fn math(&self, m: &Math) -> String {
        match m {
            Math::Exact { value, main } => printer(*main).ratfunc(value),
            Math::Factored(f) => printer(Some(f.var)).factorisation(f),
            Math::Typed { text, .. } => text.clone(),
            Math::Combination(terms) => self.combination(terms),
            Math::Number { value, style } => match style {
                NumberStyle::Sig => number::sig(*value, self.digits),
                NumberStyle::Short => number::short(*value, self.digits),
                NumberStyle::Bound => {
                    format!("1e{}", super::tex::bound_exponent(*value))
                }
            },
            Math::Int(n) => n.to_string(),
            Math::Symbol(s) | Math::Text(s) | Math::Literal(s) | Math::Index(s) => s.clone(),
            Math::Unit(u) if u == crate::math::DEGREE => u.clone(),
            Math::Unit(u) => format!(" {u}"),
            Math::Op(o) => op(*o).to_string(),
            Math::Row(items) => self.row(items),
            Math::Frac(a, b) => format!("{}/{}", wrap(self.math(a)), wrap(self.math(b))),
            Math::Root(a) => format!("sqrt({})", self.math(a)),
            Math::Sub(a, b) => format!("{}_{}", self.math(a), self.math(b)),
            Math::Sup(a, b) => format!("{}^{}", wrap(self.math(a)), wrap(self.math(b))),
            Math::Fenced(f, a) => {
                let (open, close) = fence(*f);
                format!("{open}{}{close}", self.math(a))
            }
            Math::List(f, items) => {
                let (open, close) = fence(*f);
                let inner: Vec<String> = items.iter().map(|x| self.math(x)).collect();
                format!("{open}{}{close}", inner.join(", "))
            }
            Math::Matrix(f, rows) => {
                let inner: Vec<String> = rows
                    .iter()
                    .map(|r| {
                        let cells: Vec<String> = r.iter().map(|x| self.math(x)).collect();
                        format!("[{}]", cells.join(", "))
                    })
                    .collect();
                match f {
                    Fence::Brace => format!(
                        "{{{}}}",
                        rows.iter()
                            .flatten()
                            .map(|x| self.math(x))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                    Fence::Bar => format!("det[{}]", inner.join(", ")),
                    _ => format!("[{}]", inner.join(", ")),
                }
            }
            Math::Notation(n) => match n {
                Notation::TimeDerivative => "d/dt".into(),
                Notation::Transpose => "T".into(),
                Notation::VDots => "⋮".into(),
                Notation::HDots => "⋯".into(),
                Notation::DDots => "⋱".into(),
                Notation::Sum => "sum".into(),
            },
        }
    }

    fn glue(prev: &str, next: &Math, next_text: &str) -> &'static str {
        if matches!(next, Math::Op(_) | Math::Unit(_)) || prev.ends_with(' ') {
            return "";
        }
        let end = prev.chars().last();
        let start = next_text.chars().next();
        match (end, start) {
            (Some(a), Some(b))
                if (a.is_alphanumeric() || a == '\'' || a == ')' || a == ']' || a == '}')
                    && (b.is_alphanumeric() || b == '[') =>
            {
                " "
            }
            _ => "",
        }
    }

    fn row(&self, items: &[Math]) -> String {
        let mut out = String::new();
        let mut previous: Option<&Math> = None;
        for x in items {
            let mut s = self.math(x);
            // a leading minus is a sign, not an operator between terms
            if previous.is_none() && matches!(x, Math::Op(Op::Minus)) {
                s = "-".into();
            }
            match previous {
                // d/dt applies to what follows: d/dt(dT/dx')
                Some(Math::Notation(Notation::TimeDerivative)) => s = format!("({s})"),
                Some(Math::Op(Op::Partial)) => {}
                _ => out.push_str(Self::glue(&out, x, &s)),
            }
            out.push_str(&s);
            previous = Some(x);
        }
        out
    }

    fn combination(&self, terms: &[(RatFunc, Math)]) -> String {
        super::joined(super::combination_pieces(&printer(None), terms, |x| {
            self.math(x)
        }))
    }

    /// A formula laid out over several lines where it holds a matrix.
    fn layout(&self, m: &Math) -> TextBox {
        match m {
            Math::Matrix(f, rows) if rows.len() > 1 => self.matrix_box(*f, rows),
            Math::Row(items) if items.iter().any(multiline) => {
                let mut boxes = Vec::new();
                let mut prev = String::new();
                for x in items {
                    let b = self.layout(x);
                    let first = b.lines.get(b.base).cloned().unwrap_or_default();
                    let g = Self::glue(&prev, x, first.trim_start());
                    if !g.is_empty() {
                        boxes.push(TextBox::single(g.to_string()));
                    }
                    prev = b.lines.get(b.base).cloned().unwrap_or_default();
                    boxes.push(b);
                }
                hconcat(boxes)
            }
            _ => TextBox::single(self.math(m)),
        }
    }

    fn matrix_box(&self, f: Fence, rows: &[Vec<Math>]) -> TextBox {
        let cells: Vec<Vec<String>> = rows
            .iter()
            .map(|r| r.iter().map(|x| self.math(x)).collect())
            .collect();
        let cols = cells.iter().map(Vec::len).max().unwrap_or(0);
        let widths: Vec<usize> = (0..cols)
            .map(|j| {
                cells
                    .iter()
                    .filter_map(|r| r.get(j))
                    .map(|c| c.chars().count())
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let n = cells.len();
        let lines = cells
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let (open, close) = match (f, i) {
                    (Fence::Bar, _) => ("|", "|"),
                    (Fence::Brace, 0) => ("⎧", "⎫"),
                    (Fence::Brace, i) if i == n - 1 => ("⎩", "⎭"),
                    (Fence::Brace, _) => ("⎪", "⎪"),
                    (_, 0) => ("⎡", "⎤"),
                    (_, i) if i == n - 1 => ("⎣", "⎦"),
                    _ => ("⎢", "⎥"),
                };
                let body: Vec<String> = r
                    .iter()
                    .zip(&widths)
                    .map(|(c, w)| format!("{c:>w$}", w = *w))
                    .collect();
                format!("{open} {} {close}", body.join("  "))
            })
            .collect();
        TextBox {
            lines,
            base: (n - 1) / 2,
        }
    }

    /// Display lines, aligned at their first relation.
    fn display(&self, lines: &[Line]) -> Vec<String> {
        let lhs: Vec<TextBox> = lines.iter().map(|l| self.layout(&l.lhs)).collect();
        let width = lhs
            .iter()
            .zip(lines)
            .filter(|(_, l)| !l.chain.is_empty())
            .map(|(b, _)| b.width())
            .max()
            .unwrap_or(0);
        let mut out = Vec::new();
        for (l, left) in lines.iter().zip(lhs) {
            let mut boxes = Vec::new();
            if l.chain.is_empty() {
                boxes.push(left);
            } else {
                let w = left.width();
                boxes.push(left);
                boxes.push(TextBox::single(" ".repeat(width - w)));
                for (o, x) in &l.chain {
                    boxes.push(TextBox::single(op(*o).to_string()));
                    boxes.push(self.layout(x));
                }
            }
            let laid = hconcat(boxes).lines;
            match laid.as_slice() {
                [one] => out.extend(break_line(one, width + 3)),
                _ => out.extend(laid),
            }
        }
        out
    }

    fn inlines(&self, items: &[Inline]) -> String {
        items
            .iter()
            .map(|i| match i {
                Inline::Text(s) | Inline::Bold(s) | Inline::Emph(s) | Inline::Code(s) => s.clone(),
                Inline::Tex(s) => crate::markup::tex_as_text(s),
                Inline::Math(x) => self.math(x),
            })
            .collect()
    }

    fn table(&self, t: &Table) -> Vec<String> {
        let mut rows: Vec<Vec<String>> = vec![t.header.iter().map(|c| self.inlines(c)).collect()];
        rows.extend(
            t.rows
                .iter()
                .map(|r| r.iter().map(|c| self.inlines(c)).collect()),
        );
        let cols = rows.iter().map(Vec::len).max().unwrap_or(0);
        let widths: Vec<usize> = (0..cols)
            .map(|j| {
                rows.iter()
                    .filter_map(|r| r.get(j))
                    .map(|c| c.chars().count())
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let mut out = Vec::new();
        for (i, r) in rows.iter().enumerate() {
            let cells: Vec<String> = r
                .iter()
                .zip(&widths)
                .map(|(c, w)| format!("{c:<w$}", w = *w))
                .collect();
            out.push(cells.join("  ").trim_end().to_string());
            if i == 0 {
                out.push(
                    widths
                        .iter()
                        .map(|w| "-".repeat(*w))
                        .collect::<Vec<_>>()
                        .join("  "),
                );
            }
        }
        out
    }

    /// The document as plain text. Level-1 headings are underlined with `=`, level 2 with
    /// `-`, deeper ones numbered.
    pub fn render(&self, blocks: &[Block]) -> String {
        let mut out = String::new();
        let mut section = 0;
        let mut previous: Option<&Block> = None;
        for block in blocks {
            // a blank line between blocks, but not between a lead-in and its formulas
            let lead_in =
                matches!(previous, Some(Block::Para(_))) && matches!(block, Block::Display(_));
            if previous.is_some()
                && !lead_in
                && !matches!(block, Block::Heading(..) | Block::Figure(_))
            {
                out.push('\n');
            }
            if !matches!(block, Block::Figure(_)) {
                previous = Some(block);
            }
            match block {
                Block::Heading(level, s) => {
                    if !out.is_empty() {
                        let kept = out.trim_end_matches('\n').len();
                        out.truncate(kept);
                        out.push('\n');
                    }
                    match level {
                        0 | 1 => {
                            let _ = writeln!(out, "{s}\n{}\n", "=".repeat(s.chars().count()));
                            previous = None;
                        }
                        2 => {
                            let _ = writeln!(out, "\n{s}\n{}\n", "-".repeat(s.chars().count()));
                            previous = None;
                        }
                        _ => {
                            section += 1;
                            let _ = writeln!(out, "\n{section}. {s}\n");
                            previous = None;
                        }
                    }
                    continue;
                }
                Block::Para(items) => {
                    let _ = writeln!(out, "{}", self.inlines(items));
                }
                Block::Display(lines) => {
                    for l in self.display(lines) {
                        let _ = writeln!(out, "    {l}");
                    }
                }
                Block::Table(t) => {
                    for l in self.table(t) {
                        let _ = writeln!(out, "    {l}");
                    }
                }
                Block::Bullets(items) => {
                    for i in items {
                        let _ = writeln!(out, "  - {}", self.inlines(i));
                    }
                }
                Block::Numbered(items) => {
                    for (k, i) in items.iter().enumerate() {
                        let _ = writeln!(out, "  {}. {}", k + 1, self.inlines(i));
                    }
                }
                // a figure draws what the tables beside it give
                Block::Figure(_) => continue,
                Block::Note(n) => {
                    let _ = writeln!(out, "Note: {}", n.message);
                }
            }
        }
        out
    }
}

fn fence(f: Fence) -> (&'static str, &'static str) {
    match f {
        Fence::Paren => ("(", ")"),
        Fence::Bracket => ("[", "]"),
        Fence::Brace => ("{", "}"),
        Fence::Bar => ("|", "|"),
    }
}

fn multiline(m: &Math) -> bool {
    match m {
        Math::Matrix(_, rows) => rows.len() > 1,
        Math::Row(items) => items.iter().any(multiline),
        _ => false,
    }
}
