//! What stops a command: bad input, options that cannot work together, a problem that
//! cannot be marked, a folder that cannot be read, an output that cannot be written, a
//! server that cannot start. Each has its exit status and the text `mdof` prints for it.

use mdof_check::batch::FolderError;
use mdof_input::diagnostic::{describe_io, printable, Diagnostic};
use mdof_report::keys::files::WriteError;
use std::fmt;

/// The exit status of a panic (a bug), which the panic hook reports.
pub const INTERNAL_STATUS: u8 = 101;

/// Why a command stopped.
#[derive(Debug)]
pub enum CommandError {
    /// Bad input: a problem, sheet or answer file that cannot be read or used (status 2).
    Input(Diagnostic),
    /// Options that cannot work as given, with what to do instead (status 2).
    Usage {
        /// What is wrong, one line.
        message: String,
        /// What to do about it.
        help: String,
    },
    /// The arguments could not be parsed: the parser's own text, printed as it is (status 2).
    Arguments(String),
    /// A problem answers cannot be marked against (a model given by files): why (status 2).
    Unmarkable(String),
    /// A folder the command reads that cannot be read (status 2).
    Unreadable {
        /// What could not be read, and why.
        message: String,
        /// What to do about it, if there is advice.
        help: Option<String>,
    },
    /// The server could not start, or stopped on an error: why (status 2).
    Serve(String),
    /// An output that cannot be written, or pdflatex failing on a key: why (status 1).
    Write(String),
    /// Standard output cannot be written (status 1; a closed pipe, as in `mdof solve p.toml
    /// | head`, is not reported).
    Stdout(std::io::Error),
    /// A panic, which is a bug: its message and where (status 101).
    Internal {
        /// The panic's message.
        what: String,
        /// ` at FILE:LINE`, or nothing.
        place: String,
    },
}

impl CommandError {
    /// The exit status of the `mdof` command that stops so.
    pub fn exit_status(&self) -> u8 {
        match self {
            CommandError::Input(_)
            | CommandError::Usage { .. }
            | CommandError::Arguments(_)
            | CommandError::Unmarkable(_)
            | CommandError::Unreadable { .. }
            | CommandError::Serve(_) => 2,
            CommandError::Write(_) | CommandError::Stdout(_) => 1,
            CommandError::Internal { .. } => INTERNAL_STATUS,
        }
    }

    /// What `mdof` prints on standard error: the `Display` text, or nothing for a closed
    /// pipe (no one is reading).
    pub fn render(&self) -> String {
        match self {
            CommandError::Stdout(e) if e.kind() == std::io::ErrorKind::BrokenPipe => String::new(),
            _ => self.to_string(),
        }
    }
}

impl fmt::Display for CommandError {
    /// The error as `mdof` prints it: `error: ...` lines, each ending in a newline.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CommandError::Input(d) => write!(f, "{d}"),
            CommandError::Usage { message, help } => {
                writeln!(f, "error: {message}\n  = help: {help}")
            }
            CommandError::Arguments(text) => f.write_str(text),
            CommandError::Unmarkable(message)
            | CommandError::Serve(message)
            | CommandError::Write(message) => writeln!(f, "error: {message}"),
            CommandError::Unreadable { message, help } => {
                writeln!(f, "error: {message}")?;
                match help {
                    Some(help) => writeln!(f, "  = help: {help}"),
                    None => Ok(()),
                }
            }
            CommandError::Stdout(e) => {
                writeln!(f, "error: cannot write standard output: {}", describe_io(e))
            }
            CommandError::Internal { what, place } => writeln!(
                f,
                "error: internal error (a bug in mdof): {}{place}\n  = help: please report it with the input file",
                printable(what)
            ),
        }
    }
}

impl std::error::Error for CommandError {}

impl From<Diagnostic> for CommandError {
    fn from(d: Diagnostic) -> Self {
        CommandError::Input(d)
    }
}

impl From<WriteError> for CommandError {
    fn from(e: WriteError) -> Self {
        match e {
            WriteError::Input(d) => CommandError::Input(d),
            WriteError::Io(message) => CommandError::Write(message),
        }
    }
}

impl From<FolderError> for CommandError {
    fn from(e: FolderError) -> Self {
        match e {
            FolderError::Input(d) => CommandError::Input(d),
            FolderError::Unmarkable(message) => CommandError::Unmarkable(message),
            FolderError::Unreadable(message) => CommandError::Unreadable {
                message,
                help: None,
            },
            FolderError::Write(message) => CommandError::Write(message),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statuses_are_those_of_the_command_line() {
        let usage = CommandError::Usage {
            message: "m".into(),
            help: "h".into(),
        };
        assert_eq!(usage.exit_status(), 2);
        assert_eq!(usage.render(), "error: m\n  = help: h\n");
        let input = CommandError::from(WriteError::Input(Diagnostic::new("bad")));
        assert_eq!(input.exit_status(), 2);
        assert_eq!(input.render(), "error: bad\n");
        let write = CommandError::from(WriteError::Io("cannot write `x`".into()));
        assert_eq!(write.exit_status(), 1);
        assert_eq!(write.render(), "error: cannot write `x`\n");
        let unreadable = CommandError::from(FolderError::Unreadable("cannot read".into()));
        assert_eq!(unreadable.exit_status(), 2);
        assert_eq!(unreadable.render(), "error: cannot read\n");
        assert_eq!(
            CommandError::Arguments("as clap says\n".into()).render(),
            "as clap says\n"
        );
    }

    #[test]
    fn a_closed_pipe_is_not_reported() {
        let closed = CommandError::Stdout(std::io::ErrorKind::BrokenPipe.into());
        assert_eq!(closed.exit_status(), 1);
        assert_eq!(closed.render(), "");
        assert!(closed
            .to_string()
            .starts_with("error: cannot write standard output"));
        let full = CommandError::Stdout(std::io::Error::from_raw_os_error(28));
        assert_eq!(full.render(), full.to_string());
    }

    #[test]
    fn a_panic_is_a_bug() {
        let e = CommandError::Internal {
            what: "oops".into(),
            place: " at src/x.rs:1".into(),
        };
        assert_eq!(e.exit_status(), INTERNAL_STATUS);
        assert_eq!(
            e.render(),
            "error: internal error (a bug in mdof): oops at src/x.rs:1\n  = help: please report it with the input file\n"
        );
    }
}
