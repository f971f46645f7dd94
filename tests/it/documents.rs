//! The answer keys: golden Markdown and LaTeX for every library problem, the committed
//! sheets in solutions/ regenerated and compared (tests/it/math_clients.rs parses their
//! math with KaTeX and MathJax; the golden keys are the module `golden`).
//! `mdof sheet --all -o solutions` rewrites solutions/.

use mdof_input::sheet::Sheet;
use mdof_report::keys::files;
use pretty_assertions::assert_eq;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub(crate) fn library() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(root().join("problems"))
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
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
