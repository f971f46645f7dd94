//! Work budgets for exact computations. A computation run by [`run`] is stopped once it
//! has done more work than its [`Budget`] allows (or, as a backstop, once its deadline
//! passes), and `run` returns [`Exceeded`] instead of its value: expansion, powers,
//! products, divisions, GCDs, factorisation, root isolation and substitution all charge
//! the innermost budget as they go, so no exact operation can hang or exhaust memory.
//!
//! Work is counted in units of about one term product of machine-size coefficients
//! (a product of big coefficients costs its limbs), so a budget of work is deterministic:
//! the same input is cut at the same place on any machine. Budgets nest: an inner one
//! never has more than what remains of the outer one, and its work is charged to it.
//! Outside any `run` nothing is counted.
//!
//! Memory is budgeted too, where asked ([`Budget::memory`]): the bytes the computation's
//! thread holds are counted by [`Counting`] (the binary's global allocator), checked at every
//! charge, and a computation about to make a large allocation first asks [`reserve`]
//! whether it fits. Without `Counting` installed only the estimates given to `reserve` count.
//!
//! Stopping is by unwinding with a private payload (`std::panic::resume_unwind`, which
//! runs no panic hook) caught by `run`: the algebra keeps its plain signatures, and no
//! lock is held where work is charged.
//!
//! ```
//! use mdof_algebra::budget::{self, Budget};
//! use mdof_algebra::RatFunc;
//! let x: RatFunc = "a + b + c".parse().unwrap();
//! let small = budget::run(Budget::work(1_000), || x.pow(40));
//! assert!(small.is_err());
//! let large = budget::run(Budget::work(100_000_000), || x.pow(4));
//! assert_eq!(large.unwrap().unwrap().num().len(), 15);
//! ```

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::{Cell, RefCell};
use std::fmt;
use std::panic::{self, AssertUnwindSafe};
use std::time::{Duration, Instant};

/// Which limit stopped a computation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    /// The count of work units.
    Work,
    /// The deadline (a backstop for work the count does not see).
    Time,
    /// The memory the computation may hold.
    Memory,
}

/// A computation stopped by its budget.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Exceeded {
    /// The limit that was reached.
    pub limit: Limit,
}

impl fmt::Display for Exceeded {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.limit {
            Limit::Work => write!(f, "the exact computation exceeded its work budget"),
            Limit::Time => write!(f, "the exact computation exceeded its time budget"),
            Limit::Memory => write!(f, "the computation exceeded its memory budget"),
        }
    }
}

impl std::error::Error for Exceeded {}

/// How much a computation may do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Budget {
    /// Work units (about one term product each).
    pub work: u64,
    /// Wall-clock time, when limited.
    pub time: Option<Duration>,
    /// Bytes the computation may hold at once (beyond what its thread held when it
    /// started), when limited.
    pub memory: Option<u64>,
}

impl Budget {
    /// A budget of work alone.
    pub fn work(work: u64) -> Budget {
        Budget {
            work,
            time: None,
            memory: None,
        }
    }
    /// The same budget with a deadline as well.
    pub fn within(self, time: Duration) -> Budget {
        Budget {
            time: Some(time),
            ..self
        }
    }
    /// The same budget holding at most `bytes` of memory as well.
    pub fn memory(self, bytes: u64) -> Budget {
        Budget {
            memory: Some(bytes),
            ..self
        }
    }
}

/// How many work units pass between two looks at the clock (a few milliseconds of work).
const CLOCK_EVERY: u64 = 1 << 12;

struct Frame {
    remaining: u64,
    used: u64,
    deadline: Option<Instant>,
    until_clock: u64,
    /// The most bytes the thread may hold ([`held`]) inside this frame.
    ceiling: Option<i64>,
}

thread_local! {
    static FRAMES: RefCell<Vec<Frame>> = const { RefCell::new(Vec::new()) };
    /// Bytes allocated by this thread and not freed, less what it freed of other threads'.
    static HELD: Cell<i64> = const { Cell::new(0) };
}

/// A global allocator: the system's, counting the bytes each thread holds, so that
/// [`Budget::memory`] sees what a computation allocates. Install it in a binary with
/// `#[global_allocator] static A: mdof_algebra::budget::Counting = Counting;`.
pub struct Counting;

fn count(delta: i64) {
    // a thread being torn down has no count to keep
    let _ = HELD.try_with(|h| h.set(h.get().wrapping_add(delta)));
}

// SAFETY: every call is passed on to the system allocator unchanged; only a thread-local
// counter (no allocation, no destructor) is updated.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = System.alloc(layout);
        if !p.is_null() {
            count(layout.size() as i64);
        }
        p
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let p = System.alloc_zeroed(layout);
        if !p.is_null() {
            count(layout.size() as i64);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout);
        count(-(layout.size() as i64));
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = System.realloc(ptr, layout, new_size);
        if !p.is_null() {
            count(new_size as i64 - layout.size() as i64);
        }
        p
    }
}

/// The bytes the current thread holds, as [`Counting`] counts them (0 without it).
pub fn held() -> i64 {
    HELD.try_with(Cell::get).unwrap_or(0)
}

/// The deadline or the memory of the innermost budget, when it has passed or is over.
fn over_time_or_memory() -> Option<Limit> {
    FRAMES.with(|frames| {
        let frames = frames.borrow();
        let frame = frames.last()?;
        if frame.ceiling.is_some_and(|c| held() > c) {
            return Some(Limit::Memory);
        }
        frame
            .deadline
            .is_some_and(|d| Instant::now() >= d)
            .then_some(Limit::Time)
    })
}

/// Stops the innermost computation when its deadline has passed or its memory is over.
fn stop_if_over() {
    if let Some(limit) = over_time_or_memory() {
        panic::resume_unwind(Box::new(Exceeded { limit }));
    }
}

/// Runs `f` under `budget` (and under what remains of any enclosing budget): its value,
/// or `Exceeded` when it does more work than allowed. A panic in `f` is not caught.
///
/// The deadline and the memory of an enclosing budget stop the enclosing computation, not
/// only this one: `run` starts nothing once they are spent, and when they stop `f` they
/// stop its caller too (as if it had looked at them itself), so that work which absorbs
/// its own budget's limits (a stage left out, an expression refused) never outlasts the
/// deadline of the whole. Its own work limit and deadline are returned as `Exceeded`.
pub fn run<T>(budget: Budget, f: impl FnOnce() -> T) -> Result<T, Exceeded> {
    stop_if_over();
    FRAMES.with(|frames| {
        let mut frames = frames.borrow_mut();
        let parent = frames.last();
        let now = Instant::now();
        let own_deadline = budget.time.and_then(|t| now.checked_add(t));
        let deadline = match (parent.and_then(|p| p.deadline), own_deadline) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        let remaining = parent.map_or(budget.work, |p| p.remaining.min(budget.work));
        let own_ceiling = budget
            .memory
            .map(|m| held().saturating_add(i64::try_from(m).unwrap_or(i64::MAX)));
        let ceiling = match (parent.and_then(|p| p.ceiling), own_ceiling) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        frames.push(Frame {
            remaining,
            used: 0,
            deadline,
            until_clock: CLOCK_EVERY,
            ceiling,
        });
    });
    let outcome = panic::catch_unwind(AssertUnwindSafe(f));
    FRAMES.with(|frames| {
        let mut frames = frames.borrow_mut();
        let used = frames.pop().map_or(0, |f| f.used);
        if let Some(parent) = frames.last_mut() {
            parent.remaining = parent.remaining.saturating_sub(used);
            parent.used = parent.used.saturating_add(used);
        }
    });
    match outcome {
        Ok(value) => Ok(value),
        Err(payload) => match payload.downcast::<Exceeded>() {
            Ok(exceeded) => {
                if exceeded.limit != Limit::Work {
                    // the enclosing budget's deadline or memory: the caller stops too
                    stop_if_over();
                }
                Err(*exceeded)
            }
            Err(other) => panic::resume_unwind(other),
        },
    }
}

/// Charges `units` of work to the innermost budget; stops the computation when it is
/// spent or its deadline has passed. Free outside any budget.
pub fn charge(units: u64) {
    let stop = FRAMES.with(|frames| {
        let mut frames = frames.borrow_mut();
        let frame = frames.last_mut()?;
        if frame.remaining < units {
            frame.used = frame.used.saturating_add(frame.remaining);
            frame.remaining = 0;
            return Some(Limit::Work);
        }
        frame.remaining -= units;
        frame.used = frame.used.saturating_add(units);
        if frame.ceiling.is_some_and(|c| held() > c) {
            return Some(Limit::Memory);
        }
        if frame.until_clock > units {
            frame.until_clock -= units;
            return None;
        }
        frame.until_clock = CLOCK_EVERY;
        match frame.deadline {
            Some(d) if Instant::now() >= d => Some(Limit::Time),
            _ => None,
        }
    });
    if let Some(limit) = stop {
        panic::resume_unwind(Box::new(Exceeded { limit }));
    }
}

/// Stops the computation, as a spent budget does, when `bytes` more would not fit in the
/// memory of the innermost budget (or its deadline has passed): called before an allocation
/// that could be large, with an estimate of its size. Free outside any budget.
pub fn reserve(bytes: u64) {
    let over = FRAMES.with(|frames| {
        let frames = frames.borrow();
        let wanted = held().saturating_add(i64::try_from(bytes).unwrap_or(i64::MAX));
        frames
            .last()
            .is_some_and(|f| f.ceiling.is_some_and(|c| wanted > c))
    });
    if over {
        panic::resume_unwind(Box::new(Exceeded {
            limit: Limit::Memory,
        }));
    }
    checkpoint();
}

/// Stops the computation when the deadline of its budget has passed or its memory is over
/// the limit, charging no work (so the same input is still cut at the same place): for
/// loops of floating-point work, called once per pass of a few microseconds or more. Free
/// outside any budget.
pub fn checkpoint() {
    stop_if_over();
}

/// Whether a computation under a budget would be stopped by it now (its deadline passed or
/// its memory over the limit), without stopping it: for work that must end cleanly at its
/// own pace. False outside any budget.
pub fn spent() -> bool {
    FRAMES.with(|frames| {
        let frames = frames.borrow();
        frames.last().is_some_and(|f| {
            f.remaining == 0
                || f.ceiling.is_some_and(|c| held() > c)
                || f.deadline.is_some_and(|d| Instant::now() >= d)
        })
    })
}

/// Passes a limit reached by an inner budget on to the enclosing one, for work that absorbs
/// its own work limit but not the deadline or the memory of the whole: stops the enclosing
/// computation with `e`. Outside any budget nothing happens.
pub fn pass_on(e: Exceeded) {
    if FRAMES.with(|frames| !frames.borrow().is_empty()) {
        panic::resume_unwind(Box::new(e));
    }
}

/// The work left in the innermost budget; None outside any budget.
pub fn remaining() -> Option<u64> {
    FRAMES.with(|frames| frames.borrow().last().map(|f| f.remaining))
}

/// The work charged so far to the innermost budget; None outside any budget.
pub fn used() -> Option<u64> {
    FRAMES.with(|frames| frames.borrow().last().map(|f| f.used))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn work_is_counted_and_stops_the_computation() {
        let r = run(Budget::work(10), || {
            for _ in 0..5 {
                charge(2);
            }
            used()
        });
        assert_eq!(r, Ok(Some(10)));
        let r = run(Budget::work(10), || {
            for _ in 0..6 {
                charge(2);
            }
        });
        assert_eq!(r, Err(Exceeded { limit: Limit::Work }));
        assert_eq!(remaining(), None);
        // free outside a budget
        charge(u64::MAX);
    }

    #[test]
    fn inner_budgets_draw_on_the_outer_one() {
        let r = run(Budget::work(100), || {
            let inner = run(Budget::work(1_000), || charge(60));
            assert!(inner.is_ok());
            assert_eq!(remaining(), Some(40));
            let inner = run(Budget::work(1_000), || charge(60));
            assert_eq!(inner, Err(Exceeded { limit: Limit::Work }));
            // the outer budget is spent too
            charge(1);
        });
        assert_eq!(r, Err(Exceeded { limit: Limit::Work }));
    }

    #[test]
    fn the_deadline_is_a_backstop() {
        let r = run(Budget::work(u64::MAX).within(Duration::ZERO), || loop {
            charge(1);
        });
        assert_eq!(r, Err(Exceeded { limit: Limit::Time }));
    }

    #[test]
    fn memory_is_budgeted_by_estimates() {
        let r = run(Budget::work(u64::MAX).memory(1 << 20), || reserve(1 << 30));
        assert_eq!(
            r,
            Err(Exceeded {
                limit: Limit::Memory
            })
        );
        let r = run(Budget::work(u64::MAX).memory(1 << 30), || reserve(1 << 20));
        assert_eq!(r, Ok(()));
        // the inner budget has no more than the outer one
        let r = run(Budget::work(u64::MAX).memory(1 << 20), || {
            run(Budget::work(10).memory(1 << 40), || reserve(1 << 30))
        });
        assert_eq!(
            r,
            Ok(Err(Exceeded {
                limit: Limit::Memory
            }))
        );
        reserve(u64::MAX);
    }

    #[test]
    fn the_deadline_of_the_whole_stops_the_work_that_absorbs_its_own_limits() {
        // the inner run's deadline is the outer one's: its caller, which would go on after
        // its own limit, is stopped too
        let mut after = false;
        let r = run(
            Budget::work(u64::MAX).within(Duration::from_millis(5)),
            || {
                let inner = run(Budget::work(u64::MAX), || loop {
                    charge(1);
                });
                after = true;
                inner
            },
        );
        assert_eq!(r, Err(Exceeded { limit: Limit::Time }));
        assert!(!after);
        // an inner run's own limits are its own
        let r = run(
            Budget::work(u64::MAX).within(Duration::from_secs(60)),
            || {
                let work = run(Budget::work(10), || loop {
                    charge(1);
                });
                let time = run(
                    Budget::work(u64::MAX).within(Duration::from_millis(2)),
                    || loop {
                        charge(1);
                    },
                );
                (work, time)
            },
        );
        assert_eq!(
            r,
            Ok((
                Err(Exceeded { limit: Limit::Work }),
                Err(Exceeded { limit: Limit::Time })
            ))
        );
        // nothing starts once the deadline has passed
        let mut started = false;
        let r = run(Budget::work(u64::MAX).within(Duration::ZERO), || {
            let _ = run(Budget::work(10), || started = true);
        });
        assert_eq!(r, Err(Exceeded { limit: Limit::Time }));
        assert!(!started);
    }

    #[test]
    fn other_panics_pass_through() {
        let r = panic::catch_unwind(|| run(Budget::work(10), || panic!("a bug")));
        assert!(r.is_err());
        assert_eq!(remaining(), None);
    }
}
