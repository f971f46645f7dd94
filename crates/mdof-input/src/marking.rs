//! The `[marking]` section of a problem file: the marks of each part a student's answer file
//! may give, the share of marks for work carried forward from an earlier error, the relative
//! tolerance of numeric answers and the marks lost per wrong matrix entry. `check` reads it.

use super::reader::{closest, DeItem, Reader};
use super::schema::Loc;
use super::variants::Asked;
use crate::diagnostic::Diagnostic;
use toml::de::DeValue;

/// The parts of an answer, as the answer file names them, with their default marks.
pub const PARTS: &[(&str, f64)] = &[
    ("mass_matrix", 2.0),
    ("stiffness_matrix", 2.0),
    ("damping_matrix", 2.0),
    ("equations_of_motion", 3.0),
    ("lagrange", 3.0),
    ("characteristic_polynomial", 2.0),
    ("eigenvalues", 3.0),
    ("natural_frequencies", 3.0),
    ("mode_shapes", 3.0),
    ("modal_matrix", 2.0),
    ("modal_mass", 1.0),
    ("modal_stiffness", 1.0),
];

/// The default relative tolerance of a numeric answer (0.5 %).
pub(crate) const DEFAULT_TOLERANCE: f64 = 0.005;
/// The default share of a part's marks for an answer carried forward.
pub(crate) const DEFAULT_CARRIED_FORWARD: f64 = 0.5;

/// How a problem's answers are marked.
#[derive(Clone, Debug)]
pub struct Marking {
    /// The marks of each part; with `[marking.parts]` only the parts listed are marked.
    pub(crate) parts: Vec<(String, f64)>,
    /// Whether the parts marked were chosen, by `[marking.parts]` or by what a quiz of
    /// variants asks (otherwise every part has its default).
    pub chosen: bool,
    /// The share (0 to 1) of an item's marks for work carried forward.
    pub carried_forward: f64,
    /// Relative tolerance of numeric answers.
    pub tolerance: f64,
    /// Marks lost per wrong entry of a matrix (a symmetric pair counts once).
    pub per_entry: f64,
    /// Where the `[marking]` section is written, if it is.
    pub(crate) loc: Option<Loc>,
}

impl Default for Marking {
    fn default() -> Self {
        Marking {
            parts: PARTS.iter().map(|(p, m)| (p.to_string(), *m)).collect(),
            chosen: false,
            carried_forward: DEFAULT_CARRIED_FORWARD,
            tolerance: DEFAULT_TOLERANCE,
            per_entry: 1.0,
            loc: None,
        }
    }
}

impl Marking {
    /// The marks of a part; None when the marking scheme leaves it out.
    pub fn marks(&self, part: &str) -> Option<f64> {
        self.parts.iter().find(|(p, _)| p == part).map(|(_, m)| *m)
    }

    /// Without `[marking.parts]`, a problem of variants marks only the parts its quiz
    /// asks for (`[variants] answers`), at their default marks.
    pub(crate) fn mark_only_asked(&mut self, asked: &[Asked]) {
        if self.chosen {
            return;
        }
        let part = |a: &Asked| match a {
            Asked::NaturalFrequencies | Asked::FrequenciesHz => "natural_frequencies",
            Asked::ModeShapes => "mode_shapes",
        };
        self.parts
            .retain(|(p, _)| asked.iter().any(|a| part(a) == p.as_str()));
        self.chosen = true;
    }
}

const KEYS: &[&str] = &["parts", "carried_forward", "tolerance", "per_entry"];

impl Reader<'_> {
    /// A non-negative number (integer or decimal), or a percentage string ("0.5 %").
    fn share(&self, item: &DeItem, key: &str, max: f64, percent: bool) -> Result<f64, Diagnostic> {
        let value = match item.get_ref() {
            DeValue::Integer(i) => i.as_str().replace('_', "").parse::<f64>().ok(),
            DeValue::Float(f) => f.as_str().replace('_', "").parse::<f64>().ok(),
            DeValue::String(s) if percent => s
                .trim()
                .strip_suffix('%')
                .and_then(|n| n.trim().parse::<f64>().ok())
                .map(|p| p / 100.0),
            _ => None,
        };
        value
            .filter(|v| v.is_finite() && *v >= 0.0 && *v <= max)
            .ok_or_else(|| {
                let example = if percent { " or a percentage such as \"0.5 %\"" } else { "" };
                self.err(
                    format!("`{key}` must be a number from 0 to {max}{example}"),
                    item.span(),
                    key,
                )
                .help(match key {
                    "marking.carried_forward" => "the share of an item's marks given for work that follows correctly from an earlier error, e.g. 0.5".to_string(),
                    "marking.tolerance" => "the relative tolerance of numeric answers, e.g. 0.005 or \"0.5 %\"".to_string(),
                    _ => "write a number of marks, e.g. 2 or 1.5".to_string(),
                })
            })
    }

    /// The `[marking]` section, or the defaults.
    pub(super) fn marking(&self, item: Option<&DeItem>) -> Result<Marking, Diagnostic> {
        let mut marking = Marking::default();
        let Some(item) = item else {
            return Ok(marking);
        };
        marking.loc = Some(self.loc("marking", item));
        let table = self.table(item, "marking")?;
        self.known_keys(table, "marking", KEYS)?;
        if let Some(v) = table.get("carried_forward") {
            marking.carried_forward = self.share(v, "marking.carried_forward", 1.0, false)?;
        }
        if let Some(v) = table.get("tolerance") {
            marking.tolerance = self.share(v, "marking.tolerance", 0.5, true)?;
        }
        if let Some(v) = table.get("per_entry") {
            marking.per_entry = self.share(v, "marking.per_entry", 100.0, false)?;
        }
        if let Some(v) = table.get("parts") {
            let parts = self.table(v, "marking.parts")?;
            marking.parts.clear();
            marking.chosen = true;
            for (k, v) in Self::entries(parts) {
                let name = k.get_ref().as_ref();
                if !PARTS.iter().any(|(p, _)| *p == name) {
                    let known: Vec<&str> = PARTS.iter().map(|(p, _)| *p).collect();
                    let mut help = format!("the parts are {}", known.join(", "));
                    if let Some(c) = closest(name, known.iter().copied()) {
                        help = format!("did you mean `{c}`? ({help})");
                    }
                    return Err(self
                        .err(
                            format!("unknown part `{name}` in [marking.parts]"),
                            k.span(),
                            "marking.parts",
                        )
                        .help(help));
                }
                let key = format!("marking.parts.{name}");
                let marks = self.share(v, &key, 1000.0, false)?;
                marking.parts.push((name.to_string(), marks));
            }
        }
        Ok(marking)
    }
}
