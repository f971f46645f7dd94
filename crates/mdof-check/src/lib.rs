#![warn(missing_docs)]
//! Checking a student's answers (`mdof check`) the way a lecturer marks a script: each part
//! verified against the system itself — matrices entry by entry, equations of motion up to
//! a factor and in any order, the frequency equation up to a factor free of lambda, an
//! eigenvalue where det(K - lambda M) vanishes, a mode where (K - lambda M) u = 0 — given
//! items matched to the system's as a global assignment, every mistake named from the
//! mechanics (the spring left out of an entry, the term with the wrong sign), work that
//! follows from the student's own earlier error credited as carried forward, and marks out
//! of the parts the question asks (`mdof_input::marking::asked`).
//!
//! `answers` reads answer files; `checker` holds what every part's check needs and
//! verifies values against the system; `compare`, `quantity` and `display` compare, read
//! and show values; `assign` matches items; `diagnoses` names mistakes; `outcome` marks a
//! part; the parts are `matrices`, `equations`, `lagrange`, `polynomial`, `frequencies`,
//! `modes`, `modal`, `methods`, `damping` and `response`; `report` is the marked answer
//! under a reveal policy, `message` the markup of its messages; `render` writes text,
//! Markdown and JSON (`mdof.check/2`, its schema derived from the types), `html` the
//! feedback of a course page, `batch` marks a folder, `variants` makes a problem's variants.

pub mod answers;
mod assign;
pub mod batch;
mod checker;
mod compare;
mod damping;
pub mod diagnoses;
mod display;
mod equations;
mod frequencies;
pub mod html;
mod lagrange;
mod matrices;
mod message;
mod methods;
mod modal;
mod modes;
mod outcome;
mod polynomial;
mod quantity;
pub mod render;
mod report;
mod response;
mod solution;
pub mod variants;

pub use diagnoses::Diagnosis;
pub use mdof_input::marking::Part;
pub use report::{Entry, PartReport, Place, Report, Reveal, Verdict};

use answers::{AnswerFile, Given};
use checker::Checker;
use compare::Scale;
use mdof_algebra::{RatFunc, Var};
use mdof_analysis::{Analysis, Lumped};
use outcome::Outcome;
use solution::Solution;

/// The analysis to mark answers against: a lumped model's. A model given by Matrix Market
/// files has no exact matrices or equations to mark, and is refused with the reason.
pub fn markable(analysis: Analysis) -> Result<Box<Lumped>, String> {
    analysis.into_lumped().map_err(|s| {
        format!(
            "`{}` is a model given by Matrix Market files: it has numbers only, no exact matrices, equations or frequencies to mark answers against",
            mdof_input::diagnostic::printable(&s.problem.source.path)
        )
    })
}

/// What the parts checked so far leave for the later ones.
#[derive(Default)]
struct Later {
    /// The student's own frequency equation, when it is wrong.
    polynomial: Option<RatFunc>,
    /// The student's modes, for the modal masses.
    modes: Option<modes::Modes>,
}

/// Check an answer file against the analysis of its problem.
pub fn check(analysis: &Lumped, file: &AnswerFile, tolerance: Option<f64>) -> Report {
    let problem = &analysis.problem;
    let marking = &problem.marking;
    let mut c = Checker {
        analysis,
        file,
        scale: Scale::of(analysis, tolerance.unwrap_or(marking.tolerance)),
        reference: Solution::of(analysis),
        own: None,
        own_label: String::new(),
        lambda: Var::symbol("lambda"),
        omega: Var::symbol("omega"),
        contributions: mdof_model::mechanics::contributions::contributions(
            problem,
            &analysis.system,
        ),
    };
    let mut outcomes: Vec<(Part, Outcome)> = Vec::new();
    // the matrices first: a wrong one is the source of work carried forward
    let mut own = [
        c.reference.mass.clone(),
        c.reference.stiffness.clone(),
        c.reference.damping.clone(),
    ];
    let mut wrong = Vec::new();
    let matrices = [
        (Part::MassMatrix, "[M]"),
        (Part::StiffnessMatrix, "[K]"),
        (Part::DampingMatrix, "[C]"),
    ];
    for (k, (part, label)) in matrices.into_iter().enumerate() {
        let Some(g) = file.get(part) else { continue };
        let (o, m) = matrices::check(&c, part, g);
        if let Some(m) = m.filter(|_| o.verdict() == Verdict::Incorrect) {
            own[k] = m;
            wrong.push(label);
        }
        outcomes.push((part, o));
    }
    if !wrong.is_empty() {
        c.own = Solution::own(problem, &own[0], &own[1], &own[2]);
        c.own_label = wrong.join(" and ");
    }
    let mut later = Later::default();
    for part in Part::ALL {
        if matches!(
            part,
            Part::MassMatrix | Part::StiffnessMatrix | Part::DampingMatrix
        ) {
            continue;
        }
        if let Some(g) = file.get(part) {
            outcomes.push((part, check_part(&c, part, g, &mut later)));
        }
    }
    assemble(analysis, file, outcomes)
}

/// One part's check (the matrices apart).
fn check_part(c: &Checker, part: Part, g: &Given, later: &mut Later) -> Outcome {
    match part {
        Part::EquationsOfMotion => equations::motion(c, g),
        Part::Lagrange => lagrange::lagrange(c, g),
        Part::CharacteristicPolynomial => {
            let (o, p) = polynomial::polynomial(c, g);
            later.polynomial = p;
            o
        }
        Part::Eigenvalues | Part::NaturalFrequencies => frequencies::values(
            c,
            part == Part::NaturalFrequencies,
            g,
            later.polynomial.as_ref(),
        ),
        Part::ModeShapes | Part::ModalMatrix => {
            let (o, m) = modes::shapes(c, part, g);
            if later.modes.is_none() {
                later.modes = m;
            }
            o
        }
        Part::ModalMass | Part::ModalStiffness => modal::modal(c, part, g, later.modes.as_ref()),
        Part::Dunkerley | Part::Rayleigh => methods::estimate(c, part, g),
        Part::Iteration => methods::iteration(c, g),
        Part::DampingRatios => damping::ratios(c, g),
        Part::DampedFrequencies => damping::frequencies(c, g),
        Part::Amplitudes => response::amplitudes(c, g),
        Part::Receptances => response::receptances(c, g),
        Part::FreeResponse => response::free(c, g),
        Part::MassMatrix | Part::StiffnessMatrix | Part::DampingMatrix => Outcome::of(0),
    }
}

/// The report: a part for each part asked (answered by its key, or by one that answers the
/// same question: the modal matrix for the mode shapes), then each part given but not asked
/// (not counted); the total over the parts asked.
fn assemble(analysis: &Lumped, file: &AnswerFile, mut outcomes: Vec<(Part, Outcome)>) -> Report {
    let problem = &analysis.problem;
    let marking = &problem.marking;
    let asked = mdof_input::marking::asked(problem);
    let mut parts: Vec<PartReport> = Vec::new();
    for &(part, max) in &asked {
        let key = [part]
            .into_iter()
            .chain(
                Part::ALL
                    .into_iter()
                    .filter(|p| *p != part && p.same_question(part)),
            )
            .find(|k| outcomes.iter().any(|(p, _)| p == k));
        let report = match key.and_then(|k| take(&mut outcomes, k).map(|o| (k, o))) {
            Some((k, o)) => part_report(part, k, o, max, true, marking),
            None => PartReport {
                part,
                key: part,
                verdict: Verdict::Missing,
                marks: 0.0,
                max,
                counted: true,
                carried_from: Vec::new(),
                feedback: Vec::new(),
                raw: Vec::new(),
                diagnosis: Vec::new(),
                entries: Vec::new(),
            },
        };
        parts.push(report);
    }
    for (k, o) in outcomes {
        let max = marking.marks(k).unwrap_or_else(|| k.default_marks());
        parts.push(part_report(k, k, o, max, false, marking));
    }
    parts.sort_by_key(|p| p.part);
    let (marks, max) = parts
        .iter()
        .filter(|p| p.counted)
        .fold((0.0, 0.0), |(a, b), p| (a + p.marks, b + p.max));
    Report {
        problem: problem.title.clone(),
        student: file.student.clone(),
        parts,
        marks,
        max,
        reveal: Reveal::Answers,
    }
}

fn take(outcomes: &mut Vec<(Part, Outcome)>, part: Part) -> Option<Outcome> {
    let i = outcomes.iter().position(|(p, _)| *p == part)?;
    Some(outcomes.remove(i).1)
}

fn part_report(
    part: Part,
    key: Part,
    o: Outcome,
    max: f64,
    counted: bool,
    marking: &mdof_input::marking::Marking,
) -> PartReport {
    let marks = o.marks(max, marking.per_entry, marking.carried_forward);
    PartReport {
        part,
        key,
        verdict: o.verdict(),
        marks,
        max,
        counted,
        diagnosis: o.diagnosis(),
        carried_from: o.from,
        feedback: o.feedback.iter().map(|m| message::plain(m)).collect(),
        raw: o.feedback,
        entries: o.entries,
    }
}

/// Given as the wrong shape of answer for the part (a single value for a list, ...):
/// graded invalid with the reason and its place.
pub(crate) fn wrong_shape(c: &Checker, given: &Given, needs: &str) -> Outcome {
    let (message, span) = match given {
        Given::Malformed(m, s) => (m.clone(), s.clone()),
        Given::One(i) => (format!("this answer must be {needs}"), i.span.clone()),
        Given::List(l) => (
            format!("this answer must be {needs}"),
            l.first().map_or(0..0, |i| i.span.clone()),
        ),
        Given::Rows(r) => (
            format!("this answer must be {needs}"),
            r.first()
                .and_then(|r| r.first())
                .map_or(0..0, |i| i.span.clone()),
        ),
        Given::Steps(s) => (
            format!("this answer must be {needs}"),
            s.first().map_or(0..0, |s| s.1.clone()),
        ),
        Given::Table(t) => (
            format!("this answer must be {needs}"),
            t.first().map_or(0..0, |t| t.1.clone()),
        ),
    };
    let (line, col) = c.file.line_col(span.start);
    let mut o = Outcome::of(1);
    o.unmarkable = true;
    let typed = c
        .file
        .source
        .text
        .get(span.clone())
        .unwrap_or_default()
        .to_string();
    o.unreadable(
        Place::Item("answer".into()),
        needs.to_string(),
        &typed,
        format!("line {line}, column {col}: {message}."),
    );
    o
}
