//! Batch marking: every answer file of a folder against one problem, or each against its
//! own variant of it (one analysis per variant), each in its own thread with a size and a
//! time budget so that a malformed or hostile file affects only its own row; a gradebook
//! (CSV), a feedback sheet per student and a class summary. `mark_folder` does all of it
//! (what `mdof check FOLDER` does); `problem_of` finds the problem one answer file answers.

use super::answers::AnswerFile;
use super::{check, render, Part, Report, Verdict};
use mdof_analysis::analyse;
use mdof_analysis::Lumped;
use mdof_input::diagnostic::{describe_io, printable, Diagnostic, Source};
use mdof_input::Problem;
use mdof_report::keys::files;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{mpsc, Arc, Mutex};
use std::time::Duration;

/// The largest answer file batch marking reads (64 KiB): an answer is a page of TOML.
pub(crate) const MAX_ANSWER_BYTES: u64 = 64 << 10;
/// The default time budget per answer file.
pub const DEFAULT_SECONDS: u64 = 10;
const STACK_BYTES: usize = 256 << 20;

/// One answer file, marked or not.
pub struct Row {
    /// The answer file.
    pub(crate) file: PathBuf,
    /// The student's id, or the file's name without `.toml`.
    pub(crate) student: String,
    /// The variant the file answers (`variant = "07"`).
    pub(crate) variant: Option<String>,
    /// Its report, or why it was left unmarked.
    pub outcome: Result<Report, String>,
}

/// The file of variant `id` in the folder `mdof variants` wrote.
pub fn variant_file(folder: &Path, id: &str) -> Result<PathBuf, String> {
    let path = folder.join(format!("variant-{id}.toml"));
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!(
            "there is no variant `{id}`: `{}` is not a file{}",
            printable(&path.to_string_lossy()),
            variants_there(folder)
        ))
    }
}

/// The ids of the variant files in a folder (`variant-07.toml`), sorted.
fn variant_ids(folder: &Path) -> Vec<String> {
    let mut ids: Vec<String> = std::fs::read_dir(folder)
        .into_iter()
        .flatten()
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter_map(|name| {
            let id = name.strip_prefix("variant-")?.strip_suffix(".toml")?;
            (!id.is_empty() && id.bytes().all(|b| b.is_ascii_digit())).then(|| id.to_string())
        })
        .collect();
    ids.sort();
    ids
}

/// `; the variants there are 01 to 06`, or nothing when there are none.
pub fn variants_there(folder: &Path) -> String {
    let ids = variant_ids(folder);
    match (ids.first(), ids.last()) {
        (Some(a), Some(b)) if a == b => format!("; the only variant there is {a}"),
        (Some(a), Some(b)) => format!("; the variants there are {a} to {b}"),
        _ => "; there are no variant files there (mdof variants writes them)".into(),
    }
}

/// What answer files are marked against: a problem, and the variants of it in a folder
/// that `mdof variants` wrote, each analysed once, when the first answer to it comes.
pub struct Problems {
    base: Option<Arc<Lumped>>,
    folder: PathBuf,
    variants: Mutex<BTreeMap<String, Result<Arc<Lumped>, String>>>,
}

impl Problems {
    /// One problem; answers naming a variant are marked against the variants beside it.
    pub fn problem(analysis: Lumped, folder: &Path) -> Problems {
        Problems {
            base: Some(Arc::new(analysis)),
            folder: folder.to_path_buf(),
            variants: Mutex::default(),
        }
    }

    /// The variants in `folder`: every answer file must name its variant.
    pub fn variants(folder: &Path) -> Problems {
        Problems {
            base: None,
            folder: folder.to_path_buf(),
            variants: Mutex::default(),
        }
    }

    /// The problem files marked against: the problem's, or every variant file of the folder.
    pub fn files(&self) -> Vec<PathBuf> {
        match &self.base {
            Some(a) => vec![PathBuf::from(&a.problem.source.path)],
            None => variant_ids(&self.folder)
                .iter()
                .map(|id| self.folder.join(format!("variant-{id}.toml")))
                .collect(),
        }
    }

    /// What the summary says was marked.
    pub(crate) fn title(&self) -> String {
        match &self.base {
            Some(a) => a.problem.title.clone(),
            None => format!(
                "the variants in `{}`",
                printable(&self.folder.display().to_string())
            ),
        }
    }

    /// The parts asked (every variant asks its problem's): `mdof_input::marking::asked`.
    fn asked(&self) -> Option<Vec<Part>> {
        let of = |a: &Lumped| {
            mdof_input::marking::asked(&a.problem)
                .into_iter()
                .map(|(p, _)| p)
                .collect()
        };
        if let Some(a) = &self.base {
            return Some(of(a));
        }
        let solved = self.variants.lock().ok()?;
        solved.values().find_map(|r| r.as_ref().ok()).map(|a| of(a))
    }

    fn variant(&self, id: &str) -> Result<Arc<Lumped>, String> {
        if let Some(known) = self.variants.lock().ok().and_then(|m| m.get(id).cloned()) {
            return known;
        }
        let solved = variant_file(&self.folder, id).and_then(|path| {
            let problem = Problem::load(&path.to_string_lossy()).map_err(|d| d.to_string())?;
            let analysis = analyse(problem)
                .map_err(|e| mdof_input::diagnostic::Diagnostic::from(e).to_string())?;
            crate::markable(analysis).map(|l| Arc::new(*l))
        });
        if let Ok(mut m) = self.variants.lock() {
            m.insert(id.to_string(), solved.clone());
        }
        solved
    }

    /// The solution an answer file is marked against.
    fn for_file(&self, file: &AnswerFile) -> Result<Arc<Lumped>, String> {
        match (&file.variant, &self.base) {
            (Some((id, _)), _) => self.variant(id),
            (None, Some(a)) => Ok(Arc::clone(a)),
            (None, None) => Err(format!(
                "`{}` does not say which variant it answers: add variant = \"ID\" with the id of the student's variant{}",
                printable(&file.source.path),
                variants_there(&self.folder)
            )),
        }
    }
}

/// The `.toml` files of a folder, sorted.
pub fn answer_files(dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    Ok(files)
}

fn read_bounded(path: &Path) -> Result<AnswerFile, String> {
    let shown = printable(&path.display().to_string());
    let meta = std::fs::symlink_metadata(path).map_err(|e| {
        format!(
            "cannot read `{shown}`: {}",
            mdof_input::diagnostic::describe_io(&e)
        )
    })?;
    if !meta.is_file() {
        return Err(format!("`{shown}` is not a regular file"));
    }
    if meta.len() > MAX_ANSWER_BYTES {
        return Err(format!(
            "`{shown}` is {} bytes, more than the {MAX_ANSWER_BYTES} bytes an answer file may have",
            meta.len()
        ));
    }
    let source = Source::read(&path.to_string_lossy(), super::answers::ANSWER_FILE)
        .map_err(|d| d.to_string())?;
    AnswerFile::parse(source).map_err(|d| d.to_string())
}

/// What marking one file found: the student and variant it names, when it could be read.
struct Marked {
    student: Option<String>,
    variant: Option<String>,
    outcome: Result<Report, String>,
}

impl Marked {
    fn unread(why: String) -> Marked {
        Marked {
            student: None,
            variant: None,
            outcome: Err(why),
        }
    }
}

/// Mark one file in a thread of its own within the time budget.
fn mark_one(
    problems: &Arc<Problems>,
    path: &Path,
    tolerance: Option<f64>,
    budget: Duration,
) -> Row {
    let stem = path
        .file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    let (tx, rx) = mpsc::channel();
    let problems = Arc::clone(problems);
    let p = path.to_path_buf();
    let spawned = std::thread::Builder::new()
        .name("mdof-check".into())
        .stack_size(STACK_BYTES)
        .spawn(move || {
            let result =
                std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| match read_bounded(&p) {
                    Err(e) => Marked::unread(e),
                    Ok(file) => Marked {
                        student: file.student.clone(),
                        variant: file.variant.as_ref().map(|(id, _)| id.clone()),
                        outcome: problems
                            .for_file(&file)
                            .map(|analysis| check(&analysis, &file, tolerance)),
                    },
                }));
            let _ = tx.send(result.unwrap_or_else(|_| {
                Marked::unread("internal error while marking this file (a bug in mdof)".into())
            }));
        });
    let marked = match spawned {
        Err(e) => Marked::unread(format!("cannot start marking: {e}")),
        Ok(_) => rx.recv_timeout(budget).unwrap_or_else(|_| {
            Marked::unread(format!(
                "marking took longer than the budget of {} s; the file is left unmarked",
                budget.as_secs()
            ))
        }),
    };
    Row {
        file: path.to_path_buf(),
        student: marked.student.unwrap_or(stem),
        variant: marked.variant,
        outcome: marked.outcome,
    }
}

/// Mark every answer file of `dir`.
pub fn mark(
    problems: &Arc<Problems>,
    files: &[PathBuf],
    tolerance: Option<f64>,
    seconds: u64,
) -> Vec<Row> {
    let budget = Duration::from_secs(seconds.max(1));
    files
        .iter()
        .map(|f| mark_one(problems, f, tolerance, budget))
        .collect()
}

/// The parts the gradebook has a column for: those asked, so that the marks of a row add
/// up to its total (when no problem could be analysed, the parts any student answered).
fn columns(rows: &[Row], problems: &Problems) -> Vec<Part> {
    match problems.asked() {
        Some(asked) => asked,
        None => Part::ALL
            .into_iter()
            .filter(|p| {
                rows.iter().any(|r| {
                    r.outcome.as_ref().is_ok_and(|rep| {
                        rep.parts
                            .iter()
                            .any(|x| x.part == *p && x.counted && x.verdict != Verdict::Missing)
                    })
                })
            })
            .collect(),
    }
}

/// The part of a report that counts for a column.
fn counted(rep: &Report, col: Part) -> Option<&super::PartReport> {
    rep.parts.iter().find(|p| p.part == col && p.counted)
}

fn csv_field(s: &str) -> String {
    // a leading = + - @ would be a formula in a spreadsheet
    let s: String = printable(s);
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

/// The gradebook: student (and variant, when any file names one), marks per part, total,
/// max.
pub fn gradebook(rows: &[Row], problems: &Problems) -> String {
    let cols = columns(rows, problems);
    let variants = rows.iter().any(|r| r.variant.is_some());
    let mut out = String::from("student");
    if variants {
        out.push_str(",variant");
    }
    for c in &cols {
        out.push(',');
        out.push_str(c.name());
    }
    out.push_str(",total,max\n");
    for r in rows {
        out.push_str(&csv_field(&r.student));
        if variants {
            out.push(',');
            out.push_str(&csv_field(r.variant.as_deref().unwrap_or("")));
        }
        match &r.outcome {
            Ok(rep) => {
                for c in &cols {
                    let m = counted(rep, *c).map_or(0.0, |p| p.marks);
                    out.push_str(&format!(",{}", render::marks(m)));
                }
                out.push_str(&format!(
                    ",{},{}\n",
                    render::marks(rep.marks),
                    render::marks(rep.max)
                ));
            }
            Err(_) => {
                // not marked: empty, not a zero a spreadsheet would average in
                out.push_str(&",".repeat(cols.len() + 2));
                out.push('\n');
            }
        }
    }
    out
}

/// The class summary: files marked, the share with each part right, the common diagnoses.
pub fn summary(rows: &[Row], problems: &Problems) -> String {
    let marked: Vec<&Report> = rows
        .iter()
        .filter_map(|r| r.outcome.as_ref().ok())
        .collect();
    let mut out = format!(
        "Marked {} of {} answer files for {}.\n",
        marked.len(),
        rows.len(),
        problems.title()
    );
    let variants: std::collections::BTreeSet<&str> = rows
        .iter()
        .filter(|r| r.outcome.is_ok())
        .filter_map(|r| r.variant.as_deref())
        .collect();
    if !variants.is_empty() {
        out.push_str(&format!(
            "Each against its own variant: {} variant(s) answered ({}).\n",
            variants.len(),
            variants.into_iter().collect::<Vec<_>>().join(", ")
        ));
    }
    for r in rows {
        if let Err(e) = &r.outcome {
            let first = e.lines().next().unwrap_or("").trim_start_matches("error: ");
            out.push_str(&format!(
                "  not marked: {}: {}\n",
                printable(&r.file.display().to_string()),
                first
            ));
        }
    }
    if marked.is_empty() {
        return out;
    }
    let total: f64 = marked.iter().map(|r| r.marks).sum();
    let max = marked.iter().map(|r| r.max).fold(0.0, f64::max);
    out.push_str(&format!(
        "Mean mark {} / {}.\n\nPart                         right (of all marked)  answered  right (of those answering)\n",
        render::marks((total / marked.len() as f64 * 10.0).round() / 10.0),
        render::marks(max)
    ));
    for col in columns(rows, problems) {
        let answered = marked
            .iter()
            .filter(|r| counted(r, col).is_some_and(|p| p.verdict != Verdict::Missing))
            .count();
        let right = marked
            .iter()
            .filter(|r| counted(r, col).is_some_and(|p| p.verdict == Verdict::Correct))
            .count();
        let of_answering = if answered == 0 {
            "-".to_string()
        } else {
            format!("{:.0} %", 100.0 * right as f64 / answered as f64)
        };
        out.push_str(&format!(
            "{:<28} {:>19.0} %  {answered:>8}  {of_answering:>26}\n",
            col.title(),
            100.0 * right as f64 / marked.len() as f64
        ));
    }
    let mut codes: BTreeMap<&str, usize> = BTreeMap::new();
    for r in &marked {
        for p in &r.parts {
            for d in &p.diagnosis {
                *codes.entry(d.code()).or_default() += 1;
            }
        }
    }
    let mut common: Vec<(&str, usize)> = codes.into_iter().collect();
    common.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(b.0)));
    if !common.is_empty() {
        out.push_str("\nMost common diagnoses:\n");
        for (code, count) in common.iter().take(8) {
            out.push_str(&format!("  {code:<26} {count}\n"));
        }
    }
    out
}

/// A feedback sheet's file name for a row: the student id made safe as a file name.
pub fn sheet_name(row: &Row) -> String {
    let safe: String = row
        .student
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' || c == '.' {
                c
            } else {
                '_'
            }
        })
        .collect();
    let safe = safe.trim_start_matches('.').to_string();
    if safe.is_empty() {
        "student".into()
    } else {
        safe
    }
}

/// The feedback sheet of a row: the Markdown of the report, or why the file was not marked.
pub fn sheet(row: &Row) -> String {
    match &row.outcome {
        Ok(r) => render::markdown(r),
        Err(e) => format!(
            "# Feedback on your answer\n\nYour answer file `{}` could not be marked:\n\n```\n{}\n```\n",
            printable(&row.file.display().to_string()).replace('`', "'"),
            e.replace("```", "'''")
        ),
    }
}

/// The problem an answer file answers: `given` (a problem file, or the folder `mdof
/// variants` wrote), else the file's own `problem`, relative to it; and when the file names
/// its `variant`, that variant's file in the folder.
pub fn problem_of(file: &AnswerFile, given: Option<&Path>) -> Result<Problem, Diagnostic> {
    let path = match (given, &file.problem) {
        (Some(p), _) => p.to_path_buf(),
        (None, Some((p, span))) => {
            let base = Path::new(&file.source.path).parent().unwrap_or(Path::new(""));
            let path = base.join(p);
            if path.is_dir() && file.variant.is_none() {
                return Err(Diagnostic::new(format!(
                    "the problem `{}` of this answer file is a folder, and the file does not say which variant it answers",
                    printable(p)
                ))
                .at(&file.source, span.clone())
                .key("problem")
                .help(format!(
                    "add variant = \"ID\" with the student's variant{}",
                    variants_there(&path)
                )));
            }
            if !path.is_file() && !path.is_dir() {
                return Problem::load(&path.to_string_lossy()).map_err(|d| {
                    Diagnostic::new(format!("the problem `{}` of this answer file: {}", printable(p), d.message))
                        .at(&file.source, span.clone())
                        .key("problem")
                        .help(d.help.clone().unwrap_or_else(|| "the path is relative to the answer file; or give --problem".into()))
                });
            }
            path
        }
        (None, None) => {
            return Err(Diagnostic::new("this answer file does not name its problem")
                .in_file(&file.source)
                .key("problem")
                .help("add `problem = \"path/to/problem.toml\"` (relative to the answer file), or give --problem"))
        }
    };
    let Some((id, span)) = &file.variant else {
        return Problem::load(&path.to_string_lossy());
    };
    // the variant's own file, in the folder `mdof variants` wrote (given, or holding the
    // problem given)
    let folder = if path.is_dir() {
        path.as_path()
    } else {
        path.parent().unwrap_or(Path::new(""))
    };
    let variant = variant_file(folder, id).map_err(|message| {
        Diagnostic::new(message)
        .at(&file.source, span.clone())
        .key("variant")
        .help("name the folder `mdof variants ... -o DIR` wrote as the problem (problem = \"DIR\" or --problem DIR), or a file in it")
    })?;
    Problem::load(&variant.to_string_lossy())
}

/// Why a folder could not be marked, or what marking it found not written.
#[derive(Debug)]
pub enum FolderError {
    /// The problem could not be read or analysed.
    Input(Diagnostic),
    /// The problem has nothing to mark answers against (a model given by files): why.
    Unmarkable(String),
    /// The folder of answer files could not be read: why, in one line.
    Unreadable(String),
    /// The gradebook or a feedback sheet could not be written: why, in one line.
    Write(String),
}

impl From<Diagnostic> for FolderError {
    fn from(d: Diagnostic) -> Self {
        FolderError::Input(d)
    }
}

impl From<files::WriteError> for FolderError {
    fn from(e: files::WriteError) -> Self {
        match e {
            files::WriteError::Input(d) => FolderError::Input(d),
            files::WriteError::Io(why) => FolderError::Write(why),
        }
    }
}

/// What a folder is marked against: a problem file, analysed once, or a folder of the
/// variants `mdof variants` wrote (each answer file naming its own).
pub fn problems_at(problem: &Path) -> Result<Problems, FolderError> {
    if problem.is_dir() {
        return Ok(Problems::variants(problem));
    }
    let loaded = Problem::load(&problem.to_string_lossy())?;
    let analysis = analyse(loaded).map_err(Diagnostic::from)?;
    let analysis = crate::markable(analysis).map_err(FolderError::Unmarkable)?;
    Ok(Problems::problem(
        *analysis,
        problem.parent().unwrap_or(Path::new("")),
    ))
}

/// How a folder is marked, and what is written besides the class summary.
#[derive(Clone, Debug)]
pub struct FolderOptions<'a> {
    /// The relative tolerance of numeric answers (None: the problem's `[marking]`).
    pub tolerance: Option<f64>,
    /// The time budget per answer file, in seconds.
    pub seconds: u64,
    /// Where to write the gradebook (CSV), if anywhere.
    pub gradebook: Option<&'a Path>,
    /// The folder for one Markdown feedback sheet per student, if any.
    pub feedback_dir: Option<&'a Path>,
}

/// A folder marked.
pub struct FolderMarks {
    /// Each answer file, in the order of their names.
    pub rows: Vec<Row>,
    /// The class summary.
    pub summary: String,
    /// The files written: the gradebook, then the feedback sheets.
    pub written: Vec<PathBuf>,
}

impl FolderMarks {
    /// Whether every answer file could be marked.
    pub fn all_marked(&self) -> bool {
        self.rows.iter().all(|r| r.outcome.is_ok())
    }
}

/// Mark every answer file of the folder `dir` against `problem` (a problem file, or the
/// folder of its variants), each in its own thread within the time budget; write the
/// gradebook and the feedback sheets asked for; and sum the class up.
pub fn mark_folder(
    problem: &Path,
    dir: &Path,
    options: &FolderOptions,
) -> Result<FolderMarks, FolderError> {
    let problems = Arc::new(problems_at(problem)?);
    let files = answer_files(dir).map_err(|e| {
        FolderError::Unreadable(format!(
            "cannot read the folder `{}`: {}",
            printable(&dir.to_string_lossy()),
            describe_io(&e)
        ))
    })?;
    let mut plan = files::Plan::reading(files.iter().cloned().chain(problems.files()));
    if let Some(path) = options.gradebook {
        plan.claim(path, "--gradebook").map_err(FolderError::from)?;
    }
    let rows = mark(&problems, &files, options.tolerance, options.seconds);
    // every output claimed before anything is written: a clash leaves every file as it was
    let sheets = match options.feedback_dir {
        Some(folder) => feedback_paths(folder, &rows, &mut plan)?,
        None => Vec::new(),
    };
    let mut written = Vec::new();
    if let Some(path) = options.gradebook {
        let target = files::output_target(path, &[])?;
        files::write_target(&target, &gradebook(&rows, &problems))?;
        written.push(path.to_path_buf());
    }
    if let Some(folder) = options.feedback_dir {
        written.extend(write_feedback(folder, &sheets)?);
    }
    let summary = summary(&rows, &problems);
    Ok(FolderMarks {
        rows,
        summary,
        written,
    })
}

/// The path of each row's feedback sheet in `dir`, named after the student (`s017.md`,
/// `s017-2.md` for a second file of the same student), each claimed in the plan.
fn feedback_paths<'r>(
    dir: &Path,
    rows: &'r [Row],
    plan: &mut files::Plan,
) -> Result<Vec<(PathBuf, &'r Row)>, FolderError> {
    let mut taken = std::collections::HashSet::new();
    let mut out = Vec::new();
    for row in rows {
        let base = sheet_name(row);
        let mut name = format!("{base}.md");
        let mut k = 2;
        while !taken.insert(name.clone()) {
            name = format!("{base}-{k}.md");
            k += 1;
        }
        let path = dir.join(name);
        plan.claim(&path, "a feedback sheet")?;
        out.push((path, row));
    }
    Ok(out)
}

/// The feedback sheets, written in `dir` at the paths claimed.
fn write_feedback(dir: &Path, sheets: &[(PathBuf, &Row)]) -> Result<Vec<PathBuf>, FolderError> {
    std::fs::create_dir_all(dir).map_err(|e| {
        FolderError::Write(format!(
            "cannot create `{}`: {}",
            printable(&dir.to_string_lossy()),
            describe_io(&e)
        ))
    })?;
    let mut written = Vec::new();
    for (path, row) in sheets {
        files::write_target(&files::Target::File(path.clone()), &sheet(row))?;
        written.push(path.clone());
    }
    Ok(written)
}
