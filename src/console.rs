//! Where a command reports as it goes, before its outcome (`sheet --all` sheet by sheet,
//! the search of `variants`): the terminal, or buffers a program reads afterwards.

use crate::CommandError;
use std::io::Write;

/// Standard output and standard error, as a command sees them.
pub trait Console {
    /// Write to standard output; a failure stops the command.
    fn out(&mut self, text: &str) -> Result<(), CommandError>;
    /// Write to standard error; if even that fails there is no one to tell.
    fn err(&mut self, text: &str);
}

/// The process's own standard output and standard error, each written and flushed whole.
#[derive(Copy, Clone, Debug, Default)]
pub struct Terminal;

impl Console for Terminal {
    fn out(&mut self, text: &str) -> Result<(), CommandError> {
        if text.is_empty() {
            return Ok(());
        }
        let mut out = std::io::stdout().lock();
        out.write_all(text.as_bytes())
            .and_then(|()| out.flush())
            .map_err(CommandError::Stdout)
    }

    fn err(&mut self, text: &str) {
        if text.is_empty() {
            return;
        }
        let mut err = std::io::stderr().lock();
        let _ = err.write_all(text.as_bytes()).and_then(|()| err.flush());
    }
}

/// Everything a command reports, kept.
#[derive(Clone, Debug, Default)]
pub struct Buffers {
    /// What went to standard output.
    pub out: String,
    /// What went to standard error.
    pub err: String,
}

impl Console for Buffers {
    fn out(&mut self, text: &str) -> Result<(), CommandError> {
        self.out.push_str(text);
        Ok(())
    }

    fn err(&mut self, text: &str) {
        self.err.push_str(text);
    }
}
