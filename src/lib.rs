#![warn(missing_docs)]
//! The commands of `mdof` as library functions: each takes its options as a plain struct
//! and returns `Result<Outcome, CommandError>`, so that a Rust program runs `mdof solve`,
//! `mdof check FOLDER` or `mdof variants` without the binary, and the binary only parses
//! its arguments and shows the result.
//!
//! `commands` owns the commands (one module each), `outcome` what a command did,
//! `error` what stopped it (with its exit status and the text shown), `console` where a
//! long command reports as it goes (the terminal, or buffers), `limits` the address space
//! every command runs within.
//!
//! ```no_run
//! use mdof_cli::commands::solve::{solve, SolveFormat, SolveOptions};
//! let outcome = solve(&SolveOptions {
//!     file: "problems/cantilever-beam.toml".into(),
//!     format: SolveFormat::Text,
//!     output: None,
//!     digits: None,
//!     modes_out: None,
//! })?;
//! print!("{}{}", outcome.stdout, outcome.warnings);
//! assert_eq!(outcome.exit_status(), 0);
//! # Ok::<(), mdof_cli::CommandError>(())
//! ```

pub mod commands;
pub mod console;
pub mod error;
pub mod limits;
pub mod outcome;

pub use console::{Buffers, Console, Terminal};
pub use error::CommandError;
pub use outcome::{Outcome, Status};
