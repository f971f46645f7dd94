//! The `mdof` command: parse arguments, call the library, print.

use clap::{Parser, Subcommand, ValueEnum};
use mdof_analysis::analyse;
use mdof_check::answers::AnswerFile;
use mdof_input::diagnostic::{describe_io, printable, Diagnostic};
use mdof_input::sheet::Sheet;
use mdof_input::Problem;
use mdof_report::keys::files::{self, Target, WriteError};
use mdof_report::keys::key;
use mdof_report::render::text::Text;
use mdof_report::steps::Context;
use mdof_report::{document, json};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "mdof",
    version,
    about = "Exact and numeric vibration analysis of multi-degree-of-freedom systems"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Derive the equations of motion, frequency equation, natural frequencies and mode shapes of a problem file.
    Solve {
        /// The problem file (TOML).
        file: String,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
        /// Write to this file instead of standard output (Markdown figures go beside it).
        #[arg(short, long)]
        output: Option<String>,
        /// Significant figures of numbers (default: 6 for text, 4 for Markdown, LaTeX and
        /// HTML).
        #[arg(long, value_parser = clap::value_parser!(u8).range(1..=17))]
        digits: Option<u8>,
        /// For a model given by Matrix Market files: write every computed mode at every
        /// coordinate to this Matrix Market array file (one column per mode).
        #[arg(long, value_name = "FILE")]
        modes_out: Option<String>,
    },
    /// Write a tutorial sheet's question sheet and answer key (.md, .tex, .html, .pdf, figures).
    Sheet {
        /// The sheet file (TOML); omit with --all.
        file: Option<String>,
        /// Every sheet in problems/sheets/.
        #[arg(long, conflicts_with = "file")]
        all: bool,
        /// Output path without extension (one sheet), or folder (--all).
        #[arg(short, long)]
        output: String,
        /// Significant figures of numbers.
        #[arg(long, default_value_t = 4, value_parser = clap::value_parser!(u8).range(1..=17))]
        digits: u8,
        /// Do not run pdflatex.
        #[arg(long)]
        no_pdf: bool,
    },
    /// Write N distinct variants of a problem with [variants]: problem files, question sheets, answer keys, variants.csv and optionally a Moodle quiz.
    Variants {
        /// The problem file (TOML) with a [variants] section.
        file: String,
        /// How many variants.
        #[arg(long, value_parser = clap::value_parser!(u16).range(1..=999))]
        count: u16,
        /// The seed of the random choice: the same seed gives the same variants.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// The folder for the variants.
        #[arg(short, long)]
        output: String,
        /// Also write a Moodle XML quiz (one Cloze question per variant) to this file.
        #[arg(long)]
        moodle: Option<String>,
        /// The tolerance of a quiz answer, in percent of the exact value.
        #[arg(long, default_value_t = 1.0)]
        tolerance: f64,
        /// Significant figures of numbers.
        #[arg(long, default_value_t = 4, value_parser = clap::value_parser!(u8).range(1..=17))]
        digits: u8,
        /// Do not run pdflatex.
        #[arg(long)]
        no_pdf: bool,
    },
    /// Check a student's answer file (or a folder of them) against a problem: marks, feedback and diagnoses.
    Check {
        /// The answer file (TOML), or a folder of answer files for batch marking.
        answers: String,
        /// The problem file (default: the answer file's `problem`, relative to it).
        #[arg(long)]
        problem: Option<String>,
        /// Output format of one answer file.
        #[arg(long, value_enum, default_value_t = CheckFormat::Text)]
        format: CheckFormat,
        /// Relative tolerance of numeric answers (default: the problem's [marking], else 0.005).
        #[arg(long, value_parser = tolerance)]
        tolerance: Option<f64>,
        /// Write to this file instead of standard output (one answer file).
        #[arg(short, long)]
        output: Option<String>,
        /// Batch marking: write the gradebook (CSV) here.
        #[arg(long)]
        gradebook: Option<String>,
        /// Batch marking: write one Markdown feedback sheet per student into this folder.
        #[arg(long)]
        feedback_dir: Option<String>,
        /// Batch marking: the time budget per answer file, in seconds.
        #[arg(long, default_value_t = mdof_check::batch::DEFAULT_SECONDS, value_parser = clap::value_parser!(u64).range(1..=3600))]
        time_limit: u64,
    },
    /// Serve the problems of a folder as course pages that check a student's answers, and a JSON API (README.md, `mdof serve`).
    Serve {
        /// The folder of problem files.
        #[arg(long, default_value = "problems")]
        problems: String,
        /// The address to listen on (port 0: any free port).
        #[arg(long, default_value = "127.0.0.1:8080")]
        addr: std::net::SocketAddr,
        /// Serve each problem's answer key at /problems/NAME/key.
        #[arg(long)]
        show_keys: bool,
        /// Serve /playground and POST /api/solve: any problem file solved.
        #[arg(long)]
        playground: bool,
        /// The number of workers doing the exact work (default: the number of cores).
        #[arg(long, value_parser = clap::value_parser!(u16).range(1..=256))]
        workers: Option<u16>,
        /// How many requests may wait for a worker; more are refused with 503.
        #[arg(long, default_value_t = mdof_serve::DEFAULT_QUEUE as u16, value_parser = clap::value_parser!(u16).range(1..))]
        queue: u16,
        /// The wall-clock budget of a request's work, in seconds.
        #[arg(long, default_value_t = mdof_serve::DEFAULT_BUDGET_SECONDS, value_parser = budget_seconds)]
        budget_s: f64,
    },
    /// Print the JSON Schema (draft 2020-12) of a JSON document mdof writes.
    Schema {
        #[arg(value_enum)]
        document: SchemaDocument,
    },
    /// Lump a uniform cantilever and a simply supported beam at N stations and compare their first frequencies with the exact Euler-Bernoulli values.
    BeamConvergence {
        /// The numbers of stations.
        #[arg(long, value_delimiter = ',', default_values_t = [1u8, 2, 4, 8, 16], value_parser = clap::value_parser!(u8).range(1..=40))]
        stations: Vec<u8>,
        #[arg(long, value_enum, default_value_t = StudyFormat::Text)]
        format: StudyFormat,
        /// Write to this file (Markdown figures go beside it).
        #[arg(short, long)]
        output: Option<String>,
    },
}

#[derive(Copy, Clone, ValueEnum)]
enum SchemaDocument {
    /// `mdof solve --format json` (mdof.solution/2).
    Solution,
    /// `mdof check --format json` (mdof.check/1).
    Check,
}

#[derive(Copy, Clone, ValueEnum)]
enum CheckFormat {
    Text,
    Md,
    Json,
}

fn tolerance(s: &str) -> Result<f64, String> {
    let t = s.trim();
    let value = match t.strip_suffix('%') {
        Some(p) => p.trim().parse::<f64>().map(|p| p / 100.0),
        None => t.parse::<f64>(),
    };
    match value {
        Ok(v) if v.is_finite() && v > 0.0 && v <= 0.5 => Ok(v),
        _ => Err("a relative tolerance from 0 to 0.5, e.g. 0.005 or 0.5%".into()),
    }
}

fn budget_seconds(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && (0.1..=3600.0).contains(&v) => Ok(v),
        _ => Err("a number of seconds from 0.1 to 3600, e.g. 10".into()),
    }
}

#[derive(Copy, Clone, ValueEnum)]
enum StudyFormat {
    Text,
    Json,
    Md,
}

#[derive(Copy, Clone, ValueEnum)]
enum Format {
    Text,
    Json,
    Md,
    Tex,
    Html,
}

/// The stack of the thread that does the work. Expressions are walked recursively, one
/// level per operator of a sum or product as typed; an expression is at most 10000
/// characters, which 256 MiB of (reserved, mostly untouched) stack covers with room to spare
/// where the default 8 MiB overflows and aborts.
const STACK_BYTES: usize = 256 << 20;

fn main() -> ExitCode {
    quiet_panics();
    match std::thread::Builder::new()
        .name("mdof".into())
        .stack_size(STACK_BYTES)
        .spawn(run)
    {
        // a panic has been reported by the hook
        Ok(worker) => worker.join().unwrap_or(ExitCode::from(101)),
        Err(_) => run(),
    }
}

fn run() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            return match e.kind() {
                // --help and --version go to standard output, checked like any output
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    print_stdout(&e.render().to_string())
                }
                _ => {
                    report(&e.render().to_string());
                    ExitCode::from(2)
                }
            };
        }
    };
    match cli.command {
        Command::Solve {
            file,
            format,
            output,
            digits,
            modes_out,
        } => solve(
            &file,
            format,
            output.as_deref(),
            digits,
            modes_out.as_deref(),
        ),
        Command::Sheet {
            file,
            all,
            output,
            digits,
            no_pdf,
        } => sheet(file, all, &output, digits as usize, !no_pdf),
        Command::Variants {
            file,
            count,
            seed,
            output,
            moodle,
            tolerance,
            digits,
            no_pdf,
        } => variants(
            &file,
            usize::from(count),
            seed,
            Path::new(&output),
            moodle.as_deref().map(Path::new),
            tolerance,
            usize::from(digits),
            !no_pdf,
        ),
        Command::Check {
            answers,
            problem,
            format,
            tolerance,
            output,
            gradebook,
            feedback_dir,
            time_limit,
        } => {
            if Path::new(&answers).is_dir() {
                check_folder(
                    &answers,
                    problem.as_deref(),
                    tolerance,
                    gradebook.as_deref(),
                    feedback_dir.as_deref(),
                    time_limit,
                )
            } else if gradebook.is_some() || feedback_dir.is_some() {
                report(&format!(
                    "error: `{}` is not a folder: --gradebook and --feedback-dir are for batch marking\n  = help: name the folder of answer files, e.g. mdof check --problem P answers/ --gradebook marks.csv\n",
                    printable(&answers)
                ));
                ExitCode::from(2)
            } else {
                check(
                    &answers,
                    problem.as_deref(),
                    format,
                    tolerance,
                    output.as_deref(),
                )
            }
        }
        Command::Serve {
            problems,
            addr,
            show_keys,
            playground,
            workers,
            queue,
            budget_s,
        } => {
            let options = mdof_serve::Options {
                problems: PathBuf::from(problems),
                addr,
                show_keys,
                playground,
                workers: workers.map_or_else(mdof_serve::default_workers, usize::from),
                queue: usize::from(queue),
                budget: std::time::Duration::from_secs_f64(budget_s),
            };
            match mdof_serve::run(options) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    report(&format!("error: {e}\n"));
                    ExitCode::from(2)
                }
            }
        }
        Command::Schema { document } => match document {
            SchemaDocument::Solution => emit(&json::schema(), None),
            SchemaDocument::Check => emit(&mdof_check::render::schema(), None),
        },
        Command::BeamConvergence {
            stations,
            format,
            output,
        } => {
            let stations: Vec<usize> = stations.into_iter().map(usize::from).collect();
            beam_convergence(&stations, format, output.as_deref())
        }
    }
}

/// A panic is a bug: say so on one line, without a backtrace.
fn quiet_panics() {
    std::panic::set_hook(Box::new(|info| {
        let what = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_default();
        let place = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        report(&format!(
            "error: internal error (a bug in mdof): {}{place}\n  = help: please report it with the input file\n",
            printable(&what)
        ));
    }));
}

/// The output target of `-o`, checked against the input file.
fn target(output: Option<&str>, input: &str) -> Result<Option<Target>, ExitCode> {
    match output {
        None => Ok(None),
        Some(path) => files::output_target(Path::new(path), &[Path::new(input)])
            .map(Some)
            .map_err(fail_write),
    }
}

fn solve(
    file: &str,
    format: Format,
    output: Option<&str>,
    digits: Option<u8>,
    modes_out: Option<&str>,
) -> ExitCode {
    let modes_target = match target(modes_out, file) {
        Ok(t) => t,
        Err(code) => return code,
    };
    let target = match target(output, file) {
        Ok(t) => t,
        Err(code) => return code,
    };
    let problem = match Problem::load(file) {
        Ok(p) => p,
        Err(d) => return fail_input(&d),
    };
    if matches!(format, Format::Tex) {
        if let Err(d) = files::check_problem_latex(&problem) {
            return fail_input(&d);
        }
    }
    let analysis = match analyse(problem) {
        Ok(a) => a,
        Err(e) => return fail_input(&Diagnostic::from(e)),
    };
    if let Some(t) = &modes_target {
        let code = write_modes(&analysis, t);
        if code != ExitCode::SUCCESS {
            return code;
        }
    }
    let cx = Context::default();
    let doc = document::build(&analysis, &cx);
    let key_digits = digits.map_or(4, usize::from);
    let code = render(&doc, &analysis, format, target.as_ref(), digits, key_digits);
    // the warnings (a bare number read as SI) after a successful solve, never in the document
    if code == ExitCode::SUCCESS {
        let p = analysis.problem();
        let warnings: String = p.warnings.iter().map(|w| w.render(&p.source)).collect();
        report(&warnings);
    }
    code
}

/// `--modes-out`: the computed modes of a model given by files, as a Matrix Market array.
fn write_modes(analysis: &mdof_analysis::Analysis, target: &Target) -> ExitCode {
    let Some(large) = analysis.sparse() else {
        return fail_input(
            &Diagnostic::new("--modes-out is for models given by Matrix Market files")
                .in_file(&analysis.problem().source)
                .help("the modes of this problem are in the JSON (`--format json`, key mode_shapes.modes)"),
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
    match files::write_target(target, &text) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => fail_write(e),
    }
}

/// Render a solved problem in a format and write it.
fn render(
    doc: &document::Document,
    analysis: &mdof_analysis::Analysis,
    format: Format,
    target: Option<&Target>,
    digits: Option<u8>,
    key_digits: usize,
) -> ExitCode {
    let cx = Context::default();
    let rendered = match format {
        Format::Text => Text {
            digits: digits.map_or(6, usize::from),
        }
        .render(&doc.blocks(true, &cx)),
        Format::Json => json::render(analysis, doc),
        Format::Tex => key::problem_latex(doc, key_digits),
        Format::Html => key::problem_html(doc, key_digits),
        Format::Md => match target {
            Some(t) => {
                return match files::write_problem_markdown(t, doc, key_digits) {
                    Ok(_) => ExitCode::SUCCESS,
                    Err(e) => fail_write(e),
                }
            }
            // without a file there is nowhere to put the figures
            None => key::problem_markdown(doc, None, key_digits).text,
        },
    };
    emit(&rendered, target)
}

fn sheet(file: Option<String>, all: bool, output: &str, digits: usize, pdf: bool) -> ExitCode {
    let jobs: Vec<(String, PathBuf)> = if all {
        let dir = Path::new("problems/sheets");
        let mut sheets: Vec<PathBuf> = match std::fs::read_dir(dir) {
            Ok(entries) => entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "toml"))
                .collect(),
            Err(e) => {
                report(&format!("error: cannot read `{}`: {}\n  = help: run `mdof sheet --all` from the project folder, which has problems/sheets/\n", dir.display(), describe_io(&e)));
                return ExitCode::from(2);
            }
        };
        sheets.sort();
        if let Ok(m) = std::fs::metadata(output) {
            if !m.is_dir() {
                report(&format!(
                    "error: `{}` is not a folder: with --all, -o names the folder for the keys\n  = help: e.g. --all -o solutions\n",
                    printable(output)
                ));
                return ExitCode::from(2);
            }
        }
        sheets
            .into_iter()
            .filter_map(|p| {
                let stem = p.file_stem()?.to_string_lossy().into_owned();
                Some((
                    p.to_string_lossy().into_owned(),
                    Path::new(output).join(stem),
                ))
            })
            .collect()
    } else {
        match file {
            Some(f) => vec![(f, PathBuf::from(output))],
            None => {
                report("error: no sheet given\n  = help: name a sheet file, or use --all for every sheet in problems/sheets/\n");
                return ExitCode::from(2);
            }
        }
    };
    for (file, base) in jobs {
        let result = Sheet::load(&file).map_err(WriteError::from).and_then(|s| {
            mdof_check::variants::sheet::write(&s, &base, digits, pdf).map(|w| (s, w))
        });
        match result {
            Ok((sheet, written)) => {
                let lines: String = written
                    .iter()
                    .map(|p| format!("wrote {}\n", printable(&p.display().to_string())))
                    .collect();
                let code = print_stdout(&lines);
                if code != ExitCode::SUCCESS {
                    return code;
                }
                // the problems' warnings (bare numbers read as SI), as `mdof solve` gives them
                for path in &sheet.problems {
                    if let Ok(p) = Problem::load(&path.to_string_lossy()) {
                        let warnings: String =
                            p.warnings.iter().map(|w| w.render(&p.source)).collect();
                        report(&warnings);
                    }
                }
            }
            Err(e) => return fail_write(e),
        }
    }
    ExitCode::SUCCESS
}

#[allow(clippy::too_many_arguments)]
fn variants(
    file: &str,
    count: usize,
    seed: u64,
    dir: &Path,
    moodle: Option<&Path>,
    tolerance: f64,
    digits: usize,
    pdf: bool,
) -> ExitCode {
    if !(tolerance > 0.0 && tolerance < 100.0) {
        report(&format!("error: the tolerance {tolerance} % is not between 0 and 100\n  = help: e.g. --tolerance 1 accepts answers within 1 % of the exact value\n"));
        return ExitCode::from(2);
    }
    let problem = match Problem::load(file) {
        Ok(p) => p,
        Err(d) => return fail_input(&d),
    };
    let search = match mdof_check::variants::choose(&problem, count, seed) {
        Ok(s) => s,
        Err(d) => return fail_input(&d),
    };
    let spec = problem.variants.as_ref().expect("chosen from [variants]");
    report(&search.summary(spec, count));
    if search.variants.is_empty() {
        report("error: no variant to write\n  = help: widen the ranges of [variants], or drop `nice` for variants whose answers are not as clean\n");
        return ExitCode::from(2);
    }
    let out = mdof_check::variants::Output {
        dir,
        moodle,
        pdf,
        digits,
        tolerance: tolerance / 100.0,
    };
    match mdof_check::variants::write(&problem, &search, &out, seed) {
        Ok(written) => {
            let lines: String = written
                .iter()
                .map(|p| format!("wrote {}\n", printable(&p.display().to_string())))
                .collect();
            print_stdout(&lines)
        }
        Err(e) => fail_write(e),
    }
}

fn beam_convergence(stations: &[usize], format: StudyFormat, output: Option<&str>) -> ExitCode {
    use mdof_input::schema::Support;
    use mdof_model::methods::convergence::study;
    let target = match target(output, "") {
        Ok(t) => t,
        Err(code) => return code,
    };
    let studies = [
        study(Support::Cantilever, stations),
        study(Support::SimplySupported, stations),
    ];
    let rendered = match format {
        StudyFormat::Text => mdof_report::convergence::text(&studies),
        StudyFormat::Json => mdof_report::convergence::json(&studies),
        StudyFormat::Md => {
            let body = mdof_report::convergence::blocks(&studies);
            return match &target {
                Some(t) => match files::write_markdown(t, None, &body, 4) {
                    Ok(_) => ExitCode::SUCCESS,
                    Err(e) => fail_write(e),
                },
                None => print_stdout(&key::markdown(None, &body, None, 4).text),
            };
        }
    };
    emit(&rendered, target.as_ref())
}

/// The problem an answer file answers: `--problem`, or its `problem` relative to it.
fn answered_problem(file: &AnswerFile, problem: Option<&str>) -> Result<Problem, Diagnostic> {
    let path = match (problem, &file.problem) {
        (Some(p), _) => PathBuf::from(p),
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
                    mdof_check::batch::variants_there(&path)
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
    let variant = mdof_check::batch::variant_file(folder, id).map_err(|message| {
        Diagnostic::new(message)
        .at(&file.source, span.clone())
        .key("variant")
        .help("name the folder `mdof variants ... -o DIR` wrote as the problem (problem = \"DIR\" or --problem DIR), or a file in it")
    })?;
    Problem::load(&variant.to_string_lossy())
}

fn check(
    answers: &str,
    problem: Option<&str>,
    format: CheckFormat,
    tolerance: Option<f64>,
    output: Option<&str>,
) -> ExitCode {
    let target = match target(output, answers) {
        Ok(t) => t,
        Err(code) => return code,
    };
    let file = match AnswerFile::load(answers) {
        Ok(f) => f,
        Err(d) => return fail_input(&d),
    };
    let problem = match answered_problem(&file, problem) {
        Ok(p) => p,
        Err(d) => return fail_input(&d),
    };
    let analysis = match analyse(problem) {
        Ok(a) => a,
        Err(e) => return fail_input(&Diagnostic::from(e)),
    };
    let analysis = match mdof_check::markable(analysis) {
        Ok(a) => a,
        Err(message) => {
            report(&format!("error: {message}\n"));
            return ExitCode::from(2);
        }
    };
    let report = mdof_check::check(&analysis, &file, tolerance);
    let rendered = match format {
        CheckFormat::Text => mdof_check::render::text(&report),
        CheckFormat::Md => mdof_check::render::markdown(&report),
        CheckFormat::Json => mdof_check::render::json(&report),
    };
    let code = emit(&rendered, target.as_ref());
    if code != ExitCode::SUCCESS {
        return code;
    }
    if report.all_correct() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

fn check_folder(
    dir: &str,
    problem: Option<&str>,
    tolerance: Option<f64>,
    gradebook: Option<&str>,
    feedback_dir: Option<&str>,
    seconds: u64,
) -> ExitCode {
    use mdof_check::batch;
    let Some(problem) = problem else {
        report("error: batch marking needs the problem\n  = help: mdof check --problem PROBLEM.toml FOLDER --gradebook marks.csv --feedback-dir out/ (or --problem VARIANTS-FOLDER when each answer names its variant)\n");
        return ExitCode::from(2);
    };
    let problems = if Path::new(problem).is_dir() {
        batch::Problems::variants(Path::new(problem))
    } else {
        let loaded = match Problem::load(problem) {
            Ok(p) => p,
            Err(d) => return fail_input(&d),
        };
        let analysis = match analyse(loaded) {
            Ok(a) => a,
            Err(e) => return fail_input(&Diagnostic::from(e)),
        };
        match mdof_check::markable(analysis) {
            Ok(a) => {
                batch::Problems::problem(*a, Path::new(problem).parent().unwrap_or(Path::new("")))
            }
            Err(message) => {
                report(&format!("error: {message}\n"));
                return ExitCode::from(2);
            }
        }
    };
    let problems = std::sync::Arc::new(problems);
    let files = match batch::answer_files(Path::new(dir)) {
        Ok(f) => f,
        Err(e) => {
            report(&format!(
                "error: cannot read the folder `{}`: {}\n",
                printable(dir),
                describe_io(&e)
            ));
            return ExitCode::from(2);
        }
    };
    let rows = batch::mark(&problems, &files, tolerance, seconds);
    if let Some(path) = gradebook {
        if let Err(e) = std::fs::write(path, batch::gradebook(&rows, &problems)) {
            report(&format!(
                "error: cannot write `{}`: {}\n",
                printable(path),
                describe_io(&e)
            ));
            return ExitCode::from(1);
        }
    }
    if let Some(dir) = feedback_dir {
        if let Err(e) = std::fs::create_dir_all(dir) {
            report(&format!(
                "error: cannot create `{}`: {}\n",
                printable(dir),
                describe_io(&e)
            ));
            return ExitCode::from(1);
        }
        let mut taken = std::collections::HashSet::new();
        for row in &rows {
            let base = batch::sheet_name(row);
            let mut name = format!("{base}.md");
            let mut k = 2;
            while !taken.insert(name.clone()) {
                name = format!("{base}-{k}.md");
                k += 1;
            }
            let path = Path::new(dir).join(name);
            if let Err(e) = std::fs::write(&path, batch::sheet(row)) {
                report(&format!(
                    "error: cannot write `{}`: {}\n",
                    printable(&path.display().to_string()),
                    describe_io(&e)
                ));
                return ExitCode::from(1);
            }
        }
    }
    let code = print_stdout(&batch::summary(&rows, &problems));
    if code != ExitCode::SUCCESS {
        return code;
    }
    if rows.iter().all(|r| r.outcome.is_ok()) {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// Print to standard output, or write the file.
fn emit(rendered: &str, output: Option<&Target>) -> ExitCode {
    match output {
        None => print_stdout(rendered),
        Some(t) => match files::write_target(t, rendered) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => fail_write(e),
        },
    }
}

/// Write to standard output. A closed pipe (`mdof solve p.toml | head`) ends the program
/// quietly with status 1; any other failure (a full disk) is one line on stderr, status 1.
fn print_stdout(text: &str) -> ExitCode {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::from(1),
        Err(e) => {
            report(&format!(
                "error: cannot write standard output: {}\n",
                describe_io(&e)
            ));
            ExitCode::from(1)
        }
    }
}

/// Write to standard error; if even that fails there is no one to tell.
fn report(text: &str) {
    let mut err = std::io::stderr().lock();
    let _ = err.write_all(text.as_bytes()).and_then(|()| err.flush());
}

fn fail_input(d: &Diagnostic) -> ExitCode {
    report(&d.to_string());
    ExitCode::from(2)
}

fn fail_write(e: WriteError) -> ExitCode {
    match e {
        WriteError::Input(d) => fail_input(&d),
        WriteError::Io(msg) => {
            report(&format!("error: {msg}\n"));
            ExitCode::from(1)
        }
    }
}
