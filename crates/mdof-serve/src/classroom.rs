//! A course being served: the course file, the clock, the records (when there is a roster)
//! and who is asking. A request's viewer is the lecturer (the admin token), a student (the
//! token of their link, by cookie or Bearer header) or nobody; the reports of recent
//! attempts are kept in memory so that the page after a submission need not mark it again.

use super::clock::{Clock, Time};
use super::course::{Course, CourseSheet};
use super::storage::{Store, Student};
use super::students::{new_token, plausible_token, sha256, token_of};
use super::CourseOptions;
use mdof_check::Report;
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

/// How many marked reports are kept in memory.
const KEPT_REPORTS: usize = 1024;

/// Who is asking.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Viewer {
    /// No valid token (every request when there is no roster).
    Nobody,
    /// A student of the roster.
    Student(Student),
    /// The lecturer.
    Lecturer,
}

/// The course's state while it is served.
pub(crate) struct Classroom {
    pub(crate) course: Course,
    pub(crate) clock: Clock,
    /// The records, when there is a roster.
    pub(crate) store: Option<Store>,
    admin: [u8; 32],
    /// The ids of the roster served: a student taken off it has no access any more.
    enrolled: std::collections::HashSet<String>,
    reports: Mutex<BTreeMap<i64, Arc<Report>>>,
}

impl Classroom {
    /// The course of the options, its records opened and the roster enrolled; with the
    /// admin token when it was made here (to be printed).
    pub(crate) fn open(o: &CourseOptions) -> Result<(Classroom, Option<String>), String> {
        let store = match &o.roster {
            Some(roster) => {
                let store = Store::open(&o.data)?;
                store.enrol(roster)?;
                Some(store)
            }
            None => None,
        };
        let (admin, made) = match &o.admin_token {
            Some(t) => (t.clone(), None),
            None => {
                let t = new_token()?;
                (t.clone(), Some(t))
            }
        };
        Ok((
            Classroom {
                course: o.course.clone(),
                clock: o.clock,
                store,
                admin: sha256(admin.as_bytes()),
                enrolled: o.roster.iter().flatten().map(|s| s.id.clone()).collect(),
                reports: Mutex::new(BTreeMap::new()),
            },
            made,
        ))
    }

    /// The current time.
    pub(crate) fn now(&self) -> Time {
        self.clock.now()
    }

    /// Whether students must identify themselves (there is a roster).
    pub(crate) fn has_roster(&self) -> bool {
        self.store.is_some()
    }

    /// The viewer a token stands for.
    pub(crate) fn viewer_of_token(&self, token: &str) -> Result<Viewer, String> {
        let hash = sha256(token.as_bytes());
        if hash == self.admin {
            return Ok(Viewer::Lecturer);
        }
        match &self.store {
            Some(store) if plausible_token(token) => Ok(store
                .student_of(&hash)?
                .filter(|s| self.enrolled.contains(&s.id))
                .map_or(Viewer::Nobody, Viewer::Student)),
            _ => Ok(Viewer::Nobody),
        }
    }

    /// The viewer of a request, from its cookie or Bearer header.
    pub(crate) fn viewer(&self, headers: &hyper::HeaderMap) -> Result<Viewer, String> {
        match token_of(headers) {
            Some(t) => self.viewer_of_token(&t),
            None => Ok(Viewer::Nobody),
        }
    }

    /// The open sheet a problem is in, with its index; None for a problem of no open sheet.
    pub(crate) fn open_sheet(&self, name: &str) -> Option<(usize, &CourseSheet)> {
        let now = self.now();
        self.course.sheet_of(name).filter(|(_, s)| s.is_open(now))
    }

    /// Keep a marked report for its attempt's page.
    pub(crate) fn keep(&self, id: i64, report: Arc<Report>) {
        let mut kept = self.reports.lock().unwrap_or_else(|p| p.into_inner());
        kept.insert(id, report);
        while kept.len() > KEPT_REPORTS {
            kept.pop_first();
        }
    }

    /// The kept report of an attempt.
    pub(crate) fn kept(&self, id: i64) -> Option<Arc<Report>> {
        self.reports
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .get(&id)
            .cloned()
    }
}
