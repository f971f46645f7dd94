//! The course pages, HTML that needs no script: the list of problems, a problem's question
//! page with its answer form (posted back to the server, which replies with the same page
//! and the feedback), its answer key, the playground and the error pages. The content is
//! rendered by `report::render::html` and `check::html`, formulas in MathML.

use super::api::{self, Against};
use super::form;
use super::problems::Library;
use super::reply::{seconds, Failure};
use super::Options;
use mdof_analysis::Analysis;
use mdof_check::html as feedback;
use mdof_report::block::{Block, Inline, Table};
use mdof_report::document;
use mdof_report::render::html::{escape, Html, STYLE};
use mdof_report::steps::Context;
use std::time::Duration;

/// Significant figures of the numbers on the pages, as in the keys.
pub(crate) const DIGITS: usize = 4;

/// The pages' own style, after the keys'.
pub(crate) const PAGE_STYLE: &str = r#"nav { font-family: system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif; font-size: 0.92em; margin-bottom: 1em; }
ul.problems { list-style: none; padding: 0; }
ul.problems > li { margin: 0 0 1.2em; }
ul.problems > li > a { font-weight: 600; }
form { margin: 1.5em 0; }
label { display: block; font-weight: 600; margin-bottom: 0.4em; }
textarea { width: 100%; min-height: 14em; font: 0.9em/1.4 ui-monospace, "DejaVu Sans Mono", monospace; padding: 0.5em; border: 1px solid var(--rule); border-radius: 4px; }
button { margin-top: 0.6em; font: inherit; padding: 0.35em 1.2em; }
.hint { color: var(--muted); font-size: 0.92em; }
.error { background: #ffebe9; border-left: 4px solid #cf222e; padding: 0.5em 0.9em; margin: 1em 0; }
#feedback .part { border-left: 4px solid var(--rule); padding: 0.1em 0 0.1em 0.9em; margin: 1em 0; }
#feedback .part.correct { border-left-color: #1a7f37; }
#feedback .part.incorrect, #feedback .part.invalid { border-left-color: #cf222e; }
#feedback .part.carried_forward { border-left-color: #9a6700; }
#feedback .marks { float: right; font-weight: normal; }
"#;

/// A page: the shared head, a link back to the list, and the body.
fn page(title: &str, body: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n<title>{}</title>\n<style>\n{STYLE}{PAGE_STYLE}</style>\n</head>\n<body>\n<main>\n<nav><a href=\"/\">Problems</a></nav>\n{body}</main>\n</body>\n</html>\n",
        escape(title)
    )
}

pub(crate) fn html() -> Html {
    Html { digits: DIGITS }
}

/// A problem's address: `/problems/NAME`, the name percent-encoded.
pub(crate) fn address(name: &str) -> String {
    format!("/problems/{}", form::encode(name))
}

/// `GET /`: every problem of the folder, with its title and description, linked.
pub(crate) fn index(
    library: &Library,
    show_keys: bool,
    playground: bool,
) -> Result<String, Failure> {
    let listed = library
        .list()
        .map_err(|_| Failure::internal("the problems folder cannot be read"))?;
    let mut body = String::from("<h1>Problems</h1>\n");
    if playground {
        body.push_str(
            "<p><a href=\"/playground\">The playground</a>: solve any problem file.</p>\n",
        );
    }
    if listed.is_empty() {
        body.push_str("<p>There are no problems in this folder.</p>\n");
    }
    body.push_str("<ul class=\"problems\">\n");
    for (name, _) in &listed {
        let loaded = library.load(name)?;
        let (title, description) = match &loaded.problem {
            Ok(p) => (p.title.clone(), p.description.clone()),
            Err(_) => (
                name.clone(),
                Some("This problem file does not load.".into()),
            ),
        };
        body.push_str(&format!(
            "<li><a href=\"{}\">{}</a>\n",
            escape(&address(name)),
            escape(&title)
        ));
        if show_keys {
            body.push_str(&format!(
                "<span class=\"hint\"> · <a href=\"{}/key\">answer key</a></span>\n",
                escape(&address(name))
            ));
        }
        if let Some(d) = description {
            body.push_str(&html().blocks(&mdof_report::markup::blocks(&d)));
        }
        body.push_str("</li>\n");
    }
    body.push_str("</ul>\n");
    Ok(page("Problems", &body))
}

/// The parts a student is asked for (`mdof_input::marking::asked`, the list `mdof check`
/// marks out of): what to find, the key to write it under, an example and the marks.
pub(crate) fn asked(a: &Analysis) -> Block {
    let parts = mdof_input::marking::asked(a.problem());
    Block::Table(Table {
        header: vec![
            vec![Inline::Text("find".into())],
            vec![Inline::Text("write it as".into())],
            vec![Inline::Text("for example".into())],
            vec![Inline::Text("marks".into())],
        ],
        rows: parts
            .iter()
            .map(|(p, marks)| {
                vec![
                    vec![Inline::Text(p.title().into())],
                    vec![Inline::Code(p.name().into())],
                    vec![Inline::Code(p.example().into())],
                    vec![Inline::Text(mdof_check::render::marks(*marks))],
                ]
            })
            .collect(),
    })
}

pub(crate) const ANSWERS_HINT: &str = "One line per answer, as in the [answers] table of an answer file (the header line may be left out): expressions in quotes, matrices by rows, e.g. mass_matrix = [[\"2*m\", 0], [0, \"m\"]] or natural_frequencies = [\"sqrt(k/m)\", \"1.2 Hz\"].";

/// `GET` and `POST /problems/NAME`: the question, the form, and after a submission the
/// feedback (or what is wrong with the text), the text kept in the form. The status.
pub(crate) fn question(
    library: &Library,
    name: &str,
    posted: Option<Vec<u8>>,
    options: &Options,
) -> Result<(u16, String), Failure> {
    let loaded = library.load(name)?;
    let analysis = loaded.analysis(options)?;
    let cx = Context::default();
    let doc = document::build(&analysis, &cx);
    let mut body = html().blocks(&doc.blocks(false, &cx));
    body.push_str("<h2>Your answers</h2>\n");
    body.push_str(&html().blocks(&[asked(&analysis)]));
    let text = match posted.as_deref().map(|b| form::field(b, "answers")) {
        Some(Err(bad)) => return Err(bad.failure("answers")),
        Some(Ok(text)) => super::forgiving::normalise(&text.unwrap_or_default()),
        None => String::new(),
    };
    body.push_str(&format!(
        "<form id=\"answer\" method=\"post\" action=\"{}\">\n<label for=\"answers\">Answers</label>\n<textarea id=\"answers\" name=\"answers\" rows=\"14\" spellcheck=\"false\" autocapitalize=\"off\" autocorrect=\"off\" autocomplete=\"off\">{}</textarea>\n<p class=\"hint\">{}</p>\n<button type=\"submit\">Check</button>\n</form>\n",
        escape(&address(name)),
        escape(&text),
        escape(ANSWERS_HINT)
    ));
    let mut status = 200;
    if posted.is_some() {
        if text.trim().is_empty() {
            body.push_str(
                "<p class=\"error\">Write your answers in the box, then check them.</p>\n",
            );
        } else {
            match api::mark(library, text.into_bytes(), Against::Page(name), options) {
                Ok(report) => body.push_str(&feedback::html(&report, DIGITS)),
                Err(f) => {
                    status = f.status;
                    body.push_str(&problem_with(&f, "your answers"));
                }
            }
        }
    }
    Ok((status, page(&doc.title, &body)))
}

/// What is wrong with a posted text, at its line and column.
pub(crate) fn problem_with(f: &Failure, what: &str) -> String {
    let at = match (f.line, f.column) {
        (Some(l), Some(c)) => format!(" (line {l}, column {c})"),
        _ => String::new(),
    };
    let help = f
        .help
        .as_deref()
        .map(in_page_terms)
        .map_or(String::new(), |h| format!("<br/>{}", escape(&h)));
    format!(
        "<p class=\"error\" id=\"error\"><strong>There is a problem with {what}{at}:</strong> {}{help}</p>\n",
        escape(&f.error)
    )
}

/// A help line as a student on the page needs it: the syntax itself instead of a pointer
/// to the README, which a student does not have.
fn in_page_terms(help: &str) -> String {
    if help.contains("README.md") {
        "write one answer a line: its key (from the table of parts above), =, then the value; expressions in double quotes, matrices by rows, e.g. mass_matrix = [[\"2*m\", 0], [0, \"m\"]]".into()
    } else {
        help.to_string()
    }
}

/// `GET /problems/NAME/key`: the answer key, as `mdof solve --format html` writes it.
pub(crate) fn key(library: &Library, name: &str, options: &Options) -> Result<String, Failure> {
    let started = std::time::Instant::now();
    let analysis = library.load(name)?.analysis(options)?;
    api::within(options, started, "writing the answer key", || {
        mdof_report::formats::html(&analysis, DIGITS)
    })
}

/// The problem the playground starts with.
const EXAMPLE: &str = r#"title = "Two masses, three springs"
coordinates = ["x1", "x2"]

[parameters]
m = "1 kg"
k = "100 N/m"

[energies]
kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
potential = "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2"
"#;

/// `GET` and `POST /playground`: a problem file in a form and, once posted, its worked
/// solution under it (or what is wrong with it). The status.
pub(crate) fn playground(
    posted: Option<Vec<u8>>,
    options: &Options,
) -> Result<(u16, String), Failure> {
    let text = match posted.as_deref().map(|b| form::field(b, "problem")) {
        Some(Err(bad)) => return Err(bad.failure("problem")),
        Some(Ok(text)) => text.unwrap_or_default(),
        None => EXAMPLE.to_string(),
    };
    let mut body = String::from("<h1>Playground</h1>\n<p>Write a problem file (README.md, Problem files) and solve it: the worked solution appears under the form.</p>\n");
    body.push_str(&format!(
        "<form id=\"problem\" method=\"post\" action=\"/playground\">\n<label for=\"problem-text\">Problem file</label>\n<textarea id=\"problem-text\" name=\"problem\" rows=\"18\" spellcheck=\"false\" autocapitalize=\"off\">{}</textarea>\n<button type=\"submit\">Solve</button>\n</form>\n",
        escape(&text)
    ));
    let mut status = 200;
    if posted.is_some() {
        let solution = |a: &Analysis| {
            let cx = Context::default();
            let doc = document::build(a, &cx);
            html().blocks(&doc.blocks(true, &cx))
        };
        match api::solve(text.into_bytes(), options, solution) {
            Ok(blocks) => {
                body.push_str("<section id=\"solution\">\n");
                body.push_str(&blocks);
                body.push_str("</section>\n");
            }
            Err(f) => {
                status = f.status;
                body.push_str(&problem_with(&f, "the problem file"));
            }
        }
    }
    Ok((status, page("Playground", &body)))
}

/// The page of a refused request.
pub(crate) fn error(f: &Failure) -> String {
    let title = match f.status {
        400 => "Bad request",
        404 => "Not found",
        405 => "Method not allowed",
        413 => "Too large",
        422 => "Over the budget",
        503 => "Busy",
        _ => "Error",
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
    page(
        title,
        &format!(
            "<h1>{title}</h1>\n<p class=\"error\" id=\"error\">{}</p>\n{help}{retry}",
            escape(&f.error)
        ),
    )
}
