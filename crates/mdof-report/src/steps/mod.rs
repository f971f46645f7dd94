//! The steps of a worked solution, one module each, and the one list of them (`register!`
//! below). A step module has `blocks(&Lumped, &Context) -> Vec<Block>` (what every key and
//! the text show), a `Fragment` (its keys of the JSON, in the document's order) and
//! `json(&Lumped) -> Fragment`. The list makes the `Step` enum, the order of the blocks
//! and `Fragments`, every step's fragment, which `json::Solution` places in the document;
//! `large` gives every step of a model given by files. A step listed once is in every
//! format, and the compiler names any place that leaves one out.
//!
//! To add a step: write `steps/<step>.rs` with `blocks`, `Fragment` and `json`; declare it
//! below and list it once in `register!` where its blocks go; place its fragment in
//! `json::Solution` where its keys go; say in `large` what a model given by files shows for
//! it. The compiler asks for the last two.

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
pub(crate) mod gaps;
pub(crate) mod gaps_response;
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
use super::math::{exact, paren, row, Fence, Math};
pub(crate) use estimates::{dunkerley, rayleigh, whirling};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::RatFunc;
use mdof_analysis::{Analysis, Lumped};
use mdof_input::schema::{Problem, System};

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

/// Makes, from the list of steps, the `Step` enum, `QUESTION` and `SOLUTION` (the order
/// of the blocks), the blocks of a step of a lumped model and `Fragments` (every step's
/// part of the JSON, a field per step named after its module).
macro_rules! register {
    (
        question: [$($(#[$qdoc:meta])* $q:ident => $qm:ident,)*]
        solution: [$($(#[$sdoc:meta])* $s:ident => $sm:ident,)*]
    ) => {
        /// A step of a worked solution.
        #[derive(Copy, Clone, Debug, PartialEq, Eq)]
        pub(crate) enum Step {
            $($(#[$qdoc])* $q,)*
            $($(#[$sdoc])* $s,)*
        }

        /// The steps that make the question (what is given), in order.
        pub(crate) const QUESTION: &[Step] = &[$(Step::$q),*];

        /// The steps of the solution, in order.
        pub(crate) const SOLUTION: &[Step] = &[$(Step::$s),*];

        /// A step's blocks for a lumped model.
        fn lumped_blocks(step: Step, a: &Lumped, cx: &Context) -> Vec<Block> {
            match step {
                $(Step::$q => $qm::blocks(a, cx),)*
                $(Step::$s => $sm::blocks(a, cx),)*
            }
        }

        /// Every step's part of the JSON, one fragment each; `json::Solution` places them
        /// in the document's order.
        pub(crate) struct Fragments {
            $(pub(crate) $qm: $qm::Fragment,)*
            $(pub(crate) $sm: $sm::Fragment,)*
        }

        impl Fragments {
            /// Every step's fragment for a lumped model.
            fn lumped(a: &Lumped) -> Fragments {
                Fragments {
                    $($qm: $qm::json(a),)*
                    $($sm: $sm::json(a),)*
                }
            }
        }
    };
}

register! {
    // for an element network its sketch and table of elements, not energies; the energies
    // move to the solution's start unless `show` lists them (`document::build`)
    question: [
        /// The title, the description, the coordinates and the parameters.
        Statement => statement,
        /// The drawing of an element network or a beam, and the table of elements.
        Sketch => sketch,
        /// The energies and generalised forces as typed.
        Energies => energies,
        /// The given matrices (the beam as given, for `[beam]` input).
        Given => given,
    ]
    solution: [
        /// A beam's lumped masses by load sharing and its influence coefficients.
        Beam => beam,
        /// Newton's second law per coordinate, for an element network.
        Newton => newton,
        /// The stiffness and damping influence coefficients, for an element network.
        Influence => influence,
        /// The energies an element network implies, element by element.
        ElementEnergies => element_energies,
        /// Lagrange's equation term by term.
        Lagrange => lagrange,
        /// The check that Newton, the influence coefficients and Lagrange agree.
        Routes => routes,
        /// The static equilibrium, and the energies to second order about it.
        Equilibrium => equilibrium,
        /// M, C, K, f and the equations of motion.
        MatrixForm => matrix_form,
        /// One degree of freedom, as the notes treat it.
        OneDegree => one_degree,
        /// det(K - lambda M) = 0.
        FrequencyEquation => frequency_equation,
        /// Its roots: the natural frequencies.
        Frequencies => frequencies,
        /// The mode shapes.
        ModeShapes => mode_shapes,
        /// Orthogonality and the modal coordinates.
        Modal => modal,
        /// Damped free vibration.
        Damping => damping,
        /// The free response from initial conditions.
        FreeResponse => free_response,
        /// The forced response.
        Response => response,
        /// The operating speed against the natural frequencies.
        OperatingSpeed => speed,
        /// The matrix iteration (power method and sweeping).
        Iteration => iteration,
        /// Dunkerley's estimate.
        Dunkerley => dunkerley,
        /// Rayleigh's estimate.
        Rayleigh => rayleigh,
        /// The whirling speed of a shaft.
        Whirling => whirling,
        /// The self-checks of the answer.
        Checks => checks,
    ]
}

/// A step's blocks (empty when the problem does not have that step).
pub(crate) fn blocks(step: Step, a: &Analysis, cx: &Context) -> Vec<Block> {
    match a {
        Analysis::Lumped(l) => lumped_blocks(step, l, cx),
        Analysis::Sparse(s) => large::blocks(step, s, cx),
    }
}

/// The blocks of a step that hold its notes: all of them, but for a step whose notes are
/// known without its formulas (Lagrange's, the matrix form's), only those: for the JSON,
/// which reads the notes.
pub(crate) fn note_blocks(step: Step, a: &Analysis, cx: &Context) -> Vec<Block> {
    match (step, a) {
        (Step::Lagrange, Analysis::Lumped(l)) => lagrange::notes(l),
        (Step::MatrixForm, Analysis::Lumped(l)) => matrix_form::notes(l),
        _ => blocks(step, a, cx),
    }
}

/// Every step's part of the JSON, and what a model given by files adds (`sparse`).
pub(crate) fn json(a: &Analysis) -> (Fragments, Option<large::SparseJson>) {
    match a {
        Analysis::Lumped(l) => (Fragments::lumped(l), None),
        Analysis::Sparse(s) => (large::json(s), Some(large::sparse_json(s))),
    }
}

/// The longest exact expression, in characters of the problem-file syntax, that the keys
/// and the text print in full; a longer one is given at the parameter values (exactly or in
/// numbers) with a `long_form` note, and in full in the JSON.
pub(crate) const PRESENTABLE_CHARS: usize = 240;

/// Where a form too long for the key is given in full, in words a student follows: the
/// file the command line writes with `--format json` (every key has one).
pub(crate) const IN_FULL: &str =
    "the JSON file of this solution (what mdof solve writes in its json format)";

/// In place of a form too long to print inside a formula.
pub(crate) const TOO_LONG: &str = "(too long to print here)";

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
        format!("The closed form of {what} in the parameters is too long to print here; it is given at the parameter values, and in full in {IN_FULL}."),
    )
}

/// An exact expression as a string in the problem-file syntax.
pub(crate) fn s(f: &RatFunc) -> String {
    mdof_algebra::print::text_led(f)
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
        Some(f) if f.num().len() > 1 && !mdof_algebra::print::led_as_product(&f) => {
            row(vec![paren(exact(&f)), body])
        }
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
        format!("With more than {LARGE} coordinates, matrices and lists are shown abridged here (the first six and the last two); they are whole in {IN_FULL}."),
    )
}

/// The coordinates' names.
pub(crate) fn coordinates(p: &Problem) -> Vec<String> {
    p.coordinates.iter().map(|c| c.name.clone()).collect()
}

/// The SI unit of each coordinate, `m` or `rad`: an element network's rotations (the
/// coordinates with an inertia) and, for energies or matrices, the names of angles; a
/// beam's coordinates are deflections. None where the problem has no units (given
/// matrices of numbers).
pub(crate) fn coordinate_units(a: &Lumped) -> Vec<Option<&'static str>> {
    let p = &a.problem;
    let named = || {
        p.coordinates
            .iter()
            .map(|c| Some(if nodes::is_angle(&c.name) { "rad" } else { "m" }))
            .collect()
    };
    match &p.system {
        System::Elements(el) => el
            .rotational
            .iter()
            .map(|&r| Some(if r { "rad" } else { "m" }))
            .collect(),
        System::Beam(_) => vec![Some("m"); p.coordinates.len()],
        System::Energies(_) => named(),
        System::Matrices(_) if p.parameters.iter().any(|x| x.unit.is_some()) => named(),
        System::Matrices(_) | System::MatrixFiles(_) => vec![None; p.coordinates.len()],
    }
}
