//! How an expected value is shown to a student: where the student wrote numbers and the
//! value has one, in numbers at the digits of the answer (a mode max-normalised, a
//! frequency in the unit used); else its exact form when it is short, its value when it
//! is long, or its name; never over 240 characters. Equations in the lecturer's order:
//! inertia, damping and stiffness terms of the coordinates in order, collected.

use super::compare::{is_number, text, Scale};
use super::solution::Solution;
use mdof_algebra::RatFunc;
use mdof_input::schema::Coordinate;
use mdof_model::mechanics::equations;

/// The longest expected value shown.
pub(crate) const LONGEST: usize = 240;
/// An exact form longer than this is shown by its value where it has one.
pub(crate) const SHORT: usize = 60;

/// Significant figures of the decimals in a text (4 when it has none), from 3 to 10.
pub(crate) fn digits(text: &str) -> usize {
    let mut best = 0usize;
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let starts = bytes[i].is_ascii_digit()
            && (i == 0 || (!bytes[i - 1].is_ascii_alphanumeric() && bytes[i - 1] != b'_'));
        let decimal = bytes[i] == b'.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit);
        if !(starts || decimal) {
            i += 1;
            continue;
        }
        let begin = i;
        while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.') {
            i += 1;
        }
        let token = &text[begin..i];
        if token.contains('.') {
            let significant: String = token.chars().filter(char::is_ascii_digit).collect();
            let significant = significant.trim_start_matches('0');
            best = best.max(significant.len());
        }
    }
    if best == 0 {
        4
    } else {
        best.clamp(3, 10)
    }
}

/// A number to `digits` significant figures, trailing zeros dropped.
pub(crate) fn number_at(x: f64, digits: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return "0".into();
    }
    let digits = digits.max(1) as i32;
    let magnitude = x.abs().log10().floor() as i32;
    if !(-4..6).contains(&magnitude) {
        let s = format!("{:.*e}", (digits - 1).max(0) as usize, x);
        return match s.split_once('e') {
            Some((m, e)) if m.contains('.') => {
                format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
            }
            _ => s,
        };
    }
    let decimals = (digits - 1 - magnitude).max(0) as usize;
    let s = format!("{:.*}", decimals, x);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Whether a student's text is a number (no parameter in it).
pub(crate) fn numeric(given: Option<&RatFunc>) -> bool {
    given.is_some_and(is_number)
}

/// Whether an exact form reads at a glance: no surd, no number of more than three digits,
/// no denominator over 12 (`4*M`, `5*k/(2*M)`; not `401*m/200`).
pub(crate) fn plain(t: &str) -> bool {
    let runs: Vec<&str> = t.split(|ch: char| !ch.is_ascii_digit()).collect();
    let over = t.split('/').skip(1).any(|d| {
        let n: String = d.chars().take_while(char::is_ascii_digit).collect();
        n.parse::<u64>().is_ok_and(|n| n > 12)
    });
    !t.contains("sqrt") && runs.iter().all(|r| r.len() <= 3) && !over
}

/// A form no longer than 240 characters: cut with its length said.
pub(crate) fn bounded(s: String) -> String {
    if s.chars().count() <= LONGEST {
        return s;
    }
    let cut: String = s.chars().take(LONGEST - 40).collect();
    format!("{cut}... ({} characters)", s.chars().count())
}

/// An exact value as the student compares it with theirs: in numbers at the digits of
/// `given_text` when the student wrote a number and the value has one; its exact form when
/// that is short; else its value (4 figures); else `name`.
pub(crate) fn value(
    scale: &Scale,
    e: &RatFunc,
    given_text: &str,
    numeric_given: bool,
    name: &str,
) -> String {
    let at = scale.value(e);
    if let (true, Some(v)) = (numeric_given || is_number(e), at) {
        if numeric_given || text(e).len() > SHORT {
            return number_at(v, digits(given_text));
        }
    }
    let exact = text(e);
    if exact.len() <= SHORT {
        return exact;
    }
    match at {
        Some(v) => number_at(v, 4),
        None => bounded(name.to_string()),
    }
}

/// An expected value shown against the student's `given` (read from `given_text`): as
/// [`value`], but for a value written as a decimal times symbols (`3.217*m`, read at the
/// values) in the same form, its decimal at the student's digits (`3.217*m`, not `32.17`).
pub(crate) fn value_like(
    scale: &Scale,
    e: &RatFunc,
    (given, given_text): (&RatFunc, &str),
    name: &str,
) -> String {
    let numeric = numeric(Some(given));
    let like = numeric.then(|| decimal_times(given_text)).flatten();
    if let (Some((lead, rest)), Some(g), Some(x)) = (like, scale.value(given), scale.value(e)) {
        if g != 0.0 {
            return format!("{}*{rest}", number_at(lead * x / g, digits(given_text)));
        }
    }
    value(scale, e, given_text, numeric, name)
}

/// A text `decimal*rest` with no other number with decimals: the decimal and the rest.
fn decimal_times(text: &str) -> Option<(f64, &str)> {
    let (lead, rest) = text.trim().split_once('*')?;
    let lead: f64 = lead.trim().parse().ok()?;
    let rest = rest.trim();
    let plain = !rest.is_empty()
        && !rest.contains('.')
        && rest.starts_with(|c: char| c.is_alphabetic() || c == '(');
    plain.then_some((lead, rest))
}

/// A vector of numbers, largest magnitude 1 with the sign of the student's largest
/// component, at `digits`: `(1.781, 1)`.
pub(crate) fn tuple(e: &[f64], like: &[f64], digits: usize) -> String {
    // the first of the largest magnitude
    let big = |v: &[f64]| {
        (0..v.len()).fold(0, |best, k| {
            if v[k].abs() > v[best].abs() * (1.0 + 1e-12) {
                k
            } else {
                best
            }
        })
    };
    let k = big(e);
    let mut f = e
        .get(k)
        .copied()
        .filter(|x| *x != 0.0)
        .map_or(1.0, |x| 1.0 / x);
    if like
        .get(big(like))
        .zip(e.get(big(like)))
        .is_some_and(|(g, x)| g * x * f < 0.0)
    {
        f = -f;
    }
    let parts: Vec<String> = e.iter().map(|x| number_at(x * f, digits)).collect();
    format!("({})", parts.join(", "))
}

/// Equation i of M x'' + C x' + K x = f as a lecturer writes it, as the worked solution
/// writes it (`mdof_model::mechanics::equations`): the inertia, damping and stiffness
/// terms of the coordinates in order, each coefficient collected
/// (`m1*x1'' + (k1 + k2)*x1 - k2*x2 = f1`).
pub(crate) fn equation(s: &Solution, coordinates: &[Coordinate], i: usize) -> String {
    let names: Vec<String> = coordinates.iter().map(|q| q.name.clone()).collect();
    let force = s.forces.get(i).cloned().unwrap_or_else(RatFunc::zero);
    let matrices = [&s.mass, &s.damping, &s.stiffness];
    bounded(equations::equation_of_motion(matrices, &force, &names, i).text())
}

/// An expression in the coordinates (a step of Lagrange's equation) as the worked
/// solution writes it: in the lecturer's order, collected.
pub(crate) fn written(f: &RatFunc, coordinates: &[Coordinate]) -> String {
    let names: Vec<String> = coordinates.iter().map(|q| q.name.clone()).collect();
    bounded(equations::written_text(f, &names))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_forms_read_at_a_glance() {
        for t in ["4*M", "5*k/(2*M)", "(1, -4, 1)", "3*k/m"] {
            assert!(plain(t), "{t}");
        }
        for t in ["401*m/200", "(1, (1 - sqrt(17))/4, 1)", "4125701*m/781250"] {
            assert!(!plain(t), "{t}");
        }
    }

    #[test]
    fn digits_are_the_students() {
        assert_eq!(digits("0.7071 Hz"), 4);
        assert_eq!(digits("[1, 0.1, -1]"), 3);
        assert_eq!(digits("-0.625 mm"), 3);
        assert_eq!(digits("60.8412 rad/s"), 6);
        assert_eq!(digits("sqrt(k/m)"), 4);
        assert_eq!(digits("x1"), 4);
        assert_eq!(number_at(1.78077640640, 4), "1.781");
        assert_eq!(number_at(0.112539539, 4), "0.1125");
        assert_eq!(number_at(-0.000625, 3), "-0.000625");
        assert_eq!(number_at(0.0000625, 3), "6.25e-5");
        assert_eq!(number_at(1500.0, 4), "1500");
    }

    #[test]
    fn a_decimal_times_symbols_is_split() {
        assert_eq!(decimal_times("3.217*m"), Some((3.217, "m")));
        assert_eq!(decimal_times("-0.4384*k/m"), Some((-0.4384, "k/m")));
        assert_eq!(decimal_times("0.5*k + 0.2*m"), None);
        assert_eq!(decimal_times("2*m"), Some((2.0, "m")));
        assert_eq!(decimal_times("32.2 kg"), None);
    }

    #[test]
    fn a_mode_is_shown_max_normalised_with_the_students_sign() {
        assert_eq!(tuple(&[0.5615, 1.0], &[1.0, 1.8], 4), "(0.5615, 1)");
        assert_eq!(
            tuple(&[-0.7808, -1.0, -0.7808], &[0.7808, 1.0, 0.7808], 4),
            "(0.7808, 1, 0.7808)"
        );
        assert_eq!(tuple(&[2.0, 0.0, -2.0], &[-1.0, 0.1, 1.0], 3), "(-1, 0, 1)");
    }

    #[test]
    fn a_long_form_is_bounded() {
        let s = "x".repeat(400);
        let b = bounded(s);
        assert!(
            b.chars().count() <= LONGEST && b.ends_with("(400 characters)"),
            "{b}"
        );
    }
}
