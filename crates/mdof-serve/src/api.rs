//! The work behind the endpoints, run on a worker: marking an answer file against a served
//! problem (`mdof check`), and solving a posted problem file (`mdof solve`), each under the
//! wall-clock budget as well as the exact layer's work budgets.

use super::problems::{analyse_within, matrix_files, plausible, Library, NameError};
use super::reply::Failure;
use mdof_algebra::budget::{self, Budget};
use mdof_analysis::Analysis;
use mdof_check::answers::{AnswerFile, ANSWER_FILE};
use mdof_check::{check, Report};
use mdof_input::diagnostic::{printable, Diagnostic, Source, PROBLEM_FILE};
use mdof_input::Problem;
use mdof_report::document;
use mdof_report::steps::Context;
use std::time::{Duration, Instant};

/// The name a posted answer file gives a posted problem, for messages.
const ANSWERS_NAME: &str = "answers.toml";
/// The name a posted problem file has in messages.
const PROBLEM_NAME: &str = "problem.toml";

/// Which problem an answer file is marked against.
pub(crate) enum Against<'a> {
    /// The answer file's own `problem`, a served problem's name (`/api/check`).
    Named,
    /// The problem of the page it was posted on; its `problem`, if any, is not read.
    Page(&'a str),
}

/// An answer file's text marked against a served problem within `wall`.
pub(crate) fn mark(
    library: &Library,
    text: Vec<u8>,
    against: Against,
    wall: Duration,
) -> Result<Report, Failure> {
    let started = Instant::now();
    let text = super::forgiving::normalise_bytes(text);
    let source =
        Source::from_bytes(ANSWERS_NAME, text, ANSWER_FILE).map_err(|d| Failure::input(&d))?;
    let whole = source.text.lines().any(|l| l.trim() == "[answers]");
    let file = match against {
        // a page's form holds the [answers] table, its header line optional
        Against::Page(_) if !whole => AnswerFile::parse_answers(source),
        _ => AnswerFile::parse(source),
    }
    .map_err(|d| Failure::input(&d))?;
    if let Some((id, span)) = &file.variant {
        return Err(Failure::input(
            &Diagnostic::new(format!(
                "this answer file answers variant `{}`; the server marks the problems of its folder",
                printable(id)
            ))
            .at(&file.source, span.clone())
            .key("variant")
            .help("mark a variant's answer with `mdof check FILE --problem DIR`, DIR the folder mdof variants wrote"),
        ));
    }
    let name = match against {
        Against::Page(name) => name.to_string(),
        Against::Named => problem_name(&file)?,
    };
    let loaded = library.load(&name)?;
    let analysis = loaded.analysis(wall)?;
    let Some(lumped) = analysis.lumped() else {
        return Err(Failure::input(&Diagnostic::new(format!(
            "`{name}` is a model given by Matrix Market files: it has numbers only, no exact answers to mark"
        ))));
    };
    let left = wall.saturating_sub(started.elapsed());
    budget::run(Budget::work(u64::MAX).within(left), || {
        check(lumped, &file, None)
    })
    .map_err(|_| {
        Failure::over_budget(
            &Diagnostic::new("marking this answer file exceeded the time budget"),
            wall,
        )
    })
}

/// The served problem an answer file names: its `problem`, a name of the folder (with or
/// without `.toml`); a path is refused.
fn problem_name(file: &AnswerFile) -> Result<String, Failure> {
    let Some((written, span)) = &file.problem else {
        return Err(Failure::input(
            &Diagnostic::new("this answer file does not name its problem")
                .in_file(&file.source)
                .key("problem")
                .help("add `problem = \"NAME\"`, NAME a problem of the server (GET / lists them)"),
        ));
    };
    let name = written.strip_suffix(".toml").unwrap_or(written);
    if !plausible(name) {
        let mut f = Failure::name(NameError::Refused, written);
        let (line, column) = file.source.line_col(span.start);
        f.line = Some(line);
        f.column = Some(column);
        f.key = Some("problem".into());
        return Err(f);
    }
    Ok(name.to_string())
}

/// A posted problem file's text solved within `wall`.
pub(crate) fn solve(text: Vec<u8>, wall: Duration) -> Result<Analysis, Failure> {
    let source =
        Source::from_bytes(PROBLEM_NAME, text, PROBLEM_FILE).map_err(|d| Failure::input(&d))?;
    // a posted problem may not make the server read a file
    if let Some((_, span)) = matrix_files(&source).into_iter().next() {
        return Err(Failure::input(
            &Diagnostic::new("a problem posted to the server cannot name Matrix Market files")
                .at(&source, span)
                .key("matrices")
                .help("give the matrices in the file (mass = [[...]]), or solve a model given by files with `mdof solve`"),
        ));
    }
    let problem = Problem::parse(source).map_err(|d| Failure::input(&d))?;
    analyse_within(problem, wall)
}

/// The `mdof.solution/2` JSON of an analysis, as `mdof solve --format json` writes it.
pub(crate) fn solution_json(a: &Analysis) -> String {
    mdof_report::json::render(a, &document::build(a, &Context::default()))
}
