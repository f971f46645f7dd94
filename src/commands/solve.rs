//! `mdof solve`: a problem file solved and its worked solution rendered in a format, to
//! standard output or a file, and for a model given by Matrix Market files its computed
//! modes as a Matrix Market array.

use super::{emit, output_target};
use crate::{CommandError, Outcome};
use mdof_algebra::stopwatch;
use mdof_analysis::{analyse, Analysis};
use mdof_input::diagnostic::Diagnostic;
use mdof_input::Problem;
use mdof_report::document::{self, Document};
use mdof_report::json;
use mdof_report::keys::files::{self, Target};
use mdof_report::keys::key;
use mdof_report::render::text::Text;
use mdof_report::steps::Context;
use std::path::PathBuf;

/// The formats of a worked solution.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum SolveFormat {
    /// Plain text.
    Text,
    /// The JSON document `mdof.solution/2`.
    Json,
    /// Markdown (its figures beside the file written).
    Md,
    /// Standalone LaTeX.
    Tex,
    /// One self-contained HTML page.
    Html,
}

/// The options of `mdof solve`.
#[derive(Clone, Debug)]
pub struct SolveOptions {
    /// The problem file (TOML).
    pub file: PathBuf,
    /// The format.
    pub format: SolveFormat,
    /// The file to write instead of standard output.
    pub output: Option<PathBuf>,
    /// Significant figures (None: 6 for text, 4 for Markdown, LaTeX and HTML).
    pub digits: Option<usize>,
    /// For a model given by Matrix Market files: the file for its computed modes.
    pub modes_out: Option<PathBuf>,
}

/// Solve a problem file and render its worked solution; the problem's warnings come back
/// in `Outcome::warnings`.
pub fn solve(options: &SolveOptions) -> Result<Outcome, CommandError> {
    let input = options.file.as_path();
    let modes_target = output_target(options.modes_out.as_deref(), input)?;
    let target = output_target(options.output.as_deref(), input)?;
    let problem = stopwatch::time("read the problem", || {
        Problem::load(&input.to_string_lossy())
    })?;
    claim_outputs(&problem, options)?;
    if options.format == SolveFormat::Tex {
        files::check_problem_latex(&problem)?;
    }
    let analysis = stopwatch::time("analyse", || analyse(problem)).map_err(Diagnostic::from)?;
    if let Some(t) = &modes_target {
        write_modes(&analysis, t)?;
    }
    // the JSON reads only the document's notes: it is built only for the other formats
    let doc = (options.format != SolveFormat::Json).then(|| {
        stopwatch::time("build the document", || {
            document::build(&analysis, &Context::default())
        })
    });
    let mut outcome = stopwatch::time("render and write", || {
        render(doc.as_ref(), &analysis, options, target.as_ref())
    })?;
    if let Some(t) = modes_target {
        outcome.written.insert(0, t.path().to_path_buf());
    }
    // the warnings (a bare number read as SI) after the solution, never in the document
    let p = analysis.problem();
    outcome.warnings = p.warnings.iter().map(|w| w.render(&p.source)).collect();
    Ok(outcome)
}

/// The outputs against every file the problem reads (the problem file, its Matrix Market
/// files) and against each other.
fn claim_outputs(problem: &Problem, options: &SolveOptions) -> Result<(), CommandError> {
    let mut plan = files::Plan::reading([options.file.as_path()]);
    if let mdof_input::schema::System::MatrixFiles(m) = &problem.system {
        for f in [Some(&m.mass), Some(&m.stiffness), m.damping.as_ref()]
            .into_iter()
            .flatten()
        {
            plan.read(&f.resolved);
        }
    }
    let named = [
        (options.modes_out.as_deref(), "--modes-out"),
        (options.output.as_deref(), "-o"),
    ];
    for (path, what) in named {
        if let Some(path) = path.filter(|p| !is_device(p)) {
            plan.claim(path, what)?;
        }
    }
    Ok(())
}

/// An existing device or pipe (`/dev/stdout`): written directly, never a file of the run.
fn is_device(path: &std::path::Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir())
}

/// `--modes-out`: the computed modes of a model given by files, as a Matrix Market array.
fn write_modes(analysis: &Analysis, target: &Target) -> Result<(), CommandError> {
    let Some(large) = analysis.sparse() else {
        return Err(
            Diagnostic::new("--modes-out is for models given by Matrix Market files")
                .in_file(&analysis.problem().source)
                .help("the modes of this problem are in the JSON (`--format json`, key mode_shapes.modes)")
                .into(),
        );
    };
    let modes = &large.all_modes;
    let comment = format!(
        "the {} lowest modes of {} (column r: mode r, scaled as the solution says), from mdof",
        modes.ncols(),
        analysis.problem().source.path
    );
    let text = mdof_input::matrix_market::array_text(
        modes.nrows(),
        modes.ncols(),
        |i, j| modes[(i, j)],
        &comment,
    );
    Ok(files::write_target(target, &text)?)
}

/// Render a solved problem in its format (`doc` is its document, None for the JSON), and
/// write it or hand it back for printing.
fn render(
    doc: Option<&Document>,
    analysis: &Analysis,
    options: &SolveOptions,
    target: Option<&Target>,
) -> Result<Outcome, CommandError> {
    let key_digits = options.digits.unwrap_or(4);
    let Some(doc) = doc else {
        return emit(json::render_alone(analysis), target);
    };
    let rendered = match options.format {
        SolveFormat::Text => Text {
            digits: options.digits.unwrap_or(6),
        }
        .render(&doc.blocks(true, &Context::default())),
        SolveFormat::Json => json::render(analysis, doc),
        SolveFormat::Tex => key::problem_latex(doc, key_digits),
        SolveFormat::Html => key::problem_html(doc, key_digits),
        SolveFormat::Md => match target {
            Some(t) => {
                let written = files::write_problem_markdown(t, doc, key_digits)?;
                return Ok(Outcome::wrote(written));
            }
            // without a file there is nowhere to put the figures
            None => key::problem_markdown(doc, None, key_digits).text,
        },
    };
    emit(rendered, target)
}
