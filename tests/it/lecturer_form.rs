//! Issue 26: the keys written as a lecturer writes them. Every equation in the lecturer's
//! order (inertia, damping, stiffness; the coordinates in order; each coordinate's terms
//! collected; a sum led by a positive term; forces on the right), the same in every format,
//! the JSON and the checker's expected values; no rounding noise where the exact answer is
//! 0, and no coefficient of 1.

use mdof::{analyse, render, Analysis, Problem};
use mdof_check::answers::AnswerFile;
use mdof_input::diagnostic::Source;
use serde_json::Value;
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn load(path: &str) -> Analysis {
    analyse(Problem::from_path(root().join(path)).unwrap_or_else(|d| panic!("{d}")))
        .unwrap_or_else(|d| panic!("{d}"))
}

fn json(a: &Analysis) -> Value {
    serde_json::from_str(&render::json(a)).expect("the JSON parses")
}

/// The expected value the checker shows for entry `entry` of part `name`.
fn expected(a: &Analysis, answers: &str, name: &str, entry: usize) -> String {
    let a = a.lumped().expect("a lumped model");
    let file = AnswerFile::parse(Source::new("answers.toml", format!("[answers]\n{answers}")))
        .expect("answers read");
    let r = mdof_check::check(a, &file, None);
    let p = r
        .parts
        .iter()
        .find(|p| p.key.name() == name && p.verdict != mdof_check::Verdict::Missing)
        .unwrap_or_else(|| panic!("no part {name}: {}", mdof_check::render::text(&r)));
    p.entries[entry]
        .expected
        .clone()
        .expect("an expected value")
}

const Y: &str = "m*y'' + c*y' + b*c*theta' + (k1 + k2)*y + (b*k2 - a*k1)*theta = F";
const THETA: &str =
    "J*theta'' + b*c*y' + b^2*c*theta' + (b*k2 - a*k1)*y + (a^2*k1 + b^2*k2)*theta = 0";

#[test]
fn a_bounce_pitch_equation_is_in_the_lecturers_order_in_every_format() {
    let a = load("tests/problems/car-bounce-pitch.toml");
    let j = json(&a);
    assert_eq!(j["equations_of_motion"], serde_json::json!([Y, THETA]));
    let y = &j["lagrange"][0];
    assert_eq!(y["dU_dq"], "(k1 + k2)*y + (b*k2 - a*k1)*theta");
    assert_eq!(y["dD_dqdot"], "c*y' + b*c*theta'");
    assert_eq!(y["equation"], Y);
    assert_eq!(j["lagrange"][1]["equation"], THETA);
    assert_eq!(
        j["lagrange"][1]["dU_dq"],
        "(b*k2 - a*k1)*y + (a^2*k1 + b^2*k2)*theta"
    );
    let text = render::text(&a, 6);
    // the Lagrange step and the matrix form: one form
    assert_eq!(text.matches(&format!("    {Y}\n")).count(), 1, "{text}");
    assert!(text.contains("    dU/dy        = (k1 + k2)*y + (b*k2 - a*k1)*theta\n"));
    assert!(!text.contains("-a*k1*theta + b*k2*theta"), "{text}");
    let markdown = render::markdown(&a, 4);
    assert!(
        markdown.contains(r"\left(k_{1} + k_{2}\right) y + \left(b k_{2} - a k_{1}\right) \theta"),
        "{markdown}"
    );
    let latex = render::latex(&a, 4);
    assert!(
        latex.contains(r"m \ddot{y} + c \dot{y} + b c \dot{\theta} + \left(k_{1} + k_{2}\right) y"),
        "{latex}"
    );
    let html = render::html(&a, 4);
    assert!(
        html.contains(
            r#"alttext="m y double dot plus c y dot plus b c theta dot plus (k 1 plus k 2) times y plus (b k 2 minus a k 1) times theta equals F""#
        ),
        "the HTML's equation of motion"
    );
}

#[test]
fn the_checker_expects_the_form_the_key_prints() {
    let a = load("tests/problems/car-bounce-pitch.toml");
    let eq = expected(
        &a,
        r#"equations_of_motion = ["m*y'' + (k1 + k2)*y = F", "J*theta'' = 0"]"#,
        "equations_of_motion",
        0,
    );
    assert_eq!(eq, Y);
    let step = expected(
        &a,
        "[answers.lagrange.y]\ndU_dq = \"k1*y + k2*y\"\n",
        "lagrange",
        0,
    );
    assert_eq!(step, "(k1 + k2)*y + (b*k2 - a*k1)*theta");
}

#[test]
fn a_non_linear_derivation_keeps_its_order() {
    let j = json(&load("problems/elastic-pendulum.toml"));
    assert_eq!(j["lagrange"][0]["dU_dq"], "k*r - L0*k - g*m*cos(theta)");
    assert_eq!(
        j["lagrange"][0]["equation"],
        "m*r'' - m*r*theta'^2 + k*r - g*m*cos(theta) = L0*k"
    );
    assert_eq!(
        j["lagrange"][1]["equation"],
        "m*r^2*theta'' + 2*m*r*r'*theta' + g*m*r*sin(theta) = 0"
    );
    // a moving ground's terms go to the right, as in the matrix form
    let j = json(&load("problems/aircraft-runway.toml"));
    assert_eq!(
        j["lagrange"][0]["equation"],
        "m*y'' + (c1 + c2)*y' + (b*c2 - a*c1)*theta' + (k1 + k2)*y + (b*k2 - a*k1)*theta = c1*h1' + c2*h2' + h1*k1 + h2*k2"
    );
    assert_eq!(j["lagrange"][0]["equation"], j["equations_of_motion"][0]);
}

#[test]
fn proportional_damping_is_diagonal_to_the_digit() {
    let a = load("problems/rayleigh-damped-chain.toml");
    let text = render::text(&a, 6);
    let at = text
        .find("[Phi]^T [C] [Phi] =")
        .expect("the modal damping matrix");
    let grid: String = text[at.saturating_sub(200)..at + 300].to_string();
    assert!(!grid.contains("e-1"), "{grid}");
    let c = &json(&a)["damping"]["modal_damping_matrix"];
    for i in 0..3 {
        for k in 0..3 {
            let x = c[i][k].as_f64().expect("a number");
            assert!(i == k || x == 0.0, "({i}, {k}) = {x}");
        }
    }
    assert!((c[0][0].as_f64().unwrap() - 39.7407).abs() < 1e-3);
}

#[test]
fn a_modal_force_has_no_coefficient_of_one() {
    let j = json(&load("problems/aircraft-runway.toml"));
    let equations: Vec<&str> = j["modal_equations"]
        .as_array()
        .expect("modal equations")
        .iter()
        .map(|e| e.as_str().unwrap())
        .collect();
    assert_eq!(
        equations[1],
        // c1, c2, k1, k2 have values: the right-hand side is in numbers, each ground input
        // once, no coefficient of 1
        "4000*p2'' + 15000*p2' + 150000*p2 = 30000*h1 + 3000*h1' + 120000*h2 + 12000*h2'"
    );
    assert!(
        equations.iter().all(|e| !e.contains("= 1*")),
        "{equations:?}"
    );
}

/// Every number below 1e-13 a text holds that is not written as a bound (`< 1e-15`),
/// with its line.
fn noise(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let part = |c: char| c.is_ascii_digit() || c == '.' || c == '-' || c == '+';
    for (at, _) in text.match_indices("e-") {
        let start = text[..at].rfind(|c: char| !part(c)).map_or(0, |s| s + 1);
        let exponent = text[at + 2..]
            .find(|c: char| !c.is_ascii_digit())
            .unwrap_or(text.len() - at - 2);
        let end = at + 2 + exponent;
        let Ok(x) = text[start..end].parse::<f64>() else {
            continue;
        };
        if x != 0.0 && x.abs() < 1e-13 && !text[..start].trim_end().ends_with('<') {
            let from = text[..start].rfind('\n').map_or(0, |s| s + 1);
            let to = text[end..].find('\n').map_or(text.len(), |e| end + e);
            out.push(text[from..to].to_string());
        }
    }
    out
}

#[test]
fn no_number_below_rounding_stands_in_a_key_but_as_a_bound() {
    assert_eq!(
        noise("a\nx = 3.5e-15, y = 2e-3\nr < 1e-15"),
        vec!["x = 3.5e-15, y = 2e-3".to_string()]
    );
    let mut found = Vec::new();
    for dir in ["problems", "tests/problems"] {
        let mut paths: Vec<PathBuf> = std::fs::read_dir(root().join(dir))
            .unwrap()
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        paths.sort();
        for path in paths {
            let a = analyse(Problem::from_path(&path).unwrap()).unwrap();
            for n in noise(&render::text(&a, 6)) {
                found.push(format!("{}: {n}", path.display()));
            }
        }
    }
    assert!(found.is_empty(), "{found:#?}");
}

fn text_of(path: &str) -> String {
    render::text(&load(path), 6)
}

#[test]
fn x_of_t_in_the_parameters_names_omega_r() {
    // a pendulum on a free cart: omega_1 = 0 (rigid), omega_2^2 = g*(M + m)/(L*M)
    let path = "tests/problems/cart-pendulum-released.toml";
    let text = text_of(path);
    assert!(
        text.contains("    x(t)     = L*X*m/(M + m) - L*X*m/(M + m)*cos(omega_2 t)\n"),
        "{text}"
    );
    assert!(text.contains("    theta(t) = X*cos(omega_2 t)\n"), "{text}");
    assert!(text.contains("omega_2 = sqrt(g*(M + m)/(L*M))"), "{text}");
    assert!(
        text.contains("a rigid-body mode moves as q_r = a_r + b_r t"),
        "{text}"
    );
    let summed = &text[text.find("Summed over the modes").expect("x(t)")..];
    assert!(!summed[..200].contains("sqrt("), "{summed}");
    let md = render::markdown(&load(path), 4);
    assert!(
        md.contains(r"\theta \left(t\right) &= X \cos \left(\omega_{2} t\right)"),
        "{md}"
    );
    // the JSON keeps x(t) exactly in t, a form that parses back
    let j = json(&load(path));
    let theta: mdof_algebra::RatFunc = j["free_response"]["expression"][1]
        .as_str()
        .expect("x(t) exactly")
        .parse()
        .expect("parses");
    assert_eq!(
        theta,
        "X*cos(t*sqrt(g*(M + m)/(L*M)))".parse().expect("parses")
    );
}

#[test]
fn matrix_entries_read_as_the_equations_coefficients() {
    // the sum led by a positive term, as in (b*k2 - a*k1)*theta, in every format and the JSON
    let a = load("tests/problems/car-bounce-pitch.toml");
    let j = json(&a);
    assert_eq!(j["stiffness_matrix"][0][1], "b*k2 - a*k1");
    assert_eq!(j["stiffness_matrix"][1][0], "b*k2 - a*k1");
    let text = render::text(&a, 6);
    assert!(
        text.contains("[K] = ⎡     k1 + k2      b*k2 - a*k1 ⎤"),
        "{text}"
    );
    assert!(!text.contains("-a*k1 + b*k2"), "{text}");
    let md = render::markdown(&a, 4);
    assert!(md.contains(r"k_{1} + k_{2} & b k_{2} - a k_{1} \\"), "{md}");
    let d = json(&load("problems/car-bounce-pitch-damped.toml"));
    assert_eq!(d["damping_matrix"][0][1], "c2*l2 - c1*l1");
    assert_eq!(d["stiffness_matrix"][0][1], "k2*l2 - k1*l1");
}

#[test]
fn a_coefficient_has_its_common_factor_in_front() {
    let a = load("tests/problems/double-pendulum-unequal.toml");
    let text = render::text(&a, 6);
    assert!(
        text.contains(
            "    L1^2*(m1 + m2)*theta1'' + L1*L2*m2*theta2'' + L1*g*(m1 + m2)*theta1 = 0\n"
        ),
        "{text}"
    );
    assert!(
        text.contains("[M] = ⎡ L1^2*(m1 + m2)  L1*L2*m2 ⎤"),
        "{text}"
    );
    assert!(
        text.contains("| L1*g*(m1 + m2) - L1^2*(m1 + m2)*lambda          -L1*L2*m2*lambda |"),
        "{text}"
    );
    assert!(!text.contains("L1^2*m1 + L1^2*m2"), "{text}");
    let j = json(&a);
    assert_eq!(j["mass_matrix"][0][0], "L1^2*(m1 + m2)");
    assert_eq!(
        j["equations_of_motion"][0],
        "L1^2*(m1 + m2)*theta1'' + L1*L2*m2*theta2'' + L1*g*(m1 + m2)*theta1 = 0"
    );
}

#[test]
fn matrices_at_the_values_are_decimals_where_their_fractions_are_long() {
    let a = load("problems/elastic-pendulum.toml");
    let text = render::text(&a, 6);
    let at = &text[text
        .find("With the parameter values (SI units):")
        .expect("valued")..];
    assert!(
        at.starts_with("With the parameter values (SI units):\n    [M] = ⎡ 1/2          0 ⎤\n          ⎣   0  0.0901107 ⎦\n    [K] = ⎡ 200        0 ⎤\n          ⎣   0  2.08230 ⎦\n"),
        "{at}"
    );
    for key in [text, render::markdown(&a, 4), render::latex(&a, 4)] {
        assert!(!key.contains("16658361"), "{key}");
        assert!(!key.contains("288354361"), "{key}");
    }
}
