//! The Moodle XML quiz of the variants: a category, then one Embedded Answers (Cloze)
//! question per variant in variant order. The question text is HTML in a CDATA section:
//! the variant's statement with its own numbers (escaped), then one NUMERICAL sub-question
//! per answer, `{1:NUMERICAL:=value:tolerance}`, whose tolerance is absolute in Moodle and
//! so written as the relative tolerance times the answer.

use super::{Answer, Variant};
use mdof_input::schema::Normalisation;
use mdof_input::Problem;
use mdof_report::document;
use mdof_report::figures::svg::escape_xml;
use mdof_report::render::text::Text;
use mdof_report::steps::Context;

/// Text for HTML inside a Cloze question: escaped, and with its braces written as entities
/// so that no statement is read as a sub-question.
fn html_text(s: &str) -> String {
    escape_xml(s).replace('{', "&#123;").replace('}', "&#125;")
}

/// A CDATA section holding `s` (a `]]>` inside is split across two sections).
fn cdata(s: &str) -> String {
    format!("<![CDATA[{}]]>", s.replace("]]>", "]]]]><![CDATA[>"))
}

/// A number for a NUMERICAL answer: a plain decimal with `significant` figures.
pub(crate) fn cloze_number(x: f64, significant: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return "0".into();
    }
    let magnitude = x.abs().log10().floor() as i64;
    let places = (significant as i64 - 1 - magnitude).max(0) as usize;
    let text = format!("{x:.places$}");
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".into()
    } else {
        text
    }
}

/// The statement of a variant as HTML paragraphs (the plain-text rendering, one paragraph
/// per block, line breaks kept), without its heading.
fn statement_html(v: &Variant, digits: usize) -> String {
    let doc = document::build(&v.analysis, &Context::default());
    let blocks = doc.blocks(false, &Context::default());
    let text = Text { digits }.render(blocks.get(1..).unwrap_or(&[]));
    let mut out = String::new();
    for paragraph in text
        .split("\n\n")
        .map(str::trim_end)
        .filter(|p| !p.trim().is_empty())
    {
        // tables and displays are indented and aligned in columns: kept as they are
        if paragraph.lines().all(|l| l.starts_with("    ")) {
            let lines: Vec<String> = paragraph.lines().map(|l| html_text(&l[4..])).collect();
            out.push_str(&format!("<pre>{}</pre>\n", lines.join("\n")));
        } else {
            let lines: Vec<String> = paragraph.lines().map(html_text).collect();
            out.push_str(&format!("<p>{}</p>\n", lines.join("<br>\n")));
        }
    }
    out
}

/// The Cloze text of a variant's answers: one line per answer.
/// The absolute tolerance of an answer: `tolerance` relative to it, or for a zero (a node
/// of a mode, a rigid-body frequency) relative to the largest value of its kind (the same
/// mode's components, or the values in the same unit), not a tolerance of nothing.
fn absolute_tolerance(answers: &[Answer], a: &Answer, tolerance: f64) -> f64 {
    let kind = |column: &str| -> String {
        match column.split_once(' ') {
            Some((mode, _)) if mode.starts_with("mode") => mode.to_string(),
            _ => column.rsplit(' ').next().unwrap_or("").to_string(),
        }
    };
    let size = if a.value == 0.0 {
        answers
            .iter()
            .filter(|b| kind(&b.column) == kind(&a.column))
            .map(|b| b.value.abs())
            .fold(0.0, f64::max)
    } else {
        a.value.abs()
    };
    (size * tolerance).max(1e-9)
}

fn answers_html(v: &Variant, tolerance: f64) -> String {
    let mut out = format!(
        "<p>Answers within {} % of the exact value are accepted.</p>\n",
        cloze_number(tolerance * 100.0, 3)
    );
    if v.answers.iter().any(|a| a.column.starts_with("mode")) {
        let how = match v.analysis.normalisation() {
            Normalisation::Max => "its component of largest magnitude is 1 or -1 and its first non-zero component is positive (so the largest may be -1)",
            Normalisation::First => "its first non-zero component is 1",
            Normalisation::Mass => "X^T M X = 1, with its first non-zero component positive",
        };
        out.push_str(&format!(
            "<p>Each mode shape X is normalised so that {how}.</p>\n"
        ));
    }
    out.push_str("<table>\n");
    for a in &v.answers {
        let tol = absolute_tolerance(&v.answers, a, tolerance);
        out.push_str(&format!(
            "<tr><td>{}</td><td>{{1:NUMERICAL:={}:{}}}</td></tr>\n",
            html_text(&a.label),
            cloze_number(a.value, 7),
            cloze_number(tol, 3)
        ));
    }
    out.push_str("</table>\n");
    out
}

/// The answers in words, for the general feedback.
fn feedback_html(v: &Variant, digits: usize) -> String {
    let items: Vec<String> = v
        .answers
        .iter()
        .map(|a| {
            format!(
                "<li>{} = {}</li>",
                html_text(&a.label),
                cloze_number(a.value, digits.max(3))
            )
        })
        .collect();
    format!("<ul>\n{}\n</ul>\n", items.join("\n"))
}

/// The category's path: the problem's title, its slashes (category separators) replaced.
fn category(problem: &Problem) -> String {
    format!("$course$/{} (variants)", problem.title.replace('/', "-"))
}

/// The whole quiz file.
pub fn quiz(
    problem: &Problem,
    variants: &[Variant],
    tolerance: f64,
    digits: usize,
    seed: u64,
) -> String {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<quiz>\n");
    out.push_str(&format!(
        "<!-- {} variants of {}, seed {seed}, written by mdof variants -->\n",
        variants.len(),
        escape_xml(&problem.title).replace("--", "- -")
    ));
    out.push_str(&format!(
        "  <question type=\"category\">\n    <category>\n      <text>{}</text>\n    </category>\n  </question>\n",
        escape_xml(&category(problem))
    ));
    for v in variants {
        let text = format!(
            "{}{}",
            statement_html(v, digits),
            answers_html(v, tolerance)
        );
        out.push_str("  <question type=\"cloze\">\n");
        out.push_str(&format!(
            "    <name>\n      <text>{}</text>\n    </name>\n",
            escape_xml(&v.analysis.problem().title)
        ));
        out.push_str(&format!(
            "    <questiontext format=\"html\">\n      <text>{}</text>\n    </questiontext>\n",
            cdata(&text)
        ));
        out.push_str(&format!(
            "    <generalfeedback format=\"html\">\n      <text>{}</text>\n    </generalfeedback>\n",
            cdata(&feedback_html(v, digits))
        ));
        out.push_str("    <penalty>0.3333333</penalty>\n    <hidden>0</hidden>\n");
        out.push_str(&format!(
            "    <idnumber>{}</idnumber>\n  </question>\n",
            escape_xml(&v.stem())
        ));
    }
    out.push_str("</quiz>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_their_significant_figures() {
        assert_eq!(cloze_number(10.0, 7), "10.00000");
        assert_eq!(cloze_number(0.0123456789, 3), "0.0123");
        assert_eq!(cloze_number(-2.5, 3), "-2.50");
        assert_eq!(cloze_number(123456.0, 3), "123456");
    }

    #[test]
    fn a_zero_is_answered_within_the_tolerance_of_its_kind() {
        let answer = |column: &str, value: f64| Answer {
            column: column.into(),
            label: column.into(),
            value,
        };
        let answers = [
            answer("omega1 (rad/s)", 0.0),
            answer("omega2 (rad/s)", 20.0),
            answer("mode2 x1", 1.0),
            answer("mode2 x2", 0.0),
            answer("mode2 x3", -0.5),
            answer("mode3 x1", 0.25),
        ];
        let tol = |i: usize| absolute_tolerance(&answers, &answers[i], 0.01);
        assert_eq!(tol(0), 0.2, "the rigid-body frequency: 1 % of 20 rad/s");
        assert_eq!(tol(1), 0.2);
        assert_eq!(tol(3), 0.01, "a node: 1 % of its mode's largest component");
        assert_eq!(tol(4), 0.005);
        assert_eq!(tol(5), 0.0025);
    }

    #[test]
    fn cdata_cannot_be_closed_early() {
        assert_eq!(cdata("a]]>b"), "<![CDATA[a]]]]><![CDATA[>b]]>");
    }
}
