//! The steps of a worked solution, one module each. A step turns the analysis into blocks
//! (what every key and the text show) and into its part of the JSON. `blocks` and `json`
//! match every step, so a new step cannot be left out of a format.

pub(crate) mod beam;
pub(crate) mod checks;
pub(crate) mod damping;
pub(crate) mod element_energies;
pub(crate) mod energies;
pub(crate) mod equilibrium;
pub(crate) mod estimates;
pub(crate) mod free_response;
pub(crate) mod frequencies;
pub(crate) mod frequency_equation;
pub(crate) mod given;
pub(crate) mod influence;
pub(crate) mod iteration;
pub(crate) mod lagrange;
pub(crate) mod large;
pub(crate) mod matrix_form;
pub(crate) mod modal;
pub(crate) mod mode_shapes;
pub(crate) mod newton;
pub(crate) mod nodes;
pub(crate) mod one_degree;
pub(crate) mod response;
pub(crate) mod routes;
pub(crate) mod sketch;
pub(crate) mod speed;
pub(crate) mod statement;

use super::block::Block;
use super::json::Solution;
use super::math::{exact, paren, row, Fence, Math};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::RatFunc;
use mdof_analysis::{Analysis, Lumped};
use mdof_input::schema::Problem;

/// Where a problem's blocks go: the level of its heading and a prefix for its figures.
#[derive(Clone, Debug)]
pub struct Context {
    /// The heading level of the problem's title (1 alone, 2 in a sheet).
    pub(crate) level: u8,
    /// The start of its figures' file names (`figure` alone, `problem-N` in a sheet).
    pub(crate) figure_prefix: String,
}

impl Default for Context {
    fn default() -> Self {
        Context {
            level: 1,
            figure_prefix: "figure".into(),
        }
    }
}

impl Context {
    /// The level of a step's heading.
    pub(crate) fn sub(&self) -> u8 {
        self.level + 2
    }
}

#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Step {
    Statement,
    Sketch,
    Energies,
    Given,
    Beam,
    Newton,
    Influence,
    ElementEnergies,
    Lagrange,
    Routes,
    Equilibrium,
    MatrixForm,
    OneDegree,
    FrequencyEquation,
    Frequencies,
    ModeShapes,
    Modal,
    Damping,
    FreeResponse,
    Response,
    OperatingSpeed,
    Iteration,
    Dunkerley,
    Rayleigh,
    Whirling,
    Checks,
}

/// The steps that make the question (what is given): for an element network its sketch
/// and table of elements, not energies.
pub(crate) const QUESTION: &[Step] = &[Step::Statement, Step::Sketch, Step::Energies, Step::Given];

/// The steps of the solution, in order.
pub(crate) const SOLUTION: &[Step] = &[
    Step::Beam,
    Step::Newton,
    Step::Influence,
    Step::ElementEnergies,
    Step::Lagrange,
    Step::Routes,
    Step::Equilibrium,
    Step::MatrixForm,
    Step::OneDegree,
    Step::FrequencyEquation,
    Step::Frequencies,
    Step::ModeShapes,
    Step::Modal,
    Step::Damping,
    Step::FreeResponse,
    Step::Response,
    Step::OperatingSpeed,
    Step::Iteration,
    Step::Dunkerley,
    Step::Rayleigh,
    Step::Whirling,
    Step::Checks,
];

/// A step's blocks (empty when the problem does not have that step).
pub(crate) fn blocks(step: Step, a: &Analysis, cx: &Context) -> Vec<Block> {
    match a {
        Analysis::Lumped(l) => lumped_blocks(step, l, cx),
        Analysis::Sparse(s) => large::blocks(step, s, cx),
    }
}

/// A step's blocks for a lumped model.
fn lumped_blocks(step: Step, a: &Lumped, cx: &Context) -> Vec<Block> {
    match step {
        Step::Statement => statement::blocks(&a.problem, cx),
        Step::Sketch => sketch::blocks(a, cx),
        Step::Energies => energies::blocks(a),
        Step::Given => given::blocks(a),
        Step::Beam => beam::blocks(a, cx),
        Step::Newton => newton::blocks(a, cx),
        Step::Influence => influence::blocks(a, cx),
        Step::ElementEnergies => element_energies::blocks(a, cx),
        Step::Lagrange => lagrange::blocks(a, cx),
        Step::Routes => routes::blocks(a, cx),
        Step::Equilibrium => equilibrium::blocks(a, cx),
        Step::MatrixForm => matrix_form::blocks(a, cx),
        Step::OneDegree => one_degree::blocks(a, cx),
        Step::FrequencyEquation => frequency_equation::blocks(a, cx),
        Step::Frequencies => frequencies::blocks(a, cx),
        Step::ModeShapes => mode_shapes::blocks(a, cx),
        Step::Modal => modal::blocks(a, cx),
        Step::Damping => damping::blocks(a, cx),
        Step::FreeResponse => free_response::blocks(a, cx),
        Step::Response => response::blocks(a, cx),
        Step::OperatingSpeed => speed::blocks(a, cx),
        Step::Iteration => iteration::blocks(a, cx),
        Step::Dunkerley => estimates::dunkerley_blocks(a, cx),
        Step::Rayleigh => estimates::rayleigh_blocks(a, cx),
        Step::Whirling => estimates::whirling_blocks(a, cx),
        Step::Checks => checks::blocks(a),
    }
}

/// A step's part of the JSON solution.
pub(crate) fn json(step: Step, a: &Analysis, out: &mut Solution) {
    match a {
        Analysis::Lumped(l) => lumped_json(step, l, out),
        Analysis::Sparse(s) => large::json(step, s, out),
    }
}

/// A step's part of the JSON for a lumped model.
fn lumped_json(step: Step, a: &Lumped, out: &mut Solution) {
    match step {
        Step::Statement => statement::json(&a.problem, out),
        Step::Sketch => sketch::json(a, out),
        Step::Energies => energies::json(a, out),
        Step::Given => given::json(a, out),
        Step::Beam => beam::json(a, out),
        Step::Newton => newton::json(a, out),
        Step::Influence => influence::json(a, out),
        Step::ElementEnergies => element_energies::json(a, out),
        Step::Lagrange => lagrange::json(a, out),
        Step::Routes => routes::json(a, out),
        Step::Equilibrium => equilibrium::json(a, out),
        Step::MatrixForm => matrix_form::json(a, out),
        Step::OneDegree => one_degree::json(a, out),
        Step::FrequencyEquation => frequency_equation::json(a, out),
        Step::Frequencies => frequencies::json(a, out),
        Step::ModeShapes => mode_shapes::json(a, out),
        Step::Modal => modal::json(a, out),
        Step::Damping => damping::json(a, out),
        Step::FreeResponse => free_response::json(a, out),
        Step::Response => response::json(&a.problem, a.response.as_ref(), out),
        Step::OperatingSpeed => speed::json(a, out),
        Step::Iteration => iteration::json(a, out),
        Step::Dunkerley => estimates::dunkerley_json(a, out),
        Step::Rayleigh => estimates::rayleigh_json(a, out),
        Step::Whirling => estimates::whirling_json(a, out),
        Step::Checks => checks::json(a, out),
    }
}

/// The longest exact expression, in characters of the problem-file syntax, that the keys
/// and the text print in full; a longer one is given at the parameter values (exactly or in
/// numbers) with a `long_form` note, and in full in the JSON.
pub(crate) const PRESENTABLE_CHARS: usize = 240;

/// Whether an exact expression is short enough to print in the keys.
pub(crate) fn presentable(f: &RatFunc) -> bool {
    s(f).len() <= PRESENTABLE_CHARS
}

/// Like `presentable`, counting a long square-root argument as the name it is given
/// (`sqrt(Delta)`): for roots, whose closed form is the answer.
pub(crate) fn presentable_root(f: &RatFunc) -> bool {
    presentable(f) || crate::named::readable_when_named(f, PRESENTABLE_CHARS)
}

/// The note for closed forms left to the JSON.
pub(crate) fn long_form(paths: &[&str], what: &str) -> Block {
    crate::block::remark(
        crate::note::NoteCode::LongForm,
        paths,
        format!("The closed form of {what} in the parameters is too long to print here; it is given at the parameter values, and in full in the JSON output."),
    )
}

/// An exact expression as a string in the problem-file syntax.
pub(crate) fn s(f: &RatFunc) -> String {
    mdof_algebra::print::text(f)
}

/// Every entry of a matrix as strings.
pub(crate) fn strings(m: &Matrix) -> Vec<Vec<String>> {
    m.to_rows()
        .iter()
        .map(|r| r.iter().map(s).collect())
        .collect()
}

pub(crate) fn list(v: &[RatFunc]) -> Vec<String> {
    v.iter().map(s).collect()
}

/// A matrix with a common factor taken out where the rest is numeric: `k [[1, -1], ...]`.
pub(crate) fn matrix(mat: &Matrix) -> Math {
    let (factor, rest) = mat.common_factor();
    let body = crate::math::grid(Fence::Bracket, rest.rows(), rest.cols(), |i, j| {
        exact(rest.get(i, j))
    });
    match factor {
        Some(f) if f.num().len() > 1 => row(vec![paren(exact(&f)), body]),
        Some(f) => row(vec![exact(&f), body]),
        None => body,
    }
}

/// Above this many coordinates, matrices, equations and lists are shown abridged in the
/// keys and the text (the JSON has them whole).
pub(crate) const LARGE: usize = crate::math::LONGEST_LIST;

/// Display lines, abridged like a list.
pub(crate) fn abridged_lines(lines: Vec<crate::block::Line>) -> Vec<crate::block::Line> {
    let n = lines.len();
    if n <= LARGE {
        return lines;
    }
    let mut out = Vec::new();
    for (i, l) in lines.into_iter().enumerate() {
        if i < 6 || i + 2 >= n {
            out.push(l);
        } else if i == 6 {
            out.push(crate::block::Line::just(Math::Notation(
                crate::math::Notation::VDots,
            )));
        }
    }
    out
}

/// Table rows, abridged like a list (the gap as a row of dots).
pub(crate) fn abridged_rows(
    rows: Vec<Vec<Vec<crate::block::Inline>>>,
) -> Vec<Vec<Vec<crate::block::Inline>>> {
    let n = rows.len();
    if n <= LARGE {
        return rows;
    }
    let width = rows.first().map_or(0, Vec::len);
    let mut out = Vec::new();
    for (i, r) in rows.into_iter().enumerate() {
        if i < 6 || i + 2 >= n {
            out.push(r);
        } else if i == 6 {
            out.push(vec![vec![crate::block::t("…")]; width]);
        }
    }
    out
}

/// Whether the problem is large enough to be shown abridged.
pub(crate) fn large(p: &Problem) -> bool {
    p.coordinates.len() > LARGE
}

/// The note for a problem shown abridged.
pub(crate) fn abridged_note(paths: &[&str]) -> Block {
    crate::block::remark(
        crate::note::NoteCode::Abridged,
        paths,
        format!("With more than {LARGE} coordinates, matrices and lists are shown abridged here (the first six and the last two); the JSON output has them whole."),
    )
}

/// The coordinates' names.
pub(crate) fn coordinates(p: &Problem) -> Vec<String> {
    p.coordinates.iter().map(|c| c.name.clone()).collect()
}
