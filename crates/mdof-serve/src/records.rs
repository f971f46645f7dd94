//! The commands beside the server, on the same data folder: `mdof serve links` (a new
//! personal link for each student of the roster; the old ones stop working), `mdof serve
//! export` (the gradebook: one row per student, each problem's counted parts and total under
//! the best or the last attempt) and `mdof serve backup` (a consistent copy while serving).

use super::clock::Time;
use super::course::Course;
use super::storage::{Attempt, Store, Student};
use super::students::{new_token, sha256};
use mdof_check::render::marks;
use mdof_input::diagnostic::{printable, Diagnostic, Source, PROBLEM_FILE};
use mdof_input::marking::{asked, Part};
use mdof_input::Problem;
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;

/// Which attempt counts in the gradebook.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Policy {
    /// The attempt with the most marks (the earliest of equals).
    Best,
    /// The latest attempt.
    Last,
}

/// `mdof serve links`: enrol the roster and print `ID<TAB>BASE/s/TOKEN` for each student,
/// each a new token whose hash replaces the student's old one.
pub fn links(data: &Path, roster: &[Student], base_url: &str) -> Result<String, String> {
    let base = base_url.trim_end_matches('/');
    if !(base.starts_with("https://") || base.starts_with("http://"))
        || base.contains(char::is_whitespace)
    {
        return Err(format!(
            "`{}` is not a base URL: give the address students open, e.g. https://vibrations.example.org",
            printable(base_url)
        ));
    }
    let store = Store::open(data)?;
    store.enrol(roster)?;
    let mut out = String::new();
    let mut hashes = Vec::new();
    for s in roster {
        let token = new_token()?;
        hashes.push((s.id.clone(), sha256(token.as_bytes())));
        out.push_str(&format!("{}\t{base}/s/{token}\n", s.id));
    }
    store.issue(&hashes, Time::system().0)?;
    Ok(out)
}

/// `mdof serve backup`: a consistent copy of the data folder's database.
pub fn backup(data: &Path, to: &Path) -> Result<(), String> {
    if !data.join(super::storage::DATABASE).is_file() {
        return Err(format!(
            "there is no course database in `{}`: give the --data folder of the server",
            printable(&data.display().to_string())
        ));
    }
    Store::open(data)?.backup(to)
}

/// A problem's columns: its counted parts and their marks, as `mdof check` counts them.
pub(crate) struct Columns {
    pub(crate) name: String,
    pub(crate) parts: Vec<(Part, f64)>,
}

/// Each problem of the course with the parts it asks.
pub(crate) fn columns(course: &Course) -> Result<Vec<Columns>, Diagnostic> {
    let mut out = Vec::new();
    for (name, path) in course.problems() {
        let source = Source::read(&path.to_string_lossy(), PROBLEM_FILE)?;
        let problem = Problem::parse(source)?;
        out.push(Columns {
            name,
            parts: asked(&problem),
        });
    }
    Ok(out)
}

/// A field of the CSV: quoted when it must be, a leading `= + - @` made text.
pub(crate) fn csv_field(s: &str) -> String {
    let s = printable(s);
    let s = if s.starts_with(['=', '+', '-', '@']) {
        format!("'{s}")
    } else {
        s
    };
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s
    }
}

/// The marks of a counted part in a stored `mdof.check` JSON.
fn part_marks(report: &Value, part: Part) -> Option<f64> {
    report["parts"]
        .as_array()?
        .iter()
        .find(|p| p["part"] == part.name() && p["counted"] == true)
        .and_then(|p| p["marks"].as_f64())
}

/// The attempt that counts for each (student, problem).
pub(crate) fn counting(
    attempts: &[Attempt],
    policy: Policy,
) -> BTreeMap<(String, String), &Attempt> {
    let mut out: BTreeMap<(String, String), &Attempt> = BTreeMap::new();
    for a in attempts {
        let key = (a.student.clone(), a.problem.clone());
        let replace = match out.get(&key) {
            None => true,
            Some(old) => match policy {
                Policy::Best => a.marks > old.marks,
                Policy::Last => a.id > old.id,
            },
        };
        if replace {
            out.insert(key, a);
        }
    }
    out
}

/// The gradebook: `student`, then each problem's `NAME.PART` and `NAME.total`, then
/// `total` and `max`; a problem not attempted has empty cells.
pub(crate) fn gradebook(
    columns: &[Columns],
    students: &[Student],
    attempts: &[Attempt],
    policy: Policy,
) -> String {
    let mut out = String::from("student");
    for c in columns {
        for (p, _) in &c.parts {
            out.push_str(&format!(",{}.{}", csv_field(&c.name), p.name()));
        }
        out.push_str(&format!(",{}.total", csv_field(&c.name)));
    }
    out.push_str(",total,max\n");
    let max: f64 = columns
        .iter()
        .flat_map(|c| c.parts.iter().map(|(_, m)| m))
        .sum();
    let chosen = counting(attempts, policy);
    for s in students {
        out.push_str(&csv_field(&s.id));
        let mut total = 0.0;
        for c in columns {
            match chosen.get(&(s.id.clone(), c.name.clone())) {
                Some(a) => {
                    let report: Value = serde_json::from_str(&a.report).unwrap_or(Value::Null);
                    for (p, _) in &c.parts {
                        out.push_str(&format!(
                            ",{}",
                            marks(part_marks(&report, *p).unwrap_or(0.0))
                        ));
                    }
                    out.push_str(&format!(",{}", marks(a.marks)));
                    total += a.marks;
                }
                None => out.push_str(&",".repeat(c.parts.len() + 1)),
            }
        }
        out.push_str(&format!(",{},{}\n", marks(total), marks(max)));
    }
    out
}

/// `mdof serve export`: the gradebook of the data folder's attempts.
pub fn export(data: &Path, course: &Course, policy: Policy) -> Result<String, ExportError> {
    if !data.join(super::storage::DATABASE).is_file() {
        return Err(ExportError::Data(format!(
            "there is no course database in `{}`: give the --data folder of the server",
            printable(&data.display().to_string())
        )));
    }
    let columns = columns(course).map_err(ExportError::Input)?;
    let store = Store::open(data).map_err(ExportError::Data)?;
    let students = store.students().map_err(ExportError::Data)?;
    let attempts = store.all().map_err(ExportError::Data)?;
    Ok(gradebook(&columns, &students, &attempts, policy))
}

/// Why the gradebook could not be written.
#[derive(Debug)]
pub enum ExportError {
    /// A problem file of the course does not load.
    Input(Diagnostic),
    /// The data folder or its database.
    Data(String),
}
