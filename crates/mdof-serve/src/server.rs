//! The HTTP stack: hyper's HTTP/1.1 server on a single-threaded tokio runtime (the exact
//! work is on the worker pool, so this thread only moves bytes and answers `/healthz` at
//! once), with a cap on open connections, a header timeout, one log line per request on
//! standard error and a graceful shutdown on SIGTERM or Ctrl-C.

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
    /// The playground's solves, apart from the checks (`pool`), so that a check never
    /// waits behind a solve.
    pub(crate) solves: Pool,
    /// The course served, if any (`--course`).
    pub(crate) course: Option<Arc<super::classroom::Classroom>>,
}

/// The most connections open at once; more wait in the listen backlog.
const MAX_CONNECTIONS: usize = 1024;
/// How long a client may take to send a request's headers.
const HEADER_TIMEOUT: Duration = Duration::from_secs(10);
/// The largest request head (request line and headers), in bytes.
const MAX_HEAD_BYTES: usize = 64 << 10;
/// How long the requests in progress may take to finish after a shutdown signal, beyond
/// the budget of a request.
const SHUTDOWN_GRACE: Duration = Duration::from_secs(5);

pub(crate) fn run(options: Options) -> Result<(), String> {
    let (library, course, admin) = super::course_routes::open(&options)?;
    let pool = Pool::new(options.workers, options.queue)
        .map_err(|e| format!("cannot start the workers: {}", describe_io(&e)))?;
    let solves = Pool::new(options.solve_workers.max(1), options.queue)
        .map_err(|e| format!("cannot start the workers: {}", describe_io(&e)))?;
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .map_err(|e| format!("cannot start the server: {}", describe_io(&e)))?;
    let state = Arc::new(State {
        options,
        library,
        pool,
        solves,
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
        let st = Arc::clone(&state);
        let service = service_fn(move |req| {
            let st = Arc::clone(&st);
            async move { Ok::<_, Infallible>(handle(st, req).await) }
        });
        let conn = http1::Builder::new()
            .timer(TokioTimer::new())
            .header_read_timeout(HEADER_TIMEOUT)
            .max_buf_size(MAX_HEAD_BYTES)
            .serve_connection(TokioIo::new(stream), service);
        let conn = graceful.watch(conn);
        tokio::spawn(async move {
            let _ = conn.await;
            drop(permit);
        });
    }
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

/// One request: routed, given the common headers, logged.
async fn handle(state: Arc<State>, req: Request<Incoming>) -> Response<reply::Body> {
    let mut line = LogLine {
        method: req.method().to_string(),
        path: super::course_routes::logged_path(req.uri().path()),
        started: Instant::now(),
        status: None,
    };
    let mut response = routes::route(&state, req).await;
    reply::secure(&mut response);
    line.status = Some(response.status().as_u16());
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
fn log(line: &str) {
    use std::io::Write;
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{line}");
}
