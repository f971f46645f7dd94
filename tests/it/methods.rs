//! Matrix iteration (exact and numeric, with sweeping, highest mode, shifted form),
//! Dunkerley, Rayleigh, whirling, beams from their formulas, and the lumping study.

use crate::common;
use common::{ex, fixed, matrix, solve};
use mdof_algebra::RatFunc;
use mdof_analysis::{analyse, Lumped};
use mdof_input::diagnostic::Source;
use mdof_input::schema::Support;
use mdof_input::Problem;
use mdof_model::methods::iteration::{
    iterate_numeric, mass_cosine, sweeping_numeric, Operator, Orthogonality,
};

fn parse(text: &str) -> Result<Lumped, String> {
    Problem::parse(Source::new("test.toml", text))
        .and_then(|p| analyse(p).map_err(Into::into))
        .map(common::lumped)
        .map_err(|d| d.to_string())
}

fn error_of(text: &str) -> String {
    match parse(text) {
        Ok(_) => panic!("expected an error for:\n{text}"),
        Err(e) => e,
    }
}

#[test]
fn clamped_rotor_iterates_exactly_as_in_the_exam() {
    let a = solve("clamped-rotor-iteration");
    let it = a.methods.iteration.as_ref().unwrap();
    assert_eq!(
        it.dynamic,
        matrix(&[&["1", "2", "2"], &["1", "4", "4"], &["1", "4", "6"]]).scale(&ex("I/k"))
    );
    let run = &it.runs[0];
    let first = &run.exact.as_ref().unwrap()[0];
    assert_eq!(first.product, vec![ex("5*I/k"), ex("9*I/k"), ex("11*I/k")]);
    assert_eq!(first.factor, ex("5*I/k"));
    assert_eq!(first.vector, vec![ex("1"), ex("9/5"), ex("11/5")]);
    assert_eq!(first.estimate, ex("k/(5*I)"));
    let decimals: Vec<String> = run.numeric[0].vector.iter().map(|x| fixed(*x, 1)).collect();
    assert_eq!(decimals, ["1.0", "1.8", "2.2"]);
    assert_eq!(run.numeric.len(), 5);
    let f = run.numeric[4].estimate.sqrt() / (2.0 * std::f64::consts::PI);
    assert_eq!(fixed(f, 2), "18.70");
    assert!(run.error.unwrap() < 1e-4, "{:?}", run.error);
}

#[test]
fn floor_beam_by_five_iterations_and_its_verdict() {
    let a = solve("floor-beam-iteration");
    // the beam's flexibility from the simply supported formula, and the lumped masses
    let b = a.system.beam.as_ref().unwrap();
    assert_eq!(
        b.flexibility,
        matrix(&[&["9", "11", "7"], &["11", "16", "11"], &["7", "11", "9"]])
            .scale(&ex("L^3/(768*EI)"))
    );
    let masses: Vec<RatFunc> = b.stations.iter().map(|s| s.mass()).collect();
    assert_eq!(
        masses,
        vec![ex("M + MB/4"), ex("2*M + MB/4"), ex("M + MB/4")]
    );
    let mv: Vec<f64> = masses.iter().map(|m| a.eval(m).unwrap()).collect();
    assert_eq!(
        mv,
        vec![150.0, 250.0, 150.0],
        "m diag(3, 5, 3) with m = 50 kg"
    );
    let run = &a.methods.iteration.as_ref().unwrap().runs[0];
    assert_eq!(run.numeric.len(), 5);
    let w = run.numeric[4].estimate.sqrt();
    assert_eq!(fixed(w / (2.0 * std::f64::consts::PI), 3), "14.682");
    let v = &run.numeric[4].vector;
    let biggest = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let shape: Vec<String> = v.iter().map(|x| fixed(x / biggest, 4)).collect();
    assert_eq!(shape, ["0.7021", "1.0000", "0.7021"]);
    assert!(a.speed.as_ref().unwrap().verdict.as_ref().unwrap().safe);
}

#[test]
fn cantilever_from_its_beam_formulas() {
    let a = solve("cantilever-beam");
    let b = a.system.beam.as_ref().unwrap();
    // stations from the root: mid-span, tip; the lecture's matrix lists the tip first
    assert_eq!(
        b.flexibility,
        matrix(&[&["2", "5"], &["5", "16"]]).scale(&ex("L^3/(48*EI)"))
    );
    assert_eq!(
        a.system.linear.mass,
        matrix(&[&["m/2", "0"], &["0", "m/4"]])
    );
    assert_eq!(b.dropped, vec![(ex("0"), ex("m/4"))]);
    let tip_first =
        mdof_algebra::matrix::Matrix::from_fn(2, 2, |i, j| b.flexibility.get(1 - i, 1 - j).clone());
    assert_eq!(
        tip_first,
        matrix(&[&["16", "5"], &["5", "2"]]).scale(&ex("L^3/(48*EI)"))
    );
    let w: Vec<RatFunc> = a
        .modes
        .iter()
        .map(|m| m.eigenvalue.symbolic.clone().unwrap())
        .collect();
    assert_eq!(
        w,
        vec![
            ex("96*EI*(10 - sqrt(86))/(7*m*L^3)"),
            ex("96*EI*(10 + sqrt(86))/(7*m*L^3)")
        ]
    );
}

#[test]
fn every_beam_formula_is_reciprocal_and_continuous() {
    use mdof_model::mechanics::beam::deflection;
    let (l, ei) = (ex("L"), ex("EI"));
    for support in [
        Support::Cantilever,
        Support::SimplySupported,
        Support::ClampedClamped,
    ] {
        let (p, q) = (ex("L/3"), ex("4*L/5"));
        // Maxwell: deflection at q under a load at p equals that at p under a load at q
        let (a, _) = deflection(support, &l, &ei, &p, &q, false);
        let (b, _) = deflection(support, &l, &ei, &q, &p, true);
        assert_eq!(a, b, "{support:?}");
        // both formulas agree under the load
        let (left, _) = deflection(support, &l, &ei, &p, &p, true);
        let (right, _) = deflection(support, &l, &ei, &p, &p, false);
        assert_eq!(left, right, "{support:?}");
    }
    let (tip, _) = deflection(Support::Cantilever, &l, &ei, &l, &l, true);
    assert_eq!(tip, ex("L^3/(3*EI)"));
    let (mid, _) = deflection(
        Support::SimplySupported,
        &l,
        &ei,
        &ex("L/2"),
        &ex("L/2"),
        true,
    );
    assert_eq!(mid, ex("L^3/(48*EI)"));
    let (cc, _) = deflection(
        Support::ClampedClamped,
        &l,
        &ei,
        &ex("L/2"),
        &ex("L/2"),
        true,
    );
    assert_eq!(cc, ex("L^3/(192*EI)"));
}

/// A 3-DOF chain with unequal masses.
fn unequal() -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let m = vec![
        vec![1.0, 0.0, 0.0],
        vec![0.0, 2.0, 0.0],
        vec![0.0, 0.0, 3.0],
    ];
    let k = vec![
        vec![3.0, -1.0, 0.0],
        vec![-1.0, 2.0, -1.0],
        vec![0.0, -1.0, 1.0],
    ];
    (m, k)
}

fn sweep_modes(kind: Orthogonality) -> Vec<Vec<f64>> {
    let (m, k) = unequal();
    let kinv = inverse3(&k);
    let d: Vec<Vec<f64>> = (0..3)
        .map(|i| {
            (0..3)
                .map(|j| (0..3).map(|l| kinv[i][l] * m[l][j]).sum())
                .collect()
        })
        .collect();
    let mut found: Vec<Vec<f64>> = Vec::new();
    for _ in 0..3 {
        let s = sweeping_numeric(&found, &m, kind);
        let ds: Vec<Vec<f64>> = (0..3)
            .map(|i| {
                (0..3)
                    .map(|j| (0..3).map(|l| d[i][l] * s[l][j]).sum())
                    .collect()
            })
            .collect();
        let steps = iterate_numeric(
            &ds,
            &[1.0, 0.3, -0.2],
            &Operator::Dynamic,
            0.0,
            Some(400),
            0.0,
            400,
        )
        .unwrap();
        found.push(steps.last().unwrap().vector.clone());
    }
    found
}

fn inverse3(a: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    let c = |i: usize, j: usize| {
        let r: Vec<usize> = (0..3).filter(|&x| x != j).collect();
        let s: Vec<usize> = (0..3).filter(|&x| x != i).collect();
        let minor = a[r[0]][s[0]] * a[r[1]][s[1]] - a[r[0]][s[1]] * a[r[1]][s[0]];
        if (i + j) % 2 == 0 {
            minor / det
        } else {
            -minor / det
        }
    };
    (0..3).map(|i| (0..3).map(|j| c(i, j)).collect()).collect()
}

#[test]
fn mass_orthogonal_sweeping_finds_the_higher_modes_and_plain_does_not() {
    let (m, k) = unequal();
    let exact = mdof_model::modal::eigen::solve(
        &m,
        &k,
        mdof_model::modal::eigen::Scaling::LargestComponent,
    )
    .unwrap();
    let good = sweep_modes(Orthogonality::Mass);
    for (r, (found, mode)) in good.iter().zip(&exact.modes).enumerate() {
        let c = mass_cosine(found, mode, &m);
        assert!(c > 1.0 - 1e-8, "mode {}: cosine {c}", r + 1);
    }
    let plain = sweep_modes(Orthogonality::Plain);
    let worst = (1..3)
        .map(|r| mass_cosine(&plain[r], &exact.modes[r], &m))
        .fold(1.0f64, f64::min);
    assert!(
        worst < 0.999,
        "plain orthogonality should miss a higher mode, cosine {worst}"
    );
}

const SLEDGES: &str = r#"title = "sledges"
coordinates = ["x1", "x2", "x3"]
[parameters]
M = "1 kg"
k = "1 N/m"
[energies]
kinetic = "1/2*(2*M)*x1'^2 + 1/2*M*x2'^2 + 1/2*(2*M)*x3'^2"
potential = "1/2*k*(x1 - x2)^2 + 1/2*k*(x2 - x3)^2"
"#;

#[test]
fn a_rigid_body_mode_needs_the_shifted_form() {
    // the rigid-body mode is swept out first: three modes asked, the two elastic ones found
    let a = parse(&format!(
        "{SLEDGES}[matrix_iteration]\nmodes = 3\nstart = [1, 0.2, -0.4]\ntolerance = 1e-12\n"
    ))
    .unwrap();
    let it = a.methods.iteration.as_ref().unwrap();
    assert!(it.singular_stiffness);
    assert_eq!(it.rigid.len(), 1);
    assert!(matches!(it.operator, Operator::Shifted(_)));
    assert_eq!(it.runs.iter().map(|r| r.mode).collect::<Vec<_>>(), [2, 3]);
    let estimates: Vec<String> = it
        .runs
        .iter()
        .map(|r| fixed(r.numeric.last().unwrap().estimate, 6))
        .collect();
    assert_eq!(estimates, ["0.500000", "2.500000"]);
}

#[test]
fn the_highest_mode_from_the_inverse() {
    let a = parse(&format!(
        "{SLEDGES}[matrix_iteration]\nhighest = true\nstart = [1, -1, 1]\ntolerance = 1e-12\n"
    ))
    .unwrap();
    let it = a.methods.iteration.as_ref().unwrap();
    assert_eq!(it.operator, Operator::Inverse);
    assert_eq!(
        fixed(it.runs[0].numeric.last().unwrap().estimate, 9),
        "2.500000000"
    );
    assert_eq!(it.runs[0].mode, 3);
}

#[test]
fn iteration_errors_are_clear() {
    let e = error_of(&format!("{SLEDGES}[matrix_iteration]\nstart = [1, 1]\n"));
    assert!(
        e.contains("`matrix_iteration.start` has 2 entries but there are 3 coordinates")
            && e.contains("test.toml:10:9"),
        "{e}"
    );
    let e = error_of(&format!("{SLEDGES}[matrix_iteration]\nstart = [0, 0, 0]\n"));
    assert!(e.contains("is all zeros"), "{e}");
    // the rigid-body mode is swept out, and (1, 1, 1) is that mode: nothing of mode 2 is left
    let e = error_of(&format!("{SLEDGES}[matrix_iteration]\nstart = [1, 1, 1]\n"));
    assert!(
        e.contains("M-orthogonal to mode 2") && e.contains("converge to another mode"),
        "{e}"
    );
    // a shift that gives two eigenvalues of equal magnitude and opposite sign never settles
    let e = error_of(&format!(
        "{SLEDGES}[matrix_iteration]\nshift = -1.5\nstart = [1, 0.5, -0.3]\n"
    ));
    assert!(
        e.contains("did not converge") && e.contains("last estimate"),
        "{e}"
    );
}

#[test]
fn dunkerley_and_rayleigh_bracket_the_fundamental() {
    let a = solve("cantilever-accelerometer");
    let d = a.methods.dunkerley.as_ref().unwrap();
    assert_eq!(d.trace, ex("L^3*(17*mB + 64*ma)/(192*EI)"));
    let r = a.methods.rayleigh.as_ref().unwrap();
    assert!(r.static_shape);
    let exact = a.methods.exact_omega_squared.unwrap();
    let (lo, hi) = (
        a.eval(&d.omega_squared).unwrap(),
        a.eval(&r.omega_squared).unwrap(),
    );
    assert!(lo < exact && exact < hi, "{lo} < {exact} < {hi}");
    assert_eq!(fixed(lo.sqrt(), 2), "60.84");
    assert_eq!(fixed(exact.sqrt(), 2), "61.63");
}

#[test]
fn whirling_speed_by_the_energy_method() {
    let a = solve("shaft-three-loads");
    let w = a.methods.whirling.as_ref().unwrap();
    let exact = a.methods.exact_omega_squared.unwrap();
    let energy = a.eval(&w.energy_omega_squared).unwrap();
    let dunkerley = a.eval(&w.dunkerley.omega_squared).unwrap();
    assert!(
        dunkerley < exact && exact <= energy,
        "{dunkerley} < {exact} <= {energy}"
    );
    assert!(
        (energy - exact) / exact < 1e-3,
        "the static deflection is close to the first mode"
    );
    // g cancels: the estimate does not depend on it
    assert!(!w
        .energy_omega_squared
        .depends_on(mdof_algebra::Var::symbol("g")));
    assert_eq!(fixed(exact.sqrt(), 1), "122.0");
}

#[test]
fn beam_input_errors() {
    let base = "title = \"b\"\n[parameters]\nL = \"2 m\"\nEI = \"100 N m^2\"\nm = \"1 kg\"\n[beam]\nsupport = \"cantilever\"\nlength = \"L\"\nEI = \"EI\"\n";
    let e = error_of(&format!(
        "{base}masses = [{{ at = \"3*L/2\", mass = \"m\" }}]\n"
    ));
    assert!(
        e.contains("outside the beam") && e.contains("key `beam.masses[0].at`"),
        "{e}"
    );
    let e = error_of(&format!(
        "{base}masses = [{{ at = \"0\", mass = \"m\" }}]\n"
    ));
    assert!(e.contains("sits on a support"), "{e}");
    let e = error_of(&base.replace("cantilever", "pinned-free"));
    assert!(
        e.contains("the support `pinned-free` is not implemented") && e.contains("test.toml:7:11"),
        "{e}"
    );
    let e = error_of(&format!("{base}distributed_mass = \"m\"\nstations = 2\nmasses = [{{ at = \"L/3\", mass = \"m\" }}]\n"));
    assert!(
        e.contains("must sit at a station") && e.contains("L/2, L"),
        "{e}"
    );
}

#[test]
fn lumping_converges_to_euler_bernoulli() {
    use mdof_model::methods::convergence::study;
    let c = study(Support::Cantilever, &[1, 2, 4, 8, 16]);
    assert_eq!(fixed(c.exact[0], 4), "3.5160");
    let first: Vec<f64> = c.rows.iter().map(|r| r.errors[0].abs()).collect();
    assert!(first.windows(2).all(|w| w[1] < w[0]), "{first:?}");
    assert!(first[4] < 2e-3);
    assert_eq!(fixed(c.rows[1].coefficients[0], 4), "3.1562");
    let s = study(Support::SimplySupported, &[16]);
    assert!(s.rows[0].errors[0].abs() < 1e-5 && s.rows[0].errors[2].abs() < 1e-3);
}

/// A free system: Dunkerley's and the static Rayleigh estimate work with the rigid-body
/// mode swept out and bound omega_2 (issue 23); the whirling speed of a free shaft is a
/// `not_applicable` note and the rest of the solution is written.
#[test]
fn estimates_on_a_free_system_sweep_the_rigid_body_mode() {
    let text = format!("{SLEDGES}[dunkerley]\n[rayleigh]\ntrial = \"static\"\n[whirling]\n");
    let a = parse(&text).unwrap();
    let d = a.methods.dunkerley.as_ref().unwrap();
    assert_eq!((d.rigid_swept, d.bounds.mode), (1, 1));
    // trace of the swept D = 1/lambda_2 + 1/lambda_3 = 2M/k + 2M/(5k)
    assert_eq!(d.trace, ex("12*M/(5*k)"));
    assert!((d.bounds.omega_squared.unwrap() - 0.5).abs() < 1e-12);
    let r = a.methods.rayleigh.as_ref().unwrap();
    // the weights (2, 1, 2) M g move the sledges rigidly only: D (1, 2, 3) instead
    assert!(r.static_shape && r.ramp && r.rigid_swept == 1, "{r:?}");
    assert_eq!(r.bounds.mode, 1);
    let q = a.eval(&r.omega_squared).unwrap();
    assert!((0.5..2.5).contains(&q), "{q}");
    assert!(a.methods.whirling.is_none());
    assert_eq!(a.methods.not_applicable.len(), 1);
    assert_eq!(a.methods.not_applicable[0].method, "whirling");
    let whole = common::whole(&a);
    let json: serde_json::Value = serde_json::from_str(&mdof::render::json(&whole)).unwrap();
    assert!(json["notes"]
        .as_array()
        .unwrap()
        .iter()
        .any(|n| n["code"] == "not_applicable" && n["path"] == "whirling"));
    assert_eq!(json["dunkerley"]["mode"], 2);
    assert_eq!(json["rayleigh"]["bound_holds"], true);
    let text = mdof::render::text(&whole, 6);
    assert!(text.contains("omega_2^2 ~ 5*k/(12*M)"), "{text}");
    assert!(text.contains("rigid-body modes swept out") && !text.contains("FAILS"));
}

/// Rayleigh's quotient is compared with the eigenvalue it bounds: a trial M-orthogonal to
/// the rigid-body mode bounds omega_2 (here it is mode 2 itself); on an unstable system the
/// quotient is negative, said in words, never NaN; Dunkerley's bound does not apply there.
#[test]
fn rayleigh_names_the_eigenvalue_it_bounds() {
    let a = parse(&format!("{SLEDGES}[rayleigh]\ntrial = [1, 0, -1]\n")).unwrap();
    let r = a.methods.rayleigh.as_ref().unwrap();
    assert_eq!(r.bounds.mode, 1);
    assert_eq!(r.omega_squared, ex("k/(2*M)"));
    let unstable = "title = \"u\"\ncoordinates = [\"x1\", \"x2\"]\n[matrices]\nmass = [[1, 0], [0, 1]]\nstiffness = [[-300, 0], [0, 200]]\n[rayleigh]\ntrial = [1, 1]\n[dunkerley]\n";
    let a = parse(unstable).unwrap();
    assert_eq!(
        a.methods.rayleigh.as_ref().unwrap().bounds.omega_squared,
        Some(-300.0)
    );
    assert!(a.methods.dunkerley.is_none());
    assert_eq!(a.methods.not_applicable[0].method, "dunkerley");
    let whole = common::whole(&a);
    let text = mdof::render::text(&whole, 6);
    assert!(
        text.contains("no real frequency") && !text.contains("NaN"),
        "{text}"
    );
    let json = mdof::render::json(&whole);
    assert!(!json.contains("NaN"));
}
