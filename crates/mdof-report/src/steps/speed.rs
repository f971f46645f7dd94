//! The operating speed against the natural frequencies, and the verdict.

use super::{s, Context};
use crate::block::{b, m, note, para, t, table, Block};
use crate::math::{frac, number, op, quantity, row, sub, sym, text, Op};
use crate::note::NoteCode;
use mdof_algebra::RatFunc;
use mdof_analysis::{Lumped, RESONANCE_BAND};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `operating_speed`: the operating speed against the natural frequencies.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct SpeedJson {
    /// As typed (`"1800 rpm"`).
    pub text: String,
    /// The speed in rad/s.
    pub rad_per_s: f64,
    /// rad/s exactly (`"60*pi"`).
    pub rad_per_s_exact: String,
    /// The speed in Hz (rev/s).
    pub hz: f64,
    /// Revolutions per second exactly (`"30"`).
    pub hz_exact: String,
    /// Operating speed / natural frequency, per mode (null for a rigid-body mode);
    /// null when the frequencies have no numbers.
    pub ratios: Option<Vec<Option<f64>>>,
    /// 1-based; null without numbers, or when no mode has a positive frequency.
    pub nearest_mode: Option<usize>,
    /// |speed - omega| / omega for the nearest mode.
    pub margin: Option<f64>,
    /// Outside the resonance band of every mode (±20 %), and no mode unstable (an
    /// unstable equilibrium is never safe).
    pub safe: Option<bool>,
}

fn hz_exact(rad_per_s: &RatFunc) -> RatFunc {
    rad_per_s
        .div(&RatFunc::symbol("pi").scale(&mdof_algebra::poly::q_int(2)))
        .unwrap_or_else(RatFunc::zero)
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(sp) = &a.speed else {
        return Vec::new();
    };
    let mut out = vec![Block::Heading(cx.sub(), "Operating speed".into())];
    let hz = sp.rad_per_s / (2.0 * std::f64::consts::PI);
    let mut items = vec![
        t(format!("The operating speed {} is ", sp.text)),
        m(row(vec![
            quantity(crate::math::short(sp.rad_per_s), "rad/s"),
            op(Op::Eq),
            quantity(crate::math::short(hz), "Hz"),
        ])),
    ];
    let Some(v) = &sp.verdict else {
        items.push(t("."));
        out.push(para(items));
        out.push(note(
            NoteCode::NoValues,
            "operating_speed.safe",
            "The natural frequencies have no numbers (some parameters have no value), so the speed cannot be compared with them.",
        ));
        return out;
    };
    items.push(t(". Its ratio to each natural frequency:"));
    out.push(para(items));
    let header = vec![
        vec![t("Mode")],
        vec![m(frac(sym("Omega"), sub(sym("omega"), sym("r"))))],
    ];
    let rows = v
        .ratios
        .iter()
        .enumerate()
        .map(|(i, r)| {
            vec![
                vec![t((i + 1).to_string())],
                vec![m(r.map_or_else(
                    || {
                        text(if a.modes.get(i).is_some_and(|m| m.unstable()) {
                            "unstable mode (no frequency)"
                        } else {
                            "rigid-body mode"
                        })
                    },
                    number,
                ))],
            ]
        })
        .collect();
    out.extend(table(header, rows));
    if !v.unstable.is_empty() {
        out.push(note(
            NoteCode::Unstable,
            "operating_speed.ratios",
            format!(
                "{} no natural frequency ({} negative), so {} ratio to the operating speed is null.",
                modes_have(&v.unstable),
                if v.unstable.len() == 1 { "its omega^2 is" } else { "their omega^2 are" },
                if v.unstable.len() == 1 { "its" } else { "their" }
            ),
        ));
    }
    out.push(para(vec![b("Verdict."), t(format!(" {}", verdict(v)))]));
    out
}

/// "Mode 1 is unstable: it has" or "Modes 1 and 3 are unstable: they have".
fn modes_have(modes: &[usize]) -> String {
    let list: Vec<String> = modes.iter().map(ToString::to_string).collect();
    match list.as_slice() {
        [one] => format!("Mode {one} is unstable: it has"),
        [init @ .., last] => format!(
            "Modes {} and {last} are unstable: they have",
            init.join(", ")
        ),
        [] => String::new(),
    }
}

/// The verdict: safe outside every resonance band with nothing unstable; an unstable
/// equilibrium is never safe, whatever the speed.
fn verdict(v: &mdof_analysis::Verdict) -> String {
    let band = format!("{:.0}", RESONANCE_BAND * 100.0);
    let nearest = v.nearest.zip(v.margin);
    if !v.unstable.is_empty() {
        let list: Vec<String> = v.unstable.iter().map(ToString::to_string).collect();
        let diverge = if list.len() == 1 {
            format!("mode {} diverges", list[0])
        } else {
            format!("modes {} diverge", list.join(", "))
        };
        let near = nearest.map_or(String::new(), |(n, margin)| {
            format!(
                " The nearest natural frequency (mode {}) is {:.0}% away from the operating speed.",
                n + 1,
                margin * 100.0
            )
        });
        return format!("Not safe: the equilibrium is unstable, so {diverge} at any speed.{near}");
    }
    match nearest {
        Some((n, margin)) if v.safe => format!("Safe: the nearest natural frequency (mode {}) is {:.0}% away from the operating speed, outside the ±{band}% resonance band.", n + 1, margin * 100.0),
        Some((n, margin)) => format!("Not safe: the operating speed is within {:.0}% of natural frequency {} (inside the ±{band}% resonance band).", margin * 100.0, n + 1),
        None => "No mode has a natural frequency to compare the speed with.".to_string(),
    }
}

/// The operating speed in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The operating speed of `[solve] operating_speed` against the natural frequencies;
    /// null without one.
    pub operating_speed: Option<SpeedJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let operating_speed = a.speed.as_ref().map(|sp| SpeedJson {
        text: sp.text.clone(),
        rad_per_s: sp.rad_per_s,
        rad_per_s_exact: s(&sp.exact),
        hz: sp.rad_per_s / (2.0 * std::f64::consts::PI),
        hz_exact: s(&hz_exact(&sp.exact)),
        ratios: sp.verdict.as_ref().map(|v| v.ratios.clone()),
        nearest_mode: sp.verdict.as_ref().and_then(|v| v.nearest).map(|n| n + 1),
        margin: sp.verdict.as_ref().and_then(|v| v.margin),
        safe: sp.verdict.as_ref().map(|v| v.safe),
    });
    Fragment { operating_speed }
}
