//! The units hint: a plain number in an answer that is off from the expected value by a
//! factor a unit of the problem explains (1000 for t or kN/m, 0.001 for mm or g) — the
//! student typed the value in the page's unit where SI is expected. Said without the
//! expected value, so that it holds under every reveal policy.

use mdof_check::Report;

/// The factors a unit prefix or a non-SI unit of a problem page makes.
const FACTORS: &[f64] = &[1e3, 1e6, 1e-3, 1e-6, 1e-2, 1e2];

/// The units written in a problem file's values that are not SI base units (`t`, `kN/m`,
/// `mm`), in the order first written.
pub(crate) fn page_units(problem_text: &str) -> Vec<String> {
    const SI: &[&str] = &[
        "kg", "m", "s", "N", "N/m", "N*s/m", "N s/m", "rad", "rad/s", "Hz", "kg*m^2", "kg m^2",
        "N*m/rad", "N m/rad", "m/s", "m/s^2", "Pa",
    ];
    let mut out: Vec<String> = Vec::new();
    for quoted in problem_text.split('"').skip(1).step_by(2) {
        let q = quoted.trim();
        let Some(split) =
            q.find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-' || c == '+'))
        else {
            continue;
        };
        if split == 0 || q[..split].parse::<f64>().is_err() {
            continue;
        }
        let unit = q[split..].trim();
        if !unit.is_empty()
            && unit.len() <= 12
            && !SI.contains(&unit)
            && !out.iter().any(|u| u == unit)
        {
            out.push(unit.to_string());
        }
    }
    out
}

/// The hint for a marked answer (the full report, before a policy hides anything), if a
/// number in it is off by a unit's factor.
pub(crate) fn units(report: &Report, problem_text: &str) -> Option<String> {
    let units = page_units(problem_text);
    if units.is_empty() {
        return None;
    }
    for p in &report.parts {
        for e in &p.entries {
            let (Ok(given), Some(Ok(expected))) = (
                e.given.trim().parse::<f64>(),
                e.expected.as_deref().map(|x| x.trim().parse::<f64>()),
            ) else {
                continue;
            };
            if given == 0.0 || expected == 0.0 {
                continue;
            }
            if FACTORS
                .iter()
                .any(|f| ((given * f) / expected - 1.0).abs() < 1e-3)
            {
                return Some(format!(
                    "Check the units of {} of the {}: `{}` is off by a factor of a unit of this problem ({}). Answers are read in SI units (kg, m, s, N/m) unless you write the unit, e.g. \"{} {}\".",
                    e.place.words(),
                    p.part.title(),
                    e.given.trim(),
                    units.join(", "),
                    e.given.trim(),
                    units[0]
                ));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_page_units_are_the_non_si_ones() {
        let text = "k1 = { value = \"30 kN/m\" }\nm = \"10 t\"\nL = \"2 m\"\nx = \"1.5\"\nk2 = \"5 kN/m\"\n";
        assert_eq!(page_units(text), ["kN/m", "t"]);
    }
}
