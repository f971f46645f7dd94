//! The HTTP stack: hyper's HTTP/1.1 server on a single-threaded tokio runtime (the exact
//! work is on the worker pool, so this thread only moves bytes and answers `/healthz` at
//! once), with a cap on open connections, the connections waiting for their clients
//! bounded and given deadlines (`guard`), request heads limited to 64 KiB, one log line per
//! request on standard error and a graceful shutdown on SIGTERM or Ctrl-C.

use super::guard::{Guarded, Tracked, Waiting, HEAD_DEADLINE, MAX_HEAD_BYTES};
use super::pool::Pool;
use super::problems::Library;
use super::{reply, routes, Options};
use hyper::body::Incoming;
use hyper::server::conn::http1;
use hyper::service::service_fn;
use hyper::{Request, Response};
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::server::graceful::GracefulShutdown;
use mdof_input::diagnostic::{describe_io, printable};
use std::convert::Infallible;
use std::sync::Arc;
use std::time::{Duration, Instant};
use tokio::net::TcpListener;
use tokio::sync::Semaphore;

/// What every request sees.
pub(crate) struct State {
    pub(crate) options: Options,
    pub(crate) library: Library,
    pub(crate) pool: Pool,
    /// The course served, if any (`--course`).
    pub(crate) course: Option<Arc<super::classroom::Classroom>>,
}

/// The most connections open at once; more wait in the listen backlog.
const MAX_CONNECTIONS: usize = 1024;
/// How long the requests in progress may take to finish after a shutdown signal, beyond
/// the budget of a request.
const SHUTDOWN_GRACE: Duration = Duration::from_secs(5);

pub(crate) fn run(options: Options) -> Result<(), String> {
    if let Some(limit) = options.address_space {
        super::memory::fits(super::pool::threads(options.workers), options.memory, limit)?;
    }
    let (library, course, admin) = super::course_routes::open(&options)?;
    let pool = Pool::new(options.workers, options.queue)
        .map_err(|e| format!("cannot start the workers: {}", describe_io(&e)))?;
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .map_err(|e| format!("cannot start the server: {}", describe_io(&e)))?;
    let state = Arc::new(State {
        options,
        library,
        pool,
        course,
    });
    runtime.block_on(serve(state, admin))
}

async fn serve(state: Arc<State>, admin: Option<String>) -> Result<(), String> {
    let addr = state.options.addr;
    // the signals first: a SIGTERM right after the address is printed must stop the server
    let mut stop = std::pin::pin!(shutdown_signal()?);
    let listener = TcpListener::bind(addr)
        .await
        .map_err(|e| format!("cannot listen on {addr}: {}", describe_io(&e)))?;
    let local = listener
        .local_addr()
        .map_err(|e| format!("cannot listen on {addr}: {}", describe_io(&e)))?;
    let count = state.library.list().map_or(0, |l| l.len());
    log(&format!(
        "mdof serve: listening on http://{local} ({count} problem{} from {}, {} worker{})",
        if count == 1 { "" } else { "s" },
        printable(&state.library.dir().display().to_string()),
        state.pool.workers,
        if state.pool.workers == 1 { "" } else { "s" },
    ));
    super::course_routes::announce(&state, local, admin.as_deref(), log);
    if !local.ip().is_loopback() {
        log(&format!("mdof serve: warning: {} is reachable from other machines and the server has no TLS: put a reverse proxy with TLS in front of it (README.md)", local.ip()));
    }
    let graceful = GracefulShutdown::new();
    let connections = Arc::new(Semaphore::new(MAX_CONNECTIONS));
    let waiting = Arc::new(Waiting::default());
    let sweeper = {
        let waiting = Arc::clone(&waiting);
        tokio::spawn(async move {
            let mut every = tokio::time::interval(Duration::from_millis(500));
            loop {
                every.tick().await;
                waiting.sweep();
            }
        })
    };
    loop {
        let permit = tokio::select! {
            p = Arc::clone(&connections).acquire_owned() => match p {
                Ok(p) => p,
                Err(_) => break,
            },
            () = &mut stop => break,
        };
        let stream = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok((stream, _)) => stream,
                Err(e) => {
                    // out of file descriptors, say: wait rather than spin
                    log(&format!("mdof serve: cannot accept a connection: {}", describe_io(&e)));
                    tokio::time::sleep(Duration::from_millis(100)).await;
                    continue;
                }
            },
            () = &mut stop => break,
        };
        let _ = stream.set_nodelay(true);
        let tracked = waiting.accept();
        let st = Arc::clone(&state);
        let on_request = Arc::clone(&tracked);
        let service = service_fn(move |req| {
            let st = Arc::clone(&st);
            let tracked = Arc::clone(&on_request);
            async move { Ok::<_, Infallible>(handle(st, tracked, req).await) }
        });
        let conn = http1::Builder::new()
            .timer(TokioTimer::new())
            .header_read_timeout(HEAD_DEADLINE)
            .max_buf_size(MAX_HEAD_BYTES)
            .serve_connection(
                TokioIo::new(Guarded::new(stream, Arc::clone(&tracked))),
                service,
            );
        let conn = graceful.watch(conn);
        tokio::spawn(async move {
            tokio::select! {
                _ = conn => {}
                () = tracked.closed() => {}
            }
            drop(tracked);
            drop(permit);
        });
    }
    sweeper.abort();
    drop(listener);
    log("mdof serve: stopping: no new connections; finishing the requests in progress");
    let grace = state.options.budget * 2 + SHUTDOWN_GRACE;
    tokio::select! {
        () = graceful.shutdown() => {}
        () = tokio::time::sleep(grace) => {
            log(&format!("mdof serve: requests still open after {} s are dropped", reply::seconds(grace)));
        }
    }
    log("mdof serve: stopped");
    Ok(())
}

/// SIGTERM or SIGINT (Ctrl-C), registered now.
fn shutdown_signal() -> Result<impl std::future::Future<Output = ()>, String> {
    use tokio::signal::unix::{signal, SignalKind};
    let fail = |e: std::io::Error| format!("cannot handle signals: {}", describe_io(&e));
    let mut term = signal(SignalKind::terminate()).map_err(fail)?;
    let mut interrupt = signal(SignalKind::interrupt()).map_err(fail)?;
    Ok(async move {
        tokio::select! {
            _ = term.recv() => {}
            _ = interrupt.recv() => {}
        }
    })
}

/// One request: routed, given the common headers, logged. Its connection waits for the body
/// (if it has one) under the body's deadline, is busy while the request is worked on, and
/// idle under the head's deadline once it is answered.
async fn handle(
    state: Arc<State>,
    tracked: Arc<Tracked>,
    mut req: Request<Incoming>,
) -> Response<reply::Body> {
    if hyper::body::Body::is_end_stream(req.body()) {
        tracked.busy();
    } else {
        tracked.wait_for_body();
    }
    req.extensions_mut().insert(Arc::clone(&tracked));
    let mut line = LogLine {
        method: req.method().to_string(),
        path: super::course_routes::logged_path(req.uri().path()),
        started: Instant::now(),
        status: None,
    };
    let mut response = routes::route(&state, req).await;
    reply::secure(&mut response);
    line.status = Some(response.status().as_u16());
    tracked.idle();
    response
}

/// The log line of a request, written when it is answered or when its client goes away
/// first (status `-`).
struct LogLine {
    method: String,
    path: String,
    started: Instant,
    status: Option<u16>,
}

impl Drop for LogLine {
    fn drop(&mut self) {
        let ms = self.started.elapsed().as_secs_f64() * 1000.0;
        let status = self
            .status
            .map_or_else(|| "- (client gone)".to_string(), |s| s.to_string());
        log(&format!(
            "{} {} {status} {ms:.1} ms",
            self.method, self.path
        ));
    }
}

/// A line on standard error; if even that fails there is no one to tell.
pub(crate) fn log(line: &str) {
    use std::io::Write;
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{line}");
}
