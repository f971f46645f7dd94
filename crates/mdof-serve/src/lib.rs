#![warn(missing_docs)]
//! `mdof serve`: the problems of a folder as course pages that check a student's working,
//! and a JSON API (`/api/check`, `/api/solve`). `server` owns the HTTP stack (hyper on a
//! single-threaded tokio runtime: connections, limits, the log line, shutdown), `routes`
//! the endpoints, `pool` the bounded pool of blocking workers that does the exact work,
//! `problems` the folder (names resolved by listing it), `api` the marking and solving,
//! `reply` the JSON errors and headers, `pages` the HTML pages, `form` percent-coding,
//! `memory` each request's share and the memory given back, `guard` the limits on heads and
//! on connections waiting for their clients.
//!
//! A course (`--course`): `course` reads the course file, `clock` its dates, `students`
//! the roster and the links' tokens, `storage` the SQLite records, `classroom` the course
//! while it is served (who is asking), `course_routes` its endpoints, `course_pages` its
//! pages, `attempts` marking, storing and showing an attempt, `admin` the lecturer's pages,
//! `records` the commands beside the server (`links`, `export`, `backup`), `forgiving`
//! the typing of phones (curly quotes, the minus sign, non-breaking spaces).

mod admin;
mod api;
mod attempts;
mod classroom;
pub mod clock;
pub mod course;
mod course_pages;
mod course_routes;
mod forgiving;
mod form;
mod guard;
mod hints;
mod memory;
mod pages;
mod pool;
mod problems;
pub mod records;
mod reply;
mod routes;
mod server;
pub mod storage;
pub mod students;

use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

/// The largest request body, in bytes (1 MiB, the size of the largest problem file).
pub(crate) const MAX_BODY_BYTES: usize = mdof_input::diagnostic::MAX_FILE_BYTES as usize;
/// The default wall-clock budget of a request.
pub const DEFAULT_BUDGET_SECONDS: f64 = 10.0;
pub use memory::DEFAULT_MEMORY_MB;
/// The default number of requests that may wait for a worker.
pub const DEFAULT_QUEUE: usize = 64;

/// How the server is run (`mdof serve`'s flags).
#[derive(Clone, Debug)]
pub struct Options {
    /// The folder of problem files.
    pub problems: PathBuf,
    /// Where to listen (loopback by default).
    pub addr: SocketAddr,
    /// Serve `/problems/NAME/key`.
    pub show_keys: bool,
    /// Serve `/playground` and `/api/solve`.
    pub playground: bool,
    /// The number of blocking workers.
    pub workers: usize,
    /// The number of requests that may wait for a worker.
    pub queue: usize,
    /// The wall-clock budget of a request's work.
    pub budget: Duration,
    /// The bytes a request's work may hold.
    pub memory: u64,
    /// The address space the process may use, in bytes (None: unlimited): the workers'
    /// memory and stacks must fit in it.
    pub address_space: Option<u64>,
    /// The course served instead of the folder (`--course`), if any.
    pub course: Option<CourseOptions>,
}

/// A course served (`--course`): the course, the roster, where the records are kept, the
/// clock and the lecturer's token.
#[derive(Clone, Debug)]
pub struct CourseOptions {
    /// The course file as read.
    pub course: course::Course,
    /// The course file's folder (the problems' paths are resolved against it).
    pub folder: PathBuf,
    /// The students, when there is a roster (then attempts are stored).
    pub roster: Option<Vec<storage::Student>>,
    /// The data folder (`--data`).
    pub data: PathBuf,
    /// The clock (`--now` fixes it).
    pub clock: clock::Clock,
    /// The lecturer's token (`--admin-token-file`); None: one is made and printed.
    pub admin_token: Option<String>,
}

/// The default data folder.
pub const DEFAULT_DATA: &str = "mdof-data";

/// The number of workers by default: one per core.
pub fn default_workers() -> usize {
    std::thread::available_parallelism().map_or(2, |n| n.get())
}

/// Run the server until SIGTERM or Ctrl-C. An error (the folder unreadable, the address
/// taken) is a message for the user.
pub fn run(options: Options) -> Result<(), String> {
    server::run(options)
}
