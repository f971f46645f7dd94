//! A marked answer as HTML for a course page: an element `id="feedback"` with one element
//! per part carrying `data-part` and `data-verdict`, its marks, each message and each flagged
//! entry, the expressions in MathML (through `report::render::html`), everything from the
//! answer file escaped.

use super::message::{pieces, Piece};
use super::render::{marks, score};
use super::report::{Entry, Report, Reveal};
use mdof_report::block::{Block, Inline, Table};
use mdof_report::math::{self, op, Math, Op};
use mdof_report::render::html::{escape, Html};

/// The feedback as an HTML fragment, numbers to `digits` significant figures, under the
/// report's reveal policy.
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
            part = escape(p.part.name()),
            verdict = p.verdict.name(),
            title = escape(&capitalised(p.part.title())),
            shown = p.verdict.name().replace('_', " "),
        ));
        let mut blocks = Vec::new();
        if !p.raw.is_empty() {
            blocks.push(Block::Bullets(p.raw.iter().map(|f| message(f)).collect()));
        }
        if !p.entries.is_empty() {
            blocks.push(Block::Table(entries(&p.entries, r.reveal)));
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

/// A feedback message: its formulas (expected values) in MathML where they read as
/// expressions, what is typed (the student's entries, codes, the text to type) as code.
fn message(raw: &str) -> Vec<Inline> {
    pieces(raw)
        .into_iter()
        .filter(|p| !matches!(p, Piece::Text(t) if t.is_empty()))
        .map(|p| match p {
            Piece::Text(t) => Inline::Text(t.to_string()),
            Piece::Typed(t) => Inline::Code(t.to_string()),
            Piece::Math(t) => formula(t).map_or_else(|| Inline::Code(t.to_string()), Inline::Math),
        })
        .collect()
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

/// The flagged entries: where, verdict, what the student wrote (as typed), what was
/// expected (as a formula; left out when the reveal policy hides it), why.
fn entries(list: &[Entry], reveal: Reveal) -> Table {
    let text = |s: String| vec![Inline::Text(s)];
    let typed = |s: &str| -> Vec<Inline> {
        if s.is_empty() {
            text("—".into())
        } else {
            vec![Inline::Code(s.to_string())]
        }
    };
    let formula_cell = |s: Option<&str>| -> Vec<Inline> {
        match s {
            None | Some("") => text("—".into()),
            Some(s) => vec![formula(s).map_or_else(|| Inline::Code(s.to_string()), Inline::Math)],
        }
    };
    let shows_expected = reveal == Reveal::Answers;
    let shows_diagnosis = reveal != Reveal::Verdicts;
    let mut header = vec!["entry", "verdict", "you wrote"];
    if shows_expected {
        header.push("expected");
    }
    if shows_diagnosis {
        header.push("diagnosis");
    }
    Table {
        header: header.into_iter().map(|h| text(h.to_string())).collect(),
        rows: list
            .iter()
            .map(|e| {
                let mut row = vec![
                    text(e.place.words()),
                    text(e.verdict.name().replace('_', " ")),
                    typed(&e.given),
                ];
                if shows_expected {
                    row.push(formula_cell(e.expected.as_deref()));
                }
                if shows_diagnosis {
                    row.push(if e.diagnosis.is_empty() {
                        text("—".into())
                    } else {
                        e.diagnosis
                            .iter()
                            .map(|d| Inline::Code(d.code().to_string()))
                            .collect()
                    });
                }
                row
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
        let m = message(&format!(
            "you wrote `M`{} (diagnosis `factor`)",
            super::super::message::expected("2*M")
        ));
        assert_eq!(m.len(), 7, "{m:?}");
        assert!(
            matches!(&m[1], Inline::Code(c) if c == "M"),
            "the student's entry as typed"
        );
        assert!(
            matches!(m[3], Inline::Math(_)),
            "the expected value a formula"
        );
        assert!(matches!(&m[5], Inline::Code(c) if c == "factor"));
        let hint = message("write `2*M`, not `2M`");
        assert!(
            matches!(&hint[1], Inline::Code(c) if c == "2*M"),
            "the text to type as typed"
        );
    }
}
