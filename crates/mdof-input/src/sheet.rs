//! Tutorial sheets: a title, a course line, the problems (paths relative to the sheet),
//! whether to write the questions, the answers, or both, and how many variants of the
//! sheet to write (`variants = 30`, `seed = 7`).

use crate::diagnostic::{
    check_input_file, printable, Diagnostic, Source, PROBLEM_FILE, SHEET_FILE,
};
use crate::schema::Shown;
use std::path::{Path, PathBuf};
use toml::de::{DeTable, DeValue};

/// What a sheet writes (`mode`).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum SheetMode {
    /// The questions only.
    Questions,
    /// The answer key only.
    Answers,
    /// Both (the default).
    Both,
}

/// A tutorial sheet: a list of problems written as one document.
#[derive(Clone, Debug)]
pub struct Sheet {
    /// The sheet file, for error messages.
    pub source: Source,
    /// Its title.
    pub title: String,
    /// The course line under the title, if given.
    pub course: Option<String>,
    /// What it writes.
    pub mode: SheetMode,
    /// Problem files, resolved against the sheet's folder.
    pub problems: Vec<PathBuf>,
    /// Where each problem path is written in the sheet, for errors.
    pub problem_spans: Vec<std::ops::Range<usize>>,
    /// What every problem's question states besides its data.
    pub show: Vec<Shown>,
    /// How many variants of the sheet to write (one question sheet and key each), and
    /// where `variants` is written.
    pub variants: Option<(usize, std::ops::Range<usize>)>,
    /// The seed of the variants' choice.
    pub seed: u64,
}

/// The most variants of a sheet written at once.
pub(crate) const MAX_SHEET_VARIANTS: i64 = 500;

impl Sheet {
    /// Reads a sheet file; a diagnostic for a file that cannot be read or a bad value.
    pub fn load(path: &str) -> Result<Sheet, Diagnostic> {
        let source = Source::read(path, SHEET_FILE)?;
        let body = source.text.clone();
        let doc = DeTable::parse(&body).map_err(|e| {
            let d = Diagnostic::new(format!("this is not valid TOML: {}", e.message().trim()))
                .help("see the sheet format in README.md");
            match e.span() {
                Some(s) => d.at(&source, s),
                None => d.in_file(&source),
            }
        })?;
        let keys = SheetKeys {
            source: &source,
            doc: doc.get_ref(),
        };
        keys.known()?;
        let title = keys.string("title")?.ok_or_else(|| {
            Diagnostic::new("the sheet has no `title`")
                .in_file(&source)
                .help("add title = \"Tutorial 1: ...\"")
        })?;
        let course = keys.string("course")?;
        let mode = keys.mode()?;
        let (problems, problem_spans) = keys.problems(path)?;
        let show = keys.show()?;
        let Variants {
            count: variants,
            seed,
        } = keys.variants()?;
        Ok(Sheet {
            source,
            title,
            course,
            mode,
            problems,
            problem_spans,
            show,
            variants,
            seed,
        })
    }
}

/// How many variants a sheet asks for (with where that is written) and their seed.
struct Variants {
    count: Option<(usize, std::ops::Range<usize>)>,
    seed: u64,
}

/// The keys of a sheet file, read one by one.
struct SheetKeys<'a, 'de> {
    /// The sheet file, for the diagnostics.
    source: &'a Source,
    /// Its top-level table.
    doc: &'a DeTable<'de>,
}

impl SheetKeys<'_, '_> {
    /// A diagnostic at `span`, about `key`.
    fn err(&self, msg: String, span: std::ops::Range<usize>, key: &str, help: &str) -> Diagnostic {
        Diagnostic::new(msg)
            .at(self.source, span)
            .key(key)
            .help(help)
    }

    /// A problem file is not a sheet; a sheet has only the sheet's keys.
    fn known(&self) -> Result<(), Diagnostic> {
        let doc = self.doc;
        if let Some((k, _)) = doc.iter().find(|(k, _)| {
            PROBLEM_KEYS.contains(&k.get_ref().as_ref()) && !doc.contains_key("problems")
        }) {
            return Err(self.err(
                "this is a problem file, not a sheet".into(),
                k.span(),
                k.get_ref().as_ref(),
                "solve it with `mdof solve FILE`, or list it in a sheet's `problems`",
            ));
        }
        for (k, _) in doc.iter() {
            let name = k.get_ref().as_ref();
            if ![
                "title", "course", "mode", "problems", "show", "variants", "seed",
            ]
            .contains(&name)
            {
                return Err(self.err(
                    format!("unknown key `{name}` in a sheet"),
                    k.span(),
                    name,
                    "a sheet has title, course, mode, problems, show, variants and seed",
                ));
            }
        }
        Ok(())
    }

    /// A string value, None when the key is absent.
    fn string(&self, key: &str) -> Result<Option<String>, Diagnostic> {
        match self.doc.get(key) {
            None => Ok(None),
            Some(v) => match v.get_ref() {
                DeValue::String(s) => Ok(Some(s.to_string())),
                _ => Err(self.err(
                    format!("`{key}` must be a string"),
                    v.span(),
                    key,
                    "put the value in double quotes",
                )),
            },
        }
    }

    /// `mode`: questions, answers or both (the default).
    fn mode(&self) -> Result<SheetMode, Diagnostic> {
        match self.string("mode")?.as_deref() {
            None | Some("both") => Ok(SheetMode::Both),
            Some("questions") => Ok(SheetMode::Questions),
            Some("answers") => Ok(SheetMode::Answers),
            Some(other) => {
                let span = self.doc.get("mode").map(|v| v.span()).unwrap_or(0..0);
                Err(self.err(
                    format!("unknown mode `{other}`"),
                    span,
                    "mode",
                    "use \"questions\" (for students), \"answers\" (the key) or \"both\"",
                ))
            }
        }
    }

    /// `problems`: at least one path, each resolved against the folder of the sheet at
    /// `path` and a problem file; with where each is written.
    fn problems(
        &self,
        path: &str,
    ) -> Result<(Vec<PathBuf>, Vec<std::ops::Range<usize>>), Diagnostic> {
        let Some(list) = self.doc.get("problems") else {
            return Err(Diagnostic::new("the sheet has no `problems`")
                .in_file(self.source)
                .help(
                    "add problems = [\"../three-sledges.toml\", ...] (paths relative to the sheet)",
                ));
        };
        let DeValue::Array(items) = list.get_ref() else {
            return Err(self.err(
                "`problems` must be a list of paths".into(),
                list.span(),
                "problems",
                "write problems = [\"../three-sledges.toml\"]",
            ));
        };
        let folder = Path::new(path).parent().unwrap_or(Path::new("."));
        let this = std::fs::canonicalize(path).ok();
        let mut problems = Vec::new();
        let mut problem_spans = Vec::new();
        for (i, item) in items.iter().enumerate() {
            let key = format!("problems[{i}]");
            let DeValue::String(p) = item.get_ref() else {
                return Err(self.err(
                    format!("`{key}` must be a path string"),
                    item.span(),
                    &key,
                    "write the path in double quotes",
                ));
            };
            let resolved = folder.join(p.as_ref());
            if let Err((message, help)) = check_problem_path(&resolved, this.as_deref()) {
                return Err(self.err(message, item.span(), &key, &help));
            }
            problems.push(resolved);
            problem_spans.push(item.span());
        }
        if problems.is_empty() {
            return Err(self.err(
                "`problems` is empty".into(),
                list.span(),
                "problems",
                "list at least one problem file",
            ));
        }
        Ok((problems, problem_spans))
    }

    /// `show`: what every question states besides its data, each once.
    fn show(&self) -> Result<Vec<Shown>, Diagnostic> {
        let mut show = Vec::new();
        let Some(v) = self.doc.get("show") else {
            return Ok(show);
        };
        let help = format!(
            "write show = [\"energies\"] to state every problem's energies on the question sheet (what may be shown: {})",
            Shown::NAMES
        );
        let DeValue::Array(items) = v.get_ref() else {
            return Err(self.err("`show` must be a list".into(), v.span(), "show", &help));
        };
        for item in items {
            let parsed = match item.get_ref() {
                DeValue::String(s) => Shown::parse(s),
                _ => None,
            };
            let Some(s) = parsed else {
                return Err(self.err("unknown entry of `show`".into(), item.span(), "show", &help));
            };
            if !show.contains(&s) {
                show.push(s);
            }
        }
        Ok(show)
    }

    /// A whole number from `low` to `high`, with where it is written; None when absent.
    fn integer(
        &self,
        key: &str,
        low: i64,
        high: i64,
        help: &str,
    ) -> Result<Option<(i64, std::ops::Range<usize>)>, Diagnostic> {
        let Some(v) = self.doc.get(key) else {
            return Ok(None);
        };
        let n = match v.get_ref() {
            DeValue::Integer(i) => i.as_str().replace('_', "").parse::<i64>().ok(),
            _ => None,
        };
        match n {
            Some(n) if (low..=high).contains(&n) => Ok(Some((n, v.span()))),
            _ => Err(self.err(
                format!("`{key}` must be a whole number from {low} to {high}"),
                v.span(),
                key,
                help,
            )),
        }
    }

    /// `variants` (with where it is written) and `seed` (0 by default), a seed only with
    /// variants.
    fn variants(&self) -> Result<Variants, Diagnostic> {
        let variants = self
            .integer(
                "variants",
                1,
                MAX_SHEET_VARIANTS,
                "write variants = 30 for 30 question sheets and keys, each problem with [variants] in its own variant",
            )?
            .map(|(n, span)| (n as usize, span));
        let seed = self.integer(
            "seed",
            0,
            i64::MAX,
            "write seed = 7: the same seed gives the same variants",
        )?;
        if let (Some((_, span)), None) = (&seed, &variants) {
            return Err(self.err(
                "`seed` without `variants`".into(),
                span.clone(),
                "seed",
                "the seed chooses the variants of a sheet: add variants = 30, or remove seed",
            ));
        }
        Ok(Variants {
            count: variants,
            seed: seed.map_or(0, |(s, _)| s as u64),
        })
    }
}

/// Keys that only a problem file has.
const PROBLEM_KEYS: &[&str] = &[
    "coordinates",
    "parameters",
    "energies",
    "matrices",
    "beam",
    "forces",
];

/// Whether two paths name the same file (through links and other spellings).
pub fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let (Ok(x), Ok(y)) = (std::fs::metadata(a), std::fs::metadata(b)) {
            return x.dev() == y.dev() && x.ino() == y.ino();
        }
    }
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(x), Ok(y)) => x == y,
        _ => false,
    }
}

/// Why a path listed in a sheet cannot be one of its problems: the sheet itself, a file
/// not ending in `.toml` (nor linking to one), or not a regular file within the size
/// limit. Nothing is read, so nothing of a refused file can be shown.
fn check_problem_path(path: &Path, sheet: Option<&Path>) -> Result<(), (String, String)> {
    let shown = printable(&path.display().to_string());
    if sheet.is_some_and(|s| same_file(s, path)) {
        return Err((
            "the sheet lists itself".into(),
            "list problem files, not the sheet".into(),
        ));
    }
    if std::fs::metadata(path).is_err_and(|e| e.kind() == std::io::ErrorKind::NotFound) {
        return Err((
            format!("no problem file at `{shown}`"),
            "paths are relative to the sheet's folder, e.g. \"../three-sledges.toml\"".into(),
        ));
    }
    if path.is_dir() {
        return check_input_file(path, PROBLEM_FILE);
    }
    let is_toml = |p: &Path| {
        p.extension()
            .is_some_and(|x| x.eq_ignore_ascii_case("toml"))
    };
    // what the path is comes first: a link to a device is not a file at all
    check_input_file(path, PROBLEM_FILE)?;
    let real = std::fs::canonicalize(path).ok();
    if !is_toml(path) || real.as_deref().is_some_and(|r| !is_toml(r)) {
        return Err((
            format!("`{shown}` is not a problem file: problem files end in .toml"),
            "list the .toml problem files, with paths relative to the sheet's folder".into(),
        ));
    }
    check_input_file(path, PROBLEM_FILE)
}
