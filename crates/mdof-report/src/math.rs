//! Formulas of a worked solution, independent of the output format: exact values, typed
//! expressions, numbers, symbols and the notation around them (fractions, matrices,
//! relations). The renderers turn the same tree into LaTeX or plain text.

use mdof_algebra::factor::Factorisation;
use mdof_algebra::parse::Expr;
use mdof_algebra::{RatFunc, Var};

/// How a computed number is written.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum NumberStyle {
    /// To the significant figures asked for, trailing zeros kept (`18.70`): a measured value.
    Sig,
    /// The same figures without trailing zeros (`0.25`, `1`).
    Short,
    /// A self-check residual, written as the power of ten above it (`< 1e-15`).
    Bound,
}

/// An operator or relation between operands.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Op {
    /// `=`.
    Eq,
    /// `≈` (`~` in text).
    Approx,
    /// `≤`.
    Le,
    /// `<`.
    Lt,
    /// `≥`.
    Ge,
    /// `⇒`.
    Implies,
    /// `+`.
    Plus,
    /// `-`.
    Minus,
    /// `∓` (`-+` in text).
    PlusMinus,
    /// A product sign (`*` in text).
    Times,
    /// The partial-derivative sign (`d` in text).
    Partial,
    /// A separator between items of a line: `,\quad` in LaTeX, `, ` in text.
    Sep,
    /// A wide space before a remark.
    Gap,
}

/// Brackets.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Fence {
    /// Round brackets.
    Paren,
    /// Square brackets: a matrix `[M]`.
    Bracket,
    /// Braces: a column vector `{x}`.
    Brace,
    /// Vertical bars: a determinant.
    Bar,
}

/// A formula, as a tree every renderer reads.
#[derive(Clone, Debug, PartialEq)]
pub enum Math {
    /// An exact value; with `main`, the powers of that variable lead each term.
    Exact {
        /// The value.
        value: RatFunc,
        /// The variable whose powers are printed first, if any.
        main: Option<Var>,
    },
    /// A factorisation over the rationals in its variable.
    Factored(Box<Factorisation>),
    /// An expression as the user typed it, and its text.
    Typed {
        /// Its parse tree.
        tree: Box<Expr>,
        /// Its text as typed.
        text: String,
    },
    /// `sum c_j * x_j`: coefficients printed as factors (`m1 x1'' + (k1 + k2) x1`).
    Combination(Vec<(RatFunc, Math)>),
    /// A computed (floating-point) number.
    Number {
        /// The number.
        value: f64,
        /// How it is written.
        style: NumberStyle,
    },
    /// A count or index, written as is.
    Int(i64),
    /// A number as the user typed it (`0.19`, `7e7`).
    Literal(String),
    /// Index letters, italic and run together (`ij`, `rr`).
    Index(String),
    /// A name: Greek names become letters, a trailing number a subscript, primes dots.
    Symbol(String),
    /// An upright word inside a formula (`diag`, `rigid-body mode`).
    Text(String),
    /// A unit of measurement as written (`kg m^2`, `rad/s`).
    Unit(String),
    /// An operator or relation.
    Op(Op),
    /// Operands side by side.
    Row(Vec<Math>),
    /// A fraction: numerator over denominator.
    Frac(Box<Math>, Box<Math>),
    /// A square root.
    Root(Box<Math>),
    /// A base with a subscript.
    Sub(Box<Math>, Box<Math>),
    /// A base with a superscript (a power).
    Sup(Box<Math>, Box<Math>),
    /// Brackets round an operand.
    Fenced(Fence, Box<Math>),
    /// A comma-separated list in brackets: `(1, 0, -1)`.
    List(Fence, Vec<Math>),
    /// A matrix in brackets, a column vector in braces, a determinant in bars.
    Matrix(Fence, Vec<Vec<Math>>),
    /// A fixed piece of notation.
    Notation(Notation),
}

/// Notation written differently in each format.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Notation {
    /// `d/dt`.
    TimeDerivative,
    /// The transpose mark `T`.
    Transpose,
    /// Entries left out of an abridged matrix or list.
    VDots,
    /// Entries left out of a row.
    HDots,
    /// Entries left out diagonally.
    DDots,
    /// The summation sign, over the index its operand shows.
    Sum,
}

impl Math {
    /// A product of separate factors, side by side (with `*` in text).
    pub(crate) fn product(items: Vec<Math>) -> Math {
        let mut out = Vec::new();
        for (i, m) in items.into_iter().enumerate() {
            if i > 0 {
                out.push(Math::Op(Op::Times));
            }
            out.push(m);
        }
        Math::Row(out)
    }
}

/// Whether a formula is the empty product (a combination's term that is its coefficient
/// alone).
pub(crate) fn is_empty(m: &Math) -> bool {
    matches!(m, Math::Row(items) if items.is_empty())
}

/// An exact value.
pub(crate) fn exact(f: &RatFunc) -> Math {
    Math::Exact {
        value: f.clone(),
        main: None,
    }
}

/// An exact value with the powers of `main` leading (lambda in a frequency equation).
pub(crate) fn exact_in(f: &RatFunc, main: Var) -> Math {
    Math::Exact {
        value: f.clone(),
        main: Some(main),
    }
}

/// Index letters: `K_rr`, `a_ij`.
pub(crate) fn ix(letters: &str) -> Math {
    Math::Index(letters.into())
}

/// A symbol by its name (`theta1`, `k`).
pub fn sym(name: impl Into<String>) -> Math {
    Math::Symbol(name.into())
}

/// An upright word in a formula.
pub(crate) fn text(s: impl Into<String>) -> Math {
    Math::Text(s.into())
}

/// An operator or relation.
pub fn op(o: Op) -> Math {
    Math::Op(o)
}

/// A count or index.
pub fn int(n: usize) -> Math {
    Math::Int(n as i64)
}

/// A measured value to the significant figures of the document.
pub fn number(x: f64) -> Math {
    Math::Number {
        value: x,
        style: NumberStyle::Sig,
    }
}

/// A number without trailing zeros.
pub(crate) fn short(x: f64) -> Math {
    Math::Number {
        value: x,
        style: NumberStyle::Short,
    }
}

/// A residual as a bound: `< 1e-15`.
pub(crate) fn bound(x: f64) -> Math {
    Math::Row(vec![
        op(Op::Lt),
        Math::Number {
            value: x,
            style: NumberStyle::Bound,
        },
    ])
}

/// Operands side by side.
pub fn row(items: Vec<Math>) -> Math {
    Math::Row(items)
}

/// `a / b` as a fraction.
pub fn frac(a: Math, b: Math) -> Math {
    Math::Frac(Box::new(a), Box::new(b))
}

/// `a` with subscript `b`.
pub(crate) fn sub(a: Math, b: Math) -> Math {
    Math::Sub(Box::new(a), Box::new(b))
}

/// `a` with superscript `b`.
pub(crate) fn sup(a: Math, b: Math) -> Math {
    Math::Sup(Box::new(a), Box::new(b))
}

/// `a` in round brackets.
pub(crate) fn paren(a: Math) -> Math {
    Math::Fenced(Fence::Paren, Box::new(a))
}

/// `name_i`, with a numeric index.
pub fn indexed(name: &str, i: usize) -> Math {
    sub(sym(name), int(i))
}

/// `omega_r^2`.
pub(crate) fn omega_squared(r: usize) -> Math {
    sup(indexed("omega", r), int(2))
}

/// `omega_r^2`, for a general mode.
pub(crate) fn omega_squared_r() -> Math {
    sup(sub(sym("omega"), sym("r")), int(2))
}

/// `[Phi]^T [X] [Phi]`.
pub(crate) fn phi_t(x: &str) -> Math {
    row(vec![
        transpose(named_matrix("Phi")),
        named_matrix(x),
        named_matrix("Phi"),
    ])
}

/// `([K] - lambda [M]) {X} = 0`.
pub(crate) fn eigen_equation() -> Math {
    row(vec![
        Math::Fenced(
            Fence::Paren,
            Box::new(row(vec![
                named_matrix("K"),
                op(Op::Minus),
                sym("lambda"),
                named_matrix("M"),
            ])),
        ),
        named_vector("X"),
        op(Op::Eq),
        int(0),
    ])
}

/// `omega^2`.
pub(crate) fn omega2() -> Math {
    sup(sym("omega"), int(2))
}

/// `dU/dq` (partial).
pub(crate) fn du_dq() -> Math {
    partial("U", sym("q"))
}

/// An angle in degrees, the number with its degree sign (`180°`).
pub(crate) fn degrees(value: f64) -> Math {
    row(vec![number(value), Math::Unit(DEGREE.into())])
}

/// The degree sign as a unit: set close to its number in every format.
pub(crate) const DEGREE: &str = "°";

/// A value with its unit: `18.70 Hz`.
pub fn quantity(value: Math, unit: &str) -> Math {
    row(vec![value, Math::Unit(unit.into())])
}

/// A matrix by name: `[M]`.
pub(crate) fn named_matrix(name: &str) -> Math {
    Math::Fenced(Fence::Bracket, Box::new(sym(name)))
}

/// A vector by name: `{x}`.
pub(crate) fn named_vector(name: &str) -> Math {
    Math::Fenced(Fence::Brace, Box::new(sym(name)))
}

/// Lists longer than this are shown abridged: the first six items, a gap, the last two.
pub(crate) const LONGEST_LIST: usize = 12;

/// The items to show of a long list, with a gap marked by `gap`.
pub(crate) fn abridge(items: Vec<Math>, gap: Notation) -> Vec<Math> {
    let n = items.len();
    if n <= LONGEST_LIST {
        return items;
    }
    items
        .into_iter()
        .enumerate()
        .filter_map(|(i, x)| match i {
            0..=5 => Some(x),
            6 => Some(Math::Notation(gap)),
            _ if i + 2 >= n => Some(x),
            _ => None,
        })
        .collect()
}

/// `(a, b, c)` of exact values.
pub(crate) fn tuple(values: &[RatFunc]) -> Math {
    Math::List(
        Fence::Paren,
        abridge(values.iter().map(exact).collect(), Notation::HDots),
    )
}

/// `(0.7021, 1, 0.7021)` of numbers.
pub(crate) fn number_tuple(values: &[f64]) -> Math {
    Math::List(
        Fence::Paren,
        abridge(values.iter().map(|x| short(*x)).collect(), Notation::HDots),
    )
}

/// The indices to show of a list of `n`: all, or the first six and the last two with a
/// gap (None) between.
pub(crate) fn abridged(n: usize) -> Vec<Option<usize>> {
    if n <= LONGEST_LIST {
        (0..n).map(Some).collect()
    } else {
        (0..6)
            .map(Some)
            .chain(std::iter::once(None))
            .chain((n - 2..n).map(Some))
            .collect()
    }
}

/// A `rows` by `cols` matrix of `entry(i, j)`, abridged in both directions when large
/// (only the entries shown are formed).
pub(crate) fn grid(
    fence: Fence,
    rows: usize,
    cols: usize,
    mut entry: impl FnMut(usize, usize) -> Math,
) -> Math {
    let shown_cols = abridged(cols);
    Math::Matrix(
        fence,
        abridged(rows)
            .iter()
            .map(|i| {
                shown_cols
                    .iter()
                    .map(|j| match (i, j) {
                        (Some(i), Some(j)) => entry(*i, *j),
                        (None, None) => Math::Notation(Notation::DDots),
                        (None, _) => Math::Notation(Notation::VDots),
                        (_, None) => Math::Notation(Notation::HDots),
                    })
                    .collect()
            })
            .collect(),
    )
}

/// A matrix of numbers, abridged when large; an entry below 1e-12 of the largest is 0.
pub(crate) fn number_grid(fence: Fence, rows: &[Vec<f64>]) -> Math {
    // an entry below 1e-12 of the largest is rounding (computed from entries that size)
    let largest = rows.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let shown = |x: f64| if x.abs() < 1e-12 * largest { 0.0 } else { x };
    grid(
        fence,
        rows.len(),
        rows.first().map_or(0, Vec::len),
        |i, j| short(shown(rows[i][j])),
    )
}

/// A column vector of formulas.
pub(crate) fn column(items: Vec<Math>) -> Math {
    Math::Matrix(
        Fence::Brace,
        abridge(items, Notation::VDots)
            .into_iter()
            .map(|x| vec![x])
            .collect(),
    )
}

/// `diag(a, b, c)`.
pub(crate) fn diag(items: Vec<Math>) -> Math {
    row(vec![
        text("diag"),
        Math::List(Fence::Paren, abridge(items, Notation::HDots)),
    ])
}

/// `\partial T / \partial q`.
pub(crate) fn partial(of: &str, by: Math) -> Math {
    frac(
        row(vec![op(Op::Partial), sym(of)]),
        row(vec![op(Op::Partial), by]),
    )
}

/// `d/dt (inner)`.
pub(crate) fn time_derivative(inner: Math) -> Math {
    row(vec![Math::Notation(Notation::TimeDerivative), inner])
}

/// `a^T`.
pub(crate) fn transpose(a: Math) -> Math {
    sup(a, Math::Notation(Notation::Transpose))
}
