//! The worked examples of the course (domain brief, section 5), as shipped in problems/:
//! exact forms compared exactly, numbers to the digits the examples show.

use crate::common;
use common::{ex, fixed, matrix, solve};
use mdof_algebra::print;
use mdof_algebra::{Poly, RatFunc};
use mdof_model::mechanics::equations::equations_of_motion;

fn eigen_exact(a: &mdof_analysis::Lumped) -> Vec<RatFunc> {
    a.modes
        .iter()
        .map(|m| m.eigenvalue.symbolic.clone().expect("closed form"))
        .collect()
}

fn exact_shapes(a: &mdof_analysis::Lumped) -> Vec<Vec<RatFunc>> {
    a.modes
        .iter()
        .map(|m| m.shape.symbolic.clone().expect("exact shape"))
        .collect()
}

fn hz(a: &mdof_analysis::Lumped) -> Vec<f64> {
    a.modes.iter().map(|m| m.hz().expect("numeric")).collect()
}

#[test]
fn two_masses_three_springs() {
    let a = solve("two-masses-three-springs");
    let lin = &a.system.linear;
    assert_eq!(lin.mass, matrix(&[&["m1", "0"], &["0", "m2"]]));
    assert_eq!(
        lin.stiffness,
        matrix(&[&["k1 + k2", "-k2"], &["-k2", "k2 + k3"]])
    );
    assert!(lin.damping.is_zero());
    assert_eq!(lin.forces, vec![ex("f1"), ex("0")]);
    let names: Vec<String> = a
        .problem
        .coordinates
        .iter()
        .map(|c| c.name.clone())
        .collect();
    let eqs: Vec<String> = equations_of_motion(&a.system.linear, &names)
        .iter()
        .map(|e| e.text())
        .collect();
    assert_eq!(
        eqs,
        [
            "m1*x1'' + (k1 + k2)*x1 - k2*x2 = f1",
            "m2*x2'' - k2*x1 + (k2 + k3)*x2 = 0"
        ]
    );
    // the Lagrange terms for x1
    let d = a.system.derivation.as_ref().unwrap();
    assert_eq!(d.terms[0].momentum, ex("m1*x1'"));
    assert_eq!(d.terms[0].momentum_rate, ex("m1*x1''"));
    assert_eq!(d.terms[0].potential_gradient, ex("k1*x1 + k2*(x1 - x2)"));
    // with values: m1 = 2, m2 = 1, k1 = 1000, k2 = 500, k3 = 1000: 2 lambda^2 - 4500 lambda + 2000000 = 0
    let values: Vec<String> = a
        .modes
        .iter()
        .map(|m| print::text(m.eigenvalue.at_values.as_ref().unwrap()))
        .collect();
    assert_eq!(values, ["125*(9 - sqrt(17))", "125*(9 + sqrt(17))"]);
}

#[test]
fn cantilever_two_masses() {
    let a = solve("cantilever-two-masses");
    let lin = &a.system.linear;
    let flex = a.system.flexibility.as_ref().unwrap();
    assert_eq!(
        *flex,
        matrix(&[&["16", "5"], &["5", "2"]]).scale(&ex("L^3/(48*E*I)"))
    );
    assert_eq!(lin.mass, matrix(&[&["m/2", "0"], &["0", "m/4"]]));
    assert_eq!(
        lin.stiffness,
        matrix(&[&["2", "-5"], &["-5", "16"]]).scale(&ex("48*E*I/(7*L^3)"))
    );
    assert_eq!(
        eigen_exact(&a),
        vec![
            ex("96*E*I*(17 - 5*sqrt(11))/(7*m*L^3)"),
            ex("96*E*I*(17 + 5*sqrt(11))/(7*m*L^3)")
        ]
    );
    let printed: Vec<String> = eigen_exact(&a).iter().map(print::text).collect();
    assert_eq!(
        printed,
        [
            "96*E*I*(17 - 5*sqrt(11))/(7*L^3*m)",
            "96*E*I*(17 + 5*sqrt(11))/(7*L^3*m)"
        ]
    );
    assert!(
        a.modes.iter().all(|m| m.eigenvalue.numeric.is_none()),
        "no values, no numbers"
    );
}

#[test]
fn aircraft_on_undercarriage() {
    let a = solve("aircraft-undercarriage");
    let k: Vec<Vec<f64>> = a
        .system
        .linear
        .stiffness
        .to_rows()
        .iter()
        .map(|r| r.iter().map(|x| a.eval(x).unwrap()).collect())
        .collect();
    assert_eq!(k, vec![vec![150000.0, 0.0], vec![0.0, 600000.0]]);
    let omegas: Vec<String> = a
        .modes
        .iter()
        .map(|m| fixed(m.omega().unwrap(), 4))
        .collect();
    assert_eq!(omegas, ["2.2361", "6.1237"]);
    let f: Vec<String> = hz(&a).iter().map(|x| fixed(*x, 4)).collect();
    assert_eq!(f, ["0.3559", "0.9746"]);
    let exact: Vec<RatFunc> = a
        .modes
        .iter()
        .map(|m| m.eigenvalue.at_values.clone().unwrap())
        .collect();
    assert_eq!(exact, vec![ex("5"), ex("75/2")]);
    // pitch first (theta), then heave (y)
    assert_eq!(
        a.modes[0].shape.at_values.as_ref().unwrap(),
        &vec![ex("0"), ex("1")]
    );
}

#[test]
fn floor_beam_with_three_machines() {
    let a = solve("floor-beam");
    let lin = &a.system.linear;
    assert_eq!(
        lin.mass,
        matrix(&[&["3*m", "0", "0"], &["0", "5*m", "0"], &["0", "0", "3*m"]])
    );
    let flex = a.system.flexibility.as_ref().unwrap();
    assert_eq!(
        *flex,
        matrix(&[&["9", "11", "7"], &["11", "16", "11"], &["7", "11", "9"]])
            .scale(&ex("L^3/(768*EI)"))
    );
    let f = hz(&a);
    assert_eq!(fixed(f[0], 3), "14.682");
    assert_eq!(fixed(f[1], 2), "67.37");
    assert_eq!(fixed(f[2], 2), "128.00");
    let mode1: Vec<String> = a.modes[0]
        .shape
        .numeric
        .as_ref()
        .unwrap()
        .iter()
        .map(|x| fixed(*x, 4))
        .collect();
    assert_eq!(mode1, ["0.7021", "1.0000", "0.7021"]);
    let s = a.speed.as_ref().unwrap();
    assert_eq!(
        fixed(s.rad_per_s / (2.0 * std::f64::consts::PI), 6),
        "30.000000"
    );
    let v = s.verdict.as_ref().expect("the frequencies have numbers");
    assert!(v.safe);
    assert_eq!(v.nearest, Some(1), "67.37 Hz is the nearest to 30 Hz");
}

#[test]
fn clamped_rotor_three_discs() {
    let a = solve("clamped-rotor-three-discs");
    let expected = ex("(k - I*lambda)*(4*I^2*lambda^2 - 10*I*k*lambda + k^2)");
    assert_eq!(
        a.frequency_equation.symbolic.as_ref().map(|p| &p.expanded),
        Some(&expected)
    );
    let factors: Vec<Poly> = a
        .frequency_equation
        .symbolic
        .as_ref()
        .and_then(|p| p.factored.as_ref())
        .unwrap()
        .factors
        .iter()
        .map(|f| f.poly.clone())
        .collect();
    assert_eq!(
        factors,
        vec![
            ex("I*lambda - k").num().clone(),
            ex("4*I^2*lambda^2 - 10*I*k*lambda + k^2").num().clone()
        ]
    );
    assert_eq!(
        a.frequency_equation
            .symbolic
            .as_ref()
            .unwrap()
            .factored
            .as_ref()
            .unwrap()
            .content,
        ex("-1")
    );
    assert_eq!(
        eigen_exact(&a),
        vec![
            ex("k*(5 - sqrt(21))/(4*I)"),
            ex("k/I"),
            ex("k*(5 + sqrt(21))/(4*I)")
        ]
    );
    let f = hz(&a);
    assert_eq!(fixed(f[0], 3), "18.699");
    assert_eq!(fixed(f[1], 2), "57.88");
    assert_eq!(fixed(f[2], 2), "89.59");
    let s = a.speed.as_ref().unwrap();
    assert_eq!(
        fixed(s.rad_per_s / (2.0 * std::f64::consts::PI), 6),
        "30.000000"
    );
    assert!(s.verdict.as_ref().expect("numbers").safe);
}

#[test]
fn rotor_in_bearings() {
    let a = solve("rotor-in-bearings");
    assert_eq!(eigen_exact(&a), vec![ex("0"), ex("k/I"), ex("2*k/I")]);
    assert!(a.modes[0].rigid);
    let shapes = exact_shapes(&a);
    assert_eq!(
        shapes,
        vec![
            vec![ex("1"), ex("1"), ex("1")],
            vec![ex("1"), ex("0"), ex("-1")],
            vec![ex("1"), ex("-1"), ex("1")]
        ]
    );
}

#[test]
fn three_sledges() {
    let a = solve("three-sledges");
    assert_eq!(
        eigen_exact(&a),
        vec![ex("0"), ex("k/(2*M)"), ex("5*k/(2*M)")]
    );
    let printer = print::Printer::with_main(print::Style::Text, a.lambda);
    assert_eq!(
        printer.ratfunc(&a.frequency_equation.symbolic.as_ref().unwrap().expanded),
        "-4*M^3*lambda^3 + 12*M^2*k*lambda^2 - 5*M*k^2*lambda"
    );
    assert_eq!(
        printer.factorisation(
            a.frequency_equation
                .symbolic
                .as_ref()
                .unwrap()
                .factored
                .as_ref()
                .unwrap()
        ),
        "-M*lambda*(2*M*lambda - k)*(2*M*lambda - 5*k)"
    );
    let shapes = exact_shapes(&a);
    assert_eq!(
        shapes,
        vec![
            vec![ex("1"), ex("1"), ex("1")],
            vec![ex("1"), ex("0"), ex("-1")],
            vec![ex("1/4"), ex("-1"), ex("1/4")]
        ]
    );
    let modal = a.exact_modal.as_ref().unwrap();
    assert!(modal.orthogonal);
    assert_eq!(modal.modal_mass, vec![ex("5*M"), ex("4*M"), ex("5*M/4")]);
    assert_eq!(
        modal.modal_stiffness,
        vec![ex("0"), ex("2*k"), ex("25*k/8")]
    );
    let numeric = a
        .modes
        .iter()
        .map(|m| m.shape.numeric.clone().unwrap())
        .collect::<Vec<_>>();
    assert_eq!(
        numeric[2].iter().map(|x| fixed(*x, 12)).collect::<Vec<_>>(),
        ["0.250000000000", "-1.000000000000", "0.250000000000"]
    );
    let s = a.solution.as_ref().unwrap();
    assert!(s.orthogonality_mass < 1e-12 && s.orthogonality_stiffness < 1e-12);
    assert_eq!(s.modal_stiffness[0], 0.0);
    let w: Vec<String> = a
        .modes
        .iter()
        .map(|m| fixed(m.omega().unwrap(), 4))
        .collect();
    assert_eq!(w, ["0.0000", "0.7071", "1.5811"]);
}

#[test]
fn double_pendulum() {
    let a = solve("double-pendulum");
    let lin = &a.system.linear;
    assert_eq!(
        lin.mass,
        matrix(&[&["2", "1"], &["1", "1"]]).scale(&ex("m*L^2"))
    );
    assert_eq!(
        lin.stiffness,
        matrix(&[&["2", "0"], &["0", "1"]]).scale(&ex("m*g*L"))
    );
    assert_eq!(
        eigen_exact(&a),
        vec![ex("(2 - sqrt(2))*g/L"), ex("(2 + sqrt(2))*g/L")]
    );
    let d = a.system.derivation.as_ref().unwrap();
    assert!(d.nonlinear);
    // the full non-linear equation for theta1 keeps the coupling through theta1 - theta2
    let printed = print::text(&d.terms[0].lhs);
    assert!(
        printed.contains("sin(theta1)") && printed.contains("theta2''"),
        "{printed}"
    );
}

#[test]
fn elastic_pendulum_linearised_about_its_static_equilibrium() {
    let a = solve("elastic-pendulum");
    let d = a.system.derivation.as_ref().unwrap();
    assert_eq!(d.equilibrium, vec![ex("L0 + m*g/k"), ex("0")]);
    assert_eq!(print::text(&d.equilibrium[0]), "L0 + g*m/k");
    let lin = &a.system.linear;
    assert_eq!(lin.mass, matrix(&[&["m", "0"], &["0", "m*(L0 + m*g/k)^2"]]));
    assert_eq!(
        lin.stiffness,
        matrix(&[&["k", "0"], &["0", "m*g*(L0 + m*g/k)"]])
    );
    // swinging at g/r0, stretching at k/m
    assert_eq!(eigen_exact(&a), vec![ex("g/(L0 + m*g/k)"), ex("k/m")]);
    let factors: Vec<u32> = a
        .frequency_equation
        .symbolic
        .as_ref()
        .and_then(|p| p.factored.as_ref())
        .unwrap()
        .factors
        .iter()
        .map(|f| f.poly.degree(a.lambda))
        .collect();
    assert_eq!(factors, vec![1, 1]);
    assert_eq!(fixed(a.modes[1].omega().unwrap(), 6), "20.000000");
}

// Free vibration done fully: the answers below were computed independently with NumPy and
// SciPy (`scipy.linalg.eigh`, and the modal damping formula zeta = alpha/(2 w) + beta w/2).

#[test]
fn inverted_pendulum_is_unstable() {
    let a = solve("inverted-pendulum");
    let m = &a.modes[0];
    assert_eq!(m.eigenvalue.at_values, Some(ex("-481/100")));
    assert!(m.unstable() && m.omega().is_none() && m.hz().is_none());
    assert_eq!(fixed(m.growth_rate().unwrap(), 5), "2.19317"); // sqrt(4.81)
    assert_eq!(a.stability.stable, Some(false));
    assert_eq!(a.stability.unstable_modes, [1]);
}

#[test]
fn damped_car_is_not_proportionally_damped() {
    let a = solve("car-bounce-pitch-damped");
    let d = a.damping.as_ref().expect("damped");
    assert_eq!(d.proportional, Some(false));
    assert!(d.proportional_exact);
    let zeta: Vec<String> = d.modes.iter().map(|m| fixed(m.ratio, 3)).collect();
    assert_eq!(zeta, ["0.188", "0.254"]);
    let wd: Vec<String> = d.modes.iter().map(|m| fixed(m.damped, 3)).collect();
    assert_eq!(wd, ["6.460", "7.477"]);
    let pc = d.modal.as_ref().unwrap();
    assert_eq!(fixed(pc[0][1], 0), "149"); // Phi^T C Phi couples the modes
    assert!(d.residual.unwrap() < 1e-12);
}

#[test]
fn rayleigh_damping_is_proportional() {
    let a = solve("rayleigh-damped-chain");
    let d = a.damping.as_ref().expect("damped");
    assert_eq!(d.proportional, Some(true));
    assert!(d.proportional_exact, "C M^-1 K = K M^-1 C exactly");
    let zeta: Vec<String> = d.ratios.iter().map(|z| fixed(z.unwrap(), 5)).collect();
    assert_eq!(zeta, ["0.03834", "0.02057", "0.02017"]);
    let wd: Vec<String> = d.modes.iter().map(|m| fixed(m.damped, 4)).collect();
    assert_eq!(wd, ["28.1262", "78.8492", "113.9414"]);
    // the damped modes of the state space are the modal ones
    for (m, z) in d.modes.iter().zip(&d.ratios) {
        assert!((m.ratio - z.unwrap()).abs() < 1e-10);
    }
}

#[test]
fn shear_building_in_numbers() {
    let a = solve("shear-building");
    let f: Vec<String> = hz(&a).iter().map(|x| fixed(*x, 4)).collect();
    assert_eq!(f, ["2.4956", "6.2664", "9.3422", "12.4220"]);
    // the frequency equation at the values has integer coefficients
    let json: serde_json::Value =
        serde_json::from_str(&mdof::render::json(&common::whole(&a))).unwrap();
    assert!(json["characteristic_polynomial"]["at_values"]["expanded"]
        .as_str()
        .unwrap()
        .contains("lambda^4"));
    assert_eq!(a.stability.stable, Some(true));
}

#[test]
fn pivoted_rod_has_one_degree_of_freedom() {
    let a = solve("pivoted-rod");
    assert_eq!(a.modes.len(), 1);
    assert_eq!(a.modes[0].eigenvalue.symbolic, Some(ex("a^2*k/(L^2*m)")));
    assert_eq!(fixed(a.modes[0].omega().unwrap(), 6), "10.000000"); // sqrt(k/(9 m))
    let text = mdof::render::text(&common::whole(&a), 6);
    assert!(
        text.contains("m_eq = L^2*m") && text.contains("k_eq = a^2*k"),
        "{text}"
    );
    assert!(!text.contains("The modal matrix (columns are the modes)"));
}

#[test]
fn ring_of_three_masses_has_a_double_root() {
    let a = solve("ring-three-masses");
    let mult: Vec<usize> = a.modes.iter().map(|m| m.multiplicity).collect();
    assert_eq!(mult, [1, 2, 2]);
    // the numeric modes are the exact basis, M-orthogonal
    let s = a.solution.as_ref().unwrap();
    assert!(s.orthogonality_mass < 1e-12);
    for m in &a.modes {
        let exact: Vec<f64> = m
            .shape
            .symbolic
            .as_ref()
            .unwrap()
            .iter()
            .map(|c| c.eval_f64(&|_| None).unwrap())
            .collect();
        let numeric = m.shape.numeric.as_ref().unwrap();
        assert!(exact
            .iter()
            .zip(numeric)
            .all(|(e, n)| (e - n).abs() < 1e-12));
    }
}
