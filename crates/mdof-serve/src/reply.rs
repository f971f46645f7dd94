//! Replies: the JSON error every refused request gets (`{"error", "line", "column", ...}`)
//! and the HTTP responses with the headers every reply carries.

use super::problems::NameError;
use http_body_util::Full;
use hyper::body::Bytes;
use hyper::header::{HeaderValue, ALLOW, CONTENT_TYPE, RETRY_AFTER};
use hyper::{Response, StatusCode};
use mdof_input::diagnostic::{printable, Diagnostic};
use serde_json::{json, Map, Value};
use std::time::Duration;

/// A reply body.
pub(crate) type Body = Full<Bytes>;

/// The content type of JSON replies.
pub(crate) const JSON: &str = "application/json";
/// The content type of pages.
pub(crate) const HTML: &str = "text/html; charset=utf-8";
/// The content type of `/healthz`.
pub(crate) const TEXT: &str = "text/plain; charset=utf-8";

/// The seconds a client is asked to wait when the queue is full.
pub(crate) const RETRY_AFTER_SECONDS: u64 = 2;

/// A request that cannot be answered as asked (boxed: it travels through every `Result`).
#[derive(Clone, Debug)]
pub(crate) struct Failure(Box<Details>);

/// The status and what to tell the client.
#[derive(Clone, Debug)]
pub(crate) struct Details {
    pub(crate) status: u16,
    pub(crate) error: String,
    /// Where in the posted file, 1-based, when the error points into it.
    pub(crate) line: Option<usize>,
    pub(crate) column: Option<usize>,
    pub key: Option<String>,
    pub help: Option<String>,
    /// The methods the path takes, for 405.
    pub(crate) allow: Option<&'static str>,
}

impl std::ops::Deref for Failure {
    type Target = Details;
    fn deref(&self) -> &Details {
        &self.0
    }
}

impl std::ops::DerefMut for Failure {
    fn deref_mut(&mut self) -> &mut Details {
        &mut self.0
    }
}

impl Failure {
    pub(crate) fn new(status: u16, error: impl Into<String>) -> Failure {
        Failure(Box::new(Details {
            status,
            error: error.into(),
            line: None,
            column: None,
            key: None,
            help: None,
            allow: None,
        }))
    }

    pub(crate) fn help(mut self, help: impl Into<String>) -> Failure {
        self.help = Some(help.into());
        self
    }

    /// Bad input in the posted file (400), pointing at the line and column.
    pub(crate) fn input(d: &Diagnostic) -> Failure {
        Failure::diagnostic(400, d)
    }

    fn diagnostic(status: u16, d: &Diagnostic) -> Failure {
        let (line, column) = d.location().unzip();
        Failure(Box::new(Details {
            status,
            error: printable(&d.message),
            line,
            column,
            key: d.key.as_deref().map(printable),
            help: d.help.as_deref().map(printable),
            allow: None,
        }))
    }

    /// Work that cannot be left out exceeds a budget (422).
    pub(crate) fn over_budget(d: &Diagnostic, wall: Duration) -> Failure {
        let mut f = Failure::diagnostic(422, d);
        f.help = Some(format!(
            "the server gives each request {} s and the exact layer's work budgets: {}",
            seconds(wall),
            f.help
                .take()
                .unwrap_or_else(|| "make the problem smaller".into())
        ));
        f
    }

    /// Something wrong on the server's side (500): a problem file of the folder that does
    /// not load, or a bug.
    pub(crate) fn internal(error: impl Into<String>) -> Failure {
        Failure::new(500, error)
    }

    /// A requested problem name that is refused (400) or not served (404).
    pub(crate) fn name(e: NameError, name: &str) -> Failure {
        match e {
            NameError::Refused => Failure::new(
                400,
                format!("`{}` is not a problem name", printable(name)),
            )
            .help("a problem is named by its file stem in the problems folder, e.g. three-sledges; paths are refused"),
            NameError::Unknown => Failure::new(
                404,
                format!("there is no problem `{}`", printable(name)),
            )
            .help("GET / lists the problems served"),
        }
    }

    /// The JSON body.
    pub(crate) fn json(&self) -> String {
        let mut m = Map::new();
        m.insert("error".into(), json!(self.error));
        if let (Some(l), Some(c)) = (self.line, self.column) {
            m.insert("line".into(), json!(l));
            m.insert("column".into(), json!(c));
        }
        if let Some(k) = &self.key {
            m.insert("key".into(), json!(k));
        }
        if let Some(h) = &self.help {
            m.insert("help".into(), json!(h));
        }
        let mut s = serde_json::to_string_pretty(&Value::Object(m)).unwrap_or_default();
        s.push('\n');
        s
    }

    /// The reply with the JSON body.
    pub(crate) fn reply(&self) -> Response<Body> {
        let r = respond(self.status, JSON, self.json());
        self.headers(r)
    }

    /// `Retry-After` for 503, `Allow` for 405.
    pub(crate) fn headers(&self, mut r: Response<Body>) -> Response<Body> {
        if self.status == 503 {
            r.headers_mut()
                .insert(RETRY_AFTER, HeaderValue::from(RETRY_AFTER_SECONDS));
        }
        if let Some(methods) = self.allow {
            r.headers_mut()
                .insert(ALLOW, HeaderValue::from_static(methods));
        }
        r
    }
}

/// A duration in seconds as people write it: `10`, `0.5`.
pub(crate) fn seconds(d: Duration) -> String {
    let s = d.as_secs_f64();
    if s.fract() == 0.0 {
        format!("{s:.0}")
    } else {
        format!("{s}")
    }
}

/// A reply with a status, a content type and a body.
pub(crate) fn respond(
    status: u16,
    content_type: &'static str,
    body: impl Into<Bytes>,
) -> Response<Body> {
    let mut r = Response::new(Full::new(body.into()));
    *r.status_mut() = StatusCode::from_u16(status).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
    r.headers_mut()
        .insert(CONTENT_TYPE, HeaderValue::from_static(content_type));
    r
}

/// The policy of every reply: the pages need no script, fetch nothing, may only post forms
/// to this server and may not be framed.
pub(crate) const CONTENT_SECURITY_POLICY: &str = "default-src 'none'; style-src 'unsafe-inline'; img-src data:; form-action 'self'; frame-ancestors 'none'; base-uri 'none'";

/// Add the headers every reply carries.
pub(crate) fn secure(r: &mut Response<Body>) {
    let h = r.headers_mut();
    h.insert(
        "content-security-policy",
        HeaderValue::from_static(CONTENT_SECURITY_POLICY),
    );
    h.insert(
        "x-content-type-options",
        HeaderValue::from_static("nosniff"),
    );
    h.insert("referrer-policy", HeaderValue::from_static("no-referrer"));
    h.insert("cache-control", HeaderValue::from_static("no-store"));
}

#[cfg(test)]
mod tests {
    use super::*;
    use mdof_input::diagnostic::Source;

    #[test]
    fn a_diagnostic_becomes_error_line_and_column() {
        let s = Source::new("a.toml", "x = 1\ny = [\n");
        let d = Diagnostic::new("bad").at(&s, 8..9).key("y").help("fix it");
        let v: Value = serde_json::from_str(&Failure::input(&d).json()).unwrap();
        assert_eq!(v["error"], "bad");
        assert_eq!(v["line"], 2);
        assert_eq!(v["column"], 3);
        assert_eq!(v["key"], "y");
        let v: Value = serde_json::from_str(&Failure::new(404, "no").json()).unwrap();
        assert_eq!(v, json!({ "error": "no" }));
    }
}
