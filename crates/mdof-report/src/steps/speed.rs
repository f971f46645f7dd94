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
    /// 1-based; null without numbers.
    pub nearest_mode: Option<usize>,
    /// |speed - omega| / omega for the nearest mode.
    pub margin: Option<f64>,
    /// Outside the resonance band of every mode (±20 %).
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
    let band = format!("{:.0}", RESONANCE_BAND * 100.0);
    let verdict = if v.safe {
        format!("Safe: the nearest natural frequency (mode {}) is {:.0}% away from the operating speed, outside the ±{band}% resonance band.", v.nearest + 1, v.margin * 100.0)
    } else {
        format!("Not safe: the operating speed is within {:.0}% of natural frequency {} (inside the ±{band}% resonance band).", v.margin * 100.0, v.nearest + 1)
    };
    let unstable: Vec<String> = a
        .modes
        .iter()
        .enumerate()
        .filter(|(_, m)| m.unstable())
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    let verdict = match unstable.len() {
        0 => verdict,
        1 => format!(
            "{verdict} The equilibrium is unstable, though: mode {} diverges at any speed.",
            unstable[0]
        ),
        _ => format!(
            "{verdict} The equilibrium is unstable, though: modes {} diverge at any speed.",
            unstable.join(", ")
        ),
    };
    out.push(para(vec![b("Verdict."), t(format!(" {verdict}"))]));
    out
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
        nearest_mode: sp.verdict.as_ref().map(|v| v.nearest + 1),
        margin: sp.verdict.as_ref().map(|v| v.margin),
        safe: sp.verdict.as_ref().map(|v| v.safe),
    });
    Fragment { operating_speed }
}
