//! A progress line on standard error for work longer than a second, silent when standard
//! error is not a terminal (so logs, pipes and tests never see it).

use std::io::{IsTerminal, Write};
use std::time::{Duration, Instant};

pub(crate) struct Progress {
    start: Instant,
    terminal: bool,
    shown: bool,
}

impl Default for Progress {
    fn default() -> Self {
        Progress {
            start: Instant::now(),
            terminal: std::io::stderr().is_terminal(),
            shown: false,
        }
    }
}

impl Progress {
    /// Show `what: done/total` once a second has passed.
    pub(crate) fn update(&mut self, what: &str, done: usize, total: usize) {
        if !self.terminal || self.start.elapsed() < Duration::from_secs(1) {
            return;
        }
        let width = 30;
        let filled = (done * width).checked_div(total).unwrap_or(0).min(width);
        let line = format!(
            "\r{what:<28} [{}{}] {done}/{total}  {:.1} s",
            "#".repeat(filled),
            "-".repeat(width - filled),
            self.start.elapsed().as_secs_f64()
        );
        let mut err = std::io::stderr();
        let _ = err.write_all(line.as_bytes());
        let _ = err.flush();
        self.shown = true;
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        if self.shown {
            let _ = std::io::stderr().write_all(format!("\r{:79}\r", "").as_bytes());
        }
    }
}
