//! A course's records in SQLite under `--data DIR` (`DIR/course.sqlite3`): the students of
//! the roster, the hashes of their links' tokens, and every attempt (student, problem, time,
//! the answer text, the `mdof.check` JSON, marks, max, late or not). WAL mode, foreign keys
//! on, `synchronous = NORMAL` (a commit survives the process being killed), a versioned
//! schema (`PRAGMA user_version`) brought up to date by the migrations in order. An attempt
//! is counted against the limit and written in one immediate transaction, committed before
//! the reply is sent. A consistent copy while serving is SQLite's online backup.

use rusqlite::{params, Connection, OptionalExtension, TransactionBehavior};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Duration;

/// The database file in the data folder.
pub const DATABASE: &str = "course.sqlite3";

/// The schema, one migration per version: migration `i` takes version `i` to `i + 1`.
const MIGRATIONS: &[&str] = &[
    // 1: students, their tokens' hashes, attempts
    "CREATE TABLE students (
        id TEXT PRIMARY KEY NOT NULL,
        name TEXT NOT NULL,
        email TEXT
    ) STRICT;
    CREATE TABLE tokens (
        hash BLOB PRIMARY KEY NOT NULL,
        student TEXT NOT NULL REFERENCES students(id) ON DELETE CASCADE,
        issued INTEGER NOT NULL
    ) STRICT;
    CREATE INDEX tokens_of_student ON tokens(student);
    CREATE TABLE attempts (
        id INTEGER PRIMARY KEY,
        student TEXT NOT NULL REFERENCES students(id),
        problem TEXT NOT NULL,
        time INTEGER NOT NULL,
        answer TEXT NOT NULL,
        report TEXT NOT NULL,
        marks REAL NOT NULL,
        max REAL NOT NULL,
        late INTEGER NOT NULL DEFAULT 0
    ) STRICT;
    CREATE INDEX attempts_of_student ON attempts(student, problem, id);",
];

/// The schema version this build writes.
pub const SCHEMA_VERSION: i64 = MIGRATIONS.len() as i64;

/// A student of the roster.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Student {
    /// The id (a matriculation number, a login).
    pub id: String,
    /// The name shown on the pages.
    pub name: String,
    /// The e-mail address, if the roster gives one.
    pub email: Option<String>,
}

/// An attempt to store.
#[derive(Clone, Debug)]
pub struct NewAttempt<'a> {
    /// The student's id.
    pub student: &'a str,
    /// The problem's name.
    pub problem: &'a str,
    /// When, in seconds since 1970.
    pub time: i64,
    /// The answer text as posted.
    pub answer: &'a str,
    /// The `mdof.check` JSON of the marked answer (everything revealed).
    pub report: &'a str,
    /// The marks awarded.
    pub marks: f64,
    /// The marks available.
    pub max: f64,
    /// Made after the due date.
    pub late: bool,
}

/// A stored attempt.
#[derive(Clone, Debug, PartialEq)]
pub struct Attempt {
    /// Its id, the `ID` of `/attempts/ID`.
    pub id: i64,
    /// The student's id.
    pub student: String,
    /// The problem's name.
    pub problem: String,
    /// When, in seconds since 1970.
    pub time: i64,
    /// The answer text.
    pub answer: String,
    /// The `mdof.check` JSON.
    pub report: String,
    /// The marks awarded.
    pub marks: f64,
    /// The marks available.
    pub max: f64,
    /// Made after the due date.
    pub late: bool,
}

/// Why an attempt was not stored.
#[derive(Debug)]
pub enum Refused {
    /// The student has used every attempt (the limit).
    Limit(u32),
    /// The database failed.
    Storage(String),
}

/// The course's database.
pub struct Store {
    /// The connection that writes (one writer at a time, as SQLite has it).
    conn: Mutex<Connection>,
    /// The connection that reads: in WAL mode a read never waits for a write.
    reader: Mutex<Connection>,
    path: PathBuf,
}

fn failed(what: &str, e: &rusqlite::Error) -> String {
    format!("the course database {what}: {e}")
}

/// A connection in WAL mode with foreign keys on, waiting up to 10 s for a lock.
fn connect(path: &Path) -> Result<Connection, String> {
    let conn = Connection::open(path)
        .map_err(|e| failed(&format!("`{}` cannot be opened", path.display()), &e))?;
    let setup = || -> rusqlite::Result<()> {
        conn.busy_timeout(Duration::from_secs(10))?;
        conn.pragma_update(None, "journal_mode", "WAL")?;
        conn.pragma_update(None, "synchronous", "NORMAL")?;
        conn.pragma_update(None, "foreign_keys", "ON")?;
        Ok(())
    };
    setup().map_err(|e| failed("cannot be set up", &e))?;
    Ok(conn)
}

impl Store {
    /// Open (creating the folder and the database if need be) and migrate.
    pub fn open(dir: &Path) -> Result<Store, String> {
        std::fs::create_dir_all(dir).map_err(|e| {
            format!(
                "cannot create the data folder `{}`: {}",
                mdof_input::diagnostic::printable(&dir.display().to_string()),
                mdof_input::diagnostic::describe_io(&e)
            )
        })?;
        let path = dir.join(DATABASE);
        let mut store = Store {
            conn: Mutex::new(connect(&path)?),
            reader: Mutex::new(connect(&path)?),
            path,
        };
        store.migrate()?;
        Ok(store)
    }

    /// Where the database is.
    pub fn path(&self) -> &Path {
        &self.path
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Connection> {
        self.conn.lock().unwrap_or_else(|p| p.into_inner())
    }

    fn read(&self) -> std::sync::MutexGuard<'_, Connection> {
        self.reader.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Bring the schema up to [`SCHEMA_VERSION`]; a newer database is refused.
    fn migrate(&mut self) -> Result<(), String> {
        let conn = self.conn.get_mut().unwrap_or_else(|p| p.into_inner());
        let version: i64 = conn
            .pragma_query_value(None, "user_version", |r| r.get(0))
            .map_err(|e| failed("cannot be read", &e))?;
        if version > SCHEMA_VERSION {
            return Err(format!(
                "the course database `{}` has schema version {version}, newer than this mdof's {SCHEMA_VERSION}: run a newer mdof",
                self.path.display()
            ));
        }
        for (v, sql) in MIGRATIONS.iter().enumerate().skip(version as usize) {
            let tx = conn
                .transaction_with_behavior(TransactionBehavior::Exclusive)
                .map_err(|e| failed("cannot be migrated", &e))?;
            tx.execute_batch(sql)
                .and_then(|()| tx.pragma_update(None, "user_version", (v + 1) as i64))
                .and_then(|()| tx.commit())
                .map_err(|e| failed(&format!("cannot be migrated to version {}", v + 1), &e))?;
        }
        Ok(())
    }

    /// The schema version of the database.
    pub fn version(&self) -> i64 {
        self.read()
            .pragma_query_value(None, "user_version", |r| r.get(0))
            .unwrap_or(0)
    }

    /// Add the roster's students, or update their names and addresses.
    pub fn enrol(&self, roster: &[Student]) -> Result<(), String> {
        let mut conn = self.lock();
        let tx = conn
            .transaction_with_behavior(TransactionBehavior::Immediate)
            .map_err(|e| failed("cannot be written", &e))?;
        for s in roster {
            tx.execute(
                "INSERT INTO students (id, name, email) VALUES (?1, ?2, ?3)
                 ON CONFLICT(id) DO UPDATE SET name = excluded.name, email = excluded.email",
                params![s.id, s.name, s.email],
            )
            .map_err(|e| failed("cannot be written", &e))?;
        }
        tx.commit().map_err(|e| failed("cannot be written", &e))
    }

    /// Replace every token of the students given by these hashes (new links: the old ones
    /// stop working).
    pub fn issue(&self, hashes: &[(String, [u8; 32])], time: i64) -> Result<(), String> {
        let mut conn = self.lock();
        let tx = conn
            .transaction_with_behavior(TransactionBehavior::Immediate)
            .map_err(|e| failed("cannot be written", &e))?;
        for (student, hash) in hashes {
            tx.execute("DELETE FROM tokens WHERE student = ?1", params![student])
                .and_then(|_| {
                    tx.execute(
                        "INSERT INTO tokens (hash, student, issued) VALUES (?1, ?2, ?3)",
                        params![&hash[..], student, time],
                    )
                })
                .map_err(|e| failed("cannot be written", &e))?;
        }
        tx.commit().map_err(|e| failed("cannot be written", &e))
    }

    /// The student whose token has this hash.
    pub fn student_of(&self, hash: &[u8; 32]) -> Result<Option<Student>, String> {
        self.read()
            .query_row(
                "SELECT s.id, s.name, s.email FROM tokens t JOIN students s ON s.id = t.student WHERE t.hash = ?1",
                params![&hash[..]],
                |r| {
                    Ok(Student {
                        id: r.get(0)?,
                        name: r.get(1)?,
                        email: r.get(2)?,
                    })
                },
            )
            .optional()
            .map_err(|e| failed("cannot be read", &e))
    }

    /// Every student, by id.
    pub fn students(&self) -> Result<Vec<Student>, String> {
        let conn = self.read();
        let mut st = conn
            .prepare("SELECT id, name, email FROM students ORDER BY id")
            .map_err(|e| failed("cannot be read", &e))?;
        let rows = st
            .query_map([], |r| {
                Ok(Student {
                    id: r.get(0)?,
                    name: r.get(1)?,
                    email: r.get(2)?,
                })
            })
            .and_then(|rows| rows.collect::<rusqlite::Result<Vec<_>>>());
        rows.map_err(|e| failed("cannot be read", &e))
    }

    /// Store an attempt unless the student has used `limit` attempts at the problem: the
    /// count and the insert in one transaction, committed on return. Its id.
    pub fn record(&self, a: &NewAttempt, limit: Option<u32>) -> Result<i64, Refused> {
        let fail = |e: rusqlite::Error| Refused::Storage(failed("cannot be written", &e));
        let mut conn = self.lock();
        let tx = conn
            .transaction_with_behavior(TransactionBehavior::Immediate)
            .map_err(fail)?;
        if let Some(limit) = limit {
            let used: i64 = tx
                .query_row(
                    "SELECT count(*) FROM attempts WHERE student = ?1 AND problem = ?2",
                    params![a.student, a.problem],
                    |r| r.get(0),
                )
                .map_err(fail)?;
            if used >= i64::from(limit) {
                return Err(Refused::Limit(limit));
            }
        }
        tx.execute(
            "INSERT INTO attempts (student, problem, time, answer, report, marks, max, late)
             VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
            params![a.student, a.problem, a.time, a.answer, a.report, a.marks, a.max, a.late],
        )
        .map_err(fail)?;
        let id = tx.last_insert_rowid();
        tx.commit().map_err(fail)?;
        Ok(id)
    }

    /// The number of attempts a student has made at a problem.
    pub fn used(&self, student: &str, problem: &str) -> Result<u32, String> {
        self.read()
            .query_row(
                "SELECT count(*) FROM attempts WHERE student = ?1 AND problem = ?2",
                params![student, problem],
                |r| r.get::<_, i64>(0),
            )
            .map(|n| n as u32)
            .map_err(|e| failed("cannot be read", &e))
    }

    fn select(&self, filter: &str, p: impl rusqlite::Params) -> Result<Vec<Attempt>, String> {
        let conn = self.read();
        let sql = format!(
            "SELECT id, student, problem, time, answer, report, marks, max, late FROM attempts {filter} ORDER BY id"
        );
        let mut st = conn
            .prepare(&sql)
            .map_err(|e| failed("cannot be read", &e))?;
        let rows = st
            .query_map(p, |r| {
                Ok(Attempt {
                    id: r.get(0)?,
                    student: r.get(1)?,
                    problem: r.get(2)?,
                    time: r.get(3)?,
                    answer: r.get(4)?,
                    report: r.get(5)?,
                    marks: r.get(6)?,
                    max: r.get(7)?,
                    late: r.get(8)?,
                })
            })
            .and_then(|rows| rows.collect::<rusqlite::Result<Vec<_>>>());
        rows.map_err(|e| failed("cannot be read", &e))
    }

    /// The attempt with this id.
    pub fn attempt(&self, id: i64) -> Result<Option<Attempt>, String> {
        Ok(self.select("WHERE id = ?1", params![id])?.pop())
    }

    /// A student's attempts, oldest first.
    pub fn attempts_of(&self, student: &str) -> Result<Vec<Attempt>, String> {
        self.select("WHERE student = ?1", params![student])
    }

    /// Every attempt, oldest first.
    pub fn all(&self) -> Result<Vec<Attempt>, String> {
        self.select("", [])
    }

    /// The number of attempts stored.
    pub fn count(&self) -> Result<i64, String> {
        self.read()
            .query_row("SELECT count(*) FROM attempts", [], |r| r.get(0))
            .map_err(|e| failed("cannot be read", &e))
    }

    /// A consistent copy of the database in `to` (SQLite's online backup: the server may
    /// go on writing meanwhile).
    pub fn backup(&self, to: &Path) -> Result<(), String> {
        if to.exists() {
            return Err(format!(
                "`{}` exists: the backup is written to a new file",
                mdof_input::diagnostic::printable(&to.display().to_string())
            ));
        }
        let copied = self.copy_to(to);
        if copied.is_err() {
            // no half-written copy left behind
            let _ = std::fs::remove_file(to);
        }
        copied
    }

    fn copy_to(&self, to: &Path) -> Result<(), String> {
        let fail =
            |e: rusqlite::Error| failed(&format!("cannot be copied to `{}`", to.display()), &e);
        let mut copy = Connection::open(to).map_err(fail)?;
        let source = self.read();
        // every page in one step: a consistent snapshot, never restarted by a write
        let backup = rusqlite::backup::Backup::new(&source, &mut copy).map_err(fail)?;
        let started = std::time::Instant::now();
        loop {
            match backup.step(-1).map_err(fail)? {
                rusqlite::backup::StepResult::Done => return Ok(()),
                _ if started.elapsed() > Duration::from_secs(60) => {
                    return Err(format!(
                        "the course database stayed locked for a minute: `{}` is not written",
                        to.display()
                    ))
                }
                // busy or locked by a writer: again in a moment
                _ => std::thread::sleep(Duration::from_millis(20)),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("mdof-storage-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    fn attempt<'a>(student: &'a str, marks: f64) -> NewAttempt<'a> {
        NewAttempt {
            student,
            problem: "three-sledges",
            time: 1_893_628_800,
            answer: "mass_matrix = [[\"m\"]]",
            report: "{}",
            marks,
            max: 10.0,
            late: false,
        }
    }

    #[test]
    fn attempts_are_kept_across_a_reopen_and_limited() {
        let dir = scratch("reopen");
        let roster = [Student {
            id: "s1".into(),
            name: "Ada".into(),
            email: None,
        }];
        {
            let store = Store::open(&dir).unwrap();
            assert_eq!(store.version(), SCHEMA_VERSION);
            store.enrol(&roster).unwrap();
            assert_eq!(store.record(&attempt("s1", 3.0), Some(2)).unwrap(), 1);
            assert_eq!(store.record(&attempt("s1", 5.5), Some(2)).unwrap(), 2);
            assert!(matches!(
                store.record(&attempt("s1", 9.0), Some(2)),
                Err(Refused::Limit(2))
            ));
        }
        let store = Store::open(&dir).unwrap();
        let kept = store.attempts_of("s1").unwrap();
        assert_eq!(kept.iter().map(|a| a.marks).collect::<Vec<_>>(), [3.0, 5.5]);
        assert_eq!(store.used("s1", "three-sledges").unwrap(), 2);
        assert_eq!(
            store.attempt(2).unwrap().unwrap().answer,
            "mass_matrix = [[\"m\"]]"
        );
        // a student not on the roster cannot have attempts: the foreign key holds
        assert!(matches!(
            store.record(&attempt("nobody", 1.0), None),
            Err(Refused::Storage(_))
        ));
        let copy = dir.join("copy.sqlite3");
        store.backup(&copy).unwrap();
        let conn = Connection::open(&copy).unwrap();
        let n: i64 = conn
            .query_row("SELECT count(*) FROM attempts", [], |r| r.get(0))
            .unwrap();
        assert_eq!(n, 2);
        assert!(
            store.backup(&copy).is_err(),
            "an existing file is not overwritten"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn new_tokens_replace_the_old() {
        let dir = scratch("tokens");
        let store = Store::open(&dir).unwrap();
        store
            .enrol(&[Student {
                id: "s1".into(),
                name: "Ada".into(),
                email: Some("a@x".into()),
            }])
            .unwrap();
        store.issue(&[("s1".into(), [1; 32])], 0).unwrap();
        assert_eq!(store.student_of(&[1; 32]).unwrap().unwrap().name, "Ada");
        store.issue(&[("s1".into(), [2; 32])], 0).unwrap();
        assert!(store.student_of(&[1; 32]).unwrap().is_none());
        assert!(store.student_of(&[2; 32]).unwrap().is_some());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
