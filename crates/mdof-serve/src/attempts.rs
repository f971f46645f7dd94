//! An attempt, on a worker: a posted answer marked against an open sheet's problem, checked
//! against the sheet's limit and due date, stored and committed (for a student of the
//! roster) before the reply, which is then a redirect to its page; without a roster (or for
//! the lecturer) the feedback comes back on the question page. The page of a stored attempt
//! shows the feedback under the sheet's reveal policy at the time it is viewed.

use super::api::{self, Against};
use super::classroom::{Classroom, Viewer};
use super::course::{CourseSheet, Late};
use super::course_pages::{self, Question};
use super::forgiving::normalise;
use super::form;
use super::pages::address;
use super::problems::{plausible, Library, NameError};
use super::reply::Failure;
use super::storage::{Attempt, NewAttempt, Refused};
use crate::Options;
use mdof_check::answers::{AnswerFile, ANSWER_FILE};
use mdof_check::{Report, Reveal};
use mdof_input::diagnostic::{printable, Source};
use std::sync::Arc;

/// What a post leads to.
pub(crate) enum Posted {
    /// Stored as this attempt: redirect to its page.
    Stored(i64),
    /// A page with its status (nothing stored).
    Page(u16, String),
}

/// The open sheet of a problem, or 404 as for a problem that is not served.
pub(crate) fn open_sheet<'a>(
    room: &'a Classroom,
    name: &str,
) -> Result<(usize, &'a CourseSheet), Failure> {
    room.open_sheet(name).ok_or_else(|| {
        let mut f = Failure::name(NameError::Unknown, name);
        f.help = Some("the course's first page lists the problems of the open sheets".into());
        f
    })
}

/// Refuse an attempt the sheet does not take any more: after the due date (unless late
/// attempts are accepted) or past the limit. Whether it is late.
fn admissible(room: &Classroom, sheet: &CourseSheet, used: u32) -> Result<bool, Failure> {
    let now = room.now();
    let late = sheet.is_past_due(now);
    if late && sheet.late == Late::Refuse {
        let due = sheet.due.map_or(String::new(), |t| t.shown());
        return Err(Failure::new(
            409,
            format!("this sheet was due {due}: attempts are no longer accepted"),
        )
        .help("the feedback on your attempts stays on your page"));
    }
    if let Some(max) = sheet.max_attempts {
        if used >= max {
            return Err(limit(max));
        }
    }
    Ok(late)
}

fn limit(max: u32) -> Failure {
    Failure::new(
        409,
        format!("you have used all {max} attempts at this problem"),
    )
    .help("your attempts and their feedback stay on your page")
}

/// Store a marked report as a student's attempt, within the sheet's limit.
fn store(
    room: &Classroom,
    student: &str,
    name: &str,
    text: &str,
    report: Report,
    sheet: &CourseSheet,
    late: bool,
) -> Result<i64, Failure> {
    let Some(store) = &room.store else {
        return Err(Failure::internal("there is no course database"));
    };
    let json = mdof_check::render::json(&report);
    let new = NewAttempt {
        student,
        problem: name,
        time: room.now().0,
        answer: text,
        report: &json,
        marks: report.marks,
        max: report.max,
        late,
    };
    match store.record(&new, sheet.max_attempts) {
        Ok(id) => {
            room.keep(id, Arc::new(report));
            Ok(id)
        }
        Err(Refused::Limit(max)) => Err(limit(max)),
        Err(Refused::Storage(e)) => {
            Err(Failure::internal(e).help("nothing was stored: send it again"))
        }
    }
}

/// `POST /problems/NAME` in a course.
pub(crate) fn post_page(
    room: &Classroom,
    library: &Library,
    name: &str,
    viewer: &Viewer,
    body: &[u8],
    options: &Options,
) -> Result<Posted, Failure> {
    let (index, sheet) = open_sheet(room, name)?;
    let text = match form::field(body, "answers") {
        Err(bad) => return Err(bad.failure("answers")),
        Ok(text) => normalise(&text.unwrap_or_default()),
    };
    let student = match (viewer, &room.store) {
        (Viewer::Student(s), Some(store)) => {
            Some((s, store.used(&s.id, name).map_err(Failure::internal)?))
        }
        _ => None,
    };
    let q = Question {
        name,
        sheet,
        sheet_index: index,
        used: student.as_ref().map(|(_, u)| *u),
        text: &text,
        action: match student {
            Some(_) => address(name),
            None => format!("{}#feedback", address(name)),
        },
    };
    if text.trim().is_empty() {
        let above = "<p class=\"error\" id=\"feedback\" role=\"alert\">Write your answers in the box, then check them.</p>\n";
        return Ok(Posted::Page(
            200,
            course_pages::question(room, library, &q, above, options)?,
        ));
    }
    let late = match &student {
        Some((_, used)) => admissible(room, sheet, *used)?,
        None => false,
    };
    let report = match api::mark(
        library,
        text.clone().into_bytes(),
        Against::Page(name),
        options,
    ) {
        Ok(r) => r,
        Err(f) if f.status == 400 => {
            let above = format!(
                "<div id=\"feedback\" role=\"alert\">{}</div>\n",
                course_pages::trouble(&f)
            );
            return Ok(Posted::Page(
                400,
                course_pages::question(room, library, &q, &above, options)?,
            ));
        }
        Err(f) => return Err(f),
    };
    match student {
        Some((s, _)) => store(room, &s.id, name, &text, report, sheet, late).map(Posted::Stored),
        None => {
            let reveal = reveal_for(room, viewer, sheet);
            let text = library.load(name)?.text.clone();
            let above = course_pages::feedback(&report, reveal, "Feedback", &text);
            Ok(Posted::Page(
                200,
                course_pages::question(room, library, &q, &above, options)?,
            ))
        }
    }
}

/// The policy a viewer sees: the lecturer everything, others the sheet's at this time.
fn reveal_for(room: &Classroom, viewer: &Viewer, sheet: &CourseSheet) -> Reveal {
    match viewer {
        Viewer::Lecturer => Reveal::Answers,
        _ => sheet.reveal_at(room.now()),
    }
}

/// `GET /problems/NAME` in a course.
pub(crate) fn get_page(
    room: &Classroom,
    library: &Library,
    name: &str,
    viewer: &Viewer,
    options: &Options,
) -> Result<String, Failure> {
    let (index, sheet) = open_sheet(room, name)?;
    let used = match (viewer, &room.store) {
        (Viewer::Student(s), Some(store)) => {
            Some(store.used(&s.id, name).map_err(Failure::internal)?)
        }
        _ => None,
    };
    let q = Question {
        name,
        sheet,
        sheet_index: index,
        used,
        text: "",
        action: match used {
            Some(_) => address(name),
            None => format!("{}#feedback", address(name)),
        },
    };
    course_pages::question(room, library, &q, "", options)
}

/// A stored attempt's report: the one kept since it was marked, or the answer marked again.
pub(crate) fn report_of(
    room: &Classroom,
    library: &Library,
    a: &Attempt,
    options: &Options,
) -> Result<Arc<Report>, Failure> {
    if let Some(r) = room.kept(a.id) {
        return Ok(r);
    }
    let r = Arc::new(api::mark(
        library,
        a.answer.clone().into_bytes(),
        Against::Page(&a.problem),
        options,
    )?);
    room.keep(a.id, Arc::clone(&r));
    Ok(r)
}

/// The attempt `id` if the viewer may see it (its student, or the lecturer).
pub(crate) fn visible(room: &Classroom, id: &str, viewer: &Viewer) -> Result<Attempt, Failure> {
    let unknown = || {
        Failure::new(404, format!("there is no attempt `{}`", printable(id)))
            .help("your attempts are listed on the course's first page")
    };
    let id: i64 = id.parse().map_err(|_| unknown())?;
    let store = room.store.as_ref().ok_or_else(unknown)?;
    let a = store
        .attempt(id)
        .map_err(Failure::internal)?
        .ok_or_else(unknown)?;
    match viewer {
        Viewer::Lecturer => Ok(a),
        Viewer::Student(s) if s.id == a.student => Ok(a),
        _ => Err(Failure::new(403, "this attempt is another student's")
            .help("your own attempts are listed on the course's first page")),
    }
}

/// `GET /attempts/ID`.
pub(crate) fn attempt_page(
    room: &Classroom,
    library: &Library,
    id: &str,
    viewer: &Viewer,
    options: &Options,
) -> Result<String, Failure> {
    let a = visible(room, id, viewer)?;
    let report = report_of(room, library, &a, options)?;
    let store = room
        .store
        .as_ref()
        .ok_or_else(|| Failure::internal("there is no course database"))?;
    let number = store
        .attempts_of(&a.student)
        .map_err(Failure::internal)?
        .iter()
        .filter(|b| b.problem == a.problem && b.id <= a.id)
        .count();
    let loaded = library.load(&a.problem)?;
    let title = loaded
        .problem
        .as_ref()
        .map_or_else(|_| a.problem.clone(), |p| p.title.clone());
    let lecturer = *viewer == Viewer::Lecturer;
    Ok(course_pages::attempt(
        room,
        &a,
        &title,
        &report,
        number,
        lecturer,
        &loaded.text,
    ))
}

/// The served problem an API answer file names (its `problem`, with or without `.toml`).
fn named(text: &[u8]) -> Result<String, Failure> {
    let source = Source::from_bytes(
        "answers.toml",
        normalise(&String::from_utf8_lossy(text)).into_bytes(),
        ANSWER_FILE,
    )
    .map_err(|d| Failure::input(&d))?;
    let file = AnswerFile::parse(source).map_err(|d| Failure::input(&d))?;
    let Some((written, _)) = &file.problem else {
        return Err(
            Failure::new(400, "this answer file does not name its problem")
                .help("add `problem = \"NAME\"`, NAME a problem of an open sheet"),
        );
    };
    let name = written.strip_suffix(".toml").unwrap_or(written);
    if !plausible(name) {
        return Err(Failure::name(NameError::Refused, written));
    }
    Ok(name.to_string())
}

/// `POST /api/check` in a course: the `mdof.check` JSON under the sheet's policy, and for
/// a student the attempt stored (its id with it).
pub(crate) fn api_check(
    room: &Classroom,
    library: &Library,
    viewer: &Viewer,
    text: Vec<u8>,
    options: &Options,
) -> Result<(String, Option<i64>), Failure> {
    let name = named(&text)?;
    let (_, sheet) = open_sheet(room, &name)?;
    let student = match (viewer, &room.store) {
        (Viewer::Student(s), Some(store)) => {
            Some((s, store.used(&s.id, &name).map_err(Failure::internal)?))
        }
        _ => None,
    };
    let late = match &student {
        Some((_, used)) => admissible(room, sheet, *used)?,
        None => false,
    };
    let typed = normalise(&String::from_utf8_lossy(&text));
    let report = api::mark(library, text, Against::Named, options)?;
    let reveal = reveal_for(room, viewer, sheet);
    let json = mdof_check::render::json_under(&report, reveal);
    let id = match student {
        Some((s, _)) => Some(store(room, &s.id, &name, &typed, report, sheet, late)?),
        None => None,
    };
    Ok((json, id))
}
