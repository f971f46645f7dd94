//! The `mdof` command: parse arguments, call the library, print.

use clap::{Parser, Subcommand, ValueEnum};
use mdof::analysis::analyse;
use mdof::diagnostic::Diagnostic;
use mdof::model::Problem;
use mdof::report::{document, json, text};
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
        /// Write to this file instead of standard output.
        #[arg(short, long)]
        output: Option<String>,
        /// Significant figures for numbers in the text output.
        #[arg(long, default_value_t = 6, value_parser = clap::value_parser!(u8).range(1..=17))]
        digits: u8,
    },
}

#[derive(Copy, Clone, ValueEnum)]
enum Format {
    Text,
    Json,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Solve {
            file,
            format,
            output,
            digits,
        } => {
            let result = Problem::load(&file).and_then(analyse);
            let analysis = match result {
                Ok(a) => a,
                Err(d) => return fail(&d),
            };
            let doc = document::build(&analysis);
            let rendered = match format {
                Format::Text => text::render(
                    &doc,
                    &text::TextOptions {
                        digits: digits as usize,
                    },
                ),
                Format::Json => json::render(&analysis, &doc),
            };
            match output {
                None => {
                    print!("{rendered}");
                    ExitCode::SUCCESS
                }
                Some(path) => match std::fs::write(&path, rendered) {
                    Ok(()) => ExitCode::SUCCESS,
                    Err(e) => {
                        eprintln!("error: cannot write `{path}`: {e}");
                        ExitCode::from(1)
                    }
                },
            }
        }
    }
}

fn fail(d: &Diagnostic) -> ExitCode {
    eprint!("{d}");
    ExitCode::from(2)
}
