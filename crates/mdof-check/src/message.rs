//! The markup of a feedback message: a formula (an expected value, shown in MathML on a
//! course page), a clause that reveals the answer (taken out when a course's reveal policy
//! hides the expected values), and the reading of an entry that does not parse (the only
//! message shown under the policy that shows verdicts alone). Text between backticks is
//! shown as typed: the student's entries, diagnosis codes and the text to type.

use super::report::Reveal;

const HIDE_OPEN: char = '\u{E000}';
const HIDE_CLOSE: char = '\u{E001}';
const MATH_OPEN: char = '\u{E002}';
const MATH_CLOSE: char = '\u{E003}';
const SYNTAX: char = '\u{E004}';

/// A formula: an expected value, `k1 + k2`, shown as a formula where it reads as one.
pub(crate) fn math(s: impl AsRef<str>) -> String {
    format!("{MATH_OPEN}{}{MATH_CLOSE}", s.as_ref())
}

/// A clause that reveals the answer (`, expected 2*M`): taken out when the expected values
/// are hidden, so it must read well without it.
pub(crate) fn hide(s: impl AsRef<str>) -> String {
    if s.as_ref().is_empty() {
        return String::new();
    }
    format!("{HIDE_OPEN}{}{HIDE_CLOSE}", s.as_ref())
}

/// `, expected X` with X a formula, hidden under a policy that hides the answers.
pub(crate) fn expected(x: impl AsRef<str>) -> String {
    hide(format!(", expected {}", math(x)))
}

/// A message about the reading of an entry (it does not parse): shown under every policy.
pub(crate) fn syntax(s: impl AsRef<str>) -> String {
    format!("{SYNTAX}{}", s.as_ref())
}

/// The message under a reveal policy: None when it is not shown at all.
pub(crate) fn under(raw: &str, reveal: Reveal) -> Option<String> {
    match reveal {
        Reveal::Answers => Some(raw.to_string()),
        Reveal::Verdicts if !raw.starts_with(SYNTAX) => None,
        _ => {
            let mut out = String::new();
            let mut depth = 0usize;
            for ch in raw.chars() {
                match ch {
                    HIDE_OPEN => depth += 1,
                    HIDE_CLOSE => depth = depth.saturating_sub(1),
                    c if depth == 0 => out.push(c),
                    _ => {}
                }
            }
            let tidy = tidy(&out);
            (!tidy.trim_matches(SYNTAX).trim().is_empty()).then_some(tidy)
        }
    }
}

/// Spaces and punctuation after a clause is taken out.
fn tidy(s: &str) -> String {
    let mut out = s.to_string();
    for (from, to) in [
        ("  ", " "),
        (" .", "."),
        (" ,", ","),
        (" ;", ";"),
        (" :", ":"),
        (",.", "."),
        (";.", "."),
        (":.", "."),
        ("( ", "("),
        (" )", ")"),
        ("()", ""),
    ] {
        while out.contains(from) {
            out = out.replace(from, to);
        }
    }
    out.trim().to_string()
}

/// The message as plain text: formulas between backticks, the markup gone.
pub(crate) fn plain(raw: &str) -> String {
    raw.chars()
        .filter_map(|c| match c {
            HIDE_OPEN | HIDE_CLOSE | SYNTAX => None,
            MATH_OPEN | MATH_CLOSE => Some('`'),
            c => Some(c),
        })
        .collect()
}

/// A piece of a message as a renderer meets it.
#[derive(Debug, PartialEq)]
pub(crate) enum Piece<'a> {
    /// Words.
    Text(&'a str),
    /// As typed (between backticks).
    Typed(&'a str),
    /// A formula.
    Math(&'a str),
}

/// The pieces of a message (the markup of a reveal policy already applied).
pub(crate) fn pieces(raw: &str) -> Vec<Piece<'_>> {
    let mut out = Vec::new();
    let mut rest = raw;
    while !rest.is_empty() {
        let next = rest.find(['`', MATH_OPEN, HIDE_OPEN, HIDE_CLOSE, SYNTAX]);
        let Some(i) = next else {
            out.push(Piece::Text(rest));
            break;
        };
        if i > 0 {
            out.push(Piece::Text(&rest[..i]));
        }
        let ch = rest[i..].chars().next().unwrap_or(' ');
        let after = &rest[i + ch.len_utf8()..];
        let close = match ch {
            '`' => '`',
            MATH_OPEN => MATH_CLOSE,
            _ => {
                rest = after;
                continue;
            }
        };
        let end = after.find(close).unwrap_or(after.len());
        let body = &after[..end];
        out.push(if ch == '`' {
            Piece::Typed(body)
        } else {
            Piece::Math(body)
        });
        rest = after.get(end + close.len_utf8()..).unwrap_or("");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hidden_clause_goes_and_the_sentence_still_reads() {
        let m = format!(
            "Entry (1, 1): you wrote `M`{} (diagnosis `factor`).",
            expected("2*M")
        );
        assert_eq!(
            plain(&under(&m, Reveal::Answers).unwrap()),
            "Entry (1, 1): you wrote `M`, expected `2*M` (diagnosis `factor`)."
        );
        assert_eq!(
            plain(&under(&m, Reveal::Diagnosis).unwrap()),
            "Entry (1, 1): you wrote `M` (diagnosis `factor`)."
        );
        assert_eq!(under(&m, Reveal::Verdicts), None);
        let s = syntax("line 2, column 5: unknown symbol `Q`.");
        assert_eq!(
            under(&s, Reveal::Verdicts).map(|m| plain(&m)),
            Some("line 2, column 5: unknown symbol `Q`.".into())
        );
        // a message that is all answer is left out
        assert_eq!(
            under(&hide("The modes are (1, 1)."), Reveal::Diagnosis),
            None
        );
    }

    #[test]
    fn pieces_tell_formulas_from_what_is_typed() {
        let m = format!("you wrote `2x`, write {}: `2*x`", math("2*x"));
        assert_eq!(
            pieces(&m),
            [
                Piece::Text("you wrote "),
                Piece::Typed("2x"),
                Piece::Text(", write "),
                Piece::Math("2*x"),
                Piece::Text(": "),
                Piece::Typed("2*x"),
            ]
        );
    }
}
