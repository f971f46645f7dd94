//! The free response of `[initial]`: exact forms worked by hand (the modal initial values
//! q_r(0) = phi_r^T M x(0) / m_r), the numbers, the self-check, and the errors.

use crate::common;
use common::{ex, solve};
use mdof_analysis::Motion;
use mdof_analysis::{analyse, Lumped};
use mdof_input::Problem;
use serde_json::Value;

fn from_text(text: &str) -> Lumped {
    let p: Problem = text.parse().unwrap_or_else(|d| panic!("{d}"));
    common::lumped(analyse(p).unwrap_or_else(|d| panic!("{d}")))
}

fn json(a: &Lumped) -> Value {
    serde_json::from_str(&mdof::render::json(&common::whole(a))).unwrap()
}

#[test]
fn two_masses_released_from_rest_beat_at_their_two_frequencies() {
    // modes (1, 1) at omega = 10 and (1, -1) at 10 sqrt(3); m_r = 2; q_r(0) = 0.01 / 2
    let a = solve("released-two-masses");
    let f = a.free.as_ref().expect("a free response");
    let exact = f.exact.as_ref().expect("exact x(t)");
    assert_eq!(exact[0], ex("cos(10*t)/200 + cos(10*sqrt(3)*t)/200"));
    assert_eq!(exact[1], ex("cos(10*t)/200 - cos(10*sqrt(3)*t)/200"));
    assert_eq!(f.modes.len(), 2);
    for (r, m) in f.modes.iter().enumerate() {
        assert!((m.a - 0.005).abs() < 1e-15, "a_{} = {}", r + 1, m.a);
        assert_eq!(m.b, 0.0);
        assert_eq!(m.a_exact.as_ref(), Some(&ex("1/200")));
    }
    assert_eq!(f.modes[0].motion, Motion::Oscillating { omega: 10.0 });
    assert!(f.residual.unwrap() < 1e-14);
    // the plot: three periods of the slowest mode, starting at x(0)
    let (t0, x0) = &f.samples[0];
    assert_eq!(*t0, 0.0);
    assert!((x0[0] - 0.01).abs() < 1e-15 && x0[1].abs() < 1e-15);
    let span = f.samples.last().unwrap().0;
    assert!((span - 3.0 * 2.0 * std::f64::consts::PI / 10.0).abs() < 1e-12);

    let j = json(&a);
    let fr = &j["free_response"];
    assert_eq!(fr["displacements"], serde_json::json!(["1/100", "0"]));
    assert_eq!(fr["modes"][1]["motion"], "oscillating");
    assert_eq!(fr["modes"][1]["a_exact"], "1/200");
    assert!((fr["modes"][1]["rate"].as_f64().unwrap() - 10.0 * 3f64.sqrt()).abs() < 1e-12);
}

#[test]
fn a_free_rotor_set_spinning_drifts_in_its_rigid_body_mode() {
    // modes (1, 1) rigid and (1, -1) at omega = sqrt(2 k / I) = 10 sqrt(2); m_r = 2 I.
    // theta1'(0) = 1 rad/s: q_r'(0) = 1/2, so q_1 = t/2 and q_2 = (1/2)/(10 sqrt 2) sin.
    let a = from_text(
        r#"
coordinates = ["th1", "th2"]
[parameters]
I = "1 kg m^2"
k = "100 N m/rad"
[energies]
kinetic = "1/2*I*th1'^2 + 1/2*I*th2'^2"
potential = "1/2*k*(th2 - th1)^2"
[initial]
velocities = { th1 = "1 rad/s" }
"#,
    );
    let f = a.free.as_ref().unwrap();
    assert_eq!(f.modes[0].motion, Motion::Rigid);
    assert!((f.modes[0].b - 0.5).abs() < 1e-14);
    assert!((f.modes[1].b - 0.5 / (10.0 * 2f64.sqrt())).abs() < 1e-14);
    let exact = f.exact.as_ref().unwrap();
    assert_eq!(exact[0], ex("t/2 + sqrt(2)/40*sin(10*sqrt(2)*t)"));
    assert_eq!(exact[1], ex("t/2 - sqrt(2)/40*sin(10*sqrt(2)*t)"));
    let text = mdof::render::text(&common::whole(&a), 6);
    assert!(text.contains("rigid-body mode moves as"), "{text}");
}

#[test]
fn symbolic_initial_conditions_give_x_of_t_in_the_parameters() {
    let a = from_text(
        r#"
coordinates = ["x1", "x2"]
[parameters]
m = {}
k = {}
X = { description = "the initial displacement of mass 1" }
[energies]
kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
potential = "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2"
[initial]
displacements = { x1 = "X" }
"#,
    );
    let f = a.free.as_ref().unwrap();
    assert!(!f.exact_at_values);
    assert!(f.modes.is_empty(), "no numbers without values");
    let exact = f.exact.as_ref().unwrap();
    assert_eq!(
        exact[0],
        ex("X/2*cos(sqrt(k/m)*t) + X/2*cos(sqrt(3*k/m)*t)")
    );
    let j = json(&a);
    assert_eq!(j["free_response"]["modes"], serde_json::json!([]));
    assert!(j["free_response"]["residual"].is_null());
    // the key's exact a_r, b_r are in the JSON too: q_r(0) = X/2 for both modes, at rest
    assert_eq!(
        j["free_response"]["modal_exact"],
        serde_json::json!([{"mode": 1, "a": "X/2", "b": "0"}, {"mode": 2, "a": "X/2", "b": "0"}])
    );
}

#[test]
fn proportional_damping_decays_each_mode_at_its_own_rate() {
    // dampers c = k/100 beside each spring: C = K/100, zeta_r = omega_r / 200
    let a = from_text(
        r#"
coordinates = ["x1", "x2"]
[parameters]
m = "1 kg"
k = "100 N/m"
c = "1 N s/m"
[energies]
kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
potential = "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2"
dissipation = "1/2*c*x1'^2 + 1/2*c*(x2' - x1')^2 + 1/2*c*x2'^2"
[initial]
displacements = { x1 = "10 mm" }
"#,
    );
    let f = a.free.as_ref().unwrap();
    assert!(f.exact.is_none(), "no exact x(t) with damping");
    for (m, omega) in f.modes.iter().zip([10.0, 10.0 * 3f64.sqrt()]) {
        let Motion::Damped {
            omega: w,
            zeta,
            damped,
        } = m.motion
        else {
            panic!("{:?}", m.motion)
        };
        assert!((w - omega).abs() < 1e-12);
        assert!((zeta - omega / 200.0).abs() < 1e-12);
        assert!((damped - omega * (1.0 - zeta * zeta).sqrt()).abs() < 1e-12);
        assert!((m.b - zeta * omega * m.a / damped).abs() < 1e-15);
    }
    assert!(f.residual.unwrap() < 1e-14);
}

#[test]
fn initial_conditions_are_checked_where_they_are_written() {
    let base = r#"
coordinates = ["x1", "x2"]
[parameters]
m = "1 kg"
k = "100 N/m"
[energies]
kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
potential = "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2"
"#;
    let cases = [
        (
            "[initial]\ndisplacements = { x3 = \"1 mm\" }",
            "`x3` is not a coordinate",
        ),
        (
            "[initial]\ndisplacements = { x1 = \"1 kg\" }",
            "`kg` is not the unit of a displacement",
        ),
        (
            "[initial]\nvelocities = { x1 = \"1 mm\" }",
            "`mm` is not the unit of a velocity",
        ),
        (
            "[initial]\nvelocity = { x1 = 1 }",
            "did you mean `velocities`?",
        ),
        (
            "[initial]\ndisplacements = { x1 = \"x2\" }",
            "cannot depend on the coordinate `x2`",
        ),
        ("[initial]", "gives neither displacements nor velocities"),
        (
            "[initial]\ndisplacements = 5",
            "must be a table of coordinates",
        ),
    ];
    for (section, expected) in cases {
        let text = format!("{base}{section}\n");
        let d = text
            .parse::<Problem>()
            .err()
            .unwrap_or_else(|| panic!("accepted: {section}"));
        let shown = d.to_string();
        assert!(shown.contains(expected), "{section}: {shown}");
        assert!(shown.contains("problem.toml:"), "{shown}");
    }
}

/// The diagnostic of a problem refused, checked to name `expected` at the line and column
/// of `at` in the file.
fn refused_at(text: &str, at: &str, expected: &str) -> String {
    let d = text
        .parse::<Problem>()
        .err()
        .unwrap_or_else(|| panic!("accepted: {text}"));
    let shown = d.to_string();
    let offset = text
        .find(at)
        .unwrap_or_else(|| panic!("{at} not in the text"));
    let line = text[..offset].matches('\n').count() + 1;
    let column = offset - text[..offset].rfind('\n').map_or(0, |n| n + 1) + 1;
    assert!(shown.contains(expected), "{shown}");
    assert!(
        shown.contains(&format!("problem.toml:{line}:{column}")),
        "{line}:{column}: {shown}"
    );
    shown
}

const TRANSLATION: &str = r#"
coordinates = ["x1", "x2"]
[parameters]
m = "1 kg"
k = "100 N/m"
[energies]
kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
potential = "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2"
[initial]
"#;

#[test]
fn initial_values_have_the_dimension_of_their_coordinate() {
    let angle = format!("{TRANSLATION}displacements = {{ x1 = \"2 deg\" }}\n");
    let shown = refused_at(
        &angle,
        "\"2 deg\"",
        "`2 deg` is an angle (rad), but `x1` is a length",
    );
    assert!(shown.contains("in m or mm"), "{shown}");
    let rate = format!("{TRANSLATION}velocities = {{ x2 = \"2 rad/s\" }}\n");
    let shown = refused_at(&rate, "\"2 rad/s\"", "initial velocity must be a velocity");
    assert!(shown.contains("in m/s"), "{shown}");
    // the same units are right for a rotation
    let rotor = r#"
coordinates = ["th1", "th2"]
[parameters]
I = "1 kg m^2"
k = "100 N m/rad"
[energies]
kinetic = "1/2*I*th1'^2 + 1/2*I*th2'^2"
potential = "1/2*k*th1^2 + 1/2*k*(th2 - th1)^2"
[initial]
"#;
    let ok = format!(
        "{rotor}displacements = {{ th1 = \"2 deg\" }}\nvelocities = {{ th2 = \"2 rad/s\" }}\n"
    );
    let a = from_text(&ok);
    let f = a.free.as_ref().unwrap();
    assert_eq!(f.x0_exact[0], ex("pi/90"));
    assert_eq!(f.v0_exact[1], ex("2"));
    let length = format!("{rotor}displacements = {{ th1 = \"1 mm\" }}\n");
    refused_at(
        &length,
        "\"1 mm\"",
        "`th1` is an angle, so its initial displacement must be an angle",
    );
    // an expression of parameters has their dimension
    let by_parameter = format!(
        "{}X0 = \"3 deg\"\n{}displacements = {{ x1 = \"2*X0\" }}\n",
        &TRANSLATION[..TRANSLATION.find("[energies]").unwrap()],
        &TRANSLATION[TRANSLATION.find("[energies]").unwrap()..]
    );
    refused_at(&by_parameter, "\"2*X0\"", "`2*X0` is an angle");
    // without units the coordinates' dimensions are unknown, and the value is taken as given
    let unitless = angle.replace("\"1 kg\"", "1").replace("\"100 N/m\"", "100");
    let a = from_text(&unitless);
    assert_eq!(a.free.as_ref().unwrap().x0_exact[0], ex("pi/90"));
}

#[test]
fn initial_values_floating_point_cannot_hold_are_refused() {
    for (value, expected) in [
        (
            "1e400 m",
            "the initial displacement of `x1` is too large for the numeric solution (about 1e400)",
        ),
        (
            "1e150 m",
            "too large for the numeric solution (about 1e150)",
        ),
        (
            "1e-400 m",
            "too small for the numeric solution (about 1e-400)",
        ),
    ] {
        let text = format!("{TRANSLATION}displacements = {{ x1 = \"{value}\" }}\n");
        refused_at(&text, &format!("\"{value}\""), expected);
    }
    let text = format!("{TRANSLATION}velocities = {{ x2 = \"-2e308 m/s\" }}\n");
    refused_at(
        &text,
        "\"-2e308 m/s\"",
        "the initial velocity of `x2` is too large",
    );
}

#[test]
fn a_free_response_beyond_floating_point_is_not_given_nor_checked() {
    // M x(0) = 1e350 overflows, although each value is finite
    let text = TRANSLATION
        .replace("\"1 kg\"", "\"1e300 kg\"")
        .replace("\"100 N/m\"", "\"1e302 N/m\"")
        + "displacements = { x1 = \"1e50 m\" }\n";
    let a = from_text(&text);
    let f = a.free.as_ref().unwrap();
    assert_eq!(f.unavailable, Some(mdof_analysis::Unavailable::Overflow));
    assert!(f.modes.is_empty() && f.samples.is_empty() && f.residual.is_none());
    for shown in [
        mdof::render::text(&common::whole(&a), 6),
        mdof::render::json(&common::whole(&a)),
    ] {
        let words = shown.split(|c: char| !c.is_alphanumeric());
        assert!(
            words
                .map(str::to_lowercase)
                .all(|w| w != "nan" && w != "inf" && w != "infinity"),
            "{shown}"
        );
        assert!(!shown.contains("reproduces"), "{shown}");
        assert!(shown.contains("leave floating point"), "{shown}");
    }
    assert!(json(&a)["notes"]
        .as_array()
        .unwrap()
        .iter()
        .any(|n| n["code"] == "overflow" && n["path"] == "free_response.modes"));
}

#[test]
fn long_histories_are_broken_at_plus_and_minus_into_rows_of_the_line_width() {
    use mdof_report::block::Block;
    use mdof_report::render::tex::{visible_width, Tex, LINE_WIDTH};
    let path = format!(
        "{}/tests/problems/free-response-long.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let a = analyse(Problem::load(&path).unwrap()).unwrap();
    let cx = mdof_report::steps::Context::default();
    let doc = mdof_report::document::build(&a, &cx);
    let tex = Tex { digits: 4 };
    let display = doc
        .solution
        .iter()
        .find_map(|b| match b {
            Block::Display(lines) if tex.display(lines).contains("x_{1} \\left(t\\right)") => {
                Some(lines.clone())
            }
            _ => None,
        })
        .expect("the display of x(t)");
    // x1 = exact, then ~ numbers over two rows; the same for x2
    assert_eq!(display.len(), 6, "{display:?}");
    for row in tex.lines(&display) {
        assert!(visible_width(&row) <= LINE_WIDTH, "{row}");
    }
    let text = mdof::render::text(&a, 6);
    assert!(
        text.contains("~ 0.00250000 cos(10 t) + 0.0100000 sin(10 t)\n"),
        "{text}"
    );
    assert!(
        text.contains("  - 0.00750000 cos(17.3205 t) + 0.00577350 sin(17.3205 t)\n"),
        "{text}"
    );
}

#[test]
fn a_body_with_close_frequencies_is_plotted_over_its_beat_in_metres_and_radians() {
    // K = [4.5 0.75; 0.75 5.025]: omega = 1.992 and 2.357 rad/s, a beat of 2 pi / 0.365 s
    let path = format!(
        "{}/tests/problems/bounce-pitch-beat.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let a = common::lumped(analyse(Problem::load(&path).unwrap()).unwrap());
    let f = a.free.as_ref().expect("a free response");
    let omegas: Vec<f64> = f
        .modes
        .iter()
        .map(|m| match m.motion {
            Motion::Oscillating { omega } => omega,
            _ => panic!("undamped"),
        })
        .collect();
    let (mean, half) = (
        (4.5 + 5.025) / 2.0,
        (0.2625f64.powi(2) + 0.75f64.powi(2)).sqrt(),
    );
    assert!((omegas[0] - (mean - half).sqrt()).abs() < 1e-9);
    assert!((omegas[1] - (mean + half).sqrt()).abs() < 1e-9);
    let beat = 2.0 * std::f64::consts::PI / (omegas[1] - omegas[0]);
    assert!((beat - 17.2).abs() < 0.1, "{beat}");
    assert_eq!(f.beat, Some(beat));
    let span = f.samples.last().unwrap().0;
    assert!((span - beat).abs() < 1e-12);
    // the samples resolve the faster oscillation: at least 24 a period
    let dt = f.samples[1].0 - f.samples[0].0;
    assert!(dt <= 2.0 * std::f64::consts::PI / omegas[1] / 24.0 + 1e-12);

    // the figure: y in metres above theta in radians, on a time axis ending at the data's
    // end, the caption naming the beat
    let doc = mdof_report::document::build(&common::whole(&a), &Default::default());
    let html = mdof_report::render::html::Html { digits: 4 }.blocks(&doc.solution);
    let figure = html
        .split("<figure")
        .find(|f| f.contains("The free response"))
        .expect("the free response's figure");
    assert!(figure.contains(">displacement (m)</text>"));
    assert!(figure.contains(">rotation (rad)</text>"));
    assert!(!figure.contains("SI"));
    assert!(figure.contains("over one period of the beat of its two closest frequencies (17.2 s)"));
    // the mode shapes: the body displaced, its node ringed, moving
    let modes = html
        .split("<figure")
        .find(|f| f.contains("<figcaption>Mode shapes"))
        .expect("the mode shapes");
    assert!(modes.starts_with(r#" class="mode-shapes""#));
    assert!(modes.contains("the body displaced"));
    assert!(modes.contains("<animate attributeName=\"points\""));
}
