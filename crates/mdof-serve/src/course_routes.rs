//! A course's endpoints, in front of the folder's: `/s/TOKEN` (a personal link: the
//! session cookie, then the student's page), `/`, `/problems/NAME` (a post stored and
//! answered `303 See Other` to `/attempts/ID`), `/problems/NAME/key` (from the sheet's
//! `keys` date), `/attempts/ID`, `/admin...` and `POST /api/check`. With a roster, every
//! other request but `/healthz` needs a valid token, or gets the page that says how to get
//! a link (403). `/healthz`, the playground and `/api/solve` go on to the folder's routes.

use super::admin;
use super::attempts::{self, Posted};
use super::classroom::{Classroom, Viewer};
use super::course_pages;
use super::form;
use super::pool::Lane;
use super::problems::{plausible, NameError};
use super::reply::{respond, Body, Failure, HTML, JSON};
use super::routes::{body, work};
use super::server::State;
use super::students::session_cookie;
use hyper::body::Incoming;
use hyper::header::{HeaderValue, LOCATION, SET_COOKIE};
use hyper::{Method, Request, Response};
use std::sync::Arc;

/// The reply to a request of the course, or the request back for the folder's routes.
pub(crate) async fn route(
    state: &Arc<State>,
    room: &Arc<Classroom>,
    req: Request<Incoming>,
) -> Result<Response<Body>, Request<Incoming>> {
    let path = req.uri().path().to_string();
    let segments: Vec<&str> = path.split('/').skip(1).collect();
    let api = matches!(segments.first(), Some(&"api"));
    if let ["healthz"] = segments.as_slice() {
        return Err(req);
    }
    if let ["s", token] = segments.as_slice() {
        return Ok(sign_in(room, token));
    }
    let viewer = match room.viewer(req.headers()) {
        Ok(v) => v,
        Err(e) => return Ok(page_or_json(room, api, &Failure::internal(e))),
    };
    if room.has_roster() && viewer == Viewer::Nobody {
        return Ok(forbidden(room, api));
    }
    let method = req.method().clone();
    let get = method == Method::GET || method == Method::HEAD;
    let post = method == Method::POST;
    let result = match segments.as_slice() {
        [""] if get => index(state, room, viewer).await,
        ["problems", raw] if get || post => problem(state, room, viewer, raw, req).await,
        ["problems", raw, "key"] if get => key(state, room, viewer, raw).await,
        ["attempts", id] if get => {
            let id = id.to_string();
            let r = Arc::clone(room);
            work(state, Lane::Quick, move |st| {
                attempts::attempt_page(&r, &st.library, &id, &viewer, &st.options)
            })
            .await
            .map(|p| respond(200, HTML, p))
        }
        ["admin", rest @ ..] if get => admin::route(state, room, &viewer, rest).await,
        ["api", "check"] if post => api_check(state, room, viewer, req).await,
        ["playground"] | ["api", "solve"] => return Err(req),
        ["", ..] | ["problems", ..] | ["attempts", ..] | ["admin", ..] | ["api", "check"] => {
            let mut f = Failure::new(405, format!("{method} is not allowed here"))
                .help("use the page's links and forms");
            f.allow = Some(if segments.first() == Some(&"api") {
                "POST"
            } else {
                "GET, HEAD, POST"
            });
            Err(f)
        }
        _ => Err(Failure::new(404, "there is no such page")
            .help("the course's first page lists its sheets and problems")),
    };
    Ok(result.unwrap_or_else(|f| page_or_json(room, api, &f)))
}

/// A failure as JSON under `/api/`, else as a course page.
fn page_or_json(room: &Classroom, api: bool, f: &Failure) -> Response<Body> {
    if api {
        f.reply()
    } else {
        f.headers(respond(f.status, HTML, course_pages::error(room, f)))
    }
}

fn forbidden(room: &Classroom, api: bool) -> Response<Body> {
    if api {
        return Failure::new(403, "this course's API needs a student's token")
            .help("send Authorization: Bearer TOKEN, TOKEN the last part of your personal link")
            .reply();
    }
    respond(403, HTML, course_pages::forbidden(room))
}

/// `/s/TOKEN`: the session cookie set and a redirect to the course's first page; a token
/// not issued gets the 403 page.
fn sign_in(room: &Classroom, token: &str) -> Response<Body> {
    match room.viewer_of_token(token) {
        Ok(Viewer::Nobody) => forbidden(room, false),
        Ok(_) => {
            let mut r = respond(303, HTML, "");
            r.headers_mut()
                .insert(LOCATION, HeaderValue::from_static("/"));
            if let Ok(v) = HeaderValue::from_str(&session_cookie(token)) {
                r.headers_mut().insert(SET_COOKIE, v);
            }
            r
        }
        Err(e) => page_or_json(room, false, &Failure::internal(e)),
    }
}

fn name(raw: &str) -> Result<String, Failure> {
    match form::decode(raw, false) {
        Some(n) if plausible(&n) => Ok(n),
        _ => Err(Failure::name(NameError::Refused, raw)),
    }
}

async fn index(
    state: &Arc<State>,
    room: &Arc<Classroom>,
    viewer: Viewer,
) -> Result<Response<Body>, Failure> {
    let r = Arc::clone(room);
    work(state, Lane::Quick, move |st| {
        course_pages::index(&r, &st.library, &viewer, st.options.playground)
    })
    .await
    .map(|p| respond(200, HTML, p))
}

async fn problem(
    state: &Arc<State>,
    room: &Arc<Classroom>,
    viewer: Viewer,
    raw: &str,
    req: Request<Incoming>,
) -> Result<Response<Body>, Failure> {
    let name = name(raw)?;
    let r = Arc::clone(room);
    if req.method() != Method::POST {
        return work(state, Lane::Quick, move |st| {
            attempts::get_page(&r, &st.library, &name, &viewer, &st.options)
        })
        .await
        .map(|p| respond(200, HTML, p));
    }
    let posted = body(req).await?;
    match work(state, Lane::Quick, move |st| {
        attempts::post_page(&r, &st.library, &name, &viewer, &posted, &st.options)
    })
    .await?
    {
        Posted::Page(status, page) => Ok(respond(status, HTML, page)),
        Posted::Stored(id) => Ok(see_other(&format!("/attempts/{id}"))),
    }
}

/// `303 See Other` to `to`.
fn see_other(to: &str) -> Response<Body> {
    let mut r = respond(303, HTML, "");
    if let Ok(v) = HeaderValue::from_str(to) {
        r.headers_mut().insert(LOCATION, v);
    }
    r
}

async fn key(
    state: &Arc<State>,
    room: &Arc<Classroom>,
    viewer: Viewer,
    raw: &str,
) -> Result<Response<Body>, Failure> {
    let name = name(raw)?;
    let (_, sheet) = attempts::open_sheet(room, &name)?;
    if !(sheet.keys_released(room.now()) || viewer == Viewer::Lecturer) {
        let when = sheet
            .keys
            .map_or("when the lecturer releases them".to_string(), |t| {
                format!("from {}", t.shown())
            });
        return Err(Failure::new(
            403,
            format!("the answer key of this sheet is not released yet: it is served {when}"),
        )
        .help("the question and your feedback are on the problem's page"));
    }
    let r = Arc::clone(room);
    work(state, Lane::Quick, move |st| {
        super::pages::key(&st.library, &name, &st.options).map(|k| course_pages::key(&r, k))
    })
    .await
    .map(|p| respond(200, HTML, p))
}

async fn api_check(
    state: &Arc<State>,
    room: &Arc<Classroom>,
    viewer: Viewer,
    req: Request<Incoming>,
) -> Result<Response<Body>, Failure> {
    let text = body(req).await?;
    let r = Arc::clone(room);
    let (json, id) = work(state, Lane::Quick, move |st| {
        attempts::api_check(&r, &st.library, &viewer, text, &st.options)
    })
    .await?;
    let mut reply = respond(200, JSON, json);
    if let Some(id) = id {
        if let Ok(v) = HeaderValue::from_str(&format!("/attempts/{id}")) {
            reply.headers_mut().insert("content-location", v);
        }
    }
    Ok(reply)
}

/// What a server serves: the library, the course (if any) and the admin token when one
/// was made here (to be printed).
pub(crate) type Served = (
    super::problems::Library,
    Option<Arc<Classroom>>,
    Option<String>,
);

/// The library served and the course, if any: a course's problems by name, else the
/// folder's; with the admin token when one was made (to be printed).
pub(crate) fn open(o: &super::Options) -> Result<Served, String> {
    use super::problems::Library;
    match &o.course {
        None => Ok((Library::open(&o.problems)?, None, None)),
        Some(c) => {
            let library = Library::of(&c.folder, c.course.problems())?;
            let (room, admin) = Classroom::open(c)?;
            Ok((library, Some(Arc::new(room)), admin))
        }
    }
}

/// The lines a course's server prints at start: the course, the records, the admin link.
pub(crate) fn announce(
    state: &State,
    local: std::net::SocketAddr,
    admin: Option<&str>,
    log: fn(&str),
) {
    let Some(room) = &state.course else { return };
    let now = room.now();
    let open = room.course.sheets.iter().filter(|s| s.is_open(now)).count();
    log(&format!(
        "mdof serve: course `{}`: {open} of {} sheets open at {now}",
        mdof_input::diagnostic::printable(&room.course.title),
        room.course.sheets.len()
    ));
    match &room.store {
        Some(store) => log(&format!(
            "mdof serve: attempts stored in {}",
            store.path().display()
        )),
        None => log("mdof serve: no roster: attempts are marked but not stored"),
    }
    if let Some(token) = admin {
        log(&format!(
            "mdof serve: the lecturer's link (admin): http://{local}/s/{token}"
        ));
    }
}

/// A request's path as the log shows it: a personal link's token left out (the log is
/// no place for a key to a student's record).
pub(crate) fn logged_path(path: &str) -> String {
    match path.strip_prefix("/s/") {
        Some(_) => "/s/(token)".into(),
        None => mdof_input::diagnostic::printable(path),
    }
}
