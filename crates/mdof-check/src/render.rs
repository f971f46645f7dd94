//! A marked answer as text (a marked script), Markdown (the feedback sheet returned to the
//! student) and JSON (`mdof.check/2`, its JSON Schema derived from the types it is written
//! from), each under the report's reveal policy.

use super::diagnoses::Diagnosis;
use super::report::{Entry, PartReport, Place, Report, Reveal, Verdict};
use mdof_input::marking::Part;
use schemars::JsonSchema;
use serde::Serialize;

/// The `schema` of the JSON of a marked answer.
pub(crate) const SCHEMA: &str = "mdof.check/2";

/// Marks as written: `2`, `2.5`.
pub fn marks(x: f64) -> String {
    if (x - x.round()).abs() < 1e-9 {
        format!("{}", x.round() as i64)
    } else {
        format!("{x:.1}")
    }
}

/// A part's marks as written: `2 / 3`, or `2 / 3, not counted` for a part not asked.
pub(crate) fn score(p: &PartReport) -> String {
    let s = format!("{} / {}", marks(p.marks), marks(p.max));
    if p.counted {
        s
    } else {
        format!("{s}, not counted")
    }
}

/// The verdict with where it went wrong, for the table of parts.
fn verdict_phrase(p: &PartReport) -> String {
    let wrong: Vec<String> = p
        .entries
        .iter()
        .filter(|e| matches!(e.verdict, Verdict::Incorrect | Verdict::Invalid))
        .filter(|e| !matches!(e.place, Place::Item(_)))
        .map(|e| e.place.words())
        .collect();
    let missing = p
        .entries
        .iter()
        .filter(|e| e.verdict == Verdict::Missing)
        .count();
    let mut out = p.verdict.name().replace('_', " ");
    if !wrong.is_empty() && wrong.len() <= 4 {
        out.push_str(&format!(" — {}", wrong.join(", ")));
    }
    if p.verdict == Verdict::CarriedForward && !p.carried_from.is_empty() {
        out.push_str(&format!(" from your {}", p.carried_from.join(" and your ")));
    }
    if missing > 0 && p.verdict != Verdict::Missing {
        out.push_str(&format!("; {missing} missing"));
    }
    if p.key != p.part {
        out.push_str(&format!(" (as {})", p.key.name()));
    }
    out
}

/// The parts a sheet lists: those asked and those given.
fn listed(r: &Report) -> impl Iterator<Item = &PartReport> {
    r.parts
        .iter()
        .filter(|p| p.counted || p.verdict != Verdict::Missing)
}

/// The marked script, as plain text.
pub fn text(r: &Report) -> String {
    let mut out = format!("Check: {}", r.problem);
    if let Some(s) = &r.student {
        out.push_str(&format!(" (student {s})"));
    }
    out.push('\n');
    out.push_str(&"=".repeat(out.chars().count() - 1));
    out.push_str("\n\n");
    let width = r
        .parts
        .iter()
        .map(|p| p.part.title().len())
        .max()
        .unwrap_or(10);
    for p in listed(r) {
        out.push_str(&format!(
            "{:width$}  {:<16} {}\n",
            p.part.title(),
            p.verdict.name(),
            score(p)
        ));
        for f in &p.feedback {
            out.push_str(&wrap(f, "    - ", "      "));
        }
    }
    out.push_str(&format!("\nTotal: {} / {}\n", marks(r.marks), marks(r.max)));
    out
}

fn wrap(text: &str, first: &str, rest: &str) -> String {
    let mut out = String::new();
    let mut line = first.to_string();
    let mut empty = true;
    for word in text.split_whitespace() {
        if !empty && line.chars().count() + 1 + word.chars().count() > 92 {
            out.push_str(&line);
            out.push('\n');
            line = rest.to_string();
            empty = true;
        }
        if !empty {
            line.push(' ');
        }
        line.push_str(word);
        empty = false;
    }
    out.push_str(&line);
    out.push('\n');
    out
}

/// The feedback sheet, as Markdown.
pub fn markdown(r: &Report) -> String {
    let mut out = format!("# Feedback on your answer — {}\n\n", escape(&r.problem));
    if let Some(s) = &r.student {
        out.push_str(&format!("**Student.** {}\n\n", escape(s)));
    }
    out.push_str("| part | verdict | marks |\n|---|---|---|\n");
    for p in listed(r) {
        out.push_str(&format!(
            "| {} | {} | {} |\n",
            p.part.title(),
            escape(&verdict_phrase(p)),
            score(p)
        ));
    }
    out.push_str(&format!(
        "| **total** | | **{} / {}** |\n\n",
        marks(r.marks),
        marks(r.max)
    ));
    for p in &r.parts {
        if p.feedback.is_empty() {
            continue;
        }
        let title = super::frequencies::capital(p.part.title());
        out.push_str(&format!("*{title}.*"));
        if p.feedback.len() == 1 {
            out.push_str(&format!(" {}\n\n", escape(&p.feedback[0])));
        } else {
            out.push('\n');
            for f in &p.feedback {
                out.push_str(&format!("- {}\n", escape(f)));
            }
            out.push('\n');
        }
    }
    if r.parts
        .iter()
        .all(|p| p.feedback.is_empty() || p.verdict == Verdict::Correct)
        && r.all_correct()
    {
        out.push_str("Every part you gave is right.\n");
    }
    out
}

/// Text from an answer file made safe for Markdown: outside `code spans` the characters
/// that would start markup are escaped.
fn escape(s: &str) -> String {
    let mut out = String::new();
    let mut code = false;
    for ch in s.chars() {
        match ch {
            '`' => {
                code = !code;
                out.push(ch);
            }
            '*' | '_' | '|' | '<' | '>' | '[' | ']' | '#' | '\\' if !code => {
                out.push('\\');
                out.push(ch);
            }
            '|' if code => out.push_str("\\|"),
            '\n' => out.push(' '),
            c => out.push(c),
        }
    }
    if code {
        out.push('`');
    }
    out
}

/// A marked answer file, as `mdof check --format json` writes it.
#[derive(Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
struct ReportJson<'a> {
    /// `mdof.check/2`.
    schema: &'static str,
    /// What the document shows (a course's reveal policy): `answers` everything;
    /// `diagnosis` no expected value (every `expected` null, none in a message); `verdicts`
    /// no diagnosis either, and no message but the reading of an entry that does not parse.
    reveal: Reveal,
    /// The problem's title.
    problem: &'a str,
    /// The student's id, when the answer file gives one.
    student: Option<&'a str>,
    /// Each part asked (`counted`) and each part given but not asked, in the order of a
    /// worked solution.
    parts: Vec<PartJson<'a>>,
    /// The marks awarded over the parts asked.
    #[schemars(range(min = 0))]
    marks: f64,
    /// The marks available over the parts asked.
    #[schemars(range(min = 0))]
    max: f64,
}

/// A part as marked.
#[derive(Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
struct PartJson<'a> {
    /// The part of the marking scheme it answers.
    part: Part,
    /// The answer-file key it was given under (`modal_matrix` answers `mode_shapes`).
    key: Part,
    /// Its title as a lecturer writes it.
    title: &'static str,
    /// Its grade.
    verdict: Verdict,
    /// The marks awarded, in halves.
    #[schemars(range(min = 0))]
    marks: f64,
    /// The marks available.
    #[schemars(range(min = 0))]
    max: f64,
    /// Whether the question asks for it: only parts asked count in the total.
    counted: bool,
    /// What work carried forward follows from (`[M]`, `frequency equation`).
    carried_from: &'a [String],
    /// Remarks for the student, in words.
    feedback: &'a [String],
    /// The mistakes named: the union of the entries'.
    diagnosis: &'a [Diagnosis],
    /// The entries that are not simply right.
    entries: Vec<EntryJson<'a>>,
}

/// An entry that is not simply right; where it is, 1-based, as the student numbered it.
#[derive(Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
struct EntryJson<'a> {
    /// A matrix entry's row.
    #[serde(skip_serializing_if = "Option::is_none")]
    row: Option<usize>,
    /// A matrix entry's column.
    #[serde(skip_serializing_if = "Option::is_none")]
    col: Option<usize>,
    /// An equation of motion (or the coordinate of a Lagrange step).
    #[serde(skip_serializing_if = "Option::is_none")]
    equation: Option<usize>,
    /// A Lagrange step's coordinate.
    #[serde(skip_serializing_if = "Option::is_none")]
    coordinate: Option<&'a str>,
    /// A Lagrange step's key.
    #[serde(skip_serializing_if = "Option::is_none")]
    step: Option<&'a str>,
    /// A mode (a shape, a value) as the student numbered it; null for one left out.
    #[serde(skip_serializing_if = "Option::is_none")]
    mode: Option<Option<usize>>,
    /// The system's mode it was matched to (lowest first); null for one left over.
    #[serde(skip_serializing_if = "Option::is_none")]
    system_mode: Option<Option<usize>>,
    /// The output of a response: a coordinate (`x1`) or a receptance (`H21`).
    #[serde(skip_serializing_if = "Option::is_none")]
    output: Option<&'a str>,
    /// An item of a part: `equation` (the frequency equation), `estimate`, `vector`,
    /// `matrix`, `answer` (an answer of the wrong shape).
    #[serde(skip_serializing_if = "Option::is_none")]
    item: Option<&'a str>,
    /// Its grade.
    verdict: Verdict,
    /// The expected value as the student would write it (numbers at the digits of the
    /// answer where the student wrote numbers); null only when the reveal policy hides it.
    #[schemars(required, schema_with = "string_or_null")]
    expected: Option<&'a str>,
    /// The entry as the student typed it; empty for one left out.
    given: &'a str,
    /// The mistakes named.
    diagnosis: &'a [Diagnosis],
    /// For an entry carried forward: what it follows from.
    #[serde(skip_serializing_if = "Option::is_none")]
    carried_from: Option<&'a str>,
}

/// A string, or null where a reveal policy hides it.
fn string_or_null(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
    schemars::json_schema!({ "type": ["string", "null"] })
}

fn entry_json(e: &Entry) -> EntryJson<'_> {
    let mut j = EntryJson {
        row: None,
        col: None,
        equation: None,
        coordinate: None,
        step: None,
        mode: None,
        system_mode: None,
        output: None,
        item: None,
        verdict: e.verdict,
        expected: e.expected.as_deref(),
        given: &e.given,
        diagnosis: &e.diagnosis,
        carried_from: e.carried_from.as_deref(),
    };
    match &e.place {
        Place::Entry { row, col } => (j.row, j.col) = (Some(*row), Some(*col)),
        Place::Equation(i) => j.equation = Some(*i),
        Place::Mode { given, system } => (j.mode, j.system_mode) = (Some(*given), Some(*system)),
        Place::Step {
            equation,
            coordinate,
            step,
        } => {
            (j.equation, j.coordinate, j.step) = (
                Some(*equation),
                Some(coordinate.as_str()),
                Some(step.as_str()),
            );
        }
        Place::Output(o) => j.output = Some(o),
        Place::Item(i) => j.item = Some(i),
    }
    j
}

/// The JSON document (`mdof.check/2`), under the report's reveal policy.
pub fn json(r: &Report) -> String {
    let v = ReportJson {
        schema: SCHEMA,
        reveal: r.reveal,
        problem: &r.problem,
        student: r.student.as_deref(),
        parts: r
            .parts
            .iter()
            .map(|p| PartJson {
                part: p.part,
                key: p.key,
                title: p.part.title(),
                verdict: p.verdict,
                marks: p.marks,
                max: p.max,
                counted: p.counted,
                carried_from: &p.carried_from,
                feedback: &p.feedback,
                diagnosis: &p.diagnosis,
                entries: p.entries.iter().map(entry_json).collect(),
            })
            .collect(),
        marks: r.marks,
        max: r.max,
    };
    let mut s = serde_json::to_string_pretty(&v).unwrap_or_default();
    s.push('\n');
    s
}

/// The JSON document under a reveal policy (`Report::under`).
pub fn json_under(r: &Report, reveal: Reveal) -> String {
    json(&r.under(reveal))
}

/// The JSON Schema (draft 2020-12) of `mdof check --format json`, derived from the types
/// the document is written from.
pub fn schema() -> String {
    let mut v = serde_json::to_value(schemars::schema_for!(ReportJson)).unwrap_or_default();
    if let Some(map) = v.as_object_mut() {
        map.insert(
            "$id".into(),
            "https://mdof.example/schema/check-2.json".into(),
        );
        map.insert("title".into(), SCHEMA.into());
        map.insert(
            "description".into(),
            "A student's answer file as `mdof check --format json` marks it: every part asked and every part given, with its verdict, marks (in halves), feedback and the entries that are not simply right; entries are 1-based as the student numbered them, a mode with the system's number beside it.".into(),
        );
    }
    if let Some(schema) = v.pointer_mut("/properties/schema") {
        *schema = serde_json::json!({ "const": SCHEMA });
    }
    let mut s = serde_json::to_string_pretty(&v).unwrap_or_default();
    s.push('\n');
    s
}
