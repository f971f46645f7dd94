//! `{{name}}` placeholders in a problem's description: each is filled with the parameter's
//! value as written in `[parameters]` (so a variant's description states the variant's
//! values), outside `$...$` and `$$...$$`, where TeX's braces are left alone. Also the
//! check that a description does not write a varied parameter's value literally.

use std::ops::Range;

/// The parts of a text outside TeX math (`$...$`, `$$...$$`), in order.
fn outside_math(text: &str) -> Vec<Range<usize>> {
    let bytes = text.as_bytes();
    let (mut out, mut start, mut i) = (Vec::new(), 0, 0);
    let mut math: Option<usize> = None; // the number of dollars that opened it
    while i < bytes.len() {
        if bytes[i] == b'\\' {
            i += 2;
            continue;
        }
        if bytes[i] != b'$' {
            i += 1;
            continue;
        }
        let n = if bytes.get(i + 1) == Some(&b'$') {
            2
        } else {
            1
        };
        match math {
            None => {
                out.push(start..i);
                math = Some(n);
            }
            Some(m) if m == n => {
                math = None;
                start = i + n;
            }
            Some(_) => {}
        }
        i += n;
    }
    if math.is_none() {
        out.push(start..text.len());
    }
    out
}

/// A placeholder found: its range in the text and the name inside it.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Placeholder {
    pub(crate) range: Range<usize>,
    pub(crate) name: String,
}

/// Every `{{name}}` outside math.
pub(crate) fn placeholders(text: &str) -> Vec<Placeholder> {
    let mut out = Vec::new();
    for part in outside_math(text) {
        let mut at = part.start;
        while let Some(open) = text[at..part.end].find("{{") {
            let open = at + open;
            let Some(close) = text[open + 2..part.end].find("}}") else {
                break;
            };
            let close = open + 2 + close;
            out.push(Placeholder {
                range: open..close + 2,
                name: text[open + 2..close].trim().to_string(),
            });
            at = close + 2;
        }
    }
    out
}

/// The text with each placeholder replaced by `value(name)`; the first name without one
/// is the error.
pub(crate) fn fill(text: &str, value: impl Fn(&str) -> Option<String>) -> Result<String, String> {
    let mut out = text.to_string();
    for p in placeholders(text).into_iter().rev() {
        let v = value(&p.name).ok_or(p.name)?;
        out.replace_range(p.range, &v);
    }
    Ok(out)
}

/// Whether the text writes `value` (`30 kN/m`) literally outside math, as a whole number
/// with its unit (not inside `130 kN/m` or `30 kN/m^2`).
pub(crate) fn writes_literally(text: &str, value: &str) -> bool {
    let value = value.trim();
    if value.is_empty() {
        return false;
    }
    outside_math(text).into_iter().any(|part| {
        let s = &text[part.clone()];
        s.match_indices(value).any(|(i, _)| {
            let before = s[..i].chars().next_back();
            let after = s[i + value.len()..].chars().next();
            let number = value.chars().all(|c| c.is_ascii_digit() || c == '.');
            let joined_before = before.is_some_and(|c| c.is_ascii_digit() || c == '.' || c == '-');
            let joined_after = after.is_some_and(|c| {
                c.is_alphanumeric() || c == '^' || c == '_' || (number && c == '.')
            });
            !(joined_before || joined_after)
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn placeholders_outside_math_only() {
        let t = "k_f = {{k_f}} and $\\frac{{a}}{b}$ then {{ a }}; $$x_{{1}}$$";
        let names: Vec<String> = placeholders(t).into_iter().map(|p| p.name).collect();
        assert_eq!(names, ["k_f", "a"]);
        let filled = fill(t, |n| Some(format!("<{n}>"))).unwrap();
        assert_eq!(
            filled,
            "k_f = <k_f> and $\\frac{{a}}{b}$ then <a>; $$x_{{1}}$$"
        );
        assert_eq!(fill("{{q}}", |_| None), Err("q".to_string()));
    }

    #[test]
    fn literal_values_as_whole_quantities() {
        assert!(writes_literally("a spring of 30 kN/m here", "30 kN/m"));
        assert!(!writes_literally("a spring of 130 kN/m", "30 kN/m"));
        assert!(!writes_literally("an area of 30 kN/m^2", "30 kN/m"));
        assert!(!writes_literally("$30 kN/m$", "30 kN/m"));
        assert!(writes_literally("1.1 m ahead", "1.1 m"));
        assert!(!writes_literally("11.1 m ahead", "1.1 m"));
    }
}
