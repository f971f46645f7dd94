//! Numeric eigen-solutions: the undamped generalised symmetric problem (`eigen`), the
//! damped state-space problem (`damped`), and the lowest modes of sparse models of any
//! size by shift-invert Lanczos (`sparse`). A dense solution first charges the budget for
//! its work and asks it for its memory ([`charge_dense`]), so that a model too large for
//! dense matrices stops at its budget instead of running on or exhausting memory.

pub mod damped;
pub mod eigen;
pub mod sparse;

/// Work units of one dense factorisation or eigen-solution of order n: about n^3 / 200 (a
/// unit being about a microsecond of work), so that what the budgets allow stays within a
/// fraction of a second of floating-point work; at least 1.
pub(crate) fn dense_units(n: usize) -> u64 {
    let n = n as u64;
    (n.saturating_mul(n).saturating_mul(n) / 200).max(1)
}

/// Charge the budget for a dense solution of order `n` holding `copies` matrices of
/// `entry_bytes` each, before any of it is allocated or computed: stops the computation (as
/// any budget does) when the work or the memory would not fit.
pub fn charge_dense(n: usize, copies: u64, entry_bytes: u64) {
    let n64 = n as u64;
    mdof_algebra::budget::reserve(
        n64.saturating_mul(n64)
            .saturating_mul(copies)
            .saturating_mul(entry_bytes),
    );
    mdof_algebra::budget::charge(dense_units(n));
}
