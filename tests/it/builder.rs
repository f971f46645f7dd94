//! `Problem::builder` against the library's problem files: a problem built in code, call
//! by call, gives byte for byte the JSON of the file it mirrors, for every kind of problem
//! (energies, matrices with a factor and flexibility, a beam, an element network with
//! formulas, the methods, the forced and free responses, the marking); and an error of a
//! built problem names the builder call and the key, never a line of a file.

use mdof::builder::{Beam, BendingSupport, Element, MatrixKind, Stiffness, Support};
use mdof::Problem;

/// The `mdof.solution` JSON of a problem.
fn json(p: Problem) -> String {
    mdof::render::json(&mdof::analyse(p).unwrap_or_else(|d| panic!("{d}")))
}

/// The built problem gives the JSON of the library's file `name`.
fn same_as_file(name: &str, built: mdof::builder::ProblemBuilder) {
    let path = format!("{}/problems/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let file = Problem::from_path(&path).unwrap_or_else(|d| panic!("{d}"));
    let built = built.build().unwrap_or_else(|d| panic!("{d}"));
    assert!(built.source.is_built() && !file.source.is_built());
    let (a, b) = (json(file), json(built));
    if a != b {
        let line = a
            .lines()
            .zip(b.lines())
            .position(|(x, y)| x != y)
            .unwrap_or(0);
        let show = |t: &str| t.lines().skip(line).take(3).collect::<Vec<_>>().join("\n");
        panic!(
            "{name}: the JSON differs at line {}:\nfile:  {}\nbuilt: {}",
            line + 1,
            show(&a),
            show(&b)
        );
    }
}

#[test]
fn energies_and_a_free_response() {
    let b = Problem::builder("Two masses released from rest")
        .description("Two equal masses m on a smooth floor are joined to each other and to the two walls by\nthree equal springs k. Mass 1 is held 10 mm to the right with mass 2 in its equilibrium\nposition, and both are released from rest. Find the natural frequencies and mode shapes,\nand the motion x1(t), x2(t) of each mass that follows.")
        .coordinates(["x1", "x2"])
        .initial_displacement("x1", "10 mm")
        .energies(
            "1/2*m*x1'^2 + 1/2*m*x2'^2",
            "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2",
        )
        .parameter("m", "1 kg")
        .parameter("k", "100 N/m");
    same_as_file("released-two-masses", b);
}

#[test]
fn energies_with_dissipation_and_a_forced_response() {
    let b = Problem::builder("Two masses with dampers under a harmonic force")
        .description(r"Two equal masses m are joined to each other and to the walls by three springs of stiffness k
and three dampers of rate c, side by side. A harmonic force $F e^{j \omega t}$ acts on the first
mass. Write the equations of motion in matrix form and find the undamped natural frequencies
and mode shapes. Find the receptances $H_{11}$ and $H_{21}$ by direct solution in physical
coordinates, $H = Z^{-1}$ with $Z = K - \omega^2 M + j \omega C$. Then find the modal matrix, the modal mass,
damping and stiffness matrices, and the same receptances by the modal route.")
        .coordinates(["x1", "x2"])
        // the dissipation before the energies: the call order does not matter
        .dissipation("1/2*c*x1'^2 + 1/2*c*(x2' - x1')^2 + 1/2*c*x2'^2")
        .symbol_described("m", "each mass")
        .symbol_described("k", "each spring")
        .symbol_described("c", "each damper")
        .response(["x1"], [] as [&str; 0])
        .response_method("both")
        .energies(
            "1/2*m*x1'^2 + 1/2*m*x2'^2",
            "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2",
        );
    same_as_file("forced-two-masses-dampers", b);
}

#[test]
fn matrices_with_a_factor_and_flexibility() {
    let b = Problem::builder("Floor on simple supports carrying three machines")
        .description("A floor of span L and bending stiffness EI, simply supported, carries machines of mass M,\n2M and M at the quarter points. The floor's own mass MB is lumped at the machines by the\nload-sharing approach (m = M/2, M = MB/2), giving M = m diag(3, 5, 3). The flexibility\ninfluence coefficients follow from the simply-supported beam formula. The machines run at\n1800 rev/min: is the floor safe from resonance?")
        .coordinates(["x1", "x2", "x3"])
        .parameter_described("MB", "200 kg", "mass of the floor")
        .parameter_described("M", "MB/2", "machine mass unit")
        .parameter("m", "M/2")
        .parameter("EI", "7e7 N m^2")
        .parameter("L", "10 m")
        .matrix_with_factor(MatrixKind::Mass, "m", [[3, 0, 0], [0, 5, 0], [0, 0, 3]])
        .matrix_with_factor(
            MatrixKind::Flexibility,
            "L^3/(768*EI)",
            [[9, 11, 7], [11, 16, 11], [7, 11, 9]],
        )
        .operating_speed("1800 rpm");
    same_as_file("floor-beam", b);
}

#[test]
fn a_beam_with_its_own_mass_dunkerley_and_rayleigh() {
    let b = Problem::builder("Cantilever with an accelerometer at its tip")
        .description("A steel strip cantilever of length 0.5 m, bending stiffness EI = 20 N m^2 and mass\n0.3 kg carries an accelerometer of 0.05 kg at its free end. Lump the strip's mass at four\nstations by load sharing and estimate the fundamental frequency by Dunkerley's method;\ncompare it with the determinant method and with Rayleigh's estimate from the static\ndeflection.")
        .rayleigh()
        .dunkerley()
        .parameter("L", "0.5 m")
        .parameter("EI", "20 N m^2")
        .parameter_described("mB", "0.3 kg", "mass of the strip")
        .parameter_described("ma", "0.05 kg", "accelerometer")
        .beam(
            Beam::new(Support::Cantilever, "L", "EI")
                .distributed_mass("mB", 4)
                .mass("L", "ma"),
        );
    same_as_file("cantilever-accelerometer", b);
}

#[test]
fn a_shaft_whirling() {
    let b = Problem::builder("Shaft with three point loads: whirling speed")
        .description("A steel shaft of diameter 40 mm runs in bearings 1.2 m apart (simply supported) and\ncarries rotors of 20 kg, 30 kg and 15 kg at 0.3 m, 0.6 m and 0.9 m from the left bearing.\nNeglecting the shaft's mass, estimate its first whirling speed from the static deflections\nby the energy method and by Dunkerley's method, and compare them with the exact value.")
        .parameter("E", "200 GPa")
        .parameter("d", "40 mm")
        .parameter_described("I", "pi*d^4/64", "second moment of area")
        .parameter("L", "1.2 m")
        .parameter("g", "9.81 m/s^2")
        .parameter("m1", "20 kg")
        .parameter("m2", "30 kg")
        .parameter("m3", "15 kg")
        .beam(
            Beam::new(Support::SimplySupported, "L", "E*I")
                .mass("L/4", "m1")
                .mass("L/2", "m2")
                .mass("3*L/4", "m3"),
        )
        .whirling()
        .dunkerley();
    same_as_file("shaft-three-loads", b);
}

#[test]
fn a_beam_by_matrix_iteration() {
    let b = Problem::builder("Floor beam by matrix iteration")
        .description("The floor of span L = 10 m (EI = 7e7 N m^2) on simple supports carries machines of mass\nM, 2M and M at the quarter points; its own mass MB = 200 kg is lumped at the machines by the\nload-sharing approach (M = MB/2). Build the flexibility matrix from the beam formulas, find\nthe fundamental frequency by matrix iteration from (1, 1, 1) — do not use more than five\niterations — and say whether machines running at 1800 rev/min are safe.")
        .parameter_described("MB", "200 kg", "mass of the floor")
        .parameter_described("M", "MB/2", "machine mass unit")
        .parameter("EI", "7e7 N m^2")
        .parameter("L", "10 m")
        .beam(
            Beam::new(Support::SimplySupported, "L", "EI")
                .distributed_mass("MB", 3)
                .mass("L/4", "M")
                .mass("L/2", "2*M")
                .mass("3*L/4", "M"),
        )
        .matrix_iteration(["1", "1", "1"], Some(5))
        .operating_speed("1800 rpm");
    same_as_file("floor-beam-iteration", b);
}

#[test]
fn elements_with_a_damper_and_a_force() {
    let b = Problem::builder("Two masses, three springs and a damper")
        .description("Masses m1 and m2 move along a line. Spring k1 joins m1 to the ground, spring k2 and damper\nc2 join the two masses, and spring k3 joins m2 to the ground; a force f1 acts on m1.\nDerive the equations of motion three ways: by Newton's second law, by stiffness influence\ncoefficients and by Lagrange's equation.")
        .coordinates(["x1", "x2"])
        .parameter("m1", "2 kg")
        .parameter("m2", "1 kg")
        .parameter("k1", "1 kN/m")
        .parameter("k2", "500 N/m")
        .parameter("k3", "1 kN/m")
        .parameter_described("c2", "20 N s/m", "damper between the masses")
        .symbol_with_unit("f1", "N", "force on m1 (symbolic)")
        .mass("x1", "m1")
        .spring("ground", "x1", "k1")
        .mass("x2", "m2")
        .spring("x1", "x2", "k2")
        .damper("x1", "x2", "c2")
        .element_force("x1", "f1")
        .spring("x2", "ground", "k3");
    same_as_file("two-masses-damper", b);
}

#[test]
fn elements_with_inertias_and_stiffness_formulas() {
    let shaft = |j: &str, l: &str| Stiffness::Torsion {
        g: "G".into(),
        j: j.into(),
        l: l.into(),
    };
    let b = Problem::builder("Geared torsional system")
        .description("An engine (inertia J1) drives through shaft 1 a pinion, which meshes with a\ngear turning n times as fast in the opposite sense (n = -1/3: a 3:1\nreduction); the gear drives a propeller (inertia J3) through shaft 2. Both shafts are\nsteel, of diameters d1 and d2 and lengths L1 and L2 (stiffness G J/L). The gear's inertia\nis reflected onto the pinion's angle theta2 through the ratio. Find the natural\nfrequencies and mode shapes.")
        .coordinates(["theta1", "theta2", "theta3"])
        .parameter_described("J1", "2 kg m^2", "engine")
        .parameter_described("J_p", "0.05 kg m^2", "pinion")
        .parameter_described("J_g", "0.45 kg m^2", "gear")
        .parameter_described("J3", "12 kg m^2", "propeller")
        .parameter_described("n", "-1/3", "speed ratio of the gear to the pinion")
        .parameter_described("G", "80 GPa", "steel")
        .parameter("d1", "40 mm")
        .parameter("d2", "60 mm")
        .parameter("L1", "0.8 m")
        .parameter("L2", "1.2 m")
        .parameter_described("Jp_1", "pi*d1^4/32", "shaft 1, polar second moment of area")
        .parameter_described("Jp_2", "pi*d2^4/32", "shaft 2, polar second moment of area")
        .inertia("theta1", "J1")
        .element(Element::inertia("theta2", "J_p").named("pinion"))
        .element(Element::inertia("n*theta2", "J_g").named("gear"))
        .inertia("theta3", "J3")
        .element(Element::spring("theta1", "theta2", shaft("Jp_1", "L1")).named("shaft 1"))
        .element(Element::spring("n*theta2", "theta3", shaft("Jp_2", "L2")).named("shaft 2"));
    same_as_file("geared-rotor", b);
}

#[test]
fn elements_with_a_base_motion_axial_and_bending_members() {
    let b = Problem::builder("Engine valve train")
        .description("An overhead-valve train as a chain: the cam lift h drives the cam follower through\ntheir contact stiffness; the push rod, a steel bar in compression, drives the\nrocker (its inertia referred to the valve); the rocker's arm bends as a cantilever\nunder the valve stem; the valve (with a third of the spring's mass) closes on its valve\nspring. Find the natural frequencies of the train and its modes.")
        .coordinates(["x1", "x2", "x3"])
        .parameter_described("m_f", "0.1 kg", "cam follower")
        .parameter_described("m_r", "0.15 kg", "rocker, referred to the valve")
        .parameter_described("m_v", "0.08 kg", "valve and a third of the valve spring")
        .parameter_described("k_c", "100 MN/m", "cam and follower in contact")
        .parameter_described("E", "210 GPa", "steel")
        .parameter_described("A", "30 mm^2", "push rod section")
        .parameter_described("L_p", "250 mm", "push rod length")
        .parameter_described("EI_r", "240 N m^2", "rocker arm in bending")
        .parameter_described("L_r", "40 mm", "rocker arm length")
        .parameter_described("k_v", "50 kN/m", "valve spring")
        .symbol_with_unit("h", "m", "cam lift (a known function of time)")
        .mass("x1", "m_f")
        .mass("x2", "m_r")
        .mass("x3", "m_v")
        .element(Element::spring("h", "x1", "k_c").named("cam contact"))
        .element(
            Element::spring(
                "x1",
                "x2",
                Stiffness::Axial {
                    e: "E".into(),
                    a: "A".into(),
                    l: "L_p".into(),
                },
            )
            .named("push rod"),
        )
        .element(
            Element::spring(
                "x2",
                "x3",
                Stiffness::Bending {
                    support: BendingSupport::Cantilever,
                    ei: "EI_r".into(),
                    l: "L_r".into(),
                },
            )
            .named("rocker arm"),
        )
        .element(Element::spring("x3", "ground", "k_v").named("valve spring"));
    same_as_file("valve-train", b);
}

/// The error of a built problem, as the screen shows it.
fn error_of(b: mdof::builder::ProblemBuilder) -> mdof::Diagnostic {
    match b.build().and_then(|p| Ok(mdof::analyse(p)?)) {
        Ok(_) => panic!("the built problem was accepted"),
        Err(d) => d,
    }
}

/// An error names the call and the key, shows the value with the fault marked, and never
/// a file's path or line.
fn names(d: &mdof::Diagnostic, call: &str, key: &str, message: &str) {
    let screen = d.to_string();
    assert_eq!(d.call(), Some(call), "{screen}");
    assert_eq!(d.key.as_deref(), Some(key), "{screen}");
    assert!(d.message.contains(message), "{screen}");
    assert!(
        screen.contains(&format!(
            "--> in the builder call .{call}(...) (key `{key}`)"
        )),
        "{screen}"
    );
    assert!(!screen.contains("built problem:"), "{screen}");
    assert!(!screen.contains(".toml"), "{screen}");
}

#[test]
fn an_unknown_symbol_names_the_energies_call() {
    let d = error_of(
        Problem::builder("t")
            .coordinates(["x"])
            .parameter("m", "1 kg")
            .energies("1/2*m*x'^2", "1/2*kk*x^2"),
    );
    names(&d, "energies", "energies.potential", "unknown symbol `kk`");
    // the value is shown with the symbol marked, as the README shows it
    let screen = d.to_string();
    let expected = r#"error: unknown symbol `kk` in the potential energy
  --> in the builder call .energies(...) (key `energies.potential`)
  |
7 | potential = "1/2*kk*x^2"
  |                  ^^
  = help: declare it under [parameters] (`kk = {}` keeps it symbolic), or list it in coordinates
"#;
    assert_eq!(screen, expected);
    let readme = std::fs::read_to_string(format!("{}/README.md", env!("CARGO_MANIFEST_DIR")));
    assert!(
        readme.expect("README.md").contains(expected),
        "the README's screen is not this one"
    );
}

#[test]
fn a_beam_mass_names_the_beam_call_and_its_index() {
    let d = error_of(
        Problem::builder("t")
            .parameter("L", "1 m")
            .parameter("EI", "100 N m^2")
            .parameter("m", "1 kg")
            .beam(
                Beam::new(Support::Cantilever, "L", "EI")
                    .mass("L/2", "m")
                    .mass("L", "2 kgg"),
            ),
    );
    names(&d, "beam", "beam.masses[1].mass", "unknown unit");
}

#[test]
fn an_element_names_the_call_that_added_it() {
    let d = error_of(
        Problem::builder("t")
            .coordinates(["x1", "x2"])
            .parameter("m", "1 kg")
            .parameter("k", "100 N/m")
            .mass("x1", "m")
            .mass("x2", "m")
            .spring("ground", "x1", "k")
            .spring("x1", "x3", "k"),
    );
    names(&d, "spring", "elements.springs[1].to", "x3");
    let d = error_of(
        Problem::builder("t")
            .coordinates(["x1"])
            .parameter("m", "1 kg")
            .parameter("c", "2 N s/m")
            .element(Element::mass("x1", "m").named("a"))
            .damper("x1", "x1", "c"),
    );
    names(
        &d,
        "damper",
        "elements.dampers[0]",
        "joins a point to itself",
    );
}

#[test]
fn a_method_names_its_call() {
    let d = error_of(
        Problem::builder("t")
            .parameter("m", "1 kg")
            .parameter("k", "100 N/m")
            .mass_matrix([["m", "0"], ["0", "m"]])
            .stiffness_matrix([["2*k", "-k"], ["-k", "2*k"]])
            .rayleigh_trial(["1", "2", "3"]),
    );
    names(
        &d,
        "rayleigh_trial",
        "rayleigh.trial",
        "3 entries but there are 2 coordinates",
    );
    let d = error_of(
        Problem::builder("t")
            .parameter("m", "1 kg")
            .parameter("k", "100 N/m")
            .mass_matrix([["m", "0"], ["0", "m"]])
            .stiffness_matrix([["2*k", "-k"], ["-k", "2*k"]])
            .matrix_iteration(["1", "1"], Some(99)),
    );
    names(
        &d,
        "matrix_iteration",
        "matrix_iteration.iterations",
        "whole number",
    );
}

#[test]
fn a_response_and_an_initial_condition_name_their_calls() {
    let two = || {
        Problem::builder("t")
            .coordinates(["x1", "x2"])
            .parameter("m", "1 kg")
            .parameter("k", "100 N/m")
            .energies(
                "1/2*m*x1'^2 + 1/2*m*x2'^2",
                "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2",
            )
    };
    let d = error_of(two().response(["x9"], ["x1"]));
    names(&d, "response", "response.inputs[0]", "x9");
    let d = error_of(
        two()
            .response(["x1"], [] as [&str; 0])
            .response_sweep("1 rad/s", "30 rad/s", 0, "log"),
    );
    names(
        &d,
        "response_sweep",
        "response.frequencies.points",
        "points",
    );
    let d = error_of(two().initial_velocity("x2", "3 kg"));
    assert_eq!(d.call(), Some("initial_velocity"), "{d}");
    assert!(
        d.key
            .as_deref()
            .unwrap_or("")
            .starts_with("initial.velocities"),
        "{d}"
    );
}

#[test]
fn an_error_of_the_analysis_names_the_call_too() {
    // a mass matrix that is not positive definite is found by the analysis, not the reader
    let d = error_of(
        Problem::builder("t")
            .mass_matrix([["1", "0"], ["0", "-1"]])
            .stiffness_matrix([["2", "-1"], ["-1", "2"]]),
    );
    let screen = d.to_string();
    assert_eq!(d.call(), Some("mass_matrix"), "{screen}");
    assert!(
        screen.contains("--> in the builder call .mass_matrix(...)"),
        "{screen}"
    );
}

#[test]
fn a_built_problem_is_the_file_it_amounts_to() {
    // the text a built problem carries is a problem file: saved and read, the same problem
    let built = Problem::builder("Two masses")
        .coordinates(["x1", "x2"])
        .parameter_described("m", "1 kg", "each \"mass\"")
        .parameter("k", "100 N/m")
        .mass("x1", "m")
        .mass("x2", "m")
        .spring("ground", "x1", "k")
        .spring("x1", "x2", Stiffness::Value("k".into()))
        .spring("x2", "ground", "k")
        .response(["x1"], ["x2"])
        .modal_damping(0.02)
        .response_sweep("1 rad/s", "30 rad/s", 40, "log")
        .build()
        .unwrap_or_else(|d| panic!("{d}"));
    let text = built.source.text.to_string();
    let file: Problem = text.parse().unwrap_or_else(|d| panic!("{d}\n{text}"));
    assert_eq!(json(built), json(file));
    assert!(
        text.contains("springs = [\n    { from = \"ground\", to = \"x1\", k = \"k\" },\n"),
        "{text}"
    );
}

#[test]
fn energies_in_symbols_with_their_marking() {
    use mdof::builder::Part;
    let b = Problem::builder("Rotor in bearings with three discs")
        .description("A rotor turning freely in its bearings carries discs of moment of inertia I, 2I and I,\njoined by two shaft sections of torsional stiffness k. Find the natural frequencies and\nthe modal matrix; explain the zero frequency.")
        .coordinates(["theta1", "theta2", "theta3"])
        .marks(Part::MassMatrix, 2.0)
        .marks(Part::StiffnessMatrix, 2.0)
        .marks(Part::NaturalFrequencies, 3.0)
        .marks(Part::ModeShapes, 3.0)
        .carried_forward(0.5)
        .symbol_described("I", "moment of inertia of the end discs")
        .symbol_described("k", "torsional stiffness of each shaft section")
        .energies(
            "1/2*I*theta1'^2 + 1/2*(2*I)*theta2'^2 + 1/2*I*theta3'^2",
            "1/2*k*(theta1 - theta2)^2 + 1/2*k*(theta2 - theta3)^2",
        );
    let built = b.clone().build().unwrap_or_else(|d| panic!("{d}"));
    let path = format!(
        "{}/problems/rotor-in-bearings.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let file = Problem::from_path(&path).unwrap_or_else(|d| panic!("{d}"));
    assert_eq!(
        mdof_input::marking::asked(&built),
        mdof_input::marking::asked(&file)
    );
    same_as_file("rotor-in-bearings", b);
}
