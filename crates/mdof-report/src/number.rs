//! Numbers for people: a fixed count of significant figures, no float noise.

/// x to `digits` significant figures, without trailing zeros beyond them
/// (`0.7071`, `18.70`, `1.581e5`).
pub(crate) fn sig(x: f64, digits: usize) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let digits = digits.max(1);
    let exp = x.abs().log10().floor() as i32;
    // an integer part longer than the digits asked for is rounded in scientific form
    if !(-4..=6).contains(&exp) || exp >= digits as i32 {
        return format!("{:.*e}", digits - 1, x);
    }
    let mut decimals = (digits as i32 - 1 - exp).max(0) as usize;
    let mut s = format!("{:.*}", decimals, x);
    if s.trim_start_matches('-')
        .parse::<f64>()
        .is_ok_and(|v| v >= 10f64.powi(exp + 1))
        && decimals > 0
    {
        // rounding carried into a new digit (9.99996 -> 10.000)
        decimals -= 1;
        s = format!("{:.*}", decimals, x);
    }
    if s == "-0" || s.chars().all(|c| c == '0' || c == '.' || c == '-') {
        return "0".into();
    }
    s
}

/// Like `sig`, without trailing zeros after the decimal point (`1`, `0.25`, `18.7`).
pub(crate) fn short(x: f64, digits: usize) -> String {
    let s = sig(x, digits);
    let (mantissa, exponent) = match s.find('e') {
        Some(i) => (&s[..i], &s[i..]),
        None => (s.as_str(), ""),
    };
    if !mantissa.contains('.') {
        return s;
    }
    let m = mantissa.trim_end_matches('0').trim_end_matches('.');
    format!("{m}{exponent}")
}

#[cfg(test)]
mod tests {
    use super::sig;

    #[test]
    fn significant_figures() {
        assert_eq!(sig(0.123456, 4), "0.1235");
        assert_eq!(sig(18.69937, 5), "18.699");
        assert_eq!(sig(9.99996, 4), "10.00");
        assert_eq!(sig(123456789.0, 4), "1.235e8");
        assert_eq!(sig(-2.5, 3), "-2.50");
        assert_eq!(sig(0.0, 4), "0");
        assert_eq!(sig(646849.3, 3), "6.47e5");
        assert_eq!(sig(2684.87, 3), "2.68e3");
        assert_eq!(sig(268.487, 3), "268");
        assert_eq!(super::short(1.0, 6), "1");
        assert_eq!(super::short(0.25, 6), "0.25");
        assert_eq!(super::short(1.5e-7, 3), "1.5e-7");
    }
}
