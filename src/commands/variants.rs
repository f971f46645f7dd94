//! `mdof variants`: distinct variants of a problem with `[variants]` written into a
//! folder (problem files, question sheets, answer keys, `variants.csv`) and optionally a
//! Moodle quiz.

use crate::outcome::wrote_lines;
use crate::{CommandError, Console, Outcome};
use mdof_check::variants::{choose_and_write, Output};
use mdof_input::Problem;
use std::path::PathBuf;

/// The options of `mdof variants`.
#[derive(Clone, Debug)]
pub struct VariantsOptions {
    /// The problem file (TOML) with a `[variants]` section.
    pub file: PathBuf,
    /// How many variants.
    pub count: usize,
    /// The seed of the random choice: the same seed gives the same variants.
    pub seed: u64,
    /// The folder for the variants.
    pub output: PathBuf,
    /// Where to write a Moodle XML quiz, if anywhere.
    pub moodle: Option<PathBuf>,
    /// The tolerance of a quiz answer, in percent of the exact value.
    pub tolerance_percent: f64,
    /// Significant figures.
    pub digits: usize,
    /// Compile the keys to PDF (when pdflatex is on the PATH).
    pub pdf: bool,
}

/// Choose and write the variants. The search's summary goes to the console's standard
/// error before anything is written; the outcome's standard output is a `wrote PATH` line
/// per file.
pub fn variants(
    options: &VariantsOptions,
    console: &mut dyn Console,
) -> Result<Outcome, CommandError> {
    let tolerance = options.tolerance_percent;
    if !(tolerance > 0.0 && tolerance < 100.0) {
        let why = if tolerance.is_nan() {
            "is not a number".to_string()
        } else if tolerance <= 0.0 {
            format!("is {tolerance} %: a tolerance must be more than 0 %")
        } else {
            format!("is {tolerance} %: a tolerance must be less than 100 %")
        };
        return Err(CommandError::Usage {
            message: format!("the tolerance {why}"),
            help: "e.g. --tolerance 1 accepts answers within 1 % of the exact value".into(),
        });
    }
    let problem = Problem::load(&options.file.to_string_lossy())?;
    let out = Output {
        dir: &options.output,
        moodle: options.moodle.as_deref(),
        pdf: options.pdf,
        digits: options.digits,
        tolerance: tolerance / 100.0,
    };
    let written = choose_and_write(
        &problem,
        options.count,
        options.seed,
        &out,
        &mut |summary| console.err(summary),
    )?;
    Ok(Outcome {
        stdout: wrote_lines(&written),
        written,
        ..Outcome::default()
    })
}
