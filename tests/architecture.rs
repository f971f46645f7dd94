//! The layers import downwards only (ARCHITECTURE.md): a module of a lower layer that
//! names a higher one fails this test.

use std::path::Path;

/// The application's layers, lowest first, with the layers each may import.
const LAYERS: &[(&str, &[&str])] = &[
    ("input", &[]),
    ("mechanics", &["input"]),
    ("modal", &[]),
    ("methods", &["input", "mechanics", "modal"]),
    ("response", &["input", "mechanics", "modal", "methods"]),
    (
        "analysis",
        &["input", "mechanics", "modal", "methods", "response"],
    ),
    (
        "report",
        &[
            "input",
            "mechanics",
            "modal",
            "methods",
            "response",
            "analysis",
        ],
    ),
    (
        "keys",
        &[
            "input",
            "mechanics",
            "modal",
            "methods",
            "response",
            "analysis",
            "report",
        ],
    ),
    (
        "check",
        &[
            "input",
            "mechanics",
            "modal",
            "methods",
            "response",
            "analysis",
            "report",
        ],
    ),
    (
        "variants",
        &[
            "input",
            "mechanics",
            "modal",
            "methods",
            "response",
            "analysis",
            "report",
            "keys",
        ],
    ),
    (
        "serve",
        &[
            "input",
            "mechanics",
            "modal",
            "methods",
            "response",
            "analysis",
            "report",
            "keys",
            "check",
        ],
    ),
];

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The layers a source text names as `crate::layer`.
fn named_layers(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (i, _) in text.match_indices("crate::") {
        let rest = &text[i + "crate::".len()..];
        let name: String = rest
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        if !name.is_empty() {
            out.push(name);
        }
    }
    out
}

#[test]
fn layers_import_downwards_only() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let known: Vec<&str> = LAYERS.iter().map(|l| l.0).collect();
    let mut violations = Vec::new();
    for (layer, allowed) in LAYERS {
        let mut files = Vec::new();
        rust_files(&src.join(layer), &mut files);
        assert!(!files.is_empty(), "src/{layer}/ has no files");
        for f in files {
            let text = std::fs::read_to_string(&f).unwrap();
            for named in named_layers(&text) {
                if named != *layer
                    && known.contains(&named.as_str())
                    && !allowed.contains(&named.as_str())
                {
                    violations.push(format!("{} imports `{named}`", f.display()));
                }
            }
        }
    }
    assert!(
        violations.is_empty(),
        "imports against the layering:\n{}",
        violations.join("\n")
    );
}

#[test]
fn the_algebra_crate_knows_nothing_of_mdof() {
    let mut files = Vec::new();
    rust_files(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/mdof-algebra/src"),
        &mut files,
    );
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        assert!(
            !text.contains("mdof::"),
            "{} names the application",
            f.display()
        );
    }
    let manifest = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/mdof-algebra/Cargo.toml"),
    )
    .unwrap();
    assert!(
        !manifest.contains("mdof ="),
        "the algebra crate depends on the application"
    );
}

#[test]
fn the_check_sees_an_upward_import() {
    assert_eq!(named_layers("use mdof_report::math::Math;"), ["report"]);
    assert_eq!(
        named_layers("x: mdof_analysis::Mode, y: mdof_input::schema::Loc"),
        ["analysis", "input"]
    );
}
