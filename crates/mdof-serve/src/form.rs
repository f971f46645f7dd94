//! Percent-decoding of request paths and of the `application/x-www-form-urlencoded`
//! bodies of the pages' forms.

use super::reply::Failure;

/// The text of a percent-encoded string (`+` a space when `plus` is set); None when an
/// escape is malformed or the bytes are not UTF-8.
pub(crate) fn decode(s: &str, plus: bool) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'%' => {
                let hex = bytes.get(i + 1..i + 3)?;
                let hex = std::str::from_utf8(hex).ok()?;
                out.push(u8::from_str_radix(hex, 16).ok()?);
                i += 3;
            }
            b'+' if plus => {
                out.push(b' ');
                i += 1;
            }
            b => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8(out).ok()
}

/// A path segment percent-encoded: everything but letters, digits and `-._~`.
pub(crate) fn encode(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~') {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// A form body that is not `application/x-www-form-urlencoded` text: a malformed escape,
/// or bytes that are not UTF-8.
#[derive(Debug, PartialEq, Eq)]
pub(crate) struct BadForm {
    /// The byte offset in the body of the field that does not decode.
    pub(crate) at: usize,
}

impl BadForm {
    /// The 400 reply: the form's text cannot be read, so nothing of it is marked or solved.
    pub(crate) fn failure(&self, field: &str) -> Failure {
        Failure::new(
            400,
            format!(
                "the form's `{field}` field cannot be read: a malformed %-escape or text that is not UTF-8 at byte {} of the request body",
                self.at
            ),
        )
        .help("send the form as application/x-www-form-urlencoded UTF-8 text (a browser does); in a script, percent-encode the text")
    }
}

/// The value of the field `name` of a form body; None when it is absent; [`BadForm`] when
/// the body, or a field before it, does not decode.
pub(crate) fn field(body: &[u8], name: &str) -> Result<Option<String>, BadForm> {
    let text = std::str::from_utf8(body).map_err(|e| BadForm {
        at: e.valid_up_to(),
    })?;
    let mut at = 0;
    for pair in text.split('&') {
        let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
        let key = decode(k, true).ok_or(BadForm { at })?;
        if key == name {
            return decode(v, true).map(Some).ok_or(BadForm { at });
        }
        at += pair.len() + 1;
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_are_decoded_and_bad_ones_refused() {
        assert_eq!(decode("%2e%2E%2f", false).as_deref(), Some("../"));
        assert_eq!(decode("a+b%20c", true).as_deref(), Some("a b c"));
        assert_eq!(decode("a+b", false).as_deref(), Some("a+b"));
        assert_eq!(decode("%252e", false).as_deref(), Some("%2e"));
        assert_eq!(decode("%C3%A4", false).as_deref(), Some("ä"));
        assert_eq!(encode("a b/ä"), "a%20b%2F%C3%A4");
        assert_eq!(decode(&encode("x?#%&y"), false).as_deref(), Some("x?#%&y"));
        for bad in ["%", "%2", "%zz", "%ff", "%C3"] {
            assert_eq!(decode(bad, false), None, "{bad}");
        }
    }

    #[test]
    fn a_form_field_is_found_by_name() {
        let body = b"other=1&answers=mass_matrix+%3D+%5B%5B%22m%22%5D%5D%0D%0A&x";
        assert_eq!(
            field(body, "answers").unwrap().as_deref(),
            Some("mass_matrix = [[\"m\"]]\r\n")
        );
        assert_eq!(field(body, "x").unwrap().as_deref(), Some(""));
        assert_eq!(field(body, "missing"), Ok(None));
    }

    #[test]
    fn a_field_that_does_not_decode_is_an_error_not_an_empty_text() {
        assert_eq!(field(b"answers=x%zz", "answers"), Err(BadForm { at: 0 }));
        assert_eq!(field(b"a=1&answers=%C3", "answers"), Err(BadForm { at: 4 }));
        assert_eq!(
            field(b"a=1&answers=\xff", "answers"),
            Err(BadForm { at: 12 })
        );
        assert_eq!(
            field(b"a%zz=1&answers=x", "answers"),
            Err(BadForm { at: 0 })
        );
    }
}
