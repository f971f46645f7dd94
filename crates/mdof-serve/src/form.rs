//! Percent-decoding of request paths and of the `application/x-www-form-urlencoded`
//! bodies of the pages' forms.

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

/// The value of the field `name` of a form body; None when it is absent or not text.
pub(crate) fn field(body: &[u8], name: &str) -> Option<String> {
    let body = std::str::from_utf8(body).ok()?;
    body.split('&').find_map(|pair| {
        let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
        (decode(k, true)? == name)
            .then(|| decode(v, true))
            .flatten()
    })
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
            field(body, "answers").as_deref(),
            Some("mass_matrix = [[\"m\"]]\r\n")
        );
        assert_eq!(field(body, "x").as_deref(), Some(""));
        assert_eq!(field(body, "missing"), None);
    }
}
