//! What a command did: its text for standard output, the files it wrote, its warnings for
//! standard error, and how it ended (for `check`: whether every answer was right).

use mdof_input::diagnostic::printable;
use std::path::{Path, PathBuf};

/// How a command that ran to the end ended.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum Status {
    /// It did what was asked.
    #[default]
    Done,
    /// `check`: every answer is correct.
    AllCorrect,
    /// `check`: some answers are not correct (exit status 1).
    SomeWrong,
    /// `check FOLDER`: every answer file was marked.
    AllMarked,
    /// `check FOLDER`: some answer files could not be marked (exit status 1).
    SomeUnmarked,
}

/// What a command did, for its caller to show.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Outcome {
    /// The text for standard output (a solution, a report, `wrote PATH` lines); empty when
    /// the result went to a file.
    pub stdout: String,
    /// The files written, in order (a device such as `/dev/stdout` included).
    pub written: Vec<PathBuf>,
    /// The text for standard error after standard output: a problem's warnings (a bare
    /// number read as SI).
    pub warnings: String,
    /// How it ended.
    pub status: Status,
}

impl Outcome {
    /// Text for standard output.
    pub(crate) fn printed(stdout: String) -> Outcome {
        Outcome {
            stdout,
            ..Outcome::default()
        }
    }

    /// Files written, with nothing to print.
    pub(crate) fn wrote(written: Vec<PathBuf>) -> Outcome {
        Outcome {
            written,
            ..Outcome::default()
        }
    }

    /// The exit status of the `mdof` command that ends so.
    pub fn exit_status(&self) -> u8 {
        match self.status {
            Status::Done | Status::AllCorrect | Status::AllMarked => 0,
            Status::SomeWrong | Status::SomeUnmarked => 1,
        }
    }
}

/// `wrote PATH` lines, one per file.
pub(crate) fn wrote_lines(paths: &[PathBuf]) -> String {
    paths
        .iter()
        .map(|p| format!("wrote {}\n", shown(p)))
        .collect()
}

fn shown(path: &Path) -> String {
    printable(&path.display().to_string())
}
