//! The forced response. Closed forms are compared exactly with forms worked by hand; numbers
//! with values computed independently by `scripts/forced_reference.py` (NumPy/SciPy, no mdof
//! code), to the digits stated.

use crate::common;
use common::ex;
use mdof_algebra::complex::Complex;
use mdof_algebra::{RatFunc, Var};
use mdof_analysis::{analyse, Lumped as Analysis};
use mdof_input::Problem;
use mdof_model::response::closed::ClosedForm;
use mdof_model::response::{DampingModel, Frf, Response};
use serde_json::Value;

fn library(name: &str) -> Analysis {
    let path = format!("{}/problems/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let p = Problem::load(&path).unwrap_or_else(|d| panic!("{d}"));
    *analyse(p)
        .unwrap_or_else(|d| panic!("{d}"))
        .into_lumped()
        .expect("lumped")
}

/// A library problem with its `[response]` frequencies replaced.
fn library_at(name: &str, frequencies: &str) -> Analysis {
    let path = format!("{}/problems/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).unwrap();
    let text: String = text
        .lines()
        .map(|l| {
            if l.starts_with("frequencies") {
                format!("frequencies = {frequencies}")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let text = if text.contains("frequencies =") {
        text
    } else {
        text.replace(
            "[response]",
            &format!("[response]\nfrequencies = {frequencies}"),
        )
    };
    let p: Problem = text.parse().unwrap_or_else(|d| panic!("{d}"));
    *analyse(p)
        .unwrap_or_else(|d| panic!("{d}"))
        .into_lumped()
        .expect("lumped")
}

fn response(a: &Analysis) -> &Response {
    a.response.as_ref().expect("a response")
}

fn frf<'a>(r: &'a Response, a: &Analysis, output: &str, input: &str) -> &'a Frf {
    let o = a
        .problem
        .coordinates
        .iter()
        .position(|c| c.name == output)
        .unwrap();
    let i = r
        .request
        .inputs
        .iter()
        .position(|x| x.name == input)
        .unwrap();
    r.frf
        .iter()
        .find(|f| f.output == o && f.input == i)
        .unwrap()
}

/// A closed form's value as one complex number `re + j im`, the denominator made real.
fn value(form: &ClosedForm) -> Complex {
    let c = form.combined().unwrap();
    c.num.div(&c.den).unwrap()
}

/// An expression in `j` as `re + j im`.
fn complex(s: &str) -> Complex {
    Complex::from_ratfunc(&ex(s), Var::symbol("j")).unwrap()
}

fn close(x: f64, y: f64, rel: f64) -> bool {
    (x - y).abs() <= rel * y.abs().max(1e-300)
}

fn assert_close(x: f64, y: f64, rel: f64, what: &str) {
    assert!(close(x, y, rel), "{what}: {x} against {y}");
}

fn json(a: &Analysis) -> Value {
    serde_json::from_str(&mdof::render::json(&common::whole(a))).unwrap()
}

#[test]
fn tutorial_system_closed_forms_by_both_routes() {
    // two masses m, three springs k and three dampers c side by side: C = (c/k) K
    let a = library("forced-two-masses-dampers");
    let r = response(&a);
    assert_eq!(r.damping, DampingModel::Proportional);
    let d = r.direct.as_ref().expect("direct closed forms");
    // det Z = (k - m w^2 + j c w)(3k - m w^2 + 3 j c w), worked by hand
    assert_eq!(
        d.det,
        complex("(k - m*omega^2 + j*c*omega)*(3*k - m*omega^2 + 3*j*c*omega)")
    );
    let h11 = frf(r, &a, "x1", "x1");
    let h21 = frf(r, &a, "x2", "x1");
    assert_eq!(
        value(h11.h.symbolic.as_ref().unwrap()),
        complex("(2*k - m*omega^2 + 2*j*c*omega)/((k - m*omega^2 + j*c*omega)*(3*k - m*omega^2 + 3*j*c*omega))")
    );
    assert_eq!(
        value(h21.h.symbolic.as_ref().unwrap()),
        complex("(k + j*c*omega)/((k - m*omega^2 + j*c*omega)*(3*k - m*omega^2 + 3*j*c*omega))")
    );
    // the modal route: Phi = [[1, 1], [1, -1]], modal masses 2m, damping 2c and 6c
    let md = r.modal.as_ref().expect("modal closed forms");
    assert_eq!(md.mass, vec![ex("2*m"), ex("2*m")]);
    assert_eq!(md.damping, vec![ex("2*c"), ex("6*c")]);
    assert_eq!(md.stiffness, vec![ex("2*k"), ex("6*k")]);
    let terms: Vec<Complex> = md.frf[0][0]
        .terms
        .iter()
        .map(|t| t.num.div(&t.den).unwrap())
        .collect();
    assert_eq!(
        terms,
        vec![
            complex("1/(2*k - 2*m*omega^2 + 2*j*c*omega)"),
            complex("1/(6*k - 2*m*omega^2 + 6*j*c*omega)")
        ]
    );
    assert_eq!(r.modal_verified, Some(true));
    // the JSON strings parse back to the closed forms
    let v = json(&a);
    for f in v["response"]["frf"].as_array().unwrap() {
        let s = f["exact"].as_str().unwrap();
        let back = Complex::from_ratfunc(&ex(s), Var::symbol("j")).unwrap();
        let o = f["output"].as_str().unwrap();
        assert_eq!(
            back,
            value(frf(r, &a, o, "x1").h.symbolic.as_ref().unwrap()),
            "{s}"
        );
        assert!(
            f["direct"].is_null() && f["modal"].is_null(),
            "no values, no numbers"
        );
    }
    assert!(v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .any(|n| n["code"] == "no_values" && n["path"] == "response.frf.direct"));
}

#[test]
fn undamped_absorber_under_a_harmonic_force() {
    // no [response] section: the harmonic force F0 sin(Omega t) is solved at Omega = 60 rad/s
    let a = library("vibration-absorber");
    let r = response(&a);
    assert_eq!(r.omegas, vec![60.0]);
    let x: Vec<f64> = r
        .amplitudes
        .iter()
        .map(|x| x.values.as_ref().unwrap()[0].unwrap().re)
        .collect();
    assert_close(x[0], -0.625e-3, 1e-12, "X1");
    assert_close(x[1], -6.25e-3, 1e-12, "X2");
    assert!(r
        .amplitudes
        .iter()
        .all(|x| x.values.as_ref().unwrap()[0].unwrap().im == 0.0));
    // exactly: X1 = -1/1600 m, X2 = -1/160 m, in time x(t) = X sin(60 t)
    let times: Vec<RatFunc> = r.time.iter().map(|t| t.exact.clone().unwrap()).collect();
    assert_eq!(times, vec![ex("-sin(60*t)/1600"), ex("-sin(60*t)/160")]);
    // the amplitude in the parameters: F0 (k2 - m2 Omega^2) / det(K - Omega^2 M)
    let x1 = r.amplitudes[0].exact.as_ref().unwrap();
    assert_eq!(
        value(x1),
        complex("F0*(k2 - m2*omega^2)/((k1 + k2 - m1*omega^2)*(k2 - m2*omega^2) - k2^2)")
    );
    // the absorber's tuning is the machine's anti-resonance: omega_a^2 = k2/m2
    assert_eq!(r.antiresonances.len(), 1);
    assert_eq!(r.antiresonances[0].exact, Some(ex("k2/m2")));
    assert_close(
        r.antiresonances[0].omega.unwrap(),
        63.245553203367585,
        1e-12,
        "omega_a",
    );
    // the forcing frequency against the natural frequencies 58.9313 and 67.8756 rad/s
    assert_close(r.natural[0], 58.93133398159, 1e-10, "omega_1");
    assert_close(r.natural[1], 67.875605891589, 1e-10, "omega_2");
    let v = json(&a);
    assert_eq!(v["response"]["origin"], "forces");
    assert_eq!(v["response"]["forcing_frequency_exact"], "Omega");
    assert_eq!(
        v["response"]["time_response"][0]["exact"],
        "-sin(60*t)/1600"
    );
    assert_eq!(v["response"]["time_response"][0]["form"], "sin");
    let text = mdof::render::text(&common::whole(&a), 6);
    assert!(text.contains("X_x1 = -0.000625000"), "{text}");
}

#[test]
fn den_hartog_optimum_absorber_has_two_equal_peaks() {
    let a = library("tuned-absorber-den-hartog");
    let r = response(&a);
    assert_eq!(r.damping, DampingModel::General);
    let k1 = 1e5;
    let p: Vec<_> = r.peaks.iter().filter(|p| p.output == 0).collect();
    assert_eq!(p.len(), 2, "two peaks of the machine");
    // scipy: 28.43212037 and 33.29102739 rad/s, k1 |H11| = 6.40749226 and 6.40844317
    assert_close(p[0].peak.omega, 28.43212037228028, 1e-7, "first peak");
    assert_close(p[1].peak.omega, 33.29102739351647, 1e-7, "second peak");
    assert_close(
        k1 * p[0].peak.magnitude,
        6.407492261528079,
        1e-8,
        "first height",
    );
    assert_close(
        k1 * p[1].peak.magnitude,
        6.4084431697036965,
        1e-8,
        "second height",
    );
    // Den Hartog's estimate sqrt(1 + 2/mu) = 6.4031 holds to 0.1 %
    for x in &p {
        assert_close(
            k1 * x.peak.magnitude,
            (1.0f64 + 2.0 / 0.05).sqrt(),
            1e-3,
            "Den Hartog",
        );
    }
    // the two peaks overlap: no half-power points between them
    assert!(p[0].peak.upper.is_none() && p[1].peak.lower.is_none());
    // the absorber's peak and its bandwidth: 28.72464541 rad/s, half-power 26.93515, 33.61634
    let q = r.peaks.iter().find(|p| p.output == 1).unwrap();
    assert_close(q.peak.omega, 28.724645411117017, 1e-7, "absorber peak");
    assert_close(
        q.peak.lower.unwrap(),
        26.93515229514255,
        1e-8,
        "lower half-power",
    );
    assert_close(
        q.peak.upper.unwrap(),
        33.61634086691811,
        1e-8,
        "upper half-power",
    );
    // the complex modes: both with zeta = 0.0681982 (the optimum equalises them)
    let cm = r.complex_modes.as_ref().unwrap();
    let mut up: Vec<_> = cm.poles.iter().filter(|s| s.im > 0.0).collect();
    up.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    assert_close(up[0].re, -1.926425681124, 1e-9, "s1");
    assert_close(up[0].im, 28.18169096004, 1e-10, "s1");
    assert_close(up[1].im, 33.637138215939, 1e-10, "s2");
    for s in up {
        assert_close(-s.re / s.norm(), 0.068198198797, 1e-9, "zeta");
    }
    // the state-space modal route agrees with the direct route
    assert!(r.agreement.unwrap() < 1e-9, "{:?}", r.agreement);
    // the machine's minimum between the peaks: 30.75184 rad/s, |H11| = 5.56459e-5
    let anti = &r.antiresonances[0];
    assert_close(
        anti.omega.unwrap(),
        30.751838246362013,
        1e-6,
        "anti-resonance",
    );
    assert_close(
        anti.magnitude.unwrap(),
        5.564587328119324e-05,
        1e-8,
        "its depth",
    );
    // amplitudes of F0 = 100 N: the largest of the absorber 24.2661 mm
    let x2 = r.amplitudes[1].values.as_ref().unwrap();
    let big = x2.iter().flatten().map(|h| h.norm()).fold(0.0, f64::max);
    assert_close(
        big,
        0.024266076619853305,
        1e-5,
        "largest absorber amplitude on the grid",
    );
}

#[test]
fn rayleigh_chain_routes_agree_and_bandwidths_give_the_damping() {
    let a = library("rayleigh-chain-forced");
    let r = response(&a);
    assert_eq!(r.damping, DampingModel::Proportional);
    // proportional damping: the modal sum is the direct solution to 1e-9 relative
    assert!(r.agreement.unwrap() < 1e-9, "{:?}", r.agreement);
    assert!(r.exact_check.unwrap() < 1e-9, "{:?}", r.exact_check);
    // the modal damping ratios alpha/(2 w) + beta w/2 (numpy)
    let z: Vec<f64> = r.ratios.iter().map(|z| z.unwrap()).collect();
    for (x, y) in z
        .iter()
        .zip([0.038342558932, 0.020566340421, 0.020171113411])
    {
        assert_close(*x, y, 1e-9, "zeta_r");
    }
    // peaks of the driving point x3 (scipy): frequency, F0 |H|, half-power estimate of zeta
    let expected = [
        (28.096707261528547, 0.04475541304194681, 0.03849063051296596),
        (78.93076417373695, 0.006864758577953625, 0.02050192450206786),
        (
            114.74957083118534,
            0.0012155809592499286,
            0.024657394968963364,
        ),
    ];
    let p: Vec<_> = r.peaks.iter().filter(|p| p.output == 2).collect();
    assert_eq!(p.len(), 3);
    for (x, (w, amp, zeta)) in p.iter().zip(expected) {
        assert_close(x.peak.omega, w, 1e-7, "peak");
        assert_close(50.0 * x.peak.magnitude, amp, 1e-8, "F0 |H|");
        assert_close(x.peak.damping_ratio().unwrap(), zeta, 1e-6, "zeta estimate");
    }
    // the receptances at chosen frequencies (numpy solve of Z)
    let b = library_at(
        "rayleigh-chain-forced",
        "[\"20 rad/s\", \"50 rad/s\", \"100 rad/s\"]",
    );
    let r = response(&b);
    let expected = [
        [
            (5.494267696875e-05, -6.628636906474e-06),
            (1.044623085403e-04, -1.202329117102e-05),
            (1.436650950478e-04, -1.512972585281e-05),
        ],
        [
            (-2.393737439297e-05, -4.218217246463e-07),
            (-3.290818886103e-05, -1.328104830462e-06),
            (-2.128016894565e-05, -2.433015482599e-06),
        ],
        [
            (1.515177351222e-05, -5.511187505505e-08),
            (-7.540086341747e-06, 1.542017280463e-06),
            (-1.155094455639e-05, -1.466521115050e-06),
        ],
    ];
    for (k, row) in expected.iter().enumerate() {
        for (o, (re, im)) in row.iter().enumerate() {
            let f = &r.frf[o];
            for h in [
                f.direct().unwrap()[k].unwrap(),
                f.modal().unwrap()[k].unwrap(),
            ] {
                let scale = f64::hypot(*re, *im);
                assert!(
                    (h.re - re).abs() < 1e-10 * scale && (h.im - im).abs() < 1e-10 * scale,
                    "{h} against {re} {im}"
                );
            }
        }
    }
}

#[test]
fn car_with_non_proportional_damping_by_complex_modes() {
    let a = library_at(
        "car-bounce-pitch-forced",
        "[\"3 rad/s\", \"6.5 rad/s\", \"10 rad/s\"]",
    );
    let r = response(&a);
    assert_eq!(r.damping, DampingModel::General);
    assert!(r.complex_modes.is_some());
    // numpy: inv(K - w^2 M + j w C), rows (y, theta) by columns (y, theta)
    let expected = [
        [
            (1.655596101441e-05, -3.705578479725e-06),
            (-2.232040852179e-06, 4.010807533585e-07),
            (8.693786154565e-06, -1.929439149760e-06),
        ],
        [
            (5.480275674762e-06, -3.322178166502e-05),
            (3.417224393643e-06, 8.631696065655e-06),
            (5.588307999338e-06, -1.547141938935e-05),
        ],
        [
            (-9.330988092505e-06, -5.644414815394e-06),
            (5.253156988577e-07, -1.454482570481e-06),
            (-5.417065738404e-06, -4.166931793812e-06),
        ],
    ];
    for (k, row) in expected.iter().enumerate() {
        let pairs = [
            frf(r, &a, "y", "y"),
            frf(r, &a, "y", "theta"),
            frf(r, &a, "theta", "theta"),
        ];
        for (f, (re, im)) in pairs.iter().zip(row) {
            for h in [
                f.direct().unwrap()[k].unwrap(),
                f.modal().unwrap()[k].unwrap(),
            ] {
                let scale = f64::hypot(*re, *im);
                assert!(
                    (h.re - re).abs() < 1e-10 * scale && (h.im - im).abs() < 1e-10 * scale,
                    "{h} against {re} {im}"
                );
            }
        }
    }
    assert!(r.agreement.unwrap() < 1e-9);
    // reciprocity: H_y,theta = H_theta,y
    let (a1, a2) = (frf(r, &a, "y", "theta"), frf(r, &a, "theta", "y"));
    assert_eq!(a1.h.at_values, a2.h.at_values);
    // the heave peak on the library sweep: 1.006372 Hz, |H| = 3.396541e-5, half-power 4.75284 and 7.65200 rad/s
    let b = library("car-bounce-pitch-forced");
    let rb = response(&b);
    let p = rb
        .peaks
        .iter()
        .find(|p| p.output == 0 && p.input == 0)
        .unwrap();
    assert_close(p.peak.omega, 6.323221275655805, 1e-7, "peak");
    assert_close(p.peak.magnitude, 3.39654080691323e-05, 1e-8, "height");
    assert_close(p.peak.lower.unwrap(), 4.75283563115934, 1e-8, "lower");
    assert_close(p.peak.upper.unwrap(), 7.6519963447853385, 1e-8, "upper");
    // the Nyquist plots of the driving points are drawn
    let doc = mdof::render::document(&common::whole(&b));
    let figures: Vec<String> = doc
        .solution
        .iter()
        .filter_map(|x| match x {
            mdof_report::block::Block::Figure(f) => Some(f.name.clone()),
            _ => None,
        })
        .collect();
    assert!(
        figures.iter().any(|f| f.ends_with("nyquist-y")),
        "{figures:?}"
    );
    assert!(
        figures.iter().any(|f| f.ends_with("bode-theta")),
        "{figures:?}"
    );
}

#[test]
fn aircraft_on_a_rough_runway_is_excited_through_its_gear() {
    let a = library("aircraft-runway");
    // the base motions enter the equations of motion as k h + c h'
    assert_eq!(
        a.system.linear.forces,
        vec![
            ex("k1*h1 + k2*h2 + c1*h1' + c2*h2'"),
            ex("-a*k1*h1 + b*k2*h2 - a*c1*h1' + b*c2*h2'")
        ]
    );
    // the equilibrium is the origin, not a position that moves with h
    assert!(a
        .system
        .derivation
        .as_ref()
        .unwrap()
        .equilibrium
        .iter()
        .all(RatFunc::is_zero));
    let r = response(&a);
    assert_eq!(r.damping, DampingModel::Proportional);
    assert!(r.agreement.unwrap() < 1e-9);
    assert_eq!(r.modal_verified, Some(true));
    // participation: iota = (b/(a+b), -1/(a+b)) for the nose wheel, m_eff 4800 and 160 kg
    let p = &r.participation;
    assert_eq!(
        p[0].influence.symbolic,
        Some(vec![ex("b/(a + b)"), ex("-1/(a + b)")])
    );
    assert_eq!(
        p[1].influence.symbolic,
        Some(vec![ex("a/(a + b)"), ex("1/(a + b)")])
    );
    let me: Vec<f64> = p[0].effective_masses.clone().unwrap();
    assert_close(me[0], 4800.0, 1e-12, "m_eff,1");
    assert_close(me[1], 160.0, 1e-12, "m_eff,2");
    assert_close(p[0].total.unwrap(), 4960.0, 1e-12, "iota^T M iota");
    let me: Vec<f64> = p[1].effective_masses.clone().unwrap();
    assert_close(me[0], 4800.0, 1e-12, "m_eff,1");
    assert_close(me[1], 2560.0, 1e-12, "m_eff,2");
    // transmissibilities at chosen frequencies (numpy)
    let b = library_at(
        "aircraft-runway",
        "[\"1 rad/s\", \"2.5 rad/s\", \"6 rad/s\"]",
    );
    let r = response(&b);
    let expected = [
        (
            (0.205422218096, -0.000557077202),
            (-0.249230769231, 0.006153846154),
            (0.821688872383, -0.002228308806),
        ),
        (
            (0.236697247706, -0.011009174312),
            (0.3, 0.5),
            (0.946788990826, -0.044036697248),
        ),
        (
            (0.221238938053, -0.318584070796),
            (0.030103092784, 0.022268041237),
            (0.884955752212, -1.274336283186),
        ),
    ];
    for (k, (yh1, th1, yh2)) in expected.iter().enumerate() {
        for (f, (re, im)) in [
            (frf(r, &b, "y", "h1"), yh1),
            (frf(r, &b, "theta", "h1"), th1),
            (frf(r, &b, "y", "h2"), yh2),
        ] {
            let h = f.direct().unwrap()[k].unwrap();
            assert!(
                (h.re - re).abs() < 1e-11 && (h.im - im).abs() < 1e-11,
                "{h} against {re} {im}"
            );
        }
    }
    let v = json(&b);
    assert_eq!(v["response"]["inputs"][0]["kind"], "base_motion");
    assert_eq!(v["response"]["frf"][0]["kind"], "transmissibility");
}

#[test]
fn shear_building_participation_and_modal_damping() {
    let a = library("shear-building-ground");
    let r = response(&a);
    assert_eq!(r.damping, DampingModel::Modal);
    let p = &r.participation[0];
    // iota = 1 for a shear building: every floor moves with the ground
    assert_eq!(p.influence.symbolic, Some(vec![ex("1"); 4]));
    let g = p.factors.numeric.as_ref().unwrap();
    let me = p.effective_masses.as_ref().unwrap();
    for (k, (gamma, m_eff)) in [
        (1.3336563327314528, 6461.211209934171),
        (0.45964932367098404, 745.239780761316),
        (0.22920284688153772, 201.08429846051672),
        (0.14727647499933894, 92.46471084399577),
    ]
    .iter()
    .enumerate()
    {
        assert_close(g[k].abs(), *gamma, 1e-9, "Gamma_r");
        assert_close(me[k], *m_eff, 1e-9, "m_eff,r");
    }
    assert_close(me.iter().sum::<f64>(), 7500.0, 1e-12, "the total mass");
    // 5 % in every mode: the roof's transmissibility at 10 rad/s (numpy modal sum)
    let b = library_at("shear-building-ground", "[\"10 rad/s\"]");
    let r = response(&b);
    let f = frf(r, &b, "x4", "h");
    for h in [
        f.direct().unwrap()[0].unwrap(),
        f.modal().unwrap()[0].unwrap(),
    ] {
        assert!(
            (h.re - 1.861240288440885).abs() < 1e-10 && (h.im + 0.22791803514595887).abs() < 1e-10,
            "{h}"
        );
    }
    assert!(r.ratios.iter().all(|z| (z.unwrap() - 0.05).abs() < 1e-12));
}

#[test]
fn every_point_of_every_response_is_in_the_json() {
    for name in [
        "forced-two-masses-dampers",
        "vibration-absorber",
        "tuned-absorber-den-hartog",
        "rayleigh-chain-forced",
        "car-bounce-pitch-forced",
        "aircraft-runway",
        "shear-building-ground",
    ] {
        let a = library(name);
        let v = json(&a);
        let resp = &v["response"];
        let n = resp["frequencies"]["rad_per_s"].as_array().unwrap().len();
        assert_eq!(
            resp["frequencies"]["hz"].as_array().unwrap().len(),
            n,
            "{name}"
        );
        let outputs = resp["outputs"].as_array().unwrap().len();
        let inputs = resp["inputs"].as_array().unwrap().len();
        assert_eq!(
            resp["frf"].as_array().unwrap().len(),
            outputs * inputs,
            "{name}"
        );
        for f in resp["frf"].as_array().unwrap() {
            for route in ["direct", "modal"] {
                if let Some(points) = f[route].as_array() {
                    assert_eq!(points.len(), n, "{name}: {route}");
                }
            }
            // an exact string parses back (j and omega as symbols)
            for key in ["exact", "exact_value"] {
                if let Some(s) = f[key].as_str() {
                    let _: RatFunc = s.parse().unwrap_or_else(|e| panic!("{name}: {s}: {e:?}"));
                }
            }
        }
        // the modal route is never null when it was asked for and there are numbers
        if resp["method"] != "direct" && n > 0 {
            assert!(
                resp["frf"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .all(|f| !f["modal"].is_null()),
                "{name}"
            );
        }
    }
}

// ---- bad input -----------------------------------------------------------------------

fn error(text: &str) -> String {
    match text.parse::<Problem>() {
        Ok(p) => match analyse(p) {
            Ok(_) => panic!("accepted:\n{text}"),
            Err(e) => mdof::Diagnostic::from(e).to_string(),
        },
        Err(d) => d.to_string(),
    }
}

const BASE: &str = r#"
coordinates = ["x1", "x2"]
[parameters]
m = "1 kg"
k = "100 N/m"
h = { unit = "m" }
[energies]
kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
potential = "1/2*k*(x1 - h)^2 + 1/2*k*(x2 - x1)^2"
"#;

#[test]
fn bad_response_sections_are_refused_at_their_place() {
    let cases: &[(&str, &[&str])] = &[
        ("[response]\noutputs = [\"x1\"]", &["[response] has no `inputs`", "problem.toml:10"]),
        ("[response]\ninputs = [\"y\"]", &["`y` is neither a coordinate nor a parameter", "problem.toml:11:11"]),
        ("[response]\ninputs = [\"x1\", \"x1\"]", &["listed twice"]),
        ("[response]\ninputs = []", &["`response.inputs` is empty"]),
        ("[response]\ninputs = [\"k\"]", &["`k` has a value", "a base motion is a function of time"]),
        ("[response]\ninputs = [\"x1\"]\noutputs = [\"x3\"]", &["`x3` is not a coordinate"]),
        ("[response]\ninputs = [\"x1\"]\nmethod = \"fast\"", &["unknown method `fast`", "\"direct\""]),
        ("[response]\ninputs = [\"x1\"]\nfrequencies = { from = \"10 Hz\", to = \"1 Hz\" }", &["the sweep ends below where it starts"]),
        ("[response]\ninputs = [\"x1\"]\nfrequencies = { from = \"0 Hz\", to = \"1 Hz\" }", &["a logarithmic sweep cannot start at 0"]),
        ("[response]\ninputs = [\"x1\"]\nfrequencies = { from = \"1 Hz\", to = \"2 Hz\", points = 1 }", &["`response.frequencies.points` must be a whole number from 2 to 20000"]),
        ("[response]\ninputs = [\"x1\"]\nfrequencies = { from = \"1 Hz\", to = \"2 Hz\", spacing = \"cubic\" }", &["unknown spacing `cubic`"]),
        ("[response]\ninputs = [\"x1\"]\nfrequencies = [\"5 kg\"]", &["`kg` is not a unit of frequency"]),
        ("[response]\ninputs = [\"x1\"]\nfrequencies = [\"-5 rad/s\"]", &["is negative"]),
        ("[response]\ninputs = [\"x1\"]\nfrequencies = [\"k\"]", &["`k` is not a number"]),
        ("[response]\ninputs = [\"x1\"]\nfrequencies = 5", &["must be a table or a list"]),
        ("[response]\ninputs = [\"x1\"]\nmodal_damping = 1.5", &["not between 0 and 1"]),
        ("[response]\ninputs = [\"x1\"]\nmodal_damping = [0.01]", &["has 1 ratios but there are 2 modes"]),
        ("[response]\ninputs = [\"x1\"]\nforce = { x2 = \"F\" }", &["`x2` is not one of the inputs"]),
        ("[response]\ninputs = [\"x1\"]\nforce = { x1 = \"F*sin(t)\" }", &["an amplitude cannot depend on the time t"]),
        ("[response]\ninputs = [\"x1\"]\nnyquist = \"yes\"", &["`nyquist` must be true or false"]),
        ("[response]\ninputs = [\"x1\"]\nspeed = 3", &["unknown key `speed` in [response]"]),
    ];
    for (section, expect) in cases {
        let text = format!("{BASE}{section}\n");
        let e = error(&text);
        for x in *expect {
            assert!(e.contains(x), "{section}:\n{e}\n(expected `{x}`)");
        }
        assert!(
            e.contains("help:") || e.contains("= help"),
            "{section}: no help in\n{e}"
        );
    }
    // a base motion that does not move anything
    let text = BASE.replace("(x1 - h)", "x1") + "[response]\ninputs = [\"h\"]\n";
    assert!(error(&text).contains("the base motion `h` does not appear in the energies or forces"));
    // j is the imaginary unit
    let text = BASE.replace("m = \"1 kg\"", "j = \"1 kg\"\nm = \"1 kg\"");
    assert!(error(&text).contains("`j` cannot be a parameter name"));
    // a base motion's velocity needs the base motion listed as an input
    let text = BASE.to_string() + "dissipation = \"1/2*k*(x1' - h')^2\"\n";
    let e = error(&text);
    assert!(
        e.contains("`h` is not a coordinate, so it has no time derivative")
            && e.contains("[response] inputs"),
        "{e}"
    );
}

#[test]
fn awkward_but_valid_responses_never_panic() {
    let free = r#"
coordinates = ["x1", "x2"]
[parameters]
m = "1 kg"
k = "100 N/m"
[energies]
kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
potential = "1/2*k*(x2 - x1)^2"
"#;
    for section in [
        // the static response of a free system: Z(0) = K is singular
        "[response]\ninputs = [\"x1\"]\nfrequencies = [\"0 rad/s\", \"10 rad/s\"]\nforce = { x1 = \"2\" }",
        // exactly at the elastic natural frequency sqrt(2k/m) of an undamped system
        "[response]\ninputs = [\"x1\"]\nfrequencies = [\"14.142135623730951 rad/s\"]",
        "[response]\ninputs = [\"x1\", \"x2\"]\nfrequencies = { from = \"0 rad/s\", to = \"30 rad/s\", points = 7, spacing = \"linear\" }\nmodal_damping = [0, 0.1]",
        "[response]\ninputs = [\"x2\"]\nmethod = \"modal\"\nnyquist = true",
    ] {
        let text = format!("{free}{section}\n");
        let a = common::lumped(analyse(text.parse::<Problem>().unwrap()).unwrap());
        let v = json(&a);
        assert!(!v["response"].is_null());
        let _ = mdof::render::text(&common::whole(&a), 6);
        let _ = mdof::render::latex(&common::whole(&a), 4);
        let _ = mdof::render::markdown(&common::whole(&a), 4);
        let s = mdof::render::json(&common::whole(&a));
        assert!(!s.contains("NaN") && !s.contains("inf\"") && !s.contains(": inf"), "{section}");
    }
}

#[test]
fn large_systems_give_numbers_with_a_note() {
    // six masses: beyond the closed forms' size
    let mut text = String::from("coordinates = [\"x1\", \"x2\", \"x3\", \"x4\", \"x5\", \"x6\"]\n[parameters]\nm = \"1 kg\"\nk = \"100 N/m\"\nc = \"0.1 N s/m\"\n[energies]\n");
    let names: Vec<String> = (1..=6).map(|i| format!("x{i}")).collect();
    let t: Vec<String> = names.iter().map(|x| format!("1/2*m*{x}'^2")).collect();
    let mut u = vec!["1/2*k*x1^2".to_string()];
    for i in 1..6 {
        u.push(format!("1/2*k*(x{} - x{})^2", i + 1, i));
    }
    text += &format!(
        "kinetic = \"{}\"\npotential = \"{}\"\ndissipation = \"1/2*c*x1'^2\"\n",
        t.join(" + "),
        u.join(" + ")
    );
    text += "[response]\ninputs = [\"x1\"]\n";
    let a = common::lumped(analyse(text.parse::<Problem>().unwrap()).unwrap());
    let v = json(&a);
    assert!(v["response"]["frf"][0]["exact"].is_null());
    assert!(v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .any(|n| n["code"] == "budget_exceeded" && n["path"] == "response.frf.exact"));
    assert!(!v["response"]["frf"][0]["direct"].is_null());
    assert!(!v["response"]["frf"][0]["modal"].is_null());
}

#[test]
fn a_damped_cosine_force_and_a_static_part() {
    // f1 = 10 cos(5 t) + 3: F = 10 j, x(t) = Re(X) sin 5t + Im(X) cos 5t (numpy), the 3 N left out
    let path = format!(
        "{}/tests/problems/damped-harmonic-force.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let a = common::lumped(analyse(Problem::load(&path).unwrap()).unwrap());
    let r = response(&a);
    assert_eq!(r.request.rest.len(), 1);
    assert_eq!(r.request.rest[0].1, ex("3"));
    let expected = [
        (
            0.010693768198023023,
            0.08347016772496359,
            0.08415239496476973,
            1.4433755858013428,
        ),
        (
            0.006773480710273922,
            0.047534199087263494,
            0.048014374137335725,
            1.4292522311487967,
        ),
    ];
    for (t, (re, im, amp, phase)) in r.time.iter().zip(expected) {
        let x = t.phasor.unwrap();
        assert!(
            (x.re - re).abs() < 1e-12 && (x.im - im).abs() < 1e-12,
            "{x}"
        );
        assert!(
            (t.amplitude.unwrap() - amp).abs() < 1e-7 && (t.phase.unwrap() - phase).abs() < 1e-7
        );
        // the exact formula evaluates to the same at t = 0.3
        let f = t.exact.as_ref().unwrap();
        let v = f.eval_f64(&|v| (v.name() == "t").then_some(0.3)).unwrap();
        assert!(
            (v - (re * (1.5f64).sin() + im * (1.5f64).cos())).abs() < 1e-8,
            "{v}"
        );
    }
    let text = mdof::render::text(&common::whole(&a), 6);
    assert!(text.contains("left out of the steady state"), "{text}");
}
