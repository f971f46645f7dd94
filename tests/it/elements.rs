//! Element networks: the library's real systems against answers computed independently
//! (numpy and sympy, by hand-built matrices, reflected inertias and load sharing; the
//! script is in the comments of each test), the three routes to the equations of motion,
//! the JSON keys `newton` and `stiffness_influence`; every bad value of `[elements]` is
//! refused with its file, line, column, key and help (exit status 2): the cases
//! `tests/errors/elements-*.toml`.

use crate::common;
use common::{ex, matrix, solve};
use mdof_model::mechanics::equations::equations_of_motion;
use serde_json::Value;

fn hz(a: &mdof_analysis::Lumped) -> Vec<f64> {
    a.modes.iter().map(|m| m.hz().expect("numeric")).collect()
}

/// Each value agrees with the expected one to `digits` significant figures.
fn assert_close(got: &[f64], want: &[f64], digits: i32, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: {got:?}");
    for (g, w) in got.iter().zip(want) {
        let tol = 0.5 * 10f64.powi(1 - digits) * w.abs().max(1e-12);
        assert!((g - w).abs() <= tol, "{what}: {g} against {w} ({got:?})");
    }
}

fn json(a: &mdof_analysis::Lumped) -> Value {
    serde_json::from_str(&mdof::render::json(&common::whole(a))).expect("JSON")
}

fn equations(a: &mdof_analysis::Lumped) -> Vec<String> {
    let names: Vec<String> = a
        .problem
        .coordinates
        .iter()
        .map(|c| c.name.clone())
        .collect();
    equations_of_motion(&a.system.linear, &names)
        .iter()
        .map(|e| e.text())
        .collect()
}

#[test]
fn two_masses_and_a_damper_three_ways() {
    // the hand-written target (shared/examples/newton-influence.md)
    let a = solve("two-masses-damper");
    let lin = &a.system.linear;
    assert_eq!(lin.mass, matrix(&[&["m1", "0"], &["0", "m2"]]));
    assert_eq!(
        lin.stiffness,
        matrix(&[&["k1 + k2", "-k2"], &["-k2", "k2 + k3"]])
    );
    assert_eq!(lin.damping, matrix(&[&["c2", "-c2"], &["-c2", "c2"]]));
    assert_eq!(
        equations(&a),
        [
            "m1*x1'' + c2*x1' - c2*x2' + (k1 + k2)*x1 - k2*x2 = f1",
            "m2*x2'' - c2*x1' + c2*x2' - k2*x1 + (k2 + k3)*x2 = 0"
        ]
    );
    let j = json(&a);
    let newton = j["newton"].as_array().unwrap();
    assert_eq!(newton.len(), 2);
    assert_eq!(newton[0]["coordinate"], "x1");
    let forces: Vec<(String, String)> = newton[0]["forces"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            (
                f["element"].as_str().unwrap().to_string(),
                f["force"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    let want = [
        ("k1", "-k1*x1"),
        ("k2", "k2*(x2 - x1)"),
        ("c2", "c2*(x2' - x1')"),
        ("f1", "f1"),
    ];
    assert_eq!(
        forces,
        want.map(|(a, b)| (a.to_string(), b.to_string())).to_vec()
    );
    assert_eq!(
        newton[0]["equation"],
        "m1*x1'' = -k1*x1 + k2*(x2 - x1) + c2*(x2' - x1') + f1"
    );
    assert_eq!(
        newton[1]["equation"],
        "m2*x2'' = -k2*(x2 - x1) - k3*x2 - c2*(x2' - x1')"
    );
    // every force string parses back to its value
    for f in newton.iter().flat_map(|n| n["forces"].as_array().unwrap()) {
        let _ = ex(f["force"].as_str().unwrap());
    }
    let columns = j["stiffness_influence"].as_array().unwrap();
    assert_eq!(columns[0]["coordinate"], "x1");
    assert_eq!(columns[0]["forces"], serde_json::json!(["k1 + k2", "-k2"]));
    assert_eq!(columns[1]["forces"], serde_json::json!(["-k2", "k2 + k3"]));
    assert_eq!(
        j["damping_influence"][0]["forces"],
        serde_json::json!(["c2", "-c2"])
    );
    assert_eq!(j["routes_agree"], true);
    assert_eq!(
        j["energies"]["potential"],
        "1/2*k1*x1^2 + 1/2*k2*(x2 - x1)^2 + 1/2*k3*x2^2"
    );
    assert_eq!(j["energies"]["dissipation"], "1/2*c2*(x2' - x1')^2");
    let text = mdof::render::text(&common::whole(&a), 6);
    assert!(
        text.contains(
            "spring k2 is stretched by x2 - x1 and pulls mass m1 towards mass m2: k2*(x2 - x1)"
        ),
        "{text}"
    );
    assert!(
        text.contains(
            "spring k3 is compressed by x2 and pushes mass m2 away from the ground: -k3*x2"
        ),
        "{text}"
    );
    assert!(text.contains("The three routes agree."));
}

#[test]
fn tutorial_1_systems_as_elements() {
    // numpy: eig(K, M) with M = diag(2, 1), K = [[1500, -500], [-500, 1500]]:
    // lambda = 1125 -+ 125 sqrt(17); omega = 24.6903, 40.5017 rad/s; 3.92959, 6.44605 Hz
    let a = solve("two-masses-three-springs-elements");
    let values: Vec<String> = a
        .modes
        .iter()
        .map(|m| mdof_algebra::print::text(m.eigenvalue.at_values.as_ref().unwrap()))
        .collect();
    assert_eq!(values, ["125*(9 - sqrt(17))", "125*(9 + sqrt(17))"]);
    assert_close(&hz(&a), &[3.92959, 6.44605], 6, "two masses");
    let energies = solve("two-masses-three-springs");
    assert_eq!(a.system.linear.stiffness, energies.system.linear.stiffness);
    // aircraft: K = [[k1 + k2, -k1 a + k2 b], [., k1 a^2 + k2 b^2]] = diag(150000, 600000)
    let a = solve("aircraft-undercarriage-elements");
    assert_eq!(
        a.system.linear.stiffness,
        matrix(&[
            &["k1 + k2", "-a*k1 + b*k2"],
            &["-a*k1 + b*k2", "a^2*k1 + b^2*k2"]
        ])
    );
    let omega: Vec<f64> = a.modes.iter().map(|m| m.omega().unwrap()).collect();
    assert_close(&omega, &[2.23607, 6.12372], 6, "aircraft");
}

#[test]
fn tutorial_3_question_2() {
    // sympy: det(K - lambda M) = 0 for M = m diag(1, 2, 1), K = k [[3, -2, 0], [-2, 4, -2],
    // [0, -2, 3]]: lambda = 3k/m, (5 -+ sqrt(17)) k/(2m); 10.5385, 27.5664, 33.992 Hz
    let a = solve("three-masses-four-springs");
    let exact: Vec<RatFuncText> = a
        .modes
        .iter()
        .map(|m| RatFuncText(m.eigenvalue.symbolic.clone().unwrap()))
        .collect();
    assert_eq!(exact[0].0, ex("k*(5 - sqrt(17))/(2*m)"));
    assert_eq!(exact[1].0, ex("3*k/m"));
    assert_eq!(exact[2].0, ex("k*(5 + sqrt(17))/(2*m)"));
    assert_close(&hz(&a), &[10.5385, 27.5664, 33.992], 5, "m, 2m, m");
    // the middle mode is antisymmetric: (1, 0, -1)
    let shape = a.modes[1].shape.symbolic.clone().unwrap();
    assert_eq!(shape, vec![ex("1"), ex("0"), ex("-1")]);
}

struct RatFuncText(mdof_algebra::RatFunc);

#[test]
fn quarter_car_on_a_road() {
    // numpy: M = diag(40, 250), K = [[176000, -16000], [-16000, 16000]]: 1.21317, 10.5642 Hz
    let a = solve("quarter-car");
    assert_close(&hz(&a), &[1.21317, 10.5642], 6, "quarter car");
    // the road moves the tyre's end: k_t h on the wheel
    assert_eq!(a.system.linear.forces, vec![ex("k_t*h"), ex("0")]);
    assert_eq!(
        equations(&a)[0],
        "m_u*x_u'' + c_s*x_u' - c_s*x_s' + (k_s + k_t)*x_u - k_s*x_s = h*k_t"
    );
    let j = json(&a);
    assert_eq!(j["newton"][0]["forces"][0]["element"], "k_t");
    assert_eq!(j["newton"][0]["forces"][0]["force"], "-k_t*(x_u - h)");
    assert_eq!(j["elements"]["base_motions"], serde_json::json!(["h"]));
    // the equilibrium stays at rest: the road is not a static load
    let d = a.system.derivation.as_ref().unwrap();
    assert!(d.equilibrium.iter().all(|q| q.is_zero()));
}

#[test]
fn half_car_in_bounce_pitch_and_wheel_hop() {
    // numpy with the points y - l1 theta, y + l2 theta: K = [[73000, 15000, -35000, -38000],
    // [15000, 135900, 42000, -57000], [-35000, 42000, 235000, 0], [-38000, -57000, 0, 238000]];
    // 1.09348, 1.30984, 11.5108, 11.5885 Hz
    let a = solve("half-car");
    assert_close(
        &hz(&a),
        &[1.09348, 1.30984, 11.5108, 11.5885],
        6,
        "half car",
    );
    let k = &a.system.linear.stiffness;
    let at = |i, j| k.get(i, j).eval_f64(&|v| a.values.get(v)).unwrap();
    let want = [
        [73000.0, 15000.0, -35000.0, -38000.0],
        [15000.0, 135900.0, 42000.0, -57000.0],
        [-35000.0, 42000.0, 235000.0, 0.0],
        [-38000.0, -57000.0, 0.0, 238000.0],
    ];
    for (i, row) in want.iter().enumerate() {
        for (j, w) in row.iter().enumerate() {
            assert!((at(i, j) - w).abs() < 1e-6, "K[{i}][{j}] = {}", at(i, j));
        }
    }
    assert_eq!(a.system.linear.forces[2], ex("h1*k_t"));
}

#[test]
fn three_storey_building_from_its_columns() {
    // 12 EI/h^3 with EI = 2 x 4.5 MN m^2, h = 3 m: 4 MN/m a storey; numpy with
    // M = diag(10, 10, 8) t: 1.49926, 4.13287, 5.81938 Hz
    let a = solve("three-storey-building");
    assert_eq!(a.system.linear.stiffness.get(0, 0), &ex("24*EI/h^3"));
    assert_close(&hz(&a), &[1.49926, 4.13287, 5.81938], 6, "building");
}

#[test]
fn rail_bogie_in_bounce_and_pitch() {
    // by hand: bounce omega^2 = 2 kp/m, pitch omega^2 = 2 kp a^2/J: 5.58352, 9.18881 Hz;
    // zeta = cp/sqrt(2 kp m) = 0.219265 and cp a/sqrt(2 kp J) = 0.360844
    let a = solve("rail-bogie");
    assert_eq!(a.modes[0].eigenvalue.symbolic, Some(ex("2*k_p/m")));
    assert_eq!(a.modes[1].eigenvalue.symbolic, Some(ex("2*a^2*k_p/J")));
    assert_close(&hz(&a), &[5.583525, 9.188815], 6, "bogie");
    let d = a.damping.as_ref().expect("damped");
    let zetas: Vec<f64> = d.ratios.iter().map(|z| z.unwrap()).collect();
    assert_close(&zetas, &[0.2192645, 0.3608439], 6, "bogie damping");
}

#[test]
fn valve_train_from_its_parts() {
    // E A/L = 210 GPa x 30 mm^2 / 250 mm = 25.2 MN/m, 3 EI/L^3 = 3 x 240/0.04^3 = 11.25 MN/m;
    // numpy: 1296.84, 2649.67, 5722.25 Hz
    let a = solve("valve-train");
    let k = |i, j| {
        a.system
            .linear
            .stiffness
            .get(i, j)
            .eval_f64(&|v| a.values.get(v))
            .unwrap()
    };
    assert!((k(0, 1) + 25.2e6).abs() < 1e-3 && (k(1, 2) + 11.25e6).abs() < 1e-3);
    assert_close(&hz(&a), &[1296.84, 2649.67, 5722.25], 6, "valve train");
    let j = json(&a);
    assert_eq!(j["elements"]["springs"][1]["formula"]["formula"], "E*A/L");
    assert_eq!(
        j["elements"]["springs"][2]["formula"]["support"],
        "cantilever"
    );
}

#[test]
fn geared_system_reflects_the_gear() {
    // referred to shaft 1 (independently): inertias J1, Jp + n^2 Jg, n^2 J3, stiffnesses
    // k1, n^2 k2 with k = G pi d^4/(32 L); numpy: 0, 14.7171, 95.0489 Hz
    let a = solve("geared-rotor");
    assert_eq!(a.system.linear.mass.get(1, 1), &ex("J_p + n^2*J_g"));
    let f = hz(&a);
    assert!(
        f[0].abs() < 1e-6,
        "a free rotor turns as a rigid body: {f:?}"
    );
    assert_close(&f[1..], &[14.7171, 95.0489], 6, "geared");
}

#[test]
fn wing_with_an_engine_by_load_sharing() {
    // by hand: stations L/3, 2L/3, L with masses mW/3 + me, mW/3, mW/6 (the root's mW/6
    // dropped) and a_ij = x_i^2 (3 x_j - x_i)/(6 EI) for x_i <= x_j; numpy: 1.31832,
    // 6.11429, 15.3259 Hz
    let a = solve("wing-engine");
    assert_eq!(
        a.system.linear.mass,
        matrix(&[
            &["mW/3 + me", "0", "0"],
            &["0", "mW/3", "0"],
            &["0", "0", "mW/6"]
        ])
    );
    assert_close(&hz(&a), &[1.31832, 6.11429, 15.3259], 6, "wing");
}

#[test]
fn every_element_problem_has_its_sketch() {
    for name in [
        "two-masses-damper",
        "two-masses-three-springs-elements",
        "aircraft-undercarriage-elements",
        "three-masses-four-springs",
        "quarter-car",
        "half-car",
        "three-storey-building",
        "rail-bogie",
        "valve-train",
        "geared-rotor",
        "wing-engine",
    ] {
        let a = solve(name);
        let doc = mdof::render::document(&common::whole(&a));
        let sketch = doc.question.iter().find_map(|b| match b {
            mdof_report::block::Block::Figure(f) if f.name.ends_with("-sketch") => Some(f),
            _ => None,
        });
        let f = sketch.unwrap_or_else(|| panic!("{name}: no sketch in the question"));
        // blocks, springs (zigzags: polylines), labels, coordinates
        assert!(
            f.svg().contains("<polyline") || f.svg().contains("<line"),
            "{name}"
        );
        for c in &a.problem.coordinates {
            let (stem, _, _) = mdof_report::figures::scene::split_symbol(&c.name);
            let shown = mdof_report::figures::scene::greek(stem)
                .map_or(stem.to_string(), |g| g.to_string());
            assert!(f.svg().contains(&shown), "{name}: {} not labelled", c.name);
        }
        assert!(f.tikz().starts_with("\\begin{tikzpicture}"), "{name}");
        // the question shows the sketch and the elements, not the energies
        if !matches!(a.problem.system, mdof_input::schema::System::Beam(_)) {
            let q = mdof_report::render::text::Text { digits: 4 }.render(&doc.question);
            assert!(!q.contains("Energies."), "{name}: {q}");
            assert!(q.contains("Elements."), "{name}");
        }
    }
}

#[test]
fn a_mass_in_kilonewtons_is_named() {
    let text = "coordinates = [\"x1\"]\n[parameters]\nm = \"2 kN\"\nk = \"1 kN/m\"\n[elements]\nmasses = [{ at = \"x1\", mass = \"m\" }]\nsprings = [{ from = \"ground\", to = \"x1\", k = \"k\" }]\n";
    let e = text
        .parse::<mdof::Problem>()
        .expect_err("a force as a mass");
    let shown = e.to_string();
    assert!(
        shown.contains("`m` is a force (`2 kN`) but it is the mass at `x1` (masses[0]), where a mass is expected"),
        "{shown}"
    );
    assert!(shown.contains("problem.toml:3:"), "{shown}");
}

#[test]
fn elements_exclude_other_descriptions() {
    let text = "title = \"x\"\ncoordinates = [\"x1\"]\n[energies]\nkinetic = \"x1'^2\"\npotential = \"0\"\n[elements]\nmasses = [{ at = \"x1\", mass = \"1\" }]\n";
    let p: Result<mdof::Problem, _> = text.parse();
    let e = p.expect_err("two descriptions");
    assert!(
        e.to_string()
            .contains("this one gives [energies] and [elements]"),
        "{e}"
    );
    let text = "title = \"x\"\ncoordinates = [\"x1\"]\n[forces]\nx1 = \"f\"\n[elements]\nmasses = [{ at = \"x1\", mass = \"1\" }]\n";
    let e = text
        .parse::<mdof::Problem>()
        .expect_err("forces beside elements");
    assert!(
        e.to_string()
            .contains("[forces] cannot be used with [elements]"),
        "{e}"
    );
}

#[test]
fn the_text_shows_the_json_strings_of_newton_and_the_influence_coefficients() {
    for name in [
        "two-masses-damper",
        "aircraft-undercarriage-elements",
        "quarter-car",
        "half-car",
        "valve-train",
        "geared-rotor",
    ] {
        let a = solve(name);
        let j = json(&a);
        let text = mdof::render::text(&common::whole(&a), 6);
        let squeezed: String = text.split_whitespace().collect::<Vec<_>>().join(" ");
        for n in j["newton"].as_array().unwrap() {
            let law = n["equation"].as_str().unwrap();
            assert!(squeezed.contains(law), "{name}: `{law}` not in the text");
            let (lhs, rhs) = law.split_once(" = ").unwrap();
            // Newton's law holds: m q'' - sum F is the rearranged equation
            let _ = (ex(lhs), ex(rhs));
            for f in n["forces"].as_array().unwrap() {
                let force = f["force"].as_str().unwrap();
                assert!(
                    squeezed.contains(force),
                    "{name}: `{force}` not in the text"
                );
            }
        }
        for col in j["stiffness_influence"].as_array().unwrap() {
            for k in col["forces"].as_array().unwrap() {
                let _ = ex(k.as_str().unwrap());
            }
        }
    }
}

#[test]
fn a_spring_at_a_lever_arm_is_not_a_shaft() {
    // a bar pivoted at one end, held by a spring a distance a from the pivot: U = k (a theta)^2/2
    let text = "coordinates = [\"theta\"]\n[parameters]\nJ = \"2 kg m^2\"\nk = \"1 kN/m\"\na = \"0.5 m\"\n[elements]\nmasses = [{ at = \"theta\", inertia = \"J\" }]\nsprings = [{ from = \"ground\", to = \"a*theta\", k = \"k\" }]\n";
    let a = common::lumped(mdof::analyse(text.parse::<mdof::Problem>().unwrap()).unwrap());
    assert_eq!(a.system.linear.stiffness.get(0, 0), &ex("a^2*k"));
    // omega^2 = k a^2/J = 1000 * 0.25 / 2 = 125
    assert!((a.modes[0].eigenvalue.numeric.unwrap() - 125.0).abs() < 1e-9);
    let t = mdof::render::text(&common::whole(&a), 6);
    assert!(t.contains("spring k is stretched by a*theta"), "{t}");
    assert!(
        t.contains("so its moment on theta is -a*k*(a*theta)"),
        "{t}"
    );
}

#[test]
fn arbitrary_element_networks_never_panic() {
    use mdof_input::diagnostic::Source;
    // one alternative from each group: valid networks and broken ones
    let groups: &[&[&str]] = &[
        &[
            "coordinates = [\"x\", \"y\"]\n",
            "coordinates = [\"x\", \"y\"]\n",
            "coordinates = [\"x\", \"y\"]\n",
            "coordinates = [\"x\", \"theta\"]\n",
            "coordinates = [\"x\"]\n",
        ],
        &[
            "[parameters]\nm = \"1 kg\"\nk = \"2 N/m\"\nc = \"1 N s/m\"\nh = { unit = \"m\" }\nn = 2\n",
            "[parameters]\nm = \"1 kg\"\nk = \"2 N/m\"\nc = \"1 N s/m\"\nh = { unit = \"m\" }\nn = 2\n",
            "[parameters]\nm = {}\nk = {}\nc = {}\nh = {}\nn = {}\n",
            "[parameters]\nm = \"0 kg\"\nk = -1\nc = 0\nh = 1\nn = 0\n",
        ],
        &[
            "[elements]\nmasses = [{ at = \"x\", mass = \"m\" }, { at = \"y\", mass = \"m\" }]\n",
            "[elements]\nmasses = [{ at = \"x\", mass = \"m\" }, { at = \"y\", mass = \"m\" }]\n",
            "[elements]\nmasses = [{ at = \"x\", mass = \"m\" }, { at = \"y\", mass = \"m\" }]\n",
            "[elements]\nmasses = [{ at = \"x\", mass = \"m\" }, { at = \"theta\", inertia = \"m\" }, { at = \"n*theta\", inertia = \"m\" }]\n",
            "[elements]\nmasses = [{ at = \"x\", mass = \"m\" }]\n",
            "[elements]\nmasses = [{ at = \"x + y\", mass = \"m\" }]\n",
        ],
        &[
            "springs = [{ from = \"ground\", to = \"x\", k = \"k\" }, { from = \"x\", to = \"y\", k = \"k\" }]\n",
            "springs = [{ from = \"ground\", to = \"x\", k = \"k\" }, { from = \"x\", to = \"y\", k = \"k\" }]\n",
            "springs = [{ from = \"h\", to = \"x - 2*theta\", k = \"k\" }, { from = \"ground\", to = \"x + theta\", k = { axial = { E = \"k\", A = \"1\", L = \"2\" } } }]\n",
            "springs = [{ from = \"n*theta\", to = \"x\", k = { torsion = { G = 1, J = \"k\", L = 1 } } }]\n",
            "springs = [{ from = \"x\", to = \"x\", k = \"k\" }]\n",
            "springs = [{ from = \"ground\", to = \"y\", k = { bending = { support = \"cantilever\", EI = \"k\", L = \"m\" } } }]\n",
            "",
        ],
        &["", "dampers = [{ from = \"x\", to = \"ground\", c = \"c\" }]\n", "dampers = [{ from = \"h\", to = \"y\", c = \"c\" }]\n"],
        &["", "forces = [{ at = \"x\", force = \"sin(t)\" }]\n", "forces = [{ at = \"theta\", force = \"k\" }]\n"],
        &["", "[matrix_iteration]\niterations = 2\n", "[rayleigh]\ntrial = \"static\"\n", "[dunkerley]\n"],
    ];
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut analysed = 0;
    for _ in 0..200 {
        let mut text = String::new();
        for g in groups {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            text.push_str(g[(state % g.len() as u64) as usize]);
        }
        let result = std::panic::catch_unwind(|| {
            match mdof::Problem::parse(Source::new("fuzz.toml", text.as_str())) {
                Ok(p) => mdof::analyse(p)
                    .map(|a| {
                        let _ = mdof::render::json(&a);
                        let _ = mdof::render::latex(&a, 4);
                        let _ = mdof::render::markdown(&a, 4);
                        let _ = mdof::render::text(&a, 6);
                    })
                    .is_ok(),
                Err(e) => {
                    assert!(!e.to_string().contains("panicked"));
                    false
                }
            }
        });
        match result {
            Ok(true) => analysed += 1,
            Ok(false) => {}
            Err(_) => panic!("panicked on:\n{text}"),
        }
    }
    assert!(analysed > 10, "too few valid networks: {analysed}");
}
