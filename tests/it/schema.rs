//! The JSON contract: the committed schema is the one the output types generate, and the
//! JSON of every library and regression problem validates against it.
//! `UPDATE_GOLDEN=1 cargo test --test it schema::` rewrites
//! `schema/solution.schema.json`.

use mdof::{analyse, render, Problem};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn problems() -> Vec<PathBuf> {
    let mut out = Vec::new();
    for dir in ["problems", "tests/problems"] {
        for e in std::fs::read_dir(root().join(dir)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "toml") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

fn committed(path: &Path, generated: &str) -> String {
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(path, generated).unwrap();
    }
    std::fs::read_to_string(path).unwrap()
}

#[test]
fn the_committed_schema_is_the_generated_one() {
    let generated = mdof_report::json::schema();
    let path = root().join("schema/solution.schema.json");
    assert_eq!(
        committed(&path, &generated),
        generated,
        "schema/solution.schema.json is stale: run UPDATE_GOLDEN=1 cargo test --test it schema::"
    );
    let v: Value = serde_json::from_str(&generated).unwrap();
    assert_eq!(v["$schema"], "https://json-schema.org/draft/2020-12/schema");
    assert_eq!(v["properties"]["schema"]["const"], "mdof.solution/2");
}

#[test]
fn every_solution_validates_and_has_every_key() {
    let schema: Value = serde_json::from_str(&mdof_report::json::schema()).unwrap();
    let validator = jsonschema::validator_for(&schema).expect("a valid schema");
    let keys: Vec<&String> = schema["properties"].as_object().unwrap().keys().collect();
    for path in problems() {
        let a = analyse(Problem::from_path(&path).unwrap()).unwrap();
        let v: Value = serde_json::from_str(&render::json(&a)).unwrap();
        let errors: Vec<String> = validator
            .iter_errors(&v)
            .map(|e| format!("{} at {}", e, e.instance_path()))
            .collect();
        assert!(
            errors.is_empty(),
            "{}: {}",
            path.display(),
            errors.join("\n")
        );
        for k in &keys {
            assert!(
                v.get(k.as_str()).is_some(),
                "{}: key `{k}` missing",
                path.display()
            );
        }
    }
}

/// `mdof solve --format json` builds no document (only its notes): the same bytes as the
/// JSON of the document that the other formats render.
#[test]
fn the_json_without_a_document_is_the_json_of_the_document() {
    use mdof_report::{document, steps::Context};
    for path in problems() {
        let a = analyse(Problem::from_path(&path).unwrap()).unwrap();
        let with = mdof_report::json::render(&a, &document::build(&a, &Context::default()));
        assert!(
            with == mdof_report::json::render_alone(&a),
            "{}: the JSON differs",
            path.display()
        );
    }
}

#[test]
fn the_schema_rejects_what_breaks_the_contract() {
    let schema: Value = serde_json::from_str(&mdof_report::json::schema()).unwrap();
    let validator = jsonschema::validator_for(&schema).unwrap();
    let a =
        analyse(Problem::from_path(root().join("problems/three-sledges.toml")).unwrap()).unwrap();
    let good: Value = serde_json::from_str(&render::json(&a)).unwrap();
    assert!(validator.is_valid(&good));
    let mut missing = good.clone();
    missing.as_object_mut().unwrap().remove("modal_mass_exact");
    assert!(!validator.is_valid(&missing), "a missing key is caught");
    let mut extra = good.clone();
    extra["natural_frequencies"][0]["omega"] = Value::from(1.0);
    assert!(!validator.is_valid(&extra), "an unknown key is caught");
    let mut wrong = good;
    wrong["schema"] = Value::from("mdof.solution/1");
    assert!(!validator.is_valid(&wrong), "another version is caught");
}

/// The nulls and empty lists of one document that no note explains, walked here
/// independently of the library: a note explains a path when its `path` is the path, a
/// parent of it, or empty (the whole document); the keys that are not quantities are the
/// library's `json::NOT_A_GAP`, each with its reason.
pub(crate) fn unexplained(v: &Value) -> Vec<String> {
    let notes: Vec<&str> = v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n["path"].as_str().unwrap())
        .collect();
    let explained = |p: &str| {
        notes
            .iter()
            .any(|n| n.is_empty() || *n == p || (p.starts_with(n) && p[n.len()..].starts_with('.')))
    };
    let mut out = Vec::new();
    gaps(v, &mut Vec::new(), &mut out);
    out.retain(|p| !mdof_report::json::not_a_gap(p) && !explained(p));
    out.sort();
    out.dedup();
    out
}

/// Every null and empty list of the document with its bare dotted path (list indices
/// dropped), outside `notes`.
fn gaps(v: &Value, path: &mut Vec<String>, out: &mut Vec<String>) {
    match v {
        Value::Null => out.push(path.join(".")),
        Value::Array(items) => {
            if items.is_empty() {
                out.push(path.join("."));
            }
            items.iter().for_each(|x| gaps(x, path, out));
        }
        Value::Object(map) => {
            for (k, x) in map {
                if path.is_empty() && k == "notes" {
                    continue;
                }
                path.push(k.clone());
                gaps(x, path, out);
                path.pop();
            }
        }
        _ => {}
    }
}

/// The problems the contract is checked on: the library's, the regression problems, the
/// contract's own (the situations that broke it) and the small model given by files.
fn contract_problems() -> Vec<PathBuf> {
    let mut out = problems();
    for e in std::fs::read_dir(root().join("tests/problems/contract")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "toml") {
            out.push(p);
        }
    }
    out.push(root().join("tests/problems/large/free.toml"));
    out.sort();
    out
}

#[test]
fn every_null_and_empty_list_has_a_note_at_its_path() {
    let mut failures = Vec::new();
    for path in contract_problems() {
        let a = analyse(Problem::from_path(&path).unwrap()).unwrap();
        let v: Value = serde_json::from_str(&render::json(&a)).unwrap();
        let missing = unexplained(&v);
        if !missing.is_empty() {
            failures.push(format!("{}: {}", path.display(), missing.join(", ")));
        }
    }
    assert!(
        failures.is_empty(),
        "nulls without a note:\n{}",
        failures.join("\n")
    );
}

#[test]
fn every_solution_reads_back_typed() {
    for path in contract_problems() {
        let a = analyse(Problem::from_path(&path).unwrap()).unwrap();
        let text = render::json(&a);
        let typed: mdof::json::Solution =
            serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let again = serde_json::to_string_pretty(&typed).unwrap() + "\n";
        assert!(
            again == text,
            "{}: not the same after reading back",
            path.display()
        );
        let direct = serde_json::to_string_pretty(&render::solution(&a)).unwrap() + "\n";
        assert_eq!(direct, text, "{}", path.display());
    }
}

#[test]
fn a_null_without_a_note_is_caught() {
    let a =
        analyse(Problem::from_path(root().join("problems/three-sledges.toml")).unwrap()).unwrap();
    let mut v: Value = serde_json::from_str(&render::json(&a)).unwrap();
    assert!(unexplained(&v).is_empty());
    v["modal_mass_exact"] = Value::Null;
    v["response"] = Value::Null;
    assert_eq!(unexplained(&v), ["modal_mass_exact"]);
    v["notes"] = serde_json::json!([{"code": "no_values", "path": "", "message": "."}]);
    assert!(unexplained(&v).is_empty());
}

/// Every property of every object of the schema, with its dotted place
/// (`$defs.PeakJson.rad_per_s`), and whether it has a description.
fn properties(v: &Value, place: &str, out: &mut Vec<(String, bool)>) {
    match v {
        Value::Object(map) => {
            if let Some(Value::Object(props)) = map.get("properties") {
                for (k, p) in props {
                    out.push((format!("{place}.{k}"), p.get("description").is_some()));
                }
            }
            for (k, x) in map {
                properties(x, &format!("{place}.{k}"), out);
            }
        }
        Value::Array(items) => items.iter().for_each(|x| properties(x, place, out)),
        _ => {}
    }
}

#[test]
fn every_schema_property_is_described() {
    let schema: Value = serde_json::from_str(&mdof_report::json::schema()).unwrap();
    let mut all = Vec::new();
    properties(&schema, "", &mut all);
    assert!(all.len() > 300, "{} properties", all.len());
    let bare: Vec<&String> = all.iter().filter(|(_, d)| !d).map(|(p, _)| p).collect();
    assert!(
        bare.is_empty(),
        "properties without a description: {bare:?}"
    );
}

#[test]
fn the_readme_key_tables_name_every_key_of_the_schema() {
    let schema: Value = serde_json::from_str(&mdof_report::json::schema()).unwrap();
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let start = readme
        .find("## JSON for auto-graders")
        .expect("the JSON section");
    let end = readme
        .find("## Checking students' answers")
        .expect("the next section");
    let section = &readme[start..end];
    let word = |k: &str| {
        section.match_indices(k).any(|(i, _)| {
            let before = section[..i].chars().next_back();
            let after = section[i + k.len()..].chars().next();
            let part = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
            !part(before) && !part(after)
        })
    };
    let mut all = Vec::new();
    properties(&schema, "", &mut all);
    let mut missing: Vec<String> = all
        .iter()
        .filter_map(|(p, _)| p.rsplit('.').next())
        .filter(|k| !word(k))
        .map(str::to_string)
        .collect();
    missing.sort();
    missing.dedup();
    assert!(
        missing.is_empty(),
        "README's JSON section does not name {missing:?}"
    );
    for top in schema["properties"].as_object().unwrap().keys() {
        assert!(
            section.contains(&format!("| `{top}`")) || section.contains(&format!(", `{top}`")),
            "README's key table has no row for `{top}`"
        );
    }
}

/// Every string under a key of the document whose name satisfies `pick`, with its path.
fn strings_under(
    v: &Value,
    pick: &dyn Fn(&str) -> bool,
    path: &str,
    out: &mut Vec<(String, Value)>,
) {
    match v {
        Value::Object(map) => {
            for (k, x) in map {
                let p = format!("{path}.{k}");
                if pick(k) {
                    leaves(x, &p, out);
                } else {
                    strings_under(x, pick, &p, out);
                }
            }
        }
        Value::Array(items) => items.iter().for_each(|x| strings_under(x, pick, path, out)),
        _ => {}
    }
}

/// The leaves (numbers, strings, objects of numbers) under a value, lists flattened.
fn leaves(v: &Value, path: &str, out: &mut Vec<(String, Value)>) {
    match v {
        Value::Array(items) => items.iter().for_each(|x| leaves(x, path, out)),
        Value::Null => {}
        x => out.push((path.to_string(), x.clone())),
    }
}

#[test]
fn exact_fields_are_the_printers_syntax_and_parse_back() {
    let exact = |k: &str| k == "exact" || k.ends_with("_exact") || k.ends_with("exact_value");
    let decimal = regex_free_decimal;
    for path in contract_problems() {
        let a = analyse(Problem::from_path(&path).unwrap()).unwrap();
        let v: Value = serde_json::from_str(&render::json(&a)).unwrap();
        let mut found = Vec::new();
        strings_under(&v, &exact, "", &mut found);
        for (at, x) in found {
            // an exact field holds strings (or, for the free response's modal amplitudes,
            // objects of strings)
            let texts: Vec<String> = match &x {
                Value::String(s) => vec![s.clone()],
                Value::Object(m) => m
                    .values()
                    .filter_map(|y| y.as_str().map(str::to_string))
                    .collect(),
                // `proportional_exact`: whether a test was exact
                Value::Bool(_) => Vec::new(),
                other => panic!("{}: {at} holds {other}", path.display()),
            };
            for s in texts {
                let shown: String = s.chars().take(200).collect();
                assert!(!s.contains("+ -"), "{}: {at} = {shown}", path.display());
                assert!(
                    !decimal(&s),
                    "{}: {at} = {shown} has a decimal",
                    path.display()
                );
                // the parser refuses input longer than MAX_LENGTH bytes (a limit of problem
                // files); the longest closed forms of the library are longer
                if s.len() <= mdof::algebra::parse::MAX_LENGTH {
                    assert!(
                        mdof::algebra::parse::parse(&s).is_ok(),
                        "{}: {at} = {shown} does not parse",
                        path.display()
                    );
                }
            }
        }
    }
}

/// A decimal point between digits (`0.5`), which an exact field never holds.
fn regex_free_decimal(s: &str) -> bool {
    let b = s.as_bytes();
    (1..b.len().saturating_sub(1))
        .any(|i| b[i] == b'.' && b[i - 1].is_ascii_digit() && b[i + 1].is_ascii_digit())
}

#[test]
fn values_are_numbers_or_name_no_valued_parameter() {
    // `at_values` is the frequency equation exactly at the values; `exact_at_values` and
    // `with_values` say whether a form is at the values
    let values = |k: &str| {
        k == "values"
            || (k.ends_with("_values")
                && !["at_values", "exact_at_values", "with_values"].contains(&k))
    };
    for path in contract_problems() {
        let a = analyse(Problem::from_path(&path).unwrap()).unwrap();
        let v: Value = serde_json::from_str(&render::json(&a)).unwrap();
        let valued: Vec<&str> = v["parameters"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|p| p["numeric"].is_number())
            .map(|p| p["name"].as_str().unwrap())
            .collect();
        let mut found = Vec::new();
        strings_under(&v, &values, "", &mut found);
        for (at, x) in found {
            match &x {
                Value::Number(_) => {}
                Value::Object(m) => assert!(
                    m.values().all(Value::is_number),
                    "{}: {at} = {x}",
                    path.display()
                ),
                Value::String(s) => {
                    let names: Vec<&str> = s
                        .split(|c: char| !(c.is_alphanumeric() || c == '_'))
                        .filter(|w| w.chars().next().is_some_and(char::is_alphabetic))
                        .collect();
                    let named: Vec<&&str> = names.iter().filter(|n| valued.contains(n)).collect();
                    assert!(
                        named.is_empty(),
                        "{}: {at} = {s} names {named:?}",
                        path.display()
                    );
                }
                other => panic!("{}: {at} holds {other}", path.display()),
            }
        }
    }
}
