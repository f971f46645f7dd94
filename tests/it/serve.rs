//! `mdof serve` over HTTP: the built binary on an ephemeral port, spoken to in raw HTTP/1.1
//! over a TCP socket. Every endpoint, every refusal (malformed TOML with its line and
//! column, unknown problems, names that try to leave the folder in plain and encoded
//! forms, bodies over 1 MiB, a full queue, an answer over the time budget), `/healthz`
//! while the workers are busy, the log line per request, and shutdown on SIGTERM and
//! SIGINT with the request in progress answered.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// A running `mdof serve`, stopped when dropped.
struct Server {
    child: Child,
    addr: SocketAddr,
    log: Arc<Mutex<String>>,
}

impl Server {
    /// `mdof serve --addr 127.0.0.1:0 ARGS`, once it listens.
    fn start(args: &[&str]) -> Server {
        let mut child = Command::new(env!("CARGO_BIN_EXE_mdof"))
            .arg("serve")
            .args(["--addr", "127.0.0.1:0"])
            .args(args)
            .current_dir(ROOT)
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
                    let addr = rest.split_whitespace().next().unwrap_or("").to_string();
                    let _ = tx.send(addr);
                }
                let mut log = sink.lock().unwrap();
                log.push_str(&line);
                log.push('\n');
            }
        });
        let addr = rx
            .recv_timeout(Duration::from_secs(30))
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

    /// The log once `done` holds of it, or as it is after 30 s: the server writes a request's
    /// line before its reply, but the line reaches `log` through a pipe and a thread, which
    /// may lag behind a busy machine.
    fn log_when(&self, done: impl Fn(&str) -> bool) -> String {
        let started = Instant::now();
        loop {
            let log = self.log();
            if done(&log) || started.elapsed() > Duration::from_secs(30) {
                return log;
            }
            std::thread::sleep(Duration::from_millis(10));
        }
    }

    fn get(&self, path: &str) -> Reply {
        request(self.addr, "GET", path, &[], b"")
    }

    fn post(&self, path: &str, body: &[u8]) -> Reply {
        request(self.addr, "POST", path, &[], body)
    }

    /// Send a signal (by its name for kill(1)) and wait for the exit status.
    fn stop(&mut self, signal: &str) -> std::process::ExitStatus {
        let sent = Command::new("kill")
            .args([&format!("-{signal}"), &self.child.id().to_string()])
            .status()
            .unwrap();
        assert!(sent.success());
        let started = Instant::now();
        loop {
            if let Some(status) = self.child.try_wait().unwrap() {
                return status;
            }
            assert!(
                started.elapsed() < Duration::from_secs(60),
                "the server did not stop: {}",
                self.log()
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// A reply as read off the socket.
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
        assert_eq!(
            self.header("content-type"),
            Some("application/json"),
            "{self:?}"
        );
        serde_json::from_str(&self.body).unwrap_or_else(|e| panic!("{e}: {}", self.body))
    }
}

/// One request on its own connection.
fn request(
    addr: SocketAddr,
    method: &str,
    path: &str,
    headers: &[(&str, &str)],
    body: &[u8],
) -> Reply {
    let mut s = TcpStream::connect(addr).expect("connect");
    s.set_read_timeout(Some(Duration::from_secs(120))).unwrap();
    let mut head = format!("{method} {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n");
    if !headers
        .iter()
        .any(|(k, _)| k.eq_ignore_ascii_case("content-length"))
    {
        head.push_str(&format!("Content-Length: {}\r\n", body.len()));
    }
    for (k, v) in headers {
        head.push_str(&format!("{k}: {v}\r\n"));
    }
    head.push_str("\r\n");
    s.write_all(head.as_bytes()).unwrap();
    s.write_all(body).unwrap();
    let mut raw = Vec::new();
    s.read_to_end(&mut raw).expect("a reply");
    parse_reply(&raw)
}

fn parse_reply(raw: &[u8]) -> Reply {
    let text = String::from_utf8_lossy(raw).into_owned();
    let (head, body) = text
        .split_once("\r\n\r\n")
        .unwrap_or_else(|| panic!("no reply head: {text:?}"));
    let mut lines = head.split("\r\n");
    let status = lines
        .next()
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no status: {head}"));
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

/// `mdof ARGS` from the project folder: its standard output.
fn cli(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(args)
        .current_dir(ROOT)
        .output()
        .unwrap();
    assert!(
        out.status.code().is_some_and(|c| c <= 1),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// A fresh folder for a test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mdof-serve-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A chain of eight masses, each mass and spring a sum of three of sixteen symbols: its
/// exact frequency equation is over the work budget (cut with a note), and its analysis
/// takes seconds in a debug build (the course tests use it too).
pub(crate) fn heavy() -> String {
    let masses = [
        "a + b + c",
        "d + e + f",
        "g + h + l",
        "n + o + p",
        "q + r + s",
        "u + v + w",
        "a + e + z",
        "b + h + q",
    ];
    let springs = [
        "c + d + g",
        "f + l + n",
        "o + r + u",
        "p + s + w",
        "v + z + a",
        "e + q + b",
        "h + c + d",
        "g + l + o",
    ];
    let mut names: Vec<char> = masses
        .iter()
        .chain(&springs)
        .flat_map(|s| s.chars())
        .filter(char::is_ascii_lowercase)
        .collect();
    names.sort_unstable();
    names.dedup();
    let n = masses.len();
    let coords: Vec<String> = (1..=n).map(|i| format!("\"x{i}\"")).collect();
    let kinetic: Vec<String> = masses
        .iter()
        .enumerate()
        .map(|(i, m)| format!("1/2*({m})*x{}'^2", i + 1))
        .collect();
    let mut potential = vec![format!("1/2*({})*x1^2", springs[0])];
    for (i, k) in springs.iter().enumerate().skip(1) {
        potential.push(format!("1/2*({k})*(x{} - x{})^2", i + 1, i));
    }
    let params: String = names.iter().map(|c| format!("{c} = {{}}\n")).collect();
    format!(
        "title = \"Eight masses\"\ncoordinates = [{}]\n[parameters]\n{params}[energies]\nkinetic = \"{}\"\npotential = \"{}\"\n",
        coords.join(", "),
        kinetic.join(" + "),
        potential.join(" + ")
    )
}

/// The library's answer files with `problem` the served name.
fn library_answers() -> Vec<(PathBuf, String)> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(Path::new(ROOT).join("problems/answers"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 3);
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            let served: String = text
                .lines()
                .map(|l| match l.strip_prefix("problem = \"../") {
                    Some(rest) => format!("problem = \"{}", rest.replacen(".toml", "", 1)),
                    None => l.to_string(),
                })
                .collect::<Vec<_>>()
                .join("\n");
            assert_ne!(served, text, "{}", p.display());
            (p, served)
        })
        .collect()
}

#[test]
fn the_api_answers_as_the_command_line_does() {
    // a budget of time far over the work budgets: the cuts are the work budgets' alone,
    // as on the command line, however busy the machine
    let server = Server::start(&["--playground", "--budget-s", "120"]);
    let health = server.get("/healthz");
    assert_eq!((health.status, health.body.as_str()), (200, "ok\n"));
    let csp = health.header("content-security-policy").unwrap();
    assert!(csp.contains("default-src 'none'"), "{csp}");
    assert!(csp.contains("form-action 'self'"), "{csp}");
    assert_eq!(health.header("x-content-type-options"), Some("nosniff"));

    for (path, served) in library_answers() {
        let reply = server.post("/api/check", served.as_bytes());
        assert_eq!(reply.status, 200, "{}: {}", path.display(), reply.body);
        assert_eq!(reply.header("x-content-type-options"), Some("nosniff"));
        let expected = cli(&["check", &path.to_string_lossy(), "--format", "json"]);
        assert_eq!(reply.body, expected, "{}", path.display());
        assert_eq!(reply.json()["schema"], "mdof.check/2");
    }
    // an invalid entry is graded, not refused
    let invalid = server.post(
        "/api/check",
        b"problem = \"three-sledges\"\n[answers]\nmass_matrix = [[\"M*\", 0, 0], [0, \"M\", 0], [0, 0, \"2*M\"]]\n",
    );
    assert_eq!(invalid.status, 200, "{}", invalid.body);
    assert_eq!(invalid.json()["parts"][0]["verdict"], "invalid");

    let mut problems: Vec<PathBuf> = std::fs::read_dir(Path::new(ROOT).join("problems"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    problems.sort();
    assert!(problems.len() >= 30);
    for p in &problems {
        let reply = server.post("/api/solve", &std::fs::read(p).unwrap());
        assert_eq!(reply.status, 200, "{}: {}", p.display(), reply.body);
        let expected = cli(&["solve", &p.to_string_lossy(), "--format", "json"]);
        assert!(reply.body == expected, "{}: the JSON differs", p.display());
    }
    // over the work budget: cut as the command line cuts it, with the note
    let dir = scratch("heavy");
    let file = dir.join("heavy.toml");
    std::fs::write(&file, heavy()).unwrap();
    let reply = server.post("/api/solve", heavy().as_bytes());
    assert_eq!(reply.status, 200, "{}", reply.body);
    assert!(reply.body.contains("\"budget_exceeded\""));
    assert!(reply.body == cli(&["solve", &file.to_string_lossy(), "--format", "json"]));

    let log = server.log_when(|l| l.matches("POST /api/solve ").count() > problems.len());
    for line in [
        "GET /healthz 200 ",
        "POST /api/check 200 ",
        "POST /api/solve 200 ",
    ] {
        assert!(log.contains(line), "{line} not in {log}");
    }
    let solved = log
        .lines()
        .filter(|l| l.starts_with("POST /api/solve "))
        .count();
    assert_eq!(solved, problems.len() + 1, "one line per request: {log}");
    assert!(log
        .lines()
        .filter(|l| l.starts_with("POST "))
        .all(|l| l.ends_with(" ms")));
}

#[test]
fn bad_requests_are_refused_with_a_json_error() {
    let server = Server::start(&[]);
    // malformed TOML: the line and column
    let r = server.post(
        "/api/check",
        b"problem = \"three-sledges\"\n[answers]\nmass_matrix = [[\"m\", 0]\n",
    );
    assert_eq!(r.status, 400, "{}", r.body);
    let v = r.json();
    assert!(
        v["error"].as_str().unwrap().contains("not valid TOML"),
        "{v}"
    );
    assert_eq!(
        (v["line"].as_u64(), v["column"].as_u64()),
        (Some(3), Some(24)),
        "{v}"
    );
    // an unknown part, at its key
    let r = server.post(
        "/api/check",
        b"problem = \"three-sledges\"\n\n[answers]\nmass_matrx = 1\n",
    );
    assert_eq!(r.status, 400);
    let v = r.json();
    assert_eq!(
        (v["line"].as_u64(), v["column"].as_u64()),
        (Some(4), Some(1)),
        "{v}"
    );
    assert!(v["help"].as_str().unwrap().contains("mass_matrix"), "{v}");
    // no problem named, an unknown one, a variant, bytes that are not text
    let r = server.post("/api/check", b"[answers]\nmass_matrix = 1\n");
    assert_eq!(r.status, 400);
    assert!(r.json()["error"]
        .as_str()
        .unwrap()
        .contains("does not name its problem"));
    let r = server.post("/api/check", b"problem = \"no-such-problem\"\n");
    assert_eq!(r.status, 404);
    assert_eq!(r.json()["error"], "there is no problem `no-such-problem`");
    let r = server.post(
        "/api/check",
        b"problem = \"three-sledges\"\nvariant = \"07\"\n",
    );
    assert_eq!(r.status, 400);
    assert_eq!(r.json()["key"], "variant");
    let r = server.post("/api/check", b"problem = \"three-sledges\"\n\xff\n");
    assert_eq!(r.status, 400);
    assert_eq!(r.json()["line"], 2);
    // over 1 MiB, refused on its Content-Length before any of it is read
    let r = request(
        server.addr,
        "POST",
        "/api/check",
        &[("Content-Length", "2000000")],
        b"",
    );
    assert_eq!(r.status, 413);
    assert!(r.json()["error"].as_str().unwrap().contains("1 MiB"));
    // the playground is off
    let r = server.post("/api/solve", b"title = \"t\"\n");
    assert_eq!(r.status, 404);
    assert!(r.json()["error"].is_string());
    // a method a path does not take
    let r = server.get("/api/check");
    assert_eq!(r.status, 405);
    assert_eq!(r.header("allow"), Some("POST"));
    assert!(r.json()["error"].is_string());
    let r = server.post("/healthz", b"");
    assert_eq!(r.status, 405);
    assert_eq!(r.header("allow"), Some("GET, HEAD"));
    let r = server.get("/api/nothing");
    assert_eq!(r.status, 404);
    assert!(r.json()["error"].is_string());
    assert!(server
        .log_when(|l| l.contains("GET /api/nothing 404 "))
        .contains("POST /api/check 413 "));
}

#[test]
fn a_posted_problem_is_refused_at_its_line_and_may_not_name_files() {
    let server = Server::start(&["--playground"]);
    let r = server.post("/api/solve", b"title = \"t\"\ncoordinates = [\"x1\"\n");
    assert_eq!(r.status, 400);
    let v = r.json();
    assert_eq!(
        (v["line"].as_u64(), v["column"].as_u64()),
        (Some(2), Some(20)),
        "{v}"
    );
    let r = server.post(
        "/api/solve",
        b"title = \"t\"\n[matrices]\nmass = { file = \"/etc/hostname\" }\nstiffness = { file = \"K.mtx\" }\n",
    );
    assert_eq!(r.status, 400, "{}", r.body);
    let v = r.json();
    assert!(
        v["error"]
            .as_str()
            .unwrap()
            .contains("cannot name Matrix Market files"),
        "{v}"
    );
    assert_eq!(
        (v["line"].as_u64(), v["key"].as_str()),
        (Some(3), Some("matrices"))
    );
}

#[test]
fn nothing_outside_the_folder_is_served() {
    const SECRET: &str = "SECRET-7f3a";
    let root = scratch("traversal");
    let dir = root.join("served");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(
        Path::new(ROOT).join("problems/three-sledges.toml"),
        dir.join("three-sledges.toml"),
    )
    .unwrap();
    // a problem outside the folder, a link to it inside, and a problem naming a file outside
    let secret = format!(
        "title = \"{SECRET}\"\n{}",
        &std::fs::read_to_string(Path::new(ROOT).join("problems/three-sledges.toml"))
            .unwrap()
            .split_once('\n')
            .unwrap()
            .1
    );
    std::fs::write(root.join("secret.toml"), &secret).unwrap();
    std::os::unix::fs::symlink(root.join("secret.toml"), dir.join("link.toml")).unwrap();
    std::fs::write(
        root.join("secret.mtx"),
        format!("%%MatrixMarket matrix coordinate real symmetric\n% {SECRET}\n1 1 1\n1 1 1\n"),
    )
    .unwrap();
    std::fs::write(
        dir.join("files.toml"),
        "title = \"t\"\n[matrices]\nmass = { file = \"../secret.mtx\" }\nstiffness = { file = \"../secret.mtx\" }\n",
    )
    .unwrap();
    let server = Server::start(&["--problems", &dir.to_string_lossy(), "--show-keys"]);
    let ok = server.post("/api/check", b"problem = \"three-sledges\"\n");
    assert_eq!(ok.status, 200, "{}", ok.body);
    let index = server.get("/");
    assert_eq!(index.status, 200);
    assert!(index.body.contains("href=\"/problems/three-sledges\""));
    assert!(!index.body.contains("/problems/link") && !index.body.contains(SECRET));
    assert_eq!(server.get("/problems/three-sledges/key").status, 200);

    let refused = [
        "/problems/..%2fsecret",
        "/problems/..%2Fsecret/key",
        "/problems/%2e%2e",
        "/problems/%2E%2E%2Fsecret",
        "/problems/%2e%2e%2f%2e%2e%2fetc%2fpasswd",
        "/problems/..%5csecret",
        "/problems/%00",
        "/problems/three-sledges%00",
        "/problems/three-sledges%2f..%2f..%2fsecret/key",
        "/problems/../secret",
        "/problems/%2e%2e/secret",
        "/problems/.%2e/secret",
        "/problems/%",
    ];
    for path in refused {
        let r = server.get(path);
        assert_eq!(r.status, 400, "{path}: {}", r.body);
        assert_eq!(r.header("content-type"), Some("text/html; charset=utf-8"));
        assert!(r.body.contains("id=\"error\""), "{path}");
        assert!(!r.body.contains(SECRET), "{path}");
    }
    for path in [
        "/problems/secret",
        "/problems/link",
        "/problems/%252e%252e%252fsecret",
        "/problems/files.toml",
        "/problems/link/key",
        "/../secret.toml",
    ] {
        let r = server.get(path);
        assert_eq!(r.status, 404, "{path}: {}", r.body);
        assert!(!r.body.contains(SECRET), "{path}");
    }
    for (name, status) in [
        ("../secret", 400),
        ("../secret.toml", 400),
        ("..", 400),
        ("/etc/passwd", 400),
        ("served/../secret", 400),
        ("..\\\\secret", 400),
        ("three-sledges\\u0000", 400),
        (".hidden", 400),
        ("%2e%2e%2fsecret", 404),
        ("secret", 404),
        ("link", 404),
        ("link.toml", 404),
    ] {
        let body = format!("problem = \"{name}\"\n");
        let r = server.post("/api/check", body.as_bytes());
        assert_eq!(r.status, status, "{name}: {}", r.body);
        assert!(!r.body.contains(SECRET), "{name}");
        if status == 400 {
            assert_eq!(r.json()["key"], "problem", "{name}");
        }
    }
    // the file the folder's problem names outside it is not read
    let r = server.post("/api/check", b"problem = \"files\"\n");
    assert_eq!(r.status, 500, "{}", r.body);
    assert!(
        r.json()["error"]
            .as_str()
            .unwrap()
            .contains("is not in the problems folder"),
        "{}",
        r.body
    );
    assert!(!r.body.contains(SECRET));
    assert!(!server.log().contains(SECRET));
}

#[test]
fn a_full_queue_is_refused_and_healthz_answers_while_busy() {
    let server = Server::start(&[
        "--playground",
        "--workers",
        "1",
        "--queue",
        "1",
        "--budget-s",
        "120",
    ]);
    let addr = server.addr;
    let heavy = heavy();
    let clients: Vec<_> = (0..4)
        .map(|_| {
            let body = heavy.clone();
            std::thread::spawn(move || request(addr, "POST", "/api/solve", &[], body.as_bytes()))
        })
        .collect();
    std::thread::sleep(Duration::from_millis(300));
    let started = Instant::now();
    let health = server.get("/healthz");
    let took = started.elapsed();
    assert_eq!(health.status, 200);
    assert!(took < Duration::from_millis(500), "/healthz took {took:?}");
    let replies: Vec<Reply> = clients.into_iter().map(|c| c.join().unwrap()).collect();
    let busy: Vec<&Reply> = replies.iter().filter(|r| r.status == 503).collect();
    assert!(busy.len() >= 2, "{replies:?}");
    assert!(replies.iter().any(|r| r.status == 200), "{replies:?}");
    for r in busy {
        assert_eq!(r.header("retry-after"), Some("2"));
        assert!(r.json()["error"].as_str().unwrap().contains("busy"));
    }
    // the server is free again
    assert_eq!(
        server
            .post("/api/check", b"problem = \"three-sledges\"\n")
            .status,
        200
    );
}

#[test]
fn work_past_the_time_budget_is_refused() {
    let server = Server::start(&["--playground", "--budget-s", "0.1"]);
    let r = server.post("/api/solve", heavy().as_bytes());
    assert_eq!(r.status, 422, "{}", r.body);
    let v = r.json();
    assert!(
        v["error"].as_str().unwrap().contains("budget of 0.1 s"),
        "{v}"
    );
    // a library check is well within it
    assert_eq!(
        server
            .post("/api/check", b"problem = \"three-sledges\"\n")
            .status,
        200
    );
}

#[test]
fn sigterm_finishes_the_request_in_progress_and_stops() {
    let mut server = Server::start(&["--playground", "--workers", "1", "--budget-s", "120"]);
    let addr = server.addr;
    let body = heavy();
    let client =
        std::thread::spawn(move || request(addr, "POST", "/api/solve", &[], body.as_bytes()));
    std::thread::sleep(Duration::from_millis(300));
    let status = server.stop("TERM");
    assert!(status.success(), "{status:?}: {}", server.log());
    let reply = client.join().unwrap();
    assert_eq!(reply.status, 200, "{}", reply.body);
    assert!(reply.body.contains("\"budget_exceeded\""));
    let log = server.log();
    assert!(log.contains("mdof serve: stopped"), "{log}");
    assert!(TcpStream::connect(addr).is_err(), "still listening");

    let mut idle = Server::start(&[]);
    let status = idle.stop("INT");
    assert!(status.success(), "{status:?}: {}", idle.log());
}

/// A form body: `name=value`, percent-encoded.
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

fn post_form(server: &Server, path: &str, body: &[u8]) -> Reply {
    request(
        server.addr,
        "POST",
        path,
        &[("Content-Type", "application/x-www-form-urlencoded")],
        body,
    )
}

/// The (part, verdict) pairs of a feedback page.
fn verdicts(page: &str) -> Vec<(String, String)> {
    page.split("data-part=\"")
        .skip(1)
        .map(|rest| {
            let part = rest.split('"').next().unwrap().to_string();
            let verdict = rest
                .split("data-verdict=\"")
                .nth(1)
                .and_then(|v| v.split('"').next())
                .unwrap()
                .to_string();
            (part, verdict)
        })
        .collect()
}

#[test]
fn the_pages_ask_check_and_show_keys_without_script() {
    let server = Server::start(&["--show-keys", "--playground"]);
    let html = Some("text/html; charset=utf-8");
    let index = server.get("/");
    assert_eq!((index.status, index.header("content-type")), (200, html));
    assert!(index
        .body
        .contains("<a href=\"/problems/three-sledges\">Three sledges on ice</a>"));
    let q = server.get("/problems/three-sledges");
    assert_eq!((q.status, q.header("content-type")), (200, html));
    for needle in [
        "<form id=\"answer\" method=\"post\" action=\"/problems/three-sledges\">",
        "name=\"answers\"",
        "<button type=\"submit\">",
        "<math",
        "<code>mass_matrix</code>",
    ] {
        assert!(q.body.contains(needle), "{needle}");
    }
    assert!(!q.body.contains("data-verdict"));
    for page in [&index, &q] {
        assert!(!page.body.contains("<script"));
    }
    // a wrong answer, without and with its [answers] header: the same verdicts
    let answers = "mass_matrix = [[\"M\", 0, 0], [0, \"M\", 0], [0, 0, \"2*M\"]]\nnatural_frequencies = [\"0\", \"sqrt(k/(2*M))\", \"sqrt(5*k/(2*M))\"]\n";
    let marked = post_form(
        &server,
        "/problems/three-sledges",
        &form("answers", answers),
    );
    assert_eq!(marked.status, 200, "{}", marked.body);
    assert!(marked.body.contains("id=\"feedback\""));
    let got = verdicts(&marked.body);
    let of = |part: &str| got.iter().find(|(p, _)| p == part).map(|(_, v)| v.as_str());
    assert_eq!(of("mass_matrix"), Some("incorrect"), "{got:?}");
    assert_eq!(of("natural_frequencies"), Some("correct"), "{got:?}");
    assert_eq!(of("stiffness_matrix"), Some("missing"), "{got:?}");
    // the student's text is kept, escaped
    assert!(marked.body.contains("mass_matrix = [[&quot;M&quot;, 0, 0]"));
    assert!(
        marked.body.contains("expected <math"),
        "the expected entry in MathML"
    );
    let headed = post_form(
        &server,
        "/problems/three-sledges",
        &form("answers", &format!("[answers]\n{answers}")),
    );
    assert_eq!(verdicts(&headed.body), got);
    // the answers' own errors, at their line and column
    let bad = post_form(
        &server,
        "/problems/three-sledges",
        &form("answers", "\nmass_matrix = [[1, 0]\n"),
    );
    assert_eq!(bad.status, 400);
    assert!(bad.body.contains("(line 2, column 22)"), "{}", bad.body);
    assert!(!bad.body.contains("data-verdict"));
    let empty = post_form(&server, "/problems/three-sledges", b"answers=");
    assert_eq!(empty.status, 200);
    assert!(empty.body.contains("Write your answers"));
    // the key, as mdof solve --format html writes it
    let key = server.get("/problems/three-sledges/key");
    assert_eq!((key.status, key.header("content-type")), (200, html));
    assert!(key.body == cli(&["solve", "problems/three-sledges.toml", "--format", "html"]));
    // the playground
    let play = server.get("/playground");
    assert_eq!(play.status, 200);
    assert!(play
        .body
        .contains("<form id=\"problem\" method=\"post\" action=\"/playground\">"));
    let problem =
        std::fs::read_to_string(Path::new(ROOT).join("problems/two-masses-three-springs.toml"))
            .unwrap();
    let solved = post_form(&server, "/playground", &form("problem", &problem));
    assert_eq!(solved.status, 200, "{}", solved.body);
    assert!(
        solved.body.contains("id=\"solution\"") && solved.body.contains("<math display=\"block\"")
    );
    let broken = post_form(
        &server,
        "/playground",
        &form("problem", "title = \"t\"\ncoordinates = [\"x1\"\n"),
    );
    assert_eq!(broken.status, 400);
    assert!(
        broken.body.contains("(line 2, column 20)"),
        "{}",
        broken.body
    );
    // refusals are pages too
    let missing = server.get("/problems/no-such-problem");
    assert_eq!(
        (missing.status, missing.header("content-type")),
        (404, html)
    );
    assert!(missing
        .body
        .contains("there is no problem `no-such-problem`"));
    let r = request(server.addr, "DELETE", "/problems/three-sledges", &[], b"");
    assert_eq!(r.status, 405);
    assert_eq!(r.header("allow"), Some("GET, HEAD, POST"));

    let plain = Server::start(&[]);
    assert_eq!(plain.get("/problems/three-sledges/key").status, 404);
    assert_eq!(plain.get("/playground").status, 404);
}

#[test]
fn slow_idle_and_oversized_clients_cost_only_themselves() {
    // issue 22: 1,100 partial request heads let 21 checks through in 40 s; 100 KiB heads
    // were accepted though the limit is 64 KiB; a form with bad percent-encoding was 200
    let server = Server::start(&[]);
    let check = b"problem = \"three-sledges\"\n[answers]\nnatural_frequencies = [\"1 rad/s\"]\n";
    // 300 connections with a head that never ends: more than the 256 that may wait
    let partial: Vec<TcpStream> = (0..300)
        .map(|_| {
            let mut s = TcpStream::connect(server.addr).unwrap();
            s.write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: 1\r\n")
                .unwrap();
            s
        })
        .collect();
    let started = Instant::now();
    let r = server.post("/api/check", check);
    assert_eq!(r.status, 200, "{}", r.body);
    assert!(
        started.elapsed() < Duration::from_secs(5),
        "{:?}",
        started.elapsed()
    );
    // the one that waited longest was closed to make room (read returns 0: closed)
    let mut first = partial.into_iter().next().unwrap();
    first
        .set_read_timeout(Some(Duration::from_secs(30)))
        .unwrap();
    let mut buf = [0u8; 64];
    assert_eq!(first.read(&mut buf).unwrap_or(0), 0);
    // a head over 64 KiB: 431, whatever hyper's buffers would take
    let big = "a".repeat(100 << 10);
    let r = request(server.addr, "GET", "/healthz", &[("X-Big", &big)], b"");
    assert_eq!(r.status, 431, "{}", r.body);
    assert!(r.body.contains("64 KiB"), "{}", r.body);
    // a form whose text does not decode is refused, not marked as an empty answer
    let r = post_form(
        &server,
        "/problems/three-sledges",
        b"answers=natural_frequencies+%3D+%5B%22%zz",
    );
    assert_eq!(r.status, 400, "{}", r.body);
    assert!(r.body.contains("malformed %-escape"), "{}", r.body);
    let r = server.post("/api/check", check);
    assert_eq!(r.status, 200);
}
