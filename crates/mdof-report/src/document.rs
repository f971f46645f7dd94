//! A worked solution as blocks: the question (what is given) and the solution (every
//! step), built once from the analysis and read by every renderer.

use super::block::Block;
use super::note::Note;
use super::steps::{self, Context};
use mdof_analysis::Analysis;

/// A problem's worked solution, format-neutral.
#[derive(Clone, Debug)]
pub struct Document {
    /// The problem's title.
    pub title: String,
    /// The question: the statement and what is given.
    pub question: Vec<Block>,
    /// The solution, step by step.
    pub solution: Vec<Block>,
}

/// The document of an analysis, its headings and figure names placed by `cx`.
pub fn build(a: &Analysis, cx: &Context) -> Document {
    let (question, solution) = parts(a, cx, steps::blocks);
    Document {
        title: a.problem().title.clone(),
        question,
        solution: super::named::name_long_factors(solution, taken_names(a)),
    }
}

/// Every note of the document `build(a, cx)` makes, in its order, without the pass that
/// names long factors (it changes formulas, never notes) and without the formulas of a step
/// whose notes do not need them (`steps::note_blocks`): what the JSON reads of the worked
/// solution.
pub(crate) fn notes(a: &Analysis, cx: &Context) -> Vec<Note> {
    let (question, solution) = parts(a, cx, steps::note_blocks);
    question
        .iter()
        .chain(&solution)
        .flat_map(notes_of)
        .collect()
}

/// The question's and the solution's blocks, step by step (each step's by `blocks`), before
/// long factors are named.
fn parts(
    a: &Analysis,
    cx: &Context,
    blocks: fn(steps::Step, &Analysis, &Context) -> Vec<Block>,
) -> (Vec<Block>, Vec<Block>) {
    let collect = |list: &[steps::Step]| -> Vec<Block> {
        list.iter().flat_map(|s| blocks(*s, a, cx)).collect()
    };
    // the energies are data where the question states them, else the solution's start
    let energies_given = a
        .problem()
        .options
        .show
        .contains(&mdof_input::schema::Shown::Energies);
    let (question, solution): (Vec<steps::Step>, Vec<steps::Step>) = if energies_given {
        (steps::QUESTION.to_vec(), steps::SOLUTION.to_vec())
    } else {
        (
            steps::QUESTION
                .iter()
                .copied()
                .filter(|s| *s != steps::Step::Energies)
                .collect(),
            std::iter::once(steps::Step::Energies)
                .chain(steps::SOLUTION.iter().copied())
                .collect(),
        )
    };
    (collect(&question), collect(&solution))
}

/// The notes of one block (none unless it is a note).
fn notes_of(b: &Block) -> Vec<Note> {
    match b {
        Block::Note(n) => n.notes().collect(),
        _ => Vec::new(),
    }
}

/// Every name a formula of the problem may use.
fn taken_names(a: &Analysis) -> std::collections::BTreeSet<String> {
    let p = &a.problem();
    p.parameters
        .iter()
        .map(|x| x.name.clone())
        .chain(p.coordinates.iter().map(|c| c.name.clone()))
        .chain(["lambda", "omega", "t", "g"].map(String::from))
        .collect()
}

impl Document {
    /// The question, and the worked solution under its heading when `answers`.
    pub fn blocks(&self, answers: bool, cx: &Context) -> Vec<Block> {
        let mut out = self.question.clone();
        if answers {
            out.push(Block::Heading(cx.level + 1, "Solution".into()));
            out.extend(self.solution.iter().cloned());
        }
        out
    }

    /// Every note of the document, in order.
    pub(crate) fn notes(&self) -> Vec<Note> {
        self.question
            .iter()
            .chain(&self.solution)
            .flat_map(notes_of)
            .collect()
    }
}
