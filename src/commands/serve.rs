//! `mdof serve`: the problems of a folder as course pages and a JSON API, until the
//! server is stopped.

use crate::{CommandError, Outcome};
use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

/// The options of `mdof serve`.
#[derive(Clone, Debug)]
pub struct ServeOptions {
    /// The folder of problem files.
    pub problems: PathBuf,
    /// The address to listen on (port 0: any free port).
    pub addr: SocketAddr,
    /// Serve each problem's answer key.
    pub show_keys: bool,
    /// Serve the playground and `POST /api/solve`.
    pub playground: bool,
    /// The number of workers doing the exact work (None: one per core).
    pub workers: Option<usize>,
    /// How many requests may wait for a worker.
    pub queue: usize,
    /// The wall-clock budget of a request's work.
    pub budget: Duration,
    /// The memory a request's work may hold, in MiB.
    pub memory_mb: u64,
}

/// Serve until SIGTERM or Ctrl-C.
pub fn serve(options: &ServeOptions) -> Result<Outcome, CommandError> {
    let options = mdof_serve::Options {
        problems: options.problems.clone(),
        addr: options.addr,
        show_keys: options.show_keys,
        playground: options.playground,
        workers: options.workers.unwrap_or_else(mdof_serve::default_workers),
        queue: options.queue,
        budget: options.budget,
        memory: options.memory_mb << 20,
        address_space: crate::limits::address_space(),
    };
    mdof_serve::run(options).map_err(CommandError::Serve)?;
    Ok(Outcome::default())
}
