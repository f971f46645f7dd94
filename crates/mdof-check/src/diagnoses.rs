//! The diagnoses: `Diagnosis`, every mistake the checker names (its code in the feedback
//! and the JSON, and what it means), and `REGISTRY`, the one list of them with how each is
//! found — a function comparing a wrong value with the expected one from the contributions
//! it is made of (`missing_term`, `wrong_term`, `sign`, `extra_term`, `scale`, `factor`,
//! tried in that order: `factor` only when no set of contributions explains the
//! difference), a function reading a value another way (`hz_for_rad`,
//! `omega_squared_for_omega`, `unit`, `undamped_frequency`, `iteration_count`), or the
//! part's own check (a size, a mode left out).

use super::compare::{is_number, text, Scale};
use super::message::{hide, math};
use mdof_algebra::poly::{Poly, Q};
use mdof_algebra::RatFunc;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A mistake named.
#[derive(
    Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize, JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Diagnosis {
    /// A contribution left out: a spring missing from a diagonal stiffness, a term of an
    /// equation or a step.
    MissingTerm,
    /// A contribution changed: counted twice or by half, or another element in its place.
    WrongTerm,
    /// A term or coupling with the wrong sign.
    Sign,
    /// An acceleration or velocity written without its derivative (`m*x3` for `m*x3''`):
    /// an inertia force written as a spring's.
    MissingDerivative,
    /// A contribution that does not belong (an element that does not act there).
    ExtraTerm,
    /// A modal quantity for another scaling of the mode.
    Scale,
    /// A constant factor wrong, when no contribution explains it (the 1/2 of an energy).
    Factor,
    /// A matrix with entry (i, j) different from (j, i).
    NotSymmetric,
    /// A matrix, mode or answer of the wrong size.
    Size,
    /// A value in rad/s labelled Hz, or in Hz given as rad/s (a factor 2 pi).
    HzForRad,
    /// omega^2 given as a frequency, omega as an eigenvalue, or det(K - omega M).
    OmegaSquaredForOmega,
    /// A value in another unit than the one written (mm for m, a percentage without %).
    Unit,
    /// An undamped natural frequency given for a damped one.
    UndampedFrequency,
    /// Matrix iteration after another number of iterations than the question asks.
    IterationCount,
    /// omega = 0 (lambda = 0, the rigid-body mode) left out of a free system.
    MissingRigidBodyMode,
    /// Fewer modes or values than the system has.
    MissingMode,
    /// Fewer equations than coordinates.
    MissingEquation,
    /// A step of Lagrange's equation the system has, left out.
    MissingStep,
    /// More modes or values than the system has.
    ExtraMode,
    /// More equations than coordinates.
    ExtraEquation,
    /// The same mode twice (of a repeated frequency, a second vector parallel to the first).
    RepeatedMode,
    /// A frequency equation of the wrong degree in lambda.
    Degree,
    /// A frequency equation in both lambda and omega.
    MixedVariables,
    /// A frequency equation in neither lambda nor omega.
    NoVariable,
    /// A frequency equation with odd powers of omega.
    OddPowers,
    /// An equation of motion that is not linear in the coordinates.
    NotLinear,
    /// Right, in another order than asked (modes against the frequencies, modal masses
    /// against the modes): accepted.
    Order,
    /// An entry that does not parse.
    Invalid,
}

impl Diagnosis {
    /// Its code in the feedback and the JSON (`missing_term`).
    pub fn code(self) -> &'static str {
        match self {
            Diagnosis::MissingTerm => "missing_term",
            Diagnosis::WrongTerm => "wrong_term",
            Diagnosis::Sign => "sign",
            Diagnosis::MissingDerivative => "missing_derivative",
            Diagnosis::ExtraTerm => "extra_term",
            Diagnosis::Scale => "scale",
            Diagnosis::Factor => "factor",
            Diagnosis::NotSymmetric => "not_symmetric",
            Diagnosis::Size => "size",
            Diagnosis::HzForRad => "hz_for_rad",
            Diagnosis::OmegaSquaredForOmega => "omega_squared_for_omega",
            Diagnosis::Unit => "unit",
            Diagnosis::UndampedFrequency => "undamped_frequency",
            Diagnosis::IterationCount => "iteration_count",
            Diagnosis::MissingRigidBodyMode => "missing_rigid_body_mode",
            Diagnosis::MissingMode => "missing_mode",
            Diagnosis::MissingEquation => "missing_equation",
            Diagnosis::MissingStep => "missing_step",
            Diagnosis::ExtraMode => "extra_mode",
            Diagnosis::ExtraEquation => "extra_equation",
            Diagnosis::RepeatedMode => "repeated_mode",
            Diagnosis::Degree => "degree",
            Diagnosis::MixedVariables => "mixed_variables",
            Diagnosis::NoVariable => "no_variable",
            Diagnosis::OddPowers => "odd_powers",
            Diagnosis::NotLinear => "not_linear",
            Diagnosis::Order => "order",
            Diagnosis::Invalid => "invalid",
        }
    }

    /// `(diagnosis `code`)`, for a message.
    pub(crate) fn tag(self) -> String {
        format!("(diagnosis `{}`)", self.code())
    }
}

/// How a diagnosis is found.
#[derive(Copy, Clone)]
pub(crate) enum Detector {
    /// Comparing a wrong value with the expected one and the contributions it is made of.
    Value(fn(&Case) -> Option<Finding>),
    /// Reading a value another way (another unit, omega for omega^2) and finding it right.
    Reading(fn(&Reading) -> Option<Finding>),
    /// The part's own check: a size, a mode or step left out, an order.
    Part,
}

/// Every diagnosis, once, with how it is found; the value detectors in the order they are
/// tried (the first that explains a difference names it).
pub(crate) const REGISTRY: &[(Diagnosis, Detector)] = &[
    (Diagnosis::MissingTerm, Detector::Value(missing_term)),
    (Diagnosis::WrongTerm, Detector::Value(wrong_term)),
    (Diagnosis::Sign, Detector::Value(sign)),
    (Diagnosis::ExtraTerm, Detector::Value(extra_term)),
    (Diagnosis::Scale, Detector::Value(scale)),
    (Diagnosis::Factor, Detector::Value(factor)),
    (Diagnosis::HzForRad, Detector::Reading(hz_for_rad)),
    (
        Diagnosis::OmegaSquaredForOmega,
        Detector::Reading(omega_squared_for_omega),
    ),
    (Diagnosis::Unit, Detector::Reading(unit)),
    (
        Diagnosis::UndampedFrequency,
        Detector::Reading(undamped_frequency),
    ),
    (
        Diagnosis::IterationCount,
        Detector::Reading(iteration_count),
    ),
    (Diagnosis::MissingDerivative, Detector::Part),
    (Diagnosis::NotSymmetric, Detector::Part),
    (Diagnosis::Size, Detector::Part),
    (Diagnosis::MissingRigidBodyMode, Detector::Part),
    (Diagnosis::MissingMode, Detector::Part),
    (Diagnosis::MissingEquation, Detector::Part),
    (Diagnosis::MissingStep, Detector::Part),
    (Diagnosis::ExtraMode, Detector::Part),
    (Diagnosis::ExtraEquation, Detector::Part),
    (Diagnosis::RepeatedMode, Detector::Part),
    (Diagnosis::Degree, Detector::Part),
    (Diagnosis::MixedVariables, Detector::Part),
    (Diagnosis::NoVariable, Detector::Part),
    (Diagnosis::OddPowers, Detector::Part),
    (Diagnosis::NotLinear, Detector::Part),
    (Diagnosis::Order, Detector::Part),
    (Diagnosis::Invalid, Detector::Part),
];

/// What a diagnosis found: its code and why, in words (what reveals the answer hidden).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Finding {
    /// The code.
    pub(crate) code: Diagnosis,
    /// The explanation, a sentence or two.
    pub(crate) why: String,
    /// For a reading: the target it matched.
    pub(crate) target: Option<usize>,
}

impl Finding {
    /// The explanation inside a sentence: its first letter in lower case, no final stop.
    pub(crate) fn clause(&self) -> String {
        inside(self.why.trim_end_matches('.'))
    }

    pub(crate) fn new(code: Diagnosis, why: String) -> Finding {
        Finding {
            code,
            why,
            target: None,
        }
    }
}

/// One contribution to an expected value, in words.
#[derive(Clone, Debug)]
pub(crate) struct Share {
    /// What it is: `the spring k between x1 and x2`, `the term 1/2*k*x1^2 of U`.
    pub(crate) about: String,
    /// Its share of the value, with the derived parameters written out.
    pub(crate) value: RatFunc,
    /// It comes from an energy term with the 1/2 of an energy.
    pub(crate) half: bool,
}

/// A wrong value against the expected one.
pub(crate) struct Case<'a> {
    /// The parameter values and the tolerance.
    pub(crate) scale: &'a Scale,
    /// The student's value, the derived parameters written out.
    pub(crate) given: RatFunc,
    /// The expected value, likewise.
    pub(crate) expected: RatFunc,
    /// What the value is, in words: `K22`, `the coefficient of x1`.
    pub(crate) what: String,
    /// The contributions the expected value is the sum of (empty when not known).
    pub(crate) shares: Vec<Share>,
    /// Contributions of the same kind to other entries: what may be added by mistake.
    pub(crate) others: Vec<Share>,
    /// For a modal quantity (which depends on how the mode is scaled): its value for the
    /// mode at the other scales a student may have used, each with how it is scaled
    /// (`scaled to unit length`); empty for any other value.
    pub(crate) scales: Vec<(String, RatFunc)>,
}

impl Case<'_> {
    /// Whether the student's value is `v`: exactly, or at the values for a number.
    fn is(&self, v: &RatFunc) -> bool {
        if self.scale.expand(&self.given) == self.scale.expand(v) {
            return true;
        }
        if !is_number(&self.given) {
            return false;
        }
        let size = self.scale.value(&self.expected).map_or(1.0, f64::abs);
        match (self.scale.value(&self.given), self.scale.value(v)) {
            (Some(g), Some(e)) => self.scale.close(g, e, size),
            _ => false,
        }
    }

    /// The value `v` shown hidden: ` (= v)` where it says more than its name.
    fn value_of(&self, v: &RatFunc) -> String {
        math(text(v))
    }
}

/// The first value detector of the registry that explains the difference.
pub(crate) fn diagnose(case: &Case) -> Option<Finding> {
    REGISTRY.iter().find_map(|(_, d)| match d {
        Detector::Value(f) => f(case),
        _ => None,
    })
}

/// The first reading of the registry that makes a value right.
pub(crate) fn read_again(reading: &Reading) -> Option<Finding> {
    REGISTRY.iter().find_map(|(_, d)| match d {
        Detector::Reading(f) => f(reading),
        _ => None,
    })
}

fn sum(shares: &[&Share]) -> RatFunc {
    shares.iter().fold(RatFunc::zero(), |s, x| s.add(&x.value))
}

/// The first letter in lower case, for a finding inside a sentence (`K11 ...` kept).
pub(crate) fn inside(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f)
            if f.is_uppercase()
                && c.clone()
                    .next()
                    .is_some_and(|n| n.is_lowercase() || n == ' ') =>
        {
            f.to_lowercase().chain(c).collect()
        }
        _ => s.to_string(),
    }
}

/// `a`, `a and b`, `a, b and c`.
pub(crate) fn and_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [a] => a.clone(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}

/// `a`, `a or b`, `a, b or c`.
pub(crate) fn or_list(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [a] => a.clone(),
        [rest @ .., last] => format!("{} or {last}", rest.join(", ")),
    }
}

/// The shares of the expected value, listed with their values (to be hidden).
fn composition(case: &Case) -> String {
    let parts: Vec<String> = case
        .shares
        .iter()
        .map(|s| format!("{} from {}", case.value_of(&s.value), s.about))
        .collect();
    hide(format!(
        " ({} = {}: {})",
        case.what,
        case.value_of(&case.expected),
        and_list(&parts)
    ))
}

/// Subsets of the shares whose absence makes the expected value the given one, smallest
/// first (at most 255 subsets of up to eight shares are tried).
fn left_out<'a>(case: &'a Case) -> Vec<Vec<&'a Share>> {
    let n = case.shares.len().min(8);
    let mut found: Vec<Vec<&Share>> = Vec::new();
    for size in 1..=n {
        for mask in 1u32..(1 << n) {
            if mask.count_ones() as usize != size {
                continue;
            }
            let subset: Vec<&Share> = (0..n)
                .filter(|k| mask & (1 << k) != 0)
                .map(|k| &case.shares[k])
                .collect();
            if case.is(&case.expected.sub(&sum(&subset))) {
                found.push(subset);
            }
        }
        if !found.is_empty() {
            return found;
        }
    }
    found
}

/// `missing_term`: the expected value less some of its contributions; without them, less
/// some of its terms.
pub(crate) fn missing_term(case: &Case) -> Option<Finding> {
    if case.expected.is_zero() {
        return None;
    }
    let found = left_out(case);
    if found.is_empty() {
        // no contribution left out whole: terms of the expected value left out (the chain
        // rule's terms of a contribution's derivative)
        let left: Vec<RatFunc> = terms_left_out(
            &case.scale.expand(&case.given),
            &case.scale.expand(&case.expected),
        )?;
        let shown: Vec<String> = left.iter().map(|t| format!("`{}`", text(t))).collect();
        return Some(Finding::new(
            Diagnosis::MissingTerm,
            format!(
                "a term is missing from {}{}",
                case.what,
                hide(format!(": you left out {}", and_list(&shown)))
            ),
        ));
    }
    let first = found.first()?;
    let named: Vec<String> = first.iter().map(|s| s.about.clone()).collect();
    let why = if found.len() > 1 && first.len() == 1 {
        let each: Vec<String> = found.iter().map(|s| s[0].about.clone()).collect();
        format!(
            "{} is missing from {}{}",
            or_list(&each),
            case.what,
            composition(case)
        )
    } else {
        format!(
            "{} {} missing from {}{}",
            and_list(&named),
            if first.len() == 1 { "is" } else { "are" },
            case.what,
            composition(case)
        )
    };
    Some(Finding::new(Diagnosis::MissingTerm, capital(&why)))
}

/// The terms of `e` (over its denominator) missing from `g`, when g's terms are some of e's.
fn terms_left_out(g: &RatFunc, e: &RatFunc) -> Option<Vec<RatFunc>> {
    if g.den() != e.den() || g.is_zero() {
        return None;
    }
    let (gt, et) = (terms(g), terms(e));
    let missing: Vec<RatFunc> = et.iter().filter(|t| !gt.contains(t)).cloned().collect();
    let extra = gt.iter().any(|t| !et.contains(t));
    (!extra && !missing.is_empty()).then_some(missing)
}

/// The terms of a rational function over its denominator.
pub(crate) fn terms(f: &RatFunc) -> Vec<RatFunc> {
    let den = RatFunc::from(f.den().clone());
    f.num()
        .terms()
        .iter()
        .filter_map(|(m, c)| RatFunc::from(Poly::term(m.clone(), c.clone())).div(&den))
        .collect()
}

/// `wrong_term`: a contribution counted twice (the only one too: a mass 2*M written 4*M),
/// one of several counted by half, or another element's in its place.
pub(crate) fn wrong_term(case: &Case) -> Option<Finding> {
    if case.shares.is_empty() {
        return None;
    }
    let g = case.scale.expand(&case.given);
    let several = case.shares.len() > 1;
    for s in &case.shares {
        let rest = case.expected.sub(&s.value);
        if let Some(r) = g.sub(&rest).div(&s.value).and_then(|r| r.as_constant()) {
            // counted twice or by half: any other multiple of one contribution is no
            // explanation (every multiple of k is one of k's when all shares are in k); the
            // only contribution by half is the 1/2 of the energy kept (`factor`)
            let how = if r == Q::int(2) {
                "is counted twice in"
            } else if r == Q::new(1.into(), 2.into()) && several {
                "is counted by half in"
            } else {
                ""
            };
            if !how.is_empty() {
                return Some(Finding::new(
                    Diagnosis::WrongTerm,
                    format!(
                        "{} {how} {}{}",
                        capital(&s.about),
                        case.what,
                        composition(case)
                    ),
                ));
            }
        }
        if !several {
            continue;
        }
        for o in &case.others {
            if o.about != s.about && case.is(&rest.add(&o.value)) {
                return Some(Finding::new(
                    Diagnosis::WrongTerm,
                    format!(
                        "{} stands where {} belongs in {}{}",
                        capital(&o.about),
                        s.about,
                        case.what,
                        composition(case)
                    ),
                ));
            }
        }
    }
    None
}

/// `sign`: the whole value negated, or one contribution (or term) with its sign flipped.
pub(crate) fn sign(case: &Case) -> Option<Finding> {
    if case.expected.is_zero() {
        return None;
    }
    if case.is(&case.expected.neg()) {
        let why = match case.shares.as_slice() {
            [] => format!("the sign of {} is wrong", case.what),
            [s] => format!(
                "the sign of {} is wrong: it comes from {} alone{}",
                case.what,
                s.about,
                composition(case)
            ),
            _ => format!(
                "every contribution to {} has the wrong sign{}",
                case.what,
                composition(case)
            ),
        };
        return Some(Finding::new(Diagnosis::Sign, why));
    }
    for s in case.shares.iter().filter(|_| case.shares.len() > 1) {
        if case.is(&case.expected.sub(&s.value.scale(&Q::int(2)))) {
            return Some(Finding::new(
                Diagnosis::Sign,
                format!(
                    "{} enters {} with the wrong sign{}",
                    capital(&s.about),
                    case.what,
                    composition(case)
                ),
            ));
        }
    }
    // one term of one contribution with its sign flipped (the -k*x2 of a spring's
    // k*(x1 - x2))
    for s in &case.shares {
        let own = case.scale.expand(&s.value);
        let ts = terms(&own);
        if ts.len() < 2 {
            continue;
        }
        for t in &ts {
            if case.is(&case.expected.sub(&t.scale(&Q::int(2)))) {
                return Some(Finding::new(
                    Diagnosis::Sign,
                    format!(
                        "a term from {} has the wrong sign in {}{}",
                        s.about,
                        case.what,
                        hide(format!(
                            ": {} where {} belongs, as {} gives {}",
                            math(text(&t.neg())),
                            math(text(t)),
                            s.about,
                            math(text(&own))
                        ))
                    ),
                ));
            }
        }
    }
    if case.shares.is_empty() {
        let (g, e) = (
            case.scale.expand(&case.given),
            case.scale.expand(&case.expected),
        );
        if g.den() == e.den() {
            let (gt, et) = (terms(&g), terms(&e));
            let missing: Vec<&RatFunc> = et.iter().filter(|t| !gt.contains(t)).collect();
            let extra: Vec<&RatFunc> = gt.iter().filter(|t| !et.contains(t)).collect();
            if let ([m], [x]) = (missing.as_slice(), extra.as_slice()) {
                if m.neg() == **x {
                    return Some(Finding::new(
                        Diagnosis::Sign,
                        format!(
                            "a term of {} has the wrong sign{}",
                            case.what,
                            hide(format!(
                                ": {} where {} belongs",
                                math(text(x)),
                                math(text(m))
                            ))
                        ),
                    ));
                }
            }
        }
    }
    None
}

/// `extra_term`: a contribution that acts elsewhere added, or terms that do not belong.
pub(crate) fn extra_term(case: &Case) -> Option<Finding> {
    let g = case.scale.expand(&case.given);
    for o in &case.others {
        // an element equal to the whole value (a mass m elsewhere, where M11 = m) does not
        // explain a doubled value: that is the factor 2 of the energy's 1/2
        if case.shares.iter().any(|s| s.about == o.about)
            || case.scale.expand(&o.value) == case.scale.expand(&case.expected)
        {
            continue;
        }
        if case.is(&case.expected.add(&o.value)) {
            let none = if case.shares.is_empty() {
                format!(": nothing acts there, so {} is 0", case.what)
            } else {
                String::new()
            };
            return Some(Finding::new(
                Diagnosis::ExtraTerm,
                format!(
                    "{} does not act on {}{none}{}",
                    capital(&o.about),
                    case.what,
                    if case.shares.is_empty() {
                        String::new()
                    } else {
                        composition(case)
                    }
                ),
            ));
        }
    }
    if case.expected.is_zero() {
        return (!g.is_zero()).then(|| {
            Finding::new(
                Diagnosis::ExtraTerm,
                format!("nothing contributes to {}: it is 0", case.what),
            )
        });
    }
    let e = case.scale.expand(&case.expected);
    if g.den() == e.den() && case.shares.is_empty() {
        let (gt, et) = (terms(&g), terms(&e));
        let extra: Vec<String> = gt
            .iter()
            .filter(|t| !et.contains(t))
            .map(|t| format!("`{}`", text(t)))
            .collect();
        if !extra.is_empty() && et.iter().all(|t| gt.contains(t)) {
            return Some(Finding::new(
                Diagnosis::ExtraTerm,
                format!("{} does not belong in {}", and_list(&extra), case.what),
            ));
        }
    }
    None
}

/// `scale`: a modal mass or stiffness of the mode at another scale — only when it is the
/// value at one of the scales a student may have used (a component 1, unit length, mass
/// normalised, twice or half the vector), never any positive ratio.
pub(crate) fn scale(case: &Case) -> Option<Finding> {
    let (how, _) = case.scales.iter().find(|(_, v)| case.is(v))?;
    Some(Finding::new(
        Diagnosis::Scale,
        format!(
            "{} depends on how the mode is scaled; yours is for the mode {how}",
            case.what
        ),
    ))
}

/// `factor`: the value times a plain number (exactly, or a whole number or half of one at
/// the values), when no contribution explains it; with the 1/2 of an energy named when the
/// factor is 2 or 1/2 and the contributions have it.
pub(crate) fn factor(case: &Case) -> Option<Finding> {
    // a modal value is right, at another scale or wrong: a factor says nothing of it
    if case.expected.is_zero() || case.given.is_zero() || !case.scales.is_empty() {
        return None;
    }
    let (g, e) = (
        case.scale.expand(&case.given),
        case.scale.expand(&case.expected),
    );
    let r = match g.div(&e).and_then(|r| r.as_constant()) {
        Some(r) => r,
        None if is_number(&g) => simple_ratio(case.scale.value(&g)? / case.scale.value(&e)?)?,
        None => return None,
    };
    if r == Q::int(1) || r == Q::int(-1) || r.is_zero() {
        return None;
    }
    let shown = text(&RatFunc::constant(r.clone()));
    let half = r == Q::int(2) || r == Q::new(1.into(), 2.into());
    let hint = if half && !case.shares.is_empty() && case.shares.iter().all(|s| s.half) {
        " A factor 2 usually comes from the 1/2 of the energy, which the second derivative cancels: it is neither kept nor doubled."
    } else {
        ""
    };
    Some(Finding::new(
        Diagnosis::Factor,
        format!(
            "{} is out by a factor of {shown}{}.{hint}",
            case.what,
            if case.shares.is_empty() {
                String::new()
            } else {
                composition(case)
            }
        ),
    ))
}

/// A ratio a slip gives (2, 1/2, 4, -3, 1/4 ...: a whole number up to 12 or its inverse,
/// or a half of one) recognised in a number; any ratio of two numbers is a fraction, so
/// only these say something about a numeric answer.
pub(crate) fn simple_ratio(r: f64) -> Option<Q> {
    if !r.is_finite() || r == 0.0 {
        return None;
    }
    let near = |x: f64| (x - x.round()).abs() <= 1e-3 * x.abs().max(1.0);
    let whole = |x: f64| near(x) && (1.0..=12.0).contains(&x.round().abs());
    if whole(r) {
        return Some(Q::int(r.round() as i64));
    }
    if whole(1.0 / r) {
        return Some(Q::new(1.into(), ((1.0 / r).round() as i64).into()));
    }
    if whole(2.0 * r) {
        return Some(Q::new(((2.0 * r).round() as i64).into(), 2.into()));
    }
    None
}

fn capital(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().chain(c).collect(),
        None => String::new(),
    }
}

/// What a value read another way is.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Quantity {
    /// A frequency: rad/s, Hz or rpm; the targets are eigenvalues lambda = omega^2.
    Frequency,
    /// An eigenvalue lambda = omega^2.
    Eigenvalue,
    /// Anything else in SI units (a displacement, a damping ratio): targets as they are.
    Plain,
}

/// A target value: exactly, and in numbers.
#[derive(Clone, Debug, Default)]
pub(crate) struct Target {
    /// Exactly (an eigenvalue for a frequency), where known.
    pub(crate) exact: Option<RatFunc>,
    /// In numbers (likewise), where known.
    pub(crate) number: Option<f64>,
}

/// A value the student gave, to read another way.
pub(crate) struct Reading<'a> {
    /// The parameter values and the tolerance.
    pub(crate) scale: &'a Scale,
    /// As typed.
    pub(crate) text: &'a str,
    /// The value without its unit, as written.
    pub(crate) raw: RatFunc,
    /// The factor to SI of the unit it was written in (2 pi for Hz, 1 for rad/s).
    pub(crate) unit: RatFunc,
    /// The unit as written (empty for none).
    pub(crate) unit_text: &'a str,
    /// What it is.
    pub(crate) quantity: Quantity,
    /// What it should be one of.
    pub(crate) targets: &'a [Target],
    /// Other values it may be by a known slip: undamped frequencies for damped ones
    /// (`undamped_frequency`), other iterations' estimates (`iteration_count`).
    pub(crate) slips: &'a [(Diagnosis, Vec<Target>)],
    /// The size of the values, for comparing a zero.
    pub(crate) size: f64,
}

impl Reading<'_> {
    /// The target `v` (in SI) is, when any.
    fn fits(&self, v: &RatFunc, quantity: Quantity, targets: &[Target]) -> Option<usize> {
        let sc = self.scale;
        targets.iter().position(|t| match quantity {
            Quantity::Frequency => {
                if sc.at_point(v).is_some_and(|x| x < 0.0) {
                    return false;
                }
                let square = v.mul(v);
                if let Some(l) = &t.exact {
                    if sc.expand(&square) == sc.expand(l) {
                        return true;
                    }
                }
                is_number(v)
                    && matches!((sc.value(v), t.number), (Some(g), Some(l)) if sc.close(g, l.max(0.0).sqrt(), self.size.sqrt()))
            }
            _ => {
                if let Some(e) = &t.exact {
                    if sc.expand(v) == sc.expand(e) {
                        return true;
                    }
                }
                is_number(v)
                    && matches!((sc.value(v), t.number), (Some(g), Some(e)) if sc.close(g, e, self.size))
            }
        })
    }

    fn found(&self, code: Diagnosis, target: usize, why: String) -> Finding {
        Finding {
            code,
            why,
            target: Some(target),
        }
    }
}

/// `hz_for_rad`: a frequency right once its unit is read as the other of rad/s and Hz.
pub(crate) fn hz_for_rad(r: &Reading) -> Option<Finding> {
    if r.quantity != Quantity::Frequency {
        return None;
    }
    let two_pi = RatFunc::var(mdof_algebra::Var::symbol("pi")).scale(&Q::int(2));
    let labelled_hz = r.unit == two_pi;
    let other = if labelled_hz {
        RatFunc::one()
    } else if r.unit.is_one() {
        two_pi
    } else {
        return None;
    };
    let k = r.fits(&r.raw.mul(&other), Quantity::Frequency, r.targets)?;
    let why = if labelled_hz {
        format!(
            "`{}` is the value in rad/s labelled Hz: f = omega/(2*pi)",
            r.text
        )
    } else {
        format!(
            "`{}` is the value in Hz given as rad/s: omega = 2*pi*f, and a value without a unit is read as rad/s (write `{} Hz`)",
            r.text,
            r.text.trim()
        )
    };
    Some(r.found(Diagnosis::HzForRad, k, why))
}

/// `omega_squared_for_omega`: omega^2 given as a frequency, or omega as an eigenvalue.
pub(crate) fn omega_squared_for_omega(r: &Reading) -> Option<Finding> {
    let v = r.raw.mul(&r.unit);
    match r.quantity {
        Quantity::Frequency => {
            let k = r.fits(&v, Quantity::Eigenvalue, r.targets)?;
            Some(r.found(
                Diagnosis::OmegaSquaredForOmega,
                k,
                format!(
                    "`{}` is omega^2, the eigenvalue lambda of det(K - lambda M) = 0: the natural frequency is its square root",
                    r.text
                ),
            ))
        }
        Quantity::Eigenvalue => {
            let k = r.fits(&v, Quantity::Frequency, r.targets)?;
            Some(r.found(
                Diagnosis::OmegaSquaredForOmega,
                k,
                format!(
                    "`{}` is the natural frequency omega; the eigenvalue is lambda = omega^2",
                    r.text
                ),
            ))
        }
        Quantity::Plain => None,
    }
}

/// `unit`: right in another unit than the one written — a factor 1000 (mm for m), 100 (a
/// percentage written without %), 10^6.
pub(crate) fn unit(r: &Reading) -> Option<Finding> {
    if r.quantity != Quantity::Plain {
        return None;
    }
    let v = r.raw.mul(&r.unit);
    for (k, what) in [
        (1000i64, "a factor 1000 (mm for m, or kN for N)"),
        (100, "a factor 100 (a percentage without %)"),
        (1_000_000, "a factor 10^6"),
    ] {
        for scaled in [v.scale(&Q::new(1.into(), k.into())), v.scale(&Q::int(k))] {
            if let Some(t) = r.fits(&scaled, Quantity::Plain, r.targets) {
                let written = if r.unit_text.is_empty() {
                    "in SI units (no unit written)".to_string()
                } else {
                    format!("in {}", r.unit_text)
                };
                return Some(r.found(
                    Diagnosis::Unit,
                    t,
                    format!("`{}` is right but for {what}: it is read {written}", r.text),
                ));
            }
        }
    }
    None
}

fn slip(r: &Reading, code: Diagnosis, why: &str) -> Option<Finding> {
    let v = r.raw.mul(&r.unit);
    r.slips
        .iter()
        .filter(|(c, _)| *c == code)
        .find_map(|(_, targets)| r.fits(&v, r.quantity, targets))
        .map(|k| r.found(code, k, format!("`{}` {why}", r.text)))
}

/// `undamped_frequency`: an undamped natural frequency given for a damped one.
pub(crate) fn undamped_frequency(r: &Reading) -> Option<Finding> {
    slip(
        r,
        Diagnosis::UndampedFrequency,
        "is an undamped natural frequency omega; the damped one is omega*sqrt(1 - zeta^2)",
    )
}

/// `iteration_count`: matrix iteration stopped after another number of iterations.
pub(crate) fn iteration_count(r: &Reading) -> Option<Finding> {
    slip(
        r,
        Diagnosis::IterationCount,
        "is the estimate after another number of iterations than the question asks",
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    fn rf(s: &str) -> RatFunc {
        s.parse().expect("an expression")
    }

    fn units() -> Scale {
        Scale {
            derived: HashMap::new(),
            numeric: HashMap::new(),
            tolerance: 0.005,
        }
    }

    fn share(about: &str, v: &str) -> Share {
        Share {
            about: about.into(),
            value: rf(v),
            half: true,
        }
    }

    fn case<'a>(s: &'a Scale, given: &str, expected: &str, shares: Vec<Share>) -> Case<'a> {
        Case {
            scale: s,
            given: rf(given),
            expected: rf(expected),
            what: "K11".into(),
            shares,
            others: vec![share("the spring k3 between x2 and the ground", "k3")],
            scales: Vec::new(),
        }
    }

    fn wall_and_coupling() -> Vec<Share> {
        vec![
            share("the spring k between the ground and x1", "k"),
            share("the spring 2*k between x1 and x2", "2*k"),
        ]
    }

    #[test]
    fn every_diagnosis_is_registered_once() {
        let mut seen = std::collections::HashSet::new();
        for (d, _) in REGISTRY {
            assert!(seen.insert(*d), "{d:?} twice");
        }
        let json = schemars::schema_for!(Diagnosis);
        let listed = serde_json::to_value(&json).unwrap().to_string();
        for (d, _) in REGISTRY {
            assert!(listed.contains(d.code()), "{d:?} not in the schema");
            assert_eq!(serde_json::to_value(d).unwrap(), d.code());
        }
        assert_eq!(seen.len(), 28);
    }

    #[test]
    fn a_spring_left_out_is_named() {
        let s = units();
        let f = missing_term(&case(&s, "2*k", "3*k", wall_and_coupling())).unwrap();
        assert_eq!(f.code, Diagnosis::MissingTerm);
        assert!(
            f.why
                .starts_with("The spring k between the ground and x1 is missing from K11"),
            "{}",
            f.why
        );
        // two equal springs: either may be the one left out
        let equal = vec![
            share("the spring k between x1 and x2", "k"),
            share("the spring k between x2 and x3", "k"),
        ];
        let f = missing_term(&case(&s, "k", "2*k", equal)).unwrap();
        assert!(f.why.starts_with("The spring k between x1 and x2 or the spring k between x2 and x3 is missing from K11"), "{}", f.why);
        // without contributions: the terms of the expected value
        let f = missing_term(&case(&s, "k2", "k1 + k2", vec![])).unwrap();
        assert!(f.why.contains("`k1`"), "{}", f.why);
    }

    #[test]
    fn a_contribution_changed_is_a_wrong_term() {
        let s = units();
        // the coupling 2k taken as 4k
        let f = wrong_term(&case(&s, "5*k", "3*k", wall_and_coupling())).unwrap();
        assert_eq!(f.code, Diagnosis::WrongTerm);
        assert!(
            f.why
                .starts_with("The spring 2*k between x1 and x2 is counted twice in K11"),
            "{}",
            f.why
        );
        // the only contribution counted twice: named, not a factor of the energy's 1/2
        let mass = vec![share("the mass 2*M moving with x1", "2*M")];
        let f = diagnose(&case(&s, "4*M", "2*M", mass.clone())).unwrap();
        assert_eq!(f.code, Diagnosis::WrongTerm);
        assert!(
            f.why
                .starts_with("The mass 2*M moving with x1 is counted twice in K11"),
            "{}",
            f.why
        );
        // the only contribution by half is the energy's 1/2 kept
        assert_eq!(
            diagnose(&case(&s, "M", "2*M", mass)).unwrap().code,
            Diagnosis::Factor
        );
        // another element in its place
        let f = wrong_term(&case(&s, "k3 + 2*k", "3*k", wall_and_coupling())).unwrap();
        assert!(
            f.why
                .contains("stands where the spring k between the ground and x1 belongs"),
            "{}",
            f.why
        );
        assert!(wrong_term(&case(&s, "2*k", "2*k", vec![share("a", "2*k")])).is_none());
    }

    #[test]
    fn a_sign_is_explained_by_the_real_terms() {
        let s = units();
        let arms = vec![
            share("the spring k1 (stretched by y - a*theta)", "-a*k1"),
            share("the spring k2 (stretched by y + b*theta)", "b*k2"),
        ];
        let f = sign(&case(&s, "a*k1 - b*k2", "b*k2 - a*k1", arms.clone())).unwrap();
        assert_eq!(f.code, Diagnosis::Sign);
        assert!(f.why.contains("every contribution"), "{}", f.why);
        assert!(
            f.why.contains("the spring k1 (stretched by y - a*theta)"),
            "{}",
            f.why
        );
        let f = sign(&case(&s, "a*k1 + b*k2", "b*k2 - a*k1", arms)).unwrap();
        assert!(
            f.why.starts_with(
                "The spring k1 (stretched by y - a*theta) enters K11 with the wrong sign"
            ),
            "{}",
            f.why
        );
        assert!(sign(&case(&s, "-k", "k", vec![])).is_some());
    }

    #[test]
    fn an_element_that_acts_elsewhere_is_an_extra_term() {
        let s = units();
        let f = extra_term(&case(&s, "3*k + k3", "3*k", wall_and_coupling())).unwrap();
        assert_eq!(f.code, Diagnosis::ExtraTerm);
        assert!(
            f.why
                .starts_with("The spring k3 between x2 and the ground does not act on K11"),
            "{}",
            f.why
        );
        assert!(extra_term(&case(&s, "k", "0", vec![])).is_some());
    }

    #[test]
    fn factor_only_when_no_contribution_explains_it() {
        let s = units();
        // a factor 2 on both springs: no single contribution explains it
        let c = case(&s, "6*k", "3*k", wall_and_coupling());
        assert!(missing_term(&c).is_none() && wrong_term(&c).is_none() && sign(&c).is_none());
        let f = diagnose(&c).unwrap();
        assert_eq!(f.code, Diagnosis::Factor);
        assert!(f.why.contains("1/2 of the energy"), "{}", f.why);
        // the wall spring left out is not a factor of 2/3
        assert_eq!(
            diagnose(&case(&s, "2*k", "3*k", wall_and_coupling()))
                .unwrap()
                .code,
            Diagnosis::MissingTerm
        );
        assert_eq!(simple_ratio(0.5), Some(Q::new(1.into(), 2.into())));
        assert_eq!(simple_ratio(0.6666), None);
    }

    #[test]
    fn a_modal_mass_at_another_scale() {
        let s = units();
        let mut c = case(&s, "20*M", "5*M", vec![]);
        c.scales = vec![("doubled".into(), rf("20*M"))];
        let f = scale(&c).unwrap();
        assert_eq!(f.code, Diagnosis::Scale);
        assert!(f.why.ends_with("for the mode doubled"), "{}", f.why);
        // another ratio is no scale a student used
        c.given = rf("15*M");
        assert!(scale(&c).is_none() && diagnose(&c).is_none());
        c.scales.clear();
        c.given = rf("20*M");
        assert!(scale(&c).is_none());
    }

    fn reading<'a>(
        s: &'a Scale,
        raw: &str,
        unit: RatFunc,
        quantity: Quantity,
        targets: &'a [Target],
    ) -> Reading<'a> {
        Reading {
            scale: s,
            text: "x",
            raw: rf(raw),
            unit,
            unit_text: "",
            quantity,
            targets,
            slips: &[],
            size: 100.0,
        }
    }

    #[test]
    fn values_read_in_another_unit() {
        let s = units();
        let targets = [Target {
            exact: None,
            number: Some(100.0),
        }];
        let two_pi = RatFunc::var(mdof_algebra::Var::symbol("pi")).scale(&Q::int(2));
        // 10 rad/s labelled Hz; 1.592 Hz given as rad/s
        let f = hz_for_rad(&reading(&s, "10", two_pi, Quantity::Frequency, &targets)).unwrap();
        assert_eq!((f.code, f.target), (Diagnosis::HzForRad, Some(0)));
        assert!(hz_for_rad(&reading(
            &s,
            "1.5915",
            RatFunc::one(),
            Quantity::Frequency,
            &targets
        ))
        .is_some());
        // 100 (omega^2) given as a frequency; 10 (omega) as an eigenvalue
        assert!(omega_squared_for_omega(&reading(
            &s,
            "100",
            RatFunc::one(),
            Quantity::Frequency,
            &targets
        ))
        .is_some());
        assert!(omega_squared_for_omega(&reading(
            &s,
            "10",
            RatFunc::one(),
            Quantity::Eigenvalue,
            &targets
        ))
        .is_some());
        // 0.1 m given as 100 (mm without its unit)
        let plain = [Target {
            exact: Some(rf("1/10")),
            number: Some(0.1),
        }];
        assert!(unit(&reading(&s, "100", RatFunc::one(), Quantity::Plain, &plain)).is_some());
    }

    #[test]
    fn slips_read_against_their_own_targets() {
        let s = units();
        let targets = [Target {
            exact: None,
            number: Some(100.0),
        }];
        let slips = [
            (
                Diagnosis::UndampedFrequency,
                vec![Target {
                    exact: None,
                    number: Some(121.0),
                }],
            ),
            (
                Diagnosis::IterationCount,
                vec![Target {
                    exact: None,
                    number: Some(144.0),
                }],
            ),
        ];
        let mut r = reading(&s, "11", RatFunc::one(), Quantity::Frequency, &targets);
        r.slips = &slips;
        assert_eq!(
            undamped_frequency(&r).map(|f| f.code),
            Some(Diagnosis::UndampedFrequency)
        );
        assert!(iteration_count(&r).is_none());
        r.raw = rf("12");
        assert_eq!(
            read_again(&r).map(|f| f.code),
            Some(Diagnosis::IterationCount)
        );
    }
}
