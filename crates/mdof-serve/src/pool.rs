//! The bounded pool of blocking workers that does the exact work of `mdof serve`: a fixed
//! number of threads (with the large stack the exact layer's recursion needs) fed by two
//! bounded queues, one per [`Lane`]. Work on the folder's problems (marking, pages, keys:
//! quick, their analyses kept) is taken first; work on a posted problem (the playground,
//! `/api/solve`: anything a stranger sends) never holds more than all workers but one, so
//! a flood of hostile posts cannot keep a student's check waiting. A job that does not fit
//! in its queue is refused at once, so a busy server answers 503 instead of piling up work;
//! a job whose requester has gone is skipped; after each job the memory it freed is given
//! back to the system. The first thread takes quick work only and the others, which take
//! posted work too, run at a lower priority (nice 10), so that on a busy machine a
//! student's check is scheduled before a stranger's exact work; there are always at least
//! two threads, so that with `--workers 1` a check never waits behind a posted solve.

use std::collections::VecDeque;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use tokio::sync::oneshot;

/// The stack of a worker: expressions are walked recursively (see `main.rs`).
pub(crate) const STACK_BYTES: usize = 256 << 20;

type Job = Box<dyn FnOnce() + Send>;

/// Which queue a job waits in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Lane {
    /// Work on the folder's problems.
    Quick,
    /// Work on a problem posted by a client.
    Posted,
}

/// The queues and how many posted jobs are running.
#[derive(Default)]
struct Queues {
    quick: VecDeque<Job>,
    posted: VecDeque<Job>,
    posted_running: usize,
    closed: bool,
}

struct Shared {
    queues: Mutex<Queues>,
    ready: Condvar,
    /// The most posted jobs running at once.
    posted_limit: usize,
}

impl Shared {
    fn lock(&self) -> MutexGuard<'_, Queues> {
        self.queues.lock().unwrap_or_else(|p| p.into_inner())
    }
}

/// The workers and their queues. Dropping the pool lets the workers finish the jobs queued
/// and stop.
pub(crate) struct Pool {
    shared: Arc<Shared>,
    /// The number of workers.
    pub(crate) workers: usize,
    /// The number of jobs that may wait for a worker, in each lane.
    pub(crate) capacity: usize,
}

/// The queue is full: the job was not taken.
#[derive(Debug)]
pub(crate) struct Full;

/// A queued job: word when a worker starts it, and its value (or [`Panicked`]).
pub(crate) struct Ticket<T> {
    pub(crate) started: oneshot::Receiver<()>,
    pub(crate) done: oneshot::Receiver<Result<T, Panicked>>,
}

/// A job ended by a panic (a bug), already reported by the panic hook.
#[derive(Debug)]
pub(crate) struct Panicked;

impl Pool {
    /// Start the threads of `workers` workers (see [`threads`]) with queues of `capacity`
    /// jobs each.
    pub(crate) fn new(workers: usize, capacity: usize) -> std::io::Result<Pool> {
        let threads = threads(workers);
        let shared = Arc::new(Shared {
            queues: Mutex::new(Queues::default()),
            ready: Condvar::new(),
            posted_limit: threads - 1,
        });
        for i in 0..threads {
            let shared = Arc::clone(&shared);
            // the first takes quick work only; the others posted work too, at a lower priority
            let posts = i > 0;
            std::thread::Builder::new()
                .name(format!("mdof-worker-{i}"))
                .stack_size(STACK_BYTES)
                .spawn(move || {
                    if posts {
                        lower_priority();
                    }
                    work(&shared, posts)
                })?;
        }
        Ok(Pool {
            shared,
            workers,
            capacity,
        })
    }

    /// Queue `f` in `lane`. [`Full`] when its queue has no room.
    pub(crate) fn submit<T: Send + 'static>(
        &self,
        lane: Lane,
        f: impl FnOnce() -> T + Send + 'static,
    ) -> Result<Ticket<T>, Full> {
        let (started_tx, started) = oneshot::channel();
        let (tx, done) = oneshot::channel();
        let job: Job = Box::new(move || {
            // the client has gone (disconnected, or gave up while this waited)
            if tx.is_closed() {
                return;
            }
            let _ = started_tx.send(());
            let value = catch_unwind(AssertUnwindSafe(f)).map_err(|_| Panicked);
            let _ = tx.send(value);
        });
        let mut queues = self.shared.lock();
        let queue = match lane {
            Lane::Quick => &mut queues.quick,
            Lane::Posted => &mut queues.posted,
        };
        if queue.len() >= self.capacity {
            return Err(Full);
        }
        queue.push_back(job);
        drop(queues);
        // every worker: the one woken must be one that may take this lane
        self.shared.ready.notify_all();
        Ok(Ticket { started, done })
    }
}

impl Drop for Pool {
    fn drop(&mut self) {
        self.shared.lock().closed = true;
        self.shared.ready.notify_all();
    }
}

/// The threads of a pool of `workers` workers: as many, but at least two, so that posted
/// work always has a thread and a quick job never waits behind it (`--workers 1` is one
/// worker for the folder's problems and one for posted ones).
pub(crate) fn threads(workers: usize) -> usize {
    workers.max(2)
}

/// This thread's scheduling priority lowered to nice 10 (Linux: per thread), where the
/// system allows it; nothing otherwise.
fn lower_priority() {
    #[cfg(target_os = "linux")]
    // SAFETY: gettid and setpriority act on this thread only and take plain integers.
    unsafe {
        let tid = libc::syscall(libc::SYS_gettid) as libc::id_t;
        libc::setpriority(libc::PRIO_PROCESS, tid, 10);
    }
}

/// The next job a worker may take: a quick one first, a posted one (for a worker that
/// `posts`) while fewer than the limit run; None once the pool is dropped and its queues
/// are empty.
fn next(shared: &Shared, posts: bool) -> Option<(Job, Lane)> {
    let mut queues = shared.lock();
    loop {
        if let Some(job) = queues.quick.pop_front() {
            return Some((job, Lane::Quick));
        }
        if posts && queues.posted_running < shared.posted_limit {
            if let Some(job) = queues.posted.pop_front() {
                queues.posted_running += 1;
                return Some((job, Lane::Posted));
            }
        }
        if queues.closed && queues.quick.is_empty() && (!posts || queues.posted.is_empty()) {
            return None;
        }
        queues = shared.ready.wait(queues).unwrap_or_else(|p| p.into_inner());
    }
}

fn work(shared: &Shared, posts: bool) {
    // the lock is held only while waiting for the next job, never while working
    while let Some((job, lane)) = next(shared, posts) {
        job();
        crate::memory::give_back();
        if lane == Lane::Posted {
            shared.lock().posted_running -= 1;
            // a posted job may be waiting for this slot
            shared.ready.notify_all();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn a_full_queue_refuses_and_the_jobs_taken_finish() {
        // one worker is two threads (see `threads`), each held by a job
        let pool = Pool::new(1, 1).unwrap();
        assert_eq!(threads(1), 2);
        let (release, wait) = std::sync::mpsc::channel::<()>();
        let wait = Arc::new(Mutex::new(wait));
        let held = |n: u8| {
            let wait = Arc::clone(&wait);
            move || {
                let _ = wait.lock().unwrap().recv_timeout(Duration::from_secs(10));
                n
            }
        };
        let first = pool.submit(Lane::Quick, held(1)).unwrap();
        // the threads have taken the first two once the queue has room again
        let mut taken = Vec::new();
        for _ in 0..2000 {
            if taken.len() == 2 {
                break;
            }
            if let Ok(rx) = pool.submit(Lane::Quick, held(2 + taken.len() as u8)) {
                taken.push(rx);
            }
            std::thread::sleep(Duration::from_millis(1));
        }
        assert_eq!(
            taken.len(),
            2,
            "the queue takes a job while both threads are busy"
        );
        assert!(
            pool.submit(Lane::Quick, || 9).is_err(),
            "a fourth job does not fit"
        );
        for _ in 0..3 {
            release.send(()).unwrap();
        }
        assert_eq!(first.done.blocking_recv().unwrap().unwrap(), 1);
        let mut rest: Vec<u8> = taken
            .into_iter()
            .map(|t| t.done.blocking_recv().unwrap().unwrap())
            .collect();
        rest.sort();
        assert_eq!(rest, [2, 3]);
    }

    #[test]
    fn a_panicking_job_is_reported_and_the_worker_goes_on() {
        let pool = Pool::new(1, 4).unwrap();
        let bad = pool.submit(Lane::Quick, || -> u8 {
            std::panic::resume_unwind(Box::new(0u8))
        });
        assert!(bad.unwrap().done.blocking_recv().unwrap().is_err());
        let good = pool.submit(Lane::Posted, || 7u8).unwrap();
        assert_eq!(good.done.blocking_recv().unwrap().unwrap(), 7);
    }

    #[test]
    fn posted_work_leaves_a_worker_for_quick_work() {
        let pool = Pool::new(2, 8).unwrap();
        let (release, wait) = std::sync::mpsc::channel::<()>();
        let wait = Arc::new(Mutex::new(wait));
        let mut posted = Vec::new();
        for _ in 0..3 {
            let wait = Arc::clone(&wait);
            posted.push(
                pool.submit(Lane::Posted, move || {
                    let _ = wait.lock().unwrap().recv_timeout(Duration::from_secs(10));
                })
                .unwrap(),
            );
        }
        // one posted job runs, the others wait; a quick one runs beside it
        let quick = pool.submit(Lane::Quick, || 5).unwrap();
        assert_eq!(quick.done.blocking_recv().unwrap().unwrap(), 5);
        for _ in 0..3 {
            release.send(()).unwrap();
        }
        for p in posted {
            p.done.blocking_recv().unwrap().unwrap();
        }
    }
}
