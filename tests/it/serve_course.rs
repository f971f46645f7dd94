//! `mdof serve --course` over HTTP: the built binary on an ephemeral port with a course file,
//! a roster and a data folder in a scratch folder, its clock fixed by `--now`. The open
//! sheets and the keys by date, each reveal policy in the page and the JSON, personal links
//! (cookie and Bearer, new links invalidating the old, 403 without), Post/Redirect/Get to
//! `/attempts/ID`, the limit and the due date, attempts kept across SIGKILL and 32
//! concurrent submissions, the gradebook equal to `mdof check`'s, the backup, `/admin`.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::Duration;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// A running `mdof serve --course`, killed when dropped.
struct Server {
    child: Child,
    addr: SocketAddr,
    log: Arc<Mutex<String>>,
}

impl Server {
    fn start(dir: &Path, args: &[&str]) -> Server {
        let mut child = Command::new(env!("CARGO_BIN_EXE_mdof"))
            .arg("serve")
            .args(["--addr", "127.0.0.1:0", "--course", "course.toml"])
            .args(args)
            .current_dir(dir)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("mdof serve starts");
        let stderr = child.stderr.take().unwrap();
        let log = Arc::new(Mutex::new(String::new()));
        let (tx, rx) = std::sync::mpsc::channel();
        let sink = Arc::clone(&log);
        std::thread::spawn(move || {
            for line in BufReader::new(stderr).lines() {
                let Ok(line) = line else { break };
                if let Some(rest) = line.split("listening on http://").nth(1) {
                    let _ = tx.send(rest.split_whitespace().next().unwrap_or("").to_string());
                }
                let mut log = sink.lock().unwrap();
                log.push_str(&line);
                log.push('\n');
            }
        });
        let addr = rx
            .recv_timeout(Duration::from_secs(60))
            .unwrap_or_else(|_| panic!("no address printed: {}", log.lock().unwrap()));
        Server {
            child,
            addr: addr.parse().unwrap(),
            log,
        }
    }

    fn log(&self) -> String {
        self.log.lock().unwrap().clone()
    }

    /// The log once it holds `line` (it comes through a pipe and a thread, which may lag on
    /// a busy machine), or as it is after 30 s.
    fn log_with(&self, line: &str) -> String {
        let started = std::time::Instant::now();
        loop {
            let log = self.log();
            if log.contains(line) || started.elapsed() > Duration::from_secs(30) {
                return log;
            }
            std::thread::sleep(Duration::from_millis(10));
        }
    }

    fn get(&self, path: &str, auth: &[(&str, &str)]) -> Reply {
        request(self.addr, "GET", path, auth, b"")
    }

    fn post_form(&self, path: &str, auth: &[(&str, &str)], answers: &str) -> Reply {
        let mut headers = vec![("Content-Type", "application/x-www-form-urlencoded")];
        headers.extend_from_slice(auth);
        request(self.addr, "POST", path, &headers, &form("answers", answers))
    }

    fn kill(mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

#[derive(Debug)]
struct Reply {
    status: u16,
    headers: Vec<(String, String)>,
    body: String,
}

impl Reply {
    fn header(&self, name: &str) -> Option<&str> {
        self.headers
            .iter()
            .find(|(k, _)| k.eq_ignore_ascii_case(name))
            .map(|(_, v)| v.as_str())
    }

    fn json(&self) -> serde_json::Value {
        serde_json::from_str(&self.body).unwrap_or_else(|e| panic!("{e}: {}", self.body))
    }
}

fn request(
    addr: SocketAddr,
    method: &str,
    path: &str,
    headers: &[(&str, &str)],
    body: &[u8],
) -> Reply {
    let mut s = TcpStream::connect(addr).expect("connect");
    s.set_read_timeout(Some(Duration::from_secs(120))).unwrap();
    let mut head = format!(
        "{method} {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\nContent-Length: {}\r\n",
        body.len()
    );
    for (k, v) in headers {
        head.push_str(&format!("{k}: {v}\r\n"));
    }
    head.push_str("\r\n");
    s.write_all(head.as_bytes()).unwrap();
    s.write_all(body).unwrap();
    let mut raw = Vec::new();
    s.read_to_end(&mut raw).expect("a reply");
    let text = String::from_utf8_lossy(&raw).into_owned();
    let (head, body) = text
        .split_once("\r\n\r\n")
        .unwrap_or_else(|| panic!("no reply head: {text:?}"));
    let mut lines = head.split("\r\n");
    let status = lines
        .next()
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|s| s.parse().ok())
        .unwrap();
    let headers = lines
        .filter_map(|l| l.split_once(':'))
        .map(|(k, v)| (k.trim().to_string(), v.trim().to_string()))
        .collect();
    Reply {
        status,
        headers,
        body: body.to_string(),
    }
}

fn form(name: &str, value: &str) -> Vec<u8> {
    let mut out = format!("{name}=");
    for b in value.bytes() {
        if b.is_ascii_alphanumeric() {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out.into_bytes()
}

/// `mdof ARGS` in `dir`: status, stdout, stderr.
fn mdof(dir: &Path, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A scratch folder with `course.toml` (the text given, `PROBLEMS` the problems folder)
/// and a roster of three students.
fn course_dir(name: &str, course: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mdof-course-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let problems = Path::new(ROOT).join("problems");
    std::fs::write(
        dir.join("course.toml"),
        course.replace("PROBLEMS", &problems.to_string_lossy()),
    )
    .unwrap();
    std::fs::write(dir.join("roster.csv"), "id,name,email\ns01,Ada Lovelace,ada@example.org\ns02,\"Babbage, Charles\",\ns03,Mary Somerville,\n").unwrap();
    dir
}

const COURSE: &str = r#"title = "Vibrations 2030"

[[sheets]]
title = "Sheet 1"
problems = ["PROBLEMS/three-sledges.toml"]
opens = 2030-01-01T09:00:00Z
due = 2030-01-08T09:00:00Z
keys = 2030-01-09T09:00:00Z
max_attempts = 3
reveal = "verdicts"

[[sheets]]
title = "Sheet 2"
problems = ["PROBLEMS/two-masses-three-springs.toml"]
opens = 2030-01-01T09:00:00Z
due = 2030-01-08T09:00:00Z
late = "accept"

[[sheets]]
title = "Sheet 3"
problems = ["PROBLEMS/double-pendulum.toml"]
opens = 2030-02-01T09:00:00Z
"#;

const DURING: &str = "2030-01-03T00:00:00Z";
const AFTER_DUE: &str = "2030-01-08T12:00:00Z";
const AFTER_KEYS: &str = "2030-01-10T00:00:00Z";

/// The mistakes' answer file, for a served problem.
fn mistakes() -> String {
    std::fs::read_to_string(Path::new(ROOT).join("problems/answers/three-sledges-mistakes.toml"))
        .unwrap()
        .replace(
            "problem = \"../three-sledges.toml\"",
            "problem = \"three-sledges\"",
        )
}

/// `ID -> token` from `mdof serve links`.
fn links(dir: &Path) -> Vec<(String, String)> {
    let (status, out, err) = mdof(
        dir,
        &[
            "serve",
            "links",
            "--course",
            "course.toml",
            "--roster",
            "roster.csv",
            "--base-url",
            "https://vib.example.org/",
            "--data",
            "data",
        ],
    );
    assert_eq!(status, 0, "{err}");
    out.lines()
        .map(|l| {
            let (id, url) = l.split_once('\t').unwrap();
            let token = url
                .strip_prefix("https://vib.example.org/s/")
                .unwrap_or_else(|| panic!("{url}"));
            assert_eq!(token.len(), 22, "128 bits in base64url: {token}");
            (id.to_string(), token.to_string())
        })
        .collect()
}

fn bearer(token: &str) -> String {
    format!("Bearer {token}")
}

/// Every `expected` value of a `mdof.check` JSON.
fn expected_values(v: &serde_json::Value) -> Vec<String> {
    v["parts"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|p| p["entries"].as_array().unwrap().iter())
        .filter_map(|e| e["expected"].as_str().map(str::to_string))
        .filter(|e| e.len() > 2)
        .collect()
}

#[test]
fn sheets_open_and_keys_are_released_by_the_clock() {
    let dir = course_dir("dates", COURSE);
    let during = Server::start(&dir, &["--now", DURING]);
    let index = during.get("/", &[]);
    assert_eq!(index.status, 200);
    assert!(
        index
            .body
            .contains("<a href=\"/problems/three-sledges\">Three sledges on ice</a>"),
        "{}",
        index.body
    );
    assert!(index.body.contains("due 2030-01-08 09:00 UTC"));
    assert!(
        index.body.contains("Not open yet."),
        "sheet 3 is listed, closed"
    );
    assert!(!index.body.contains("/problems/double-pendulum"));
    let closed = during.get("/problems/double-pendulum", &[]);
    assert_eq!(
        closed.status, 404,
        "a problem of no open sheet is not served"
    );
    assert!(
        closed.body.contains("Back to the sheets"),
        "an error page with a way back"
    );
    let q = during.get("/problems/three-sledges", &[]);
    assert_eq!(q.status, 200);
    for needle in [
        "autocorrect=\"off\"",
        "autocapitalize=\"off\"",
        "spellcheck=\"false\"",
        "aria-label=\"Back to\"",
        "Due 2030-01-08 09:00 UTC.",
        "action=\"/problems/three-sledges#feedback\"",
    ] {
        assert!(q.body.contains(needle), "{needle}");
    }
    let key = during.get("/problems/three-sledges/key", &[]);
    assert_eq!(key.status, 403, "the key is not released before its date");
    assert!(
        key.body.contains("from 2030-01-09 09:00 UTC"),
        "{}",
        key.body
    );
    drop(during);
    let later = Server::start(&dir, &["--now", AFTER_KEYS]);
    let key = later.get("/problems/three-sledges/key", &[]);
    assert_eq!(key.status, 200);
    assert!(
        key.body.contains("<nav aria-label=\"Back to\""),
        "the key has a way back"
    );
    assert!(later
        .get("/", &[])
        .body
        .contains("/problems/three-sledges/key"));
    assert_eq!(
        later
            .get("/problems/two-masses-three-springs/key", &[])
            .status,
        403,
        "sheet 2 has no keys date"
    );
    let (status, _, err) = mdof(
        &dir,
        &["serve", "--course", "course.toml", "--now", "tomorrow"],
    );
    assert_eq!(status, 2, "{err}");
    assert!(err.contains("--now"), "{err}");
}

#[test]
fn each_reveal_policy_hides_what_it_should_in_the_json_and_the_page() {
    let dir = course_dir("reveal", COURSE);
    let sledges = mistakes();
    let springs = "problem = \"two-masses-three-springs\"\n[answers]\nmass_matrix = [[\"m\", 0], [0, \"2*m\"]]\nstiffness_matrix = [[\"2*k\", \"k\"], [\"k\", \"2*k\"]]\n";
    let after = Server::start(&dir, &["--now", AFTER_DUE]);
    let full_sledges = request(after.addr, "POST", "/api/check", &[], sledges.as_bytes()).json();
    let full_springs = request(after.addr, "POST", "/api/check", &[], springs.as_bytes()).json();
    assert_eq!(
        full_sledges["reveal"], "answers",
        "after the due date: the answers"
    );
    let secrets: Vec<String> = expected_values(&full_sledges)
        .into_iter()
        .chain(expected_values(&full_springs))
        .collect();
    assert!(secrets.len() >= 3, "{secrets:?}");
    drop(after);
    let during = Server::start(&dir, &["--now", DURING]);
    // sheet 1: verdicts only
    let v = request(during.addr, "POST", "/api/check", &[], sledges.as_bytes()).json();
    assert_eq!(v["reveal"], "verdicts");
    assert_eq!(
        v["marks"], full_sledges["marks"],
        "the policy hides, the marks stay"
    );
    for p in v["parts"].as_array().unwrap() {
        assert_eq!(p["diagnosis"], serde_json::json!([]), "{p}");
        for e in p["entries"].as_array().unwrap() {
            assert!(
                e["expected"].is_null() && e["diagnosis"] == serde_json::json!([]),
                "{e}"
            );
        }
    }
    // sheet 2: the diagnosis, never an expected value
    let d = request(during.addr, "POST", "/api/check", &[], springs.as_bytes()).json();
    assert_eq!(d["reveal"], "diagnosis");
    let diagnosed = d["parts"]
        .as_array()
        .unwrap()
        .iter()
        .any(|p| !p["diagnosis"].as_array().unwrap().is_empty());
    assert!(diagnosed, "the diagnosis is shown: {d}");
    for (v, full) in [(&v, &full_sledges), (&d, &full_springs)] {
        assert!(expected_values(v).is_empty());
        // every message, and every diagnosis (the student's own entries aside)
        let text: String = v["parts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| format!("{} {}", p["feedback"], p["diagnosis"]))
            .collect();
        for secret in expected_values(full) {
            assert!(
                !text.contains(&secret),
                "`{secret}` leaks under {}: {text}",
                v["reveal"]
            );
        }
    }
    // the page says which policy applied and shows no expected value
    let page = during.post_form(
        "/problems/three-sledges",
        &[],
        &sledges.replace("problem = \"three-sledges\"\n", ""),
    );
    assert_eq!(page.status, 200, "{}", page.body);
    assert!(page.body.contains("(policy <code>verdicts</code>)"));
    let feedback = page.body.find("id=\"feedback\"").unwrap();
    let form = page.body.find("<form id=\"answer\"").unwrap();
    assert!(
        feedback < form,
        "without a roster the feedback is above the form"
    );
    let shown = &page.body[feedback..form];
    assert!(shown.contains("data-verdict=\"incorrect\""));
    assert!(
        !shown.contains("<th>expected</th>")
            && !shown.contains("expected <math")
            && !shown.contains("diagnosis</th>"),
        "no expected value or diagnosis under verdicts: {shown}"
    );
}

#[test]
fn attempts_are_stored_redirected_limited_and_kept_across_sigkill() {
    let dir = course_dir("attempts", COURSE);
    let tokens = links(&dir);
    assert_eq!(tokens.len(), 3);
    let (ada, bob) = (&tokens[0].1, &tokens[1].1);
    let server = Server::start(
        &dir,
        &["--roster", "roster.csv", "--data", "data", "--now", DURING],
    );
    // no token: the page that says how to get a link, nothing stored
    let nobody = server.get("/", &[]);
    assert_eq!(nobody.status, 403);
    assert!(nobody.body.contains("personal link"), "{}", nobody.body);
    assert_eq!(
        server
            .post_form("/problems/three-sledges", &[], "mass_matrix = [[1]]")
            .status,
        403
    );
    assert_eq!(
        request(
            server.addr,
            "POST",
            "/api/check",
            &[],
            mistakes().as_bytes()
        )
        .status,
        403
    );
    assert_eq!(
        server.get("/healthz", &[]).status,
        200,
        "/healthz needs no token"
    );
    assert_eq!(server.get("/s/AAAAAAAAAAAAAAAAAAAAAA", &[]).status, 403);
    // the link sets the session cookie and leads to the student's page
    let signed = server.get(&format!("/s/{ada}"), &[]);
    assert_eq!((signed.status, signed.header("location")), (303, Some("/")));
    let cookie = signed.header("set-cookie").unwrap().to_string();
    assert!(
        cookie.contains("HttpOnly") && cookie.contains("SameSite=Strict"),
        "{cookie}"
    );
    let session = cookie.split(';').next().unwrap().to_string();
    let me = [("Cookie", session.as_str())];
    assert!(server.get("/", &me).body.contains("Ada Lovelace"));
    let log = server.log_with("GET /s/(token) 303");
    assert!(log.contains("GET /s/(token) 303"), "{log}");
    assert!(!log.contains(ada.as_str()), "no token in the log: {log}");
    // Post/Redirect/Get
    let answer = "mass_matrix = [[\"M\", 0, 0], [0, \"M\", 0], [0, 0, \"2*M\"]]\n";
    let posted = server.post_form("/problems/three-sledges", &me, answer);
    assert_eq!(
        (posted.status, posted.header("location")),
        (303, Some("/attempts/1")),
        "{}",
        posted.body
    );
    let page = server.get("/attempts/1", &me);
    assert_eq!(page.status, 200);
    let heading = page
        .body
        .find("<h2 id=\"feedback-heading\" tabindex=\"-1\" autofocus>")
        .expect("a focused heading");
    let status = page.body.find("role=\"status\"").unwrap();
    let form = page.body.find("Your answers as sent").unwrap();
    assert!(
        page.body.find("id=\"feedback\"").unwrap() < heading && heading < status && status < form
    );
    assert!(
        page.body.contains("mass_matrix = [[&quot;M&quot;"),
        "the answer as sent"
    );
    let reload = server.get("/attempts/1", &me);
    assert_eq!(
        reload.status, 200,
        "a reload is a GET: nothing is sent again"
    );
    // only its student and the lecturer see it
    let bob_auth = bearer(bob);
    assert_eq!(
        server
            .get("/attempts/1", &[("Authorization", &bob_auth)])
            .status,
        403
    );
    // the limit: 3 attempts
    for n in 2..=3 {
        let r = server.post_form("/problems/three-sledges", &me, answer);
        assert_eq!(
            r.header("location"),
            Some(format!("/attempts/{n}").as_str())
        );
    }
    let refused = server.post_form("/problems/three-sledges", &me, answer);
    assert_eq!(refused.status, 409);
    assert!(refused.body.contains("all 3 attempts"), "{}", refused.body);
    // the API with a Bearer token stores too
    let api = request(
        server.addr,
        "POST",
        "/api/check",
        &[("Authorization", &bob_auth)],
        mistakes().as_bytes(),
    );
    assert_eq!(api.status, 200, "{}", api.body);
    assert_eq!(api.header("content-location"), Some("/attempts/4"));
    assert_eq!(api.json()["reveal"], "verdicts");
    // SIGKILL: what was answered is kept
    server.kill();
    let again = Server::start(
        &dir,
        &["--roster", "roster.csv", "--data", "data", "--now", DURING],
    );
    let kept = again.get("/attempts/1", &me);
    assert_eq!(kept.status, 200, "{}", kept.body);
    assert!(kept.body.contains("Feedback on attempt 1"));
    assert!(again.get("/", &me).body.contains("3 of 3 attempts"));
    assert_eq!(
        again
            .post_form("/problems/three-sledges", &me, answer)
            .status,
        409,
        "the limit holds across a restart"
    );
    // new links invalidate the old
    drop(again);
    let fresh = links(&dir);
    let server = Server::start(
        &dir,
        &["--roster", "roster.csv", "--data", "data", "--now", DURING],
    );
    assert_eq!(
        server.get("/", &me).status,
        403,
        "the old link no longer works"
    );
    let new_auth = bearer(&fresh[0].1);
    assert_eq!(
        server
            .get("/attempts/1", &[("Authorization", &new_auth)])
            .status,
        200
    );
}

#[test]
fn late_attempts_are_refused_or_stored_as_late() {
    let dir = course_dir("late", COURSE);
    let tokens = links(&dir);
    let server = Server::start(
        &dir,
        &[
            "--roster",
            "roster.csv",
            "--data",
            "data",
            "--now",
            AFTER_DUE,
        ],
    );
    let auth = bearer(&tokens[2].1);
    let me = [("Authorization", auth.as_str())];
    let refused = server.post_form("/problems/three-sledges", &me, "mass_matrix = [[1]]");
    assert_eq!(refused.status, 409);
    assert!(
        refused.body.contains("was due 2030-01-08 09:00 UTC"),
        "{}",
        refused.body
    );
    let late = server.post_form(
        "/problems/two-masses-three-springs",
        &me,
        "mass_matrix = [[\"m\", 0], [0, \"m\"]]",
    );
    assert_eq!(
        late.status, 303,
        "sheet 2 accepts late attempts: {}",
        late.body
    );
    let page = server.get(late.header("location").unwrap(), &me);
    assert!(page.body.contains("(late)"));
    assert!(
        page.body.contains("(policy <code>answers</code>)"),
        "after the due date: the answers"
    );
    // a student taken off the roster has no access any more, whatever the link
    drop(server);
    std::fs::write(dir.join("roster2.csv"), "id,name\ns01,Ada Lovelace\n").unwrap();
    let fewer = Server::start(
        &dir,
        &[
            "--roster",
            "roster2.csv",
            "--data",
            "data",
            "--now",
            AFTER_DUE,
        ],
    );
    assert_eq!(fewer.get("/", &me).status, 403);
    let ada = bearer(&tokens[0].1);
    assert_eq!(
        fewer.get("/", &[("Authorization", ada.as_str())]).status,
        200
    );
}

#[test]
fn concurrent_submissions_are_each_stored_once_and_the_gradebook_equals_mdof_check() {
    let dir = course_dir("export", COURSE);
    let tokens = links(&dir);
    std::fs::write(dir.join("admin.token"), "lecturer-secret-0123456789\n").unwrap();
    let server = Server::start(
        &dir,
        &[
            "--roster",
            "roster.csv",
            "--data",
            "data",
            "--now",
            DURING,
            "--admin-token-file",
            "admin.token",
            "--workers",
            "2",
        ],
    );
    let answers = Path::new(ROOT).join("problems/answers");
    let files = ["three-sledges-correct.toml", "three-sledges-mistakes.toml"];
    // 32 concurrent submissions without a limit (sheet 2), then one answer file each to sheet 1
    let addr = server.addr;
    let threads: Vec<_> = (0..32)
        .map(|i| {
            let token = tokens[i % 3].1.clone();
            std::thread::spawn(move || {
                let body = format!("problem = \"two-masses-three-springs\"\n[answers]\nmass_matrix = [[\"m\", 0], [0, \"{}*m\"]]\n", 1 + i % 2);
                request(addr, "POST", "/api/check", &[("Authorization", &bearer(&token))], body.as_bytes()).status
            })
        })
        .collect();
    let statuses: Vec<u16> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    assert!(statuses.iter().all(|s| *s == 200), "{statuses:?}");
    for (file, (_, token)) in files.iter().zip(&tokens) {
        let text = std::fs::read_to_string(answers.join(file))
            .unwrap()
            .replace(
                "problem = \"../three-sledges.toml\"",
                "problem = \"three-sledges\"",
            );
        let r = request(
            addr,
            "POST",
            "/api/check",
            &[("Authorization", &bearer(token))],
            text.as_bytes(),
        );
        assert_eq!(r.status, 200, "{}", r.body);
    }
    let admin = [("Authorization", "Bearer lecturer-secret-0123456789")];
    let class = server.get("/admin", &admin);
    assert_eq!(class.status, 200, "{}", class.body);
    assert!(
        class.body.contains("3 students, 34 attempts stored"),
        "every attempt stored once: {}",
        class.body
    );
    let student_auth = bearer(&tokens[0].1);
    assert_eq!(
        server
            .get("/admin", &[("Authorization", &student_auth)])
            .status,
        403
    );
    let ada = server.get("/admin/students/s01", &admin);
    assert!(
        ada.body.contains("Ada Lovelace") && ada.body.contains("three-sledges"),
        "{}",
        ada.body
    );
    let csv = server.get("/admin/gradebook.csv", &admin);
    assert_eq!(csv.header("content-type"), Some("text/csv; charset=utf-8"));
    // a consistent copy while serving, and the gradebook from it and from the data
    let copy = dir.join("copy");
    std::fs::create_dir_all(&copy).unwrap();
    let (status, _, err) = mdof(
        &dir,
        &["serve", "backup", "--data", "data", "copy/course.sqlite3"],
    );
    assert_eq!(status, 0, "{err}");
    let (status, _, err) = mdof(
        &dir,
        &[
            "serve",
            "export",
            "--data",
            "data",
            "--course",
            "course.toml",
            "--gradebook",
            "marks.csv",
        ],
    );
    assert_eq!(status, 0, "{err}");
    let (status, _, err) = mdof(
        &dir,
        &[
            "serve",
            "export",
            "--data",
            "copy",
            "--course",
            "course.toml",
            "--gradebook",
            "copy.csv",
        ],
    );
    assert_eq!(status, 0, "{err}");
    let exported = std::fs::read_to_string(dir.join("marks.csv")).unwrap();
    assert_eq!(
        exported,
        std::fs::read_to_string(dir.join("copy.csv")).unwrap()
    );
    assert_eq!(exported, csv.body, "/admin's gradebook is the export's");
    // mdof check on the same answer files
    let (status, _, err) = mdof(
        Path::new(ROOT),
        &[
            "check",
            "problems/answers",
            "--problem",
            "problems/three-sledges.toml",
            "--gradebook",
            &dir.join("check.csv").to_string_lossy(),
        ],
    );
    assert!(status <= 1, "{err}");
    let check = std::fs::read_to_string(dir.join("check.csv")).unwrap();
    let table = |csv: &str| -> Vec<Vec<String>> {
        csv.lines()
            .map(|l| l.split(',').map(str::to_string).collect())
            .collect()
    };
    let (ours, theirs) = (table(&exported), table(&check));
    let mut compared = 0;
    for (row, student) in [(1, "s01"), (2, "s02")] {
        let mine = &ours[row];
        assert_eq!(mine[0], student);
        let theirs_row = theirs
            .iter()
            .find(|r| r[0] == student)
            .unwrap_or_else(|| panic!("{check}"));
        for (i, col) in theirs[0].iter().enumerate().skip(1) {
            let name = if col == "total" {
                "three-sledges.total".to_string()
            } else if col == "max" {
                continue;
            } else {
                format!("three-sledges.{col}")
            };
            let j = ours[0]
                .iter()
                .position(|c| *c == name)
                .unwrap_or_else(|| panic!("no column {name}: {exported}"));
            assert_eq!(mine[j], theirs_row[i], "{student} {name}");
            compared += 1;
        }
    }
    assert!(compared >= 8, "{compared}");
    assert_eq!(ours[3][0], "s03");
    assert!(
        ours[3].iter().filter(|c| c.is_empty()).count() >= 3,
        "a problem not attempted has empty cells"
    );
    assert!(server
        .log()
        .contains("attempts stored in data/course.sqlite3"));
}

#[test]
fn phone_punctuation_is_read_and_a_number_in_the_pages_unit_gets_a_hint() {
    let dir = course_dir("typing", "title = \"Typing\"\n[[sheets]]\ntitle = \"Sheet 1\"\nproblems = [\"PROBLEMS/three-sledges.toml\", \"PROBLEMS/quarter-car.toml\"]\n");
    let server = Server::start(&dir, &[]);
    // smart quotes, the minus sign and a non-breaking space, as a phone keyboard types them
    let typed = "mass_matrix = [[\u{201C}2*M\u{201D}, 0, 0], [0, \u{201C}M\u{201D}, 0], [0, 0, \u{201C}2*M\u{201D}]]\nstiffness_matrix = [[\u{201C}k\u{201D}, \u{201C}\u{2212}k\u{201D}, 0], [\u{201C}\u{2212}k\u{201D}, \u{201C}2*k\u{201D}, \u{201C}\u{2212}k\u{201D}],\u{00A0}[0, \u{201C}\u{2212}k\u{201D}, \u{201C}k\u{201D}]]\n";
    let page = server.post_form("/problems/three-sledges", &[], typed);
    assert_eq!(page.status, 200, "{}", page.body);
    assert!(
        page.body
            .contains("data-part=\"mass_matrix\" data-verdict=\"correct\""),
        "{}",
        page.body
    );
    assert!(page
        .body
        .contains("data-part=\"stiffness_matrix\" data-verdict=\"correct\""));
    let api = request(
        server.addr,
        "POST",
        "/api/check",
        &[],
        format!("problem = \u{201C}three-sledges\u{201D}\n[answers]\n{typed}").as_bytes(),
    );
    assert_eq!(api.status, 200, "{}", api.body);
    assert_eq!(api.json()["parts"][0]["verdict"], "correct");
    // 176 for 176 kN/m: the hint names the unit, not the expected value
    let kn = server.post_form(
        "/problems/quarter-car",
        &[],
        "stiffness_matrix = [[176, -16], [-16, 16]]",
    );
    assert_eq!(kn.status, 200);
    let hint = kn
        .body
        .split("id=\"units-hint\">")
        .nth(1)
        .expect("a units hint")
        .split("</p>")
        .next()
        .unwrap();
    assert!(hint.contains("`176`") && hint.contains("kN/m"), "{hint}");
    assert!(!hint.contains("176000"), "{hint}");
    let si = server.post_form(
        "/problems/quarter-car",
        &[],
        "stiffness_matrix = [[176000, -16000], [-16000, 16000]]",
    );
    assert!(!si.body.contains("units-hint"), "no hint for SI values");
}

#[test]
fn a_check_does_not_wait_behind_the_playgrounds_solves() {
    let dir = course_dir("queues", COURSE);
    let server = Server::start(&dir, &["--playground", "--workers", "1", "--now", DURING]);
    // warm: the problem analysed once
    assert_eq!(
        request(
            server.addr,
            "POST",
            "/api/check",
            &[],
            mistakes().as_bytes()
        )
        .status,
        200
    );
    let addr = server.addr;
    let solving: Vec<_> = (0..1)
        .map(|_| {
            std::thread::spawn(move || {
                let started = std::time::Instant::now();
                let r = request(
                    addr,
                    "POST",
                    "/api/solve",
                    &[],
                    crate::serve::heavy().as_bytes(),
                );
                (r.status, started.elapsed())
            })
        })
        .collect();
    std::thread::sleep(Duration::from_millis(300));
    let started = std::time::Instant::now();
    let check = request(addr, "POST", "/api/check", &[], mistakes().as_bytes());
    let waited = started.elapsed();
    assert_eq!(check.status, 200, "{}", check.body);
    let solves: Vec<(u16, Duration)> = solving.into_iter().map(|t| t.join().unwrap()).collect();
    let slowest = solves.iter().map(|(_, d)| *d).max().unwrap();
    assert!(
        waited * 2 < slowest,
        "the check took {waited:?} while the solves took up to {slowest:?}: it waited behind them"
    );
}
