//! The course file (`mdof serve --course course.toml`): a title and sheets, each with its
//! problems (paths relative to the file; a problem's name on the server is its file stem),
//! when it opens, when it is due, when its keys are released, how many attempts a student
//! has, what the feedback reveals before and after the due date and whether late attempts
//! are accepted. Every bad value is a diagnostic at its line, column and key.

use super::clock::Time;
use mdof_check::Reveal;
use mdof_input::diagnostic::{printable, Diagnostic, FileKind, Source};
use std::ops::Range;
use std::path::{Path, PathBuf};
use toml::de::{DeTable, DeValue};

/// A course file, for messages.
pub const COURSE_FILE: FileKind = FileKind {
    what: "a course file",
    hint: "the course file lists the sheets served (README.md, Running a course)",
};

/// What happens to an attempt after the due date (`late`).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Late {
    /// Refused, with the date it was due (the default).
    Refuse,
    /// Stored and marked as late.
    Accept,
}

/// A sheet of the course.
#[derive(Clone, Debug)]
pub struct CourseSheet {
    /// Its title.
    pub title: String,
    /// Its problems: the name (file stem) and the path, resolved against the course file.
    pub problems: Vec<(String, PathBuf)>,
    /// When it is served from (None: from the start).
    pub opens: Option<Time>,
    /// When attempts are due (None: never).
    pub due: Option<Time>,
    /// When the answer keys are served from (None: never).
    pub keys: Option<Time>,
    /// How many attempts a student has at each problem (None: no limit).
    pub max_attempts: Option<u32>,
    /// What the feedback reveals before the due date (default: the diagnosis).
    pub reveal: Reveal,
    /// What it reveals after the due date (default: the answers).
    pub reveal_after_due: Reveal,
    /// What happens to an attempt after the due date.
    pub late: Late,
}

/// A course: its title and sheets.
#[derive(Clone, Debug)]
pub struct Course {
    /// The course file, for messages.
    pub source: Source,
    /// Its title.
    pub title: String,
    /// Its sheets, in the order of the file.
    pub sheets: Vec<CourseSheet>,
}

impl CourseSheet {
    /// Whether it is served at `now`.
    pub fn is_open(&self, now: Time) -> bool {
        self.opens.is_none_or(|t| t <= now)
    }

    /// Whether `now` is past its due date.
    pub fn is_past_due(&self, now: Time) -> bool {
        self.due.is_some_and(|t| now > t)
    }

    /// Whether its keys are served at `now`.
    pub fn keys_released(&self, now: Time) -> bool {
        self.is_open(now) && self.keys.is_some_and(|t| t <= now)
    }

    /// The reveal policy at `now`.
    pub fn reveal_at(&self, now: Time) -> Reveal {
        if self.is_past_due(now) {
            self.reveal_after_due
        } else {
            self.reveal
        }
    }
}

impl Course {
    /// Reads a course file; a diagnostic for a file that cannot be read or a bad value.
    pub fn load(path: &str) -> Result<Course, Diagnostic> {
        let source = Source::read(path, COURSE_FILE)?;
        Course::parse(source, path)
    }

    /// The course of a file's text; problem paths are resolved against `path`'s folder.
    pub fn parse(source: Source, path: &str) -> Result<Course, Diagnostic> {
        let body = source.text.clone();
        let doc = DeTable::parse(&body).map_err(|e| {
            let d = Diagnostic::new(format!("this is not valid TOML: {}", e.message().trim()))
                .help("see the course file in README.md, Running a course");
            match e.span() {
                Some(s) => d.at(&source, s),
                None => d.in_file(&source),
            }
        })?;
        let top = Keys {
            source: &source,
            table: doc.get_ref(),
            prefix: String::new(),
        };
        top.known(
            &["title", "late", "sheets"],
            "a course file has title, late and [[sheets]]",
        )?;
        let title = top
            .string("title", "title = \"Vibrations 2030\"")?
            .ok_or_else(|| {
                Diagnostic::new("the course file has no `title`")
                    .in_file(&source)
                    .key("title")
                    .help("add title = \"Vibrations 2030\"")
            })?;
        let late = top.late()?.unwrap_or(Late::Refuse);
        let folder = Path::new(path).parent().unwrap_or(Path::new("."));
        let sheets = sheets(&top, folder, late)?;
        Ok(Course {
            source,
            title,
            sheets,
        })
    }

    /// The sheet a problem belongs to, with its index.
    pub fn sheet_of(&self, name: &str) -> Option<(usize, &CourseSheet)> {
        self.sheets
            .iter()
            .enumerate()
            .find(|(_, s)| s.problems.iter().any(|(n, _)| n == name))
    }

    /// Every problem of the course: name and path, in the order of the sheets.
    pub fn problems(&self) -> Vec<(String, PathBuf)> {
        self.sheets
            .iter()
            .flat_map(|s| s.problems.iter().cloned())
            .collect()
    }
}

/// The `[[sheets]]`: at least one, each problem in one sheet only.
fn sheets(top: &Keys, folder: &Path, late: Late) -> Result<Vec<CourseSheet>, Diagnostic> {
    let help =
        "add [[sheets]] with title = \"Sheet 1\" and problems = [\"problems/three-sledges.toml\"]";
    let Some(v) = top.table.get("sheets") else {
        return Err(Diagnostic::new("the course file has no `[[sheets]]`")
            .in_file(top.source)
            .key("sheets")
            .help(help));
    };
    let DeValue::Array(items) = v.get_ref() else {
        return Err(top.err(
            "`sheets` must be a list of tables: [[sheets]]".into(),
            v.span(),
            "sheets",
            help,
        ));
    };
    if items.is_empty() {
        return Err(top.err("`sheets` is empty".into(), v.span(), "sheets", help));
    }
    let mut out: Vec<CourseSheet> = Vec::new();
    let mut seen: Vec<(String, usize)> = Vec::new();
    for (i, item) in items.iter().enumerate() {
        let key = format!("sheets[{i}]");
        let DeValue::Table(t) = item.get_ref() else {
            return Err(top.err(format!("`{key}` must be a table"), item.span(), &key, help));
        };
        let k = Keys {
            source: top.source,
            table: t,
            prefix: format!("{key}."),
        };
        let sheet = sheet(&k, folder, late)?;
        for (j, (name, _)) in sheet.problems.iter().enumerate() {
            if let Some((_, other)) = seen.iter().find(|(n, _)| n == name) {
                let span = k.item_span("problems", j);
                return Err(k.err(
                    format!("the problem `{}` is already in sheet {}; a problem's name on the server is its file stem, so each may be in one sheet only", printable(name), other + 1),
                    span,
                    &format!("{key}.problems[{j}]"),
                    "rename one of the files, or list the problem in one sheet",
                ));
            }
            seen.push((name.clone(), i));
        }
        out.push(sheet);
    }
    Ok(out)
}

/// One sheet's keys.
fn sheet(k: &Keys, folder: &Path, late: Late) -> Result<CourseSheet, Diagnostic> {
    k.known(
        &["title", "problems", "opens", "due", "keys", "max_attempts", "reveal", "reveal_after_due", "late"],
        "a sheet has title, problems, opens, due, keys, max_attempts, reveal, reveal_after_due and late",
    )?;
    let title = k
        .string("title", "title = \"Sheet 1: free vibration\"")?
        .ok_or_else(|| {
            Diagnostic::new(format!(
                "`{}` has no `title`",
                k.prefix.trim_end_matches('.')
            ))
            .at(k.source, k.span_of_table())
            .key(format!("{}title", k.prefix))
            .help("add title = \"Sheet 1: free vibration\"")
        })?;
    let problems = k.problems(folder)?;
    let opens = k.time("opens")?;
    let due = k.time("due")?;
    let keys = k.time("keys")?;
    if let (Some((o, _)), Some((d, span))) = (&opens, &due) {
        if d < o {
            return Err(k.err(
                format!("the sheet is due ({d}) before it opens ({o})"),
                span.clone(),
                &format!("{}due", k.prefix),
                "give a due date after opens",
            ));
        }
    }
    let max_attempts = k.max_attempts()?;
    let reveal = k.reveal("reveal")?.unwrap_or(Reveal::Diagnosis);
    let reveal_after_due = k.reveal("reveal_after_due")?.unwrap_or(Reveal::Answers);
    let late = k.late()?.unwrap_or(late);
    Ok(CourseSheet {
        title,
        problems,
        opens: opens.map(|(t, _)| t),
        due: due.map(|(t, _)| t),
        keys: keys.map(|(t, _)| t),
        max_attempts,
        reveal,
        reveal_after_due,
        late,
    })
}

/// A table of the course file, read key by key.
struct Keys<'a, 'de> {
    source: &'a Source,
    table: &'a DeTable<'de>,
    /// The key path of the table (`sheets[0].`), for the diagnostics.
    prefix: String,
}

impl Keys<'_, '_> {
    fn err(&self, msg: String, span: Range<usize>, key: &str, help: &str) -> Diagnostic {
        Diagnostic::new(msg)
            .at(self.source, span)
            .key(key)
            .help(help)
    }

    /// The span of the table: that of its first key.
    fn span_of_table(&self) -> Range<usize> {
        self.table.iter().next().map_or(0..0, |(k, _)| k.span())
    }

    fn item_span(&self, key: &str, i: usize) -> Range<usize> {
        match self.table.get(key).map(|v| v.get_ref()) {
            Some(DeValue::Array(a)) => a.get(i).map_or(0..0, |v| v.span()),
            _ => 0..0,
        }
    }

    fn known(&self, keys: &[&str], help: &str) -> Result<(), Diagnostic> {
        for (k, _) in self.table.iter() {
            let name = k.get_ref().as_ref();
            if !keys.contains(&name) {
                let near = mdof_input::reader::closest(name, keys.iter().copied())
                    .map_or(String::new(), |c| format!(" (did you mean `{c}`?)"));
                return Err(self.err(
                    format!("unknown key `{}`{near}", printable(name)),
                    k.span(),
                    &format!("{}{name}", self.prefix),
                    help,
                ));
            }
        }
        Ok(())
    }

    fn string(&self, key: &str, example: &str) -> Result<Option<String>, Diagnostic> {
        match self.table.get(key) {
            None => Ok(None),
            Some(v) => match v.get_ref() {
                DeValue::String(s) if !s.trim().is_empty() => Ok(Some(s.to_string())),
                DeValue::String(_) => Err(self.err(
                    format!("`{key}` is empty"),
                    v.span(),
                    &format!("{}{key}", self.prefix),
                    &format!("write {example}"),
                )),
                _ => Err(self.err(
                    format!("`{key}` must be a string"),
                    v.span(),
                    &format!("{}{key}", self.prefix),
                    &format!("put the value in double quotes: {example}"),
                )),
            },
        }
    }

    /// A date-time (a TOML offset date-time, or a string in RFC 3339), with its span.
    fn time(&self, key: &str) -> Result<Option<(Time, Range<usize>)>, Diagnostic> {
        let Some(v) = self.table.get(key) else {
            return Ok(None);
        };
        let help = format!("write {key} = 2030-01-08T09:00:00Z (RFC 3339: the date, T, the time and the offset, Z for UTC or +01:00)");
        let text = match v.get_ref() {
            DeValue::Datetime(d) => d.to_string(),
            DeValue::String(s) => s.to_string(),
            _ => {
                return Err(self.err(
                    format!("`{key}` must be a date and time"),
                    v.span(),
                    &format!("{}{key}", self.prefix),
                    &help,
                ))
            }
        };
        Time::parse(&text)
            .map(|t| Some((t, v.span())))
            .map_err(|e| self.err(e, v.span(), &format!("{}{key}", self.prefix), &help))
    }

    fn max_attempts(&self) -> Result<Option<u32>, Diagnostic> {
        let Some(v) = self.table.get("max_attempts") else {
            return Ok(None);
        };
        let n = match v.get_ref() {
            DeValue::Integer(i) => i.as_str().replace('_', "").parse::<i64>().ok(),
            _ => None,
        };
        match n {
            Some(n) if (1..=1000).contains(&n) => Ok(Some(n as u32)),
            _ => Err(self.err(
                "`max_attempts` must be a whole number from 1 to 1000".into(),
                v.span(),
                &format!("{}max_attempts", self.prefix),
                "write max_attempts = 5, or leave it out for no limit",
            )),
        }
    }

    fn reveal(&self, key: &str) -> Result<Option<Reveal>, Diagnostic> {
        let help = "use \"verdicts\" (right or wrong per part), \"diagnosis\" (which entries are wrong and why, never an expected value) or \"answers\" (the expected values too)";
        let Some(v) = self.table.get(key) else {
            return Ok(None);
        };
        match v.get_ref() {
            DeValue::String(s) => match Reveal::from_name(s) {
                Some(r) => Ok(Some(r)),
                None => Err(self.err(
                    format!("unknown reveal policy `{}`", printable(s)),
                    v.span(),
                    &format!("{}{key}", self.prefix),
                    help,
                )),
            },
            _ => Err(self.err(
                format!("`{key}` must be a string"),
                v.span(),
                &format!("{}{key}", self.prefix),
                help,
            )),
        }
    }

    fn late(&self) -> Result<Option<Late>, Diagnostic> {
        let help = "use \"refuse\" (attempts after the due date are refused) or \"accept\" (stored and marked late)";
        let Some(v) = self.table.get("late") else {
            return Ok(None);
        };
        match v.get_ref() {
            DeValue::String(s) if s.as_ref() == "refuse" => Ok(Some(Late::Refuse)),
            DeValue::String(s) if s.as_ref() == "accept" => Ok(Some(Late::Accept)),
            _ => Err(self.err(
                "`late` must be \"refuse\" or \"accept\"".into(),
                v.span(),
                &format!("{}late", self.prefix),
                help,
            )),
        }
    }

    /// `problems`: at least one path to a problem file, resolved against `folder`.
    fn problems(&self, folder: &Path) -> Result<Vec<(String, PathBuf)>, Diagnostic> {
        let key = format!("{}problems", self.prefix);
        let help = "write problems = [\"problems/three-sledges.toml\"] (paths relative to the course file)";
        let Some(v) = self.table.get("problems") else {
            return Err(Diagnostic::new(format!(
                "`{}` has no `problems`",
                self.prefix.trim_end_matches('.')
            ))
            .at(self.source, self.span_of_table())
            .key(key)
            .help(help));
        };
        let DeValue::Array(items) = v.get_ref() else {
            return Err(self.err(
                "`problems` must be a list of paths".into(),
                v.span(),
                &key,
                help,
            ));
        };
        if items.is_empty() {
            return Err(self.err("`problems` is empty".into(), v.span(), &key, help));
        }
        let mut out: Vec<(String, PathBuf)> = Vec::new();
        for (i, item) in items.iter().enumerate() {
            let ikey = format!("{key}[{i}]");
            let DeValue::String(p) = item.get_ref() else {
                return Err(self.err(
                    format!("`{ikey}` must be a path string"),
                    item.span(),
                    &ikey,
                    help,
                ));
            };
            let path = folder.join(p.as_ref());
            let shown = printable(&path.display().to_string());
            let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
            if path.extension().is_none_or(|x| x != "toml") || !super::problems::plausible(stem) {
                return Err(self.err(
                    format!(
                        "`{}` is not a problem file's path (NAME.toml)",
                        printable(p)
                    ),
                    item.span(),
                    &ikey,
                    help,
                ));
            }
            match std::fs::metadata(&path) {
                Ok(m) if m.is_file() => {}
                Ok(_) => {
                    return Err(self.err(
                        format!("`{shown}` is not a file"),
                        item.span(),
                        &ikey,
                        help,
                    ))
                }
                Err(e) => {
                    return Err(self.err(
                        format!(
                            "cannot read `{shown}`: {}",
                            mdof_input::diagnostic::describe_io(&e)
                        ),
                        item.span(),
                        &ikey,
                        "paths are relative to the course file's folder",
                    ))
                }
            }
            if out.iter().any(|(n, _)| n == stem) {
                return Err(self.err(
                    format!("the problem `{}` is listed twice", printable(stem)),
                    item.span(),
                    &ikey,
                    "list each problem once",
                ));
            }
            out.push((stem.to_string(), path));
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn course(text: &str) -> Result<Course, Diagnostic> {
        let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../course.toml");
        Course::parse(Source::new("course.toml", text), root)
    }

    const GOOD: &str = r#"title = "Vibrations"
[[sheets]]
title = "Sheet 1"
problems = ["problems/three-sledges.toml"]
opens = 2030-01-01T09:00:00Z
due = "2030-01-08T10:00:00+01:00"
keys = 2030-01-09T00:00:00Z
max_attempts = 3
reveal = "verdicts"
late = "accept"
[[sheets]]
title = "Sheet 2"
problems = ["problems/two-masses-three-springs.toml"]
"#;

    #[test]
    fn a_course_reads_its_sheets_and_dates() {
        let c = course(GOOD).unwrap();
        assert_eq!(c.title, "Vibrations");
        let s = &c.sheets[0];
        assert_eq!(s.problems[0].0, "three-sledges");
        assert_eq!(s.opens.unwrap().to_string(), "2030-01-01T09:00:00Z");
        assert_eq!(s.due.unwrap().to_string(), "2030-01-08T09:00:00Z");
        assert_eq!(s.max_attempts, Some(3));
        assert_eq!(s.reveal, Reveal::Verdicts);
        assert_eq!(s.reveal_after_due, Reveal::Answers);
        assert_eq!(s.late, Late::Accept);
        let before = Time::parse("2030-01-01T08:59:59Z").unwrap();
        let during = Time::parse("2030-01-05T00:00:00Z").unwrap();
        let after = Time::parse("2030-01-08T09:00:01Z").unwrap();
        assert!(!s.is_open(before) && s.is_open(during));
        assert!(!s.is_past_due(during) && s.is_past_due(after));
        assert_eq!(s.reveal_at(during), Reveal::Verdicts);
        assert_eq!(s.reveal_at(after), Reveal::Answers);
        assert!(!s.keys_released(after));
        let s2 = &c.sheets[1];
        assert!(s2.is_open(before) && s2.max_attempts.is_none());
        assert_eq!((s2.reveal, s2.late), (Reveal::Diagnosis, Late::Refuse));
        assert_eq!(
            c.sheet_of("two-masses-three-springs").map(|(i, _)| i),
            Some(1)
        );
    }

    #[test]
    fn bad_values_are_refused_at_their_line_and_key() {
        for (from, to, key, line, says) in [
            (
                "reveal = \"verdicts\"",
                "reveal = \"all\"",
                "sheets[0].reveal",
                9,
                "unknown reveal policy",
            ),
            (
                "max_attempts = 3",
                "max_attempts = 0",
                "sheets[0].max_attempts",
                8,
                "from 1 to 1000",
            ),
            (
                "keys = 2030-01-09T00:00:00Z",
                "keys = 2030-01-09T00:00:00",
                "sheets[0].keys",
                7,
                "no offset",
            ),
            (
                "opens = 2030-01-01T09:00:00Z",
                "opens = 2030-01-10T09:00:00Z",
                "sheets[0].due",
                6,
                "before it opens",
            ),
            (
                "late = \"accept\"",
                "lat = \"accept\"",
                "sheets[0].lat",
                10,
                "did you mean `late`",
            ),
            (
                "three-sledges.toml",
                "no-such-problem.toml",
                "sheets[0].problems[0]",
                4,
                "cannot read",
            ),
            (
                "two-masses-three-springs.toml",
                "three-sledges.toml",
                "sheets[1].problems[0]",
                13,
                "already in sheet 1",
            ),
        ] {
            let text = GOOD.replace(from, to);
            let d = course(&text).unwrap_err();
            assert!(d.message.contains(says), "{to}: {}", d.message);
            assert_eq!(d.key.as_deref(), Some(key), "{to}");
            assert_eq!(d.location().map(|l| l.0), Some(line), "{to}");
        }
        let d = course("title = \"x\"\n").unwrap_err();
        assert!(d.message.contains("no `[[sheets]]`"), "{}", d.message);
    }
}
