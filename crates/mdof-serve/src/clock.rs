//! Time for a course: instants as whole seconds since 1970 (UTC), read from and written as
//! RFC 3339 date-times (`2030-01-08T09:00:00Z`, `2030-01-08T10:00:00+01:00`), and the clock
//! the server asks — the system's, or one fixed by `--now` for tests.

use std::fmt;

/// An instant: seconds since 1970-01-01T00:00:00Z.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Time(pub i64);

/// Days from 1970-01-01 to the civil date (proleptic Gregorian), after H. Hinnant.
fn days_from_civil(y: i64, m: i64, d: i64) -> i64 {
    let y = if m <= 2 { y - 1 } else { y };
    let era = y.div_euclid(400);
    let yoe = y - era * 400;
    let mp = (m + 9) % 12;
    let doy = (153 * mp + 2) / 5 + d - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    era * 146_097 + doe - 719_468
}

/// The civil date of a day count from 1970-01-01.
fn civil_from_days(z: i64) -> (i64, i64, i64) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

fn days_in_month(y: i64, m: i64) -> i64 {
    match m {
        2 if (y % 4 == 0 && y % 100 != 0) || y % 400 == 0 => 29,
        2 => 28,
        4 | 6 | 9 | 11 => 30,
        _ => 31,
    }
}

impl Time {
    /// An RFC 3339 date-time with its offset (`Z` or `+HH:MM`); fractions of a second are
    /// dropped. The error says what is wrong, in words.
    pub fn parse(s: &str) -> Result<Time, String> {
        let s = s.trim();
        let b = s.as_bytes();
        let digits = |from: usize, n: usize| -> Option<i64> {
            let part = s.get(from..from + n)?;
            part.bytes()
                .all(|c| c.is_ascii_digit())
                .then(|| part.parse().ok())
                .flatten()
        };
        let shape = "write a date and time with its offset, e.g. 2030-01-08T09:00:00Z or 2030-01-08T10:00:00+01:00";
        let (Some(y), Some(mo), Some(d)) = (digits(0, 4), digits(5, 2), digits(8, 2)) else {
            return Err(format!("`{s}` is not a date-time: {shape}"));
        };
        if b.get(4) != Some(&b'-') || b.get(7) != Some(&b'-') {
            return Err(format!("`{s}` is not a date-time: {shape}"));
        }
        if b.len() == 10 {
            return Err(format!("`{s}` has no time of day: {shape}"));
        }
        if !matches!(b.get(10), Some(b'T' | b't' | b' ')) {
            return Err(format!("`{s}` is not a date-time: {shape}"));
        }
        let (Some(h), Some(mi), Some(sec)) = (digits(11, 2), digits(14, 2), digits(17, 2)) else {
            return Err(format!("`{s}` is not a date-time: {shape}"));
        };
        if b.get(13) != Some(&b':') || b.get(16) != Some(&b':') {
            return Err(format!("`{s}` is not a date-time: {shape}"));
        }
        let mut i = 19;
        if b.get(i) == Some(&b'.') {
            i += 1;
            while b.get(i).is_some_and(u8::is_ascii_digit) {
                i += 1;
            }
        }
        let offset = match b.get(i) {
            Some(b'Z' | b'z') if b.len() == i + 1 => 0,
            Some(sign @ (b'+' | b'-')) if b.len() == i + 6 && b[i + 3] == b':' => {
                let (Some(oh), Some(om)) = (digits(i + 1, 2), digits(i + 4, 2)) else {
                    return Err(format!("`{s}` has a malformed offset: {shape}"));
                };
                if oh > 23 || om > 59 {
                    return Err(format!("`{s}` has an offset out of range: {shape}"));
                }
                let o = oh * 3600 + om * 60;
                if *sign == b'-' {
                    -o
                } else {
                    o
                }
            }
            None => {
                return Err(format!(
                    "`{s}` has no offset (Z for UTC, or +01:00): {shape}"
                ))
            }
            _ => return Err(format!("`{s}` is not a date-time: {shape}")),
        };
        if !(1..=12).contains(&mo) || d < 1 || d > days_in_month(y, mo) {
            return Err(format!("`{s}` is not a date of the calendar"));
        }
        if h > 23 || mi > 59 || sec > 60 {
            return Err(format!("`{s}` is not a time of day"));
        }
        let days = days_from_civil(y, mo, d);
        Ok(Time(
            days * 86_400 + h * 3600 + mi * 60 + sec.min(59) - offset,
        ))
    }

    /// The system clock's time.
    pub fn system() -> Time {
        let now = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        Time(i64::try_from(now).unwrap_or(i64::MAX))
    }
}

impl fmt::Display for Time {
    /// In UTC, RFC 3339: `2030-01-08T09:00:00Z`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let days = self.0.div_euclid(86_400);
        let secs = self.0.rem_euclid(86_400);
        let (y, m, d) = civil_from_days(days);
        write!(
            f,
            "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
            secs / 3600,
            secs / 60 % 60,
            secs % 60
        )
    }
}

impl Time {
    /// As people read it on a page: `2030-01-08 09:00 UTC`.
    pub fn shown(&self) -> String {
        let s = self.to_string();
        format!("{} {} UTC", &s[..10], &s[11..16])
    }
}

/// The clock the server reads: the system's, or fixed (`--now`).
#[derive(Copy, Clone, Debug, Default)]
pub struct Clock {
    /// The time it always says, when fixed.
    pub fixed: Option<Time>,
}

impl Clock {
    /// The current time.
    pub fn now(&self) -> Time {
        self.fixed.unwrap_or_else(Time::system)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn date_times_read_and_print_back() {
        assert_eq!(Time::parse("1970-01-01T00:00:00Z"), Ok(Time(0)));
        assert_eq!(Time::parse("2000-03-01T00:00:00Z"), Ok(Time(951_868_800)));
        let t = Time::parse("2030-01-03T00:00:00Z").unwrap();
        assert_eq!(t.0, 1_893_628_800);
        assert_eq!(t.to_string(), "2030-01-03T00:00:00Z");
        assert_eq!(Time::parse("2030-01-03T01:30:00+01:30"), Ok(t));
        assert_eq!(Time::parse("2030-01-02T23:00:00.25-01:00"), Ok(t));
        assert_eq!(t.shown(), "2030-01-03 00:00 UTC");
        assert_eq!(
            Time::parse("2024-02-29T12:00:00Z").unwrap().to_string(),
            "2024-02-29T12:00:00Z"
        );
    }

    #[test]
    fn bad_date_times_say_why() {
        for (bad, says) in [
            ("2030-01-03", "no time of day"),
            ("2030-01-03T00:00:00", "no offset"),
            ("2030-02-30T00:00:00Z", "not a date of the calendar"),
            ("2023-02-29T00:00:00Z", "not a date of the calendar"),
            ("2030-01-03T25:00:00Z", "not a time of day"),
            ("next monday", "not a date-time"),
            ("2030-01-03T00:00:00+1:00", "not a date-time"),
        ] {
            let e = Time::parse(bad).unwrap_err();
            assert!(e.contains(says), "{bad}: {e}");
        }
    }
}
