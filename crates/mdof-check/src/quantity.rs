//! A value as a student writes it: a label before it (`omega1 = `, `lambda2 = `) read past,
//! a unit after it (`18.70 Hz`, `-0.625 mm`, `5 %`) split off and turned into its factor to
//! SI units; for a frequency, a value in s^-2 or labelled `lambda` or `omega^2` is an
//! eigenvalue.

use mdof_algebra::poly::Q;
use mdof_algebra::{RatFunc, Var};

/// What kind of value a part holds.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// A frequency: rad/s (the default), Hz, rpm; or omega^2 in s^-2.
    Frequency,
    /// A length or an angle: m or rad (the default), mm, cm, um, mrad, deg.
    Displacement,
    /// A ratio: a plain number, or a percentage.
    Ratio,
    /// A (modal) mass: kg, or kg*m^2 for a rotation.
    Mass,
    /// A (modal) stiffness: N/m, kN/m, MN/m, N/mm, or N*m/rad for a rotation.
    Stiffness,
    /// A value without units.
    Plain,
}

/// A unit: as written, its factor to SI, and whether it makes a frequency an omega^2.
#[derive(Clone, Debug)]
pub(crate) struct Unit {
    /// As written (empty for none).
    pub(crate) text: String,
    /// The factor to SI units (2 pi for Hz).
    pub(crate) factor: RatFunc,
    /// omega^2, not omega (s^-2, or a label lambda or omega^2).
    pub(crate) squared: bool,
}

impl Unit {
    fn none() -> Unit {
        Unit {
            text: String::new(),
            factor: RatFunc::one(),
            squared: false,
        }
    }
}

fn pi() -> RatFunc {
    RatFunc::var(Var::symbol("pi"))
}

fn q(n: i64, d: i64) -> RatFunc {
    RatFunc::constant(Q::new(n.into(), d.into()))
}

/// The units of a kind, longest first so that `mrad` is not read as `rad`.
fn units(kind: Kind) -> Vec<(&'static str, RatFunc, bool)> {
    let two_pi = pi().scale(&Q::int(2));
    match kind {
        Kind::Frequency => vec![
            ("rad^2/s^2", RatFunc::one(), true),
            ("rev/min", two_pi.mul(&q(1, 60)), false),
            ("rad/s", RatFunc::one(), false),
            ("1/s^2", RatFunc::one(), true),
            ("s^-2", RatFunc::one(), true),
            ("rpm", two_pi.mul(&q(1, 60)), false),
            ("1/s", RatFunc::one(), false),
            ("Hz", two_pi.clone(), false),
            ("hz", two_pi, false),
        ],
        Kind::Displacement => vec![
            ("mrad", q(1, 1000), false),
            ("deg", pi().mul(&q(1, 180)), false),
            ("rad", RatFunc::one(), false),
            ("mm", q(1, 1000), false),
            ("cm", q(1, 100), false),
            ("um", q(1, 1_000_000), false),
            ("µm", q(1, 1_000_000), false),
            ("m", RatFunc::one(), false),
        ],
        Kind::Ratio => vec![("%", q(1, 100), false)],
        Kind::Mass => vec![
            ("kg*m^2", RatFunc::one(), false),
            ("kg m^2", RatFunc::one(), false),
            ("kgm^2", RatFunc::one(), false),
            ("kg", RatFunc::one(), false),
        ],
        Kind::Stiffness => vec![
            ("kN*m/rad", q(1000, 1), false),
            ("N*m/rad", RatFunc::one(), false),
            ("Nm/rad", RatFunc::one(), false),
            ("kN/m", q(1000, 1), false),
            ("MN/m", q(1_000_000, 1), false),
            ("N/mm", q(1000, 1), false),
            ("N/m", RatFunc::one(), false),
        ],
        Kind::Plain => Vec::new(),
    }
}

/// A value split into its body (where it starts in the text) and its unit.
pub(crate) struct Split<'a> {
    /// The expression to read.
    pub(crate) body: &'a str,
    /// Where the body starts in the text.
    pub(crate) offset: usize,
    /// The unit, or none.
    pub(crate) unit: Unit,
}

/// A value's body and unit: a label `name = ` read past, a unit after the value split off.
pub(crate) fn split(text: &str, kind: Kind) -> Split<'_> {
    let mut unit = Unit::none();
    let mut body = text.trim_end();
    for (suffix, factor, squared) in units(kind) {
        if let Some(v) = body.strip_suffix(suffix) {
            let joined = v.ends_with(|c: char| c.is_whitespace() || c.is_ascii_digit() || c == ')');
            if joined && !v.trim().is_empty() {
                body = v;
                unit = Unit {
                    text: suffix.to_string(),
                    factor,
                    squared,
                };
                break;
            }
        }
    }
    // a label before the value (`omega1 = sqrt(k/m)`, `lambda2 = 3*k/m`)
    let (body, offset) = match body.rfind('=') {
        Some(i) => {
            let label = body[..i].trim();
            if kind == Kind::Frequency && (label.starts_with("lambda") || label.contains("^2")) {
                unit.squared = true;
            }
            (&body[i + 1..], i + 1)
        }
        None => (body, 0),
    };
    Split { body, offset, unit }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_and_labels_are_split_off() {
        let s = split("18.70 Hz", Kind::Frequency);
        assert_eq!((s.body.trim(), s.unit.text.as_str()), ("18.70", "Hz"));
        let s = split("omega1^2 = 3701", Kind::Frequency);
        assert!(s.unit.squared);
        assert_eq!(s.body.trim(), "3701");
        let s = split("-0.625 mm", Kind::Displacement);
        assert_eq!(
            (s.body.trim(), s.unit.factor.to_string()),
            ("-0.625", "1/1000".into())
        );
        let s = split("2 mrad", Kind::Displacement);
        assert_eq!(s.unit.text, "mrad");
        let s = split("5 %", Kind::Ratio);
        assert_eq!(s.unit.factor.to_string(), "1/100");
        // a symbol ending in a unit's letters is not a unit
        let s = split("sqrt(k/m)", Kind::Displacement);
        assert_eq!(s.body, "sqrt(k/m)");
        assert_eq!(split("3*km", Kind::Displacement).unit.text, "");
        let s = split("32.2 kg", Kind::Mass);
        assert_eq!((s.body.trim(), s.unit.text.as_str()), ("32.2", "kg"));
        let s = split("1.41e5 kN/m", Kind::Stiffness);
        assert_eq!(s.unit.factor.to_string(), "1000");
        assert_eq!(split("3*m", Kind::Mass).unit.text, "");
    }
}
