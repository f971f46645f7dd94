//! `mdof check`: equivalent forms accepted, each diagnosed mistake caught and named, error
//! carried forward, invalid entries graded (never a crash), the JSON contract, the exit
//! statuses, batch marking, and property tests of rescaled equations and modes.

use mdof::Problem;
use mdof_analysis::Lumped as Analysis;
use mdof_check::answers::AnswerFile;
use mdof_check::{check, render, Report, Verdict};
use mdof_input::diagnostic::Source;
use proptest::prelude::*;
use std::path::PathBuf;
use std::sync::OnceLock;

/// The analysis of a problem with exact matrices (every problem these tests mark).
fn analyse(p: Problem) -> Result<Analysis, mdof_analysis::Error> {
    mdof::analyse(p).map(|a| *a.into_lumped().expect("a lumped model"))
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn analysis(name: &str) -> Analysis {
    analyse(Problem::from_path(root().join("problems").join(format!("{name}.toml"))).unwrap())
        .unwrap()
}

fn sledges() -> &'static Analysis {
    static A: OnceLock<Analysis> = OnceLock::new();
    A.get_or_init(|| analysis("three-sledges"))
}

fn answers(text: &str) -> AnswerFile {
    AnswerFile::parse(Source::new("answer.toml", text)).unwrap()
}

fn mark(a: &Analysis, text: &str) -> Report {
    check(a, &answers(&format!("[answers]\n{text}")), None)
}

/// The part given under the key `name`, else the part of that name.
fn part<'a>(r: &'a Report, name: &str) -> &'a mdof_check::PartReport {
    r.parts
        .iter()
        .find(|p| p.key.name() == name && p.verdict != Verdict::Missing)
        .or_else(|| r.parts.iter().find(|p| p.part.name() == name))
        .unwrap_or_else(|| panic!("no part {name}: {}", render::text(r)))
}

/// Diagnosis codes as the JSON writes them.
fn codes(d: &[mdof_check::Diagnosis]) -> Vec<&'static str> {
    d.iter().map(|x| x.code()).collect()
}

fn verdict(a: &Analysis, name: &str, text: &str) -> Verdict {
    part(&mark(a, text), name).verdict
}

fn diagnosis(a: &Analysis, name: &str, text: &str) -> Vec<&'static str> {
    codes(&part(&mark(a, text), name).diagnosis)
}

#[test]
fn the_example_answers_are_marked_as_they_say() {
    for (file, all_right) in [
        ("three-sledges-correct.toml", true),
        ("three-sledges-mistakes.toml", false),
        ("rotor-in-bearings-s017.toml", false),
    ] {
        let f = AnswerFile::load(&root().join("problems/answers").join(file).to_string_lossy())
            .unwrap();
        let problem = f.problem.as_ref().unwrap().0.clone();
        let a = analyse(Problem::from_path(root().join("problems/answers").join(problem)).unwrap())
            .unwrap();
        let r = check(&a, &f, None);
        assert_eq!(r.all_correct(), all_right, "{file}: {}", render::text(&r));
    }
}

#[test]
fn equivalent_forms_are_accepted() {
    let a = sledges();
    let cases = [
        ("mass_matrix", r#"mass_matrix = [["M*2", 0, 0], [0, "M", "0"], [0, 0, "4*M/2"]]"#),
        ("stiffness_matrix", r#"stiffness_matrix = [["k", "-k", 0], ["-k", "k + k", "-k"], [0, "-k", "k"]]"#),
        // numbers at the values (M = 1 kg, k = 1 N/m)
        ("stiffness_matrix", r#"stiffness_matrix = [[1, -1, 0], [-1, 2.0, -1], [0, -1, 1]]"#),
        ("equations_of_motion", r#"equations_of_motion = ["-k*x2 + k*x3 + 2*M*x3'' = 0", "x1'' = -k/(2*M)*(x1 - x2)", "M*x2'' - k*x1 + 2*k*x2 - k*x3 = 0"]"#),
        ("characteristic_polynomial", r#"characteristic_polynomial = "4*M^2*lambda^3 - 12*M*k*lambda^2 + 5*k^2*lambda = 0""#),
        ("characteristic_polynomial", r#"characteristic_polynomial = "omega^2*(2*M*omega^2 - k)*(2*M*omega^2 - 5*k) = 0""#),
        ("eigenvalues", r#"eigenvalues = ["k/(2*M)", "2.5*k/M", 0]"#),
        ("natural_frequencies", r#"natural_frequencies = ["sqrt(5*k/(2*M))", "0 Hz", "0.7071 rad/s"]"#),
        ("natural_frequencies", r#"natural_frequencies = ["0", "0.1125 Hz", "15.10 rpm"]"#),
        ("natural_frequencies", r#"natural_frequencies = ["omega1 = 0", "omega2 = sqrt(k/(2*M)) rad/s", "f3 = 0.2516 Hz"]"#),
        ("eigenvalues", r#"eigenvalues = ["lambda1 = 0", "lambda2 = k/(2*M)", "lambda3 = 5*k/(2*M)"]"#),
        ("mode_shapes", r#"mode_shapes = [[-1, 4, -1], [3, 3, 3], [0.5, 0, -0.5]]"#),
        ("modal_matrix", r#"modal_matrix = [[1, 1, 0.25], [1, 0, -1], [1, -1, 0.25]]"#),
        ("lagrange", "[answers.lagrange.x2]\ndT_dqdot = \"M*x2'\"\nd_dt_dT_dqdot = \"M*x2''\"\ndT_dq = 0\ndU_dq = \"k*(2*x2 - x1 - x3)\"\n[answers.lagrange.x1]\ndT_dqdot = \"2*M*x1'\"\nd_dt_dT_dqdot = \"2*x1''*M\"\ndU_dq = \"k*(x1 - x2)\"\n[answers.lagrange.x3]\ndT_dqdot = \"2*M*x3'\"\nd_dt_dT_dqdot = \"2*M*x3''\"\ndU_dq = \"-k*x2 + k*x3\""),
    ];
    for (name, text) in cases {
        let r = mark(a, text);
        assert_eq!(
            part(&r, name).verdict,
            Verdict::Correct,
            "{text}\n{}",
            render::text(&r)
        );
    }
}

#[test]
fn modal_masses_follow_the_students_own_scaling() {
    let a = sledges();
    let modes = "mode_shapes = [[2, 2, 2], [-1, 0, 1], [1, -4, 1]]\n";
    assert_eq!(
        verdict(
            a,
            "modal_mass",
            &format!("{modes}modal_mass = [\"20*M\", \"4*M\", \"20*M\"]")
        ),
        Verdict::Correct
    );
    assert_eq!(
        verdict(
            a,
            "modal_stiffness",
            &format!("{modes}modal_stiffness = [0, \"2*k\", \"50*k\"]")
        ),
        Verdict::Correct
    );
    // the modal mass of (1, 1, 1) given for the mode (2, 2, 2): another normalisation
    let r = mark(
        a,
        &format!("{modes}modal_mass = [\"5*M\", \"4*M\", \"20*M\"]"),
    );
    let p = part(&r, "modal_mass");
    assert_eq!(p.verdict, Verdict::Incorrect);
    assert_eq!(codes(&p.diagnosis), ["scale"]);
    assert_eq!(p.entries[0].expected.as_deref().unwrap(), "20*M");
}

#[test]
fn each_diagnosed_mistake_is_caught_and_named() {
    let a = sledges();
    // factor: the 2 of the end sledge's mass lost
    let r = mark(
        a,
        r#"mass_matrix = [["M", 0, 0], [0, "M", 0], [0, 0, "2*M"]]"#,
    );
    let p = part(&r, "mass_matrix");
    assert_eq!(p.verdict, Verdict::Incorrect);
    assert_eq!(p.marks, 1.0);
    let e = &p.entries[0];
    assert_eq!(
        (
            e.place.clone(),
            e.expected.as_deref().unwrap(),
            e.given.as_str()
        ),
        (mdof_check::Place::Entry { row: 1, col: 1 }, "2*M", "M")
    );
    assert_eq!(codes(&e.diagnosis), ["factor"]);
    assert!(
        p.feedback[0].contains("M11 = `2*M`: `2*M` from the mass 2*M moving with x1"),
        "{:?}",
        p.feedback
    );
    // sign of a coupling, both entries of the pair: one mistake
    let r = mark(
        a,
        r#"stiffness_matrix = [["k", "k", 0], ["k", "2*k", "-k"], [0, "-k", "k"]]"#,
    );
    let p = part(&r, "stiffness_matrix");
    assert_eq!(codes(&p.diagnosis), ["sign"]);
    assert_eq!(p.marks, 1.0);
    assert!(
        p.feedback[0].contains(
            "the sign of K12 is wrong: it comes from the spring k between x1 and x2 alone"
        ),
        "{:?}",
        p.feedback
    );
    // missing term: a spring left out of a diagonal entry
    let d = diagnosis(
        a,
        "stiffness_matrix",
        r#"stiffness_matrix = [["k", "-k", 0], ["-k", "k", "-k"], [0, "-k", "k"]]"#,
    );
    // 2k -> k: one of the two equal springs left out, not a factor of 1/2 (issue 21)
    assert_eq!(d, ["missing_term"]);
    let two = analysis("two-masses-three-springs");
    let r = mark(
        &two,
        r#"stiffness_matrix = [["k1", "-k2"], ["-k2", "k2 + k3"]]"#,
    );
    let p = part(&r, "stiffness_matrix");
    assert_eq!(codes(&p.diagnosis), ["missing_term"]);
    assert!(
        p.feedback[0].contains("k2") && p.feedback[0].contains("is missing from K11"),
        "{:?}",
        p.feedback
    );
    // not symmetric
    let d = diagnosis(
        &two,
        "stiffness_matrix",
        r#"stiffness_matrix = [["k1 + k2", "-k2"], ["k2", "k2 + k3"]]"#,
    );
    assert_eq!(d, ["sign", "not_symmetric"]);
    // Hz for rad/s, both ways
    let d = diagnosis(
        a,
        "natural_frequencies",
        r#"natural_frequencies = [0, "0.7071 Hz", "sqrt(5*k/(2*M))"]"#,
    );
    assert_eq!(d, ["hz_for_rad"]);
    let d = diagnosis(
        a,
        "natural_frequencies",
        r#"natural_frequencies = [0, "0.1125", "sqrt(5*k/(2*M))"]"#,
    );
    assert_eq!(d, ["hz_for_rad"]);
    // omega^2 given for omega, and omega for omega^2
    let d = diagnosis(
        a,
        "natural_frequencies",
        r#"natural_frequencies = [0, "k/(2*M)", "sqrt(5*k/(2*M))"]"#,
    );
    assert_eq!(d, ["omega_squared_for_omega"]);
    let d = diagnosis(
        a,
        "eigenvalues",
        r#"eigenvalues = [0, "sqrt(k/(2*M))", "5*k/(2*M)"]"#,
    );
    assert_eq!(d, ["omega_squared_for_omega"]);
    let d = diagnosis(
        a,
        "characteristic_polynomial",
        r#"characteristic_polynomial = "omega*(2*M*omega - k)*(2*M*omega - 5*k) = 0""#,
    );
    assert_eq!(d, ["omega_squared_for_omega"]);
    // the rigid-body mode left out
    let d = diagnosis(
        a,
        "natural_frequencies",
        r#"natural_frequencies = ["sqrt(k/(2*M))", "sqrt(5*k/(2*M))"]"#,
    );
    assert_eq!(d, ["missing_rigid_body_mode"]);
    let d = diagnosis(
        a,
        "characteristic_polynomial",
        r#"characteristic_polynomial = "(2*M*lambda - k)*(2*M*lambda - 5*k) = 0""#,
    );
    assert_eq!(d, ["missing_rigid_body_mode", "degree"]);
    let d = diagnosis(a, "mode_shapes", "mode_shapes = [[1, 0, -1], [1, -4, 1]]");
    assert!(d.contains(&"missing_rigid_body_mode"), "{d:?}");
    // a mode with one sign wrong, located
    let r = mark(a, "mode_shapes = [[1, 1, 1], [1, 0, -1], [1, 4, 1]]");
    let p = part(&r, "mode_shapes");
    assert_eq!(codes(&p.diagnosis), ["sign"]);
    assert_eq!(p.entries[0].place, mdof_check::Place::mode(3, Some(3)));
    assert_eq!(p.entries[0].expected.as_deref().unwrap(), "(1, -4, 1)");
    // modes in another order than the frequencies: accepted, named
    let r = mark(a, "mode_shapes = [[1, -4, 1], [1, 1, 1], [1, 0, -1]]");
    assert_eq!(part(&r, "mode_shapes").verdict, Verdict::Correct);
    assert_eq!(codes(&part(&r, "mode_shapes").diagnosis), ["order"]);
    // an equation with a sign wrong, located as the student numbered it
    let r = mark(
        a,
        r#"equations_of_motion = ["2*M*x1'' + k*x1 - k*x2 = 0", "M*x2'' + k*x1 + 2*k*x2 - k*x3 = 0", "2*M*x3'' - k*x2 + k*x3 = 0"]"#,
    );
    let p = part(&r, "equations_of_motion");
    assert_eq!(p.verdict, Verdict::Incorrect);
    assert_eq!(p.entries[0].place, mdof_check::Place::Equation(2));
    assert_eq!(codes(&p.entries[0].diagnosis), ["sign"]);
    assert!(
        p.feedback[0].contains("the coefficient of x1 (K21) is `k`, expected `-k`"),
        "{:?}",
        p.feedback
    );
    // a term missing from an equation
    let d = diagnosis(
        a,
        "equations_of_motion",
        r#"equations_of_motion = ["2*M*x1'' + k*x1 = 0", "M*x2'' - k*x1 + 2*k*x2 - k*x3 = 0", "2*M*x3'' - k*x2 + k*x3 = 0"]"#,
    );
    assert_eq!(d, ["missing_term"]);
    // the 1/2 of the kinetic energy kept in a Lagrange step
    let d = diagnosis(a, "lagrange", "[answers.lagrange.x1]\ndT_dqdot = \"M*x1'\"");
    assert!(d.contains(&"factor"), "{d:?}");
}

#[test]
fn a_wrong_matrix_carries_forward() {
    let a = analysis("rotor-in-bearings");
    let wrong_m = r#"mass_matrix = [["I", 0, 0], [0, "I", 0], [0, 0, "I"]]"#;
    let r = mark(&a, &format!("{wrong_m}\nnatural_frequencies = [0, \"sqrt(k/I)\", \"sqrt(3*k/I)\"]\nmode_shapes = [[1, 1, 1], [1, 0, -1], [1, -2, 1]]\neigenvalues = [0, \"k/I\", \"3*k/I\"]\ncharacteristic_polynomial = \"lambda*(I*lambda - k)*(I*lambda - 3*k) = 0\""));
    for name in [
        "natural_frequencies",
        "mode_shapes",
        "eigenvalues",
        "characteristic_polynomial",
    ] {
        assert_eq!(
            part(&r, name).verdict,
            Verdict::CarriedForward,
            "{name}: {}",
            render::text(&r)
        );
    }
    // two right (0 and sqrt(k/I) are the system's too), one carried at half marks:
    // (2 + 0.5) / 3 of 3 marks, in halves and never rounded up
    assert_eq!(part(&r, "natural_frequencies").marks, 2.5);
    assert_eq!(
        part(&r, "mode_shapes").entries[0]
            .expected
            .as_deref()
            .unwrap(),
        "(1, -1, 1)"
    );
    // the same values with the right M are wrong, not carried forward
    let r = mark(
        &a,
        "natural_frequencies = [0, \"sqrt(k/I)\", \"sqrt(3*k/I)\"]",
    );
    assert_eq!(part(&r, "natural_frequencies").verdict, Verdict::Incorrect);
    // a wrong frequency equation carries forward to its roots
    let r = mark(&a, "characteristic_polynomial = \"lambda*(I*lambda - k)*(I*lambda - 4*k) = 0\"\neigenvalues = [0, \"k/I\", \"4*k/I\"]");
    assert_eq!(
        part(&r, "characteristic_polynomial").verdict,
        Verdict::Incorrect
    );
    assert_eq!(part(&r, "eigenvalues").verdict, Verdict::CarriedForward);
}

#[test]
fn the_example_feedback_sheet_is_reproduced() {
    let f = AnswerFile::load(
        &root()
            .join("problems/answers/rotor-in-bearings-s017.toml")
            .to_string_lossy(),
    )
    .unwrap();
    let r = check(&analysis("rotor-in-bearings"), &f, None);
    let md = render::markdown(&r);
    assert!(
        md.contains("| mass matrix | incorrect — entry (2, 2) | 1 / 2 |"),
        "{md}"
    );
    assert!(
        md.contains("| stiffness matrix | correct | 2 / 2 |"),
        "{md}"
    );
    assert!(md.contains("missing_rigid_body_mode"), "{md}");
    // the hand-written sheet's total: 1 + 2 + 1.5 + 1.5 (its 1 and 2 for the frequencies
    // and modes, one right and one carried of three each, are 1.5 in halves)
    assert_eq!((r.marks, r.max), (6.0, 10.0));
    assert!(r
        .parts
        .iter()
        .filter(|p| p.counted)
        .map(|p| p.part.name())
        .eq([
            "mass_matrix",
            "stiffness_matrix",
            "natural_frequencies",
            "mode_shapes"
        ]));
}

#[test]
fn numeric_problems_compare_at_the_values() {
    // clamped rotor: k = G*J/L with values; frequencies 18.70, 57.88, 89.59 Hz
    let a = analysis("clamped-rotor-three-discs");
    let ok = mark(
        &a,
        r#"natural_frequencies = ["89.59 Hz", "18.70 Hz", "57.88 Hz"]
characteristic_polynomial = "(k - I*lambda)*(4*I^2*lambda^2 - 10*I*k*lambda + k^2) = 0"
stiffness_matrix = [["2*G*J/L", "-k", 0], ["-k", "2*k", "-k"], [0, "-k", "k"]]"#,
    );
    for p in [
        "natural_frequencies",
        "characteristic_polynomial",
        "stiffness_matrix",
    ] {
        assert_eq!(
            part(&ok, p).verdict,
            Verdict::Correct,
            "{p}: {}",
            render::text(&ok)
        );
    }
    // 1 % off is outside the default 0.5 % and inside a 2 % tolerance
    let text = "[answers]\nnatural_frequencies = [\"18.89 Hz\", \"57.88 Hz\", \"89.59 Hz\"]";
    let f = answers(text);
    assert_eq!(
        part(&check(&a, &f, None), "natural_frequencies").verdict,
        Verdict::Incorrect
    );
    assert_eq!(
        part(&check(&a, &f, Some(0.02)), "natural_frequencies").verdict,
        Verdict::Correct
    );
    // two masses, three springs: numbers in N/m and kg
    let two = analysis("two-masses-three-springs");
    let r = mark(
        &two,
        r#"stiffness_matrix = [[1500, -500], [-500, 1500]]
mass_matrix = [[2, 0], [0, 1]]
equations_of_motion = ["2*x1'' + 1500*x1 - 500*x2 = f1", "x2'' - 500*x1 + 1500*x2 = 0"]"#,
    );
    for p in ["stiffness_matrix", "mass_matrix", "equations_of_motion"] {
        assert_eq!(
            part(&r, p).verdict,
            Verdict::Correct,
            "{p}: {}",
            render::text(&r)
        );
    }
}

#[test]
fn invalid_entries_are_graded_never_a_crash() {
    let a = sledges();
    let r = mark(
        a,
        r#"mass_matrix = [["2*M", 0, 0], [0, "M +", 0], [0, 0, "2*M"]]
eigenvalues = ["k/(2*Q)", true]
natural_frequencies = "sqrt(k/M"
mode_shapes = [[1, 1], [1, 0, -1]]
equations_of_motion = ["2*M*x1''' = 0", "x2 = = 0"]
stiffness_matrix = [["k", "-k"], ["-k", "k"]]"#,
    );
    let p = part(&r, "mass_matrix");
    assert_eq!(p.verdict, Verdict::Invalid);
    assert!(p.feedback[0].contains("line 2, column"), "{:?}", p.feedback);
    assert_eq!(part(&r, "eigenvalues").verdict, Verdict::Invalid);
    assert_eq!(part(&r, "natural_frequencies").verdict, Verdict::Invalid);
    assert_eq!(part(&r, "equations_of_motion").verdict, Verdict::Invalid);
    assert_eq!(part(&r, "stiffness_matrix").verdict, Verdict::Incorrect);
    assert_eq!(part(&r, "stiffness_matrix").marks, 0.0);
    assert_eq!(part(&r, "mode_shapes").verdict, Verdict::Incorrect);
    assert!(!r.all_correct());
}

#[test]
fn bad_answer_files_are_diagnostics() {
    for (text, says) in [
        ("[answers\n", "not valid TOML"),
        ("problme = \"x.toml\"", "did you mean `problem`?"),
        ("[answers]\nmass_matrx = 1", "did you mean `mass_matrix`?"),
        ("[answers.lagrange.x1]\ndT_dqdt = 1", "unknown step"),
    ] {
        let e = AnswerFile::parse(Source::new("answer.toml", text)).unwrap_err();
        let shown = e.to_string();
        assert!(
            shown.contains(says) && shown.contains("answer.toml:"),
            "{text}: {shown}"
        );
    }
}

#[test]
fn every_part_is_listed_and_missing_ones_do_not_fail() {
    let r = mark(
        sledges(),
        r#"mass_matrix = [["2*M", 0, 0], [0, "M", 0], [0, 0, "2*M"]]"#,
    );
    assert!(r.all_correct());
    assert!(r
        .parts
        .iter()
        .any(|p| p.part.name() == "mode_shapes" && p.verdict == Verdict::Missing));
    assert!(r.parts.iter().all(|p| p.part.name() != "damping_matrix"));
}

#[test]
fn the_json_follows_its_schema() {
    let generated = render::schema();
    let path = root().join("schema/check.schema.json");
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(&path, &generated).unwrap();
    }
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        generated,
        "schema/check.schema.json is stale: UPDATE_GOLDEN=1 cargo test --test it check::"
    );
    let schema: serde_json::Value = serde_json::from_str(&generated).unwrap();
    let validator = jsonschema::validator_for(&schema).unwrap();
    for file in [
        "three-sledges-correct.toml",
        "three-sledges-mistakes.toml",
        "rotor-in-bearings-s017.toml",
    ] {
        let f = AnswerFile::load(&root().join("problems/answers").join(file).to_string_lossy())
            .unwrap();
        let a = analyse(
            Problem::from_path(
                root()
                    .join("problems/answers")
                    .join(&f.problem.as_ref().unwrap().0),
            )
            .unwrap(),
        )
        .unwrap();
        let v: serde_json::Value =
            serde_json::from_str(&render::json(&check(&a, &f, None))).unwrap();
        let errors: Vec<String> = validator
            .iter_errors(&v)
            .map(|e| format!("{e} at {}", e.instance_path()))
            .collect();
        assert!(errors.is_empty(), "{file}: {}", errors.join("\n"));
        assert_eq!(v["schema"], "mdof.check/2");
    }
    let mut broken: serde_json::Value =
        serde_json::from_str(&render::json(&mark(sledges(), "eigenvalues = [0]"))).unwrap();
    broken["parts"][0]["verdict"] = "almost".into();
    assert!(!validator.is_valid(&broken));
}

fn mdof(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(args)
        .current_dir(root())
        .output()
        .unwrap()
}

#[test]
fn exit_statuses() {
    let correct = mdof(&["check", "problems/answers/three-sledges-correct.toml"]);
    assert_eq!(
        correct.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&correct.stderr)
    );
    let wrong = mdof(&[
        "check",
        "problems/answers/three-sledges-mistakes.toml",
        "--format",
        "json",
    ]);
    assert_eq!(wrong.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&wrong.stdout).unwrap();
    assert_eq!(v["student"], "s02");
    let dir = std::env::temp_dir().join(format!("mdof-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let orphan = dir.join("orphan.toml");
    std::fs::write(&orphan, "[answers]\neigenvalues = [0]\n").unwrap();
    let out = mdof(&["check", &orphan.to_string_lossy()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("does not name its problem"));
    let out = mdof(&[
        "check",
        &orphan.to_string_lossy(),
        "--problem",
        "problems/three-sledges.toml",
    ]);
    assert_eq!(out.status.code(), Some(1));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn batch_marking_isolates_bad_files() {
    let dir = std::env::temp_dir().join(format!("mdof-batch-{}", std::process::id()));
    let answers = dir.join("answers");
    std::fs::create_dir_all(&answers).unwrap();
    std::fs::copy(
        root().join("problems/answers/rotor-in-bearings-s017.toml"),
        answers.join("a.toml"),
    )
    .unwrap();
    std::fs::write(answers.join("b.toml"), "student = \"s018\"\n[answers]\nmass_matrix = [[\"I\", 0, 0], [0, \"2*I\", 0], [0, 0, \"I\"]]\n").unwrap();
    std::fs::write(answers.join("c.toml"), "this is not toml [[[").unwrap();
    std::fs::write(
        answers.join("d.toml"),
        format!("[answers]\neigenvalues = [\"{}\"]\n", "(".repeat(50_000)),
    )
    .unwrap();
    std::fs::write(answers.join("e.toml"), vec![b'#'; 100_000]).unwrap();
    let (book, out) = (dir.join("marks.csv"), dir.join("out"));
    let run = mdof(&[
        "check",
        "--problem",
        "problems/rotor-in-bearings.toml",
        &answers.to_string_lossy(),
        "--gradebook",
        &book.to_string_lossy(),
        "--feedback-dir",
        &out.to_string_lossy(),
    ]);
    let summary = String::from_utf8_lossy(&run.stdout).into_owned();
    assert_eq!(run.status.code(), Some(1), "{summary}");
    assert!(summary.contains("Marked 3 of 5 answer files"), "{summary}");
    assert!(summary.contains("missing_rigid_body_mode"), "{summary}");
    let csv = std::fs::read_to_string(&book).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "student,mass_matrix,stiffness_matrix,natural_frequencies,mode_shapes,total,max"
    );
    // (1 right + 1 carried at half) of 3 items of 3 marks: 1.5, never rounded up
    assert_eq!(lines[1], "s017,1,2,1.5,1.5,6,10");
    assert_eq!(lines[2], "s018,2,0,0,0,2,10");
    assert_eq!(lines.len(), 6);
    assert!(out.join("s017.md").is_file() && out.join("c.md").is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// issue 22: a gradebook inside the feedback folder, named as a student's sheet, was
/// written first and the clash found only at that sheet (exit 2, the gradebook's CSV left
/// in `fb/s017.md`); every output is claimed before anything is written.
#[test]
fn an_output_clash_is_found_before_anything_is_written() {
    let dir = std::env::temp_dir().join(format!("mdof-clash-{}", std::process::id()));
    let answers = dir.join("answers");
    let fb = dir.join("fb");
    std::fs::create_dir_all(&answers).unwrap();
    std::fs::create_dir_all(&fb).unwrap();
    std::fs::copy(
        root().join("problems/answers/rotor-in-bearings-s017.toml"),
        answers.join("a.toml"),
    )
    .unwrap();
    let book = fb.join("s017.md");
    std::fs::write(&book, "an earlier sheet\n").unwrap();
    let run = mdof(&[
        "check",
        "--problem",
        "problems/rotor-in-bearings.toml",
        &answers.to_string_lossy(),
        "--gradebook",
        &book.to_string_lossy(),
        "--feedback-dir",
        &fb.to_string_lossy(),
    ]);
    let err = String::from_utf8_lossy(&run.stderr).into_owned();
    assert_eq!(run.status.code(), Some(2), "{err}");
    assert!(
        err.contains("would be written twice, as --gradebook and as a feedback sheet"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(&book).unwrap(),
        "an earlier sheet\n"
    );
    assert_eq!(std::fs::read_dir(&fb).unwrap().count(), 1);
    std::fs::remove_dir_all(&dir).unwrap();
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn rescaled_equations_and_modes_are_accepted(f1 in 1i64..9, f2 in -9i64..-1, f3 in 1i64..9, order in 0usize..6) {
        let a = sledges();
        let eqs = [
            format!("{f1}*(2*M*x1'' + k*x1 - k*x2) = 0"),
            format!("{f2}*M*x2'' = {f2}*(k*x1 - 2*k*x2 + k*x3)"),
            format!("{f3}*k*x3 - {f3}*k*x2 = -{f3}*2*M*x3''"),
        ];
        let modes = [format!("[{f1}, {f1}, {f1}]"), format!("[{f2}, 0, {}]", -f2), format!("[{f3}, {}, {f3}]", -4 * f3)];
        let perm = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]][order];
        let text = format!(
            "equations_of_motion = [{}]\nmode_shapes = [{}]",
            perm.iter().map(|&i| format!("\"{}\"", eqs[i])).collect::<Vec<_>>().join(", "),
            perm.iter().map(|&i| modes[i].clone()).collect::<Vec<_>>().join(", ")
        );
        let r = mark(a, &text);
        prop_assert_eq!(part(&r, "equations_of_motion").verdict, Verdict::Correct);
        prop_assert_eq!(part(&r, "mode_shapes").verdict, Verdict::Correct);
    }

    #[test]
    fn a_perturbed_mode_component_is_caught_and_located(i in 0usize..3, bump in 1i64..4, scale in 1i64..5) {
        let a = sledges();
        let mut mode = [scale, -4 * scale, scale];
        mode[i] += bump;
        let r = mark(a, &format!("mode_shapes = [[1, 1, 1], [1, 0, -1], [{}, {}, {}]]", mode[0], mode[1], mode[2]));
        let p = part(&r, "mode_shapes");
        prop_assert_eq!(p.verdict, Verdict::Incorrect);
        prop_assert_eq!(&p.entries[0].place, &mdof_check::Place::mode(3, Some(3)));
        let located = format!("component {} (x{})", i + 1, i + 1);
        prop_assert!(p.feedback[0].contains(&located), "{:?}", p.feedback);
    }

    #[test]
    fn a_perturbed_equation_is_caught_and_located(which in 0usize..3, bump in 1i64..4) {
        let a = sledges();
        let mut eqs = [
            "2*M*x1'' + k*x1 - k*x2 = 0".to_string(),
            "M*x2'' - k*x1 + 2*k*x2 - k*x3 = 0".to_string(),
            "2*M*x3'' - k*x2 + k*x3 = 0".to_string(),
        ];
        eqs[which] = eqs[which].replace(" = 0", &format!(" + {bump}*k*x2 = 0"));
        let list: Vec<String> = eqs.iter().map(|e| format!("\"{e}\"")).collect();
        let r = mark(a, &format!("equations_of_motion = [{}]", list.join(", ")));
        let p = part(&r, "equations_of_motion");
        prop_assert_eq!(p.verdict, Verdict::Incorrect);
        prop_assert_eq!(p.entries.len(), 1);
        prop_assert_eq!(&p.entries[0].place, &mdof_check::Place::Equation(which + 1));
        prop_assert!(p.feedback[0].contains("the coefficient of x2"), "{:?}", p.feedback);
    }

    #[test]
    fn a_perturbed_entry_is_caught_and_located(i in 0usize..3, j in 0usize..3, bump in 1i64..5) {
        let a = sledges();
        let mut k = [["k", "-k", "0"], ["-k", "2*k", "-k"], ["0", "-k", "k"]].map(|r| r.map(String::from));
        k[i][j] = format!("{} + {bump}*k", k[i][j]);
        let rows: Vec<String> = k.iter().map(|r| format!("[{}]", r.iter().map(|e| format!("\"{e}\"")).collect::<Vec<_>>().join(", "))).collect();
        let r = mark(a, &format!("stiffness_matrix = [{}]", rows.join(", ")));
        let p = part(&r, "stiffness_matrix");
        prop_assert_eq!(p.verdict, Verdict::Incorrect);
        prop_assert_eq!(p.entries.len(), 1);
        prop_assert_eq!(&p.entries[0].place, &mdof_check::Place::Entry { row: i + 1, col: j + 1 });
        if i != j {
            prop_assert!(codes(&p.diagnosis).contains(&"not_symmetric"));
        }
    }
}

#[test]
fn the_marking_section_is_read_and_its_errors_located() {
    let base = "coordinates = [\"x\"]\n[parameters]\nm = {}\nk = {}\n[energies]\nkinetic = \"1/2*m*x'^2\"\npotential = \"1/2*k*x^2\"\n";
    let p: Problem = format!("{base}[marking]\ntolerance = \"1 %\"\ncarried_forward = 0.25\n[marking.parts]\nnatural_frequencies = 4\n").parse().unwrap();
    assert_eq!(p.marking.tolerance, 0.01);
    assert_eq!(p.marking.carried_forward, 0.25);
    assert_eq!(
        p.marking.marks(mdof_check::Part::NaturalFrequencies),
        Some(4.0)
    );
    assert_eq!(p.marking.marks(mdof_check::Part::MassMatrix), None);
    for (section, says) in [
        (
            "[marking]\ncarried_forward = 2\n",
            "`marking.carried_forward` must be a number from 0 to 1",
        ),
        (
            "[marking.parts]\nnatural_frequency = 2\n",
            "did you mean `natural_frequencies`?",
        ),
        ("[marking]\nshare = 1\n", "unknown key `share` in [marking]"),
    ] {
        let e = format!("{base}{section}")
            .parse::<Problem>()
            .unwrap_err()
            .to_string();
        assert!(
            e.contains(says) && e.contains("problem.toml:"),
            "{section}: {e}"
        );
    }
}

/// The library's problems (problems/*.toml) of up to six coordinates, analysed.
fn library() -> Vec<(PathBuf, Analysis)> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("problems"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|path| {
            let a = analyse(Problem::from_path(&path).unwrap()).unwrap();
            (path, a)
        })
        .filter(|(_, a)| a.problem.coordinates.len() <= 6)
        .collect()
}

/// A TOML string.
fn quoted(s: String) -> String {
    format!("\"{}\"", s.replace('"', "\\\""))
}

/// The problem's modes as an answer writes them, each scaled by `by` (exact shapes as
/// expressions, else numbers to 10 digits), with their modal masses u^T M u; None when a
/// mode has neither form.
fn written_modes(a: &Analysis, by: &str) -> Option<Vec<(String, String)>> {
    use mdof_algebra::print::text;
    let lin = &a.system.linear;
    let factor: mdof_algebra::RatFunc = by.parse().unwrap();
    let k = factor.eval_f64(&|_| None).unwrap();
    let values = &a.values.numeric;
    a.modes
        .iter()
        .map(|m| {
            let short =
                |s: &[mdof_algebra::RatFunc]| s.iter().map(|x| text(x).len()).sum::<usize>() <= 400;
            if let Some(s) = m
                .shape
                .symbolic
                .as_ref()
                .filter(|s| short(s) || m.shape.numeric.is_none())
            {
                let u: Vec<mdof_algebra::RatFunc> = s.iter().map(|x| x.mul(&factor)).collect();
                let shape: Vec<String> = u.iter().map(|x| quoted(text(x))).collect();
                let mass = lin.mass.inner(&u, &u);
                return Some((format!("[{}]", shape.join(", ")), quoted(text(&mass))));
            }
            let u: Vec<f64> = m.shape.numeric.as_ref()?.iter().map(|x| k * x).collect();
            let n = u.len();
            let mut mass = 0.0;
            for i in 0..n {
                for j in 0..n {
                    mass +=
                        u[i] * u[j] * lin.mass.get(i, j).eval_f64(&|v| values.get(&v).copied())?;
                }
            }
            let shape: Vec<String> = u.iter().map(|x| format!("{x:.10e}")).collect();
            Some((format!("[{}]", shape.join(", ")), format!("{mass:.10e}")))
        })
        .collect()
}

/// An answer file written from a problem's own solution, in other forms than the worked
/// solution's: equations scaled by -2 and in reverse order, the frequency equation times
/// -3, eigenvalues reversed, frequencies in Hz, modes reversed and scaled by -5/2, and
/// the modal masses of those.
fn equivalent_answer(a: &Analysis) -> String {
    use mdof_algebra::print::text;
    let q = quoted;
    let matrix = |m: &mdof_algebra::matrix::Matrix| {
        let rows: Vec<String> = (0..m.rows())
            .map(|i| {
                format!(
                    "[{}]",
                    (0..m.cols())
                        .map(|j| q(text(m.get(i, j))))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })
            .collect();
        format!("[{}]", rows.join(", "))
    };
    let lin = &a.system.linear;
    let mut out = format!(
        "[answers]\nmass_matrix = {}\nstiffness_matrix = {}\n",
        matrix(&lin.mass),
        matrix(&lin.stiffness)
    );
    if !lin.damping.is_zero() {
        out.push_str(&format!("damping_matrix = {}\n", matrix(&lin.damping)));
    }
    let coordinates = &a.problem.coordinates;
    let equations: Vec<String> = (0..coordinates.len())
        .rev()
        .map(|i| {
            let mut lhs = mdof_algebra::RatFunc::zero();
            for (j, c) in coordinates.iter().enumerate() {
                lhs = lhs
                    .add(
                        &lin.mass
                            .get(i, j)
                            .mul(&mdof_algebra::RatFunc::var(c.acceleration)),
                    )
                    .add(
                        &lin.damping
                            .get(i, j)
                            .mul(&mdof_algebra::RatFunc::var(c.velocity)),
                    )
                    .add(
                        &lin.stiffness
                            .get(i, j)
                            .mul(&mdof_algebra::RatFunc::var(c.var)),
                    );
            }
            let two = mdof_algebra::RatFunc::int(-2);
            q(format!(
                "{} = {}",
                text(&lhs.mul(&two)),
                text(&lin.forces[i].mul(&two))
            ))
        })
        .collect();
    out.push_str(&format!(
        "equations_of_motion = [{}]\n",
        equations.join(", ")
    ));
    if let Some(p) = a.frequency_equation.symbolic.as_ref().map(|p| &p.expanded) {
        out.push_str(&format!(
            "characteristic_polynomial = {}\n",
            q(format!("-3*({}) = 0", text(p)))
        ));
    }
    let stable = a.modes.iter().all(|m| !m.unstable());
    let eigenvalues: Option<Vec<String>> = a
        .modes
        .iter()
        .rev()
        .map(|m| {
            m.eigenvalue
                .symbolic
                .as_ref()
                .map(text)
                .or(m.eigenvalue.numeric.map(|l| format!("{l:.10e}")))
        })
        .map(|s| s.map(q))
        .collect();
    if let Some(e) = eigenvalues {
        out.push_str(&format!("eigenvalues = [{}]\n", e.join(", ")));
    }
    if stable {
        let hz: Option<Vec<String>> = a
            .modes
            .iter()
            .rev()
            .map(|m| m.hz().map(|f| q(format!("{f:.8} Hz"))))
            .collect();
        if let Some(f) = hz {
            out.push_str(&format!("natural_frequencies = [{}]\n", f.join(", ")));
        }
    }
    if let Some(mut modes) = written_modes(a, "-5/2") {
        modes.reverse();
        let (shapes, masses): (Vec<String>, Vec<String>) = modes.into_iter().unzip();
        out.push_str(&format!("mode_shapes = [{}]\n", shapes.join(", ")));
        out.push_str(&format!("modal_mass = [{}]\n", masses.join(", ")));
    }
    out
}

#[test]
fn every_library_problem_accepts_its_own_solution_in_other_forms() {
    let mut failures = Vec::new();
    for (path, a) in library() {
        let text = equivalent_answer(&a);
        let r = check(&a, &answers(&text), None);
        let short = r
            .parts
            .iter()
            .any(|p| p.verdict != Verdict::Missing && p.marks != p.max);
        if !r.all_correct() || short {
            failures.push(format!("{}:\n{text}\n{}", path.display(), render::text(&r)));
        }
        // a script answering every part asked right earns every mark
        let asked: Vec<&str> = r
            .parts
            .iter()
            .filter(|p| p.counted)
            .map(|p| p.part.name())
            .collect();
        if asked.iter().all(|p| text.contains(&format!("\n{p} = "))) && r.marks != r.max {
            failures.push(format!("{}: {} / {}", path.display(), r.marks, r.max));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// A mode close to `u` but not a mode: one nonzero component times 11/10 (exact
/// components) or 1.1 (numbers); a mode with a single nonzero component gains a tenth of
/// it in a zero one instead (scaling its only component leaves it a mode).
fn near_miss(shape: &str) -> String {
    let inner = shape.trim_start_matches('[').trim_end_matches(']');
    let items: Vec<&str> = inner.split(", ").collect();
    let zero = |x: &str| {
        let x = x.trim_matches('"');
        x == "0" || x.parse::<f64>().is_ok_and(|v| v.abs() <= 1e-6)
    };
    let nonzero: Vec<usize> = (0..items.len()).filter(|&i| !zero(items[i])).collect();
    let k = nonzero[0];
    let tenth = |x: &str| match x.parse::<f64>() {
        Ok(v) => format!("{:.10e}", 0.1 * v),
        Err(_) => quoted(format!("1/10*({})", x.trim_matches('"'))),
    };
    let changed: Vec<String> = items
        .iter()
        .enumerate()
        .map(|(i, x)| {
            if nonzero.len() == 1 {
                // the first zero component gets a tenth of the nonzero one
                let first_zero = (0..items.len()).find(|&j| zero(items[j]));
                return if Some(i) == first_zero {
                    tenth(items[k])
                } else {
                    x.to_string()
                };
            }
            if i != k {
                return x.to_string();
            }
            match x.parse::<f64>() {
                Ok(v) => format!("{:.10e}", 1.1 * v),
                Err(_) => quoted(format!("11/10*({})", x.trim_matches('"'))),
            }
        })
        .collect();
    format!("[{}]", changed.join(", "))
}

#[test]
fn every_library_problem_flags_only_a_wrong_mode_listed_first() {
    let mut failures = Vec::new();
    let mut tried = 0;
    for (path, a) in library() {
        let n = a.modes.len();
        // a mode of a simple eigenvalue to miss, and another to leave out
        let Some(near) = (0..n).find(|&r| a.modes[r].multiplicity == 1) else {
            continue;
        };
        let Some(left_out) = (0..n).rev().find(|&s| s != near) else {
            continue;
        };
        let Some(modes) = written_modes(&a, "-5/2") else {
            continue;
        };
        tried += 1;
        let mut shapes = vec![near_miss(&modes[near].0)];
        shapes.extend(
            (0..n)
                .filter(|&s| s != left_out)
                .map(|s| modes[s].0.clone()),
        );
        let text = format!("mode_shapes = [{}]", shapes.join(", "));
        let r = mark(&a, &text);
        let p = part(&r, "mode_shapes");
        let wrong: Vec<&mdof_check::Entry> = p
            .entries
            .iter()
            .filter(|e| e.verdict != Verdict::Correct)
            .collect();
        // the mode left out, or one of the same (repeated) frequency
        let lambda = |r: usize| a.modes[r].eigenvalue.numeric.unwrap_or(f64::NAN);
        let same = |r: usize| {
            r == left_out
                || (lambda(r) - lambda(left_out)).abs() <= 1e-9 * lambda(left_out).abs().max(1.0)
        };
        let only_the_first = wrong.len() == 1
            && wrong[0].verdict == Verdict::Incorrect
            && matches!(wrong[0].place, mdof_check::Place::Mode { given: Some(1), system: Some(r) } if same(r - 1));
        let share = p.max * (n - 1) as f64 / n as f64;
        if !only_the_first || p.marks != (2.0 * share).floor() / 2.0 {
            failures.push(format!("{}:\n{text}\n{}", path.display(), render::text(&r)));
        }
    }
    assert!(tried >= 30, "only {tried} problems tried");
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

#[test]
fn every_library_problem_names_a_doubled_mass_a_sign_and_a_unit_slip() {
    use mdof_algebra::print::text;
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("problems"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    let mut failures = Vec::new();
    for path in files {
        let a = analyse(Problem::from_path(&path).unwrap()).unwrap();
        let n = a.problem.coordinates.len();
        if n > 6 {
            continue;
        }
        let lin = &a.system.linear;
        let rows = |m: &mdof_algebra::matrix::Matrix, at: (usize, usize), by: i64| {
            let r: Vec<String> = (0..n)
                .map(|i| {
                    let cells: Vec<String> = (0..n)
                        .map(|j| {
                            let x = m.get(i, j);
                            let x = if (i, j) == at {
                                x.mul(&mdof_algebra::RatFunc::int(by))
                            } else {
                                x.clone()
                            };
                            format!("\"{}\"", text(&x))
                        })
                        .collect();
                    format!("[{}]", cells.join(", "))
                })
                .collect();
            format!("[{}]", r.join(", "))
        };
        let mut text_ = format!("mass_matrix = {}\n", rows(&lin.mass, (0, 0), 2));
        let coupled = n > 1 && !lin.stiffness.get(0, 1).is_zero();
        if coupled {
            text_.push_str(&format!(
                "stiffness_matrix = {}\n",
                rows(&lin.stiffness, (0, 1), -1)
            ));
        }
        let top = a.modes.last().and_then(|m| m.omega()).filter(|w| *w > 0.0);
        if let Some(w) = top {
            text_.push_str(&format!("natural_frequencies = [\"{w:.8} Hz\"]\n"));
        }
        let r = mark(&a, &text_);
        let mut problems = Vec::new();
        // M11 doubled: its one contribution counted twice, else a factor of 2
        let single = mdof_model::mechanics::contributions::contributions(&a.problem, &a.system)
            .is_some_and(|c| c.mass[0][0].len() == 1);
        let doubled = if single { "wrong_term" } else { "factor" };
        if !codes(&part(&r, "mass_matrix").diagnosis).contains(&doubled) {
            problems.push(doubled);
        }
        if coupled && !codes(&part(&r, "stiffness_matrix").diagnosis).contains(&"sign") {
            problems.push("sign");
        }
        if top.is_some()
            && !codes(&part(&r, "natural_frequencies").diagnosis).contains(&"hz_for_rad")
        {
            problems.push("hz_for_rad");
        }
        if !problems.is_empty() {
            failures.push(format!(
                "{}: {problems:?} not named\n{}",
                path.display(),
                render::text(&r)
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn lagrange_steps_of_a_double_pendulum() {
    let a = analysis("double-pendulum");
    let right = "[answers.lagrange.theta1]\ndT_dqdot = \"m*L^2*(2*theta1' + theta2'*cos(theta2 - theta1))\"\nd_dt_dT_dqdot = \"m*L^2*(2*theta1'' + theta2''*cos(theta1 - theta2) - theta2'*(theta1' - theta2')*sin(theta1 - theta2))\"\ndT_dq = \"-m*L^2*theta1'*theta2'*sin(theta1 - theta2)\"\ndU_dq = \"2*m*g*L*sin(theta1)\"";
    // one coordinate of two: the steps given right, those of theta2 `missing_step`, half
    // the marks (4 of the 8 steps the system has)
    let r = mark(&a, right);
    let p = part(&r, "lagrange");
    assert_eq!(
        (p.verdict, p.marks),
        (Verdict::Incorrect, 1.5),
        "{}",
        render::text(&r)
    );
    assert_eq!(codes(&p.diagnosis), ["missing_step"]);
    assert!(p.entries.iter().all(|e| e.verdict == Verdict::Missing));
    assert_eq!(p.entries.len(), 4);
    let right = format!("{right}\n[answers.lagrange.theta2]\ndT_dqdot = \"m*L^2*(theta2' + theta1'*cos(theta1 - theta2))\"\nd_dt_dT_dqdot = \"m*L^2*(theta2'' + theta1''*cos(theta1 - theta2) - theta1'*(theta1' - theta2')*sin(theta1 - theta2))\"\ndT_dq = \"m*L^2*theta1'*theta2'*sin(theta1 - theta2)\"\ndU_dq = \"m*g*L*sin(theta2)\"");
    let right = right.as_str();
    let r = mark(&a, right);
    assert_eq!(
        part(&r, "lagrange").verdict,
        Verdict::Correct,
        "{}",
        render::text(&r)
    );
    // the chain rule forgotten in d/dt: the terms in sin(theta1 - theta2) missing
    let wrong = right.replace(
        "m*L^2*(2*theta1'' + theta2''*cos(theta1 - theta2) - theta2'*(theta1' - theta2')*sin(theta1 - theta2))",
        "m*L^2*(2*theta1'' + theta2''*cos(theta1 - theta2))",
    );
    let r = mark(&a, &wrong);
    let p = part(&r, "lagrange");
    assert_eq!(p.verdict, Verdict::Incorrect);
    assert_eq!(codes(&p.diagnosis), ["missing_term"]);
    assert!(p.feedback[0].contains("chain rule"), "{:?}", p.feedback);
    assert!(
        matches!(&p.entries[0].place, mdof_check::Place::Step { equation: 1, step, .. } if step == "d_dt_dT_dqdot")
    );
}

#[test]
fn every_library_problem_carries_a_wrong_mass_matrix_forward() {
    use mdof_algebra::print::text;
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("problems"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    let mut failures = Vec::new();
    let (mut chains, mut carried) = (0, 0);
    for path in files {
        let a = analyse(Problem::from_path(&path).unwrap()).unwrap();
        let n = a.problem.coordinates.len();
        if n > 6 || a.modes.iter().any(|m| m.unstable()) {
            continue;
        }
        let lin = &a.system.linear;
        let cell = |m: &mdof_algebra::matrix::Matrix, i: usize, j: usize, wrong: bool| {
            let x = m.get(i, j);
            text(&if wrong && (i, j) == (0, 0) {
                x.mul(&mdof_algebra::RatFunc::int(2))
            } else {
                x.clone()
            })
        };
        let rows = |m: &mdof_algebra::matrix::Matrix, wrong: bool| -> Vec<Vec<String>> {
            (0..n)
                .map(|i| (0..n).map(|j| cell(m, i, j, wrong)).collect())
                .collect()
        };
        // the student's own solution, from their matrices
        let mut b = Problem::builder("own")
            .coordinates(a.problem.coordinates.iter().map(|c| c.name.clone()));
        for p in &a.problem.parameters {
            b = match &p.value {
                Some(v) => b.parameter(p.name.clone(), v.text.clone()),
                None => b.symbol(p.name.clone()),
            };
        }
        b = b
            .mass_matrix(rows(&lin.mass, true))
            .stiffness_matrix(rows(&lin.stiffness, false));
        if !lin.damping.is_zero() {
            b = b.damping_matrix(rows(&lin.damping, false));
        }
        let Ok(own) = b.build().map(analyse) else {
            continue;
        };
        let Ok(own) = own else { continue };
        let Some(hz) = own
            .modes
            .iter()
            .map(|m| m.hz().map(|f| format!("\"{f:.8} Hz\"")))
            .collect::<Option<Vec<_>>>()
        else {
            continue;
        };
        let quoted = |r: Vec<Vec<String>>| {
            format!(
                "[{}]",
                r.iter()
                    .map(|r| format!(
                        "[{}]",
                        r.iter()
                            .map(|e| format!("\"{e}\""))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        };
        let answer = format!(
            "mass_matrix = {}\nnatural_frequencies = [{}]",
            quoted(rows(&lin.mass, true)),
            hz.join(", ")
        );
        let r = mark(&a, &answer);
        chains += 1;
        let v = part(&r, "natural_frequencies").verdict;
        carried += usize::from(v == Verdict::CarriedForward);
        if part(&r, "mass_matrix").verdict != Verdict::Incorrect
            || !matches!(v, Verdict::CarriedForward | Verdict::Correct)
        {
            failures.push(format!(
                "{}:\n{answer}\n{}",
                path.display(),
                render::text(&r)
            ));
        }
    }
    assert!(
        chains >= 20 && carried == chains,
        "{carried} of {chains} chains carried forward"
    );
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// `variant = "02"`: the answer is marked against that variant's own numbers, found in the
/// folder `mdof variants` wrote; a variant that is not there is refused at its key.
#[test]
fn an_answer_names_its_variant_and_is_marked_against_its_numbers() {
    let dir = std::env::temp_dir().join(format!("mdof-check-variant-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mdof = env!("CARGO_BIN_EXE_mdof");
    let problem = root().join("problems/variants/two-mass-chain.toml");
    let quiz = dir.join("quiz");
    let made = std::process::Command::new(mdof)
        .args([
            "variants",
            problem.to_str().unwrap(),
            "--count",
            "3",
            "--seed",
            "1",
            "--no-pdf",
            "-o",
        ])
        .arg(&quiz)
        .output()
        .unwrap();
    assert!(
        made.status.success(),
        "{}",
        String::from_utf8_lossy(&made.stderr)
    );
    // variant 02 of seed 1: m1 = 3 kg, m2 = 2 kg, k1 = k2 = 600 N/m: omega^2 = 100 and 600,
    // modes (2, 3) and (1, -1)
    let answer = |variant: &str| {
        format!("problem = \"quiz\"\n{variant}\n[answers]\nmass_matrix = [[3, 0], [0, 2]]\nnatural_frequencies = [\"10\", \"sqrt(600)\"]\nmode_shapes = [[2, 3], [1, -1]]\n")
    };
    let run = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        std::process::Command::new(mdof)
            .args(["check", path.to_str().unwrap(), "--format", "json"])
            .output()
            .unwrap()
    };
    let right = run("s01.toml", &answer("variant = \"02\""));
    assert_eq!(
        right.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&right.stdout)
    );
    let report: serde_json::Value = serde_json::from_slice(&right.stdout).unwrap();
    assert!(
        report["problem"].as_str().unwrap().contains("variant 02"),
        "{report}"
    );
    // the same answer is wrong for variant 01 (m1 = 3 kg, m2 = 1 kg, k1 = 400, k2 = 100)
    let wrong = run("s02.toml", &answer("variant = 1"));
    assert_eq!(wrong.status.code(), Some(1));
    let missing = run("s03.toml", &answer("variant = \"09\""));
    assert_eq!(missing.status.code(), Some(2));
    let message = String::from_utf8_lossy(&missing.stderr);
    assert!(message.contains("there is no variant `09`"), "{message}");
    assert!(message.contains("s03.toml:2:"), "{message}");
    let hostile = run("s04.toml", &answer("variant = \"../../etc\""));
    assert_eq!(hostile.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&hostile.stderr).contains("is not a variant id"));

    // a class, each student against their own variant: one analysis per variant
    let class = dir.join("class");
    std::fs::create_dir_all(&class).unwrap();
    let named =
        |student: &str, variant: &str| format!("student = \"{student}\"\n{}", answer(variant));
    std::fs::write(class.join("a.toml"), named("s01", "variant = \"02\"")).unwrap();
    std::fs::write(class.join("b.toml"), named("s02", "variant = \"01\"")).unwrap();
    std::fs::write(class.join("c.toml"), named("s03", "variant = \"02\"")).unwrap();
    std::fs::write(class.join("d.toml"), named("s04", "")).unwrap();
    std::fs::write(class.join("e.toml"), named("s05", "variant = \"09\"")).unwrap();
    let book = dir.join("marks.csv");
    let batch = std::process::Command::new(mdof)
        .args(["check", "--problem"])
        .arg(&quiz)
        .arg(&class)
        .arg("--gradebook")
        .arg(&book)
        .output()
        .unwrap();
    let summary = String::from_utf8_lossy(&batch.stdout).into_owned();
    assert_eq!(batch.status.code(), Some(1), "{summary}");
    assert!(summary.contains("Marked 3 of 5 answer files"), "{summary}");
    assert!(
        summary.contains("2 variant(s) answered (01, 02)"),
        "{summary}"
    );
    assert!(
        summary.contains("d.toml: `") && summary.contains("does not say which variant it answers"),
        "{summary}"
    );
    assert!(summary.contains("there is no variant `09`"), "{summary}");
    // two of the three marked have the frequencies right, all three answered them
    assert!(
        summary.contains(
            "natural frequencies                           67 %         3                        67 %"
        ),
        "{summary}"
    );
    assert!(
        summary.contains("is not a file; the variants there are 01 to 03"),
        "{summary}"
    );
    // one file that names no variant, against the folder
    let lost = run(
        "s05.toml",
        "problem = \"quiz\"\n[answers]\neigenvalues = [\"100\"]\n",
    );
    assert_eq!(lost.status.code(), Some(2));
    let message = String::from_utf8_lossy(&lost.stderr);
    assert!(
        message.contains("is a folder, and the file does not say which variant it answers")
            && message.contains("s05.toml:1:11")
            && message.contains("the variants there are 01 to 03"),
        "{message}"
    );
    let csv = std::fs::read_to_string(&book).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[..4],
        [
            // the quiz asks for the frequencies and the mode shapes: only those are marked,
            // at their default 3 marks each (the mass matrix given is not)
            "student,variant,natural_frequencies,mode_shapes,total,max",
            "s01,02,3,3,6,6",
            // variant 01's second mode is (1, -1) too: one mode of two right
            "s02,01,0,1.5,1.5,6",
            "s03,02,3,3,6,6",
        ]
    );
    assert_eq!(lines.len(), 6, "{csv}");
    assert_eq!(lines[4], "s04,,,,,", "not marked: empty, not zero");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A list padded with guesses is marked out of the values given: the three right
/// eigenvalues among seven earn 3 x 3/7 of the 3 marks, not all of them.
#[test]
fn padding_a_list_with_guesses_costs_marks() {
    let a = sledges();
    let padded = mark(
        a,
        r#"eigenvalues = ["0", "k/(2*M)", "5*k/(2*M)", "k/M", "2*k/M", "3*k/M", "k"]
mode_shapes = [[1, 1, 1], [1, 0, -1], [1, -4, 1], [1, 2, 3], [0, 1, 0]]"#,
    );
    let e = part(&padded, "eigenvalues");
    assert_eq!(e.verdict, Verdict::Incorrect);
    assert_eq!((e.marks, e.max), (1.0, 3.0));
    assert!(
        e.feedback.iter().any(|f| f
            == "Eigenvalue 7: `k` is not an eigenvalue of the system, which has only 3 modes (diagnosis `extra_mode`)."),
        "{:?}",
        e.feedback
    );
    let m = part(&padded, "mode_shapes");
    // three right of five given: 3 x 3/5 = 1.8, in halves 1.5
    assert_eq!((m.verdict, m.marks, m.max), (Verdict::Incorrect, 1.5, 3.0));
    // the same values without the padding keep every mark
    let right = mark(a, r#"eigenvalues = ["0", "k/(2*M)", "5*k/(2*M)"]"#);
    assert_eq!(part(&right, "eigenvalues").marks, 3.0);
}

/// A numeric answer to a problem with values: a term left out is named as a missing term
/// (not as a factor, which any two numbers have), and the expected values are given in
/// numbers where their form is long.
#[test]
fn numeric_answers_get_numeric_feedback() {
    let a = analysis("two-masses-three-springs");
    let r = mark(
        &a,
        r#"stiffness_matrix = [[500, -500], [-500, 1500]]
natural_frequencies = ["20 rad/s", "3.93 Hz"]"#,
    );
    let k = part(&r, "stiffness_matrix");
    assert_eq!(codes(&k.diagnosis), vec!["missing_term"]);
    assert!(
        k.feedback[0].starts_with(
            "Entry (1, 1): you wrote `500`, expected `1500` (diagnosis `missing_term`)"
        ),
        "{:?}",
        k.feedback
    );
    assert!(
        k.feedback[0].contains("the spring k1 between x1 and the ground is missing from K11"),
        "{:?}",
        k.feedback
    );
    let f = part(&r, "natural_frequencies");
    // 3.93 Hz is mode 1 (24.69 rad/s); 20 rad/s is nearest the other, 40.50 rad/s
    assert!(
        f.feedback[0].ends_with("The nearest expected value is `40.5 rad/s`."),
        "{:?}",
        f.feedback
    );
    // a slip by a plain factor is still named: K22 given as half its value
    let half = mark(&a, "stiffness_matrix = [[1500, -500], [-500, 750]]");
    assert_eq!(
        codes(&part(&half, "stiffness_matrix").diagnosis),
        vec!["factor"]
    );
}

/// The checker never credits a zero vector, an imaginary frequency or an incorrect part
/// (issue 22): zero mode shapes and their zero modal masses are wrong; the modal mass of a
/// wrong mode, computed right, is carried forward at most; two of three modal masses right
/// is not full marks; the imaginary frequencies of a negative-definite [M] are not carried
/// forward.
#[test]
fn never_credits_a_zero_vector_an_imaginary_frequency_or_an_incorrect_part() {
    let a = sledges();
    let r = mark(
        a,
        "mode_shapes = [[0, 0, 0], [0, 0, 0], [0, 0, 0]]\nmodal_mass = [0, 0, 0]",
    );
    let m = part(&r, "mode_shapes");
    assert_eq!(
        (m.verdict, m.marks),
        (Verdict::Incorrect, 0.0),
        "{}",
        render::text(&r)
    );
    let mm = part(&r, "modal_mass");
    assert_eq!(
        (mm.verdict, mm.marks),
        (Verdict::Incorrect, 0.0),
        "{}",
        render::text(&r)
    );
    // (1, 4, 1) is not a mode; 20*M is its u^T M u: carried forward, never full marks
    let r = mark(
        a,
        "mode_shapes = [[1, 1, 1], [1, 0, -1], [1, 4, 1]]\nmodal_mass = [\"5*M\", \"4*M\", \"20*M\"]",
    );
    let mm = part(&r, "modal_mass");
    assert_eq!(mm.verdict, Verdict::CarriedForward, "{}", render::text(&r));
    assert!(mm.marks < mm.max);
    assert_eq!(mm.entries[0].carried_from.as_deref(), Some("mode shapes"));
    // two of three right: an incorrect part earns its share, never 1 / 1
    let r = mark(
        a,
        "mode_shapes = [[1, 1, 1], [1, 0, -1], [1, -4, 1]]\nmodal_mass = [\"5*M\", \"4*M\", \"2*M\"]",
    );
    let mm = part(&r, "modal_mass");
    assert_eq!(
        (mm.verdict, mm.marks, mm.max),
        (Verdict::Incorrect, 0.5, 1.0)
    );
    // a negative-definite [M]: det(K - lambda M) has negative roots, and their square
    // roots are imaginary; no natural frequency, so nothing to carry forward
    let r = mark(
        a,
        "mass_matrix = [[\"-2*M\", 0, 0], [0, \"-M\", 0], [0, 0, \"-2*M\"]]\nnatural_frequencies = [\"0\", \"sqrt(-k/(2*M))\", \"sqrt(-5*k/(2*M))\"]",
    );
    let f = part(&r, "natural_frequencies");
    assert_eq!(f.verdict, Verdict::Incorrect, "{}", render::text(&r));
    assert!(
        f.entries
            .iter()
            .all(|e| e.verdict != Verdict::CarriedForward),
        "{}",
        render::text(&r)
    );
    assert!(f.marks <= 1.0, "{}", render::text(&r));
}

/// Issue 21's examples, as a student and a lecturer tried them: a wrong mode never steals a
/// right one's place, a right eigenvalue the factoriser missed is right, a spring left out
/// is named, a sign is explained by the real springs, the feedback echoes what was typed
/// and shows numbers and equations as a lecturer writes them.
#[test]
fn the_issue_examples_are_marked_as_a_lecturer_would() {
    let tm = analysis("three-masses-four-springs");
    let r = mark(
        &tm,
        "mode_shapes = [[1, 0.1, -1], [1, 0, -1], [0.7808, 1, 0.7808]]",
    );
    let p = part(&r, "mode_shapes");
    assert_eq!(
        (p.verdict, p.marks),
        (Verdict::Incorrect, 2.0),
        "{}",
        render::text(&r)
    );
    let wrong: Vec<_> = p
        .entries
        .iter()
        .filter(|e| e.verdict == Verdict::Incorrect)
        .collect();
    assert_eq!(wrong.len(), 1);
    assert!(matches!(
        wrong[0].place,
        mdof_check::Place::Mode { given: Some(1), .. }
    ));
    // the same modes in another order earn the same marks
    let a = sledges();
    let one = part(
        &mark(a, "mode_shapes = [[1, 1, 1], [1, 0, 1], [1, -4, 1]]"),
        "mode_shapes",
    )
    .marks;
    let other = part(
        &mark(a, "mode_shapes = [[1, 0, 1], [1, -4, 1], [1, 1, 1]]"),
        "mode_shapes",
    )
    .marks;
    assert_eq!((one, other), (2.0, 2.0));
    // the wall spring left out of K11: named, not a factor of 2/3
    let r = mark(
        &tm,
        r#"stiffness_matrix = [["2*k", "-2*k", 0], ["-2*k", "4*k", "-2*k"], [0, "-2*k", "3*k"]]"#,
    );
    let k = part(&r, "stiffness_matrix");
    assert_eq!(codes(&k.diagnosis), ["missing_term"]);
    assert!(
        k.feedback[0].contains("the spring k between the ground and x1 is missing from K11"),
        "{:?}",
        k.feedback
    );
    // a wrong sign of the undercarriage's coupling, explained by its two springs
    let air = analysis("aircraft-undercarriage");
    let r = mark(
        &air,
        r#"stiffness_matrix = [["k1 + k2", "a*k1 - b*k2"], ["a*k1 - b*k2", "a^2*k1 + b^2*k2"]]"#,
    );
    let k = part(&r, "stiffness_matrix");
    assert_eq!(codes(&k.diagnosis), ["sign"]);
    let f = &k.feedback[0];
    assert!(
        f.contains("the spring k1") && f.contains("the spring k2") && !f.contains("difference"),
        "{f}"
    );
    // a sign slip in the frequency equation: `sign`, the product of the determinant named
    let r = mark(
        &air,
        r#"characteristic_polynomial = "(k1 + k2 - m*lambda)*(a^2*k1 + b^2*k2 - I*lambda) + (b*k2 - a*k1)^2 = 0""#,
    );
    let p = part(&r, "characteristic_polynomial");
    assert_eq!(codes(&p.diagnosis), ["sign"], "{}", render::text(&r));
    assert!(
        p.feedback[0].contains("(K12 - lambda*M12)*(K21 - lambda*M21)"),
        "{:?}",
        p.feedback
    );
    // the student's entries echoed as typed; numbers at the student's digits
    let r = mark(&tm, r#"natural_frequencies = ["0.7071 Hz", "-0.5"]"#);
    let p = part(&r, "natural_frequencies");
    let given: Vec<&str> = p.entries.iter().map(|e| e.given.as_str()).collect();
    assert!(
        given.contains(&"0.7071 Hz") && given.contains(&"-0.5"),
        "{given:?}"
    );
    assert!(
        p.feedback
            .iter()
            .all(|f| !f.contains("7071/10000") && !f.contains("-(0.5)")),
        "{:?}",
        p.feedback
    );
    // an equation expected in the lecturer's order: inertia, then stiffness, collected
    let two = analysis("two-masses-three-springs");
    let r = mark(
        &two,
        r#"equations_of_motion = ["m1*x1'' + k1*x1 = f1", "m2*x2'' - k2*x1 + (k2 + k3)*x2 = 0"]"#,
    );
    let p = part(&r, "equations_of_motion");
    assert_eq!(
        p.entries[0].expected.as_deref(),
        Some("m1*x1'' + (k1 + k2)*x1 - k2*x2 = f1"),
        "{}",
        render::text(&r)
    );
    // a product without `*`: the hint shows the text to type
    let r = mark(&tm, r#"natural_frequencies = ["sqrt(k/2m)"]"#);
    let p = part(&r, "natural_frequencies");
    assert!(p.feedback[0].contains("write `2*m`"), "{:?}", p.feedback);
}

/// A right eigenvalue is right when det(K - lambda M) vanishes at it, whether or not the
/// factoriser found its closed form; and (1, 0, -1) is a mode, not `extra_mode`.
#[test]
fn a_root_the_factoriser_missed_is_right() {
    let text = r#"title = "Three masses on a beam"
coordinates = ["x1", "x2", "x3"]
[parameters]
M = {}
mB = {}
k = {}
[matrices]
mass = [["M + mB/4", 0, 0], [0, "2*M + mB/4", 0], [0, 0, "M + mB/4"]]
stiffness = { factor = "k", entries = [[2, -1, 0], [-1, 2, -1], [0, -1, 2]] }
"#;
    let p = Problem::parse(Source::new("beam.toml", text)).unwrap();
    let a = analyse(p).unwrap();
    let r = mark(
        &a,
        "eigenvalues = [\"8*k/(4*M + mB)\"]\nmode_shapes = [[1, 0, -1]]",
    );
    let e = part(&r, "eigenvalues");
    assert!(
        e.entries.iter().all(|x| x.verdict != Verdict::Incorrect),
        "{}",
        render::text(&r)
    );
    assert_eq!(e.marks, 1.0);
    let m = part(&r, "mode_shapes");
    assert!(
        m.entries.iter().all(|x| x.verdict == Verdict::Missing),
        "{}",
        render::text(&r)
    );
    assert!(!codes(&m.diagnosis).contains(&"extra_mode"));
}

/// Every step a question can ask is a part: the methods, the damping, the forced and the
/// free response, each right in the forms a student writes, and each typical slip named.
#[test]
fn the_methods_damping_and_response_parts_are_marked() {
    let verdict_and_codes = |a: &Analysis, name: &str, text: &str| {
        let r = mark(a, text);
        let p = part(&r, name);
        (p.verdict, codes(&p.diagnosis), render::text(&r))
    };
    let right = |a: &Analysis, name: &str, text: &str| {
        let (v, _, t) = verdict_and_codes(a, name, text);
        assert_eq!(v, Verdict::Correct, "{text}\n{t}");
    };
    let slip = |a: &Analysis, name: &str, text: &str, code: &str| {
        let (v, d, t) = verdict_and_codes(a, name, text);
        assert_eq!(v, Verdict::Incorrect, "{text}\n{t}");
        assert!(d.contains(&code), "{text}: {d:?}\n{t}");
    };
    // Dunkerley: omega_1^2 = 14050.45, omega_1 = 118.53 rad/s = 18.865 Hz
    let shaft = analysis("shaft-three-loads");
    assert!(mdof_input::marking::asked(&shaft.problem)
        .iter()
        .any(|(p, _)| p.name() == "dunkerley"));
    right(&shaft, "dunkerley", r#"dunkerley = "118.5 rad/s""#);
    right(&shaft, "dunkerley", r#"dunkerley = "18.87 Hz""#);
    slip(
        &shaft,
        "dunkerley",
        r#"dunkerley = "118.5 Hz""#,
        "hz_for_rad",
    );
    slip(
        &shaft,
        "dunkerley",
        r#"dunkerley = "14050 rad/s""#,
        "omega_squared_for_omega",
    );
    // Rayleigh: omega_1^2 = 3823.67, omega_1 = 61.84 rad/s
    let acc = analysis("cantilever-accelerometer");
    right(&acc, "rayleigh", r#"rayleigh = "61.84 rad/s""#);
    slip(&acc, "rayleigh", r#"rayleigh = "61.84 Hz""#, "hz_for_rad");
    // matrix iteration: 92.2525 rad/s after the five iterations asked, the vector at any
    // scale; the first iteration's 102.17 rad/s is `iteration_count`
    let floor = analysis("floor-beam-iteration");
    right(
        &floor,
        "iteration",
        r#"iteration = { estimate = "92.25 rad/s", vector = [1.404, 2, 1.404] }"#,
    );
    slip(
        &floor,
        "iteration",
        r#"iteration = { estimate = "102.17 rad/s", vector = [0.702, 1, 0.702] }"#,
        "iteration_count",
    );
    // damping ratios and damped frequencies of C = (c/k) K
    let two = analysis("forced-two-masses-dampers");
    right(
        &two,
        "damping_ratios",
        r#"damping_ratios = ["c/(2*sqrt(k*m))", "sqrt(3)*c/(2*sqrt(k*m))"]"#,
    );
    right(
        &two,
        "damped_frequencies",
        r#"damped_frequencies = ["sqrt(k/m - c^2/(4*m^2))", "sqrt(3*k/m - 9*c^2/(4*m^2))"]"#,
    );
    slip(
        &two,
        "damped_frequencies",
        r#"damped_frequencies = ["sqrt(k/m)", "sqrt(3*k/m)"]"#,
        "undamped_frequency",
    );
    // receptances, compared exactly in omega; H21 with the sign of Z21 kept is `sign`
    let det = "((2*k - m*omega^2 + 2*j*omega*c)^2 - (k + j*omega*c)^2)";
    right(&two, "receptances", &format!("receptances = {{ H11 = \"(2*k - m*omega^2 + 2*j*omega*c)/{det}\", H21 = \"(k + j*omega*c)/{det}\" }}"));
    let r = mark(
        &two,
        &format!("receptances = {{ H21 = \"-(k + j*omega*c)/{det}\" }}"),
    );
    let p = part(&r, "receptances");
    assert_eq!(codes(&p.diagnosis), ["sign"], "{}", render::text(&r));
    assert!(p
        .entries
        .iter()
        .any(|e| matches!(&e.place, mdof_check::Place::Output(o) if o == "H21")));
    assert!(p.entries.iter().all(|e| e
        .expected
        .as_ref()
        .is_some_and(|x| !x.is_empty() && x.chars().count() <= 240)));
    // steady-state amplitudes, with units; a value in mm written without its unit
    let absorber = analysis("vibration-absorber");
    right(
        &absorber,
        "amplitudes",
        r#"amplitudes = { x1 = "-0.625 mm", x2 = "-6.25 mm" }"#,
    );
    slip(
        &absorber,
        "amplitudes",
        r#"amplitudes = { x1 = "-0.625", x2 = "-6.25 mm" }"#,
        "unit",
    );
    // the free response from x1(0) = 10 mm
    let released = analysis("released-two-masses");
    right(
        &released,
        "free_response",
        r#"free_response = { x1 = "cos(10*sqrt(3)*t)/200 + cos(10*t)/200", x2 = "cos(10*t)/200 - cos(17.3205*t)/200" }"#,
    );
    let (v, _, t) = verdict_and_codes(
        &released,
        "free_response",
        r#"free_response = { x1 = "cos(10*t)/100", x2 = "0" }"#,
    );
    assert_eq!(v, Verdict::Incorrect, "{t}");
}

/// With every parameter valued, a value written with decimals and symbols (the form
/// `mdof solve` prints, `~ 0.662153*sqrt(k/m)`) is judged at the values to the tolerance,
/// as a plain number is, not exactly; a wrong one stays wrong.
#[test]
fn decimals_with_symbols_are_judged_at_the_values() {
    let tm = analysis("three-masses-four-springs");
    let right = |key: &str, text: &str| {
        let r = mark(&tm, text);
        let p = part(&r, key);
        assert_eq!(p.verdict, Verdict::Correct, "{text}: {}", render::text(&r));
    };
    right(
        "eigenvalues",
        r#"eigenvalues = ["0.4384*k/m", "3*k/m", "4.562*k/m"]"#,
    );
    right(
        "natural_frequencies",
        r#"natural_frequencies = ["0.6622*sqrt(k/m)", "1.732*sqrt(k/m)", "2.136*sqrt(k/m)"]"#,
    );
    right(
        "modal_mass",
        "mode_shapes = [[0.78, 1, 0.78], [1, 0, -1], [1, -0.78, 1]]\n\
         modal_mass = [\"3.217*m\", \"2*m\", \"3.217*m\"]",
    );
    let r = mark(&tm, r#"eigenvalues = ["0.5*k/m", "3*k/m", "4.562*k/m"]"#);
    let p = part(&r, "eigenvalues");
    assert_eq!(p.verdict, Verdict::Incorrect, "{}", render::text(&r));
    assert_eq!(p.entries.len(), 1, "{}", render::text(&r));
    assert_eq!(p.entries[0].given, "0.5*k/m");
    // a wrong one is shown its expected value in the same form, at its digits
    let r = mark(
        &tm,
        "mode_shapes = [[0.78, 1, 0.78], [1, 0, -1], [1, -0.78, 1]]\n\
         modal_mass = [\"3.217*m\", \"2*m\", \"5.2*m\"]",
    );
    let p = part(&r, "modal_mass");
    assert_eq!(p.verdict, Verdict::Incorrect, "{}", render::text(&r));
    assert_eq!(p.entries.len(), 1, "{}", render::text(&r));
    assert_eq!(p.entries[0].expected.as_deref(), Some("3.22*m"));
}

/// A modal mass or stiffness written with its unit is read as a frequency's is.
#[test]
fn modal_values_may_carry_their_unit() {
    let tm = analysis("three-masses-four-springs");
    let r = mark(
        &tm,
        "mode_shapes = [[0.78, 1, 0.78], [1, 0, -1], [1, -0.78, 1]]\n\
         modal_mass = [\"32.17 kg\", \"20 kg\", \"32.17 kg\"]\n\
         modal_stiffness = [\"141 kN/m\", \"600 kN/m\", \"1467 kN/m\"]",
    );
    for key in ["modal_mass", "modal_stiffness"] {
        let p = part(&r, key);
        assert_eq!(p.verdict, Verdict::Correct, "{key}: {}", render::text(&r));
    }
    // a unit does not make a wrong value right
    let r = mark(
        &tm,
        "mode_shapes = [[0.78, 1, 0.78], [1, 0, -1], [1, -0.78, 1]]\n\
         modal_mass = [\"40 kg\", \"20 kg\", \"32.17 kg\"]",
    );
    let p = part(&r, "modal_mass");
    assert_eq!(p.verdict, Verdict::Incorrect, "{}", render::text(&r));
    assert_eq!(p.entries.len(), 1, "{}", render::text(&r));
}

/// The modal mass of the student's own mode names the system's mode that mode was matched
/// to, and echoes the mode as the student typed it.
#[test]
fn a_modal_mass_names_the_system_mode_and_the_mode_as_typed() {
    let tm = analysis("three-masses-four-springs");
    let r = mark(
        &tm,
        "mode_shapes = [[1, 0, -1], [1, -0.78, 1], [0.78, 1, 0.78]]\n\
         modal_mass = [\"2*m\", \"3.217*m\", \"5*m\"]",
    );
    let p = part(&r, "modal_mass");
    assert_eq!(p.verdict, Verdict::Incorrect, "{}", render::text(&r));
    assert_eq!(p.entries.len(), 1, "{}", render::text(&r));
    // the student's mode 3, (0.78, 1, 0.78), is the system's mode 1
    assert!(
        matches!(
            p.entries[0].place,
            mdof_check::Place::Mode {
                given: Some(3),
                system: Some(1)
            }
        ),
        "{:?}",
        p.entries[0].place
    );
    let f = p.feedback.join(" ");
    assert!(
        f.contains("your mode (0.78, 1, 0.78)") && !f.contains("39/50"),
        "{f}"
    );
    // a coefficient of an equation written with decimals is echoed in decimals
    let r = mark(
        &tm,
        r#"equations_of_motion = ["m*x1'' + 3*k*x1 - 2.5*k*x2 = 0"]"#,
    );
    let p = part(&r, "equations_of_motion");
    let f = p.feedback.join(" ");
    assert!(f.contains("is `-2.5*k`") && !f.contains("5*k/2"), "{f}");
}

/// A sign slip inside a factor of a factored frequency equation: `sign`, the factor and the
/// determinant's entry (or the entries taken out before it) named.
#[test]
fn a_sign_slip_inside_a_factor_is_named() {
    let a = sledges();
    let r = mark(
        a,
        r#"characteristic_polynomial = "lambda*(2*M*lambda - k)*(2*M*lambda + 5*k) = 0""#,
    );
    let p = part(&r, "characteristic_polynomial");
    assert_eq!(
        (p.verdict, codes(&p.diagnosis)),
        (Verdict::Incorrect, vec!["sign"]),
        "{}",
        render::text(&r)
    );
    let f = p.feedback.join(" ");
    assert!(
        f.contains("your factor `2*M*lambda + 5*k` has the wrong sign")
            && f.contains(
                "`+5*k` where the factor `2*M*lambda - 5*k` of det(K - lambda M) has `-5*k`"
            )
            && f.contains("once `lambda` and K11 - lambda*M11 = `k - 2*M*lambda` are taken out"),
        "{f}"
    );
    // the slip in the factor that is an entry of K - lambda M names the entry
    let r = mark(
        a,
        r#"characteristic_polynomial = "-3*lambda*(2*M*lambda + k)*(2*M*lambda - 5*k) = 0""#,
    );
    let p = part(&r, "characteristic_polynomial");
    assert_eq!(codes(&p.diagnosis), ["sign"], "{}", render::text(&r));
    assert!(
        p.feedback[0].contains("(it is the entry K11 - lambda*M11 = `k - 2*M*lambda`)"),
        "{:?}",
        p.feedback
    );
}

/// A sign slip in a Lagrange step is `sign`, explained by the energy term it comes from.
#[test]
fn a_sign_slip_in_a_lagrange_step_is_named_from_its_spring() {
    let a = sledges();
    let r = check(
        a,
        &answers("[answers.lagrange.x1]\ndU_dq = \"k*x1 + k*x2\""),
        None,
    );
    let p = part(&r, "lagrange");
    let e = p
        .entries
        .iter()
        .find(|e| e.verdict == Verdict::Incorrect)
        .expect("the wrong step");
    assert_eq!(codes(&e.diagnosis), ["sign"], "{}", render::text(&r));
    let f = p.feedback.join(" ");
    assert!(
        f.contains("a term from the spring k between x1 and x2 has the wrong sign in dU/dx1")
            && f.contains("`k*x2` where `-k*x2` belongs")
            && f.contains("gives `k*(x1 - x2)`"),
        "{f}"
    );
    // the example script's own slip
    let text = std::fs::read_to_string(root().join("problems/answers/three-sledges-mistakes.toml"))
        .unwrap();
    let r = check(a, &answers(&text), None);
    let p = part(&r, "lagrange");
    assert!(
        p.feedback
            .iter()
            .any(|f| f.starts_with("dU/dx1") && f.contains("(diagnosis `sign`)")),
        "{:?}",
        p.feedback
    );
}

/// One contribution doubled is `wrong_term`, the contribution counted twice named, never
/// the energy's 1/2; the only one halved stays `factor` (the 1/2 kept).
#[test]
fn a_contribution_counted_twice_is_named() {
    let a = sledges();
    let r = mark(
        a,
        r#"mass_matrix = [["4*M", 0, 0], [0, "2*M", 0], [0, 0, "2*M"]]"#,
    );
    let p = part(&r, "mass_matrix");
    let by: Vec<(mdof_check::Place, Vec<&str>)> = p
        .entries
        .iter()
        .map(|e| (e.place.clone(), codes(&e.diagnosis)))
        .collect();
    assert_eq!(
        by,
        [
            (
                mdof_check::Place::Entry { row: 1, col: 1 },
                vec!["wrong_term"]
            ),
            (
                mdof_check::Place::Entry { row: 2, col: 2 },
                vec!["wrong_term"]
            )
        ],
        "{}",
        render::text(&r)
    );
    let f = p.feedback.join(" ");
    assert!(
        f.contains("the mass 2*M moving with x1 is counted twice in M11")
            && f.contains("the mass M moving with x2 is counted twice in M22")
            && !f.contains("1/2 of the energy"),
        "{f}"
    );
}

/// A modal mass is `scale` only when it is u^T M u of the student's own mode at a scale
/// they may have used; any other wrong value is wrong, with the value for their vector.
#[test]
fn scale_is_said_only_for_the_mode_at_another_scale() {
    let a = sledges();
    let modes = "mode_shapes = [[1, -4, 1], [1, 1, 1], [1, 0, -1]]\n";
    let r = mark(
        a,
        &format!("{modes}modal_mass = [\"20*M\", \"5*M\", \"3*M\"]"),
    );
    let p = part(&r, "modal_mass");
    assert_eq!(p.entries.len(), 1, "{}", render::text(&r));
    let e = &p.entries[0];
    assert_eq!(
        (codes(&e.diagnosis), e.expected.as_deref()),
        (vec![], Some("4*M")),
        "{}",
        render::text(&r)
    );
    let f = p.feedback.join(" ");
    assert!(
        f.contains("it is not u^T [M] u for your mode (1, 0, -1). It is `4*M`.")
            && !f.contains("another scale"),
        "{f}"
    );
    // (1, 0, -1) at unit length: 2*M, a scale the student may have used
    let r = mark(
        a,
        &format!("{modes}modal_mass = [\"20*M\", \"5*M\", \"2*M\"]"),
    );
    let p = part(&r, "modal_mass");
    assert_eq!(codes(&p.diagnosis), ["scale"], "{}", render::text(&r));
    assert!(
        p.feedback[0].contains("yours is for the mode scaled to unit length"),
        "{:?}",
        p.feedback
    );
}

/// `m*x3` for `m*x3''`: a derivative left out, said so, not a mass missing and a stiffness
/// changed; the same in a Lagrange step.
#[test]
fn a_missing_derivative_is_named() {
    let tm = analysis("three-masses-four-springs");
    let r = mark(
        &tm,
        r#"equations_of_motion = ["m*x1'' + 3*k*x1 - 2*k*x2 = 0", "2*m*x2'' - 2*k*x1 + 4*k*x2 - 2*k*x3 = 0", "m*x3 + 3*k*x3 - 2*k*x2 = 0"]"#,
    );
    let p = part(&r, "equations_of_motion");
    assert_eq!(
        (p.marks, codes(&p.diagnosis)),
        (2.0, vec!["missing_derivative"]),
        "{}",
        render::text(&r)
    );
    let f = p.feedback.join(" ");
    assert!(
        f.contains("`m*x3` stands where `m*x3''` belongs")
            && f.contains("the inertia force is the mass times the acceleration")
            && !f.contains("3*k + m")
            && !f.contains("missing from"),
        "{f}"
    );
    let r = check(
        sledges(),
        &answers("[answers.lagrange.x3]\nd_dt_dT_dqdot = \"2*M*x3\""),
        None,
    );
    let p = part(&r, "lagrange");
    assert_eq!(
        codes(&p.diagnosis),
        ["missing_derivative", "missing_step"],
        "{}",
        render::text(&r)
    );
    assert!(
        p.feedback[0].contains("you have a coordinate where its acceleration belongs"),
        "{:?}",
        p.feedback
    );
}

/// With every parameter valued, expected values in numbers at the student's digits (a
/// modal value in the parameters with its unit); plurals and the modal stiffness's u^T K u.
#[test]
fn valued_problems_show_expected_values_in_numbers() {
    let tm = analysis("three-masses-four-springs");
    let r = mark(&tm, "mode_shapes = [[1, 1.28, 1], [1, 0, -1]]");
    let p = part(&r, "mode_shapes");
    let missing: Vec<Option<&str>> = p
        .entries
        .iter()
        .filter(|e| e.verdict == Verdict::Missing)
        .map(|e| e.expected.as_deref())
        .collect();
    assert_eq!(missing, [Some("(1, -0.781, 1)")], "{}", render::text(&r));
    let r = mark(
        &tm,
        "mode_shapes = [[-2, 0, 2], [1.2808, -1, 1.2808], [0.3904, 0.5, 0.3904]]\n\
         modal_mass = [\"8*m\", \"5.2809*m\", \"m\"]",
    );
    let p = part(&r, "modal_mass");
    assert_eq!(p.entries.len(), 1, "{}", render::text(&r));
    assert_eq!(p.entries[0].expected.as_deref(), Some("8.048 kg"));
    assert!(!p.feedback.join(" ").contains("781250"), "{:?}", p.feedback);
    // carried forward: "natural frequencies", not "frequencys"
    let a = sledges();
    let r = mark(
        a,
        r#"mass_matrix = [["2*M", 0, 0], [0, "2*M", 0], [0, 0, "2*M"]]
natural_frequencies = ["0", "sqrt(k/(2*M))", "sqrt(3*k/(2*M))"]"#,
    );
    let f = part(&r, "natural_frequencies").feedback.join(" ");
    assert!(
        f.contains("the natural frequencies are") && !f.contains("frequencys"),
        "{f}"
    );
    // a modal stiffness at another scale speaks of u^T K u
    let r = mark(
        a,
        "mode_shapes = [[1, 1, 1], [1, 0, -1], [1, -4, 1]]\nmodal_stiffness = [0, \"2*k\", \"200*k\"]",
    );
    let p = part(&r, "modal_stiffness");
    assert_eq!(codes(&p.diagnosis), ["scale"], "{}", render::text(&r));
    let f = p.feedback.join(" ");
    assert!(f.contains("u^T [K] u") && !f.contains("u^T M u"), "{f}");
}

/// A value that does not read is reported once: invalid, standing for the system's value
/// left over (in numbers), never also "1 value is missing".
#[test]
fn an_unreadable_value_is_reported_once() {
    let tm = analysis("three-masses-four-springs");
    let r = mark(
        &tm,
        r#"natural_frequencies = ["10.54 Hz", "27.57 Hz", "sqrt(k*(5+sqrt(17))/2m)"]
mode_shapes = [[0.78, 1, 0.78], [1, 0, -1], [1, "-0.78(", 1]]"#,
    );
    for name in ["natural_frequencies", "mode_shapes"] {
        let p = part(&r, name);
        assert!(
            !codes(&p.diagnosis).contains(&"missing_mode")
                && p.feedback.iter().all(|f| !f.contains("missing")),
            "{}",
            render::text(&r)
        );
        let bad: Vec<_> = p
            .entries
            .iter()
            .filter(|e| e.verdict != Verdict::Correct)
            .collect();
        assert_eq!(bad.len(), 1, "{name}: {}", render::text(&r));
        assert_eq!(bad[0].verdict, Verdict::Invalid);
        assert!(
            matches!(
                bad[0].place,
                mdof_check::Place::Mode {
                    given: Some(3),
                    system: Some(3)
                }
            ),
            "{:?}",
            bad[0].place
        );
        let expected = if name == "mode_shapes" {
            "(1, -0.781, 1)"
        } else {
            "213.6"
        };
        assert_eq!(bad[0].expected.as_deref(), Some(expected));
    }
}
