//! What a phone keyboard types for what the student meant: smart quotes for straight ones,
//! the minus sign and dashes for the hyphen-minus, non-breaking and thin spaces for spaces,
//! a full-width `=` for `=`. Each character becomes one character, so the lines and columns
//! of an error are those the student sees.

/// The text with each such character read as its ASCII form.
pub(crate) fn normalise(text: &str) -> String {
    text.chars()
        .map(|c| match c {
            '\u{201C}' | '\u{201D}' | '\u{201E}' | '\u{201F}' | '\u{2033}' | '\u{00AB}'
            | '\u{00BB}' => '"',
            '\u{2018}' | '\u{2019}' | '\u{201A}' | '\u{201B}' | '\u{2032}' => '\'',
            '\u{2212}' | '\u{2013}' | '\u{2012}' | '\u{FE63}' | '\u{FF0D}' => '-',
            '\u{00A0}' | '\u{2007}' | '\u{202F}' | '\u{2009}' | '\u{200A}' | '\u{3000}' => ' ',
            '\u{FF1D}' => '=',
            '\u{00D7}' | '\u{22C5}' => '*',
            c => c,
        })
        .collect()
}

/// The bytes of a posted text normalised, when they are UTF-8 (else as they are, for the
/// reader's error).
pub(crate) fn normalise_bytes(bytes: Vec<u8>) -> Vec<u8> {
    match String::from_utf8(bytes) {
        Ok(s) => normalise(&s).into_bytes(),
        Err(e) => e.into_bytes(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phone_punctuation_reads_as_ascii() {
        assert_eq!(
            normalise("mass_matrix = [[\u{201C}2*m\u{201D}, 0], [0, \u{2018}m\u{2019}]]"),
            "mass_matrix = [[\"2*m\", 0], [0, 'm']]"
        );
        assert_eq!(normalise("x = \u{2212}3\u{00A0}Hz"), "x = -3 Hz");
        assert_eq!(normalise("ä − b").chars().count(), "ä − b".chars().count());
    }
}
