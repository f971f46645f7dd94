//! The `[marking]` section of a problem file and the parts a question asks: `Part`, every
//! step an answer file may give (its key, title, default marks, how to write it and an
//! example); `asked`, the one list of the parts a problem asks for — those `[marking.parts]`
//! lists, or by default the usual parts and those of the sections the problem has — read by
//! the question page, `mdof check`, the gradebook and the class summary; the share of marks
//! for work carried forward, the tolerance of numeric answers and the marks lost per wrong
//! matrix entry.

use super::reader::{closest, DeItem, Reader};
use super::schema::{Loc, Problem, System};
use super::variants::Asked;
use crate::diagnostic::Diagnostic;
use mdof_algebra::Var;
use toml::de::DeValue;

/// A part of an answer: one step a question can ask for, as an answer file names it (its
/// key in snake case, `mass_matrix`, in the answer file, `[marking.parts]` and the JSON).
#[derive(
    Copy,
    Clone,
    Debug,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    serde::Serialize,
    serde::Deserialize,
    schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Part {
    /// The mass matrix M.
    MassMatrix,
    /// The stiffness matrix K.
    StiffnessMatrix,
    /// The damping matrix C.
    DampingMatrix,
    /// The equations of motion M x'' + C x' + K x = f.
    EquationsOfMotion,
    /// Lagrange's equation step by step, per coordinate.
    Lagrange,
    /// The frequency equation det(K - lambda M) = 0.
    CharacteristicPolynomial,
    /// The eigenvalues lambda = omega^2.
    Eigenvalues,
    /// The natural frequencies omega (rad/s, Hz, rpm).
    NaturalFrequencies,
    /// The mode shapes, one list per mode.
    ModeShapes,
    /// The modal matrix, a mode per column: it answers the same part as the mode shapes.
    ModalMatrix,
    /// The modal masses u^T M u.
    ModalMass,
    /// The modal stiffnesses u^T K u.
    ModalStiffness,
    /// Dunkerley's estimate of omega_1.
    Dunkerley,
    /// Rayleigh's estimate of omega_1.
    Rayleigh,
    /// Matrix iteration: the estimate and the vector after the iterations asked.
    Iteration,
    /// The modal damping ratios zeta_r.
    DampingRatios,
    /// The damped natural frequencies omega_d.
    DampedFrequencies,
    /// The steady-state amplitude of each output under the harmonic loads.
    Amplitudes,
    /// The receptances H_kl(omega).
    Receptances,
    /// The free response x(t) from the initial conditions.
    FreeResponse,
}

impl Part {
    /// Every part, in the order of a worked solution.
    pub const ALL: [Part; 20] = [
        Part::MassMatrix,
        Part::StiffnessMatrix,
        Part::DampingMatrix,
        Part::EquationsOfMotion,
        Part::Lagrange,
        Part::CharacteristicPolynomial,
        Part::Eigenvalues,
        Part::NaturalFrequencies,
        Part::ModeShapes,
        Part::ModalMatrix,
        Part::ModalMass,
        Part::ModalStiffness,
        Part::Dunkerley,
        Part::Rayleigh,
        Part::Iteration,
        Part::DampingRatios,
        Part::DampedFrequencies,
        Part::Amplitudes,
        Part::Receptances,
        Part::FreeResponse,
    ];

    /// Its key in an answer file and in `[marking.parts]`.
    pub fn name(self) -> &'static str {
        self.about().0
    }

    /// Its name as a lecturer writes it (`mass matrix`).
    pub fn title(self) -> &'static str {
        self.about().1
    }

    /// Its marks when `[marking.parts]` does not give them.
    pub fn default_marks(self) -> f64 {
        self.about().2
    }

    /// How an answer to it is written, in words.
    pub fn syntax(self) -> &'static str {
        self.about().3
    }

    /// An answer to it as the `[answers]` table of an answer file writes it.
    pub fn example(self) -> &'static str {
        self.about().4
    }

    /// (key, title, default marks, syntax, example).
    fn about(self) -> (&'static str, &'static str, f64, &'static str, &'static str) {
        match self {
            Part::MassMatrix => ("mass_matrix", "mass matrix", 2.0, "a matrix by rows, each entry an expression or a number", r#"mass_matrix = [["2*m", 0], [0, "m"]]"#),
            Part::StiffnessMatrix => ("stiffness_matrix", "stiffness matrix", 2.0, "a matrix by rows, each entry an expression or a number", r#"stiffness_matrix = [["k1 + k2", "-k2"], ["-k2", "k2"]]"#),
            Part::DampingMatrix => ("damping_matrix", "damping matrix", 2.0, "a matrix by rows, each entry an expression or a number", r#"damping_matrix = [["c", "-c"], ["-c", "c"]]"#),
            Part::EquationsOfMotion => ("equations_of_motion", "equations of motion", 3.0, "one equation per coordinate, in any order and at any scale; x1' is a velocity and x1'' an acceleration", r#"equations_of_motion = ["m*x1'' + c*x1' + 2*k*x1 - k*x2 = f1", "m*x2'' - k*x1 + k*x2 = 0"]"#),
            Part::Lagrange => ("lagrange", "Lagrange's equation, step by step", 3.0, "a table per coordinate with the steps dT_dqdot, d_dt_dT_dqdot, dT_dq, dU_dq, dD_dqdot and Q; x1' is a velocity and x1'' an acceleration", "[answers.lagrange.x1]\ndT_dqdot = \"m*x1'\"\nd_dt_dT_dqdot = \"m*x1''\"\ndT_dq = 0\ndU_dq = \"k*x1\""),
            Part::CharacteristicPolynomial => ("characteristic_polynomial", "frequency equation", 2.0, "det(K - lambda M) = 0 as one equation, in lambda = omega^2 or in omega, at any scale", r#"characteristic_polynomial = "(k - m*lambda)*(3*k - m*lambda) = 0""#),
            Part::Eigenvalues => ("eigenvalues", "eigenvalues", 3.0, "a list of the values lambda = omega^2, in any order", r#"eigenvalues = ["k/m", "3*k/m"]"#),
            Part::NaturalFrequencies => ("natural_frequencies", "natural frequencies", 3.0, "a list of the frequencies in any order: rad/s unless a unit is given (Hz, rpm)", r#"natural_frequencies = ["sqrt(k/m)", "2.76 Hz"]"#),
            Part::ModeShapes => ("mode_shapes", "mode shapes", 3.0, "a list per mode, one number per coordinate, at any scale and in any order", "mode_shapes = [[1, 1], [1, -1]]"),
            Part::ModalMatrix => ("modal_matrix", "modal matrix", 2.0, "a matrix by rows whose columns are the modes", "modal_matrix = [[1, 1], [1, -1]]"),
            Part::ModalMass => ("modal_mass", "modal masses", 1.0, "a list, u^T M u for each of your modes in their order", r#"modal_mass = ["2*m", "2*m"]"#),
            Part::ModalStiffness => ("modal_stiffness", "modal stiffnesses", 1.0, "a list, u^T K u for each of your modes in their order", r#"modal_stiffness = ["2*k", "6*k"]"#),
            Part::Dunkerley => ("dunkerley", "Dunkerley's estimate", 2.0, "the estimate of omega_1: in rad/s unless a unit is given (Hz, rpm), or lambda = omega_1^2", r#"dunkerley = "60.84 rad/s""#),
            Part::Rayleigh => ("rayleigh", "Rayleigh's estimate", 2.0, "the estimate of omega_1: in rad/s unless a unit is given (Hz, rpm), or lambda = omega_1^2", r#"rayleigh = "9.69 Hz""#),
            Part::Iteration => ("iteration", "matrix iteration", 3.0, "the estimate of omega_1 and the vector after the iterations asked, the vector at any scale", r#"iteration = { estimate = "92.25 rad/s", vector = [1, 1.6, 1.8] }"#),
            Part::DampingRatios => ("damping_ratios", "damping ratios", 2.0, "a list, zeta of each mode in the order of the natural frequencies (0.05 or \"5 %\")", r#"damping_ratios = [0.0213, "3.6 %"]"#),
            Part::DampedFrequencies => ("damped_frequencies", "damped natural frequencies", 2.0, "a list of omega_d = omega*sqrt(1 - zeta^2) in any order: rad/s unless a unit is given", r#"damped_frequencies = ["6.12 rad/s", "1.4 Hz"]"#),
            Part::Amplitudes => ("amplitudes", "steady-state amplitudes", 3.0, "a table by coordinate: real, magnitude or complex re + j*im, with a unit if not SI", r#"amplitudes = { x1 = "-0.625 mm", x2 = "-6.25 mm" }"#),
            Part::Receptances => ("receptances", "receptances", 3.0, "a table H11, H21, ... (output, then input) of expressions in omega, j the imaginary unit", r#"receptances = { H11 = "(k - m*omega^2 + j*omega*c)/((k - m*omega^2 + j*omega*c)^2 - k^2)" }"#),
            Part::FreeResponse => ("free_response", "free response", 3.0, "a table by coordinate of expressions in t, with a unit if not SI", r#"free_response = { x1 = "5*cos(10*t) + 5*cos(17.32*t) mm" }"#),
        }
    }

    /// The part an answer file's key names.
    pub fn from_name(name: &str) -> Option<Part> {
        Part::ALL.into_iter().find(|p| p.name() == name)
    }

    /// Every key, in order.
    pub fn names() -> Vec<&'static str> {
        Part::ALL.iter().map(|p| p.name()).collect()
    }

    /// The parts that answer the same question: the mode shapes and the modal matrix.
    pub fn same_question(self, other: Part) -> bool {
        let modes = |p: Part| matches!(p, Part::ModeShapes | Part::ModalMatrix);
        self == other || (modes(self) && modes(other))
    }

    /// Whether the answer holds equations in the coordinates and their derivatives.
    pub fn takes_equations(self) -> bool {
        matches!(self, Part::EquationsOfMotion | Part::Lagrange)
    }
}

/// The default relative tolerance of a numeric answer (0.5 %).
pub(crate) const DEFAULT_TOLERANCE: f64 = 0.005;
/// The default share of a part's marks for an answer carried forward.
pub(crate) const DEFAULT_CARRIED_FORWARD: f64 = 0.5;

/// How a problem's answers are marked.
#[derive(Clone, Debug)]
pub struct Marking {
    /// The parts `[marking.parts]` lists (or a quiz of variants asks), with their marks;
    /// empty when the parts are not chosen.
    pub(crate) parts: Vec<(Part, f64)>,
    /// Whether the parts marked were chosen, by `[marking.parts]` or by what a quiz of
    /// variants asks (otherwise every part has its default).
    pub chosen: bool,
    /// The share (0 to 1) of an item's marks for work carried forward.
    pub carried_forward: f64,
    /// Relative tolerance of numeric answers.
    pub tolerance: f64,
    /// Marks lost per wrong entry of a matrix (a symmetric pair counts once).
    pub per_entry: f64,
    /// Where the `[marking]` section is written, if it is.
    pub(crate) loc: Option<Loc>,
}

impl Default for Marking {
    fn default() -> Self {
        Marking {
            parts: Vec::new(),
            chosen: false,
            carried_forward: DEFAULT_CARRIED_FORWARD,
            tolerance: DEFAULT_TOLERANCE,
            per_entry: 1.0,
            loc: None,
        }
    }
}

impl Marking {
    /// The marks of a part `[marking.parts]` lists; None when it is not listed (or the
    /// parts are not chosen: see [`asked`] for the parts a problem asks by default).
    pub fn marks(&self, part: Part) -> Option<f64> {
        self.parts.iter().find(|(p, _)| *p == part).map(|(_, m)| *m)
    }

    /// Without `[marking.parts]`, a problem of variants marks only the parts its quiz
    /// asks for (`[variants] answers`), at their default marks.
    pub(crate) fn mark_only_asked(&mut self, asked: &[Asked]) {
        if self.chosen {
            return;
        }
        let part = |a: &Asked| match a {
            Asked::NaturalFrequencies | Asked::FrequenciesHz => Part::NaturalFrequencies,
            Asked::ModeShapes => Part::ModeShapes,
        };
        self.parts = Part::ALL
            .into_iter()
            .filter(|p| asked.iter().any(|a| part(a) == *p))
            .map(|p| (p, p.default_marks()))
            .collect();
        self.chosen = true;
    }
}

const KEYS: &[&str] = &["parts", "carried_forward", "tolerance", "per_entry"];

impl Reader<'_> {
    /// A non-negative number (integer or decimal), or a percentage string ("0.5 %").
    fn share(&self, item: &DeItem, key: &str, max: f64, percent: bool) -> Result<f64, Diagnostic> {
        let value = match item.get_ref() {
            DeValue::Integer(i) => i.as_str().replace('_', "").parse::<f64>().ok(),
            DeValue::Float(f) => f.as_str().replace('_', "").parse::<f64>().ok(),
            DeValue::String(s) if percent => s
                .trim()
                .strip_suffix('%')
                .and_then(|n| n.trim().parse::<f64>().ok())
                .map(|p| p / 100.0),
            _ => None,
        };
        value
            .filter(|v| v.is_finite() && *v >= 0.0 && *v <= max)
            .ok_or_else(|| {
                let example = if percent { " or a percentage such as \"0.5 %\"" } else { "" };
                self.err(
                    format!("`{key}` must be a number from 0 to {max}{example}"),
                    item.span(),
                    key,
                )
                .help(match key {
                    "marking.carried_forward" => "the share of an item's marks given for work that follows correctly from an earlier error, e.g. 0.5".to_string(),
                    "marking.tolerance" => "the relative tolerance of numeric answers, e.g. 0.005 or \"0.5 %\"".to_string(),
                    _ => "write a number of marks, e.g. 2 or 1.5".to_string(),
                })
            })
    }

    /// The `[marking]` section, or the defaults.
    pub(super) fn marking(&self, item: Option<&DeItem>) -> Result<Marking, Diagnostic> {
        let mut marking = Marking::default();
        let Some(item) = item else {
            return Ok(marking);
        };
        marking.loc = Some(self.loc("marking", item));
        let table = self.table(item, "marking")?;
        self.known_keys(table, "marking", KEYS)?;
        if let Some(v) = table.get("carried_forward") {
            marking.carried_forward = self.share(v, "marking.carried_forward", 1.0, false)?;
        }
        if let Some(v) = table.get("tolerance") {
            marking.tolerance = self.share(v, "marking.tolerance", 0.5, true)?;
        }
        if let Some(v) = table.get("per_entry") {
            marking.per_entry = self.share(v, "marking.per_entry", 100.0, false)?;
        }
        if let Some(v) = table.get("parts") {
            let parts = self.table(v, "marking.parts")?;
            marking.parts.clear();
            marking.chosen = true;
            for (k, v) in Self::entries(parts) {
                let name = k.get_ref().as_ref();
                let Some(part) = Part::from_name(name) else {
                    let known = Part::names();
                    let mut help = format!("the parts are {}", known.join(", "));
                    if let Some(c) = closest(name, known.iter().copied()) {
                        help = format!("did you mean `{c}`? ({help})");
                    }
                    return Err(self
                        .err(
                            format!("unknown part `{name}` in [marking.parts]"),
                            k.span(),
                            "marking.parts",
                        )
                        .help(help));
                };
                let key = format!("marking.parts.{name}");
                let marks = self.share(v, &key, 1000.0, false)?;
                marking.parts.push((part, marks));
            }
        }
        Ok(marking)
    }
}

/// The parts a problem asks for, with their marks: those `[marking.parts]` lists (or a
/// quiz of variants asks), else the usual ones — the matrices (the damping matrix when
/// there is damping), the equations of motion, the frequency equation, the natural
/// frequencies and the mode shapes — and those of each section the problem has: the
/// methods it asks for, the damping ratios and damped frequencies of a damped system, the
/// amplitudes under harmonic loads, the receptances of `[response]`, the free response of
/// `[initial]`. The one list the question page, `mdof check`, the gradebook and the class
/// summary read.
pub fn asked(problem: &Problem) -> Vec<(Part, f64)> {
    let marking = &problem.marking;
    if marking.chosen {
        return marking.parts.clone();
    }
    let damped = damped(problem);
    Part::ALL
        .into_iter()
        .filter(|p| match p {
            Part::MassMatrix
            | Part::StiffnessMatrix
            | Part::EquationsOfMotion
            | Part::CharacteristicPolynomial
            | Part::NaturalFrequencies
            | Part::ModeShapes => true,
            Part::DampingMatrix | Part::DampingRatios | Part::DampedFrequencies => damped,
            Part::Dunkerley => problem.methods.dunkerley.is_some(),
            Part::Rayleigh => problem.methods.rayleigh.is_some(),
            Part::Iteration => problem.methods.iteration.is_some(),
            Part::Amplitudes => harmonic_loads(problem),
            Part::Receptances => problem.response.is_some(),
            Part::FreeResponse => problem.initial.is_some(),
            Part::Lagrange
            | Part::Eigenvalues
            | Part::ModalMatrix
            | Part::ModalMass
            | Part::ModalStiffness => false,
        })
        .map(|p| (p, p.default_marks()))
        .collect()
}

/// The problem has damping: a dissipation function, dampers or a damping matrix, not zero.
pub fn damped(problem: &Problem) -> bool {
    match &problem.system {
        System::Energies(e) => e.dissipation.as_ref().is_some_and(|d| !d.value.is_zero()),
        System::Elements(el) => !el.dampers.is_empty(),
        System::Matrices(m) => m.damping.as_ref().is_some_and(|d| !d.value.is_zero()),
        System::MatrixFiles(f) => f.damping.is_some(),
        System::Beam(_) => false,
    }
}

/// The problem has harmonic loads with a steady state to find: `force` in `[response]`,
/// or a force in time (`F0*sin(Omega*t)`) among its forces.
fn harmonic_loads(problem: &Problem) -> bool {
    let t = Var::symbol("t");
    let in_time = |e: &super::schema::Expression| e.value.depends_on(t);
    let forces = match &problem.system {
        System::Elements(el) => el.forces.iter().any(|l| in_time(&l.force)),
        _ => problem.forces().iter().flatten().any(in_time),
    };
    forces
        || problem
            .response
            .as_ref()
            .is_some_and(|r| !r.force.is_empty())
}
