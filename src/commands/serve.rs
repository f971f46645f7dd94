//! `mdof serve`: the problems of a folder, or a course's sheets, as course pages and a
//! JSON API, until the server is stopped; and beside it, on the same data folder, `mdof
//! serve links` (the students' personal links), `export` (the gradebook) and `backup`.

use crate::{CommandError, Outcome};
use mdof_serve::clock::{Clock, Time};
use mdof_serve::course::Course;
use mdof_serve::records::{self, ExportError, Policy};
use mdof_serve::students;
use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// The options of `mdof serve`.
#[derive(Clone, Debug)]
pub struct ServeOptions {
    /// The folder of problem files.
    pub problems: PathBuf,
    /// The address to listen on (port 0: any free port).
    pub addr: SocketAddr,
    /// Serve each problem's answer key.
    pub show_keys: bool,
    /// Serve the playground and `POST /api/solve`.
    pub playground: bool,
    /// The number of workers doing the exact work (None: one per core).
    pub workers: Option<usize>,
    /// How many requests may wait for a worker.
    pub queue: usize,
    /// The wall-clock budget of a request's work.
    pub budget: Duration,
    /// The memory a request's work may hold, in MiB.
    pub memory_mb: u64,
    /// A course file to serve instead of the folder.
    pub course: Option<PathBuf>,
    /// The roster of the course (then attempts are stored).
    pub roster: Option<PathBuf>,
    /// The data folder.
    pub data: PathBuf,
    /// A fixed time for the clock (RFC 3339), for tests.
    pub now: Option<String>,
    /// A file holding the lecturer's token.
    pub admin_token_file: Option<PathBuf>,
}

fn shown(p: &Path) -> String {
    mdof_input::diagnostic::printable(&p.display().to_string())
}

/// The clock of `--now`.
fn clock(now: Option<&str>) -> Result<Clock, CommandError> {
    match now {
        None => Ok(Clock::default()),
        Some(t) => Time::parse(t)
            .map(|t| Clock { fixed: Some(t) })
            .map_err(|message| CommandError::Usage {
                message: format!("--now: {message}"),
                help: "write --now 2030-01-03T00:00:00Z".into(),
            }),
    }
}

/// The lecturer's token from its file: one line, at least 16 characters.
fn admin_token(file: &Path) -> Result<String, CommandError> {
    let text = std::fs::read_to_string(file).map_err(|e| CommandError::Unreadable {
        message: format!(
            "cannot read the admin token file `{}`: {}",
            shown(file),
            mdof_input::diagnostic::describe_io(&e)
        ),
        help: None,
    })?;
    let token = text.trim().to_string();
    if token.len() < 16 || token.contains(char::is_whitespace) {
        return Err(CommandError::Usage {
            message: format!(
                "the admin token in `{}` is too short or has spaces",
                shown(file)
            ),
            help:
                "write one line of at least 16 random characters, e.g. from `openssl rand -hex 16`"
                    .into(),
        });
    }
    Ok(token)
}

/// The course of `--course`, read and checked.
fn course(path: &Path) -> Result<Course, CommandError> {
    Course::load(&path.to_string_lossy()).map_err(CommandError::Input)
}

/// Serve until SIGTERM or Ctrl-C.
pub fn serve(options: &ServeOptions) -> Result<Outcome, CommandError> {
    let clock = clock(options.now.as_deref())?;
    let course = match &options.course {
        None => {
            if let Some(r) = &options.roster {
                return Err(CommandError::Usage {
                    message: format!("--roster `{}` without --course", shown(r)),
                    help: "a roster is the list of a course's students: serve the course with --course course.toml --roster roster.csv".into(),
                });
            }
            None
        }
        Some(path) => Some(mdof_serve::CourseOptions {
            course: course(path)?,
            folder: path
                .parent()
                .filter(|p| !p.as_os_str().is_empty())
                .map_or_else(|| PathBuf::from("."), Path::to_path_buf),
            roster: match &options.roster {
                Some(r) => {
                    Some(students::roster(&r.to_string_lossy()).map_err(CommandError::Input)?)
                }
                None => None,
            },
            data: options.data.clone(),
            clock,
            admin_token: options
                .admin_token_file
                .as_deref()
                .map(admin_token)
                .transpose()?,
        }),
    };
    let workers = options.workers.unwrap_or_else(mdof_serve::default_workers);
    let options = mdof_serve::Options {
        problems: options.problems.clone(),
        addr: options.addr,
        show_keys: options.show_keys,
        playground: options.playground,
        workers,
        queue: options.queue,
        budget: options.budget,
        memory: options.memory_mb << 20,
        address_space: crate::limits::address_space(),
        course,
    };
    mdof_serve::run(options).map_err(CommandError::Serve)?;
    Ok(Outcome::default())
}

/// `mdof serve links`: a new personal link for each student of the roster, printed as
/// `ID<TAB>URL`; the old links stop working.
pub fn links(
    course_file: &Path,
    roster: &Path,
    base_url: &str,
    data: &Path,
) -> Result<Outcome, CommandError> {
    course(course_file)?;
    let students = students::roster(&roster.to_string_lossy()).map_err(CommandError::Input)?;
    let text = records::links(data, &students, base_url).map_err(|message| CommandError::Usage {
        message,
        help: "mdof serve links --course course.toml --roster roster.csv --base-url https://vibrations.example.org --data mdof-data".into(),
    })?;
    Ok(Outcome {
        stdout: text,
        ..Outcome::default()
    })
}

/// `mdof serve export`: the gradebook of the stored attempts, written whole to `to`.
pub fn export(
    data: &Path,
    course_file: &Path,
    to: &Path,
    policy: Policy,
) -> Result<Outcome, CommandError> {
    let c = course(course_file)?;
    let csv = records::export(data, &c, policy).map_err(|e| match e {
        ExportError::Input(d) => CommandError::Input(d),
        ExportError::Data(message) => CommandError::Unreadable {
            message,
            help: None,
        },
    })?;
    let partial = to.with_extension("csv.partial");
    std::fs::write(&partial, csv)
        .and_then(|()| std::fs::rename(&partial, to))
        .map_err(|e| {
            CommandError::Write(format!(
                "cannot write `{}`: {}",
                shown(to),
                mdof_input::diagnostic::describe_io(&e)
            ))
        })?;
    Ok(Outcome {
        stdout: format!("wrote {}\n", shown(to)),
        written: vec![to.to_path_buf()],
        ..Outcome::default()
    })
}

/// `mdof serve backup`: a consistent copy of the data folder's database, while serving.
pub fn backup(data: &Path, to: &Path) -> Result<Outcome, CommandError> {
    records::backup(data, to).map_err(CommandError::Write)?;
    Ok(Outcome {
        stdout: format!("wrote {}\n", shown(to)),
        written: vec![to.to_path_buf()],
        ..Outcome::default()
    })
}
