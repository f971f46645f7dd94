//! The endpoints: which path and method does what, the request body read within its limit,
//! and the work handed to the pool with the wait and the budget it may take.

use super::api::{self, Against};
use super::form;
use super::guard::{Tracked, BODY_DEADLINE};
use super::pages;
use super::pool::Lane;
use super::problems::{plausible, NameError};
use super::reply::{respond, Body, Failure, HTML, JSON, TEXT};
use super::server::State;
use super::MAX_BODY_BYTES;
use http_body_util::{BodyExt, LengthLimitError, Limited};
use hyper::body::Incoming;
use hyper::header::CONTENT_LENGTH;
use hyper::{Method, Request, Response};
use std::sync::Arc;
use std::time::Duration;
use tokio::time::timeout;

/// How long a request may wait for a worker before it is turned away (503).
const QUEUE_WAIT: Duration = Duration::from_secs(30);

/// The reply to a request: JSON under `/api/` and for `/healthz`, HTML pages elsewhere.
pub(crate) async fn route(state: &Arc<State>, req: Request<Incoming>) -> Response<Body> {
    let req = match &state.course {
        Some(room) => match super::course_routes::route(state, room, req).await {
            Ok(response) => return response,
            Err(req) => req,
        },
        None => req,
    };
    let path = req.uri().path().to_string();
    let segments: Vec<&str> = path.split('/').skip(1).collect();
    let o = &state.options;
    let method = req.method().clone();
    let api = matches!(segments.as_slice(), ["api", ..] | ["healthz"]);
    let result = match segments.as_slice() {
        ["healthz"] => only(&method, &Method::GET).map(|()| respond(200, TEXT, "ok\n")),
        ["api", "check"] => match only(&method, &Method::POST) {
            Ok(()) => api_check(state, req).await,
            Err(f) => Err(f),
        },
        ["api", "solve"] if o.playground => match only(&method, &Method::POST) {
            Ok(()) => api_solve(state, req).await,
            Err(f) => Err(f),
        },
        [""] => match only(&method, &Method::GET) {
            Ok(()) => work(state, Lane::Quick, |st| {
                pages::index(&st.library, st.options.show_keys, st.options.playground)
            })
            .await
            .map(|page| respond(200, HTML, page)),
            Err(f) => Err(f),
        },
        ["problems", raw] => match (get_or_post(&method), name(raw)) {
            (Err(f), _) | (_, Err(f)) => Err(f),
            (Ok(post), Ok(name)) => {
                let posted = if post { Some(body(req).await) } else { None };
                match posted.transpose() {
                    Err(f) => Err(f),
                    Ok(posted) => work(state, Lane::Quick, move |st| {
                        pages::question(&st.library, &name, posted, &st.options)
                    })
                    .await
                    .map(|(status, page)| respond(status, HTML, page)),
                }
            }
        },
        ["problems", raw, "key"] if o.show_keys => match (only(&method, &Method::GET), name(raw)) {
            (Err(f), _) | (_, Err(f)) => Err(f),
            (Ok(()), Ok(name)) => work(state, Lane::Quick, move |st| {
                pages::key(&st.library, &name, &st.options)
            })
            .await
            .map(|page| respond(200, HTML, page)),
        },
        ["playground"] if o.playground => match get_or_post(&method) {
            Err(f) => Err(f),
            Ok(post) => {
                let posted = if post { Some(body(req).await) } else { None };
                match posted.transpose() {
                    Err(f) => Err(f),
                    Ok(posted) => work(state, Lane::Posted, move |st| {
                        pages::playground(posted, &st.options)
                    })
                    .await
                    .map(|(status, page)| respond(status, HTML, page)),
                }
            }
        },
        _ => Err(not_found(&segments)),
    };
    result.unwrap_or_else(|f| {
        if api {
            f.reply()
        } else {
            f.headers(respond(f.status, HTML, pages::error(&f)))
        }
    })
}

/// A problem's name from its path segment, percent-decoded; one that tries to leave the
/// folder is refused.
fn name(raw: &str) -> Result<String, Failure> {
    match form::decode(raw, false) {
        Some(n) if plausible(&n) => Ok(n),
        _ => Err(Failure::name(NameError::Refused, raw)),
    }
}

/// GET (or HEAD): false; POST: true; else 405.
fn get_or_post(method: &Method) -> Result<bool, Failure> {
    match *method {
        Method::GET | Method::HEAD => Ok(false),
        Method::POST => Ok(true),
        _ => {
            let mut f = Failure::new(405, format!("{method} is not allowed here"))
                .help("this page takes GET, and POST from its form");
            f.allow = Some("GET, HEAD, POST");
            Err(f)
        }
    }
}

/// The method a path takes (HEAD goes with GET), else 405.
fn only(method: &Method, allowed: &Method) -> Result<(), Failure> {
    if method == allowed || (method == Method::HEAD && allowed == Method::GET) {
        return Ok(());
    }
    let mut f = Failure::new(405, format!("{method} is not allowed here"))
        .help(format!("this path takes {allowed}"));
    f.allow = Some(if allowed == Method::GET {
        "GET, HEAD"
    } else {
        "POST"
    });
    Err(f)
}

/// 404, or 400 for a path under `/problems/` that tries to leave the folder.
fn not_found(segments: &[&str]) -> Failure {
    if segments.first() == Some(&"problems") {
        for s in &segments[1..] {
            let refused = match form::decode(s, false) {
                Some(name) => !name.is_empty() && !plausible(&name),
                None => true,
            };
            if refused {
                return Failure::name(NameError::Refused, s);
            }
        }
    }
    Failure::new(404, "there is no such page").help("GET / lists the problems served")
}

/// The request body, at most [`MAX_BODY_BYTES`] (413 beyond).
pub(crate) async fn body(req: Request<Incoming>) -> Result<Vec<u8>, Failure> {
    let too_large = || {
        Failure::new(
            413,
            format!("the request body is larger than the limit of 1 MiB ({MAX_BODY_BYTES} bytes)"),
        )
        .help("a problem or answer file is a short TOML text: check that this is the right file")
    };
    let tracked = req.extensions().get::<Arc<Tracked>>().cloned();
    let declared = req
        .headers()
        .get(CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    if declared.is_some_and(|n| n > MAX_BODY_BYTES as u64) {
        return Err(too_large());
    }
    let collected = timeout(
        BODY_DEADLINE,
        Limited::new(req.into_body(), MAX_BODY_BYTES).collect(),
    )
    .await;
    // the client owes nothing more: its request is worked on
    if let Some(t) = tracked {
        t.busy();
    }
    match collected {
        Err(_) => Err(Failure::new(
            408,
            "the request body took too long to arrive",
        )),
        Ok(Err(e)) if e.downcast_ref::<LengthLimitError>().is_some() => Err(too_large()),
        Ok(Err(_)) => Err(Failure::new(400, "the request body could not be read")),
        Ok(Ok(collected)) => Ok(collected.to_bytes().to_vec()),
    }
}

/// Run `f` on a worker in `lane`: 503 when the queue is full or the wait too long, 422 when
/// the work outlasts the budget (twice the wall-clock budget, for work the budgets do not see).
pub(crate) async fn work<T: Send + 'static>(
    state: &Arc<State>,
    lane: Lane,
    f: impl FnOnce(&State) -> Result<T, Failure> + Send + 'static,
) -> Result<T, Failure> {
    let st = Arc::clone(state);
    let busy = || {
        Failure::new(
            503,
            format!(
                "the server is busy: its {} workers are at work and {} requests wait",
                state.pool.workers, state.pool.capacity
            ),
        )
        .help(format!(
            "try again in {} s",
            super::reply::RETRY_AFTER_SECONDS
        ))
    };
    let ticket = state
        .pool
        .submit(lane, move || f(&st))
        .map_err(|_| busy())?;
    match timeout(QUEUE_WAIT, ticket.started).await {
        Ok(Ok(())) => {}
        Err(_) => return Err(busy()),
        Ok(Err(_)) => return Err(Failure::internal("the workers have stopped")),
    }
    let wall = state.options.budget;
    match timeout(wall * 2, ticket.done).await {
        Ok(Ok(Ok(value))) => value,
        Ok(Ok(Err(_))) => Err(Failure::internal(
            "internal error (a bug in mdof) while answering this request",
        )
        .help("please report it with the file posted")),
        Ok(Err(_)) => Err(Failure::internal("the workers have stopped")),
        Err(_) => Err(Failure::new(
            422,
            format!(
                "the work took longer than the budget of {} s",
                super::reply::seconds(wall)
            ),
        )
        .help("make the problem smaller, or give parameter values")),
    }
}

async fn api_check(state: &Arc<State>, req: Request<Incoming>) -> Result<Response<Body>, Failure> {
    let text = body(req).await?;
    let json = work(state, Lane::Quick, move |st| {
        let report = api::mark(&st.library, text, Against::Named, &st.options)?;
        Ok(mdof_check::render::json(&report))
    })
    .await?;
    Ok(respond(200, JSON, json))
}

async fn api_solve(state: &Arc<State>, req: Request<Incoming>) -> Result<Response<Body>, Failure> {
    let text = body(req).await?;
    let json = work(state, Lane::Posted, move |st| {
        api::solve(text, &st.options, api::solution_json)
    })
    .await?;
    Ok(respond(200, JSON, json))
}
