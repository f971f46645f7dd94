//! A marked answer file: each part's verdict, marks and feedback, each entry that is not
//! simply right with what was expected and the diagnosis; and the same report under a
//! course's reveal policy (`Reveal`), with every expected value taken out when it is hidden.

use super::diagnoses::Diagnosis;
use super::message;
use mdof_input::marking::Part;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A part's or an entry's grade.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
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
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Correct => "correct",
            Verdict::Incorrect => "incorrect",
            Verdict::CarriedForward => "carried_forward",
            Verdict::Missing => "missing",
            Verdict::Invalid => "invalid",
        }
    }
}

/// What a report shows (a course's reveal policy): the verdicts and marks only, the
/// diagnoses too, or everything, the expected values included.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Reveal {
    /// Verdicts and marks; no diagnosis, no expected value, no message but the reading of
    /// an entry that does not parse.
    Verdicts,
    /// Also the diagnoses and the messages, every expected value taken out.
    Diagnosis,
    /// Everything, the expected values included.
    #[default]
    Answers,
}

impl Reveal {
    /// Its name in the JSON.
    pub fn name(self) -> &'static str {
        match self {
            Reveal::Verdicts => "verdicts",
            Reveal::Diagnosis => "diagnosis",
            Reveal::Answers => "answers",
        }
    }

    /// The policy of a name (`verdicts`, `diagnosis`, `answers`).
    pub fn from_name(name: &str) -> Option<Reveal> {
        [Reveal::Verdicts, Reveal::Diagnosis, Reveal::Answers]
            .into_iter()
            .find(|r| r.name() == name)
    }
}

/// Where an entry is, 1-based, as the student numbered it (and the system, for a mode).
#[derive(Clone, Debug, PartialEq)]
pub enum Place {
    /// An entry of a matrix.
    Entry {
        /// Its row, 1-based.
        row: usize,
        /// Its column, 1-based.
        col: usize,
    },
    /// An equation of motion, 1-based as the student numbered it (for a missing one, the
    /// coordinate's).
    Equation(usize),
    /// A mode: a mode shape, a frequency, an eigenvalue, a modal mass, a damping ratio.
    Mode {
        /// The student's numbering, 1-based; None for a mode left out.
        given: Option<usize>,
        /// The system's mode it was matched to, 1-based (lowest first); None for an extra
        /// one.
        system: Option<usize>,
    },
    /// A step of Lagrange's equation for a coordinate.
    Step {
        /// The coordinate's equation, 1-based.
        equation: usize,
        /// The coordinate's name.
        coordinate: String,
        /// The step's key in the answer file.
        step: String,
    },
    /// An output of a response: a coordinate (`x1`) or a receptance (`H21`).
    Output(String),
    /// An item of a part that has one or two: `equation` (the frequency equation),
    /// `estimate`, `vector`, `matrix` (its shape).
    Item(String),
}

impl Place {
    /// A mode as the student numbered it, matched to the system's mode `system`.
    pub fn mode(given: usize, system: Option<usize>) -> Place {
        Place::Mode {
            given: Some(given),
            system,
        }
    }

    /// In words: `entry (1, 2)`, `mode 3`, `dU_dq of x1`.
    pub fn words(&self) -> String {
        match self {
            Place::Entry { row, col } => format!("entry ({row}, {col})"),
            Place::Equation(i) => format!("equation {i}"),
            Place::Mode { given: Some(i), .. } => format!("mode {i}"),
            Place::Mode {
                given: None,
                system: Some(r),
            } => format!("system mode {r}"),
            Place::Mode { .. } => "a mode".into(),
            Place::Step {
                coordinate, step, ..
            } => format!("{step} of {coordinate}"),
            Place::Output(o) => o.clone(),
            Place::Item(i) => i.clone(),
        }
    }
}

/// One entry of a part that is not simply correct (or is correct with a remark).
#[derive(Clone, Debug)]
pub struct Entry {
    /// Where it is.
    pub place: Place,
    /// Its grade.
    pub verdict: Verdict,
    /// The solution's value as the student would write it (numbers at the digits of the
    /// answer where every parameter has a value); None only when the reveal policy hides it.
    pub expected: Option<String>,
    /// The student's value, as typed; empty for one left out.
    pub given: String,
    /// The mistakes named.
    pub diagnosis: Vec<Diagnosis>,
    /// For work carried forward: what it follows from (`[M]`, `frequency equation`).
    pub carried_from: Option<String>,
}

/// A part as marked.
#[derive(Clone, Debug)]
pub struct PartReport {
    /// The part of the marking scheme it answers.
    pub part: Part,
    /// The key it was given under (the modal matrix answers the mode shapes' part).
    pub key: Part,
    /// Its grade as a whole.
    pub verdict: Verdict,
    /// The marks awarded, in halves.
    pub marks: f64,
    /// The marks available.
    pub max: f64,
    /// Whether the question asks for it, so that it counts in the total.
    pub counted: bool,
    /// For work carried forward: what it follows from (`[M]`, `frequency equation`).
    pub carried_from: Vec<String>,
    /// Remarks for the student, in words, under the report's reveal policy.
    pub feedback: Vec<String>,
    /// The same with their markup: formulas and what a reveal policy may take out.
    pub(crate) raw: Vec<String>,
    /// The mistakes named: the union of its entries'.
    pub diagnosis: Vec<Diagnosis>,
    /// The entries that are not simply correct.
    pub entries: Vec<Entry>,
}

/// A marked answer file.
#[derive(Clone, Debug)]
pub struct Report {
    /// The problem's title.
    pub problem: String,
    /// The student's name or id, if the answer file gives one.
    pub student: Option<String>,
    /// Each part asked and each given, in the order of a worked solution.
    pub parts: Vec<PartReport>,
    /// The marks awarded over the parts asked.
    pub marks: f64,
    /// The marks available over the parts asked.
    pub max: f64,
    /// What the report shows.
    pub reveal: Reveal,
}

impl Report {
    /// Every part given, asked or not, is correct (a part left out changes nothing).
    pub fn all_correct(&self) -> bool {
        self.parts
            .iter()
            .all(|p| matches!(p.verdict, Verdict::Correct | Verdict::Missing))
    }

    /// The part that answers `part`, counted or not.
    pub fn part(&self, part: Part) -> Option<&PartReport> {
        self.parts
            .iter()
            .find(|p| p.part == part && p.counted)
            .or_else(|| self.parts.iter().find(|p| p.part == part || p.key == part))
    }

    /// The report as a course's reveal policy shows it: under `Diagnosis` every expected
    /// value is taken out of the entries and the messages; under `Verdicts` the diagnoses
    /// and messages too (but for the reading of an entry that does not parse). A policy
    /// never shows more than the report already does.
    pub fn under(&self, reveal: Reveal) -> Report {
        let reveal = match (self.reveal, reveal) {
            (Reveal::Verdicts, _) | (_, Reveal::Verdicts) => Reveal::Verdicts,
            (Reveal::Diagnosis, _) | (_, Reveal::Diagnosis) => Reveal::Diagnosis,
            _ => Reveal::Answers,
        };
        let parts = self
            .parts
            .iter()
            .map(|p| {
                let raw: Vec<String> = p
                    .raw
                    .iter()
                    .filter_map(|m| message::under(m, reveal))
                    .collect();
                let hide = reveal != Reveal::Answers;
                let diagnosed = reveal != Reveal::Verdicts;
                PartReport {
                    feedback: raw.iter().map(|m| message::plain(m)).collect(),
                    raw,
                    diagnosis: if diagnosed {
                        p.diagnosis.clone()
                    } else {
                        Vec::new()
                    },
                    entries: p
                        .entries
                        .iter()
                        .map(|e| Entry {
                            expected: if hide { None } else { e.expected.clone() },
                            diagnosis: if diagnosed {
                                e.diagnosis.clone()
                            } else {
                                Vec::new()
                            },
                            ..e.clone()
                        })
                        .collect(),
                    ..p.clone()
                }
            })
            .collect();
        Report {
            parts,
            reveal,
            ..self.clone()
        }
    }
}
