//! The work behind the endpoints, run on a worker: marking an answer file against a served
//! problem (`mdof check`), and solving a posted problem file (`mdof solve`), each under the
//! wall-clock budget and the memory share of a request as well as the exact layer's work
//! budgets: parsing, analysing and writing the solution all stop when the budget is spent,
//! so the worker is free again within a moment of the deadline.

use super::problems::{analyse_within, matrix_files, plausible, Library, NameError};
use super::reply::Failure;
use super::Options;
use mdof_algebra::budget::{self, Budget, Limit};
use mdof_analysis::Analysis;
use mdof_check::answers::{AnswerFile, ANSWER_FILE};
use mdof_check::{check, Report};
use mdof_input::diagnostic::{printable, Diagnostic, Source, PROBLEM_FILE};
use mdof_input::Problem;
use std::time::Instant;

/// The name a posted answer file gives a posted problem, for messages.
const ANSWERS_NAME: &str = "answers.toml";
/// The name a posted problem file has in messages.
const PROBLEM_NAME: &str = "problem.toml";

/// Which problem an answer file is marked against.
pub(crate) enum Against<'a> {
    /// The answer file's own `problem`, a served problem's name (`/api/check`).
    Named,
    /// The problem of the page it was posted on; its `problem`, if any, is not read.
    Page(&'a str),
}

/// An answer file's text marked against a served problem within `wall`.
pub(crate) fn mark(
    library: &Library,
    text: Vec<u8>,
    against: Against,
    options: &Options,
) -> Result<Report, Failure> {
    let started = Instant::now();
    let text = super::forgiving::normalise_bytes(text);
    let source =
        Source::from_bytes(ANSWERS_NAME, text, ANSWER_FILE).map_err(|d| Failure::input(&d))?;
    let whole = source.text.lines().any(|l| l.trim() == "[answers]");
    let file = match against {
        // a page's form holds the [answers] table, its header line optional
        Against::Page(_) if !whole => AnswerFile::parse_answers(source),
        _ => AnswerFile::parse(source),
    }
    .map_err(|d| Failure::input(&d))?;
    if let Some((id, span)) = &file.variant {
        return Err(Failure::input(
            &Diagnostic::new(format!(
                "this answer file answers variant `{}`; the server marks the problems of its folder",
                printable(id)
            ))
            .at(&file.source, span.clone())
            .key("variant")
            .help("mark a variant's answer with `mdof check FILE --problem DIR`, DIR the folder mdof variants wrote"),
        ));
    }
    let name = match against {
        Against::Page(name) => name.to_string(),
        Against::Named => problem_name(&file)?,
    };
    let loaded = library.load(&name)?;
    let analysis = loaded.analysis(options)?;
    let Some(lumped) = analysis.lumped() else {
        return Err(Failure::input(&Diagnostic::new(format!(
            "`{name}` is a model given by Matrix Market files: it has numbers only, no exact answers to mark"
        ))));
    };
    within(options, started, "marking this answer file", || {
        check(lumped, &file, None)
    })
}

/// `f` run under what is left of a request's budget (its deadline `options.budget` after
/// `started`, and its memory share); a 422 saying that `what` exceeded it when it stops.
pub(crate) fn within<T>(
    options: &Options,
    started: Instant,
    what: &str,
    f: impl FnOnce() -> T,
) -> Result<T, Failure> {
    let left = options.budget.saturating_sub(started.elapsed());
    let share = Budget::work(u64::MAX).within(left).memory(options.memory);
    budget::run(share, f).map_err(|e| over(options, what, e.limit))
}

/// The 422 of work over the budget of a request.
pub(crate) fn over(options: &Options, what: &str, limit: Limit) -> Failure {
    let message = match limit {
        Limit::Memory => format!(
            "{what} needs more than the {} MiB of memory a request may use",
            options.memory >> 20
        ),
        Limit::Time | Limit::Work => format!(
            "{what} exceeded the time budget of {} s",
            super::reply::seconds(options.budget)
        ),
    };
    Failure::over_budget(&Diagnostic::new(message), options.budget)
}

/// The served problem an answer file names: its `problem`, a name of the folder (with or
/// without `.toml`); a path is refused.
fn problem_name(file: &AnswerFile) -> Result<String, Failure> {
    let Some((written, span)) = &file.problem else {
        return Err(Failure::input(
            &Diagnostic::new("this answer file does not name its problem")
                .in_file(&file.source)
                .key("problem")
                .help("add `problem = \"NAME\"`, NAME a problem of the server (GET / lists them)"),
        ));
    };
    let name = written.strip_suffix(".toml").unwrap_or(written);
    if !plausible(name) {
        let mut f = Failure::name(NameError::Refused, written);
        let (line, column) = file.source.line_col(span.start);
        f.line = Some(line);
        f.column = Some(column);
        f.key = Some("problem".into());
        return Err(f);
    }
    Ok(name.to_string())
}

/// A posted problem file's text read and solved within the budget of a request (from
/// `started`), and what `then` makes of the analysis within what is left of it.
pub(crate) fn solve<T>(
    text: Vec<u8>,
    options: &Options,
    then: impl FnOnce(&Analysis) -> T,
) -> Result<T, Failure> {
    let started = Instant::now();
    let problem = within(options, started, "reading this problem file", || {
        parse(text)
    })??;
    let analysis = analyse_within(problem, options, started)?;
    within(options, started, "writing the solution", || then(&analysis))
}

/// A posted problem file's text read (no file it names is read).
fn parse(text: Vec<u8>) -> Result<Problem, Failure> {
    let source =
        Source::from_bytes(PROBLEM_NAME, text, PROBLEM_FILE).map_err(|d| Failure::input(&d))?;
    // a posted problem may not make the server read a file
    if let Some((_, span)) = matrix_files(&source).into_iter().next() {
        return Err(Failure::input(
            &Diagnostic::new("a problem posted to the server cannot name Matrix Market files")
                .at(&source, span)
                .key("matrices")
                .help("give the matrices in the file (mass = [[...]]), or solve a model given by files with `mdof solve`"),
        ));
    }
    Problem::parse(source).map_err(|d| Failure::input(&d))
}

/// The `mdof.solution/2` JSON of an analysis, as `mdof solve --format json` writes it.
pub(crate) fn solution_json(a: &Analysis) -> String {
    mdof_report::json::render_alone(a)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    /// A symbolic tridiagonal `[matrices]` of n coordinates, a symbol per mass and spring
    /// (as `scripts/load_serve.py` posts): its exact work is far over any budget.
    pub(crate) fn tridiagonal(n: usize) -> String {
        let mut out = format!("title = \"Tridiagonal chain of {n}\"\n[parameters]\n");
        for i in 0..n {
            out.push_str(&format!("m{i} = {{ description = \"x\" }}\n"));
        }
        for i in 0..=n {
            out.push_str(&format!("k{i} = {{ description = \"x\" }}\n"));
        }
        let row = |i: usize, entry: &dyn Fn(usize) -> String| -> String {
            let cells: Vec<String> = (0..n).map(entry).collect();
            let _ = i;
            format!("[{}]", cells.join(", "))
        };
        let mass: Vec<String> = (0..n)
            .map(|i| {
                row(i, &|j| {
                    if i == j {
                        format!("\"m{i}\"")
                    } else {
                        "0".into()
                    }
                })
            })
            .collect();
        let stiffness: Vec<String> = (0..n)
            .map(|i| {
                row(i, &|j| match i.abs_diff(j) {
                    0 => format!("\"k{i}+k{}\"", i + 1),
                    1 => format!("\"-k{}\"", i.max(j)),
                    _ => "0".into(),
                })
            })
            .collect();
        out.push_str(&format!(
            "[matrices]\nmass = [{}]\nstiffness = [{}]\n",
            mass.join(", "),
            stiffness.join(", ")
        ));
        out
    }

    fn options(budget: Duration) -> Options {
        Options {
            problems: ".".into(),
            addr: "127.0.0.1:0".parse().unwrap(),
            show_keys: false,
            playground: true,
            workers: 1,
            queue: 1,
            budget,
            memory: crate::DEFAULT_MEMORY_MB << 20,
            address_space: None,
            course: None,
        }
    }

    /// The CPU time a thread has used, by its clock.
    fn cpu(clock: libc::clockid_t) -> Duration {
        let mut t = libc::timespec {
            tv_sec: 0,
            tv_nsec: 0,
        };
        // SAFETY: clock_gettime writes one timespec owned here.
        unsafe { libc::clock_gettime(clock, &mut t) };
        Duration::new(t.tv_sec as u64, t.tv_nsec as u32)
    }

    /// What `f` does past `deadline`: the CPU time of this thread from the deadline (read
    /// by another thread then) to its end, which does not depend on how loaded the machine
    /// is, and whether it was still running at the deadline.
    fn cpu_past<T>(deadline: Instant, f: impl FnOnce() -> T) -> (T, Option<Duration>) {
        let mut clock: libc::clockid_t = 0;
        // SAFETY: the clock of this thread, written into `clock`.
        unsafe { libc::pthread_getcpuclockid(libc::pthread_self(), &mut clock) };
        let (done_tx, done) = std::sync::mpsc::channel::<()>();
        let sampler = std::thread::spawn(move || {
            // None when f ended before the deadline
            match done.recv_timeout(deadline.saturating_duration_since(Instant::now())) {
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => Some(cpu(clock)),
                _ => None,
            }
        });
        let value = f();
        let end = cpu(clock);
        let _ = done_tx.send(());
        let at_deadline = sampler.join().unwrap();
        (value, at_deadline.map(|d| end.saturating_sub(d)))
    }

    #[test]
    fn a_posted_problem_stops_soon_after_its_deadline() {
        // issue 22: after its 422 the work went on for seconds, and the worker with it.
        // Deadlines falling in each stage (reading, the exact stages, the numeric modes,
        // writing the solution) of a problem that takes seconds: the work ends within
        // 100 ms of CPU time of the deadline in a release build (a debug build is about
        // ten times slower between two looks at the clock)
        let n = if cfg!(debug_assertions) { 100 } else { 250 };
        let text = tridiagonal(n);
        let limit = Duration::from_millis(if cfg!(debug_assertions) { 1000 } else { 100 });
        let mut seen = Vec::new();
        for ms in [20, 100, 300, 700, 1500, 2500, 4000] {
            let budget = Duration::from_millis(ms);
            let deadline = Instant::now() + budget;
            let (r, past) = cpu_past(deadline, || {
                solve(text.clone().into_bytes(), &options(budget), solution_json)
            });
            if let Err(f) = &r {
                assert_eq!(f.status, 422, "{}", f.error);
                assert!(f.error.contains("time budget"), "{}", f.error);
            }
            seen.push((ms, r.is_ok(), past));
            if let Some(past) = past {
                assert!(
                    past < limit,
                    "{ms} ms: {past:?} of CPU time past the deadline"
                );
            }
        }
        println!("deadline (ms), answered, CPU time past the deadline: {seen:?}");
        assert!(
            seen.iter().filter(|o| o.2.is_some()).count() >= 3,
            "most deadlines fall inside the work: {seen:?}"
        );
    }
}
