//! The `mdof` command: clap parses the arguments into the options of `mdof_cli`'s
//! commands, the command runs, and `finish` shows its outcome or its error and turns it
//! into the exit status.

use clap::{Parser, Subcommand, ValueEnum};
use mdof_cli::commands::check::{self, CheckOptions};
use mdof_cli::commands::convergence::{self, ConvergenceOptions};
use mdof_cli::commands::schema;
use mdof_cli::commands::serve::ServeOptions;
use mdof_cli::commands::sheet::SheetOptions;
use mdof_cli::commands::solve::{self, SolveOptions};
use mdof_cli::commands::variants::VariantsOptions;
use mdof_cli::error::INTERNAL_STATUS;
use mdof_cli::{commands, CommandError, Console, Outcome, Terminal};
use std::path::PathBuf;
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
        /// The memory the analysis may hold, in GiB (default 2): a large model from Matrix
        /// Market files may need more (about 4 GiB a million degrees of freedom of a plane
        /// mesh, 30 modes).
        #[arg(long, value_name = "GIB", value_parser = clap::value_parser!(u16).range(1..=4096))]
        memory: Option<u16>,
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
    /// Serve the problems of a folder, or a course's sheets, as course pages that check a student's answers, and a JSON API (README.md, `mdof serve`, Running a course).
    #[command(args_conflicts_with_subcommands = true)]
    Serve {
        #[command(subcommand)]
        action: Option<ServeAction>,
        /// The folder of problem files.
        #[arg(long, default_value = "problems")]
        problems: String,
        /// Serve a course instead: its sheets, dates and reveal policies (README.md, Running a course).
        #[arg(long, value_name = "FILE")]
        course: Option<String>,
        /// The course's students (CSV: id, name, email): attempts are then stored and each student signs in by a personal link.
        #[arg(long, value_name = "FILE", requires = "course")]
        roster: Option<String>,
        /// The folder of the course's records (SQLite).
        #[arg(long, default_value = mdof_serve::DEFAULT_DATA)]
        data: String,
        /// Fix the clock at this time (RFC 3339), for tests: 2030-01-03T00:00:00Z.
        #[arg(long, value_name = "TIME")]
        now: Option<String>,
        /// A file holding the lecturer's token (else one is made and its link printed).
        #[arg(long, value_name = "FILE")]
        admin_token_file: Option<String>,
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
        /// The memory a request's work may hold, in MiB.
        #[arg(long, default_value_t = mdof_serve::DEFAULT_MEMORY_MB, value_parser = clap::value_parser!(u64).range(16..=65536))]
        memory_mb: u64,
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

#[derive(Subcommand)]
enum ServeAction {
    /// Print each student's personal link (ID, a tab, BASE/s/TOKEN); the old links stop working.
    Links {
        /// The course file.
        #[arg(long)]
        course: String,
        /// The roster (CSV: id, name, email).
        #[arg(long)]
        roster: String,
        /// The address students open, e.g. https://vibrations.example.org.
        #[arg(long)]
        base_url: String,
        /// The server's data folder.
        #[arg(long, default_value = mdof_serve::DEFAULT_DATA)]
        data: String,
    },
    /// Write the gradebook of the stored attempts: one row per student.
    Export {
        /// The server's data folder.
        #[arg(long, default_value = mdof_serve::DEFAULT_DATA)]
        data: String,
        /// The course file.
        #[arg(long)]
        course: String,
        /// The gradebook to write (CSV).
        #[arg(long)]
        gradebook: String,
        /// Which attempt counts.
        #[arg(long, value_enum, default_value_t = GradePolicy::Best)]
        policy: GradePolicy,
    },
    /// Write a consistent copy of the course's database, while the server runs.
    Backup {
        /// The server's data folder.
        #[arg(long, default_value = mdof_serve::DEFAULT_DATA)]
        data: String,
        /// The copy to write (a new file).
        file: String,
    },
}

#[derive(Copy, Clone, ValueEnum)]
enum GradePolicy {
    /// The attempt with the most marks.
    Best,
    /// The latest attempt.
    Last,
}

#[derive(Copy, Clone, ValueEnum)]
enum SchemaDocument {
    /// `mdof solve --format json` (mdof.solution/2).
    Solution,
    /// `mdof check --format json` (mdof.check/2).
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
        _ => Err("a relative tolerance above 0 and at most 0.5, e.g. 0.005 or 0.5%".into()),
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

impl From<Format> for solve::SolveFormat {
    fn from(f: Format) -> Self {
        match f {
            Format::Text => solve::SolveFormat::Text,
            Format::Json => solve::SolveFormat::Json,
            Format::Md => solve::SolveFormat::Md,
            Format::Tex => solve::SolveFormat::Tex,
            Format::Html => solve::SolveFormat::Html,
        }
    }
}

impl From<CheckFormat> for check::CheckFormat {
    fn from(f: CheckFormat) -> Self {
        match f {
            CheckFormat::Text => check::CheckFormat::Text,
            CheckFormat::Md => check::CheckFormat::Md,
            CheckFormat::Json => check::CheckFormat::Json,
        }
    }
}

impl From<StudyFormat> for convergence::StudyFormat {
    fn from(f: StudyFormat) -> Self {
        match f {
            StudyFormat::Text => convergence::StudyFormat::Text,
            StudyFormat::Json => convergence::StudyFormat::Json,
            StudyFormat::Md => convergence::StudyFormat::Md,
        }
    }
}

impl From<SchemaDocument> for schema::SchemaDocument {
    fn from(d: SchemaDocument) -> Self {
        match d {
            SchemaDocument::Solution => schema::SchemaDocument::Solution,
            SchemaDocument::Check => schema::SchemaDocument::Check,
        }
    }
}

/// The stack of the thread that does the work. Expressions are walked recursively, one
/// level per operator of a sum or product as typed; an expression is at most 10000
/// characters, which 256 MiB of (reserved, mostly untouched) stack covers with room to spare
/// where the default 8 MiB overflows and aborts.
const STACK_BYTES: usize = 256 << 20;

/// The system's allocator, counting what each thread holds for the memory budgets.
#[global_allocator]
static ALLOCATOR: mdof_algebra::budget::Counting = mdof_algebra::budget::Counting;

fn main() -> ExitCode {
    mdof_cli::limits::limit_address_space();
    mdof_model::threads::defer_thread_pool();
    quiet_panics();
    match std::thread::Builder::new()
        .name("mdof".into())
        .stack_size(STACK_BYTES)
        .spawn(run)
    {
        // a panic has been reported by the hook
        Ok(worker) => worker.join().unwrap_or(ExitCode::from(INTERNAL_STATUS)),
        Err(_) => run(),
    }
}

fn run() -> ExitCode {
    let mut terminal = Terminal;
    let result = match Cli::try_parse() {
        Ok(cli) => call(cli.command, &mut terminal),
        Err(e) => {
            use clap::error::ErrorKind;
            let text = e.render().to_string();
            match e.kind() {
                // --help and --version go to standard output, checked like any output
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => Ok(Outcome {
                    stdout: text,
                    ..Outcome::default()
                }),
                _ => Err(CommandError::Arguments(text)),
            }
        }
    };
    let status = finish(result, &mut terminal);
    mdof_algebra::stopwatch::report();
    status
}

/// The arguments as a command's options, and the command called.
fn call(command: Command, console: &mut dyn Console) -> Result<Outcome, CommandError> {
    match command {
        Command::Solve {
            file,
            format,
            output,
            digits,
            modes_out,
            memory,
        } => {
            if let Some(gib) = memory {
                mdof_cli::limits::allow_memory(u64::from(gib) << 30);
            }
            commands::solve::solve(&SolveOptions {
                file: file.into(),
                format: format.into(),
                output: output.map(PathBuf::from),
                digits: digits.map(usize::from),
                modes_out: modes_out.map(PathBuf::from),
            })
        }
        Command::Sheet {
            file,
            all,
            output,
            digits,
            no_pdf,
        } => commands::sheet::sheet(
            &SheetOptions {
                file: file.map(PathBuf::from),
                all,
                output: output.into(),
                digits: usize::from(digits),
                pdf: !no_pdf,
            },
            console,
        ),
        Command::Variants {
            file,
            count,
            seed,
            output,
            moodle,
            tolerance,
            digits,
            no_pdf,
        } => commands::variants::variants(
            &VariantsOptions {
                file: file.into(),
                count: usize::from(count),
                seed,
                output: output.into(),
                moodle: moodle.map(PathBuf::from),
                tolerance_percent: tolerance,
                digits: usize::from(digits),
                pdf: !no_pdf,
            },
            console,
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
        } => commands::check::check(&CheckOptions {
            answers: answers.into(),
            problem: problem.map(PathBuf::from),
            format: format.into(),
            tolerance,
            output: output.map(PathBuf::from),
            gradebook: gradebook.map(PathBuf::from),
            feedback_dir: feedback_dir.map(PathBuf::from),
            time_limit,
        }),
        Command::Serve {
            action: Some(action),
            ..
        } => serve_action(action),
        Command::Serve {
            action: None,
            problems,
            course,
            roster,
            data,
            now,
            admin_token_file,
            addr,
            show_keys,
            playground,
            workers,
            queue,
            budget_s,
            memory_mb,
        } => commands::serve::serve(&ServeOptions {
            problems: problems.into(),
            addr,
            show_keys,
            playground,
            workers: workers.map(usize::from),
            queue: usize::from(queue),
            budget: std::time::Duration::from_secs_f64(budget_s),
            memory_mb,
            course: course.map(PathBuf::from),
            roster: roster.map(PathBuf::from),
            data: data.into(),
            now,
            admin_token_file: admin_token_file.map(PathBuf::from),
        }),
        Command::Schema { document } => Ok(commands::schema::schema(document.into())),
        Command::BeamConvergence {
            stations,
            format,
            output,
        } => commands::convergence::beam_convergence(&ConvergenceOptions {
            stations: stations.into_iter().map(usize::from).collect(),
            format: format.into(),
            output: output.map(PathBuf::from),
        }),
    }
}

/// `mdof serve links | export | backup`.
fn serve_action(action: ServeAction) -> Result<Outcome, CommandError> {
    use std::path::Path;
    match action {
        ServeAction::Links {
            course,
            roster,
            base_url,
            data,
        } => commands::serve::links(
            Path::new(&course),
            Path::new(&roster),
            &base_url,
            Path::new(&data),
        ),
        ServeAction::Export {
            data,
            course,
            gradebook,
            policy,
        } => commands::serve::export(
            Path::new(&data),
            Path::new(&course),
            Path::new(&gradebook),
            match policy {
                GradePolicy::Best => mdof_serve::records::Policy::Best,
                GradePolicy::Last => mdof_serve::records::Policy::Last,
            },
        ),
        ServeAction::Backup { data, file } => {
            commands::serve::backup(Path::new(&data), Path::new(&file))
        }
    }
}

/// The one place a command's result is shown: its standard output, then its warnings, or
/// its error on standard error; and its exit status.
fn finish(result: Result<Outcome, CommandError>, console: &mut dyn Console) -> ExitCode {
    let shown = result.and_then(|outcome| {
        console.out(&outcome.stdout)?;
        console.err(&outcome.warnings);
        Ok(outcome)
    });
    match shown {
        Ok(outcome) => ExitCode::from(outcome.exit_status()),
        Err(e) => {
            console.err(&e.render());
            ExitCode::from(e.exit_status())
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
        Terminal.err(&CommandError::Internal { what, place }.render());
    }));
}
