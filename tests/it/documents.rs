//! The answer keys: golden Markdown and LaTeX for every library problem, the committed
//! sheets in solutions/ regenerated and compared (tests/it/math_clients.rs parses their
//! math with KaTeX and MathJax). `UPDATE_GOLDEN=1 cargo test --test it documents::`
//! rewrites the golden files; `mdof sheet --all -o solutions` rewrites solutions/.

use crate::common;
use mdof_input::sheet::Sheet;
use mdof_report::document;
use mdof_report::keys::{files, key};
use pretty_assertions::assert_eq;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn library() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(root().join("problems"))
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

fn compare_or_update(path: &Path, generated: &str) {
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, generated).unwrap();
        return;
    }
    let expected = std::fs::read_to_string(path).unwrap_or_else(|_| {
        panic!(
            "{} is missing: run UPDATE_GOLDEN=1 cargo test --test it documents::",
            path.display()
        )
    });
    assert_eq!(expected, generated, "{} differs", path.display());
}

#[test]
fn golden_markdown_and_latex_for_the_library() {
    for name in library() {
        let a = common::solve(&name);
        let doc = document::build(&a, &Default::default());
        let md = key::problem_markdown(&doc, Some(&format!("{name}-figures")), 4);
        compare_or_update(&root().join(format!("tests/golden/{name}.md")), &md.text);
        compare_or_update(
            &root().join(format!("tests/golden/{name}.tex")),
            &key::problem_latex(&doc, 4),
        );
    }
}

fn files_under(dir: &Path) -> BTreeSet<PathBuf> {
    let mut out = BTreeSet::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p
                .extension()
                .is_some_and(|x| x == "md" || x == "tex" || x == "svg")
            {
                out.insert(p.strip_prefix(dir).unwrap().to_path_buf());
            }
        }
    }
    out
}

#[test]
fn committed_solutions_are_up_to_date() {
    let out = std::env::temp_dir().join(format!("mdof-solutions-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let mut sheets: Vec<PathBuf> = std::fs::read_dir(root().join("problems/sheets"))
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    sheets.sort();
    assert!(sheets.len() >= 4, "a sheet per topic");
    let mut used = BTreeSet::new();
    for s in &sheets {
        let sheet = Sheet::load(&s.to_string_lossy()).unwrap_or_else(|d| panic!("{d}"));
        for p in &sheet.problems {
            used.insert(p.file_stem().unwrap().to_string_lossy().into_owned());
        }
        let base = out.join(s.file_stem().unwrap());
        files::write_sheet(&sheet, &base, 4, false).unwrap_or_else(|e| panic!("{e:?}"));
    }
    assert_eq!(
        used,
        library().into_iter().collect::<BTreeSet<_>>(),
        "the sheets use every problem"
    );
    let (fresh, committed) = (files_under(&out), files_under(&root().join("solutions")));
    assert_eq!(
        committed, fresh,
        "solutions/ has other files than a fresh `mdof sheet --all -o solutions`"
    );
    for f in &fresh {
        let a = std::fs::read_to_string(out.join(f)).unwrap();
        let b = std::fs::read_to_string(root().join("solutions").join(f)).unwrap();
        assert_eq!(
            b,
            a,
            "solutions/{} is stale: run `mdof sheet --all -o solutions`",
            f.display()
        );
    }
    let _ = std::fs::remove_dir_all(&out);
}
