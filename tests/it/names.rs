//! Issue 26, "nodes with their place" and "names and units": each example of the issue as
//! the exact string the key prints (Markdown, the format the keys are reviewed in) or the
//! exact JSON, so that a change back to "0.784885 of the way", `h = H e^{j omega t}` or
//! `\mathrm{ma}` fails here.

use serde_json::Value;
use std::process::Command;

/// `mdof solve PATH --format FORMAT`, as a student's key is written.
fn solve(path: &str, format: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["solve", path, "--format", format])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    String::from_utf8(out.stdout).unwrap()
}

fn has(text: &str, want: &str) {
    assert!(text.contains(want), "missing\n{want}\nin the output");
}

fn lacks(text: &str, unwanted: &str) {
    assert!(!text.contains(unwanted), "still prints\n{unwanted}");
}

#[test]
fn a_shafts_nodes_are_metres_from_the_clamp() {
    // sections of k = G J/L, L = 0.8 m: the discs at 0.8, 1.6 and 2.4 m from the clamp
    let md = solve("problems/clamped-rotor-three-discs.toml", "md");
    has(
        &md,
        "- **Mode 2:** between $\\theta_{2}$ and $\\theta_{3}$, $2.000\\ \\mathrm{m}$ from the clamp.",
    );
    has(
        &md,
        "- **Mode 3:** between $\\theta_{1}$ and $\\theta_{2}$, $1.373\\ \\mathrm{m}$ from the clamp; between $\\theta_{2}$ and $\\theta_{3}$, $2.233\\ \\mathrm{m}$ from the clamp.",
    );
    lacks(&md, "of the way");
    let json: Value =
        serde_json::from_str(&solve("problems/clamped-rotor-three-discs.toml", "json")).unwrap();
    let node = &json["mode_shapes"]["nodes"][1][0];
    assert_eq!(node["after"], 2);
    assert_eq!(node["fraction"], 0.5);
    assert_eq!(node["position"], 2.0);
    assert_eq!(node["unit"], "m");
    assert_eq!(node["from"], "the clamp");
}

#[test]
fn a_beams_nodes_are_metres_from_its_support() {
    let md = solve("problems/shaft-three-loads.toml", "md");
    has(
        &md,
        "- **Mode 2:** between $x_{1}$ and $x_{2}$, $0.5705\\ \\mathrm{m}$ from the left support.",
    );
    let md = solve("problems/cantilever-accelerometer.toml", "md");
    has(
        &md,
        "- **Mode 2:** between $x_{3}$ and $x_{4}$, $0.4344\\ \\mathrm{m}$ from the clamp.",
    );
}

#[test]
fn a_chains_nodes_name_the_masses_either_side() {
    let md = solve("problems/three-sledges.toml", "md");
    has(
        &md,
        "- **Mode 3:** between $x_{1}$ and $x_{2}$ (the masses $2 M$ and $M$), $0.2$ of the way from $x_{1}$; between $x_{2}$ and $x_{3}$ (the masses $M$ and $2 M$), $0.8$ of the way from $x_{2}$.",
    );
}

#[test]
fn a_rigid_bodys_node_is_metres_from_the_centre_of_mass() {
    let md = solve("problems/car-bounce-pitch-damped.toml", "md");
    has(
        &md,
        "The nodes, the points of the body that do not move: where its displacement $y + d \\theta$ vanishes, $d$ measured from the centre of mass:",
    );
    has(
        &md,
        "- **Mode 1:** $1.850\\ \\mathrm{m}$ from the centre of mass, on the side a positive $\\theta$ raises ($d = \\frac{- Y}{\\Theta} = 1.850\\ \\mathrm{m}$).",
    );
    has(
        &md,
        "- **Mode 2:** $0.9010\\ \\mathrm{m}$ from the centre of mass, on the side a positive $\\theta$ lowers ($d = \\frac{- Y}{\\Theta} = -0.9010\\ \\mathrm{m}$).",
    );
    lacks(&md, "from the reference point");
    // a pure pitch turns about the centre of mass itself
    let md = solve("problems/aircraft-runway.toml", "md");
    has(
        &md,
        "- **Mode 1:** at the centre of mass: the body turns about it.",
    );
    let json: Value =
        serde_json::from_str(&solve("problems/car-bounce-pitch-damped.toml", "json")).unwrap();
    let node = &json["mode_shapes"]["nodes"][0][0];
    assert_eq!(node["unit"], "m");
    assert_eq!(node["from"], "the centre of mass");
    assert!((node["position"].as_f64().unwrap() - 1.850).abs() < 5e-4);
}

#[test]
fn a_base_motion_keeps_its_own_name_and_an_amplitude_not_taken() {
    // y is the support's name: its amplitude is Y, and H stays the receptance
    let md = solve("tests/problems/base-motion-y.toml", "md");
    has(
        &md,
        "The base motion $y$ is harmonic, $y = Y e^{j \\omega t}$.",
    );
    has(
        &md,
        "its terms in the equations of motion are the forces $\\{b\\}_{y} \\left(\\omega\\right) Y$, with $\\{b\\}_{y} = \\frac{\\partial f}{\\partial y} + j \\omega \\frac{\\partial f}{\\partial \\dot{y}} - \\omega^{2} \\frac{\\partial f}{\\partial \\ddot{y}}$. The ratio $\\frac{X}{Y}$ is a transmissibility:",
    );
    // h: H is the receptance, so the amplitude is H_0
    let md = solve("problems/shear-building-ground.toml", "md");
    has(
        &md,
        "The base motion $h$ is harmonic, $h = H_{0} e^{j \\omega t}$.",
    );
    let md = solve("problems/aircraft-runway.toml", "md");
    has(
        &md,
        "The base motions $h_{1} \\text{, } h_{2}$ are harmonic, $h_{1} = H_{1} e^{j \\omega t}$, $h_{2} = H_{2} e^{j \\omega t}$.",
    );
    lacks(&md, "h = H e^{j \\omega t}");
}

#[test]
fn phases_are_in_degrees_and_amplitudes_in_the_forcing_frequency() {
    let md = solve("problems/vibration-absorber.toml", "md");
    has(
        &md,
        "x_{1} \\left(t\\right) &= -\\frac{\\sin\\left(60 t\\right)}{1600} \\approx 0.0006250 \\sin \\left(60 t + 180.0^{\\circ}\\right)",
    );
    has(&md, "with the phase $\\phi = \\text{arg } X$ in degrees:");
    has(
        &md,
        "X_{x_{1}} &= \\frac{F_{0} k_{2} - F_{0} m_{2} \\Omega^{2}}{k_{1} k_{2} - \\left(k_{1} m_{2} + k_{2} m_{1} + k_{2} m_{2}\\right) \\Omega^{2} + m_{1} m_{2} \\Omega^{4}} \\approx -0.0006250",
    );
    let text = solve("problems/vibration-absorber.toml", "text");
    has(
        &text,
        "x1(t) = -sin(60*t)/1600 ~ 0.000625000 sin(60 t + 180.000°)",
    );
}

#[test]
fn headers_in_hertz_say_f_and_every_frequency_column_has_its_unit() {
    let md = solve("problems/aircraft-runway.toml", "md");
    has(
        &md,
        "| FRF | $f_{\\mathrm{peak}}$ (Hz) | $\\left\\lvert H \\right\\rvert_{\\mathrm{max}}$ | $f_{a}$, $f_{b}$ (Hz) | $\\zeta$ estimate | mode, $\\zeta$ |",
    );
    lacks(&md, "$\\omega_{\\mathrm{peak}}$ (Hz)");
}

#[test]
fn names_of_several_letters_are_one_italic_name() {
    let md = solve("problems/cantilever-accelerometer.toml", "md");
    has(
        &md,
        "\\left(\\frac{\\mathit{mB}}{8} + \\mathit{ma}\\right) \\ddot{x}_{4}",
    );
    lacks(&md, "\\mathrm{ma}");
    lacks(&md, "\\mathrm{mB}");
    let html = solve("problems/cantilever-accelerometer.toml", "html");
    has(&html, "<mi mathvariant=\"italic\">ma</mi>");
    has(&html, "<mi mathvariant=\"italic\">mB</mi>");
}

#[test]
fn notes_say_where_the_full_form_is_in_words() {
    let md = solve("problems/car-bounce-pitch-damped.toml", "md");
    has(
        &md,
        "so the mode is worked at the parameter values; its closed form is in the JSON file of this solution (what mdof solve writes in its json format).",
    );
    lacks(&md, "the JSON output");
}

#[test]
fn no_doubled_brackets() {
    let md = solve("problems/two-masses-three-springs.toml", "md");
    has(
        &md,
        "\\{X^{\\left(2\\right)}\\} = \\left(\\frac{\\sqrt{17} - 3}{4},\\ -1\\right) \\approx \\left(0.2808,\\ -1\\right)",
    );
    lacks(&md, "\\frac{\\left(\\sqrt{17} - 3\\right)}");
    let md = solve("problems/aircraft-runway.toml", "md");
    has(
        &md,
        "Z \\left(\\omega\\right) = \\begin{bmatrix} k_{1} + k_{2} - m \\omega^{2} + j \\left(c_{1} + c_{2}\\right) \\omega &",
    );
    lacks(&md, "j \\left(\\left(");
}

#[test]
fn omega_is_exact_when_it_is_a_rational_multiple_of_a_group() {
    let text = solve("tests/problems/omega-a-multiple.toml", "text");
    has(&text, "    omega_2 = sqrt(4*k/m) = 2*sqrt(k/m)\n");
    lacks(&text, "2.00000*sqrt");
    let md = solve("tests/problems/omega-a-multiple.toml", "md");
    has(
        &md,
        "\\omega_{2} &= \\sqrt{\\frac{4 k}{m}} = 2 \\sqrt{\\frac{k}{m}}",
    );
    // even powers come out of the root
    let text = solve("problems/pivoted-rod.toml", "text");
    has(&text, "    omega_1 = sqrt(a^2*k/(L^2*m)) = a/L*sqrt(k/m)\n");
    // a surd stays approximate beside the exact root
    let text = solve("problems/three-sledges.toml", "text");
    has(&text, "    omega_3 = sqrt(5*k/(2*M)) ~ 1.58114*sqrt(k/M)\n");
}

#[test]
fn a_problem_with_values_iterates_in_decimals() {
    let text = solve("problems/floor-beam-iteration.toml", "text");
    has(
        &text,
        "    [D] u_0 = (9.57961e-5, 0.000135789, 9.57961e-5) = 9.57961e-5*(1, 1.41748, 1), omega^2 ~ 10438.8\n",
    );
    lacks(&text, "6540281047/55661178316800");
}

#[test]
fn the_factors_keep_the_scaling_of_the_equation_above_them() {
    let text = solve("problems/floor-beam.toml", "text");
    has(
        &text,
        "Expanding the determinant and multiplying through by 7*L^9/9:\n    -35*L^9*m^3*lambda^3 + 20864*EI*L^6*m^2*lambda^2 - 2195456*EI^2*L^3*m*lambda + 12582912*EI^3 = 0\n\nIn factors over the rationals:\n    -(L^3*m*lambda - 128*EI)*(35*L^6*m^2*lambda^2 - 16384*EI*L^3*m*lambda + 98304*EI^2) = 0\n",
    );
    lacks(&text, "/(7*L^9) = 0");
}

#[test]
fn a_discriminant_that_factors_is_shown_in_its_factors() {
    let text = solve("tests/problems/double-pendulum-unequal.toml", "text");
    has(
        &text,
        "          = (m1 + m2)*(m1*(L1 - L2)^2 + m2*(L1 + L2)^2)\n",
    );
    // in LaTeX too: each factor led by a positive term, the second collected by the masses
    // with its coefficients squares, as (m1 + m2)[(m1 + m2)(L1 + L2)^2 - 4 m1 L1 L2] is
    let latex = solve("tests/problems/double-pendulum-unequal.toml", "tex");
    has(
        &latex,
        r" &= \left(m_{1} + m_{2}\right) \left(m_{1} {\left(L_{1} - L_{2}\right)}^{2} + m_{2} {\left(L_{1} + L_{2}\right)}^{2}\right)",
    );
}

#[test]
fn each_beam_coefficient_names_its_load_and_deflection_points() {
    let text = solve("problems/shaft-three-loads.toml", "text");
    has(
        &text,
        "    a_12 = 11*L^3/(768*E*I), from b*x*(L^2 - b^2 - x^2)/(6*EI*L), b = L - a, at a = L/2, x = L/4\n",
    );
    has(
        &text,
        "    a_13 = 7*L^3/(768*E*I), from b*x*(L^2 - b^2 - x^2)/(6*EI*L), b = L - a, at a = 3*L/4, x = L/4\n",
    );
}
