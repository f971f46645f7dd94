//! `mdof beam-convergence`: a uniform cantilever and a simply supported beam lumped at N
//! stations, their first frequencies compared with the exact Euler-Bernoulli values.

use super::{emit, output_target};
use crate::{CommandError, Outcome};
use mdof_input::schema::Support;
use mdof_model::methods::convergence::study;
use mdof_report::keys::{files, key};
use std::path::{Path, PathBuf};

/// The formats of the study.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum StudyFormat {
    /// Plain text.
    Text,
    /// JSON.
    Json,
    /// Markdown (its figures beside the file written).
    Md,
}

/// The options of `mdof beam-convergence`.
#[derive(Clone, Debug)]
pub struct ConvergenceOptions {
    /// The numbers of stations.
    pub stations: Vec<usize>,
    /// The format.
    pub format: StudyFormat,
    /// The file to write instead of standard output.
    pub output: Option<PathBuf>,
}

/// Run the lumping study of both beams and render it.
pub fn beam_convergence(options: &ConvergenceOptions) -> Result<Outcome, CommandError> {
    let target = output_target(options.output.as_deref(), Path::new(""))?;
    let stations = &options.stations;
    let studies = [
        study(Support::Cantilever, stations),
        study(Support::SimplySupported, stations),
    ];
    let rendered = match options.format {
        StudyFormat::Text => mdof_report::convergence::text(&studies),
        StudyFormat::Json => mdof_report::convergence::json(&studies),
        StudyFormat::Md => {
            let body = mdof_report::convergence::blocks(&studies);
            return match &target {
                Some(t) => Ok(Outcome::wrote(files::write_markdown(t, None, &body, 4)?)),
                None => Ok(Outcome::printed(key::markdown(None, &body, None, 4).text)),
            };
        }
    };
    emit(rendered, target.as_ref())
}
