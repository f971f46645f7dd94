//! Writing answer keys to disk: Markdown with its SVG figures, standalone LaTeX, a
//! self-contained HTML page, and a PDF when pdflatex is on the PATH.
//!
//! Files are written whole or not at all (into a temporary file beside the target, then
//! renamed over it), so concurrent runs and full disks never leave half a key. An output is
//! never one of the inputs. An existing device or pipe (`/dev/null`, `/dev/stdout`) is
//! written directly, and nothing is created beside it (no figure folder, no `.tex` next to
//! `/dev/full`). pdflatex runs in a private temporary folder on a file it cannot mistake
//! for an option.

use super::key;
use crate::block::Block;
use crate::document::{self, Document};
use crate::render::latex;
use crate::render::markdown::Rendered;
use crate::steps::Context;
use mdof_analysis::analyse;
use mdof_input::diagnostic::{describe_io, file_type_name, printable, Diagnostic, Source};
use mdof_input::sheet::{same_file, Sheet, SheetMode};
use mdof_input::Problem;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};

/// What went wrong while writing, as one line for the user.
#[derive(Debug)]
pub enum WriteError {
    /// Bad input, found before anything was written (exit status 2).
    Input(Diagnostic),
    /// A file or folder that could not be written (exit status 1).
    Io(String),
}

impl From<Diagnostic> for WriteError {
    fn from(d: Diagnostic) -> Self {
        WriteError::Input(d)
    }
}

fn shown(path: &Path) -> String {
    printable(&path.display().to_string())
}

/// An I/O error while writing, as a phrase ("No space left on device", "permission denied").
fn describe_write(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file or folder (is the folder writable?)".into(),
        _ => describe_io(e),
    }
}

fn io(path: &Path, e: std::io::Error) -> WriteError {
    WriteError::Io(format!(
        "cannot write `{}`: {}",
        shown(path),
        describe_write(&e)
    ))
}

/// Where an output goes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Target {
    /// A regular file, or a new one: written whole (temporary file, then rename); files
    /// that go with it (figures) are written beside it.
    File(PathBuf),
    /// An existing device, pipe or socket (`/dev/null`, `/dev/stdout`), or anything in
    /// `/dev` or `/proc`: written directly (appending, as `>>` would), nothing beside it.
    Device(PathBuf),
}

impl Target {
    /// The path written to.
    pub fn path(&self) -> &Path {
        match self {
            Target::File(p) | Target::Device(p) => p,
        }
    }
}

/// The path with its folder made absolute (the file itself is not resolved: `/dev/stdout`
/// stays `/dev/stdout`).
fn absolute_folder(path: &Path) -> PathBuf {
    let name = path.file_name();
    let parent = path.parent().filter(|p| !p.as_os_str().is_empty());
    let parent = match parent {
        Some(p) => std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf()),
        None => std::env::current_dir().unwrap_or_default(),
    };
    match name {
        Some(n) => parent.join(n),
        None => parent,
    }
}

/// Whether a path lies in `/dev` or `/proc`, where mdof creates nothing.
fn in_system_folder(path: &Path) -> bool {
    let abs = absolute_folder(path);
    abs.starts_with("/dev") || abs.starts_with("/proc")
}

/// Check an output path given on the command line: not a folder, not one of `inputs`
/// (compared through links and other spellings of the path), not a new file in `/dev`.
pub fn output_target(path: &Path, inputs: &[&Path]) -> Result<Target, WriteError> {
    let p = shown(path);
    if path.as_os_str().is_empty() {
        return Err(Diagnostic::new("the output path is empty")
            .help("give a file name after -o")
            .into());
    }
    if let Some(input) = inputs.iter().find(|i| same_file(i, path)) {
        return Err(Diagnostic::new(format!(
            "the output `{p}` is the input `{}`: writing it would overwrite the input",
            shown(input)
        ))
        .help("choose another name for the output, e.g. -o solution.md")
        .into());
    }
    match std::fs::metadata(path) {
        Ok(m) if m.is_dir() => Err(Diagnostic::new(format!("the output `{p}` is a folder"))
            .help(format!(
                "give a file name for the output, e.g. -o {}",
                shown(&path.join("solution.md"))
            ))
            .into()),
        Ok(m) if !m.is_file() || in_system_folder(path) => Ok(Target::Device(path.to_path_buf())),
        Ok(_) => Ok(Target::File(path.to_path_buf())),
        Err(_) if in_system_folder(path) => Err(Diagnostic::new(format!(
            "the output `{p}` would be a new file in {}",
            if absolute_folder(path).starts_with("/dev") {
                "/dev"
            } else {
                "/proc"
            }
        ))
        .help("mdof writes to an existing device there (-o /dev/stdout) but creates no file; choose another folder")
        .into()),
        Err(_) => Ok(Target::File(path.to_path_buf())),
    }
}

/// Whether two paths name the same place: the same existing file (through links and other
/// spellings), or the same name in the same folder for a file not yet written.
fn same_place(a: &Path, b: &Path) -> bool {
    same_file(a, b) || absolute_folder(a) == absolute_folder(b)
}

/// The files a run reads and the files it will write, compared before anything is written
/// so that no output overwrites one of the run's inputs or another of its outputs (files
/// compared through links and other spellings of the path).
#[derive(Debug, Default)]
pub struct Plan {
    reads: Vec<PathBuf>,
    writes: Vec<(PathBuf, String)>,
}

impl Plan {
    /// A plan for a run that reads these files.
    pub fn reading<P: AsRef<Path>>(inputs: impl IntoIterator<Item = P>) -> Plan {
        Plan {
            reads: inputs
                .into_iter()
                .map(|p| p.as_ref().to_path_buf())
                .collect(),
            writes: Vec::new(),
        }
    }

    /// One more file the run reads.
    pub fn read(&mut self, path: &Path) {
        self.reads.push(path.to_path_buf());
    }

    /// Whether the run reads this file.
    pub fn is_read(&self, path: &Path) -> bool {
        self.reads.iter().any(|r| same_place(r, path))
    }

    /// Claim an output, `what` naming it for the user (`--gradebook`, `the quiz`): refused
    /// as bad input when it is one of the inputs or another output of the run.
    pub fn claim(&mut self, path: &Path, what: &str) -> Result<(), WriteError> {
        let p = shown(path);
        if let Some(input) = self.reads.iter().find(|r| same_place(r, path)) {
            return Err(Diagnostic::new(format!(
                "the output `{p}` ({what}) is the input `{}`: writing it would overwrite the input",
                shown(input)
            ))
            .help(format!("choose another name or folder for {what}"))
            .into());
        }
        if let Some((_, other)) = self.writes.iter().find(|(w, _)| same_place(w, path)) {
            return Err(Diagnostic::new(format!(
                "`{p}` would be written twice, as {other} and as {what}: one would overwrite the other"
            ))
            .help(format!("choose another name or folder for {what}"))
            .into());
        }
        self.writes.push((path.to_path_buf(), what.to_string()));
        Ok(())
    }
}

/// A name no other write of this process, nor another process, uses at the same moment.
fn unique() -> String {
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.subsec_nanos());
    format!(
        "{}-{}-{nanos}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    )
}

fn create_folder(dir: &Path) -> Result<(), WriteError> {
    if dir.as_os_str().is_empty() || dir.is_dir() {
        return Ok(());
    }
    if in_system_folder(dir) {
        return Err(WriteError::Io(format!(
            "cannot create the folder `{}`: mdof creates nothing in /dev or /proc",
            shown(dir)
        )));
    }
    std::fs::create_dir_all(dir).map_err(|e| {
        let why = if dir.exists() {
            "it exists and is not a folder".to_string()
        } else {
            describe_write(&e)
        };
        WriteError::Io(format!("cannot create the folder `{}`: {why}", shown(dir)))
    })
}

/// Write a whole file: into a temporary file beside it, then renamed over it (through a
/// symbolic link to the file it points at, keeping an existing file's permissions).
fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    if let Some(dir) = path.parent() {
        create_folder(dir)?;
    }
    let real = match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => {
            std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
        }
        _ => path.to_path_buf(),
    };
    if let Ok(m) = std::fs::metadata(&real) {
        if !m.is_file() {
            return Err(WriteError::Io(format!(
                "cannot write `{}`: it is {}",
                shown(path),
                file_type_name(&m)
            )));
        }
    }
    let name = real
        .file_name()
        .map_or_else(|| "output".into(), |n| n.to_string_lossy().into_owned());
    let tmp = real.with_file_name(format!(".{name}.{}.tmp", unique()));
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create_new(&tmp)?;
        f.write_all(bytes)?;
        f.flush()?;
        if let Ok(m) = std::fs::metadata(&real) {
            std::fs::set_permissions(&tmp, m.permissions())?;
        }
        std::fs::rename(&tmp, &real)
    })();
    result.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io(path, e)
    })
}

fn write(path: &Path, text: &str) -> Result<(), WriteError> {
    write_bytes(path, text.as_bytes())
}

/// Write an output to its target: a file whole, a device directly.
pub fn write_target(target: &Target, text: &str) -> Result<(), WriteError> {
    match target {
        Target::File(p) => write(p, text),
        Target::Device(p) => {
            let mut f = std::fs::OpenOptions::new()
                .append(true)
                .open(p)
                .map_err(|e| io(p, e))?;
            f.write_all(text.as_bytes())
                .and_then(|()| f.flush())
                .map_err(|e| io(p, e))
        }
    }
}

fn stem(path: &Path) -> String {
    path.file_stem()
        .map_or_else(|| "solution".into(), |s| s.to_string_lossy().into_owned())
}

/// The folder beside a Markdown file that holds its figures.
pub(crate) fn figure_dir(md: &Path) -> String {
    format!("{}-figures", stem(md))
}

fn write_rendered(path: &Path, rendered: &Rendered) -> Result<Vec<PathBuf>, WriteError> {
    let mut written = vec![path.to_path_buf()];
    write(path, &rendered.text)?;
    let folder = path
        .parent()
        .unwrap_or(Path::new(""))
        .join(figure_dir(path));
    for (name, svg) in &rendered.figures {
        let p = folder.join(format!("{name}.svg"));
        write(&p, svg)?;
        written.push(p);
    }
    Ok(written)
}

/// Write one problem's Markdown key to `target`, its figures into `<stem>-figures/` beside
/// it; to a device, the key as standard output has it (no figure files).
pub fn write_problem_markdown(
    target: &Target,
    doc: &document::Document,
    digits: usize,
) -> Result<Vec<PathBuf>, WriteError> {
    match target {
        Target::File(path) => write_rendered(
            path,
            &key::problem_markdown(doc, Some(&figure_dir(path)), digits),
        ),
        Target::Device(path) => {
            write_target(target, &key::problem_markdown(doc, None, digits).text)?;
            Ok(vec![path.clone()])
        }
    }
}

/// Write Markdown to `target`, its figures into `<stem>-figures/` beside it (none for a
/// device).
pub fn write_markdown(
    target: &Target,
    title: Option<(&str, Option<&str>)>,
    body: &[Block],
    digits: usize,
) -> Result<Vec<PathBuf>, WriteError> {
    match target {
        Target::File(path) => write_rendered(
            path,
            &key::markdown(title, body, Some(&figure_dir(path)), digits),
        ),
        Target::Device(path) => {
            write_target(target, &key::markdown(title, body, None, digits).text)?;
            Ok(vec![path.clone()])
        }
    }
}

/// A private temporary folder (mode 0700), removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new() -> std::io::Result<TempDir> {
        let base = std::env::temp_dir();
        let mut last = None;
        for _ in 0..16 {
            let dir = base.join(format!("mdof-{}", unique()));
            let mut builder = std::fs::DirBuilder::new();
            #[cfg(unix)]
            std::os::unix::fs::DirBuilderExt::mode(&mut builder, 0o700);
            match builder.create(&dir) {
                Ok(()) => return Ok(TempDir(dir)),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last = Some(e),
                Err(e) => return Err(e),
            }
        }
        Err(last.unwrap_or_else(|| std::io::Error::other("no free temporary name")))
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Whether pdflatex can be run.
pub(crate) fn have_pdflatex() -> bool {
    Command::new("pdflatex")
        .arg("--version")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// Compile a .tex file with pdflatex, when pdflatex is on the PATH, into the PDF beside
/// it. pdflatex runs in a private temporary folder on a copy named `key.tex` (so no file
/// name can be read as an option and concurrent runs never share auxiliary files), with
/// shell escape off and standard input closed; the PDF is then moved into place whole.
/// On failure the log is left beside the .tex. Returns the PDF, or None without pdflatex.
pub fn compile_pdf(tex: &Path) -> Result<Option<PathBuf>, WriteError> {
    if !have_pdflatex() {
        return Ok(None);
    }
    let text = std::fs::read(tex).map_err(|e| {
        WriteError::Io(format!("cannot read `{}`: {}", shown(tex), describe_io(&e)))
    })?;
    let dir = TempDir::new().map_err(|e| {
        WriteError::Io(format!(
            "cannot create a temporary folder in `{}` for pdflatex: {}",
            shown(&std::env::temp_dir()),
            describe_write(&e)
        ))
    })?;
    std::fs::write(dir.0.join("key.tex"), &text).map_err(|e| io(&dir.0.join("key.tex"), e))?;
    let out = Command::new("pdflatex")
        .current_dir(&dir.0)
        .env("SOURCE_DATE_EPOCH", "0")
        .env("FORCE_SOURCE_DATE", "1")
        .stdin(Stdio::null())
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
            "key.tex",
        ])
        .output()
        .map_err(|e| WriteError::Io(format!("cannot run pdflatex: {}", describe_io(&e))))?;
    let pdf = tex.with_extension("pdf");
    let log = tex.with_extension("log");
    if !out.status.success() {
        let text = String::from_utf8_lossy(&out.stdout);
        let first_error = text
            .lines()
            .find(|l| l.starts_with('!'))
            .unwrap_or("no error message");
        let kept = std::fs::read(dir.0.join("key.log"))
            .ok()
            .is_some_and(|l| write_bytes(&log, &l).is_ok());
        let see = if kept {
            format!(" (the log is `{}`)", shown(&log))
        } else {
            String::new()
        };
        return Err(WriteError::Io(format!(
            "pdflatex failed on `{}`: {}{see}",
            shown(tex),
            printable(first_error)
        )));
    }
    let bytes = std::fs::read(dir.0.join("key.pdf")).map_err(|e| {
        WriteError::Io(format!(
            "pdflatex wrote no PDF for `{}`: {}",
            shown(tex),
            describe_io(&e)
        ))
    })?;
    write_bytes(&pdf, &bytes)?;
    // the log of an earlier failure is stale now
    let _ = std::fs::remove_file(&log);
    Ok(Some(pdf))
}

/// The span of the value at `keys` (`["parameters", "k", "description"]`) in a TOML file.
fn value_span(source: &Source, keys: &[&str]) -> Option<std::ops::Range<usize>> {
    use toml::de::{DeTable, DeValue};
    let text = source.text.clone();
    let doc = DeTable::parse(&text).ok()?;
    let mut table = doc.get_ref();
    let (last, tables) = keys.split_last()?;
    for k in tables {
        match table.get(*k)?.get_ref() {
            DeValue::Table(t) => table = t,
            _ => return None,
        }
    }
    Some(table.get(*last)?.span())
}

/// Refuse text that a LaTeX key cannot show (see [`latex::unsupported`]): an error naming
/// the file, the key and the character.
fn check_latex_text(source: &Source, keys: &[&str], text: &str) -> Result<(), Diagnostic> {
    let Some(c) = latex::unsupported(text) else {
        return Ok(());
    };
    let key = keys.join(".");
    let what = match keys {
        [.., "description"] if keys.len() > 1 => format!("the description of `{}`", keys[1]),
        [k] => format!("the {k}"),
        _ => format!("`{key}`"),
    };
    let character = if c.is_control() {
        format!("the control character U+{:04X}", c as u32)
    } else {
        format!("{c} (U+{:04X})", c as u32)
    };
    let message = format!("{what} contains {character}, which the PDF fonts cannot show");
    let help = "write it in words or leave it out: LaTeX keys show ASCII, accented Latin letters, Greek letters and common symbols (README, \"Limits\")";
    let d = Diagnostic::new(message).help(help);
    Err(match value_span(source, keys) {
        Some(span) => {
            // point at the character itself when it is written as is
            let raw = &source.text[span.clone()];
            let start = span.start;
            let at = raw
                .find(c)
                .map_or(span, |i| start + i..start + i + c.len_utf8());
            d.at(source, at).key(key)
        }
        None if keys == ["title"] => Diagnostic::new(format!(
            "the file name, the title of this problem, contains {character}, which the PDF fonts cannot show"
        ))
        .in_file(source)
        .help("add a title = \"...\" line"),
        None => d.in_file(source).key(key),
    })
}

/// Check that every text of a problem that goes into its LaTeX key can be typeset: the
/// title, the description and the parameters' descriptions.
pub fn check_problem_latex(problem: &Problem) -> Result<(), Diagnostic> {
    let src = &problem.source;
    check_latex_text(src, &["title"], &problem.title)?;
    if let Some(d) = &problem.description {
        check_latex_text(src, &["description"], d)?;
    }
    for p in &problem.parameters {
        if let Some(d) = &p.description {
            check_latex_text(src, &["parameters", &p.name, "description"], d)?;
        }
    }
    Ok(())
}

/// Check the output base of a sheet (`base.md`, `base.tex`, ... are written beside it): not
/// a folder, a device or a place in /dev or /proc.
fn check_sheet_base(base: &Path) -> Result<(), WriteError> {
    let p = shown(base);
    let example =
        "e.g. -o solutions/tutorial-2 (writes solutions/tutorial-2.md, .tex, .html, .pdf)";
    if base.as_os_str().is_empty() || base.file_name().is_none() {
        return Err(Diagnostic::new(format!("`{p}` is not a name for the keys"))
            .help(example)
            .into());
    }
    if let Ok(m) = std::fs::metadata(base) {
        if m.is_dir() {
            return Err(Diagnostic::new(format!(
                "`{p}` is a folder: for one sheet, -o is the path of its keys without an extension"
            ))
            .help(format!("{example}; or use --all -o {p}"))
            .into());
        }
        if !m.is_file() {
            return Err(Diagnostic::new(format!(
                "`{p}` is {}: a sheet's keys are several files named after -o",
                file_type_name(&m)
            ))
            .help(example)
            .into());
        }
    }
    if in_system_folder(base) {
        return Err(Diagnostic::new(format!(
            "`{p}` is in /dev or /proc, where mdof creates nothing"
        ))
        .help(example)
        .into());
    }
    Ok(())
}

/// Write the answer keys of a sheet at `base` (`base.md`, `base.tex`, `base.html`,
/// `base.pdf` for the answers, `base-questions.*` for the questions, figures in
/// `base-figures/`).
pub fn write_sheet(
    sheet: &Sheet,
    base: &Path,
    digits: usize,
    pdf: bool,
) -> Result<Vec<PathBuf>, WriteError> {
    check_sheet(sheet, base)?;
    let mut docs = Vec::new();
    for (i, path) in sheet.problems.iter().enumerate() {
        let problem = sheet_problem(sheet, path)?;
        let analysis = analyse(problem).map_err(Diagnostic::from)?;
        docs.push(document::build(&analysis, &sheet_context(i)));
    }
    write_sheet_documents(sheet, &sheet.title, base, &docs, digits, pdf)
}

/// Check a sheet's output base and its title and course as LaTeX text.
pub fn check_sheet(sheet: &Sheet, base: &Path) -> Result<(), WriteError> {
    check_sheet_base(base)?;
    let mut plan = Plan::reading(
        std::iter::once(Path::new(&sheet.source.path))
            .chain(sheet.problems.iter().map(PathBuf::as_path)),
    );
    let name = base
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    for stem in [name.clone(), format!("{name}-questions")] {
        for ext in ["md", "tex", "html", "pdf"] {
            plan.claim(
                &base.with_file_name(format!("{stem}.{ext}")),
                "a key of the sheet",
            )?;
        }
    }
    check_latex_text(&sheet.source, &["title"], &sheet.title)?;
    if let Some(c) = &sheet.course {
        check_latex_text(&sheet.source, &["course"], c)?;
    }
    Ok(())
}

/// A problem of a sheet, loaded, with what the sheet shows of every problem, checked as
/// LaTeX text.
pub fn sheet_problem(sheet: &Sheet, path: &Path) -> Result<Problem, WriteError> {
    let mut problem = Problem::load(&path.to_string_lossy())?;
    show_on_sheet(sheet, &mut problem);
    check_problem_latex(&problem)?;
    Ok(problem)
}

/// What the sheet shows of every problem, added to what the problem shows.
pub fn show_on_sheet(sheet: &Sheet, problem: &mut Problem) {
    for s in &sheet.show {
        if !problem.options.show.contains(s) {
            problem.options.show.push(*s);
        }
    }
}

/// How the `i`-th problem of a sheet is laid out: its headings one level down, its figures
/// named after it.
pub fn sheet_context(i: usize) -> Context {
    Context {
        level: 2,
        figure_prefix: format!("problem-{}", i + 1),
    }
}

/// Write the documents of a sheet's problems (built with `sheet_context`) under `title` at
/// `base`, as `write_sheet` does.
pub fn write_sheet_documents(
    sheet: &Sheet,
    title: &str,
    base: &Path,
    docs: &[Document],
    digits: usize,
    pdf: bool,
) -> Result<Vec<PathBuf>, WriteError> {
    let context = sheet_context;
    let docs: Vec<(usize, &Document)> = docs.iter().enumerate().collect();
    let inputs: Vec<&Path> = std::iter::once(Path::new(&sheet.source.path))
        .chain(sheet.problems.iter().map(PathBuf::as_path))
        .collect();
    let mut written = Vec::new();
    let kinds: &[(bool, &str)] = match sheet.mode {
        SheetMode::Questions => &[(false, "-questions")],
        SheetMode::Answers => &[(true, "")],
        SheetMode::Both => &[(false, "-questions"), (true, "")],
    };
    let name = stem(base);
    for &(answers, suffix) in kinds {
        let mut body = Vec::new();
        for (i, doc) in &docs {
            let mut blocks = doc.blocks(answers, &context(*i));
            if let Some(Block::Heading(_, t)) = blocks.first_mut() {
                *t = format!("Problem {}: {t}", i + 1);
            }
            body.extend(blocks);
        }
        let title = if answers {
            format!("{title} — answers")
        } else {
            title.to_string()
        };
        let file = base.with_file_name(format!("{name}{suffix}"));
        let md = file.with_extension("md");
        let tex = file.with_extension("tex");
        let html = file.with_extension("html");
        for out in [&md, &tex, &html, &file.with_extension("pdf")] {
            output_target(out, &inputs)?;
        }
        written.extend(write_markdown(
            &Target::File(md),
            Some((&title, sheet.course.as_deref())),
            &body,
            digits,
        )?);
        write(
            &tex,
            &key::latex(&title, sheet.course.as_deref(), &body, digits),
        )?;
        written.push(tex.clone());
        write(
            &html,
            &key::html(&title, sheet.course.as_deref(), &body, digits),
        )?;
        written.push(html);
        if pdf {
            if let Some(p) = compile_pdf(&tex)? {
                written.push(p);
            }
        }
    }
    Ok(written)
}
