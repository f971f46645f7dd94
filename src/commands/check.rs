//! `mdof check`: one answer file marked against its problem (or the variant it names),
//! rendered as text, Markdown or JSON; or a folder of them marked into a gradebook,
//! feedback sheets and a class summary.

use super::{emit, output_target};
use crate::{CommandError, Outcome, Status};
use mdof_analysis::analyse;
use mdof_check::answers::AnswerFile;
use mdof_check::batch::{self, FolderOptions};
use mdof_input::diagnostic::{printable, Diagnostic};
use std::path::PathBuf;

/// The formats of one answer file's feedback.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum CheckFormat {
    /// Plain text.
    Text,
    /// Markdown.
    Md,
    /// The JSON document `mdof.check/2`.
    Json,
}

/// The options of `mdof check`.
#[derive(Clone, Debug)]
pub struct CheckOptions {
    /// The answer file (TOML), or a folder of answer files for batch marking.
    pub answers: PathBuf,
    /// The problem file, or the folder of its variants (None: the answer file's `problem`).
    pub problem: Option<PathBuf>,
    /// The format of one answer file's feedback.
    pub format: CheckFormat,
    /// The relative tolerance of numeric answers (None: the problem's `[marking]`).
    pub tolerance: Option<f64>,
    /// One answer file: the file to write instead of standard output.
    pub output: Option<PathBuf>,
    /// Batch marking: where to write the gradebook (CSV).
    pub gradebook: Option<PathBuf>,
    /// Batch marking: the folder for one Markdown feedback sheet per student.
    pub feedback_dir: Option<PathBuf>,
    /// Batch marking: the time budget per answer file, in seconds.
    pub time_limit: u64,
}

/// Mark an answer file, or every answer file of a folder. The status says whether every
/// answer was correct (one file) or every file could be marked (a folder).
pub fn check(options: &CheckOptions) -> Result<Outcome, CommandError> {
    if options.answers.is_dir() {
        folder(options)
    } else if options.gradebook.is_some() || options.feedback_dir.is_some() {
        Err(CommandError::Usage {
            message: format!(
                "`{}` is not a folder: --gradebook and --feedback-dir are for batch marking",
                printable(&options.answers.to_string_lossy())
            ),
            help: "name the folder of answer files, e.g. mdof check --problem P answers/ --gradebook marks.csv".into(),
        })
    } else {
        one(options)
    }
}

/// One answer file.
fn one(options: &CheckOptions) -> Result<Outcome, CommandError> {
    let target = output_target(options.output.as_deref(), &options.answers)?;
    let file = AnswerFile::load(&options.answers.to_string_lossy())?;
    let problem = batch::problem_of(&file, options.problem.as_deref())?;
    if let Some(out) = options.output.as_deref().filter(|_| target.is_some()) {
        let reads = [options.answers.as_path(), problem.source.path.as_ref()];
        mdof_report::keys::files::Plan::reading(reads).claim(out, "-o")?;
    }
    let analysis = analyse(problem).map_err(Diagnostic::from)?;
    let analysis = mdof_check::markable(analysis).map_err(CommandError::Unmarkable)?;
    let report = mdof_check::check(&analysis, &file, options.tolerance);
    let rendered = match options.format {
        CheckFormat::Text => mdof_check::render::text(&report),
        CheckFormat::Md => mdof_check::render::markdown(&report),
        CheckFormat::Json => mdof_check::render::json(&report),
    };
    let mut outcome = emit(rendered, target.as_ref())?;
    outcome.status = if report.all_correct() {
        Status::AllCorrect
    } else {
        Status::SomeWrong
    };
    Ok(outcome)
}

/// A folder of answer files.
fn folder(options: &CheckOptions) -> Result<Outcome, CommandError> {
    let Some(problem) = &options.problem else {
        return Err(CommandError::Usage {
            message: "batch marking needs the problem".into(),
            help: "mdof check --problem PROBLEM.toml FOLDER --gradebook marks.csv --feedback-dir out/ (or --problem VARIANTS-FOLDER when each answer names its variant)".into(),
        });
    };
    let folder = FolderOptions {
        tolerance: options.tolerance,
        seconds: options.time_limit,
        gradebook: options.gradebook.as_deref(),
        feedback_dir: options.feedback_dir.as_deref(),
    };
    let marks = batch::mark_folder(problem, &options.answers, &folder)?;
    let status = if marks.all_marked() {
        Status::AllMarked
    } else {
        Status::SomeUnmarked
    };
    Ok(Outcome {
        stdout: marks.summary,
        written: marks.written,
        warnings: String::new(),
        status,
    })
}
