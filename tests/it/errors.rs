//! Bad input: every case gets a one-screen error naming the file, line, column and key,
//! with what to do, and exit status 2; never a panic. The bad problem files are the cases
//! of `tests/errors/` (run by `error_cases`); here the inputs that cannot be committed as a
//! file: devices, pipes, folders, missing and unreadable files, files over the size limit,
//! the files a sheet may not read.

use std::path::PathBuf;
use std::process::Command;

struct Failure {
    status: i32,
    stderr: String,
}

const SPRINGS: &str = r#"title = "t"
coordinates = ["x1", "x2"]
[parameters]
m = "1 kg"
k = "1 N/m"
[energies]
kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
potential = "1/2*k*x1^2 + 1/2*k*(x1 - x2)^2"
"#;

#[test]
fn the_base_file_is_valid() {
    let dir = std::env::temp_dir().join(format!("mdof-errors-ok-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("ok.toml");
    std::fs::write(&path, SPRINGS).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(["solve", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn missing_file() {
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(["solve", "no/such/file.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let e = String::from_utf8(out.stderr).unwrap();
    assert!(e.contains("cannot read `no/such/file.toml`"), "{e}");
}

// ---- files that are not problem files (issue 8) ----

/// Runs `mdof ARGS` with a deadline (a regression must fail, not hang the suite).
fn mdof_within(args: &[&str], seconds: u64) -> Failure {
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(args)
        .env("MDOF_TEST_SECRET", "s3cr3t-value-from-the-environment")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(seconds);
    while child.try_wait().unwrap().is_none() {
        if std::time::Instant::now() > deadline {
            let _ = child.kill();
            panic!("`mdof {}` did not finish in {seconds} s", args.join(" "));
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let out = child.wait_with_output().unwrap();
    Failure {
        status: out.status.code().unwrap_or(-1),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// The checks every refusal passes: status 2, one short screen, no panic, no control
/// characters (other than the line ends).
fn refused(f: &Failure, message: &str) {
    assert_eq!(f.status, 2, "{}", f.stderr);
    assert!(f.stderr.starts_with("error: "), "{}", f.stderr);
    assert!(
        f.stderr.contains(message),
        "expected `{message}` in:\n{}",
        f.stderr
    );
    assert!(f.stderr.contains("= help: "), "no help in:\n{}", f.stderr);
    assert!(!f.stderr.contains("panicked") && !f.stderr.contains("RUST_BACKTRACE"));
    assert!(f.stderr.lines().count() <= 12, "{}", f.stderr);
    assert!(
        f.stderr.lines().all(|l| l.chars().count() <= 300),
        "a line too long:\n{}",
        f.stderr
    );
    assert!(
        !f.stderr.chars().any(|c| c.is_control() && c != '\n'),
        "a control character in:\n{:?}",
        f.stderr
    );
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mdof-errors-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn a_device_is_refused_without_reading_it() {
    for device in ["/dev/zero", "/dev/urandom"] {
        if !std::path::Path::new(device).exists() {
            continue;
        }
        let f = mdof_within(&["solve", device], 10);
        refused(&f, &format!("`{device}` is a device, not a problem file"));
        let f = mdof_within(&["sheet", device, "-o", "/tmp/mdof-never"], 10);
        refused(&f, &format!("`{device}` is a device, not a sheet"));
    }
}

#[test]
fn a_pipe_is_refused_without_waiting_for_a_writer() {
    let dir = scratch("fifo");
    let fifo = dir.join("problem.toml");
    let made = Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    if !made {
        println!("note: mkfifo is not available; the pipe case is not checked");
        return;
    }
    let f = mdof_within(&["solve", fifo.to_str().unwrap()], 10);
    refused(&f, "is a pipe, not a problem file");
}

#[test]
fn a_folder_a_missing_file_and_a_forgotten_extension() {
    let dir = scratch("folder");
    std::fs::write(dir.join("ok.toml"), SPRINGS).unwrap();
    let f = mdof_within(&["solve", dir.to_str().unwrap()], 10);
    refused(&f, "is a folder, not a problem file");
    assert!(f.stderr.contains("ok.toml"), "{}", f.stderr);
    let f = mdof_within(&["solve", dir.join("ok").to_str().unwrap()], 10);
    refused(&f, "cannot read");
    assert!(
        f.stderr.contains("did you mean") && f.stderr.contains("ok.toml`?"),
        "{}",
        f.stderr
    );
    let f = mdof_within(&["solve", dir.join("none.toml").to_str().unwrap()], 10);
    refused(&f, "there is no such file");
}

#[test]
fn an_unreadable_file_says_so() {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let dir = scratch("unreadable");
        let path = dir.join("secret.toml");
        std::fs::write(&path, SPRINGS).unwrap();
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o000)).unwrap();
        if std::fs::File::open(&path).is_ok() {
            println!("note: running as root, the file stays readable; not checked");
            return;
        }
        let f = mdof_within(&["solve", path.to_str().unwrap()], 10);
        refused(&f, "permission denied");
    }
}

#[test]
fn a_file_over_the_size_limit_is_refused() {
    let dir = scratch("large");
    let path = dir.join("large.toml");
    let mut text = SPRINGS.to_string();
    text.push_str(&format!("# {}\n", "x".repeat(1 << 20)));
    std::fs::write(&path, text).unwrap();
    let f = mdof_within(&["solve", path.to_str().unwrap()], 10);
    refused(&f, "more than the limit of 1 MiB (1048576 bytes)");
}

// ---- sheets ----

fn sheet_error(dir: &std::path::Path, problems: &str) -> Failure {
    let sheet = dir.join("sheet.toml");
    std::fs::write(&sheet, format!("title = \"T\"\nproblems = [{problems}]\n")).unwrap();
    mdof_within(
        &[
            "sheet",
            sheet.to_str().unwrap(),
            "-o",
            dir.join("out/key").to_str().unwrap(),
            "--no-pdf",
        ],
        20,
    )
}

#[test]
fn a_sheet_reads_only_toml_problem_files_and_echoes_nothing_it_refuses() {
    let dir = scratch("sheet-files");
    for (listed, message) in [
        (
            "\"/etc/passwd\"",
            "`/etc/passwd` is not a problem file: problem files end in .toml",
        ),
        (
            "\"/proc/self/environ\"",
            "`/proc/self/environ` is not a problem file",
        ),
        (
            "\"/dev/zero\"",
            "`/dev/zero` is a device, not a problem file",
        ),
        ("\"sheet.toml\"", "the sheet lists itself"),
        ("\"./sheet.toml\"", "the sheet lists itself"),
        ("\"nowhere.toml\"", "no problem file at"),
        ("\".\"", "is a folder, not a problem file"),
    ] {
        let f = sheet_error(&dir, listed);
        refused(&f, message);
        assert!(f.stderr.contains("key `problems[0]`"), "{}", f.stderr);
        assert!(
            !f.stderr.contains("root:")
                && !f.stderr.contains("s3cr3t")
                && !f.stderr.contains("not valid TOML"),
            "{}",
            f.stderr
        );
    }
    #[cfg(unix)]
    {
        // a .toml link to a file that is not one
        let link = dir.join("passwd.toml");
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink("/proc/self/environ", &link).unwrap();
        let f = sheet_error(&dir, "\"passwd.toml\"");
        refused(&f, "is not a problem file");
        assert!(!f.stderr.contains("s3cr3t"), "{}", f.stderr);
    }
    // a large .toml file is refused before it is read
    std::fs::write(dir.join("large.toml"), "#".repeat((1 << 20) + 1)).unwrap();
    let f = sheet_error(&dir, "\"large.toml\"");
    refused(&f, "more than the limit of 1 MiB");
    // paths outside the sheet's folder stay allowed
    let outside = format!(
        "\"{}/problems/three-sledges.toml\"",
        env!("CARGO_MANIFEST_DIR")
    );
    let f = sheet_error(&dir, &outside);
    assert_eq!(f.status, 0, "{}", f.stderr);
}
