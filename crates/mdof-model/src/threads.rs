//! The threads numeric work may use: the machine's cores, looked up once per process
//! (`std::thread::available_parallelism` reads the cgroup files at every call), and faer's
//! global parallelism given as a number of threads, so that a dense solve too small to
//! share starts no thread pool (faer's default, "as many threads as rayon's pool has",
//! starts the pool to ask it).

use std::sync::OnceLock;

/// The cores this process may use (at least 1), looked up once.
pub fn available() -> usize {
    static CORES: OnceLock<usize> = OnceLock::new();
    *CORES.get_or_init(|| std::thread::available_parallelism().map_or(1, |p| p.get()))
}

/// The threads rayon's global pool would have: `RAYON_NUM_THREADS` when it is a positive
/// number, else the cores.
pub fn pool_size() -> usize {
    std::env::var("RAYON_NUM_THREADS")
        .ok()
        .and_then(|v| v.parse::<usize>().ok())
        .filter(|&n| n > 0)
        .unwrap_or_else(available)
}

/// Set faer's global parallelism to [`pool_size`] threads: what its default means, without
/// starting rayon's pool before any work is shared. For a program's start (a library
/// leaves the global setting to its user).
pub fn defer_thread_pool() {
    faer::set_global_parallelism(faer::Par::rayon(pool_size()));
}
