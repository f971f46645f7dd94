#![warn(missing_docs)]
//! Checking a student's answers (`mdof check`): each part of an answer file compared with
//! the problem's solution the way a lecturer marks it — matrices entry by entry, equations
//! of motion up to a factor and in any order, the frequency equation up to a factor free of
//! lambda, frequencies as a set in any unit, mode shapes at any scale — with the mistake
//! named (`diagnosis` codes), work that follows from the student's own earlier error
//! credited as carried forward, and marks from the problem's `[marking]`.
//!
//! `answers` reads answer files, `compare` compares values, `solution` holds what they are
//! compared with, `matrices`, `equations`, `frequencies` and `modes` check the parts,
//! `render` writes text, Markdown and JSON (`mdof.check/1`), `html` the feedback of a course
//! page, `batch` marks a folder.

pub mod answers;
pub mod batch;
mod compare;
mod equations;
mod frequencies;
pub mod html;
mod matrices;
mod modes;
pub mod render;
mod solution;
pub mod variants;

use answers::{AnswerFile, Given, Item};
use compare::Scale;
use mdof_algebra::canon::canonical;
use mdof_algebra::parse::{self, ExprError};
use mdof_algebra::{RatFunc, Var};
use mdof_analysis::{Analysis, Lumped};
use mdof_input::marking::PARTS;
use solution::Solution;

/// A part's or an entry's grade.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Equal to the solution (exactly, or numerically within the tolerance).
    Correct,
    /// Not equal to the solution.
    Incorrect,
    /// Wrong, but right for the student's own earlier answer (error carried forward).
    CarriedForward,
    /// Not given in the answer file.
    Missing,
    /// Given but unreadable (an expression that does not parse, a wrong shape).
    Invalid,
}

impl Verdict {
    /// Its name in the JSON (`correct`, `carried_forward`, ...).
    pub(crate) fn name(self) -> &'static str {
        match self {
            Verdict::Correct => "correct",
            Verdict::Incorrect => "incorrect",
            Verdict::CarriedForward => "carried_forward",
            Verdict::Missing => "missing",
            Verdict::Invalid => "invalid",
        }
    }
}

/// Where an entry is, 1-based, as the student numbered it.
#[derive(Clone, Debug, PartialEq)]
pub enum Place {
    /// An entry of a matrix.
    Entry {
        /// Its row, 1-based.
        row: usize,
        /// Its column, 1-based.
        col: usize,
    },
    /// An equation of motion, 1-based.
    Equation(usize),
    /// A mode (a mode shape, a frequency or an eigenvalue), 1-based.
    Mode(usize),
    /// A step of Lagrange's equation for a coordinate (1-based coordinate index).
    Step {
        /// The equation, 1-based.
        equation: usize,
        /// The coordinate's name.
        coordinate: String,
        /// The step's key in the answer file.
        step: String,
    },
    /// The part as a whole (the frequency equation).
    Whole,
}

/// One entry of a part that is not simply correct (or is correct with a remark).
#[derive(Clone, Debug)]
pub struct Entry {
    /// Where it is.
    pub place: Place,
    /// Its grade.
    pub(crate) verdict: Verdict,
    /// The solution's value, printed.
    pub expected: String,
    /// The student's value, as written.
    pub given: String,
    /// The mistakes named, as codes.
    pub diagnosis: Vec<&'static str>,
}

/// A part as marked.
#[derive(Clone, Debug)]
pub struct PartReport {
    /// The part's key in an answer file (`mass_matrix`, `eigenvalues`).
    pub part: &'static str,
    /// Its grade as a whole.
    pub verdict: Verdict,
    /// The marks awarded.
    pub marks: f64,
    /// The marks available.
    pub max: f64,
    /// Whether the marking scheme marks this part (it counts in the total).
    pub marked: bool,
    /// For work carried forward: what it follows from (`[M]`, `frequency equation`).
    pub(crate) carried_from: Vec<String>,
    /// Remarks for the student, in words.
    pub feedback: Vec<String>,
    /// The mistakes named, as codes.
    pub diagnosis: Vec<&'static str>,
    /// The entries that are not simply correct.
    pub entries: Vec<Entry>,
}

/// A marked answer file.
#[derive(Clone, Debug)]
pub struct Report {
    /// The problem's title.
    pub(crate) problem: String,
    /// The student's name or id, if the answer file gives one.
    pub(crate) student: Option<String>,
    /// Each part, in the order of the marking parts.
    pub parts: Vec<PartReport>,
    /// The marks awarded over the marked parts.
    pub marks: f64,
    /// The marks available over the marked parts.
    pub max: f64,
}

impl Report {
    /// Every part given is correct.
    pub fn all_correct(&self) -> bool {
        self.parts
            .iter()
            .all(|p| matches!(p.verdict, Verdict::Correct | Verdict::Missing))
    }
}

/// What a part's check found, before the marks.
#[derive(Default)]
struct Outcome {
    /// Items expected (entries, equations, modes, values).
    items: usize,
    right: usize,
    carried: usize,
    /// Wrong matrix entries (a symmetric pair once), for matrices.
    wrong: usize,
    invalid: bool,
    /// What the carried-forward items follow from ("your [M]").
    from: Vec<String>,
    /// The answer cannot be marked at all (wrong shape).
    unmarkable: bool,
    feedback: Vec<String>,
    diagnosis: Vec<&'static str>,
    entries: Vec<Entry>,
}

impl Outcome {
    fn carry(&mut self, from: &str) {
        self.carried += 1;
        let from = from.strip_prefix("your ").unwrap_or(from);
        if !self.from.iter().any(|f| f == from) {
            self.from.push(from.to_string());
        }
    }
    fn diagnose(&mut self, code: &'static str) {
        if !self.diagnosis.contains(&code) {
            self.diagnosis.push(code);
        }
    }
    fn entry(
        &mut self,
        place: Place,
        verdict: Verdict,
        expected: String,
        given: String,
        diagnosis: Vec<&'static str>,
    ) {
        for d in &diagnosis {
            self.diagnose(d);
        }
        self.entries.push(Entry {
            place,
            verdict,
            expected,
            given,
            diagnosis,
        });
    }
    /// A given entry that does not parse, with nothing to expect beside it.
    fn unread(&mut self, place: Place, given: &str, message: String) {
        self.unreadable(place, String::new(), given.to_string(), message);
    }
    /// The `k`-th value of a list (from 1) that does not parse.
    fn unread_value(&mut self, place: Place, given: &str, k: usize, e: &Invalid) {
        self.unread(
            place,
            given,
            format!("Value {k} does not read as an expression: {}.", e.text()),
        );
    }
    /// An entry that does not parse: graded invalid, with the message.
    fn unreadable(&mut self, place: Place, expected: String, given: String, message: String) {
        self.invalid = true;
        self.feedback.push(message);
        self.entry(place, Verdict::Invalid, expected, given, vec!["invalid"]);
    }
    fn verdict(&self) -> Verdict {
        if self.invalid {
            Verdict::Invalid
        } else if self.items > 0
            && self.right == self.items
            && self.wrong == 0
            && !self.unmarkable
            && self.entries.iter().all(|e| e.verdict == Verdict::Correct)
        {
            Verdict::Correct
        } else if self.carried > 0 && self.wrong == 0 && !self.unmarkable && self.only_missing() {
            Verdict::CarriedForward
        } else {
            Verdict::Incorrect
        }
    }
    /// Every entry not right is carried forward or missing.
    fn only_missing(&self) -> bool {
        self.entries.iter().all(|e| {
            matches!(
                e.verdict,
                Verdict::Correct | Verdict::CarriedForward | Verdict::Missing
            )
        })
    }
}

/// An entry that does not parse: the message with its line and column.
#[derive(Clone, Debug)]
pub(crate) struct Invalid {
    /// What is wrong.
    pub(crate) message: String,
    /// The line in the answer file, 1-based.
    pub(crate) line: usize,
    /// The column, 1-based.
    pub(crate) col: usize,
    /// What to write instead, if there is a hint.
    pub(crate) help: Option<String>,
}

impl Invalid {
    fn text(&self) -> String {
        let help = self
            .help
            .as_ref()
            .map(|h| format!(" ({h})"))
            .unwrap_or_default();
        format!(
            "line {}, column {}: {}{help}",
            self.line, self.col, self.message
        )
    }
}

/// What an expression of an answer may contain.
#[derive(Copy, Clone, PartialEq, Eq)]
enum Symbols {
    /// Parameters and numbers: matrix entries, frequencies, mode shapes.
    Values,
    /// Also lambda or omega: the frequency equation.
    Polynomial,
    /// Also coordinates and their derivatives, and t: equations of motion, Lagrange's steps.
    Motion,
}

/// Everything a part's check needs.
struct Checker<'a> {
    analysis: &'a Lumped,
    file: &'a AnswerFile,
    scale: Scale,
    reference: Solution,
    /// The student's own matrices' solution, when an M, C or K is wrong.
    own: Option<Solution>,
    /// Which of the student's matrices are wrong, as the feedback names them.
    own_label: String,
    lambda: Var,
    omega: Var,
}

impl Checker<'_> {
    fn coordinates(&self) -> Vec<String> {
        self.analysis
            .problem
            .coordinates
            .iter()
            .map(|c| c.name.clone())
            .collect()
    }

    fn invalid(&self, item: &Item, e: ExprError) -> Invalid {
        let span = item.inner(&e.span);
        let (line, col) = self.file.line_col(span.start);
        Invalid {
            message: e.message,
            line,
            col,
            help: e.help,
        }
    }

    /// An expression of an answer, every symbol resolved, or why it is invalid.
    fn parse_text(
        &self,
        item: &Item,
        text: &str,
        offset: usize,
        symbols: Symbols,
    ) -> Result<RatFunc, Invalid> {
        let shift = |e: ExprError| ExprError {
            span: e.span.start + offset..e.span.end + offset,
            ..e
        };
        let tree = parse::parse(text).map_err(|e| self.invalid(item, shift(e)))?;
        let problem = &self.analysis.problem;
        let coords = self.coordinates();
        let params: Vec<&str> = problem.parameters.iter().map(|p| p.name.as_str()).collect();
        let mut resolve = |name: &str,
                           primes: u32,
                           span: std::ops::Range<usize>|
         -> Result<Var, ExprError> {
            if coords.iter().any(|c| c == name) {
                if symbols != Symbols::Motion {
                    return Err(ExprError::new(
                        span,
                        format!("this answer cannot contain the coordinate `{name}`"),
                    )
                    .with_help("write it in the problem's parameters only"));
                }
                if primes > 2 {
                    return Err(
                        ExprError::new(span, format!("`{name}` has more than two primes"))
                            .with_help("x' is a velocity and x'' an acceleration"),
                    );
                }
                return Ok(Var::symbol(&format!(
                    "{name}{}",
                    "'".repeat(primes as usize)
                )));
            }
            // a parameter's rates: a base motion h(t) and its velocity h' in the forcing
            if primes > 0 && symbols == Symbols::Motion && params.contains(&name) && primes <= 2 {
                return Ok(Var::symbol(&format!(
                    "{name}{}",
                    "'".repeat(primes as usize)
                )));
            }
            if primes > 0 {
                return Err(ExprError::new(
                    span,
                    format!("`{name}` is not a coordinate, so it has no time derivative"),
                )
                .with_help(format!("the coordinates are {}", coords.join(", "))));
            }
            match name {
                "pi" => return Ok(Var::symbol("pi")),
                "lambda" | "omega" if symbols == Symbols::Polynomial => {
                    return Ok(Var::symbol(name))
                }
                "t" if symbols == Symbols::Motion => return Ok(Var::symbol("t")),
                _ => {}
            }
            if params.contains(&name) {
                return Ok(Var::symbol(name));
            }
            let known: Vec<&str> = params
                .iter()
                .copied()
                .chain(coords.iter().map(String::as_str))
                .collect();
            let help = match answers::suggestion(name, &known) {
                Some(s) => format!(
                    "did you mean `{s}`? The problem's symbols are {}",
                    known.join(", ")
                ),
                None => format!("the problem's symbols are {}", known.join(", ")),
            };
            Err(ExprError::new(span, format!("unknown symbol `{name}`")).with_help(help))
        };
        canonical(&tree, &mut resolve).map_err(|e| self.invalid(item, shift(e)))
    }

    fn parse(&self, item: &Item, symbols: Symbols) -> Result<RatFunc, Invalid> {
        self.parse_text(item, &item.text, 0, symbols)
    }

    /// An equation `lhs = rhs` (or an expression meaning `= 0`) as lhs - rhs.
    fn equation(&self, item: &Item, symbols: Symbols) -> Result<RatFunc, Invalid> {
        let text = &item.text;
        match text.find('=') {
            None => self.parse(item, symbols),
            Some(i) => {
                let (lhs, rhs) = (&text[..i], &text[i + 1..]);
                if rhs.contains('=') {
                    let at = i + 1 + rhs.find('=').unwrap_or(0);
                    return Err(
                        self.invalid(item, ExprError::new(at..at + 1, "an equation has one `=`"))
                    );
                }
                let l = self.parse_text(item, lhs, 0, symbols)?;
                let r = self.parse_text(item, rhs, i + 1, symbols)?;
                Ok(l.sub(&r))
            }
        }
    }
}

/// The marks of a part from its outcome: the share of the items right (carried forward
/// items at their share), out of the items expected or, when more were given (a list
/// padded with guesses), out of the items given.
fn marks(o: &Outcome, max: f64, per_entry: f64, matrix: bool, cf: f64) -> f64 {
    if o.unmarkable || o.items == 0 {
        return 0.0;
    }
    if matrix {
        return (max - per_entry * o.wrong as f64).max(0.0);
    }
    let wrong = o
        .entries
        .iter()
        .filter(|e| matches!(e.verdict, Verdict::Incorrect | Verdict::Invalid))
        .count();
    let given = o.right + o.carried + wrong;
    let score = (o.right as f64 + cf * o.carried as f64) / o.items.max(given) as f64;
    ((max * score) + 0.5 + 1e-9).floor().min(max)
}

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

/// Check an answer file against the analysis of its problem.
pub fn check(analysis: &Lumped, file: &AnswerFile, tolerance: Option<f64>) -> Report {
    let problem = &analysis.problem;
    let marking = &problem.marking;
    let scale = Scale::of(analysis, tolerance.unwrap_or(marking.tolerance));
    let reference = Solution::of(analysis);
    let mut c = Checker {
        analysis,
        file,
        scale,
        reference,
        own: None,
        own_label: String::new(),
        lambda: Var::symbol("lambda"),
        omega: Var::symbol("omega"),
    };
    let mut outcomes: Vec<(&'static str, Option<Outcome>)> = Vec::new();
    // the matrices first: a wrong one is the source of work carried forward
    let mut own = [
        c.reference.mass.clone(),
        c.reference.stiffness.clone(),
        c.reference.damping.clone(),
    ];
    let mut wrong_matrices = Vec::new();
    for (k, (part, label)) in [
        ("mass_matrix", "[M]"),
        ("stiffness_matrix", "[K]"),
        ("damping_matrix", "[C]"),
    ]
    .into_iter()
    .enumerate()
    {
        let outcome = file.get(part).map(|g| {
            let (o, m) = matrices::check(&c, part, g);
            if let Some(m) = m {
                if o.verdict() == Verdict::Incorrect {
                    own[k] = m;
                    wrong_matrices.push(label);
                }
            }
            o
        });
        outcomes.push((part, outcome));
    }
    if !wrong_matrices.is_empty() {
        c.own = Solution::own(problem, &own[0], &own[1], &own[2]);
        c.own_label = wrong_matrices.join(" and ");
    }
    let mut own_polynomial = None;
    let mut student_modes: Option<Vec<Vec<RatFunc>>> = None;
    for &(part, _) in PARTS {
        if outcomes.iter().any(|(p, _)| *p == part) {
            continue;
        }
        let outcome = file.get(part).map(|g| match part {
            "equations_of_motion" => equations::motion(&c, g),
            "lagrange" => equations::lagrange(&c, g),
            "characteristic_polynomial" => {
                let (o, p) = frequencies::polynomial(&c, g);
                own_polynomial = p;
                o
            }
            "eigenvalues" | "natural_frequencies" => {
                frequencies::values(&c, part, g, own_polynomial.as_ref())
            }
            "mode_shapes" | "modal_matrix" => {
                let (o, vectors) = modes::shapes(&c, part, g);
                if student_modes.is_none() {
                    student_modes = vectors;
                }
                o
            }
            _ => modes::modal(&c, part, g, student_modes.as_deref()),
        });
        outcomes.push((part, outcome));
    }
    let mut parts = Vec::new();
    for &(part, default) in PARTS {
        if part == "damping_matrix" && c.reference.damping.is_zero() && file.get(part).is_none() {
            continue;
        }
        if part == "lagrange" && analysis.system.derivation.is_none() && file.get(part).is_none() {
            continue;
        }
        let outcome = outcomes
            .iter_mut()
            .find(|(p, _)| *p == part)
            .and_then(|(_, o)| o.take());
        let (max, marked) = match marking.marks(part) {
            Some(m) => (m, true),
            None => (default, false),
        };
        let marked = marked || !marking.chosen;
        let report = match outcome {
            None => PartReport {
                part,
                verdict: Verdict::Missing,
                marks: 0.0,
                max,
                marked,
                carried_from: Vec::new(),
                feedback: Vec::new(),
                diagnosis: Vec::new(),
                entries: Vec::new(),
            },
            Some(o) => {
                let matrix = part.ends_with("_matrix") && part != "modal_matrix";
                let m = marks(&o, max, marking.per_entry, matrix, marking.carried_forward);
                PartReport {
                    part,
                    verdict: o.verdict(),
                    marks: m,
                    max,
                    marked,
                    carried_from: o.from,
                    feedback: o.feedback,
                    diagnosis: o.diagnosis,
                    entries: o.entries,
                }
            }
        };
        parts.push(report);
    }
    let counted = parts.iter().filter(|p| p.marked);
    let (marks, max) = counted.fold((0.0, 0.0), |(a, b), p| (a + p.marks, b + p.max));
    Report {
        problem: problem.title.clone(),
        student: file.student.clone(),
        parts,
        marks,
        max,
    }
}

/// A part's name as a lecturer writes it.
pub fn part_title(part: &str) -> &'static str {
    match part {
        "mass_matrix" => "mass matrix",
        "stiffness_matrix" => "stiffness matrix",
        "damping_matrix" => "damping matrix",
        "equations_of_motion" => "equations of motion",
        "lagrange" => "Lagrange's equation, step by step",
        "characteristic_polynomial" => "frequency equation",
        "eigenvalues" => "eigenvalues",
        "natural_frequencies" => "natural frequencies",
        "mode_shapes" => "mode shapes",
        "modal_matrix" => "modal matrix",
        "modal_mass" => "modal masses",
        "modal_stiffness" => "modal stiffnesses",
        _ => "answer",
    }
}

/// An answer of the wrong shape: graded invalid with the reason and its place.
fn malformed(c: &Checker, message: &str, span: &std::ops::Range<usize>) -> Outcome {
    let (line, col) = c.file.line_col(span.start);
    Outcome {
        items: 1,
        invalid: true,
        unmarkable: true,
        feedback: vec![format!("line {line}, column {col}: {message}.")],
        diagnosis: vec!["invalid"],
        ..Outcome::default()
    }
}

/// Given as the wrong shape of answer for the part (a single value for a list, ...).
fn wrong_shape(c: &Checker, given: &Given, needs: &str) -> Outcome {
    let span = match given {
        Given::One(i) => i.span.clone(),
        Given::List(l) => l.first().map_or(0..0, |i| i.span.clone()),
        Given::Rows(r) => r
            .first()
            .and_then(|r| r.first())
            .map_or(0..0, |i| i.span.clone()),
        Given::Steps(s) => s.first().map_or(0..0, |s| s.1.clone()),
        Given::Malformed(_, s) => s.clone(),
    };
    if let Given::Malformed(m, s) = given {
        return malformed(c, m, s);
    }
    malformed(c, &format!("this answer must be {needs}"), &span)
}
