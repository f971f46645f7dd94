//! What keeps slow, idle and oversized clients from starving the others: every connection
//! waiting for its client (for a request head, for a request body, or idle between two
//! requests) is [`Tracked`] in the [`Waiting`] list with a deadline; past it, or when more
//! than [`MAX_WAITING`] connections wait and it has waited longest, the connection is closed.
//! A connection whose request is being worked on is not waiting and is never closed for it.
//! [`Guarded`] counts the bytes of each request head as they arrive and answers 431 once a
//! head passes [`MAX_HEAD_BYTES`], whatever hyper's buffers would take.

use std::collections::HashMap;
use std::io;
use std::pin::Pin;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::task::{Context, Poll};
use std::time::{Duration, Instant};
use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::net::TcpStream;
use tokio::sync::Notify;

/// The largest request head (request line and headers), in bytes.
pub(crate) const MAX_HEAD_BYTES: usize = 64 << 10;
/// The most connections waiting for their clients at once; past it the one that has waited
/// longest is closed.
pub(crate) const MAX_WAITING: usize = 256;
/// How long a client may take to send a request head, or stay idle between requests.
pub(crate) const HEAD_DEADLINE: Duration = Duration::from_secs(10);
/// How long a client may take to send a request body.
pub(crate) const BODY_DEADLINE: Duration = Duration::from_secs(30);

/// One connection as the waiting list knows it.
pub(crate) struct Tracked {
    id: u64,
    list: Arc<Waiting>,
    /// Told when the connection is to be closed.
    closed: Arc<Notify>,
    /// Incremented when a new request head is awaited, so the head's bytes count from 0.
    head: AtomicU64,
}

struct Entry {
    since: Instant,
    deadline: Instant,
    closed: Arc<Notify>,
}

/// The connections waiting for their clients.
#[derive(Default)]
pub(crate) struct Waiting {
    entries: Mutex<HashMap<u64, Entry>>,
    next: AtomicU64,
}

impl Waiting {
    fn lock(&self) -> MutexGuard<'_, HashMap<u64, Entry>> {
        self.entries.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// A new connection, waiting for its first head; the longest waiting one is closed if
    /// too many wait.
    pub(crate) fn accept(self: &Arc<Self>) -> Arc<Tracked> {
        let tracked = Arc::new(Tracked {
            id: self.next.fetch_add(1, Ordering::Relaxed),
            list: Arc::clone(self),
            closed: Arc::new(Notify::new()),
            head: AtomicU64::new(0),
        });
        tracked.wait(HEAD_DEADLINE);
        tracked
    }

    /// Close every connection past its deadline (called about once a second).
    pub(crate) fn sweep(&self) {
        let now = Instant::now();
        self.lock().retain(|_, e| {
            let keep = e.deadline > now;
            if !keep {
                e.closed.notify_one();
            }
            keep
        });
    }

    /// How many connections wait.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.lock().len()
    }
}

impl Tracked {
    /// The connection waits for its client, for at most `deadline`.
    fn wait(&self, deadline: Duration) {
        let now = Instant::now();
        let mut entries = self.list.lock();
        entries.insert(
            self.id,
            Entry {
                since: now,
                deadline: now + deadline,
                closed: Arc::clone(&self.closed),
            },
        );
        if entries.len() > MAX_WAITING {
            let oldest = entries
                .iter()
                .min_by_key(|(id, e)| (e.since, **id))
                .map(|(id, _)| *id);
            if let Some(e) = oldest.and_then(|id| entries.remove(&id)) {
                e.closed.notify_one();
            }
        }
    }

    /// The head has arrived and the request has a body: wait for it.
    pub(crate) fn wait_for_body(&self) {
        self.wait(BODY_DEADLINE);
    }

    /// The request is being worked on: the client owes nothing.
    pub(crate) fn busy(&self) {
        self.list.lock().remove(&self.id);
    }

    /// The request is answered: wait for the next head (or for the client to close).
    pub(crate) fn idle(&self) {
        self.head.fetch_add(1, Ordering::Relaxed);
        self.wait(HEAD_DEADLINE);
    }

    /// Resolves once the connection is to be closed (past its deadline, or pushed out).
    pub(crate) async fn closed(&self) {
        self.closed.notified().await;
    }
}

impl Drop for Tracked {
    fn drop(&mut self) {
        self.busy();
    }
}

/// The reply to a head over the limit, written by [`Guarded`] itself.
const TOO_LARGE: &[u8] = b"HTTP/1.1 431 Request Header Fields Too Large\r\ncontent-type: application/json\r\nconnection: close\r\ncontent-length: 118\r\n\r\n{\"error\":\"the request head is larger than the limit of 64 KiB\",\"help\":\"send fewer or shorter headers (cookies, say)\"}\n";

/// A connection's stream with its request heads counted: a head (up to its blank line)
/// longer than [`MAX_HEAD_BYTES`] is answered 431 and the connection closed.
pub(crate) struct Guarded {
    stream: TcpStream,
    tracked: Arc<Tracked>,
    /// The head being counted (`Tracked::head` when it began).
    head: u64,
    /// Bytes of this head so far.
    bytes: usize,
    /// How much of the blank line (`\r\n\r\n`) ends what has been read.
    matched: usize,
    /// The head has ended: the rest is body until the next head is awaited.
    ended: bool,
}

impl Guarded {
    pub(crate) fn new(stream: TcpStream, tracked: Arc<Tracked>) -> Guarded {
        Guarded {
            stream,
            tracked,
            head: 0,
            bytes: 0,
            matched: 0,
            ended: false,
        }
    }

    /// Count newly read bytes of a head; false once the head is over the limit.
    fn count(&mut self, new: &[u8]) -> bool {
        let head = self.tracked.head.load(Ordering::Relaxed);
        if head != self.head {
            (self.head, self.bytes, self.matched, self.ended) = (head, 0, 0, false);
        }
        if self.ended {
            return true;
        }
        const END: &[u8] = b"\r\n\r\n";
        for (i, &b) in new.iter().enumerate() {
            self.matched = match (b, self.matched) {
                (b'\r', 0 | 2) => self.matched + 1,
                (b'\n', 1 | 3) => self.matched + 1,
                (b'\r', _) => 1,
                _ => 0,
            };
            if self.matched == END.len() {
                self.ended = true;
                self.bytes += i + 1;
                return self.bytes <= MAX_HEAD_BYTES;
            }
        }
        self.bytes += new.len();
        self.bytes <= MAX_HEAD_BYTES
    }
}

impl AsyncRead for Guarded {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        let before = buf.filled().len();
        let polled = Pin::new(&mut self.stream).poll_read(cx, buf);
        if let Poll::Ready(Ok(())) = polled {
            let new = buf.filled()[before..].to_vec();
            if !self.count(&new) {
                // best effort: the client is told why before the connection closes
                let _ = self.stream.try_write(TOO_LARGE);
                super::server::log("- - 431 (a request head over 64 KiB)");
                return Poll::Ready(Err(io::Error::new(
                    io::ErrorKind::InvalidData,
                    "request head too large",
                )));
            }
        }
        polled
    }
}

impl AsyncWrite for Guarded {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<io::Result<usize>> {
        Pin::new(&mut self.stream).poll_write(cx, buf)
    }
    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.stream).poll_flush(cx)
    }
    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.stream).poll_shutdown(cx)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_longest_waiting_connection_is_closed_first() {
        let list = Arc::new(Waiting::default());
        let first = list.accept();
        let rest: Vec<_> = (0..MAX_WAITING).map(|_| list.accept()).collect();
        assert_eq!(list.len(), MAX_WAITING);
        // the first was pushed out and told
        let closed = first.closed.notified();
        tokio::pin!(closed);
        assert!(futures_ready(closed.as_mut()));
        rest[0].busy();
        assert_eq!(list.len(), MAX_WAITING - 1);
        drop(rest);
        assert_eq!(list.len(), 0);
    }

    /// Whether a future is ready at its first poll.
    fn futures_ready<F: std::future::Future>(f: Pin<&mut F>) -> bool {
        let waker = std::task::Waker::noop();
        let mut cx = Context::from_waker(waker);
        f.poll(&mut cx).is_ready()
    }
}
