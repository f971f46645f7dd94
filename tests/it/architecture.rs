//! The crate graph is the layering (ARCHITECTURE.md): each package of the workspace depends
//! only on the packages below it, the external crates each may use are listed, and the
//! library front `mdof` pulls in no command-line or server crate, not even transitively.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Each package of the workspace, lowest first, with the workspace packages it may depend on
/// and the external crates it may use.
const LAYERS: &[(&str, &[&str], &[&str])] = &[
    (
        "mdof-algebra",
        &[],
        &["num-bigint", "num-rational", "num-traits", "num-integer"],
    ),
    (
        "mdof-input",
        &["mdof-algebra"],
        // serde and schemars for the typed vocabulary of the parts (`marking::Part`)
        &["num-bigint", "num-traits", "toml", "serde", "schemars"],
    ),
    ("mdof-model", &["mdof-algebra", "mdof-input"], &["faer"]),
    (
        "mdof-analysis",
        &["mdof-algebra", "mdof-input", "mdof-model"],
        &["faer"],
    ),
    (
        "mdof-report",
        &["mdof-algebra", "mdof-input", "mdof-model", "mdof-analysis"],
        &["faer", "serde", "serde_json", "schemars", "toml"],
    ),
    (
        "mdof-check",
        &[
            "mdof-algebra",
            "mdof-input",
            "mdof-model",
            "mdof-analysis",
            "mdof-report",
        ],
        &["serde", "serde_json", "schemars", "toml"],
    ),
    (
        "mdof",
        &[
            "mdof-algebra",
            "mdof-input",
            "mdof-model",
            "mdof-analysis",
            "mdof-report",
            "mdof-check",
        ],
        &[],
    ),
    (
        "mdof-serve",
        &[
            "mdof-algebra",
            "mdof-input",
            "mdof-model",
            "mdof-analysis",
            "mdof-report",
            "mdof-check",
            "mdof",
        ],
        &[
            "serde_json",
            "toml",
            "tokio",
            "hyper",
            "hyper-util",
            "http-body-util",
            "libc",
            "rusqlite",
            "getrandom",
        ],
    ),
    (
        "mdof-cli",
        &[
            "mdof-algebra",
            "mdof-input",
            "mdof-model",
            "mdof-analysis",
            "mdof-report",
            "mdof-check",
            "mdof",
            "mdof-serve",
        ],
        &["clap", "libc"],
    ),
    (
        "mdof-python",
        &["mdof-input", "mdof-report", "mdof-check", "mdof"],
        &["pyo3"],
    ),
];

/// Crates the library front must not pull in, directly or through any dependency.
const NOT_IN_THE_LIBRARY: &[&str] = &[
    "clap",
    "tokio",
    "hyper",
    "hyper-util",
    "http-body-util",
    "pyo3",
];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The manifest of a workspace package.
fn manifest(package: &str) -> toml::Table {
    let path = if package == "mdof-cli" {
        root().join("Cargo.toml")
    } else if package == "mdof-python" {
        root().join("python").join("Cargo.toml")
    } else {
        root().join("crates").join(package).join("Cargo.toml")
    };
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    text.parse().unwrap_or_else(|e| panic!("{path:?}: {e}"))
}

/// The names in a manifest's `[dependencies]` (not its dev-dependencies).
fn dependencies(manifest: &toml::Table) -> Vec<String> {
    manifest
        .get("dependencies")
        .and_then(|d| d.as_table())
        .map(|t| t.keys().cloned().collect())
        .unwrap_or_default()
}

/// What is wrong with a package's dependencies against the layering: a workspace package it
/// may not depend on, or an external crate it may not use.
fn violations(package: &str, deps: &[String]) -> Vec<String> {
    let workspace: Vec<&str> = LAYERS.iter().map(|l| l.0).collect();
    let Some((_, below, external)) = LAYERS.iter().find(|l| l.0 == package) else {
        return vec![format!(
            "{package} is not in the layering of tests/it/architecture.rs"
        )];
    };
    deps.iter()
        .filter_map(|d| {
            if workspace.contains(&d.as_str()) {
                (!below.contains(&d.as_str()))
                    .then(|| format!("{package} depends on {d}, which is not below it"))
            } else {
                (!external.contains(&d.as_str()))
                    .then(|| format!("{package} uses {d}, which its layer does not list"))
            }
        })
        .collect()
}

#[test]
fn packages_depend_downwards_only() {
    let mut found = Vec::new();
    for (package, _, _) in LAYERS {
        found.extend(violations(package, &dependencies(&manifest(package))));
    }
    assert!(
        found.is_empty(),
        "against the layering:\n{}",
        found.join("\n")
    );
}

#[test]
fn every_crate_of_the_workspace_is_in_the_layering() {
    let members: Vec<String> = manifest("mdof-cli")["workspace"]["members"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| package_name(m.as_str().unwrap()))
        .collect();
    let layered: BTreeSet<&str> = LAYERS.iter().map(|l| l.0).collect();
    for m in &members {
        assert!(layered.contains(m.as_str()), "{m} is not in the layering");
    }
    assert_eq!(members.len() + 1, LAYERS.len(), "members {members:?}");
}

/// The package name in the manifest of a workspace member (`python` is `mdof-python`).
fn package_name(member: &str) -> String {
    let path = root().join(member).join("Cargo.toml");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    let manifest: toml::Table = text.parse().unwrap_or_else(|e| panic!("{path:?}: {e}"));
    manifest["package"]["name"].as_str().unwrap().to_string()
}

/// The Python package's extension module (pyo3 with `extension-module`) is a member of the
/// workspace but not a default one: `cargo test` and `cargo build` never link it, maturin
/// builds it (`maturin build -m python/Cargo.toml`).
#[test]
fn the_python_package_is_not_a_default_member() {
    let workspace = &manifest("mdof-cli")["workspace"];
    let names = |key: &str| -> Vec<String> {
        workspace[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| package_name(m.as_str().unwrap()))
            .collect()
    };
    let members = names("members");
    let defaults = names("default-members");
    assert!(members.contains(&"mdof-python".to_string()), "{members:?}");
    assert!(
        !defaults.contains(&"mdof-python".to_string()),
        "{defaults:?}"
    );
    for m in members.iter().filter(|m| *m != "mdof-python") {
        assert!(defaults.contains(m), "{m} is not a default member");
    }
    assert!(defaults.contains(&"mdof-cli".to_string()));
}

/// Every package Cargo.lock says `package` depends on, directly or not.
fn closure(lock: &toml::Table, package: &str) -> BTreeSet<String> {
    let mut graph: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for p in lock["package"].as_array().unwrap() {
        let deps: Vec<String> = p
            .get("dependencies")
            .and_then(|d| d.as_array())
            .map(|d| {
                d.iter()
                    .map(|x| x.as_str().unwrap().split(' ').next().unwrap().to_string())
                    .collect()
            })
            .unwrap_or_default();
        graph
            .entry(p["name"].as_str().unwrap().to_string())
            .or_default()
            .extend(deps);
    }
    let mut seen = BTreeSet::new();
    let mut stack = vec![package.to_string()];
    while let Some(p) = stack.pop() {
        for d in graph.get(&p).into_iter().flatten() {
            if seen.insert(d.clone()) {
                stack.push(d.clone());
            }
        }
    }
    seen
}

#[test]
fn the_library_builds_without_the_command_line_or_the_server() {
    let lock: toml::Table = std::fs::read_to_string(root().join("Cargo.lock"))
        .unwrap()
        .parse()
        .unwrap();
    let all = closure(&lock, "mdof");
    assert!(all.contains("mdof-check"), "the closure of mdof: {all:?}");
    for banned in NOT_IN_THE_LIBRARY {
        assert!(!all.contains(*banned), "mdof pulls in {banned}");
    }
    // and the binary does pull them in, so the closure is real
    let cli = closure(&lock, "mdof-cli");
    assert!(cli.contains("clap") && cli.contains("tokio"), "{cli:?}");
}

#[test]
fn the_algebra_crate_knows_nothing_of_mdof() {
    assert!(dependencies(&manifest("mdof-algebra"))
        .iter()
        .all(|d| !d.starts_with("mdof")));
}

#[test]
fn the_check_sees_an_upward_dependency() {
    let deps = |names: &[&str]| names.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    assert_eq!(
        violations("mdof-model", &deps(&["mdof-input", "mdof-report"])),
        ["mdof-model depends on mdof-report, which is not below it"]
    );
    assert_eq!(
        violations("mdof", &deps(&["mdof-check", "tokio"])),
        ["mdof uses tokio, which its layer does not list"]
    );
    assert!(violations("mdof-cli", &deps(&["mdof", "clap"])).is_empty());
}

/// The longest a function may be, from its `fn` line to its closing brace (issue 20: a long
/// table belongs in a `const` or a data file, a long computation in named stages).
const FUNCTION_LINES: usize = 150;

/// A line without its string and character literals and its `//` comment, so that braces
/// inside them are not counted.
fn code_of(line: &str) -> String {
    let mut out = String::new();
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' => {
                while let Some(d) = chars.next() {
                    match d {
                        '\\' => {
                            chars.next();
                        }
                        '"' => break,
                        _ => {}
                    }
                }
                out.push_str("\"\"");
            }
            // a character literal ('{', '\''), not a lifetime ('a)
            '\'' if matches!(chars.clone().nth(1), Some('\'')) || chars.peek() == Some(&'\\') => {
                if chars.next() == Some('\\') {
                    chars.next();
                }
                while chars.next().is_some_and(|d| d != '\'') {}
            }
            '/' if chars.peek() == Some(&'/') => break,
            _ => out.push(c),
        }
    }
    out
}

/// Whether a line starts a function (`fn`, `pub fn`, `pub(crate) async fn`, ...).
fn starts_function(line: &str) -> bool {
    let mut words = line.split_whitespace().peekable();
    while let Some(w) = words.peek() {
        if w.starts_with("pub") || ["const", "async", "unsafe", "extern"].contains(w) {
            words.next();
        } else {
            break;
        }
    }
    words.next() == Some("fn")
}

/// The functions of `text` longer than `limit` lines, as (first line, lines, name).
fn long_functions(text: &str, limit: usize) -> Vec<(usize, usize, String)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        if !starts_function(line) {
            continue;
        }
        let name: String = line
            .split("fn ")
            .nth(1)
            .unwrap_or("")
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        let mut depth = 0i64;
        let mut opened = false;
        for (j, later) in lines.iter().enumerate().skip(i) {
            let code = code_of(later);
            if !opened && code.contains(';') && !code.contains('{') {
                break; // a declaration without a body
            }
            for c in code.chars() {
                match c {
                    '{' => {
                        depth += 1;
                        opened = true;
                    }
                    '}' => depth -= 1,
                    _ => {}
                }
            }
            if opened && depth <= 0 {
                let length = j - i + 1;
                if length > limit {
                    out.push((i + 1, length, name.clone()));
                }
                break;
            }
        }
    }
    out
}

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() && path.file_name().is_some_and(|n| n != "target") {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn no_function_is_longer_than_the_limit() {
    let mut files = Vec::new();
    for dir in ["crates", "src", "python/src", "benches", "examples"] {
        rust_files(&root().join(dir), &mut files);
    }
    files.sort();
    assert!(files.len() > 100, "only {} files found", files.len());
    let mut long = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).expect("a source file");
        for (line, length, name) in long_functions(&text, FUNCTION_LINES) {
            let shown = file.strip_prefix(root()).unwrap_or(file).display();
            long.push(format!("{shown}:{line}: `{name}` is {length} lines"));
        }
    }
    assert!(
        long.is_empty(),
        "functions over {FUNCTION_LINES} lines (split them into named stages):\n{}",
        long.join("\n")
    );
}

#[test]
fn the_function_length_guard_sees_a_long_function() {
    let body = "    let x = '{';\n    let s = \"}}}\"; // }\n".repeat(80);
    let text = format!("pub(crate) fn long<'a>(a: &'a str) -> usize {{\n{body}    0\n}}\n\nfn short() {{}}\nfn declared();\n");
    assert_eq!(
        long_functions(&text, FUNCTION_LINES),
        vec![(1, 163, "long".to_string())]
    );
    assert!(long_functions(&text, 200).is_empty());
}

/// What names the TOML reader's types in a signature.
const TOML_NAMES: &[&str] = &["toml", "DeTable", "DeValue", "DeArray", "DeItem", "Spanned"];

/// The public signatures of a source file (an item declared `pub`, not `pub(crate)`, from
/// its `pub` to its body, `;` or, for a field, its `,`), by line, without comments or
/// string literals; `#[cfg(test)]` modules left out.
fn public_signatures(text: &str) -> Vec<(usize, String)> {
    let lines: Vec<&str> = text.lines().collect();
    let end = lines
        .iter()
        .position(|l| l.trim() == "#[cfg(test)]")
        .unwrap_or(lines.len());
    let mut out = Vec::new();
    let mut i = 0;
    while i < end {
        let first = code_of(lines[i]);
        if !first.trim_start().starts_with("pub ") {
            i += 1;
            continue;
        }
        let start = i;
        let mut signature = String::new();
        loop {
            let code = code_of(lines[i]);
            signature.push_str(&code);
            signature.push(' ');
            let open =
                signature.matches(['(', '<']).count() > signature.matches([')', '>']).count();
            let field = code.trim_end().ends_with(',') && !open;
            let done = code.contains('{') || code.contains(';') || field;
            i += 1;
            if done || i >= end {
                break;
            }
        }
        out.push((start + 1, signature));
    }
    out
}

/// The public signatures of `text` that name the TOML reader's types.
fn toml_in_signatures(text: &str) -> Vec<(usize, String)> {
    public_signatures(text)
        .into_iter()
        .filter(|(_, s)| {
            s.split(|c: char| !(c.is_alphanumeric() || c == '_'))
                .any(|word| TOML_NAMES.contains(&word))
        })
        .collect()
}

/// A library user builds, reads and analyses problems without the toml crate: no public
/// item of `mdof`, nor of the crates whose types it re-exports (`Problem`, its builder and
/// its parts, `Diagnostic`, `Marking`, the analysis, the JSON, the checker), names a type
/// of toml (issue 24).
#[test]
fn the_library_api_does_not_name_toml() {
    assert!(
        !dependencies(&manifest("mdof")).iter().any(|d| d == "toml"),
        "mdof depends on toml"
    );
    let mut files = Vec::new();
    let crates = [
        "mdof",
        "mdof-input",
        "mdof-model",
        "mdof-analysis",
        "mdof-report",
        "mdof-check",
    ];
    for dir in crates.map(|c| format!("crates/{c}/src")) {
        rust_files(&root().join(dir), &mut files);
    }
    files.sort();
    assert!(
        files.iter().any(|f| f.ends_with("builder/mod.rs")),
        "{files:?}"
    );
    let mut named = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).expect("a source file");
        for (line, signature) in toml_in_signatures(&text) {
            let shown = file.strip_prefix(root()).unwrap_or(file).display();
            named.push(format!("{shown}:{line}: {}", signature.trim()));
        }
    }
    assert!(
        named.is_empty(),
        "public items naming toml:\n{}",
        named.join("\n")
    );
}

#[test]
fn the_toml_guard_sees_a_table_in_a_signature() {
    let text = "impl B {\n    /// Any table.\n    pub fn section(\n        self,\n        table: toml::Table,\n    ) -> Self {\n        self\n    }\n    pub(crate) fn tree(t: &DeTable) {}\n    pub fn name(&self) -> &str { \"toml\" }\n}\npub struct S {\n    pub item: Spanned<String>,\n}\n";
    let found: Vec<usize> = toml_in_signatures(text)
        .into_iter()
        .map(|(l, _)| l)
        .collect();
    assert_eq!(found, [3, 13]);
}
