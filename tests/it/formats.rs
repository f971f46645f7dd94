//! Format parity: every library problem and the regression problems of tests/problems in
//! every format — text, Markdown, LaTeX, JSON — carry the same content; no placeholder, no
//! heading over nothing, no table with only a header; and each defect the restructuring
//! fixed stays fixed.

use mdof::{analyse, render, Analysis, Problem};
use mdof_report::block::Block;
use mdof_report::document;
use mdof_report::keys::key;
use mdof_report::steps::Context;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn files(dir: &Path) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    out.sort();
    out
}

fn all_problems() -> Vec<PathBuf> {
    let mut v = files(&root().join("problems"));
    v.extend(files(&root().join("tests/problems")));
    v
}

fn load(path: &Path) -> Analysis {
    analyse(Problem::from_path(path).unwrap_or_else(|d| panic!("{d}")))
        .unwrap_or_else(|d| panic!("{d}"))
}

fn regression(name: &str) -> Analysis {
    load(&root().join(format!("tests/problems/{name}.toml")))
}

fn library(name: &str) -> Analysis {
    load(&root().join(format!("problems/{name}.toml")))
}

struct Formats {
    blocks: Vec<Block>,
    text: String,
    markdown: String,
    latex: String,
    json: Value,
}

fn formats(a: &Analysis) -> Formats {
    let cx = Context::default();
    Formats {
        blocks: document::build(a, &cx).blocks(true, &cx),
        text: render::text(a, 6),
        markdown: render::markdown(a, 4),
        latex: render::latex(a, 4),
        json: serde_json::from_str(&render::json(a)).expect("the JSON parses"),
    }
}

fn strings(v: &Value) -> Vec<String> {
    match v {
        Value::String(s) => vec![s.clone()],
        Value::Array(items) => items.iter().flat_map(strings).collect(),
        _ => Vec::new(),
    }
}

fn squeeze(s: &str) -> String {
    s.split(' ')
        .filter(|w| !w.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

/// The exact strings of the JSON that the text must show as they are (those a
/// `long_form` note sends to the JSON only excepted).
fn exact_strings(json: &Value) -> Vec<String> {
    let long: Vec<&str> = json["notes"]
        .as_array()
        .into_iter()
        .flatten()
        .filter(|n| n["code"] == "long_form")
        .filter_map(|n| n["path"].as_str())
        .collect();
    let mut out = Vec::new();
    let mut take = |path: &str, v: &Value| {
        if !long.contains(&path) {
            out.extend(strings(v));
        }
    };
    for e in json["eigenvalues"].as_array().into_iter().flatten() {
        take("eigenvalues.exact", &e["exact"]);
    }
    for f in json["natural_frequencies"].as_array().into_iter().flatten() {
        take("natural_frequencies.exact", &f["exact"]);
    }
    for key in [
        "modal_mass_exact",
        "modal_stiffness_exact",
        "equations_of_motion",
        "modal_equations",
    ] {
        take(key, &json[key]);
    }
    take("mode_shapes.exact", &json["mode_shapes"]["exact"]);
    out
}

/// What the text names under `where`: a long factor the JSON writes out in full.
fn named_factors(text: &str) -> Vec<String> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        if l.trim() != "where" {
            continue;
        }
        for def in lines[i + 1..]
            .iter()
            .skip_while(|d| d.trim().is_empty())
            .take_while(|d| !d.trim().is_empty())
        {
            let Some((_, rhs)) = def.split_once(" = ") else {
                break;
            };
            out.push(squeeze(rhs));
        }
    }
    out
}

#[test]
fn every_format_carries_the_same_content() {
    for path in all_problems() {
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let a = load(&path);
        let f = formats(&a);
        // headings stand over something: the next block is content or a deeper heading
        for (i, b) in f.blocks.iter().enumerate() {
            if let Block::Heading(level, title) = b {
                match f.blocks.get(i + 1) {
                    None => panic!("{name}: heading `{title}` at the end"),
                    Some(Block::Heading(next, t)) if next <= level => {
                        panic!("{name}: heading `{title}` stands over nothing (then `{t}`)")
                    }
                    _ => {}
                }
                assert!(
                    f.text.contains(title.as_str()),
                    "{name}: `{title}` not in the text"
                );
                assert!(
                    f.markdown.contains(title.as_str()),
                    "{name}: `{title}` not in Markdown"
                );
            }
            if let Block::Table(t) = b {
                assert!(!t.rows.is_empty(), "{name}: a table with only a header");
            }
        }
        for out in [&f.text, &f.markdown, &f.latex] {
            for placeholder in ["\\approx ?", "= ?", "~ ?", "(?)"] {
                assert!(
                    !out.contains(placeholder),
                    "{name}: placeholder `{placeholder}`"
                );
            }
        }
        // alignment pads between a left-hand side and its `=`; the strings are otherwise the same
        let squeezed = squeeze(&f.text);
        let named = named_factors(&f.text);
        let abridged = f.json["notes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n["code"] == "abridged");
        for s in exact_strings(&f.json).into_iter().filter(|_| !abridged) {
            let s2 = squeeze(&s);
            assert!(
                squeezed.contains(&s2) || named.iter().any(|r| s2.contains(r.as_str())),
                "{name}: the text lacks `{s}` from the JSON"
            );
        }
        let notes = f.json["notes"].as_array().expect("notes");
        // the notes of the JSON alone (`shown` false) explain keys the keys have no place for
        for n in notes.iter().filter(|n| n["shown"] == true) {
            let message = n["message"].as_str().unwrap();
            assert!(
                f.text.contains(message),
                "{name}: note missing from the text"
            );
            assert!(
                f.markdown.contains(message),
                "{name}: note missing from Markdown"
            );
            assert!(!n["code"].as_str().unwrap().is_empty());
        }
        assert_eq!(
            f.latex.matches("\\begin{").count(),
            f.latex.matches("\\end{").count(),
            "{name}: unbalanced environments"
        );
        let balance = f.latex.chars().fold(0i64, |b, c| match c {
            '{' => b + 1,
            '}' => b - 1,
            _ => b,
        }) - f.latex.matches("\\{").count() as i64
            + f.latex.matches("\\}").count() as i64;
        assert_eq!(balance, 0, "{name}: unbalanced braces");
    }
}

/// The scale factors of the displays pdflatex shrank to the line (`\fitdisplay` logs each).
fn shrunk(log: &str) -> Vec<f64> {
    let pt = |s: &str| s.trim_end_matches("pt").parse::<f64>().unwrap();
    log.lines()
        .filter_map(|l| l.strip_prefix("mdof-shrunk "))
        .map(|rest| {
            let (natural, line) = rest.split_once(" to ").unwrap();
            pt(line.trim()) / pt(natural.trim())
        })
        .collect()
}

#[test]
fn every_key_compiles_with_pdflatex_and_no_display_is_shrunk_much() {
    if std::process::Command::new("pdflatex")
        .arg("--version")
        .output()
        .is_err()
    {
        assert!(
            std::env::var_os("CI").is_none(),
            "pdflatex is missing: .ci/run installs it"
        );
        eprintln!("pdflatex is not installed: the keys are compiled by .ci/run");
        return;
    }
    let dir = std::env::temp_dir().join(format!("mdof-formats-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for path in all_problems() {
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let tex = dir.join(format!("{name}.tex"));
        std::fs::write(&tex, render::latex(&load(&path), 4)).unwrap();
        let out = std::process::Command::new("pdflatex")
            .current_dir(&dir)
            .args(["-interaction=nonstopmode", "-halt-on-error"])
            .arg(&tex)
            .output()
            .unwrap();
        let log = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{name}: pdflatex failed:\n{log}");
        assert!(!log.contains("Overfull"), "{name}: an overfull box");
        for scale in shrunk(&std::fs::read_to_string(dir.join(format!("{name}.log"))).unwrap()) {
            assert!(
                scale >= 0.7,
                "{name}: a display shrunk to {scale:.2} of its size"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn exact_modal_masses_reach_the_text_and_the_json() {
    let a = library("rotor-in-bearings");
    let f = formats(&a);
    assert!(f.text.contains("diag(4*I, 2*I, 4*I)"), "{}", f.text);
    assert_eq!(strings(&f.json["modal_mass_exact"]), ["4*I", "2*I", "4*I"]);
    assert_eq!(
        strings(&f.json["modal_stiffness_exact"]),
        ["0", "2*k", "8*k"]
    );
    assert_eq!(strings(&f.json["modal_forces"]["exact"]), ["0", "0", "0"]);
}

#[test]
fn numeric_modes_carry_the_modal_forces() {
    let f = formats(&regression("chain-with-force"));
    let equations = strings(&f.json["modal_equations"]);
    assert_eq!(equations.len(), 3);
    for e in &equations {
        let rhs = e.split(" = ").nth(1).unwrap();
        // F has no value: it stays, with its coefficient, never `1*F`
        assert!(
            (rhs.ends_with("*F") || rhs == "F") && !rhs.starts_with("1*"),
            "{e}"
        );
    }
    // a component of 1 is no coefficient: `= F`, not `= 1*F`
    assert!(
        equations.iter().any(|e| e.ends_with(" = F")),
        "{equations:?}"
    );
    assert!(f.markdown.contains(" F"), "{}", f.markdown);
    let values = strings(&f.json["modal_forces"]["values"]);
    assert_eq!(values.len(), 3);
    assert!(f.json["modal_forces"]["exact"].is_null());
}

#[test]
fn exact_iterations_in_the_parameters_are_shown_everywhere() {
    let a = regression("symbolic-rotor-iteration");
    let f = formats(&a);
    let run = &f.json["matrix_iteration"]["runs"][0];
    let iterations = run["iterations"].as_array().unwrap();
    assert_eq!(iterations.len(), 3);
    assert_eq!(
        strings(&iterations[0]["product"]),
        ["5*I/k", "9*I/k", "11*I/k"]
    );
    assert!(iterations[2]["vector_value"].is_null());
    assert_eq!(run["omega_squared_exact"], "15*k/(143*I)");
    assert!(f.json["matrix_iteration"]["tolerance"].is_null());
    assert!(f.markdown.contains("u_{2}"), "{}", f.markdown);
    assert!(f.text.contains("omega^2 ~ 15*k/(143*I)"), "{}", f.text);
}

#[test]
fn the_sweep_used_for_a_higher_mode_is_shown() {
    let f = formats(&regression("iteration-two-modes"));
    let sweep = &f.json["matrix_iteration"]["runs"][1]["sweeping_matrix_values"];
    let rows = sweep.as_array().expect("a numeric sweep");
    let identity = rows.iter().enumerate().all(|(i, r)| {
        r.as_array()
            .unwrap()
            .iter()
            .enumerate()
            .all(|(j, x)| (x.as_f64().unwrap() - f64::from(u8::from(i == j))).abs() < 1e-12)
    });
    assert!(
        !identity,
        "the second mode's sweep is not the identity: {sweep}"
    );
    assert!(f.text.contains("[S] ="), "{}", f.text);
}

#[test]
fn symbolic_problems_say_what_needs_values() {
    let a = regression("symbolic-chain");
    let f = formats(&a);
    assert!(f.text.contains("Operating speed"));
    assert!(f.latex.contains("Operating speed"));
    assert!(f.json["operating_speed"]["safe"].is_null());
    assert_eq!(f.json["operating_speed"]["hz_exact"], "25");
    let paths: Vec<&str> = f.json["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n["path"].as_str().unwrap())
        .collect();
    assert!(paths.contains(&"operating_speed.safe"), "{paths:?}");
    // no value for the whole document: the note's path is empty
    assert!(paths.contains(&""), "{paths:?}");
    assert!(f.json["self_check"]["exact_modes_verified"].is_null());
    assert!(!f.text.contains("exact mode shapes satisfy"));
}

#[test]
fn a_damper_without_a_value_keeps_the_exact_values() {
    let f = formats(&regression("damper-without-value"));
    let values: Vec<String> = f.json["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            e["exact_value"]
                .as_str()
                .expect("exact at the values")
                .to_string()
        })
        .collect();
    assert_eq!(values, ["100", "300"]);
}

#[test]
fn markdown_on_standard_output_links_no_figures() {
    let a = library("clamped-rotor-three-discs");
    let md = render::markdown(&a, 4);
    assert!(!md.contains("!["), "no figure links without files");
    assert!(md.contains("-o FILE.md"));
    let doc = document::build(&a, &Context::default());
    let written = key::problem_markdown(&doc, Some("rotor-figures"), 4);
    assert!(written.text.contains("rotor-figures/figure-modes.svg"));
    assert_eq!(written.figures.len(), 2);
}

#[test]
fn mode_shapes_with_surds_are_drawn() {
    let a = regression("symbolic-rotor-iteration");
    let doc = document::build(&a, &Context::default());
    let written = key::problem_markdown(&doc, Some("f"), 4);
    assert!(
        written.figures.iter().any(|(n, _)| n.ends_with("-modes")),
        "{:?}",
        written.figures.iter().map(|f| &f.0).collect::<Vec<_>>()
    );
}

#[test]
fn a_beam_question_states_the_beam() {
    let a = library("cantilever-beam");
    let doc = document::build(&a, &Context::default());
    let text = mdof_report::render::text::Text { digits: 4 }.render(&doc.question);
    assert!(
        text.contains("Given. A cantilever beam of length L and bending stiffness EI, whose own mass m is lumped at 2 stations"),
        "{text}"
    );
    let a = library("floor-beam-iteration");
    let doc = document::build(&a, &Context::default());
    let text = mdof_report::render::text::Text { digits: 4 }.render(&doc.question);
    assert!(text.contains("point mass"), "{text}");
}

#[test]
fn the_frequency_equation_at_the_values_is_shown() {
    let f = formats(&library("clamped-rotor-three-discs"));
    let at = &f.json["characteristic_polynomial"]["at_values"];
    assert_eq!(
        at["factored"],
        "-(19*lambda - 800000*pi)*(361*lambda^2 - 38000000*pi*lambda + 160000000000*pi^2)/250000"
    );
    assert!(
        f.text.contains("(19*lambda - 800000*pi)*(361*lambda^2"),
        "{}",
        f.text
    );
}

#[test]
fn iteration_on_a_free_system_finds_the_first_elastic_mode() {
    let f = formats(&regression("free-rotor-iteration"));
    let it = &f.json["matrix_iteration"];
    let run = &it["runs"][0];
    assert_eq!(run["mode"], 2, "the rigid-body mode is swept out");
    assert_eq!(run["omega_squared_exact"], "1");
    assert!(f.text.contains("rigid-body mode (1, 1, 1)"), "{}", f.text);
    // towards the highest mode the default start is not M-orthogonal to it
    let text = std::fs::read_to_string(root().join("tests/problems/free-rotor-iteration.toml"))
        .unwrap()
        .replace("iterations = 2", "iterations = 3\nhighest = true");
    let a = analyse(text.parse::<Problem>().unwrap()).unwrap();
    let v: Value = serde_json::from_str(&render::json(&a)).unwrap();
    assert_eq!(v["matrix_iteration"]["runs"][0]["mode"], 3);
    assert_eq!(v["matrix_iteration"]["runs"][0]["omega_squared_exact"], "3");
}

/// A chain of `n` masses given by its matrices.
fn chain_problem(n: usize) -> Problem {
    let rows = |f: &dyn Fn(usize, usize) -> i64| {
        (0..n)
            .map(|i| {
                let r: Vec<String> = (0..n).map(|j| f(i, j).to_string()).collect();
                format!("[{}]", r.join(", "))
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mass = rows(&|i, j| if i == j { 1 + (i % 3) as i64 } else { 0 });
    let stiffness = rows(&|i, j| match i.abs_diff(j) {
        0 if i + 1 == n => 1,
        0 => 2,
        1 => -1,
        _ => 0,
    });
    format!("title = \"A long chain\"\n[matrices]\nmass = [{mass}]\nstiffness = [{stiffness}]\n")
        .parse()
        .unwrap()
}

#[test]
fn a_large_problem_is_shown_abridged_and_whole_in_the_json() {
    let a = analyse(chain_problem(120)).unwrap();
    let f = formats(&a);
    let mut in_figure = false;
    let latex_prose: String = f
        .latex
        .lines()
        .filter(|l| {
            in_figure = (in_figure || l.contains("\\begin{tikzpicture}"))
                && !l.contains("\\end{tikzpicture}");
            !in_figure
        })
        .collect::<Vec<_>>()
        .join("\n");
    for (name, s) in [
        ("text", &f.text),
        ("markdown", &f.markdown),
        ("latex", &latex_prose),
    ] {
        assert!(s.len() < 40_000, "{name}: {} bytes", s.len());
        assert!(
            s.contains("abridged"),
            "{name}: no note that it is abridged"
        );
        let longest = s.lines().map(|l| l.chars().count()).max().unwrap();
        assert!(longest < 2_000, "{name}: a line of {longest} characters");
    }
    assert!(f.text.contains("x1, x2, x3, x4, x5, x6, …, x119, x120."));
    assert!(f.text.contains("The first 3 modes are worked below"));
    assert_eq!(f.json["natural_frequencies"].as_array().unwrap().len(), 120);
    assert_eq!(
        f.json["mode_shapes"]["modes"][119]
            .as_array()
            .unwrap()
            .len(),
        120
    );
}

#[test]
fn products_of_two_angles_are_contracted_in_the_derivation() {
    let f = formats(&library("double-pendulum"));
    assert!(f.text.contains(
        "2*L^2*m*theta1'' + L^2*m*cos(theta1 - theta2)*theta2'' + L^2*m*sin(theta1 - theta2)*theta2'^2 + 2*L*g*m*sin(theta1) = 0"
    ));
    assert!(!f.text.contains("cos(theta1)*cos(theta2)"));
    assert_eq!(
        f.json["lagrange"][1]["dT_dqdot"],
        "L^2*m*cos(theta1 - theta2)*theta1' + L^2*m*theta2'"
    );
}

#[test]
fn a_formula_too_wide_names_its_long_factors() {
    let f = formats(&library("two-masses-three-springs"));
    assert!(f.text.contains(
        "omega_1^2 = (k1*m2 + k2*m1 + k2*m2 + k3*m1 - sqrt(Delta))/(2*m1*m2) = 125*(9 - sqrt(17))"
    ));
    assert!(f
        .text
        .contains("Delta = k1^2*m2^2 - 2*k1*k2*m1*m2 + 2*k1*k2*m2^2"));
    assert!(f.latex.contains("\\sqrt{\\Delta}"));
    // the JSON keeps the whole expression
    assert!(f.json["eigenvalues"][0]["exact"]
        .as_str()
        .unwrap()
        .contains("sqrt(k1^2*m2^2"));
}

fn question_text(a: &Analysis) -> String {
    let cx = Context::default();
    let doc = document::build(a, &cx);
    mdof_report::render::text::Text { digits: 4 }.render(&doc.blocks(false, &cx))
}

#[test]
fn a_question_states_the_energies_only_when_asked() {
    let path = root().join("problems/double-pendulum.toml");
    let a = load(&path);
    let question = question_text(&a);
    assert!(!question.contains("kinetic energy T"), "{question}");
    // the key derives from them: they open the solution
    let f = formats(&a);
    let solution = f.text.split("Solution\n").nth(1).unwrap();
    assert!(solution.contains("The kinetic energy T and the potential energy U are"));
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("coordinates =", "show = [\"energies\"]\ncoordinates =");
    let shown = analyse(text.parse::<Problem>().unwrap()).unwrap();
    assert!(question_text(&shown).contains("The kinetic energy T and the potential energy U are"));
}

#[test]
fn a_description_is_markdown_in_every_format() {
    let f = formats(&regression("markdown-description"));
    assert!(f.latex.contains("A block of mass \\emph{m} slides"));
    assert!(f.latex.contains("\\textbf{L = 0.5 m}"));
    assert!(f.latex.contains("at the angle $\\theta$ from"));
    assert!(f
        .latex
        .contains("\\begin{enumerate}\n\\item the equations of motion"));
    assert!(f.latex.contains("\\texttt{theta}"));
    assert!(f.markdown.contains("A block of mass *m* slides"));
    assert!(f
        .markdown
        .contains("1. the equations of motion for small $\\theta$;"));
    assert!(f.text.contains("at the angle theta from the vertical"));
    assert!(f
        .text
        .contains("  2. the natural frequencies and the mode shapes."));
}
