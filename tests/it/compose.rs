//! The composition matrix (issue 23): every input kind against every analysis, one
//! generated test per cell. A cell either works, and its part of the JSON (or the variants'
//! table, or the marks) agrees with the same system written another way to 1e-9 — an
//! element network against its energies, energies against matrices, a flexibility matrix
//! against its stiffness, a beam against its flexibility matrix, Matrix Market files
//! against the matrices in numbers — or it is refused at its key with a message, exit
//! status 2. Never an internal error, never a silent drop. The README's table "What
//! composes" is this matrix.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Clone, Copy, Debug, PartialEq)]
enum In {
    Energies,
    Matrices,
    Flexibility,
    Beam,
    Elements,
    MatrixMarket,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum An {
    ResponseForce,
    ResponseBase,
    Harmonic,
    Initial,
    Iteration,
    Dunkerley,
    Rayleigh,
    Whirling,
    OperatingSpeed,
    Variants,
    Marking,
}

/// What a cell does: works (compared with the same system as `reference`), or is refused
/// with an error naming `key` and saying `why`.
enum Expect {
    Works {
        reference: In,
    },
    Refused {
        key: &'static str,
        why: &'static str,
    },
}

/// The table: what composes (the README's "What composes" says the same).
fn expect(input: In, an: An) -> Expect {
    use An::*;
    use In::*;
    let works = |reference| Expect::Works { reference };
    let reference = match input {
        Energies => Matrices,
        Matrices | Elements => Energies,
        Flexibility => Matrices,
        Beam => Flexibility,
        MatrixMarket => Matrices,
    };
    match (input, an) {
        (Beam, ResponseBase) => Expect::Refused {
            key: "response.inputs",
            why: "does not appear in the energies or forces",
        },
        (MatrixMarket, ResponseBase) => Expect::Refused {
            key: "response.inputs",
            why: "does not appear in the energies or forces",
        },
        (MatrixMarket, Harmonic) => Expect::Refused {
            key: "forces",
            why: "Matrix Market files has none",
        },
        (MatrixMarket, Iteration) => Expect::Refused {
            key: "matrix_iteration",
            why: "files",
        },
        (MatrixMarket, Dunkerley) => Expect::Refused {
            key: "dunkerley",
            why: "files",
        },
        (MatrixMarket, Rayleigh) => Expect::Refused {
            key: "rayleigh",
            why: "files",
        },
        (MatrixMarket, Whirling) => Expect::Refused {
            key: "whirling",
            why: "files",
        },
        (MatrixMarket, OperatingSpeed) => Expect::Refused {
            key: "solve.operating_speed",
            why: "files",
        },
        (MatrixMarket, Initial) => Expect::Refused {
            key: "initial",
            why: "files",
        },
        (MatrixMarket, Marking) => Expect::Refused {
            key: "",
            why: "is a model given by Matrix Market files: it has numbers only",
        },
        (MatrixMarket, Variants) => Expect::Refused {
            key: "variants.k2",
            why: "no parameters to vary",
        },
        _ => works(reference),
    }
}

const CHAIN_PARAMETERS: &str = r#"m1 = { value = "2 kg" }
m2 = { value = "1 kg" }
k1 = { value = "300 N/m" }
k2 = { value = "200 N/m" }
k3 = { value = "100 N/m" }
c1 = { value = "3 N s/m" }
c2 = { value = "2 N s/m" }
c3 = { value = "1 N s/m" }
"#;

/// The numbers of the chain, for the Matrix Market files.
const MASS: [[f64; 2]; 2] = [[2.0, 0.0], [0.0, 1.0]];
const STIFFNESS: [[f64; 2]; 2] = [[500.0, -200.0], [-200.0, 300.0]];
const DAMPING: [[f64; 2]; 2] = [[5.0, -2.0], [-2.0, 3.0]];

/// The system in the input kind: the chain (masses m1, m2; springs k1 from the ground,
/// k2 between, k3 to the ground; dampers c1 from the ground, c2 between, c3 to the ground,
/// C = K/100, so that every modal route is exact), or for a beam a
/// cantilever with m1 at L/2 and m2 at L (its flexibility L^3/(48 EI) [[2, 5], [5, 16]]).
fn system(input: In, an: An) -> String {
    let base = an == An::ResponseBase;
    let harmonic = an == An::Harmonic;
    let damped = an != An::Initial;
    let beam_like = input == In::Beam;
    let mut s = String::from("coordinates = [\"x1\", \"x2\"]\n[parameters]\n");
    if beam_like {
        s.push_str("m1 = { value = \"2 kg\" }\nm2 = { value = \"1 kg\" }\nL = { value = \"1 m\" }\nEI = { value = \"100 N m^2\" }\n");
    } else {
        s.push_str(CHAIN_PARAMETERS);
    }
    if base {
        s.push_str("h = { unit = \"m\", description = \"ground motion under k1 and c1\" }\n");
    }
    if harmonic {
        s.push_str("F0 = { value = \"10 N\" }\nOmega = { value = \"5 rad/s\" }\n");
    }
    if matches!(an, An::Whirling) {
        s.push_str("g = { value = \"9.81 m/s^2\" }\n");
    }
    let ground = if base { "h" } else { "ground" };
    let (h, hd) = if base { (" - h", " - h'") } else { ("", "") };
    let c = |x: &str| if damped { x.to_string() } else { String::new() };
    match input {
        In::Energies => {
            s.push_str("[energies]\nkinetic = \"1/2*m1*x1'^2 + 1/2*m2*x2'^2\"\n");
            s.push_str(&format!(
                "potential = \"1/2*k1*(x1{h})^2 + 1/2*k2*(x2 - x1)^2 + 1/2*k3*x2^2\"\n"
            ));
            s.push_str(&c(&format!(
                "dissipation = \"1/2*c1*(x1'{hd})^2 + 1/2*c2*(x2' - x1')^2 + 1/2*c3*x2'^2\"\n"
            )));
            if harmonic {
                s.push_str("[forces]\nx1 = \"F0*sin(Omega*t)\"\n");
            }
        }
        In::Matrices => {
            s.push_str("[matrices]\nmass = [[\"m1\", 0], [0, \"m2\"]]\n");
            s.push_str("stiffness = [[\"k1 + k2\", \"-k2\"], [\"-k2\", \"k2 + k3\"]]\n");
            s.push_str(&c(
                "damping = [[\"c1 + c2\", \"-c2\"], [\"-c2\", \"c2 + c3\"]]\n",
            ));
            if harmonic {
                s.push_str("[forces]\nx1 = \"F0*sin(Omega*t)\"\n");
            }
            if base {
                s.push_str("[forces]\nx1 = \"k1*h + c1*h'\"\n");
            }
        }
        In::Flexibility => {
            s.push_str("[matrices]\nmass = [[\"m1\", 0], [0, \"m2\"]]\n");
            s.push_str("flexibility = { factor = \"1/(k1*k2 + k1*k3 + k2*k3)\", entries = [[\"k2 + k3\", \"k2\"], [\"k2\", \"k1 + k2\"]] }\n");
            s.push_str(&c(
                "damping = [[\"c1 + c2\", \"-c2\"], [\"-c2\", \"c2 + c3\"]]\n",
            ));
            if harmonic {
                s.push_str("[forces]\nx1 = \"F0*sin(Omega*t)\"\n");
            }
            if base {
                s.push_str("[forces]\nx1 = \"k1*h + c1*h'\"\n");
            }
        }
        In::Beam => {
            s.push_str("[beam]\nsupport = \"cantilever\"\nlength = \"L\"\nEI = \"EI\"\n");
            s.push_str(
                "masses = [{ at = \"L/2\", mass = \"m1\" }, { at = \"L\", mass = \"m2\" }]\n",
            );
            if harmonic {
                s.push_str("[forces]\nx1 = \"F0*sin(Omega*t)\"\n");
            }
        }
        In::Elements => {
            s.push_str("[elements]\nmasses = [{ at = \"x1\", mass = \"m1\" }, { at = \"x2\", mass = \"m2\" }]\n");
            s.push_str(&format!("springs = [{{ from = \"{ground}\", to = \"x1\", k = \"k1\" }}, {{ from = \"x1\", to = \"x2\", k = \"k2\" }}, {{ from = \"x2\", to = \"ground\", k = \"k3\" }}]\n"));
            s.push_str(&c(&format!("dampers = [{{ from = \"{ground}\", to = \"x1\", c = \"c1\" }}, {{ from = \"x1\", to = \"x2\", c = \"c2\" }}, {{ from = \"x2\", to = \"ground\", c = \"c3\" }}]\n")));
            if harmonic {
                s.push_str("forces = [{ at = \"x1\", force = \"F0*sin(Omega*t)\" }]\n");
            }
        }
        In::MatrixMarket => {
            s = String::from(
                "[matrices]\nmass = { file = \"M.mtx\" }\nstiffness = { file = \"K.mtx\" }\n",
            );
            s.push_str(&c("damping = { file = \"C.mtx\" }\n"));
            if base {
                s.push_str("[parameters]\nh = { unit = \"m\" }\n");
            }
            if harmonic {
                s.push_str("[forces]\nx1 = \"10*sin(5*t)\"\n");
            }
        }
    }
    s
}

/// The beam's flexibility written as a matrix: the beam's reference.
fn beam_as_flexibility(an: An) -> String {
    let mut s = String::from("coordinates = [\"x1\", \"x2\"]\n[parameters]\nm1 = { value = \"2 kg\" }\nm2 = { value = \"1 kg\" }\nL = { value = \"1 m\" }\nEI = { value = \"100 N m^2\" }\n");
    if an == An::Harmonic {
        s.push_str("F0 = { value = \"10 N\" }\nOmega = { value = \"5 rad/s\" }\n");
    }
    if matches!(an, An::Whirling) {
        s.push_str("g = { value = \"9.81 m/s^2\" }\n");
    }
    s.push_str("[matrices]\nmass = [[\"m1\", 0], [0, \"m2\"]]\nflexibility = { factor = \"L^3/(48*EI)\", entries = [[2, 5], [5, 16]] }\n");
    if an == An::Harmonic {
        s.push_str("[forces]\nx1 = \"F0*sin(Omega*t)\"\n");
    }
    s
}

/// The analysis's sections.
fn analysis(an: An, input: In) -> String {
    let files = input == In::MatrixMarket;
    let outputs = if files {
        "outputs = [\"x1\", \"x2\"]\n"
    } else {
        ""
    };
    match an {
        An::ResponseForce => format!("[response]\ninputs = [\"x1\"]\n{outputs}frequencies = [\"3 rad/s\", \"11 rad/s\", \"40 rad/s\"]\nmethod = \"both\"\n"),
        An::ResponseBase => format!("[response]\ninputs = [\"h\"]\n{outputs}frequencies = [\"3 rad/s\", \"11 rad/s\", \"40 rad/s\"]\nmethod = \"both\"\n"),
        An::Harmonic => String::new(),
        An::Initial => "[initial]\ndisplacements = { x1 = \"10 mm\" }\nvelocities = { x2 = \"0.1 m/s\" }\n".into(),
        An::Iteration => "[matrix_iteration]\niterations = 4\nmodes = 2\n".into(),
        An::Dunkerley => "[dunkerley]\n".into(),
        An::Rayleigh => "[rayleigh]\ntrial = \"static\"\n".into(),
        An::Whirling => "[whirling]\n".into(),
        An::OperatingSpeed => "[solve]\noperating_speed = \"100 rpm\"\n".into(),
        An::Variants => match input {
            In::Beam => "[variants]\nEI = [\"100 N m^2\", \"200 N m^2\", \"300 N m^2\"]\nm2 = [\"1 kg\", \"2 kg\"]\nanswers = [\"natural_frequencies\", \"mode_shapes\"]\n".into(),
            _ => "[variants]\nk2 = [\"100 N/m\", \"200 N/m\", \"300 N/m\"]\nm2 = [\"1 kg\", \"2 kg\"]\nanswers = [\"natural_frequencies\", \"mode_shapes\"]\n".into(),
        },
        An::Marking => "[marking]\ntolerance = \"0.5 %\"\n[marking.parts]\nnatural_frequencies = 2\nmode_shapes = 2\n".into(),
    }
}

fn problem_text(input: In, an: An) -> String {
    let body = system(input, an);
    format!(
        "title = \"{input:?} with {an:?}\"\n{body}{}",
        analysis(an, input)
    )
}

/// The reference: the same system written another way.
fn reference_text(reference: In, input: In, an: An) -> String {
    if input == In::Beam {
        return format!(
            "title = \"beam as flexibility\"\n{}{}",
            beam_as_flexibility(an),
            analysis(an, In::Beam)
        );
    }
    problem_text(reference, an)
}

fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mdof-compose-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write_matrix_market(dir: &Path) {
    for (name, m) in [("M", MASS), ("K", STIFFNESS), ("C", DAMPING)] {
        let mut s = String::from("%%MatrixMarket matrix coordinate real symmetric\n2 2 3\n");
        for (i, j) in [(0, 0), (1, 0), (1, 1)] {
            s.push_str(&format!("{} {} {}\n", i + 1, j + 1, m[i][j]));
        }
        std::fs::write(dir.join(format!("{name}.mtx")), s).unwrap();
    }
}

struct Run {
    status: i32,
    stdout: String,
    stderr: String,
}

fn mdof(args: &[&str]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(args)
        .output()
        .unwrap();
    Run {
        status: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into(),
        stderr: String::from_utf8_lossy(&out.stderr).into(),
    }
}

/// The JSON key an analysis writes its part under.
fn key(an: An) -> &'static str {
    match an {
        An::ResponseForce | An::ResponseBase | An::Harmonic => "response",
        An::Initial => "free_response",
        An::Iteration => "matrix_iteration",
        An::Dunkerley => "dunkerley",
        An::Rayleigh => "rayleigh",
        An::Whirling => "whirling",
        An::OperatingSpeed => "operating_speed",
        An::Variants | An::Marking => "natural_frequencies",
    }
}

/// Every number under a JSON value, with its path; keys that name how a value was found
/// (not what it is) are skipped, as are self-check residuals.
fn numbers(v: &Value, path: &str, out: &mut Vec<(String, f64)>) {
    const SKIP: &[&str] = &[
        "residual",
        "difference",
        "closed_agreement",
        "agreement",
        "orthogonality",
        "solves",
        "factor_entries",
        "restarts",
        "basis_size",
        "block_size",
    ];
    match v {
        Value::Number(n) => out.push((path.to_string(), n.as_f64().unwrap())),
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                numbers(x, &format!("{path}[{i}]"), out);
            }
        }
        Value::Object(o) => {
            for (k, x) in o {
                if SKIP.iter().any(|s| k.contains(s)) {
                    continue;
                }
                numbers(x, &format!("{path}.{k}"), out);
            }
        }
        _ => {}
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1e-12)
}

/// Numbers of `got` agree with those of `want` at the same paths; at least `least` of them.
fn agree(got: &Value, want: &Value, what: &str, least: usize) {
    let (mut g, mut w) = (Vec::new(), Vec::new());
    numbers(got, "", &mut g);
    numbers(want, "", &mut w);
    let want: std::collections::HashMap<_, _> = w.into_iter().collect();
    let mut compared = 0;
    for (p, x) in &g {
        if let Some(y) = want.get(p) {
            assert!(close(*x, *y), "{what}: {p} = {x} against {y}");
            compared += 1;
        }
    }
    assert!(
        compared >= least,
        "{what}: only {compared} numbers compared"
    );
}

fn solve_json(dir: &Path, name: &str, text: &str) -> Value {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    let run = mdof(&["solve", path.to_str().unwrap(), "--format", "json"]);
    assert_eq!(run.status, 0, "{text}\n{}", run.stderr);
    serde_json::from_str(&run.stdout).unwrap()
}

/// The variants table of a problem, from `mdof variants`, without its id column.
fn variants_table(dir: &Path, name: &str, text: &str) -> Vec<Vec<String>> {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    let out = dir.join(format!("{name}-variants"));
    let run = mdof(&[
        "variants",
        path.to_str().unwrap(),
        "--count",
        "3",
        "--seed",
        "4",
        "-o",
        out.to_str().unwrap(),
        "--no-pdf",
    ]);
    assert_eq!(run.status, 0, "{text}\n{}", run.stderr);
    let csv = std::fs::read_to_string(out.join("variants.csv")).unwrap();
    csv.lines()
        .skip(1)
        .map(|l| l.split(',').skip(1).map(str::to_string).collect())
        .collect()
}

fn table_agrees(got: &[Vec<String>], want: &[Vec<String>], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}");
    assert!(!got.is_empty(), "{what}: no variants");
    for (g, w) in got.iter().zip(want) {
        for (a, b) in g.iter().zip(w) {
            match (a.trim().parse::<f64>(), b.trim().parse::<f64>()) {
                (Ok(x), Ok(y)) => assert!(close(x, y), "{what}: {a} against {b}"),
                _ => assert_eq!(a, b, "{what}"),
            }
        }
    }
}

/// The marks of an answer file giving the reference's frequencies and modes.
fn marks(dir: &Path, name: &str, text: &str, reference: &Value) -> (f64, f64) {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    let hz: Vec<String> = reference["natural_frequencies"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| format!("\"{:.8} rad/s\"", f["rad_per_s"].as_f64().unwrap()))
        .collect();
    let modes: Vec<String> = reference["mode_shapes"]["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            let v: Vec<String> = m
                .as_array()
                .unwrap()
                .iter()
                .map(|x| format!("{:.10}", x.as_f64().unwrap()))
                .collect();
            format!("[{}]", v.join(", "))
        })
        .collect();
    let answers = dir.join(format!("{name}-answers.toml"));
    std::fs::write(
        &answers,
        format!(
            "student = \"s1\"\n[answers]\nnatural_frequencies = [{}]\nmode_shapes = [{}]\n",
            hz.join(", "),
            modes.join(", ")
        ),
    )
    .unwrap();
    let run = mdof(&[
        "check",
        "--problem",
        path.to_str().unwrap(),
        answers.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!(run.status == 0 || run.status == 1, "{}", run.stderr);
    let v: Value = serde_json::from_str(&run.stdout).unwrap();
    (v["marks"].as_f64().unwrap(), v["max"].as_f64().unwrap())
}

fn cell(input: In, an: An) {
    let name = format!("{input:?}-{an:?}");
    let dir = folder(&name);
    if input == In::MatrixMarket {
        write_matrix_market(&dir);
    }
    let text = problem_text(input, an);
    match expect(input, an) {
        Expect::Refused { key, why } => {
            let path = dir.join("p.toml");
            std::fs::write(&path, &text).unwrap();
            let run = match an {
                An::Variants => {
                    let out = dir.join("v");
                    mdof(&[
                        "variants",
                        path.to_str().unwrap(),
                        "--count",
                        "2",
                        "-o",
                        out.to_str().unwrap(),
                        "--no-pdf",
                    ])
                }
                An::Marking => {
                    let answers = dir.join("answers.toml");
                    std::fs::write(&answers, "[answers]\nnatural_frequencies = [\"1 rad/s\"]\n")
                        .unwrap();
                    mdof(&[
                        "check",
                        "--problem",
                        path.to_str().unwrap(),
                        answers.to_str().unwrap(),
                    ])
                }
                _ => mdof(&["solve", path.to_str().unwrap()]),
            };
            assert_eq!(
                run.status, 2,
                "{name}: not refused\n{text}\n{}{}",
                run.stdout, run.stderr
            );
            assert!(
                key.is_empty() || run.stderr.contains(&format!("key `{key}")),
                "{name}: refused, but not at `{key}`:\n{}",
                run.stderr
            );
            assert!(run.stderr.contains(why), "{name}: {}", run.stderr);
            assert!(!run.stderr.contains("internal error"), "{}", run.stderr);
        }
        Expect::Works { reference } => {
            if reference == In::MatrixMarket || input == In::MatrixMarket {
                write_matrix_market(&dir);
            }
            let other = reference_text(reference, input, an);
            match an {
                An::Variants => {
                    let got = variants_table(&dir, "p.toml", &text);
                    let want = variants_table(&dir, "r.toml", &other);
                    table_agrees(&got, &want, &name);
                }
                An::Marking => {
                    let want = solve_json(&dir, "r.toml", &other);
                    let got = marks(&dir, "p.toml", &text, &want);
                    assert_eq!(got.0, got.1, "{name}: the reference's answers lose marks");
                    assert!(got.1 > 0.0, "{name}: nothing marked");
                }
                _ => {
                    let got = solve_json(&dir, "p.toml", &text);
                    let want = solve_json(&dir, "r.toml", &other);
                    let k = key(an);
                    assert!(
                        !got[k].is_null(),
                        "{name}: `{k}` is null (dropped?)\n{}",
                        got["notes"]
                    );
                    assert!(!want[k].is_null(), "{name}: reference `{k}` is null");
                    agree(&got[k], &want[k], &name, 2);
                    if input != In::MatrixMarket {
                        // the same M, C, K and f, exactly
                        for m in [
                            "mass_matrix",
                            "stiffness_matrix",
                            "damping_matrix",
                            "forces",
                        ] {
                            assert_eq!(got[m], want[m], "{name}: {m}");
                        }
                    }
                    agree(
                        &got["natural_frequencies"],
                        &want["natural_frequencies"],
                        &name,
                        2,
                    );
                }
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

macro_rules! cells {
    ($($name:ident: $input:ident, $an:ident;)*) => {
        $(
            #[test]
            fn $name() {
                cell(In::$input, An::$an);
            }
        )*
    };
}

cells! {
    energies_response_force: Energies, ResponseForce;
    energies_response_base: Energies, ResponseBase;
    energies_harmonic_forces: Energies, Harmonic;
    energies_initial: Energies, Initial;
    energies_matrix_iteration: Energies, Iteration;
    energies_dunkerley: Energies, Dunkerley;
    energies_rayleigh: Energies, Rayleigh;
    energies_whirling: Energies, Whirling;
    energies_operating_speed: Energies, OperatingSpeed;
    energies_variants: Energies, Variants;
    energies_marking: Energies, Marking;
    matrices_response_force: Matrices, ResponseForce;
    matrices_response_base: Matrices, ResponseBase;
    matrices_harmonic_forces: Matrices, Harmonic;
    matrices_initial: Matrices, Initial;
    matrices_matrix_iteration: Matrices, Iteration;
    matrices_dunkerley: Matrices, Dunkerley;
    matrices_rayleigh: Matrices, Rayleigh;
    matrices_whirling: Matrices, Whirling;
    matrices_operating_speed: Matrices, OperatingSpeed;
    matrices_variants: Matrices, Variants;
    matrices_marking: Matrices, Marking;
    flexibility_response_force: Flexibility, ResponseForce;
    flexibility_response_base: Flexibility, ResponseBase;
    flexibility_harmonic_forces: Flexibility, Harmonic;
    flexibility_initial: Flexibility, Initial;
    flexibility_matrix_iteration: Flexibility, Iteration;
    flexibility_dunkerley: Flexibility, Dunkerley;
    flexibility_rayleigh: Flexibility, Rayleigh;
    flexibility_whirling: Flexibility, Whirling;
    flexibility_operating_speed: Flexibility, OperatingSpeed;
    flexibility_variants: Flexibility, Variants;
    flexibility_marking: Flexibility, Marking;
    beam_response_force: Beam, ResponseForce;
    beam_response_base: Beam, ResponseBase;
    beam_harmonic_forces: Beam, Harmonic;
    beam_initial: Beam, Initial;
    beam_matrix_iteration: Beam, Iteration;
    beam_dunkerley: Beam, Dunkerley;
    beam_rayleigh: Beam, Rayleigh;
    beam_whirling: Beam, Whirling;
    beam_operating_speed: Beam, OperatingSpeed;
    beam_variants: Beam, Variants;
    beam_marking: Beam, Marking;
    elements_response_force: Elements, ResponseForce;
    elements_response_base: Elements, ResponseBase;
    elements_harmonic_forces: Elements, Harmonic;
    elements_initial: Elements, Initial;
    elements_matrix_iteration: Elements, Iteration;
    elements_dunkerley: Elements, Dunkerley;
    elements_rayleigh: Elements, Rayleigh;
    elements_whirling: Elements, Whirling;
    elements_operating_speed: Elements, OperatingSpeed;
    elements_variants: Elements, Variants;
    elements_marking: Elements, Marking;
    matrix_market_response_force: MatrixMarket, ResponseForce;
    matrix_market_response_base: MatrixMarket, ResponseBase;
    matrix_market_harmonic_forces: MatrixMarket, Harmonic;
    matrix_market_initial: MatrixMarket, Initial;
    matrix_market_matrix_iteration: MatrixMarket, Iteration;
    matrix_market_dunkerley: MatrixMarket, Dunkerley;
    matrix_market_rayleigh: MatrixMarket, Rayleigh;
    matrix_market_whirling: MatrixMarket, Whirling;
    matrix_market_operating_speed: MatrixMarket, OperatingSpeed;
    matrix_market_variants: MatrixMarket, Variants;
    matrix_market_marking: MatrixMarket, Marking;
}

/// The issue's seams, as a lecturer met them: the shipped quarter car plus three lines of
/// `[response]` gives its transmissibilities (it stopped with "the three routes disagree");
/// the road force k_t h drives x_u, and at low frequency both masses follow the road.
#[test]
fn the_quarter_car_with_a_response_gives_its_transmissibilities() {
    let dir = folder("quarter-car");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/problems/quarter-car.toml"
    ))
    .unwrap()
        + "\n[response]\ninputs = [\"h\"]\nfrequencies = [\"0.001 rad/s\", \"10 rad/s\"]\n";
    let v = solve_json(&dir, "qc.toml", &text);
    let frf = v["response"]["frf"].as_array().expect("the response");
    assert_eq!(frf.len(), 2);
    for t in frf {
        assert_eq!(t["kind"], "transmissibility", "{t}");
        let low = &t["direct"][0];
        assert!(
            (low["magnitude"].as_f64().unwrap() - 1.0).abs() < 1e-4,
            "{t}"
        );
    }
    assert_eq!(
        v["response"]["inputs"][0]["kind"], "base_motion",
        "{}",
        v["response"]["inputs"]
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A harmonic force of an element network is a forced response (it was silently dropped):
/// X = (0.084848, 0.048485) m, as for the same system written with energies.
#[test]
fn a_harmonic_element_force_is_a_forced_response() {
    let dir = folder("element-force");
    let head = "coordinates = [\"x1\", \"x2\"]\n[parameters]\nm = { value = \"1 kg\" }\nk = { value = \"100 N/m\" }\nF0 = { value = \"10 N\" }\nOmega = { value = \"5 rad/s\" }\n";
    let elements = format!("title = \"e\"\n{head}[elements]\nmasses = [{{ at = \"x1\", mass = \"m\" }}, {{ at = \"x2\", mass = \"m\" }}]\nsprings = [{{ from = \"ground\", to = \"x1\", k = \"k\" }}, {{ from = \"x1\", to = \"x2\", k = \"k\" }}, {{ from = \"x2\", to = \"ground\", k = \"k\" }}]\nforces = [{{ at = \"x1\", force = \"F0*sin(Omega*t)\" }}]\n");
    let energies = format!("title = \"e\"\n{head}[energies]\nkinetic = \"1/2*m*x1'^2 + 1/2*m*x2'^2\"\npotential = \"1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2\"\n[forces]\nx1 = \"F0*sin(Omega*t)\"\n");
    let got = solve_json(&dir, "e.toml", &elements);
    let want = solve_json(&dir, "l.toml", &energies);
    let x: Vec<f64> = got["response"]["amplitudes"]
        .as_array()
        .expect("amplitudes")
        .iter()
        .map(|a| a["values"][0]["re"].as_f64().unwrap())
        .collect();
    assert!(
        (x[0] - 0.0848485).abs() < 1e-6 && (x[1] - 0.0484848).abs() < 1e-6,
        "{x:?}"
    );
    agree(&got["response"], &want["response"], "element force", 6);
    let _ = std::fs::remove_dir_all(&dir);
}

/// True notes: an unstable mode against an operating speed is named as such (not "rigid-body
/// mode"), and the verdict says the equilibrium is unstable whatever the speed.
#[test]
fn the_speed_verdict_names_unstable_modes() {
    let dir = folder("unstable-speed");
    let path = dir.join("u.toml");
    std::fs::write(&path, "title = \"u\"\ncoordinates = [\"x1\", \"x2\"]\n[matrices]\nmass = [[1, 0], [0, 1]]\nstiffness = [[-100, 0], [0, 400]]\n[solve]\noperating_speed = \"10 rad/s\"\n").unwrap();
    let run = mdof(&["solve", path.to_str().unwrap()]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert!(
        run.stdout.contains("unstable mode (no frequency)")
            && !run.stdout.contains("rigid-body mode"),
        "{}",
        run.stdout
    );
    // issue 24: an unstable system is never called safe, and the null ratio has its note
    assert!(
        run.stdout
            .contains("Not safe: the equilibrium is unstable, so mode 1 diverges at any speed."),
        "{}",
        run.stdout
    );
    assert!(!run.stdout.contains("Safe:"), "{}", run.stdout);
    let v = solve_json(&dir, "u.toml", &std::fs::read_to_string(&path).unwrap());
    let speed = &v["operating_speed"];
    assert_eq!(speed["safe"], false, "{speed}");
    assert!(
        speed["ratios"][0].is_null() && speed["ratios"][1] == 0.5,
        "{speed}"
    );
    let gaps = mdof_report::json::unexplained(&v);
    assert!(
        !gaps.iter().any(|g| g.starts_with("operating_speed")),
        "{gaps:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Long forms everywhere (issue 23): with three distinct masses and springs the exact
/// iterates of matrix iteration, the sweeping matrix and Rayleigh's working outgrow 240
/// characters; every line of those steps stays within it (numbers at the values take their
/// place, note `long_form`), and the JSON keeps them exactly.
#[test]
fn iterates_and_estimates_keep_the_240_character_rule() {
    let dir = folder("long-forms");
    let text = r#"title = "Three masses, three springs"
coordinates = ["x1", "x2", "x3"]
[parameters]
m1 = { value = "1 kg" }
m2 = { value = "2 kg" }
m3 = { value = "3 kg" }
k1 = { value = "7 N/m" }
k2 = { value = "5 N/m" }
k3 = { value = "3 N/m" }
[energies]
kinetic = "1/2*m1*x1'^2 + 1/2*m2*x2'^2 + 1/2*m3*x3'^2"
potential = "1/2*k1*x1^2 + 1/2*k2*(x2 - x1)^2 + 1/2*k3*(x3 - x2)^2"
[matrix_iteration]
iterations = 3
modes = 2
[dunkerley]
[rayleigh]
trial = "static"
"#;
    let path = dir.join("p.toml");
    std::fs::write(&path, text).unwrap();
    let run = mdof(&["solve", path.to_str().unwrap()]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let from = run.stdout.find("Matrix iteration").expect("the iteration");
    let to = run.stdout.find("Self-check.").unwrap();
    let steps = &run.stdout[from..to];
    for line in steps.lines() {
        assert!(
            line.chars().count() <= 240,
            "{} characters: {line}",
            line.chars().count()
        );
    }
    assert!(
        steps.contains("[D] u_2 = 0.284906*(1, 1.69694, -0.768879), omega^2 ~ 3.50993"),
        "{steps}"
    );
    assert!(steps.contains("omega_1^2 ~ 322/787"), "{steps}");
    let v = solve_json(&dir, "p.toml", text);
    let notes = v["notes"].as_array().unwrap();
    for path in ["matrix_iteration.runs.iterations", "rayleigh.mass_form"] {
        assert!(
            notes
                .iter()
                .any(|n| n["code"] == "long_form" && n["path"] == path),
            "{path}: {notes:?}"
        );
    }
    // the JSON keeps the exact forms
    assert!(v["rayleigh"]["mass_form"].as_str().unwrap().len() > 240);
    assert!(
        v["matrix_iteration"]["runs"][1]["iterations"][2]["product"][0]
            .as_str()
            .unwrap()
            .contains('/')
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// True notes: the modes of a frequency equation with one irreducible cubic (three masses
/// and springs in six symbols) have no closed form and are numbered by size, which is a
/// proof of their order (M positive definite, K symmetric: the roots are real), so no note
/// says the order depends on the values.
#[test]
fn modes_numbered_by_size_of_one_polynomial_are_in_proven_order() {
    let dir = folder("order");
    let text = "title = \"o\"\ncoordinates = [\"x1\", \"x2\", \"x3\"]\n[parameters]\nm1 = {}\nm2 = {}\nm3 = {}\nk1 = {}\nk2 = {}\nk3 = {}\n[energies]\nkinetic = \"1/2*m1*x1'^2 + 1/2*m2*x2'^2 + 1/2*m3*x3'^2\"\npotential = \"1/2*k1*x1^2 + 1/2*k2*(x2 - x1)^2 + 1/2*k3*(x3 - x2)^2\"\n";
    let v = solve_json(&dir, "o.toml", text);
    assert!(
        v["eigenvalues"]
            .as_array()
            .unwrap()
            .iter()
            .all(|e| e["exact"].is_null()),
        "{}",
        v["eigenvalues"]
    );
    let notes = v["notes"].as_array().unwrap();
    assert!(
        !notes.iter().any(|n| n["code"] == "order_depends_on_values"),
        "{notes:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// issue 22: a symbolic tridiagonal chain given by `[matrices]` in m and k only (M = m I,
/// K = k T with T numbers) has eigenvalues c_i k / m with c_i numbers, so the order of its
/// modes is fixed for every positive m and k; a note listing every neighbouring pair
/// ("which of modes 1 and 2 ... depends on the parameter values") was false.
#[test]
fn modes_of_matrices_one_scalar_times_numbers_are_in_proven_order() {
    let dir = folder("scaled-order");
    // over the 64 coordinates whose frequency equation is expanded: numeric modes only
    let n = 70;
    let coordinates: Vec<String> = (1..=n).map(|i| format!("\"x{i}\"")).collect();
    let row = |i: usize, f: &dyn Fn(usize, usize) -> String| -> String {
        let cells: Vec<String> = (0..n).map(|j| f(i, j)).collect();
        format!("[{}]", cells.join(", "))
    };
    let mass: Vec<String> = (0..n)
        .map(|i| row(i, &|i, j| if i == j { "\"m\"".into() } else { "0".into() }))
        .collect();
    let stiffness: Vec<String> = (0..n)
        .map(|i| {
            row(i, &|i, j| match i.abs_diff(j) {
                0 => "\"2*k\"".into(),
                1 => "\"-k\"".into(),
                _ => "0".into(),
            })
        })
        .collect();
    let text = format!(
        "title = \"tridiagonal\"\ncoordinates = [{}]\n[parameters]\nm = {{}}\nk = {{}}\n[matrices]\nmass = [{}]\nstiffness = [{}]\n",
        coordinates.join(", "),
        mass.join(", "),
        stiffness.join(", ")
    );
    let v = solve_json(&dir, "tri.toml", &text);
    let notes = v["notes"].as_array().unwrap();
    assert!(
        !notes.iter().any(|n| n["code"] == "order_depends_on_values"),
        "{notes:?}"
    );
    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), n);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Values are values (issue 24): with numeric modes and every force valued (F = 10 N), the
/// modal equations end in numbers (`= 12.9022`), never `0.613999*F` or `1*F`, at the
/// digits of the rest of the key; the modal forces in the JSON are the same numbers.
#[test]
fn modal_equations_at_the_values_end_in_numbers() {
    let dir = folder("modal-values");
    let text = "title = \"three masses forced\"\ncoordinates = [\"x1\", \"x2\", \"x3\"]\n[parameters]\nm1 = \"1 kg\"\nm2 = \"2 kg\"\nm3 = \"3 kg\"\nk1 = \"7 N/m\"\nk2 = \"5 N/m\"\nk3 = \"4 N/m\"\nF = \"10 N\"\n[energies]\nkinetic = \"1/2*m1*x1'^2 + 1/2*m2*x2'^2 + 1/2*m3*x3'^2\"\npotential = \"1/2*k1*x1^2 + 1/2*k2*(x2 - x1)^2 + 1/2*k3*(x3 - x2)^2\"\n[forces]\nx1 = \"F\"\nx3 = \"F\"\n";
    let v = solve_json(&dir, "f.toml", text);
    let equations: Vec<&str> = v["modal_equations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e.as_str().unwrap())
        .collect();
    let forces = v["modal_forces"]["values"].as_array().unwrap();
    assert_eq!(equations.len(), 3);
    for (e, f) in equations.iter().zip(forces) {
        assert!(!e.contains('F'), "{e}");
        let rhs: f64 = e.rsplit(" = ").next().unwrap().parse().unwrap();
        let f = f.as_f64().unwrap();
        assert!((rhs - f).abs() <= 1e-5 * f.abs(), "{e} against {f}");
    }
    let md = mdof(&[
        "solve",
        dir.join("f.toml").to_str().unwrap(),
        "--format",
        "md",
    ]);
    assert_eq!(md.status, 0, "{}", md.stderr);
    let uncoupled = md.stdout.split("the equations uncouple:").nth(1).unwrap();
    let block = uncoupled.split("\\end{aligned}").next().unwrap();
    assert!(block.contains("p_{1}") && !block.contains('F'), "{block}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A method that does not apply is a note (issue 23): with `k = "0 N/m"` K is invertible
/// in the parameters but singular at the values, so matrix iteration (D = K^-1 M, which
/// stopped the whole solution with "D u vanished"), Dunkerley's estimate (which said
/// "omega_1^2 ~ 0 ... as a lower bound it holds") and the static Rayleigh trial do not
/// apply: each is a `not_applicable` note naming the zero value, and the rest is written.
#[test]
fn a_zero_stiffness_value_makes_the_methods_needing_k_inverse_not_applicable() {
    let dir = folder("zero-stiffness");
    let text = "title = \"e\"\ncoordinates = [\"x1\", \"x2\"]\n[parameters]\nm = { value = \"1 kg\" }\nk = { value = \"0 N/m\" }\n[energies]\nkinetic = \"1/2*m*x1'^2 + 1/2*m*x2'^2\"\npotential = \"1/2*k*x1^2 + 1/2*k*(x2-x1)^2\"\n[dunkerley]\n[rayleigh]\ntrial = \"static\"\n[matrix_iteration]\n";
    let v = solve_json(&dir, "e.toml", text);
    let notes = v["notes"].as_array().unwrap();
    for method in ["matrix_iteration", "dunkerley", "rayleigh"] {
        assert!(v[method].is_null(), "{method}: {}", v[method]);
        let n = notes
            .iter()
            .find(|n| n["code"] == "not_applicable" && n["path"] == method)
            .unwrap_or_else(|| panic!("no note for {method}: {notes:?}"));
        assert!(
            n["message"]
                .as_str()
                .unwrap()
                .contains("k = 0 N/m makes K singular at the values"),
            "{n}"
        );
    }
    assert!(v["natural_frequencies"]
        .as_array()
        .is_some_and(|f| f.len() == 2));
    let run = mdof(&["solve", dir.join("e.toml").to_str().unwrap()]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert!(!run.stdout.contains("lower bound holds"), "{}", run.stdout);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The same rule for every estimate (issue 23): on an unstable system (M = I,
/// K = diag(-100, 400)) Dunkerley's estimate does not apply, so neither does the whirling
/// speed, whose working includes Dunkerley's bound; it compared -70.59 with "20.0000 rad/s"
/// and said the upper bound FAILS, and its Dunkerley part said the bound holds. Rayleigh's
/// quotient is compared with the lowest eigenvalue, -100, which it bounds.
#[test]
fn the_whirling_speed_of_an_unstable_system_is_not_applicable() {
    let dir = folder("unstable-whirling");
    let text = "title = \"u\"\ncoordinates = [\"x1\", \"x2\"]\n[matrices]\nmass = [[1, 0], [0, 1]]\nstiffness = [[-100, 0], [0, 400]]\n[dunkerley]\n[rayleigh]\ntrial = \"static\"\n[whirling]\n";
    let v = solve_json(&dir, "u.toml", text);
    let notes = v["notes"].as_array().unwrap();
    for method in ["dunkerley", "whirling"] {
        assert!(v[method].is_null(), "{method}: {}", v[method]);
        let n = notes
            .iter()
            .find(|n| n["code"] == "not_applicable" && n["path"] == method)
            .unwrap_or_else(|| panic!("no note for {method}: {notes:?}"));
        assert!(
            n["message"]
                .as_str()
                .unwrap()
                .contains("lambda = -100 s^-2"),
            "{n}"
        );
    }
    let run = mdof(&["solve", dir.join("u.toml").to_str().unwrap()]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert!(!run.stdout.contains("FAILS"), "{}", run.stdout);
    assert!(
        !run.stdout
            .contains("20.0000 rad/s by the determinant method"),
        "{}",
        run.stdout
    );
    assert!(
        run.stdout.contains("against omega_1^2 = -100.000 s^-2"),
        "{}",
        run.stdout
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The 240-character rule in the text output (issue 23): the 30-mass chain's expanded
/// frequency equation was one line of 933 characters and its equilibrium one of 263; the
/// polynomial is broken before a `+` or `-` of its sum, the equilibrium abridged like every
/// list above 12 coordinates.
#[test]
fn text_lines_of_a_thirty_mass_chain_keep_the_240_character_rule() {
    let dir = folder("chain-30");
    let n = 30;
    let coordinates: Vec<String> = (1..=n).map(|i| format!("\"x{i}\"")).collect();
    let kinetic: Vec<String> = (1..=n).map(|i| format!("1/2*m*x{i}'^2")).collect();
    let mut potential = vec!["1/2*k*x1^2".to_string()];
    potential.extend((2..=n).map(|i| format!("1/2*k*(x{i} - x{})^2", i - 1)));
    potential.push(format!("1/2*k*x{n}^2"));
    let text = format!(
        "title = \"c\"\ncoordinates = [{}]\n[parameters]\nm = {{ value = \"1 kg\" }}\nk = {{ value = \"1 N/m\" }}\n[energies]\nkinetic = \"{}\"\npotential = \"{}\"\n",
        coordinates.join(", "),
        kinetic.join(" + "),
        potential.join(" + ")
    );
    let path = dir.join("c.toml");
    std::fs::write(&path, text).unwrap();
    let run = mdof(&["solve", path.to_str().unwrap()]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let long: Vec<&str> = run
        .stdout
        .lines()
        .filter(|l| l.chars().count() > 240)
        .collect();
    assert!(long.is_empty(), "{long:?}");
    // the polynomial is all there, over several lines, ending in its constant term
    let expanded = run
        .stdout
        .split("Expanding the determinant:\n")
        .nth(1)
        .unwrap();
    let lines: Vec<&str> = expanded.lines().take_while(|l| !l.is_empty()).collect();
    assert!(lines.len() > 1, "{lines:?}");
    assert!(
        lines[0]
            .trim_start()
            .starts_with("m^30*lambda^30 - 60*k*m^29*lambda^29"),
        "{lines:?}"
    );
    assert!(
        lines[1].trim_start().starts_with("+ ") || lines[1].trim_start().starts_with("- "),
        "{lines:?}"
    );
    assert!(
        lines.last().unwrap().ends_with("+ 31*k^30 = 0"),
        "{lines:?}"
    );
    assert!(
        run.stdout
            .contains("x1 = 0, x2 = 0, x3 = 0, x4 = 0, x5 = 0, x6 = 0, ⋯, x29 = 0, x30 = 0"),
        "{}",
        run.stdout
    );
    let _ = std::fs::remove_dir_all(&dir);
}
