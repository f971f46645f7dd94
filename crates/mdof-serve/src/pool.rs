//! The bounded pool of blocking workers that does the exact work of `mdof serve`: a fixed
//! number of threads (with the large stack the exact layer's recursion needs) fed by a
//! bounded queue. A job that does not fit in the queue is refused at once, so a busy server
//! answers 503 instead of piling up work; a job whose requester has gone is skipped.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::mpsc::{sync_channel, Receiver, SyncSender, TrySendError};
use std::sync::{Arc, Mutex};
use tokio::sync::oneshot;

/// The stack of a worker: expressions are walked recursively (see `main.rs`).
const STACK_BYTES: usize = 256 << 20;

type Job = Box<dyn FnOnce() + Send>;

/// The workers and their queue. Dropping the pool lets the workers finish the jobs queued
/// and stop.
pub(crate) struct Pool {
    queue: SyncSender<Job>,
    /// The number of workers.
    pub(crate) workers: usize,
    /// The number of jobs that may wait for a worker.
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
    /// Start `workers` threads with a queue of `capacity` jobs.
    pub(crate) fn new(workers: usize, capacity: usize) -> std::io::Result<Pool> {
        let (queue, jobs) = sync_channel::<Job>(capacity);
        let jobs = Arc::new(Mutex::new(jobs));
        for i in 0..workers {
            let jobs = Arc::clone(&jobs);
            std::thread::Builder::new()
                .name(format!("mdof-worker-{i}"))
                .stack_size(STACK_BYTES)
                .spawn(move || work(&jobs))?;
        }
        Ok(Pool {
            queue,
            workers,
            capacity,
        })
    }

    /// Queue `f`. [`Full`] when the queue has no room.
    pub(crate) fn submit<T: Send + 'static>(
        &self,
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
        match self.queue.try_send(job) {
            Ok(()) => Ok(Ticket { started, done }),
            Err(TrySendError::Full(_) | TrySendError::Disconnected(_)) => Err(Full),
        }
    }
}

fn work(jobs: &Mutex<Receiver<Job>>) {
    loop {
        // the lock is held only while waiting for the next job, never while working
        let next = match jobs.lock() {
            Ok(queue) => queue.recv(),
            Err(_) => return,
        };
        match next {
            Ok(job) => job(),
            Err(_) => return,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn a_full_queue_refuses_and_the_jobs_taken_finish() {
        let pool = Pool::new(1, 1).unwrap();
        let (release, wait) = std::sync::mpsc::channel::<()>();
        let first = pool
            .submit(move || {
                wait.recv_timeout(Duration::from_secs(10)).ok();
                1
            })
            .unwrap();
        // the worker has the first job once the queue has room again
        let mut second = None;
        for _ in 0..1000 {
            if let Ok(rx) = pool.submit(|| 2) {
                second = Some(rx);
                break;
            }
            std::thread::sleep(Duration::from_millis(1));
        }
        let second = second.expect("the queue takes a job while the worker is busy");
        assert!(pool.submit(|| 3).is_err(), "a third job does not fit");
        release.send(()).unwrap();
        assert_eq!(first.done.blocking_recv().unwrap().unwrap(), 1);
        assert_eq!(second.done.blocking_recv().unwrap().unwrap(), 2);
    }

    #[test]
    fn a_panicking_job_is_reported_and_the_worker_goes_on() {
        let pool = Pool::new(1, 4).unwrap();
        let bad = pool.submit(|| -> u8 { std::panic::resume_unwind(Box::new(0u8)) });
        assert!(bad.unwrap().done.blocking_recv().unwrap().is_err());
        let good = pool.submit(|| 7u8).unwrap();
        assert_eq!(good.done.blocking_recv().unwrap().unwrap(), 7);
    }
}
