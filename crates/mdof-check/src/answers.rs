//! Answer files (TOML): the problem they answer, the student, and each answer with the place
//! it was written, so that feedback names the line and column of an entry. A file that is
//! not TOML, has an unknown key or names no problem is a [`Diagnostic`]; an entry of the
//! wrong shape is kept as `Given::Malformed` and graded `invalid`.

use mdof_input::diagnostic::{printable, Diagnostic, FileKind, Source};
use mdof_input::marking::Part;
use std::ops::Range;
use toml::de::{DeTable, DeValue};
use toml::Spanned;

type DeItem<'a> = Spanned<DeValue<'a>>;

/// An answer file, for messages.
pub const ANSWER_FILE: FileKind = FileKind {
    what: "an answer file",
    hint: "answer files are TOML with `problem = \"...\"` and an [answers] section (see README.md)",
};

/// One entry as the student wrote it: its text and where it is in the file.
#[derive(Clone, Debug)]
pub(crate) struct Item {
    /// The entry as written: a string's text, or a TOML number's digits.
    pub(crate) text: String,
    /// The whole TOML value.
    pub(crate) span: Range<usize>,
    /// Where the string's characters start, when they map one to one onto the file.
    pub(crate) content_start: Option<usize>,
}

impl Item {
    /// The file range of a range inside the entry's text.
    pub(crate) fn inner(&self, r: &Range<usize>) -> Range<usize> {
        match self.content_start {
            Some(s) => s + r.start..s + r.end.max(r.start + 1),
            None => self.span.clone(),
        }
    }
}

/// Lagrange's steps for one coordinate: its name, the span of its key, each step and entry.
pub(crate) type CoordinateSteps = (String, Range<usize>, Vec<(String, Item)>);

/// An answer, by its shape.
#[derive(Clone, Debug)]
pub(crate) enum Given {
    /// A single expression or equation.
    One(Item),
    /// A list of expressions.
    List(Vec<Item>),
    /// A list of lists (a matrix by rows, or mode shapes one per list).
    Rows(Vec<Vec<Item>>),
    /// Lagrange's equation term by term: per coordinate, each step.
    Steps(Vec<CoordinateSteps>),
    /// A table of named answers (`{ x1 = "...", x2 = "..." }`, `{ estimate = "...",
    /// vector = [...] }`): each name, the span of its key and its answer.
    Table(Vec<(String, Range<usize>, Given)>),
    /// Not of the shape the part needs: what is wrong, and where.
    Malformed(String, Range<usize>),
}

/// A student's answer file, read.
#[derive(Clone, Debug)]
pub struct AnswerFile {
    /// The file, for messages and spans.
    pub source: Source,
    /// The problem file as written, and where.
    pub problem: Option<(String, Range<usize>)>,
    /// The variant answered (`variant = "07"`: `variant-07.toml` of the folder `mdof
    /// variants` wrote), and where.
    pub variant: Option<(String, Range<usize>)>,
    /// The student's name or id (`student = "..."`), if given.
    pub(crate) student: Option<String>,
    /// The answers in the order of the parts (`input::marking::Part::ALL`), each with the
    /// span of its key.
    pub(crate) answers: Vec<(Part, Range<usize>, Given)>,
}

impl AnswerFile {
    /// Reads and parses an answer file.
    pub fn load(path: &str) -> Result<AnswerFile, Diagnostic> {
        AnswerFile::parse(Source::read(path, ANSWER_FILE)?)
    }

    /// The answer to a part, by its key, if given.
    pub(crate) fn get(&self, part: Part) -> Option<&Given> {
        self.answers
            .iter()
            .find(|(p, _, _)| *p == part)
            .map(|(_, _, g)| g)
    }

    /// 1-based line and column of a byte offset.
    pub(crate) fn line_col(&self, offset: usize) -> (usize, usize) {
        self.source.line_col(offset)
    }

    /// Parses an answer file's text; a diagnostic at the first bad key or value.
    pub fn parse(source: Source) -> Result<AnswerFile, Diagnostic> {
        let text = source.text.clone();
        let doc = document(&source, &text)?;
        let doc = doc.get_ref();
        let err = |message: String, span: Range<usize>, key: &str| {
            Diagnostic::new(message).at(&source, span).key(key)
        };
        let mut file = AnswerFile {
            source: source.clone(),
            problem: None,
            variant: None,
            student: None,
            answers: Vec::new(),
        };
        for (k, v) in sorted(doc) {
            let name = k.get_ref().as_ref();
            match name {
                "problem" | "student" => {
                    let DeValue::String(s) = v.get_ref() else {
                        return Err(err(
                            format!("`{name}` must be a string, not {}", v.get_ref().type_str()),
                            v.span(),
                            name,
                        )
                        .help("put the value in double quotes"));
                    };
                    if name == "problem" {
                        file.problem = Some((s.to_string(), v.span()));
                    } else {
                        file.student = Some(s.to_string());
                    }
                }
                "variant" => {
                    let id = match v.get_ref() {
                        DeValue::String(s) => s.to_string(),
                        DeValue::Integer(i) => match i.as_str().parse::<u32>() {
                            Ok(n) => format!("{n:02}"),
                            Err(_) => i.as_str().to_string(),
                        },
                        other => return Err(err(
                            format!("`variant` must be a string, not {}", other.type_str()),
                            v.span(),
                            name,
                        )
                        .help(
                            "write the variant's id as mdof variants numbered it: variant = \"07\"",
                        )),
                    };
                    if id.is_empty()
                        || !id
                            .chars()
                            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
                    {
                        return Err(err(
                            format!("`{}` is not a variant id", printable(&id)),
                            v.span(),
                            name,
                        )
                        .help("a variant id is what follows `variant-` in its file name: variant = \"07\" for variant-07.toml"));
                    }
                    file.variant = Some((id, v.span()));
                }
                "answers" => {
                    let DeValue::Table(t) = v.get_ref() else {
                        return Err(err("`answers` must be a table".into(), v.span(), "answers")
                            .help("write the answers under a section `[answers]`"));
                    };
                    answers(&source, t, &mut file)?;
                }
                _ => {
                    let help = match suggestion(name, &["problem", "variant", "student", "answers"]) {
                        Some(s) => format!("did you mean `{s}`? An answer file has problem, student and [answers]"),
                        None => "an answer file has problem, student and [answers]; the answers go under [answers]".into(),
                    };
                    return Err(err(format!("unknown key `{name}`"), k.span(), name).help(help));
                }
            }
        }
        file.answers.sort_by_key(|(p, _, _)| *p);
        Ok(file)
    }

    /// The entries of an `[answers]` table written without its header (a course page's
    /// form, whose problem is the page's), with the lines and columns of the text as given.
    pub fn parse_answers(source: Source) -> Result<AnswerFile, Diagnostic> {
        let text = source.text.clone();
        let doc = document(&source, &text)?;
        let mut file = AnswerFile {
            source: source.clone(),
            problem: None,
            variant: None,
            student: None,
            answers: Vec::new(),
        };
        answers(&source, doc.get_ref(), &mut file)?;
        file.answers.sort_by_key(|(p, _, _)| *p);
        Ok(file)
    }
}

/// The text as a TOML document, or the diagnostic of its first error.
fn document<'t>(source: &Source, text: &'t str) -> Result<Spanned<DeTable<'t>>, Diagnostic> {
    DeTable::parse(text).map_err(|e| {
        let d = Diagnostic::new(format!("this is not valid TOML: {}", e.message().trim()))
            .help("see the answer-file reference in README.md");
        match e.span() {
            Some(span) => d.at(source, span),
            None => d.in_file(source),
        }
    })
}

/// The entries of an `[answers]` table, in `file.answers`.
fn answers(source: &Source, t: &DeTable, file: &mut AnswerFile) -> Result<(), Diagnostic> {
    for (k, v) in sorted(t) {
        let key = k.get_ref().as_ref();
        let Some(part) = Part::from_name(key) else {
            let known = Part::names();
            let help = match suggestion(key, &known) {
                Some(s) => format!("did you mean `{s}`? The answers are {}", known.join(", ")),
                None => format!("the answers are {}", known.join(", ")),
            };
            return Err(
                Diagnostic::new(format!("unknown answer `{key}` in [answers]"))
                    .at(source, k.span())
                    .key(format!("answers.{key}"))
                    .help(help),
            );
        };
        let given = if part == Part::Lagrange {
            steps(source, v)?
        } else {
            shape(source, v)
        };
        file.answers.push((part, k.span(), given));
    }
    Ok(())
}

fn sorted<'d>(t: &'d DeTable<'d>) -> Vec<(&'d Spanned<std::borrow::Cow<'d, str>>, &'d DeItem<'d>)> {
    let mut v: Vec<_> = t.iter().collect();
    v.sort_by_key(|(k, _)| k.span().start);
    v
}

/// A known name a few edits away, for "did you mean".
pub(crate) fn suggestion<'a>(name: &str, known: &[&'a str]) -> Option<&'a str> {
    mdof_input::reader::closest(name, known.iter().copied())
}

fn item(source: &Source, v: &DeItem) -> Result<Item, String> {
    let span = v.span();
    let text = match v.get_ref() {
        DeValue::String(s) => s.to_string(),
        DeValue::Integer(i) if i.radix() == 10 => i.as_str().replace('_', ""),
        DeValue::Float(f) => f.as_str().replace('_', ""),
        other => {
            return Err(format!(
                "an entry must be a number or an expression in quotes, not {}",
                other.type_str()
            ))
        }
    };
    let raw = &source.text[span.clone()];
    let content_start = match v.get_ref() {
        DeValue::String(s) => {
            let single = (raw.starts_with('"') && !raw.starts_with("\"\"\""))
                || (raw.starts_with('\'') && !raw.starts_with("'''"));
            (single && raw.len() >= 2 && &raw[1..raw.len() - 1] == s.as_ref())
                .then_some(span.start + 1)
        }
        _ => Some(span.start),
    };
    Ok(Item {
        text,
        span,
        content_start,
    })
}

fn shape(source: &Source, v: &DeItem) -> Given {
    let list = |items: &[DeItem]| -> Result<Vec<Item>, (String, Range<usize>)> {
        items
            .iter()
            .map(|x| item(source, x).map_err(|m| (m, x.span())))
            .collect()
    };
    match v.get_ref() {
        DeValue::Array(items)
            if items
                .iter()
                .all(|x| matches!(x.get_ref(), DeValue::Array(_)))
                && !items.is_empty() =>
        {
            let mut rows = Vec::new();
            for x in items.iter() {
                let DeValue::Array(row) = x.get_ref() else {
                    unreachable!("checked")
                };
                match list(row) {
                    Ok(r) => rows.push(r),
                    Err((m, s)) => return Given::Malformed(m, s),
                }
            }
            Given::Rows(rows)
        }
        DeValue::Array(items) => match list(items) {
            Ok(l) => Given::List(l),
            Err((m, s)) => Given::Malformed(m, s),
        },
        DeValue::Table(t) => Given::Table(
            sorted(t)
                .into_iter()
                .map(|(k, v)| (k.get_ref().to_string(), k.span(), shape(source, v)))
                .collect(),
        ),
        _ => match item(source, v) {
            Ok(i) => Given::One(i),
            Err(m) => Given::Malformed(m, v.span()),
        },
    }
}

fn steps(source: &Source, v: &DeItem) -> Result<Given, Diagnostic> {
    let DeValue::Table(t) = v.get_ref() else {
        return Ok(Given::Malformed(
            "`lagrange` holds one table per coordinate: [answers.lagrange.x1]".into(),
            v.span(),
        ));
    };
    let mut out = Vec::new();
    for (k, v) in sorted(t) {
        let coordinate = k.get_ref().to_string();
        let DeValue::Table(steps) = v.get_ref() else {
            return Ok(Given::Malformed(
                format!("`lagrange.{coordinate}` must be a table of steps (dT_dqdot, d_dt_dT_dqdot, dT_dq, dU_dq, dD_dqdot, Q)"),
                v.span(),
            ));
        };
        let mut list = Vec::new();
        for (s, x) in sorted(steps) {
            let step = s.get_ref().as_ref();
            if !STEPS.iter().any(|(n, _)| *n == step) {
                let known: Vec<&str> = STEPS.iter().map(|(n, _)| *n).collect();
                let help = match suggestion(step, &known) {
                    Some(m) => format!("did you mean `{m}`? The steps are {}", known.join(", ")),
                    None => format!("the steps are {}", known.join(", ")),
                };
                return Err(Diagnostic::new(format!(
                    "unknown step `{step}` of Lagrange's equation"
                ))
                .at(source, s.span())
                .key(format!("answers.lagrange.{coordinate}.{step}"))
                .help(help));
            }
            match item(source, x) {
                Ok(i) => list.push((step.to_string(), i)),
                Err(m) => return Ok(Given::Malformed(m, x.span())),
            }
        }
        out.push((coordinate, k.span(), list));
    }
    Ok(Given::Steps(out))
}

/// The steps of Lagrange's equation an answer may give, with how they read.
pub(crate) const STEPS: &[(&str, &str)] = &[
    ("dT_dqdot", "dT/dq'"),
    ("d_dt_dT_dqdot", "d/dt(dT/dq')"),
    ("dT_dq", "dT/dq"),
    ("dU_dq", "dU/dq"),
    ("dD_dqdot", "dD/dq'"),
    ("Q", "Q"),
];
