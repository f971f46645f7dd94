//! The lecturer's pages, behind the admin token: `/admin` (per problem the class summary —
//! attempts, students, the mean of the counted marks, the share with each part right, the
//! common diagnoses — and the students), `/admin/students/ID` (each attempt with its
//! feedback) and `/admin/gradebook.csv` (`?policy=last` for the last attempts, else the
//! best), all read from the stored attempts.

use super::classroom::{Classroom, Viewer};
use super::course_pages::shell;
use super::form;
use super::pool::Lane;
use super::records::{self, counting, Policy};
use super::reply::{respond, Body, Failure, HTML};
use super::routes::work;
use super::server::State;
use super::storage::{Attempt, Store};
use mdof_check::render::marks;
use mdof_report::render::html::escape;
use serde_json::Value;
use std::collections::BTreeMap;
use std::sync::Arc;

/// The content type of the gradebook.
const CSV: &str = "text/csv; charset=utf-8";

/// `/admin/...` for the lecturer; 403 for anyone else.
pub(crate) async fn route(
    state: &Arc<State>,
    room: &Arc<Classroom>,
    viewer: &Viewer,
    rest: &[&str],
) -> Result<Response, Failure> {
    if *viewer != Viewer::Lecturer {
        return Err(Failure::new(403, "these pages are the lecturer's")
            .help("the lecturer signs in with the admin link printed when the server starts"));
    }
    let r = Arc::clone(room);
    match rest {
        [] | [""] => work(state, Lane::Quick, move |st| {
            overview(&r, st.options.budget)
        })
        .await
        .map(|p| respond(200, HTML, p)),
        ["students", id] => {
            let id = form::decode(id, false).unwrap_or_default();
            work(state, Lane::Quick, move |_| student(&r, &id))
                .await
                .map(|p| respond(200, HTML, p))
        }
        ["gradebook.csv"] => work(state, Lane::Quick, move |_| gradebook(&r, Policy::Best))
            .await
            .map(|c| respond(200, CSV, c)),
        ["gradebook-last.csv"] => work(state, Lane::Quick, move |_| gradebook(&r, Policy::Last))
            .await
            .map(|c| respond(200, CSV, c)),
        _ => {
            Err(Failure::new(404, "there is no such page")
                .help("the lecturer's pages start at /admin"))
        }
    }
}

type Response = hyper::Response<Body>;

fn store(room: &Classroom) -> Result<&Store, Failure> {
    room.store.as_ref().ok_or_else(|| {
        Failure::new(404, "this course has no roster, so no attempts are stored")
            .help("serve it with --roster roster.csv to keep the students' attempts")
    })
}

fn gradebook(room: &Classroom, policy: Policy) -> Result<String, Failure> {
    let store = store(room)?;
    let columns =
        records::columns(&room.course).map_err(|d| Failure::internal(d.message.clone()))?;
    let students = store.students().map_err(Failure::internal)?;
    let attempts = store.all().map_err(Failure::internal)?;
    Ok(records::gradebook(&columns, &students, &attempts, policy))
}

/// The class summary of one problem over the counting (best) attempts.
fn summary(name: &str, chosen: &[&Attempt], all: usize) -> String {
    let mut out = format!("<h3>{}</h3>\n", escape(name));
    if chosen.is_empty() {
        out.push_str("<p>No attempts yet.</p>\n");
        return out;
    }
    let mean = chosen.iter().map(|a| a.marks).sum::<f64>() / chosen.len() as f64;
    let max = chosen.iter().map(|a| a.max).fold(0.0, f64::max);
    out.push_str(&format!(
        "<p>{all} attempt{} by {} student{}; mean best mark {} / {}.</p>\n",
        if all == 1 { "" } else { "s" },
        chosen.len(),
        if chosen.len() == 1 { "" } else { "s" },
        marks((mean * 10.0).round() / 10.0),
        marks(max)
    ));
    let mut parts: BTreeMap<String, (usize, usize, usize, usize)> = BTreeMap::new();
    let mut codes: BTreeMap<String, usize> = BTreeMap::new();
    for (order, a) in chosen.iter().enumerate() {
        let v: Value = serde_json::from_str(&a.report).unwrap_or(Value::Null);
        for p in v["parts"].as_array().into_iter().flatten() {
            if p["counted"] != true {
                continue;
            }
            let title = p["title"].as_str().unwrap_or("").to_string();
            let e = parts.entry(title).or_insert((order, 0, 0, 0));
            e.1 += 1;
            if p["verdict"] != "missing" {
                e.2 += 1;
            }
            if p["verdict"] == "correct" {
                e.3 += 1;
            }
            for d in p["diagnosis"].as_array().into_iter().flatten() {
                let code = d
                    .as_str()
                    .map(str::to_string)
                    .or_else(|| d["code"].as_str().map(str::to_string))
                    .unwrap_or_default();
                if !code.is_empty() {
                    *codes.entry(code).or_default() += 1;
                }
            }
        }
    }
    out.push_str("<table>\n<thead><tr><th>part</th><th>right (of all)</th><th>answered</th><th>right (of those answering)</th></tr></thead>\n<tbody>\n");
    for (title, (_, n, answered, right)) in &parts {
        let of_answering = if *answered == 0 {
            "-".to_string()
        } else {
            format!("{:.0} %", 100.0 * *right as f64 / *answered as f64)
        };
        out.push_str(&format!(
            "<tr><td>{}</td><td>{:.0} %</td><td>{answered}</td><td>{of_answering}</td></tr>\n",
            escape(title),
            100.0 * *right as f64 / *n as f64
        ));
    }
    out.push_str("</tbody>\n</table>\n");
    let mut common: Vec<(String, usize)> = codes.into_iter().collect();
    common.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    if !common.is_empty() {
        out.push_str("<p>Most common diagnoses: ");
        out.push_str(
            &common
                .iter()
                .take(8)
                .map(|(c, n)| format!("<code>{}</code> ({n})", escape(c)))
                .collect::<Vec<_>>()
                .join(", "),
        );
        out.push_str("</p>\n");
    }
    out
}

fn overview(room: &Classroom, _wall: std::time::Duration) -> Result<String, Failure> {
    let store = store(room)?;
    let attempts = store.all().map_err(Failure::internal)?;
    let students = store.students().map_err(Failure::internal)?;
    let chosen = counting(&attempts, Policy::Best);
    let mut body = format!(
        "<h1>The class</h1>\n<p>{} students, {} attempts stored. The gradebook as CSV: <a href=\"/admin/gradebook.csv\">best attempts</a>, <a href=\"/admin/gradebook-last.csv\">last attempts</a>.</p>\n",
        students.len(),
        attempts.len()
    );
    for sheet in &room.course.sheets {
        body.push_str(&format!("<h2>{}</h2>\n", escape(&sheet.title)));
        for (name, _) in &sheet.problems {
            let best: Vec<&Attempt> = chosen
                .iter()
                .filter(|((_, p), _)| p == name)
                .map(|(_, a)| *a)
                .collect();
            let all = attempts.iter().filter(|a| &a.problem == name).count();
            body.push_str(&summary(name, &best, all));
        }
    }
    body.push_str("<h2>Students</h2>\n<table>\n<thead><tr><th>id</th><th>name</th><th>attempts</th></tr></thead>\n<tbody>\n");
    for s in &students {
        let n = attempts.iter().filter(|a| a.student == s.id).count();
        body.push_str(&format!(
            "<tr><td><a href=\"/admin/students/{}\">{}</a></td><td>{}</td><td>{n}</td></tr>\n",
            escape(&form::encode(&s.id)),
            escape(&s.id),
            escape(&s.name)
        ));
    }
    body.push_str("</tbody>\n</table>\n");
    Ok(shell(
        room,
        "The class",
        &[("/admin".into(), "The class".into())],
        &body,
    ))
}

/// A student's attempts, each with its verdicts and feedback.
fn student(room: &Classroom, id: &str) -> Result<String, Failure> {
    let store = store(room)?;
    let Some(s) = store
        .students()
        .map_err(Failure::internal)?
        .into_iter()
        .find(|s| s.id == id)
    else {
        return Err(
            Failure::new(404, "there is no such student").help("the students are listed on /admin")
        );
    };
    let attempts = store.attempts_of(id).map_err(Failure::internal)?;
    let mut body = format!(
        "<h1>{} ({})</h1>\n<p>{} attempts.</p>\n",
        escape(&s.name),
        escape(&s.id),
        attempts.len()
    );
    for a in &attempts {
        let v: Value = serde_json::from_str(&a.report).unwrap_or(Value::Null);
        body.push_str(&format!(
            "<section>\n<h2><a href=\"/attempts/{}\">{}: attempt {}</a></h2>\n<p class=\"dates\">{}{} · {} / {}</p>\n<ul>\n",
            a.id,
            escape(&a.problem),
            a.id,
            super::clock::Time(a.time).shown(),
            if a.late { " (late)" } else { "" },
            marks(a.marks),
            marks(a.max)
        ));
        for p in v["parts"].as_array().into_iter().flatten() {
            let feedback: Vec<String> = p["feedback"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(|f| f.as_str())
                .map(escape)
                .collect();
            body.push_str(&format!(
                "<li>{}: {} ({} / {}){}</li>\n",
                escape(p["title"].as_str().unwrap_or("")),
                escape(&p["verdict"].as_str().unwrap_or("").replace('_', " ")),
                marks(p["marks"].as_f64().unwrap_or(0.0)),
                marks(p["max"].as_f64().unwrap_or(0.0)),
                if feedback.is_empty() {
                    String::new()
                } else {
                    format!(": {}", feedback.join("; "))
                }
            ));
        }
        body.push_str("</ul>\n</section>\n");
    }
    Ok(shell(
        room,
        &s.name,
        &[("/admin".into(), "The class".into())],
        &body,
    ))
}
