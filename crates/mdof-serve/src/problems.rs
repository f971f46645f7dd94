//! The problems a server offers: the `.toml` files of its folder, found by listing the
//! folder, never by joining a requested name into a path, so that nothing outside the
//! folder is read. Each problem is parsed and analysed once per version of its text and
//! kept; a problem that names Matrix Market files may name only files inside the folder.

use super::reply::Failure;
use super::Options;
use mdof_algebra::budget::{self, Budget, Limit};
use mdof_analysis::{analyse, Analysis};
use mdof_input::diagnostic::{printable, Diagnostic, Source, PROBLEM_FILE};
use mdof_input::Problem;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Instant;
use toml::de::{DeTable, DeValue};

/// The folder of problem files and what has been read from it.
pub(crate) struct Library {
    dir: PathBuf,
    /// The folder itself, resolved, to tell whether a file it names is inside it.
    real: PathBuf,
    /// A course's problems, by name (the file stem), instead of the folder's listing.
    fixed: Option<Vec<(String, PathBuf)>>,
    kept: Mutex<HashMap<String, Arc<Loaded>>>,
}

/// A problem file as read: its text, the problem, and its analysis once computed.
pub(crate) struct Loaded {
    /// The file stem, the problem's name on the server.
    pub(crate) name: String,
    pub(crate) text: Arc<str>,
    pub(crate) problem: Result<Problem, Diagnostic>,
    analysis: Mutex<Option<Arc<Analysis>>>,
}

/// Why a requested name is not a problem of the folder.
#[derive(Debug, PartialEq, Eq)]
pub(crate) enum NameError {
    /// It has a `/`, `\`, `..`, a NUL or another character no file stem of the folder may
    /// have: it tries to leave the folder.
    Refused,
    /// It is not the stem of a problem file of the folder.
    Unknown,
}

/// Whether `name` could be a file stem of the folder at all: not empty, no path separator,
/// no `..`, no control character, not hidden.
pub(crate) fn plausible(name: &str) -> bool {
    !name.is_empty()
        && !name.starts_with('.')
        && !name.contains("..")
        && !name
            .chars()
            .any(|c| c == '/' || c == '\\' || c.is_control())
}

impl Library {
    /// The library of a folder, which must be readable.
    pub(crate) fn open(dir: &Path) -> Result<Library, String> {
        let real = std::fs::canonicalize(dir).map_err(|e| {
            format!(
                "cannot read the problems folder `{}`: {}",
                printable(&dir.display().to_string()),
                mdof_input::diagnostic::describe_io(&e)
            )
        })?;
        if !real.is_dir() {
            return Err(format!(
                "`{}` is not a folder: --problems names the folder of problem files",
                printable(&dir.display().to_string())
            ));
        }
        Ok(Library {
            dir: dir.to_path_buf(),
            real,
            fixed: None,
            kept: Mutex::new(HashMap::new()),
        })
    }

    /// The library of a course's problems (`dir` the course file's folder): the names
    /// are the course's, each problem's Matrix Market files must be in its own folder.
    pub(crate) fn of(dir: &Path, problems: Vec<(String, PathBuf)>) -> Result<Library, String> {
        let mut library = Library::open(dir)?;
        library.fixed = Some(problems);
        Ok(library)
    }

    /// The folder as given.
    pub(crate) fn dir(&self) -> &Path {
        &self.dir
    }

    /// The names of the problems (the stems of the folder's regular `.toml` files; links
    /// are not followed), sorted, with their paths as the listing gave them.
    pub(crate) fn list(&self) -> std::io::Result<Vec<(String, PathBuf)>> {
        if let Some(fixed) = &self.fixed {
            return Ok(fixed.clone());
        }
        let mut out = Vec::new();
        for entry in std::fs::read_dir(&self.dir)? {
            let Ok(entry) = entry else { continue };
            if !entry.file_type().is_ok_and(|t| t.is_file()) {
                continue;
            }
            let path = entry.path();
            if path.extension().is_none_or(|x| x != "toml") {
                continue;
            }
            let Some(stem) = path.file_stem().and_then(|s| s.to_str()) else {
                continue;
            };
            if plausible(stem) {
                out.push((stem.to_string(), path));
            }
        }
        out.sort();
        Ok(out)
    }

    /// The path of the problem called `name`, found in the listing.
    pub(crate) fn find(&self, name: &str) -> Result<PathBuf, NameError> {
        if !plausible(name) {
            return Err(NameError::Refused);
        }
        let listed = self.list().map_err(|_| NameError::Unknown)?;
        listed
            .into_iter()
            .find(|(stem, _)| stem == name)
            .map(|(_, path)| path)
            .ok_or(NameError::Unknown)
    }

    /// The problem called `name`, read (again only when its text has changed).
    pub(crate) fn load(&self, name: &str) -> Result<Arc<Loaded>, Failure> {
        let path = self.find(name).map_err(|e| Failure::name(e, name))?;
        let shown = path.to_string_lossy().into_owned();
        let source = Source::read(&shown, PROBLEM_FILE).map_err(|d| {
            Failure::internal(format!(
                "the problem `{}` cannot be read: {}",
                printable(name),
                d.message
            ))
        })?;
        let mut kept = self.kept.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(loaded) = kept.get(name) {
            if loaded.text == source.text {
                return Ok(Arc::clone(loaded));
            }
        }
        drop(kept);
        let text = source.text.clone();
        let problem = self
            .files_inside(&source, &path)
            .and_then(|()| Problem::parse(source));
        let loaded = Arc::new(Loaded {
            name: name.to_string(),
            text,
            problem,
            analysis: Mutex::new(None),
        });
        kept = self.kept.lock().unwrap_or_else(|p| p.into_inner());
        kept.insert(name.to_string(), Arc::clone(&loaded));
        Ok(loaded)
    }

    /// Refuse a problem whose `[matrices]` names a file outside the folder (before the
    /// problem is parsed, which reads them).
    fn files_inside(&self, source: &Source, path: &Path) -> Result<(), Diagnostic> {
        let folder = match &self.fixed {
            Some(_) => path
                .parent()
                .and_then(|p| std::fs::canonicalize(p).ok())
                .unwrap_or_else(|| self.real.clone()),
            None => self.real.clone(),
        };
        for (file, span) in matrix_files(source) {
            let inside = std::fs::canonicalize(folder.join(&file))
                .is_ok_and(|real| real.starts_with(&folder));
            if !inside {
                return Err(Diagnostic::new(format!(
                    "the matrix file `{}` is not in the problems folder",
                    printable(&file)
                ))
                .at(source, span)
                .help("mdof serve reads nothing outside its problems folder: put the Matrix Market files in it"));
            }
        }
        Ok(())
    }
}

impl Loaded {
    /// The problem, or a 500 reply naming what is wrong with the lecturer's file.
    pub(crate) fn problem(&self) -> Result<&Problem, Failure> {
        self.problem.as_ref().map_err(|d| {
            let at = d
                .location()
                .map_or(String::new(), |(l, c)| format!(" (line {l}, column {c})"));
            Failure::internal(format!(
                "the problem file `{}.toml` does not load: {}{at}",
                printable(&self.name),
                d.message
            ))
        })
    }

    /// The analysis, computed under the wall-clock budget on first use. One that finished
    /// within the budget was not cut by it and is kept (the work budgets cut the same
    /// work every time); one that took longer is not kept, so a busy moment does not
    /// leave a degraded key behind.
    pub(crate) fn analysis(&self, options: &Options) -> Result<Arc<Analysis>, Failure> {
        let wall = options.budget;
        if let Some(a) = self
            .analysis
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .as_ref()
        {
            return Ok(Arc::clone(a));
        }
        let problem = self.problem()?.clone();
        let started = Instant::now();
        let analysis = Arc::new(analyse_within(problem, options, started).map_err(|e| {
            if e.status == 400 {
                // the lecturer's file: not the client's fault
                Failure::internal(format!(
                    "the problem `{}` cannot be analysed: {}",
                    printable(&self.name),
                    e.error
                ))
            } else {
                e
            }
        })?);
        if started.elapsed() < wall {
            *self.analysis.lock().unwrap_or_else(|p| p.into_inner()) = Some(Arc::clone(&analysis));
        }
        Ok(analysis)
    }
}

/// Analyse under what is left of a request's budget (from `started`) and its memory share:
/// the exact stages still running at the deadline are cut as their work budgets would cut
/// them (the solution says so); work that cannot be left out is refused (422).
pub(crate) fn analyse_within(
    problem: Problem,
    options: &Options,
    started: Instant,
) -> Result<Analysis, Failure> {
    let wall = options.budget;
    let left = wall.saturating_sub(started.elapsed());
    let share = Budget::work(u64::MAX).within(left).memory(options.memory);
    match budget::run(share, || analyse(problem)) {
        Ok(Ok(a)) => Ok(a),
        // the request's deadline, not the analysis's own budget, stopped it
        Ok(Err(e)) if e.over_budget() && started.elapsed() >= wall => {
            Err(super::api::over(options, "the analysis", Limit::Time))
        }
        Ok(Err(e)) => {
            let too_large = e.over_budget();
            let d = Diagnostic::from(e);
            Err(if too_large {
                Failure::over_budget(&d, wall)
            } else {
                Failure::input(&d)
            })
        }
        Err(e) => Err(super::api::over(options, "the analysis", e.limit)),
    }
}

/// The files a problem's `[matrices]` names (`mass = { file = "M.mtx" }`), with the span of
/// each name, in the order of the file. A text that is not TOML names none (its parse
/// reports the error).
pub(crate) fn matrix_files(source: &Source) -> Vec<(String, std::ops::Range<usize>)> {
    let Ok(doc) = DeTable::parse(&source.text) else {
        return Vec::new();
    };
    let Some(matrices) = doc.get_ref().get("matrices") else {
        return Vec::new();
    };
    let DeValue::Table(t) = matrices.get_ref() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (_, v) in t.iter() {
        if let DeValue::Table(entry) = v.get_ref() {
            if let Some(f) = entry.get("file") {
                let name = match f.get_ref() {
                    DeValue::String(s) => s.to_string(),
                    _ => String::new(),
                };
                out.push((name, f.span()));
            }
        }
    }
    out.sort_by_key(|(_, span)| span.start);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_that_leave_the_folder_are_refused() {
        for bad in [
            "", "..", "../x", "a/b", "a\\b", "x\0", ".hidden", "a..b", "\n",
        ] {
            assert!(!plausible(bad), "{bad:?}");
        }
        for good in ["three-sledges", "a.b", "x_1", "Ä"] {
            assert!(plausible(good), "{good:?}");
        }
    }

    #[test]
    fn matrix_files_are_found_in_either_form() {
        let s = Source::new(
            "p.toml",
            "[matrices]\nmass = { file = \"/etc/passwd\" }\nstiffness = { factor = \"k\", entries = [[1]] }\n[matrices.damping]\nfile = \"C.mtx\"\n",
        );
        let files: Vec<String> = matrix_files(&s).into_iter().map(|(f, _)| f).collect();
        assert_eq!(files, ["/etc/passwd", "C.mtx"]);
        let inline = Source::new("p.toml", "[matrices]\nmass = [[1]]\n");
        assert!(matrix_files(&inline).is_empty());
    }
}
