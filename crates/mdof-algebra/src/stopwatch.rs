//! Where the time of a run goes: named phases timed with [`time`] and summed per name, printed
//! on standard error at the end of the run by [`report`] when the environment variable
//! `MDOF_TIMINGS` is set (`MDOF_TIMINGS=1 mdof solve big.toml`). Without it nothing is
//! measured beyond one environment lookup, and nothing is ever printed to standard output, so
//! the outputs do not depend on it.

use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// 0 not looked up yet, 1 off, 2 on.
static STATE: AtomicU8 = AtomicU8::new(0);
static PHASES: Mutex<Vec<(&'static str, f64, u64)>> = Mutex::new(Vec::new());

/// Whether phases are timed in this process (`MDOF_TIMINGS` set and not "0").
pub fn enabled() -> bool {
    match STATE.load(Ordering::Relaxed) {
        0 => {
            let on = std::env::var_os("MDOF_TIMINGS").is_some_and(|v| v != "0");
            STATE.store(if on { 2 } else { 1 }, Ordering::Relaxed);
            on
        }
        s => s == 2,
    }
}

/// Run `work`, adding its wall time to the phase `name` when timing is enabled.
pub fn time<T>(name: &'static str, work: impl FnOnce() -> T) -> T {
    if !enabled() {
        return work();
    }
    let start = Instant::now();
    let out = work();
    add(name, start.elapsed().as_secs_f64());
    out
}

/// Add `seconds` to the phase `name` (one more call of it).
pub fn add(name: &'static str, seconds: f64) {
    if !enabled() {
        return;
    }
    let mut phases = PHASES.lock().unwrap_or_else(|p| p.into_inner());
    match phases.iter_mut().find(|p| p.0 == name) {
        Some(p) => {
            p.1 += seconds;
            p.2 += 1;
        }
        None => phases.push((name, seconds, 1)),
    }
}

/// The phases so far, in the order first seen: (name, seconds, calls).
pub fn phases() -> Vec<(&'static str, f64, u64)> {
    PHASES.lock().unwrap_or_else(|p| p.into_inner()).clone()
}

/// Print the phases on standard error, one a line, when timing is enabled.
pub fn report() {
    if !enabled() {
        return;
    }
    for (name, seconds, calls) in phases() {
        eprintln!("mdof timing: {name:<32} {seconds:8.3} s  ({calls} calls)");
    }
}
