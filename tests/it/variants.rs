//! `mdof variants` and the `[variants]` section: the same seed gives the same bytes in any
//! folder, the variants are distinct and inside their ranges, `nice` is honoured (every
//! variant's omega^2 checked exactly), the CSV and the Moodle quiz give the solved values,
//! and every bad value of `[variants]` is refused at its line and column with status 2 (the
//! cases `tests/errors/variants-*.toml`).

use mdof::Problem;
use mdof_analysis::analyse;
use mdof_input::variants::{Asked, Nice};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

const LIBRARY: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/problems/variants/two-mass-chain.toml"
);

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mdof-variants-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

struct Run {
    status: i32,
    stdout: String,
    stderr: String,
}

fn mdof(args: &[&str]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(args)
        .output()
        .unwrap();
    Run {
        status: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8(out.stdout).unwrap(),
        stderr: String::from_utf8(out.stderr).unwrap(),
    }
}

/// `mdof variants FILE --count N --seed S -o DIR --moodle DIR/quiz.xml --no-pdf`.
fn variants(file: &Path, count: usize, seed: u64, dir: &Path) -> Run {
    let quiz = dir.join("quiz.xml");
    let r = mdof(&[
        "variants",
        file.to_str().unwrap(),
        "--count",
        &count.to_string(),
        "--seed",
        &seed.to_string(),
        "-o",
        dir.to_str().unwrap(),
        "--moodle",
        quiz.to_str().unwrap(),
        "--no-pdf",
    ]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    r
}

/// Every file under `dir`, by its path relative to `dir`.
fn tree(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(root, &p, out);
            } else {
                let rel = p.strip_prefix(root).unwrap().display().to_string();
                out.insert(rel, std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

fn variant_files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("variant-") && n.ends_with(".toml"))
        .collect();
    v.sort();
    v
}

fn csv(dir: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(dir.join("variants.csv")).unwrap();
    let mut lines = text.lines();
    let head: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    (head, rows)
}

#[test]
fn the_same_seed_gives_the_same_bytes_in_any_folder() {
    let (a, b) = (scratch("same-a"), scratch("same-b").join("deeper"));
    let ra = variants(Path::new(LIBRARY), 4, 7, &a);
    let rb = variants(Path::new(LIBRARY), 4, 7, &b);
    let (ta, tb) = (tree(&a), tree(&b));
    assert_eq!(ta.keys().collect::<Vec<_>>(), tb.keys().collect::<Vec<_>>());
    for (name, bytes) in &ta {
        assert!(tb[name] == *bytes, "{name} differs between the folders");
        let text = String::from_utf8_lossy(bytes);
        for dir in [&a, &b] {
            assert!(
                !text.contains(&dir.display().to_string()),
                "{name} names its folder"
            );
        }
    }
    assert_eq!(ra.stderr, rb.stderr);
    assert_eq!(
        variant_files(&a),
        [
            "variant-01.toml",
            "variant-02.toml",
            "variant-03.toml",
            "variant-04.toml"
        ]
    );
    // another seed chooses other variants
    let c = scratch("same-c");
    variants(Path::new(LIBRARY), 4, 8, &c);
    assert_ne!(csv(&a).1, csv(&c).1);
}

#[test]
fn variants_are_distinct_inside_their_ranges_and_nice() {
    let dir = scratch("nice");
    let r = variants(Path::new(LIBRARY), 12, 3, &dir);
    assert!(
        r.stderr
            .contains("chose 12 of 12 variant(s) with nice = \"rational\" from 192 combination(s)"),
        "{}",
        r.stderr
    );
    assert!(r.stdout.contains("wrote "), "{}", r.stdout);
    let files = variant_files(&dir);
    assert_eq!(files.len(), 12);
    let original = Problem::from_path(LIBRARY).unwrap();
    let spec = original.variants.clone().unwrap();
    let mut seen = Vec::new();
    for (i, f) in files.iter().enumerate() {
        let id = format!("{:02}", i + 1);
        assert_eq!(f, &format!("variant-{id}.toml"));
        let text = std::fs::read_to_string(dir.join(f)).unwrap();
        let problem: Problem = text.parse().unwrap();
        assert_eq!(problem.title, format!("Two-mass chain (variant {id})"));
        // each varied parameter takes one of its listed values; the others are unchanged
        let mut values = Vec::new();
        for v in &spec.parameters {
            let p = problem.parameter(&v.name).unwrap();
            let value = &p.value.as_ref().unwrap().value;
            assert!(
                v.choices.iter().any(|c| &c.value == value),
                "{f}: {} = {} is not among its values",
                v.name,
                p.value.as_ref().unwrap().text
            );
            values.push(value.clone());
        }
        assert!(!seen.contains(&values), "{f} repeats an earlier variant");
        seen.push(values);
        // nice = "rational": every omega^2 exactly rational at the values
        let a = analyse(problem).unwrap();
        assert_eq!(a.modes().len(), 2);
        for m in a.modes() {
            let exact = m
                .eigenvalue
                .at_values
                .as_ref()
                .expect("exact at the values");
            let q = exact.as_constant().expect("rational omega^2");
            let numeric = m.eigenvalue.numeric.unwrap();
            assert!((q.to_f64().unwrap() - numeric).abs() <= 1e-9 * numeric.abs());
        }
        // the rest of the file is as written: only the title and varied values changed
        let original_text = std::fs::read_to_string(LIBRARY).unwrap();
        let changed = original_text
            .lines()
            .zip(text.lines())
            .filter(|(a, b)| a != b)
            .count();
        assert!(
            changed <= 1 + spec.parameters.len(),
            "{f}: {changed} lines changed"
        );
        assert_eq!(original_text.lines().count(), text.lines().count());
    }
}

#[test]
fn the_search_rejects_variants_that_are_not_nice() {
    let problem = Problem::from_path(LIBRARY).unwrap();
    let search = mdof_check::variants::choose(&problem, 10, 11).unwrap();
    assert_eq!(search.variants.len(), 10);
    assert!(search.not_nice > 0, "the criterion rejected nothing");
    assert_eq!(search.tried, 10 + search.not_nice + search.failed);
    for v in &search.variants {
        assert!(mdof_check::variants::is_nice(
            v.analysis.lumped().unwrap(),
            Nice::Rational
        ));
        assert!(mdof_check::variants::is_nice(
            v.analysis.lumped().unwrap(),
            Nice::Factors
        ));
        let f = v
            .analysis
            .lumped()
            .unwrap()
            .frequency_equation
            .at_values
            .as_ref()
            .and_then(|p| p.factored.as_ref())
            .unwrap();
        assert!(f.factors.iter().all(|x| x.poly.degree(f.var) == 1));
    }
    // without `nice` the first draws are kept as they come
    let text = std::fs::read_to_string(LIBRARY)
        .unwrap()
        .replace("nice = \"rational\"\n", "");
    let plain: Problem = text.parse().unwrap();
    assert_eq!(plain.variants.as_ref().unwrap().nice, None);
    let search = mdof_check::variants::choose(&plain, 10, 11).unwrap();
    assert_eq!((search.tried, search.not_nice), (10, 0));
    assert!(search
        .variants
        .iter()
        .any(|v| !mdof_check::variants::is_nice(v.analysis.lumped().unwrap(), Nice::Rational)));
}

#[test]
fn fewer_nice_variants_than_asked_are_all_written_with_a_note() {
    let dir = scratch("few");
    let text = std::fs::read_to_string(LIBRARY).unwrap();
    let start = text.find("[variants]").unwrap();
    let small = format!(
        "{}[variants]\nk2 = [\"100 N/m\", \"200 N/m\", \"300 N/m\", \"600 N/m\", \"700 N/m\"]\nnice = \"rational\"\n",
        &text[..start]
    );
    let file = dir.join("small.toml");
    std::fs::write(&file, small).unwrap();
    let out = dir.join("out");
    let r = variants(&file, 5, 1, &out);
    let problem = Problem::from_path(&file).unwrap();
    let search = mdof_check::variants::choose(&problem, 5, 1).unwrap();
    assert!(search.exhausted);
    let found = search.variants.len();
    assert!((1..5).contains(&found), "{found} nice variants");
    assert!(
        r.stderr.contains(&format!(
            "only {found} distinct variant(s) exist with nice = \"rational\"; wrote those"
        )),
        "{}",
        r.stderr
    );
    assert_eq!(variant_files(&out).len(), found);
    // an earlier run's extra variants are removed: the folder holds exactly this run's
    variants(Path::new(LIBRARY), 6, 2, &out);
    assert_eq!(variant_files(&out).len(), 6);
    variants(Path::new(LIBRARY), 2, 2, &out);
    assert_eq!(variant_files(&out), ["variant-01.toml", "variant-02.toml"]);
    assert!(!out.join("variant-03.md").exists());
    assert!(!out.join("variant-03-figures").exists());
}

#[test]
fn the_csv_gives_the_solved_values() {
    let dir = scratch("csv");
    variants(Path::new(LIBRARY), 5, 4, &dir);
    let (head, rows) = csv(&dir);
    assert_eq!(
        head,
        [
            "id",
            "m1 (kg)",
            "m2 (kg)",
            "k1 (N/m)",
            "k2 (N/m)",
            "omega1 (rad/s)",
            "omega2 (rad/s)",
            "mode1 x1",
            "mode1 x2",
            "mode2 x1",
            "mode2 x2",
            "omega1^2 exact",
            "omega2^2 exact"
        ]
    );
    assert_eq!(rows.len(), 5);
    for row in &rows {
        let file = dir.join(format!("variant-{}.toml", row[0]));
        let problem = Problem::from_path(&file).unwrap();
        for (i, name) in ["m1", "m2", "k1", "k2"].iter().enumerate() {
            let value = problem.numeric_values()[&problem.parameter(name).unwrap().var];
            assert_eq!(row[1 + i].parse::<f64>().unwrap(), value, "{name}");
        }
        let a = analyse(problem).unwrap();
        for (r, m) in a.modes().iter().enumerate() {
            let omega: f64 = row[5 + r].parse().unwrap();
            assert_eq!(omega, m.omega().unwrap());
            let exact = mdof_algebra::print::text(m.eigenvalue.at_values.as_ref().unwrap());
            assert_eq!(row[11 + r], exact);
            let shape = m.shape.at_values.as_ref().unwrap();
            for (c, x) in shape.iter().enumerate() {
                let x = x.eval_f64(&|_| None).unwrap();
                assert_eq!(row[7 + 2 * r + c].parse::<f64>().unwrap(), x);
            }
        }
    }
}

/// The element names of a small XML document, checked to nest properly; CDATA sections,
/// comments and the declaration skipped. Returns the text of every `<text>` element.
fn check_xml(xml: &str) -> Vec<(String, String)> {
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<quiz>\n"));
    let mut stack: Vec<String> = Vec::new();
    let mut texts = Vec::new();
    let mut i = 0;
    let mut content_start = 0;
    while let Some(off) = xml[i..].find('<') {
        let at = i + off;
        let rest = &xml[at..];
        if rest.starts_with("<?") {
            i = at + rest.find("?>").unwrap() + 2;
        } else if rest.starts_with("<!--") {
            i = at + rest.find("-->").unwrap() + 3;
        } else if rest.starts_with("<![CDATA[") {
            i = at + rest.find("]]>").expect("CDATA closed") + 3;
        } else {
            let end = at + rest.find('>').expect("tag closed");
            let tag = &xml[at + 1..end];
            if let Some(name) = tag.strip_prefix('/') {
                let open = stack.pop().expect("a closing tag without an opening one");
                assert_eq!(open, name, "<{open}> closed by </{name}>");
                if name == "text" {
                    let parent = stack.last().cloned().unwrap_or_default();
                    texts.push((parent, xml[content_start..at].to_string()));
                }
            } else if !tag.ends_with('/') {
                let name = tag.split_whitespace().next().unwrap().to_string();
                assert!(
                    name.chars().all(|c| c.is_ascii_alphanumeric()),
                    "tag `{name}`"
                );
                stack.push(name);
                content_start = end + 1;
            }
            i = end + 1;
        }
        // text outside CDATA holds no bare ampersand or angle bracket
    }
    assert!(stack.is_empty(), "unclosed: {stack:?}");
    texts
}

/// The NUMERICAL sub-questions of a Cloze text: (answer, tolerance).
fn cloze_numericals(text: &str) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(start) = rest.find('{') {
        let end = start + rest[start..].find('}').expect("a Cloze brace closed");
        let body = &rest[start + 1..end];
        let parts: Vec<&str> = body.split(':').collect();
        assert_eq!(parts.len(), 4, "{body}");
        assert_eq!((parts[0], parts[1]), ("1", "NUMERICAL"), "{body}");
        let answer = parts[2].strip_prefix('=').expect("the answer marked right");
        out.push((answer.parse().unwrap(), parts[3].parse().unwrap()));
        rest = &rest[end + 1..];
    }
    out
}

#[test]
fn the_moodle_quiz_is_well_formed_and_gives_the_solved_values() {
    let dir = scratch("moodle");
    variants(Path::new(LIBRARY), 6, 5, &dir);
    let xml = std::fs::read_to_string(dir.join("quiz.xml")).unwrap();
    let texts = check_xml(&xml);
    assert_eq!(
        texts[0],
        (
            "category".into(),
            "$course$/Two-mass chain (variants)".into()
        )
    );
    assert_eq!(xml.matches("<question type=\"category\">").count(), 1);
    assert_eq!(xml.matches("<question type=\"cloze\">").count(), 6);
    let names: Vec<&String> = texts
        .iter()
        .filter(|(p, _)| p == "name")
        .map(|(_, t)| t)
        .collect();
    let expected: Vec<String> = (1..=6)
        .map(|i| format!("Two-mass chain (variant {i:02})"))
        .collect();
    assert_eq!(names, expected.iter().collect::<Vec<_>>());
    let (_, rows) = csv(&dir);
    let questions: Vec<&String> = texts
        .iter()
        .filter(|(p, _)| p == "questiontext")
        .map(|(_, t)| t)
        .collect();
    assert_eq!(questions.len(), 6);
    for (q, row) in questions.iter().zip(&rows) {
        let html = q
            .strip_prefix("<![CDATA[")
            .and_then(|t| t.strip_suffix("]]>"))
            .expect("the question text in CDATA");
        // the statement carries this variant's numbers
        let problem = Problem::from_path(dir.join(format!("variant-{}.toml", row[0]))).unwrap();
        let m1 = problem
            .parameter("m1")
            .unwrap()
            .value
            .as_ref()
            .unwrap()
            .text
            .clone();
        assert!(html.contains(&format!("m1         {m1}")), "{html}");
        let subs = cloze_numericals(html);
        assert_eq!(
            subs.len(),
            6,
            "two frequencies and two shapes of two components"
        );
        for (j, (answer, tolerance)) in subs.iter().enumerate() {
            let solved: f64 = row[5 + j].parse().unwrap();
            assert!(
                (answer - solved).abs() <= 1e-6 * solved.abs().max(1e-3),
                "{answer} against {solved}"
            );
            let one_percent = 0.01 * solved.abs();
            assert!(
                (tolerance - one_percent).abs() <= 0.005 * one_percent + 1e-9,
                "tolerance {tolerance} for {solved}"
            );
        }
    }
}

#[test]
fn a_tolerance_option_sets_the_quiz_tolerance() {
    let dir = scratch("tolerance");
    let quiz = dir.join("quiz.xml");
    let r = mdof(&[
        "variants",
        LIBRARY,
        "--count",
        "1",
        "-o",
        dir.to_str().unwrap(),
        "--moodle",
        quiz.to_str().unwrap(),
        "--tolerance",
        "2",
        "--no-pdf",
    ]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    let xml = std::fs::read_to_string(&quiz).unwrap();
    assert!(xml.contains("Answers within 2.00 % of the exact value are accepted."));
    let (_, rows) = csv(&dir);
    let omega1: f64 = rows[0][5].parse().unwrap();
    let (_, tol) = cloze_numericals(&xml)[0];
    assert!((tol - 0.02 * omega1).abs() <= 0.0001 * omega1);
    let bad = mdof(&[
        "variants",
        LIBRARY,
        "--count",
        "1",
        "-o",
        dir.to_str().unwrap(),
        "--tolerance",
        "0",
    ]);
    assert_eq!(bad.status, 2);
    assert!(
        bad.stderr
            .contains("the tolerance is 0 %: a tolerance must be more than 0 %"),
        "{}",
        bad.stderr
    );
}

#[test]
fn the_section_is_read_as_written() {
    let p = Problem::from_path(LIBRARY).unwrap();
    let spec = p.variants.unwrap();
    assert_eq!(spec.combinations(), 4 * 2 * 6 * 4);
    assert_eq!(spec.nice, Some(Nice::Rational));
    assert_eq!(spec.answers, [Asked::NaturalFrequencies, Asked::ModeShapes]);
    let texts = |i: usize| -> Vec<&str> {
        spec.parameters[i]
            .choices
            .iter()
            .map(|c| c.text.as_str())
            .collect()
    };
    assert_eq!(texts(0), ["1 kg", "2 kg", "3 kg", "4 kg"]);
    assert_eq!(
        texts(2),
        ["100 N/m", "200 N/m", "300 N/m", "400 N/m", "500 N/m", "600 N/m"]
    );
    // a step in another unit of the same dimension, written in the unit of `from`
    let text = std::fs::read_to_string(LIBRARY).unwrap().replace(
        "m1 = { from = \"1 kg\", to = \"4 kg\", step = \"1 kg\" }",
        "m1 = { from = \"1 kg\", to = \"2 kg\", step = \"250 g\" }",
    );
    let p: Problem = text.parse().unwrap();
    let m1: Vec<String> = p.variants.unwrap().parameters[0]
        .choices
        .iter()
        .map(|c| c.text.clone())
        .collect();
    assert_eq!(m1, ["1 kg", "1.25 kg", "1.5 kg", "1.75 kg", "2 kg"]);
}

/// The library example with its `[variants]` body replaced.
fn with_variants(body: &str) -> String {
    let text = std::fs::read_to_string(LIBRARY).unwrap();
    let start = text.find("[variants]").unwrap();
    format!("{}[variants]\n{body}\n", &text[..start])
}

#[test]
fn no_nice_variant_at_all_is_an_error_and_writes_nothing() {
    let dir = scratch("none-nice");
    // m1 = 2 kg, m2 = 1 kg, k1 = 400 N/m: only k2 = 200 N/m gives rational omega^2
    let file = dir.join("p.toml");
    std::fs::write(
        &file,
        with_variants("k2 = [\"100 N/m\", \"300 N/m\"]\nnice = \"rational\""),
    )
    .unwrap();
    let out = dir.join("out");
    let r = mdof(&[
        "variants",
        file.to_str().unwrap(),
        "--count",
        "3",
        "-o",
        out.to_str().unwrap(),
        "--no-pdf",
    ]);
    assert_eq!(r.status, 2, "{}", r.stderr);
    assert!(r.stderr.contains("chose 0 of 3 variant(s) with nice = \"rational\" from 2 combination(s) of values, solving 2 (2 not nice)"), "{}", r.stderr);
    assert!(
        r.stderr.contains("only 0 distinct variant(s) exist"),
        "{}",
        r.stderr
    );
    assert!(
        r.stderr.contains("error: no variant to write"),
        "{}",
        r.stderr
    );
    assert!(!out.exists());
}

/// A sheet with `variants = 4` and a seed: one question sheet and key per variant, each
/// varied problem in the variant `mdof variants --seed S+k` gives it (the same ids and
/// values, so that folder marks the answers), the fixed problem unchanged, the same bytes
/// for the same seed, and its bad values refused at their place.
#[test]
fn a_sheet_of_variants_gives_each_variant_its_sheet_and_key() {
    let dir = scratch("sheet");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let sheet = root.join("problems/variants/tutorial-sheet.toml");
    let write = |out: &Path| {
        let r = mdof(&[
            "sheet",
            sheet.to_str().unwrap(),
            "-o",
            out.join("tut").to_str().unwrap(),
            "--no-pdf",
        ]);
        assert_eq!(r.status, 0, "{}", r.stderr);
        r
    };
    let (a, b) = (dir.join("a"), dir.join("b"));
    let run = write(&a);
    write(&b);
    assert_eq!(tree(&a), tree(&b), "the same seed gives the same files");
    for id in ["01", "02", "03", "04"] {
        for suffix in ["", "-questions"] {
            for ext in ["md", "tex"] {
                let name = format!("tut-variant-{id}{suffix}.{ext}");
                assert!(a.join(&name).is_file(), "{name} missing:\n{}", run.stdout);
            }
        }
    }
    assert!(!a.join("tut-variant-05.md").exists() && !a.join("tut.md").exists());
    // problem 1 of the sheet (k = 0) is what `mdof variants --seed 11` chooses
    let single = dir.join("single");
    variants(
        &root.join("problems/variants/two-mass-chain.toml"),
        4,
        11,
        &single,
    );
    let (head, rows) = csv(&single);
    let table = std::fs::read_to_string(a.join("tut-variants.csv")).unwrap();
    let lines: Vec<&str> = table.lines().collect();
    let expected_head: Vec<String> = std::iter::once("variant".to_string())
        .chain(head[1..].iter().map(|h| format!("P1 {h}")))
        .collect();
    assert_eq!(lines[0], expected_head.join(","));
    assert_eq!(lines.len(), 5);
    for (line, row) in lines[1..].iter().zip(&rows) {
        assert_eq!(*line, row.join(","));
    }
    // each variant's key states its own values: variant 01 has m1 = 3 kg, k2 = 100 N/m
    assert_eq!(rows[0][1..5], ["3", "1", "400", "100"]);
    let questions = std::fs::read_to_string(a.join("tut-variant-01-questions.md")).unwrap();
    assert!(questions.starts_with(
        "# Tutorial 3: two-degree-of-freedom systems (variant 01)\n\n*Vibrations*\n\n## Problem 1: Two-mass chain (variant 01)"
    ));
    assert!(
        questions.contains("| $m_{1}$ | $3\\ \\mathrm{kg}$ |"),
        "{questions}"
    );
    assert!(questions.contains("| $k_{2}$ | $100\\ \\mathrm{N/m}$ |"));
    assert!(questions.contains("## Problem 2: Three sledges"));
    let key = std::fs::read_to_string(a.join("tut-variant-01.md")).unwrap();
    let single_key = std::fs::read_to_string(single.join("variant-01.md")).unwrap();
    let factored = "\\left(3 \\lambda - 200\\right) \\left(\\lambda - 200\\right) &= 0";
    assert!(
        key.contains(factored) && single_key.contains(factored),
        "{key}"
    );

    // refusals, at the key
    let bad = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let r = mdof(&[
            "sheet",
            path.to_str().unwrap(),
            "-o",
            dir.join("bad/x").to_str().unwrap(),
            "--no-pdf",
        ]);
        assert_eq!(r.status, 2, "{name}: {}", r.stderr);
        assert!(!dir.join("bad").exists(), "{name} wrote something");
        r.stderr
    };
    let chain = root.join("problems/variants/two-mass-chain.toml");
    let sledges = root.join("problems/three-sledges.toml");
    let sheet_with = |problems: &[&Path], rest: &str| {
        let list: Vec<String> = problems
            .iter()
            .map(|p| format!("{:?}", p.to_str().unwrap()))
            .collect();
        format!("title = \"T\"\nproblems = [{}]\n{rest}\n", list.join(", "))
    };
    let e = bad("none.toml", &sheet_with(&[&sledges], "variants = 3"));
    assert!(
        e.contains("no problem of this sheet has a [variants] section"),
        "{e}"
    );
    assert!(e.contains("none.toml:3:12"), "{e}");
    let e = bad(
        "many.toml",
        &sheet_with(&[&chain], "variants = 400\nseed = 2"),
    );
    assert!(
        e.contains("problem 1 (`") && e.contains("cannot give 400 variants"),
        "{e}"
    );
    let e = bad("zero.toml", &sheet_with(&[&chain], "variants = 0"));
    assert!(
        e.contains("`variants` must be a whole number from 1 to 500"),
        "{e}"
    );
    let e = bad("text.toml", &sheet_with(&[&chain], "variants = \"30\""));
    assert!(e.contains("`variants` must be a whole number"), "{e}");
    let e = bad("seed.toml", &sheet_with(&[&chain], "seed = 4"));
    assert!(
        e.contains("`seed` without `variants`") && e.contains("seed.toml:3:8"),
        "{e}"
    );
    let e = bad(
        "negative.toml",
        &sheet_with(&[&chain], "variants = 2\nseed = -1"),
    );
    assert!(e.contains("`seed` must be a whole number from 0"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn variants_never_overwrite_or_remove_their_input_or_each_other() {
    let dir = scratch("no-overwrite");
    let first = dir.join("first");
    variants(Path::new(LIBRARY), 3, 1, &first);
    let written = variant_files(&first);
    // a variant given as the problem, its own folder the output: nothing is removed
    let inside = dir.join("inside");
    std::fs::create_dir_all(&inside).unwrap();
    let input = inside.join("variant-09.toml");
    std::fs::copy(first.join(&written[0]), &input).unwrap();
    let before = tree(&inside);
    let r = mdof(&[
        "variants",
        input.to_str().unwrap(),
        "--count",
        "2",
        "-o",
        inside.to_str().unwrap(),
        "--no-pdf",
    ]);
    assert_eq!(r.status, 2, "{}", r.stderr);
    assert!(r.stderr.contains("holds the problem given"), "{}", r.stderr);
    assert_eq!(tree(&inside), before, "the folder is as it was");
    // the quiz onto one of the variant files: refused before anything is written
    let again = dir.join("again");
    let quiz = again.join(&written[0]);
    let r = mdof(&[
        "variants",
        LIBRARY,
        "--count",
        "3",
        "--seed",
        "1",
        "-o",
        again.to_str().unwrap(),
        "--moodle",
        quiz.to_str().unwrap(),
        "--no-pdf",
    ]);
    assert_eq!(r.status, 2, "{}", r.stderr);
    assert!(
        r.stderr
            .contains("would be written twice, as a variant's problem file and as --moodle"),
        "{}",
        r.stderr
    );
    assert!(
        !again.exists() || tree(&again).is_empty(),
        "nothing written"
    );
}

/// A bounce-pitch model whose variants include the uncoupled case k_f a = k_r b.
const BOUNCE_PITCH: &str = r#"title = "Bounce and pitch"
description = """
A car body of mass m and pitch inertia J rests on a front spring k_f = {{k_f}} at a = {{a}}
ahead of the centre of mass and a rear spring k_r = {{k_r}} at b = {{b}} behind it
(with $\\frac{k_f a}{k_r b}$ untouched)."""
coordinates = ["y", "theta"]
[parameters]
m = { value = "1000 kg" }
J = { value = "1000 kg m^2" }
k_f = { value = "30 kN/m" }
k_r = { value = "20 kN/m" }
a = { value = "1 m" }
b = { value = "1.5 m" }
[energies]
kinetic = "1/2*m*y'^2 + 1/2*J*theta'^2"
potential = "1/2*k_f*(y - a*theta)^2 + 1/2*k_r*(y + b*theta)^2"
[variants]
k_f = ["20 kN/m", "30 kN/m"]
a = ["1 m", "1.5 m"]
answers = ["natural_frequencies", "mode_shapes"]
"#;

fn rows_of(text: &str, name: &str, count: usize) -> (Vec<String>, Vec<Vec<String>>, Run) {
    let dir = scratch(name);
    let file = dir.join("p.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.join("out");
    let run = variants(&file, count, 3, &out);
    let (head, rows) = csv(&out);
    (head, rows, run)
}

/// `{{name}}` placeholders are filled with each variant's values as written (TeX's braces
/// untouched), so a variant's question states the values its answers use (issue 23).
#[test]
fn placeholders_fill_each_variants_description() {
    let dir = scratch("placeholders");
    let file = dir.join("p.toml");
    std::fs::write(&file, BOUNCE_PITCH).unwrap();
    let out = dir.join("out");
    variants(&file, 4, 3, &out);
    let (head, rows) = csv(&out);
    let col = |n: &str| head.iter().position(|h| h.starts_with(n)).unwrap();
    for row in rows {
        let id = &row[0];
        let md = std::fs::read_to_string(out.join(format!("variant-{id}-questions.md"))).unwrap();
        let k_f = format!(
            "k_f = {} kN/m",
            row[col("k_f")].parse::<f64>().unwrap() / 1000.0
        );
        let a = format!("a = {} m", row[col("a ")]);
        assert!(md.contains(&k_f) && md.contains(&a), "{k_f}, {a}: {md}");
        assert!(
            md.contains("k_r = 20 kN/m") && md.contains("frac{k_f a}{k_r b}"),
            "{md}"
        );
        assert!(!md.contains("{{"), "{md}");
    }
}

/// A description that writes a varied parameter's value literally is refused: its
/// variants would contradict their own question.
#[test]
fn a_literal_varied_value_in_the_description_is_refused() {
    let text = BOUNCE_PITCH.replace("k_f = {{k_f}}", "k_f = 30 kN/m");
    let dir = scratch("literal");
    let file = dir.join("p.toml");
    std::fs::write(&file, text).unwrap();
    let r = mdof(&["solve", file.to_str().unwrap()]);
    assert_eq!(r.status, 2);
    assert!(
        r.stderr
            .contains("writes `30 kN/m`, the value of `k_f`, literally")
            && r.stderr.contains("key `description`")
            && r.stderr.contains("write {{k_f}} instead"),
        "{}",
        r.stderr
    );
}

/// `exclude` and `coupled = true` skip the uncoupled variants (k_f a = k_r b: K diagonal);
/// without them one of the four is uncoupled.
#[test]
fn exclude_and_coupled_skip_degenerate_variants() {
    // k_f a = k_r b = 30 kN at (30 kN/m, 1 m) and at (20 kN/m, 1.5 m)
    let uncoupled = |rows: &[Vec<String>], head: &[String]| {
        let col = |n: &str| head.iter().position(|h| h.starts_with(n)).unwrap();
        rows.iter()
            .filter(|r| {
                let (k, a): (f64, f64) = (
                    r[col("k_f")].parse().unwrap(),
                    r[col("a ")].parse().unwrap(),
                );
                k * a == 30000.0
            })
            .count()
    };
    let (head, rows, _) = rows_of(BOUNCE_PITCH, "all", 4);
    assert_eq!((rows.len(), uncoupled(&rows, &head)), (4, 2));
    for (name, option) in [
        ("exclude", "exclude = [\"k_f*a == k_r*b\"]\n"),
        ("coupled", "coupled = true\n"),
    ] {
        let text = BOUNCE_PITCH.replace("[variants]\n", &format!("[variants]\n{option}"));
        let dir = scratch(name);
        let file = dir.join("p.toml");
        std::fs::write(&file, &text).unwrap();
        let out = dir.join("out");
        let r = mdof(&[
            "variants",
            file.to_str().unwrap(),
            "--count",
            "4",
            "-o",
            out.to_str().unwrap(),
            "--no-pdf",
        ]);
        let (head, rows) = csv(&out);
        assert_eq!((rows.len(), uncoupled(&rows, &head)), (2, 0), "{name}");
        let said = format!("{}{}", r.stdout, r.stderr);
        assert!(
            said.contains("chose 2 of 4")
                && said.contains("(2 excluded by `exclude` or `coupled`)"),
            "{said}"
        );
    }
}

/// The quiz states the normalisation its mode-shape answers follow: the component of
/// largest magnitude is 1 or -1, the first non-zero component positive.
#[test]
fn the_quiz_states_its_normalisation() {
    let dir = scratch("quiz-normalisation");
    let file = dir.join("p.toml");
    std::fs::write(&file, BOUNCE_PITCH).unwrap();
    let out = dir.join("out");
    variants(&file, 2, 3, &out);
    let xml = std::fs::read_to_string(out.join("quiz.xml")).unwrap();
    assert!(
        xml.contains("largest magnitude is 1 or -1 and its first non-zero component is positive"),
        "{xml}"
    );
}
