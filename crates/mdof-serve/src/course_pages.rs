//! A course's pages for students: the index grouped by sheet with its dates (and, for a
//! student, each problem's attempts and best marks), a question page with the sheet's
//! terms, the page of an attempt (the feedback first, its heading focused, a `role=status`
//! summary), the released keys, the page that says how to get a link (403) and error pages
//! that say what to do — each with a way back.

use super::classroom::{Classroom, Viewer};
use super::course::{CourseSheet, Late};
use super::pages::{self, address, asked, html, problem_with, DIGITS, PAGE_STYLE};
use super::problems::Library;
use super::reply::{seconds, Failure};
use super::storage::Attempt;
use crate::Options;
use mdof_check::render::marks;
use mdof_check::{Report, Reveal, Verdict};
use mdof_report::document;
use mdof_report::render::html::{escape, STYLE};
use mdof_report::steps::Context;
use std::time::Duration;

/// The course pages' own style: phone-first, tables that do not fit scroll in their box
/// or stack, marks beside the heading instead of run into it.
pub(crate) const COURSE_STYLE: &str = r#"nav.trail { font-family: system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif; font-size: 0.95em; margin: 0 0 1em; }
nav.trail a { display: inline-block; padding: 0.35em 0; }
.dates { color: var(--muted); font-size: 0.95em; margin: 0.2em 0 0.6em; }
ul.sheet { list-style: none; padding: 0; }
ul.sheet > li { margin: 0 0 0.9em; padding: 0.5em 0.7em; border: 1px solid var(--rule); border-radius: 6px; }
ul.sheet > li > a { font-weight: 600; }
.meta { display: block; color: var(--muted); font-size: 0.92em; }
.terms { background: #f6f8fa; border: 1px solid var(--rule); border-radius: 6px; padding: 0.5em 0.8em; }
p.status { font-size: 1.1em; font-weight: 600; }
ul.verdicts { list-style: none; padding: 0; margin: 0.5em 0 1em; }
ul.verdicts li { display: flex; justify-content: space-between; gap: 0.6em; padding: 0.3em 0; border-bottom: 1px solid var(--rule); }
ul.verdicts .v-correct { color: #1a7f37; font-weight: 600; }
ul.verdicts .v-incorrect, ul.verdicts .v-invalid { color: #cf222e; font-weight: 600; }
ul.verdicts .v-carried_forward { color: #9a6700; font-weight: 600; }
#feedback .marks { float: none; display: inline-block; margin-left: 0.5em; font-weight: normal; }
#feedback h2:focus { outline: 3px solid #0969da; outline-offset: 3px; }
.actions a { display: inline-block; margin: 0.4em 1em 0.4em 0; padding: 0.3em 0; }
pre.answer { white-space: pre-wrap; word-break: break-word; background: #f6f8fa; padding: 0.6em; border-radius: 4px; }
main { overflow-wrap: anywhere; }
table { display: block; max-width: 100%; overflow-x: auto; }
@media (max-width: 600px) {
  main { padding: 0.8em; }
  table.stack, table.stack thead, table.stack tbody, table.stack tr, table.stack th, table.stack td { display: block; width: 100%; }
  table.stack thead { position: absolute; width: 1px; height: 1px; overflow: hidden; clip: rect(0 0 0 0); }
  table.stack tr { border: 1px solid var(--rule); border-radius: 6px; margin: 0 0 0.6em; padding: 0.3em 0.6em; }
  table.stack td { border: none; padding: 0.15em 0; text-align: left; }
  table.stack td[data-label]::before { content: attr(data-label) ": "; font-weight: 600; color: var(--muted); }
}
"#;

/// At phone width a figure keeps its drawn width (its text 12 px) and scrolls in its box.
const FIGURE_STYLE: &str =
    "@media (max-width: 600px) { figure svg { max-width: none; width: 560px; height: auto; } }\n";

/// Every table made one that stacks into cards on a phone: each cell labelled with its
/// column's heading (`data-label`, shown before it when the header row is hidden).
fn stacking(html: &str) -> String {
    const OPEN: &str = "<div class=\"table\"><table>\n<thead><tr>";
    let mut out = String::with_capacity(html.len() + html.len() / 8);
    let mut rest = html;
    while let Some(at) = rest.find(OPEN) {
        out.push_str(&rest[..at]);
        rest = &rest[at + OPEN.len()..];
        let (Some(head_end), Some(body_end)) = (rest.find("</tr></thead>"), rest.find("</tbody>"))
        else {
            out.push_str(OPEN);
            continue;
        };
        let labels: Vec<String> = rest[..head_end]
            .split("<th>")
            .skip(1)
            .map(|th| plain_text(th.split("</th>").next().unwrap_or("")))
            .collect();
        out.push_str("<div class=\"table\"><table class=\"stack\">\n<thead><tr>");
        out.push_str(&rest[..head_end]);
        let mut body = String::new();
        for (k, row) in rest[head_end..body_end].split("<tr>").enumerate() {
            if k > 0 {
                body.push_str("<tr>");
            }
            let mut cells = row.split("<td>");
            body.push_str(cells.next().unwrap_or(""));
            for (i, cell) in cells.enumerate() {
                let label = labels.get(i).map_or(String::new(), |l| escape(l));
                body.push_str(&format!("<td data-label=\"{label}\">{cell}"));
            }
        }
        out.push_str(&body);
        rest = &rest[body_end..];
    }
    out.push_str(rest);
    out
}

/// The text of an HTML fragment, its tags left out.
fn plain_text(html: &str) -> String {
    let mut out = String::new();
    let mut in_tag = false;
    for c in html.chars() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            c if !in_tag => out.push(c),
            _ => {}
        }
    }
    out.replace("&amp;", "&")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
}

/// The boxes that may scroll sideways (displays, tables, figures) made reachable by the
/// keyboard, as a scrolling region must be.
fn scrollable(html: String) -> String {
    html.replace(
        "<div class=\"display\">",
        "<div class=\"display\" tabindex=\"0\">",
    )
    .replace(
        "<div class=\"table\">",
        "<div class=\"table\" tabindex=\"0\">",
    )
    .replace("<figure", "<figure tabindex=\"0\"")
}

/// A course page: the head, the trail back (the course, then `trail`), the body.
pub(crate) fn shell(
    room: &Classroom,
    title: &str,
    trail: &[(String, String)],
    body: &str,
) -> String {
    scrollable(frame(room, title, trail, &stacking(body)))
}

fn frame(room: &Classroom, title: &str, trail: &[(String, String)], body: &str) -> String {
    let mut nav = format!("<a href=\"/\">{}</a>", escape(&room.course.title));
    for (href, label) in trail {
        nav.push_str(&format!(
            " › <a href=\"{}\">{}</a>",
            escape(href),
            escape(label)
        ));
    }
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n<title>{} — {}</title>\n<style>\n{STYLE}{PAGE_STYLE}{COURSE_STYLE}{FIGURE_STYLE}</style>\n</head>\n<body>\n<main>\n<nav class=\"trail\" aria-label=\"Back to\">{nav}</nav>\n{body}</main>\n</body>\n</html>\n",
        escape(title),
        escape(&room.course.title)
    )
}

/// The sheet's dates in words.
fn dates(s: &CourseSheet) -> String {
    let mut parts = Vec::new();
    if let Some(t) = s.opens {
        parts.push(format!("opens {}", t.shown()));
    }
    if let Some(t) = s.due {
        parts.push(format!("due {}", t.shown()));
    }
    if let Some(t) = s.keys {
        parts.push(format!("keys from {}", t.shown()));
    }
    if let Some(n) = s.max_attempts {
        parts.push(format!(
            "{n} attempt{} per problem",
            if n == 1 { "" } else { "s" }
        ));
    }
    parts.join(" · ")
}

/// What a reveal policy shows, in words.
pub(crate) fn reveal_words(r: Reveal) -> &'static str {
    match r {
        Reveal::Verdicts => "whether each part is right (no diagnosis, no expected values)",
        Reveal::Diagnosis => "which entries are wrong and why (no expected values)",
        Reveal::Answers => "which entries are wrong and why, and the expected values",
    }
}

/// The sheet's anchor on the index.
pub(crate) fn sheet_anchor(i: usize) -> String {
    format!("/#sheet-{}", i + 1)
}

/// `GET /`: the sheets and their problems; a student's attempts and best marks beside.
pub(crate) fn index(
    room: &Classroom,
    library: &Library,
    viewer: &Viewer,
    playground: bool,
) -> Result<String, Failure> {
    let now = room.now();
    let mine: Vec<Attempt> = match (viewer, &room.store) {
        (Viewer::Student(s), Some(store)) => store.attempts_of(&s.id).map_err(Failure::internal)?,
        _ => Vec::new(),
    };
    let mut body = format!("<h1>{}</h1>\n", escape(&room.course.title));
    match viewer {
        Viewer::Student(s) => body.push_str(&format!("<p>Signed in as <strong>{}</strong> ({}).</p>\n", escape(&s.name), escape(&s.id))),
        Viewer::Lecturer => body.push_str("<p>Signed in as the lecturer: <a href=\"/admin\">the class's attempts and the gradebook</a>.</p>\n"),
        Viewer::Nobody => {}
    }
    if playground {
        body.push_str(
            "<p><a href=\"/playground\">The playground</a>: solve any problem file.</p>\n",
        );
    }
    for (i, sheet) in room.course.sheets.iter().enumerate() {
        body.push_str(&format!(
            "<section id=\"sheet-{}\">\n<h2>{}</h2>\n<p class=\"dates\">{}</p>\n",
            i + 1,
            escape(&sheet.title),
            escape(&dates(sheet))
        ));
        if !sheet.is_open(now) {
            body.push_str("<p>Not open yet.</p>\n</section>\n");
            continue;
        }
        body.push_str("<ul class=\"sheet\">\n");
        for (name, _) in &sheet.problems {
            let loaded = library.load(name)?;
            let title = loaded
                .problem
                .as_ref()
                .map_or_else(|_| name.clone(), |p| p.title.clone());
            body.push_str(&format!(
                "<li><a href=\"{}\">{}</a>",
                escape(&address(name)),
                escape(&title)
            ));
            let tries: Vec<&Attempt> = mine.iter().filter(|a| &a.problem == name).collect();
            if let Viewer::Student(_) = viewer {
                let used = match sheet.max_attempts {
                    Some(m) => format!("{} of {m} attempts", tries.len()),
                    None => format!(
                        "{} attempt{}",
                        tries.len(),
                        if tries.len() == 1 { "" } else { "s" }
                    ),
                };
                let best = tries
                    .iter()
                    .max_by(|a, b| a.marks.total_cmp(&b.marks))
                    .map_or(String::new(), |a| {
                        format!(
                            " · best <a href=\"/attempts/{}\">{} / {}</a>",
                            a.id,
                            marks(a.marks),
                            marks(a.max)
                        )
                    });
                body.push_str(&format!("<span class=\"meta\">{used}{best}</span>"));
            }
            if sheet.keys_released(now) || *viewer == Viewer::Lecturer {
                body.push_str(&format!(
                    "<span class=\"meta\"><a href=\"{}/key\">Answer key: {}</a></span>",
                    escape(&address(name)),
                    escape(&title)
                ));
            }
            body.push_str("</li>\n");
        }
        body.push_str("</ul>\n</section>\n");
    }
    Ok(shell(room, "Sheets", &[], &body))
}

/// The terms of a sheet for a problem's page: the due date, the attempts left, what the
/// feedback shows.
fn terms(room: &Classroom, sheet: &CourseSheet, used: Option<u32>) -> String {
    let now = room.now();
    let mut lines = Vec::new();
    match sheet.due {
        Some(due) if sheet.is_past_due(now) => lines.push(match sheet.late {
            Late::Refuse => format!(
                "This sheet was due {}: new attempts are not accepted.",
                due.shown()
            ),
            Late::Accept => format!(
                "This sheet was due {}: new attempts are stored as late.",
                due.shown()
            ),
        }),
        Some(due) => lines.push(format!("Due {}.", due.shown())),
        None => {}
    }
    if let (Some(max), Some(used)) = (sheet.max_attempts, used) {
        lines.push(format!("You have used {used} of {max} attempts."));
    }
    lines.push(format!(
        "The feedback shows {}.",
        reveal_words(sheet.reveal_at(now))
    ));
    format!(
        "<p class=\"terms\">{}</p>\n",
        lines
            .iter()
            .map(|l| escape(l))
            .collect::<Vec<_>>()
            .join("<br/>")
    )
}

/// The form: the answer text in a textarea that a phone does not correct.
fn answer_form(action: &str, text: &str) -> String {
    format!(
        "<form id=\"answer\" method=\"post\" action=\"{}\">\n<label for=\"answers\">Your answers</label>\n<textarea id=\"answers\" name=\"answers\" rows=\"14\" spellcheck=\"false\" autocapitalize=\"off\" autocorrect=\"off\" autocomplete=\"off\" aria-describedby=\"answers-hint\">{}</textarea>\n<p class=\"hint\" id=\"answers-hint\">{} Give SI values (kg, N/m, m, s), or write the unit: \"10 t\", \"5 kN/m\".</p>\n<button type=\"submit\">Check</button>\n</form>\n",
        escape(action),
        escape(text),
        escape(pages::ANSWERS_HINT)
    )
}

/// What a question page holds besides the form's outcome.
pub(crate) struct Question<'a> {
    pub(crate) name: &'a str,
    pub(crate) sheet: &'a CourseSheet,
    pub(crate) sheet_index: usize,
    /// The attempts used, for a student.
    pub(crate) used: Option<u32>,
    /// The text in the form.
    pub(crate) text: &'a str,
    /// Where the form posts to.
    pub(crate) action: String,
}

/// `GET /problems/NAME` (and the reply to a post when nothing is stored): the question, the
/// sheet's terms, the parts asked and the form; `above` (the feedback or an error) above
/// the form.
pub(crate) fn question(
    room: &Classroom,
    library: &Library,
    q: &Question,
    above: &str,
    options: &Options,
) -> Result<String, Failure> {
    let analysis = library.load(q.name)?.analysis(options)?;
    let cx = Context::default();
    let doc = document::build(&analysis, &cx);
    let mut body = html().blocks(&doc.blocks(false, &cx));
    body.push_str(&terms(room, q.sheet, q.used));
    body.push_str(above);
    body.push_str("<h2>What to give</h2>\n");
    body.push_str(&html().blocks(&[asked(&analysis)]));
    body.push_str(&answer_form(&q.action, q.text));
    if q.sheet.keys_released(room.now()) {
        body.push_str(&format!(
            "<p class=\"actions\"><a href=\"{}/key\">The answer key</a></p>\n",
            escape(&address(q.name))
        ));
    }
    Ok(shell(
        room,
        &doc.title,
        &[(sheet_anchor(q.sheet_index), q.sheet.title.clone())],
        &body,
    ))
}

/// The feedback of a report under a policy, its heading focused on load, a `role=status`
/// summary of the total and every part's verdict first.
pub(crate) fn feedback(
    report: &Report,
    reveal: Reveal,
    heading: &str,
    problem_text: &str,
) -> String {
    let shown = report.under(reveal);
    let right = shown
        .parts
        .iter()
        .filter(|p| p.counted && p.verdict == Verdict::Correct)
        .count();
    let counted = shown.parts.iter().filter(|p| p.counted).count();
    let mut summary = format!(
        "<p class=\"status\" role=\"status\">{} / {} marks: {right} of {counted} parts right.</p>\n<ul class=\"verdicts\">\n",
        marks(shown.marks),
        marks(shown.max)
    );
    for p in &shown.parts {
        summary.push_str(&format!(
            "<li><span>{}</span> <span class=\"v-{}\">{} · {} / {}</span></li>\n",
            escape(p.part.title()),
            p.verdict.name(),
            p.verdict.name().replace('_', " "),
            marks(p.marks),
            marks(p.max)
        ));
    }
    summary.push_str("</ul>\n");
    if let Some(hint) = super::hints::units(report, problem_text) {
        summary.push_str(&format!(
            "<p class=\"units\" id=\"units-hint\">{}</p>\n",
            escape(&hint)
        ));
    }
    summary.push_str(&format!(
        "<p class=\"hint\">The feedback shows {} (policy <code>{}</code>).</p>\n",
        reveal_words(shown.reveal),
        shown.reveal.name()
    ));
    let details = mdof_check::html::html(&shown, DIGITS);
    let top = format!("<h2 id=\"feedback-heading\" tabindex=\"-1\" autofocus>{}</h2>\n{summary}<h3>Part by part</h3>\n", escape(heading));
    details.replacen("<h2>Feedback</h2>\n", &top, 1)
}

/// `GET /attempts/ID`: the feedback first, then the answer as sent and the way on.
pub(crate) fn attempt(
    room: &Classroom,
    a: &Attempt,
    title: &str,
    report: &Report,
    number: usize,
    lecturer: bool,
    problem_text: &str,
) -> String {
    let now = room.now();
    let (reveal, sheet) = match room.course.sheet_of(&a.problem) {
        Some((i, s)) => (s.reveal_at(now), Some((i, s))),
        None => (Reveal::Verdicts, None),
    };
    let reveal = if lecturer { Reveal::Answers } else { reveal };
    let when = super::clock::Time(a.time).shown();
    let mut body = feedback(
        report,
        reveal,
        &format!("Feedback on attempt {number}"),
        problem_text,
    );
    body.insert_str(
        0,
        &format!(
            "<h1>{}</h1>\n<p class=\"dates\">Attempt {number}, {when}{}</p>\n",
            escape(title),
            if a.late { " (late)" } else { "" }
        ),
    );
    body.push_str(&format!(
        "<p class=\"actions\"><a href=\"{}\">Try again</a> <a href=\"/\">All sheets</a></p>\n<h2>Your answers as sent</h2>\n<pre class=\"answer\">{}</pre>\n",
        escape(&address(&a.problem)),
        escape(&a.answer)
    ));
    let mut trail = Vec::new();
    if let Some((i, s)) = sheet {
        trail.push((sheet_anchor(i), s.title.clone()));
    }
    trail.push((address(&a.problem), title.to_string()));
    shell(room, &format!("Attempt {number}: {title}"), &trail, &body)
}

/// The key page of a course: the worked solution with a way back.
pub(crate) fn key(room: &Classroom, key: String) -> String {
    let back = format!("<body>\n<nav aria-label=\"Back to\" style=\"font-family: system-ui, sans-serif; margin: 1em\"><a href=\"/\">{}</a></nav>\n", escape(&room.course.title));
    let key = key.replacen("<body>\n", &back, 1).replacen(
        "</style>",
        &format!("{FIGURE_STYLE}</style>"),
        1,
    );
    scrollable(key)
}

/// The page of a request without a valid link to a course with a roster (403).
pub(crate) fn forbidden(room: &Classroom) -> String {
    let body = "<h1>Open your personal link</h1>\n<p class=\"error\" id=\"error\">This course's pages are for the students on its list, each signed in by the personal link they were sent.</p>\n<p>Open the link from your e-mail (it looks like <code>https://…/s/…</code>) on this device: it signs you in here and takes you to your sheets.</p>\n<p>Lost it, or it no longer works? Ask your lecturer for a new one: a new link replaces the old.</p>\n";
    shell(room, "Sign in with your link", &[], body)
}

/// A refused request as a page that says what to do, with a way back.
pub(crate) fn error(room: &Classroom, f: &Failure) -> String {
    let (title, todo) = match f.status {
        400 => (
            "Something in the request is wrong",
            "Go back and check what you typed.",
        ),
        403 => (
            "Not allowed",
            "This page belongs to someone else, or is not released yet.",
        ),
        404 => (
            "There is no such page",
            "The sheets and their problems are listed on the course's first page.",
        ),
        405 => ("Not allowed here", "Use the page's links and forms."),
        409 => ("Not accepted", "Nothing was stored."),
        413 => (
            "Too large",
            "An answer is a short text: check what was pasted.",
        ),
        422 => (
            "Over the time budget",
            "Try again; if it happens again, tell your lecturer.",
        ),
        503 => (
            "The server is busy",
            "Nothing was stored: send it again in a few seconds.",
        ),
        _ => (
            "Something went wrong on the server",
            "Nothing was stored; tell your lecturer what you did.",
        ),
    };
    let help = f
        .help
        .as_deref()
        .map_or(String::new(), |h| format!("<p>{}</p>\n", escape(h)));
    let retry = if f.status == 503 {
        format!(
            "<p>Try again in {} s.</p>\n",
            seconds(Duration::from_secs(super::reply::RETRY_AFTER_SECONDS))
        )
    } else {
        String::new()
    };
    shell(
        room,
        title,
        &[],
        &format!(
            "<h1>{title}</h1>\n<p class=\"error\" id=\"error\">{}</p>\n{help}{retry}<p>{todo} <a href=\"/\">Back to the sheets</a>.</p>\n",
            escape(&f.error)
        ),
    )
}

/// What is wrong with a posted text, for the page.
pub(crate) fn trouble(f: &Failure) -> String {
    problem_with(f, "your answers")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_stacks_with_each_cell_labelled() {
        let html = "<p>x</p>\n<div class=\"table\"><table>\n<thead><tr><th>entry</th><th>you <code>wrote</code></th></tr></thead>\n<tbody>\n<tr><td>entry (1, 1)</td><td><code>M</code></td></tr>\n<tr><td>entry (2, 2)</td><td>—</td></tr>\n</tbody>\n</table></div>\n";
        let out = stacking(html);
        assert!(out.contains("<table class=\"stack\">"), "{out}");
        assert!(out.contains("<tr><td data-label=\"entry\">entry (1, 1)</td><td data-label=\"you wrote\"><code>M</code></td></tr>"), "{out}");
        assert!(out.contains("<td data-label=\"you wrote\">—</td>"), "{out}");
        assert_eq!(out.matches("data-label").count(), 4);
        assert_eq!(stacking("<p>no table</p>"), "<p>no table</p>");
    }
}
