//! A marked answer as HTML for a course page: an element `id="feedback"` with one element
//! per part carrying `data-part` and `data-verdict`, its marks, each message and each flagged
//! entry, the expressions in MathML (through `report::render::html`), everything from the
//! answer file escaped.

use super::render::{marks, place, score};
use super::{part_title, Entry, Report};
use mdof_report::block::{Block, Inline, Table};
use mdof_report::math::{self, op, Math, Op};
use mdof_report::render::html::{escape, Html};

/// The feedback as an HTML fragment, numbers to `digits` significant figures.
pub fn html(r: &Report, digits: usize) -> String {
    let h = Html { digits };
    let mut out = String::from("<section id=\"feedback\">\n<h2>Feedback</h2>\n");
    out.push_str(&format!(
        "<p class=\"total\">Total: <strong>{} / {}</strong></p>\n",
        marks(r.marks),
        marks(r.max)
    ));
    for p in &r.parts {
        let score = score(p);
        out.push_str(&format!(
            "<section class=\"part {verdict}\" data-part=\"{part}\" data-verdict=\"{verdict}\">\n<h3>{title}: <span class=\"verdict\">{shown}</span> <span class=\"marks\">{score}</span></h3>\n",
            part = escape(p.part),
            verdict = p.verdict.name(),
            title = escape(&capitalised(part_title(p.part))),
            shown = p.verdict.name().replace('_', " "),
        ));
        let mut blocks = Vec::new();
        if !p.feedback.is_empty() {
            blocks.push(Block::Bullets(
                p.feedback.iter().map(|f| message(f)).collect(),
            ));
        }
        if !p.entries.is_empty() {
            blocks.push(Block::Table(entries(&p.entries)));
        }
        out.push_str(&h.blocks(&blocks));
        out.push_str("</section>\n");
    }
    out.push_str("</section>\n");
    out
}

fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_uppercase().chain(c).collect())
        .unwrap_or_default()
}

/// A feedback message: its `code spans` as formulas where they are expressions (a
/// diagnosis code stays code).
fn message(text: &str) -> Vec<Inline> {
    let mut out = Vec::new();
    for (i, s) in text.split('`').enumerate() {
        if s.is_empty() {
            continue;
        }
        let after_diagnosis =
            matches!(out.last(), Some(Inline::Text(t)) if t.ends_with("diagnosis "));
        out.push(if i % 2 == 0 {
            Inline::Text(s.to_string())
        } else if after_diagnosis {
            Inline::Code(s.to_string())
        } else {
            formula(s).map_or_else(|| Inline::Code(s.to_string()), Inline::Math)
        });
    }
    out
}

/// An entry as a formula: an expression, an equation (`a = b`), or a number with a unit
/// (`1.581 Hz`), as typed; None for anything else.
fn formula(text: &str) -> Option<Math> {
    let text = text.trim();
    if text.is_empty() {
        return None;
    }
    if let Some((lhs, rhs)) = text.split_once('=') {
        if rhs.contains('=') {
            return None;
        }
        return Some(math::row(vec![
            expression(lhs)?,
            op(Op::Eq),
            expression(rhs)?,
        ]));
    }
    expression(text).or_else(|| {
        let (value, unit) = text.rsplit_once(' ')?;
        let unit_like = unit
            .chars()
            .all(|c| c.is_ascii_alphabetic() || c == '/' || c == '^' || c.is_ascii_digit());
        unit_like
            .then(|| expression(value).map(|v| math::quantity(v, unit)))
            .flatten()
    })
}

fn expression(text: &str) -> Option<Math> {
    let text = text.trim();
    let tree = mdof_algebra::parse::parse(text).ok()?;
    Some(Math::Typed {
        tree: Box::new(tree),
        text: text.to_string(),
    })
}

/// The flagged entries: where, verdict, what the student wrote, what was expected, why.
fn entries(list: &[Entry]) -> Table {
    let cell = |s: &str| -> Vec<Inline> {
        if s.is_empty() {
            return vec![Inline::Text("—".into())];
        }
        vec![formula(s).map_or_else(|| Inline::Code(s.to_string()), Inline::Math)]
    };
    let text = |s: String| vec![Inline::Text(s)];
    Table {
        header: ["entry", "verdict", "you wrote", "expected", "diagnosis"]
            .map(|h| text(h.to_string()))
            .to_vec(),
        rows: list
            .iter()
            .map(|e| {
                vec![
                    text(place(&e.place)),
                    text(e.verdict.name().replace('_', " ")),
                    cell(&e.given),
                    cell(&e.expected),
                    if e.diagnosis.is_empty() {
                        text("—".into())
                    } else {
                        e.diagnosis
                            .iter()
                            .map(|d| Inline::Code(d.to_string()))
                            .collect()
                    },
                ]
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_become_formulas_and_the_rest_code() {
        assert!(matches!(formula("2*M"), Some(Math::Typed { .. })));
        assert!(matches!(formula("4*M*x1'' = -2*k*x1"), Some(Math::Row(_))));
        assert!(matches!(formula("1.581 Hz"), Some(Math::Row(_))));
        assert!(formula("M*").is_none());
        assert!(formula("a = b = c").is_none());
        let m = message("you wrote `M`, expected `2*M` (diagnosis `factor`)");
        assert_eq!(m.len(), 7, "{m:?}");
        assert!(matches!(m[1], Inline::Math(_)));
        assert!(matches!(m[3], Inline::Math(_)));
        assert!(matches!(&m[5], Inline::Code(c) if c == "factor"));
    }
}
