//! Quantities with units, converted exactly to SI: `"1 kN/m"` is 1000, `"40 mm"` is 1/25,
//! `"1800 rpm"` is 60*pi (rad/s). A factor that needs pi keeps pi symbolic.

use mdof_algebra::poly::Q;
use mdof_algebra::RatFunc;

/// Exponents of kilogram, metre, second and angle.
pub type Dims = [i32; 4];

/// A unit: its SI value and its dimension.
#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    /// The SI value of one of this unit (may contain pi).
    pub(crate) factor: RatFunc,
    /// Its dimension, as exponents of kg, m, s and rad.
    pub dims: Dims,
}

/// A unit that cannot be read, with where in its text.
#[derive(Debug, PartialEq)]
pub struct UnitError {
    /// Byte range within the unit text.
    pub(crate) span: std::ops::Range<usize>,
    /// What is wrong with it.
    pub(crate) message: String,
}

fn pi() -> RatFunc {
    RatFunc::symbol("pi")
}

fn q(n: i64, d: i64) -> RatFunc {
    RatFunc::constant(Q::new(n.into(), d.into()))
}

/// Units with no prefix allowed, and the base units that take k, M, G, m, c, u, n prefixes.
fn base_unit(name: &str) -> Option<(RatFunc, Dims, bool)> {
    let one = RatFunc::one();
    Some(match name {
        "g" => (q(1, 1000), [1, 0, 0, 0], true),
        "m" => (one, [0, 1, 0, 0], true),
        "s" => (one, [0, 0, 1, 0], true),
        "N" => (one, [1, 1, -2, 0], true),
        "Pa" => (one, [1, -1, -2, 0], true),
        "J" => (one, [1, 2, -2, 0], true),
        "W" => (one, [1, 2, -3, 0], true),
        "Hz" => (pi().scale(&Q::from_integer(2.into())), [0, 0, -1, 1], true),
        "rad" => (one, [0, 0, 0, 1], false),
        "deg" => (
            pi().scale(&Q::new(1.into(), 180.into())),
            [0, 0, 0, 1],
            false,
        ),
        "rev" => (pi().scale(&Q::from_integer(2.into())), [0, 0, 0, 1], false),
        "rpm" => (
            pi().scale(&Q::new(1.into(), 30.into())),
            [0, 0, -1, 1],
            false,
        ),
        "min" => (RatFunc::int(60), [0, 0, 1, 0], false),
        "h" => (RatFunc::int(3600), [0, 0, 1, 0], false),
        "t" => (RatFunc::int(1000), [1, 0, 0, 0], false),
        "l" | "L" => (q(1, 1000), [0, 3, 0, 0], false),
        "bar" => (RatFunc::int(100_000), [1, -1, -2, 0], false),
        _ => return None,
    })
}

fn prefix(c: &str) -> Option<RatFunc> {
    Some(match c {
        "G" => RatFunc::int(1_000_000_000),
        "M" => RatFunc::int(1_000_000),
        "k" => RatFunc::int(1000),
        "c" => q(1, 100),
        "m" => q(1, 1000),
        "u" | "µ" | "μ" => q(1, 1_000_000),
        "n" => q(1, 1_000_000_000),
        _ => return None,
    })
}

/// One unit symbol, possibly prefixed (`kN`, `mm`, `GPa`, `kg`).
fn unit_symbol(name: &str) -> Option<Unit> {
    if let Some((factor, dims, _)) = base_unit(name) {
        return Some(Unit { factor, dims });
    }
    let first = name.chars().next()?;
    let (p, rest) = name.split_at(first.len_utf8());
    let (base, dims, prefixable) = base_unit(rest)?;
    if !prefixable {
        return None;
    }
    Some(Unit {
        factor: prefix(p)?.mul(&base),
        dims,
    })
}

/// Whether a unit is written `1/...` (`1/s`): the byte offset after the `1`.
fn reciprocal(text: &str) -> Option<usize> {
    let start = text.len() - text.trim_start().len();
    let rest = text[start..].strip_prefix('1')?;
    rest.trim_start().starts_with('/').then_some(start + 1)
}

/// Parse a unit expression: symbols separated by spaces, `*` or `.`, one `/` (`1/s` for a
/// unit with nothing above it), `^n` powers.
pub fn parse_unit(text: &str) -> Result<Unit, UnitError> {
    let mut factor = RatFunc::one();
    let mut dims = [0; 4];
    let mut denominator = false;
    let bytes: Vec<(usize, char)> = text.char_indices().collect();
    let mut i = match reciprocal(text) {
        Some(after) => bytes
            .iter()
            .position(|b| b.0 >= after)
            .unwrap_or(bytes.len()),
        None => 0,
    };
    while i < bytes.len() {
        let (pos, c) = bytes[i];
        if c.is_whitespace() || c == '*' || c == '.' || c == '·' {
            i += 1;
            continue;
        }
        if c == '/' {
            if denominator {
                return Err(UnitError {
                    span: pos..pos + 1,
                    message: "a unit may have only one `/`".into(),
                });
            }
            denominator = true;
            i += 1;
            continue;
        }
        if !c.is_alphabetic() {
            return Err(UnitError {
                span: pos..pos + c.len_utf8(),
                message: format!("unexpected `{c}` in a unit"),
            });
        }
        let start = pos;
        while i < bytes.len() && bytes[i].1.is_alphabetic() {
            i += 1;
        }
        let end = bytes.get(i).map_or(text.len(), |b| b.0);
        let name = &text[start..end];
        let unit = unit_symbol(name).ok_or_else(|| UnitError {
            span: start..end,
            message: format!("unknown unit `{name}`"),
        })?;
        let mut power: i32 = 1;
        if i < bytes.len() && bytes[i].1 == '^' {
            i += 1;
            let pstart = bytes.get(i).map_or(text.len(), |b| b.0);
            while i < bytes.len() && (bytes[i].1.is_ascii_digit() || bytes[i].1 == '-') {
                i += 1;
            }
            let pend = bytes.get(i).map_or(text.len(), |b| b.0);
            power = text[pstart..pend].parse().map_err(|_| UnitError {
                span: start..pend,
                message: "a unit power must be an integer, as in `m^2`".into(),
            })?;
        }
        if denominator {
            power = -power;
        }
        factor = factor.mul(
            &unit
                .factor
                .pow(power as i64)
                .expect("unit factor is not zero"),
        );
        for (d, u) in dims.iter_mut().zip(unit.dims) {
            *d += u * power;
        }
    }
    if factor.is_one() && dims == [0; 4] && text.trim().is_empty() {
        return Ok(Unit {
            factor: RatFunc::one(),
            dims,
        });
    }
    Ok(Unit { factor, dims })
}

/// If text is `<number> <unit>`, the byte offset where the unit starts.
pub fn split_quantity(text: &str) -> Option<(usize, usize)> {
    let t = text.trim_end();
    let bytes = t.as_bytes();
    let mut i = 0;
    while i < bytes.len() && bytes[i].is_ascii_whitespace() {
        i += 1;
    }
    let start = i;
    if i < bytes.len() && (bytes[i] == b'-' || bytes[i] == b'+') {
        i += 1;
    }
    let digits_start = i;
    while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.') {
        i += 1;
    }
    if i == digits_start {
        return None;
    }
    if i < bytes.len() && (bytes[i] == b'e' || bytes[i] == b'E') {
        let save = i;
        i += 1;
        if i < bytes.len() && (bytes[i] == b'-' || bytes[i] == b'+') {
            i += 1;
        }
        let exp_start = i;
        while i < bytes.len() && bytes[i].is_ascii_digit() {
            i += 1;
        }
        if i == exp_start {
            i = save;
        }
    }
    let number_end = i;
    while i < bytes.len() && bytes[i].is_ascii_whitespace() {
        i += 1;
    }
    let rest = &t[i..];
    let unit_start = match reciprocal(rest) {
        // `1/s`: a unit only if a unit symbol follows the `/`
        Some(after) => rest[after..]
            .trim_start()
            .trim_start_matches('/')
            .trim_start(),
        None => rest,
    };
    if unit_start.chars().next().is_some_and(|c| c.is_alphabetic()) {
        Some((number_end - start + start, i))
    } else {
        None
    }
}

/// The unit symbols a user can write, for help texts.
pub(crate) const KNOWN_UNITS: &str =
    "kg, g, t, m, mm, cm, s, N, kN, N m, N/m, kN/m, N s/m, N m/rad, Pa, MPa, GPa, \
     kg m^2, rad, deg, rev, Hz, rad/s, 1/s, rpm, rev/min";

/// The highest frequency or speed mdof takes, in rad/s (about 160 MHz): far above any
/// mechanical vibration, and low enough that the powers of omega in a frequency equation
/// and a response stay within floating point.
pub const MAX_RAD_PER_S: f64 = 1e9;
/// The lowest frequency or speed above 0 mdof takes, in rad/s.
pub const MIN_RAD_PER_S: f64 = 1e-9;

/// What to do about a frequency out of range.
pub const FREQUENCY_RANGE_HELP: &str = "frequencies and speeds are 0 or between 1e-9 and 1e9 rad/s (about 1.6e-10 Hz to 160 MHz): check the number and its unit";

/// Why a frequency or speed in rad/s is outside what mdof takes (`is negative`, ...), None
/// when it is 0 or in [`MIN_RAD_PER_S`, `MAX_RAD_PER_S`].
pub fn frequency_out_of_range(rad_per_s: f64) -> Option<String> {
    let w = rad_per_s;
    if w.is_nan() {
        Some("is not a number".into())
    } else if w < 0.0 {
        Some("is negative".into())
    } else if w.is_infinite() {
        Some(
            "is beyond floating point, far above the highest frequency mdof takes (1e9 rad/s)"
                .into(),
        )
    } else if w > MAX_RAD_PER_S {
        Some(format!(
            "is {w:.3e} rad/s, above the highest frequency mdof takes (1e9 rad/s)"
        ))
    } else if w > 0.0 && w < MIN_RAD_PER_S {
        Some(format!(
            "is {w:.3e} rad/s, below the lowest frequency above 0 mdof takes (1e-9 rad/s)"
        ))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mdof_algebra::print::text;

    fn si(s: &str) -> String {
        text(&parse_unit(s).expect("a unit").factor)
    }

    #[test]
    fn units_convert_exactly_to_si() {
        assert_eq!(si("kN/m"), "1000");
        assert_eq!(si("mm"), "1/1000");
        assert_eq!(si("GPa"), "1000000000");
        assert_eq!(si("g"), "1/1000");
        assert_eq!(si("kg m^2"), "1");
        assert_eq!(si("N m/rad"), "1");
        assert_eq!(si("N s/m"), "1");
        assert_eq!(si("rpm"), "pi/30");
        assert_eq!(si("rev/min"), "pi/30");
        assert_eq!(si("Hz"), "2*pi");
        assert_eq!(si("deg"), "pi/180");
        assert_eq!(si("t"), "1000");
        assert_eq!(si("cm"), "1/100");
        assert_eq!(parse_unit("N/m").unwrap().dims, [1, 0, -2, 0]);
        assert_eq!(parse_unit("m/s^2").unwrap().dims, [0, 1, -2, 0]);
        assert_eq!(parse_unit("1/s").unwrap().dims, [0, 0, -1, 0]);
        assert_eq!(parse_unit("1 / min").unwrap().factor, q(1, 60));
        assert_eq!(parse_unit("s^-1").unwrap().dims, [0, 0, -1, 0]);
        assert!(parse_unit("1 s").is_err());
        assert!(parse_unit("2/s").is_err());
    }

    #[test]
    fn bad_units_say_where() {
        let e = parse_unit("kN/mm/s").unwrap_err();
        assert_eq!(e.span, 5..6);
        let e = parse_unit("kgs").unwrap_err();
        assert_eq!(
            (e.span.clone(), e.message.as_str()),
            (0..3, "unknown unit `kgs`")
        );
        assert!(parse_unit("m^x").is_err());
    }

    #[test]
    fn quantities_split_into_number_and_unit() {
        assert_eq!(split_quantity("2 kg"), Some((1, 2)));
        assert_eq!(split_quantity("7e7 N m^2"), Some((3, 4)));
        assert_eq!(split_quantity("0.19kg"), Some((4, 4)));
        assert_eq!(split_quantity("2*m"), None);
        assert_eq!(split_quantity("2 1/s"), Some((1, 2)));
        assert_eq!(split_quantity("2 1/2"), None);
        assert_eq!(split_quantity("1/2"), None);
        assert_eq!(split_quantity("pi*d^4/32"), None);
    }
}
