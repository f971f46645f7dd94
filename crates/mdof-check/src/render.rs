//! A marked answer as text (a marked script), Markdown (the feedback sheet returned to the
//! student) and JSON (`mdof.check/1`, with its JSON Schema).

use super::{part_title, Entry, PartReport, Place, Report, Verdict};
use serde_json::{json, Value};

/// The `schema` of the JSON of a marked answer.
pub(crate) const SCHEMA: &str = "mdof.check/1";

/// Marks as written: whole numbers without a decimal point.
pub fn marks(x: f64) -> String {
    if (x - x.round()).abs() < 1e-9 {
        format!("{}", x.round() as i64)
    } else {
        format!("{x:.1}")
    }
}

/// A part's marks as written: `2 / 3`, or `not marked`.
pub(crate) fn score(p: &PartReport) -> String {
    if p.marked {
        format!("{} / {}", marks(p.marks), marks(p.max))
    } else {
        "not marked".into()
    }
}

/// Where an entry is, in words: `entry (1, 2)`, `mode 3`.
pub(super) fn place(p: &Place) -> String {
    match p {
        Place::Entry { row, col } => format!("entry ({row}, {col})"),
        Place::Equation(i) => format!("equation {i}"),
        Place::Mode(i) => format!("mode {i}"),
        Place::Step {
            coordinate, step, ..
        } => format!("{step} of {coordinate}"),
        Place::Whole => "the equation".into(),
    }
}

/// The verdict with where it went wrong, for the table of parts.
fn verdict_phrase(p: &PartReport) -> String {
    let wrong: Vec<String> = p
        .entries
        .iter()
        .filter(|e| matches!(e.verdict, Verdict::Incorrect | Verdict::Invalid))
        .filter(|e| e.place != Place::Whole)
        .map(|e| place(&e.place))
        .collect();
    let base = p.verdict.name().replace('_', " ");
    let missing = p
        .entries
        .iter()
        .filter(|e| e.verdict == Verdict::Missing)
        .count();
    let mut out = base;
    if !wrong.is_empty() && wrong.len() <= 4 {
        out.push_str(&format!(" — {}", wrong.join(", ")));
    }
    if p.verdict == Verdict::CarriedForward && !p.carried_from.is_empty() {
        out.push_str(&format!(" from your {}", p.carried_from.join(" and your ")));
    }
    if p.verdict == Verdict::CarriedForward && missing > 0 {
        out.push_str(&format!(
            "; {missing} mode{} missing",
            if missing == 1 { "" } else { "s" }
        ));
    }
    out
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
        .map(|p| part_title(p.part).len())
        .max()
        .unwrap_or(10);
    for p in &r.parts {
        let score = score(p);
        out.push_str(&format!(
            "{:width$}  {:<16} {}\n",
            part_title(p.part),
            p.verdict.name(),
            score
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
    for p in r
        .parts
        .iter()
        .filter(|p| p.marked || p.verdict != Verdict::Missing)
    {
        let score = if p.marked {
            format!("{} / {}", marks(p.marks), marks(p.max))
        } else {
            "—".into()
        };
        out.push_str(&format!(
            "| {} | {} | {score} |\n",
            part_title(p.part),
            escape(&verdict_phrase(p))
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
        let title = part_title(p.part);
        let mut c = title.chars();
        let title: String = c
            .next()
            .map(|f| f.to_uppercase().chain(c).collect())
            .unwrap_or_default();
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

fn entry_json(e: &Entry) -> Value {
    let mut v = match &e.place {
        Place::Entry { row, col } => json!({ "row": row, "col": col }),
        Place::Equation(i) => json!({ "equation": i }),
        Place::Mode(i) => json!({ "mode": i }),
        Place::Step {
            equation,
            coordinate,
            step,
        } => {
            json!({ "equation": equation, "coordinate": coordinate, "step": step })
        }
        Place::Whole => json!({ "equation": 1 }),
    };
    if let Some(map) = v.as_object_mut() {
        map.insert("verdict".into(), e.verdict.name().into());
        map.insert("expected".into(), e.expected.clone().into());
        map.insert("given".into(), e.given.clone().into());
        map.insert("diagnosis".into(), json!(e.diagnosis));
    }
    v
}

#[derive(serde::Serialize)]
struct PartJson<'a> {
    part: &'a str,
    verdict: &'a str,
    marks: f64,
    max: f64,
    marked: bool,
    feedback: &'a [String],
    diagnosis: &'a [&'static str],
    entries: Vec<Value>,
}

#[derive(serde::Serialize)]
struct ReportJson<'a> {
    schema: &'a str,
    problem: &'a str,
    student: Option<&'a str>,
    parts: Vec<PartJson<'a>>,
    marks: f64,
    max: f64,
}

/// The JSON document (`mdof.check/1`).
pub fn json(r: &Report) -> String {
    let parts = r
        .parts
        .iter()
        .map(|p| PartJson {
            part: p.part,
            verdict: p.verdict.name(),
            marks: p.marks,
            max: p.max,
            marked: p.marked,
            feedback: &p.feedback,
            diagnosis: &p.diagnosis,
            entries: p.entries.iter().map(entry_json).collect(),
        })
        .collect();
    let v = ReportJson {
        schema: SCHEMA,
        problem: &r.problem,
        student: r.student.as_deref(),
        parts,
        marks: r.marks,
        max: r.max,
    };
    let mut s = serde_json::to_string_pretty(&v).unwrap_or_default();
    s.push('\n');
    s
}

/// The JSON Schema (draft 2020-12) of `mdof check --format json`.
pub fn schema() -> String {
    let strings = json!({ "type": "array", "items": { "type": "string" } });
    let common = json!({
        "verdict": { "enum": ["correct", "incorrect", "carried_forward", "missing", "invalid"] },
        "expected": { "type": "string", "description": "The expected value, in the problem-file syntax (scaled like the student's for a mode shape); empty when there is none." },
        "given": { "type": "string", "description": "The entry as the student wrote it; empty for a missing one." },
        "diagnosis": { "type": "array", "items": { "type": "string" }, "description": "Diagnosis codes (README.md lists them)." }
    });
    let with = |place: Value, required: &[&str]| {
        let mut props = common.as_object().cloned().unwrap_or_default();
        for (k, v) in place.as_object().cloned().unwrap_or_default() {
            props.insert(k, v);
        }
        let mut req: Vec<&str> = required.to_vec();
        req.extend(["verdict", "expected", "given", "diagnosis"]);
        json!({ "type": "object", "properties": props, "required": req, "additionalProperties": false })
    };
    let index = json!({ "type": "integer", "minimum": 1 });
    let entry = json!({ "oneOf": [
        with(json!({ "row": index, "col": index }), &["row", "col"]),
        with(json!({ "equation": index }), &["equation"]),
        with(json!({ "equation": index, "coordinate": { "type": "string" }, "step": { "type": "string" } }), &["equation", "coordinate", "step"]),
        with(json!({ "mode": index }), &["mode"]),
    ]});
    let parts: Vec<&str> = mdof_input::marking::PARTS.iter().map(|(p, _)| *p).collect();
    let part = json!({
        "type": "object",
        "properties": {
            "part": { "enum": parts },
            "verdict": { "enum": ["correct", "incorrect", "carried_forward", "missing", "invalid"] },
            "marks": { "type": "number", "minimum": 0 },
            "max": { "type": "number", "minimum": 0 },
            "marked": { "type": "boolean", "description": "Whether the marking scheme marks this part (it counts in the total)." },
            "feedback": strings,
            "diagnosis": strings,
            "entries": { "type": "array", "items": entry }
        },
        "required": ["part", "verdict", "marks", "max", "marked", "feedback", "diagnosis", "entries"],
        "additionalProperties": false
    });
    let v = json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": "https://mdof.example/schema/check-1.json",
        "title": SCHEMA,
        "description": "A student's answer file as `mdof check --format json` marks it: every part the problem can be asked about, with its verdict, marks and feedback; entries are 1-based as the student numbered them.",
        "type": "object",
        "properties": {
            "schema": { "const": SCHEMA },
            "problem": { "type": "string" },
            "student": { "type": ["string", "null"] },
            "parts": { "type": "array", "items": part },
            "marks": { "type": "number", "minimum": 0 },
            "max": { "type": "number", "minimum": 0 }
        },
        "required": ["schema", "problem", "student", "parts", "marks", "max"],
        "additionalProperties": false
    });
    let mut s = serde_json::to_string_pretty(&v).unwrap_or_default();
    s.push('\n');
    s
}
