//! The question: title, description, coordinates and the parameter table (as typed, in SI,
//! and what each stands for).

use super::{s, Context};
use crate::block::{b, m, para, t, table, Block};
use crate::math::{exact, short, sym, Math};
use mdof_analysis::Lumped;
use mdof_input::schema::Problem;
use mdof_input::units;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// An entry of `parameters`.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ParameterJson {
    /// The name, as in the expressions.
    pub name: String,
    /// As typed (`"2 kg"`, `"G*J/L"`), null when the parameter is symbolic.
    pub value: Option<String>,
    /// The unit as typed (`"kN/m"`), null when none was written.
    pub unit: Option<String>,
    /// The SI unit of `numeric` and `exact` (`"N/m"`): from the unit typed, else from the
    /// dimensional analysis (`k = G*J/L` is `N m/rad`); null when no parameter has a unit
    /// or the problem does not fix this one's dimension (with a note).
    pub si_unit: Option<String>,
    /// The exact SI value, a number (`"1000"`, `"pi/12500"`), null without a value.
    pub exact: Option<String>,
    /// For a parameter defined by an expression of others: that expression (`"G*J/L"`).
    pub expression: Option<String>,
    /// The SI value as a float; null without a value.
    pub numeric: Option<f64>,
    /// What it stands for, as given; null without one.
    pub description: Option<String>,
    /// False for a symbol used in a value or force without being declared.
    pub declared: bool,
}

/// An SI unit for exponents of kg, m, s and rad, the way an engineer writes it.
pub(crate) fn si_unit(dims: units::Dims) -> String {
    let named: &[(units::Dims, &str)] = &[
        ([0, 0, 0, 0], "1"),
        ([1, 0, 0, 0], "kg"),
        ([0, 1, 0, 0], "m"),
        ([0, 0, 1, 0], "s"),
        ([0, 0, 0, 1], "rad"),
        ([1, 1, -2, 0], "N"),
        ([1, 0, -2, 0], "N/m"),
        ([1, 0, -1, 0], "N s/m"),
        ([1, 2, -2, 0], "N m"),
        ([1, 2, -2, -1], "N m/rad"),
        ([1, 2, -1, -1], "N m s/rad"),
        ([1, 2, 0, 0], "kg m^2"),
        ([1, 3, -2, 0], "N m^2"),
        ([1, -1, -2, 0], "Pa"),
        ([0, 1, -2, 0], "m/s^2"),
        ([0, 1, -1, 0], "m/s"),
        ([0, 0, -1, 1], "rad/s"),
        ([0, 0, -1, 0], "1/s"),
        ([0, 2, 0, 0], "m^2"),
        ([0, 4, 0, 0], "m^4"),
        ([1, -3, 0, 0], "kg/m^3"),
        ([1, -1, 0, 0], "kg/m"),
    ];
    if let Some((_, n)) = named.iter().find(|(d, _)| *d == dims) {
        return n.to_string();
    }
    let names = ["kg", "m", "s", "rad"];
    let part = |positive: bool| -> Vec<String> {
        dims.iter()
            .zip(names)
            .filter(|(e, _)| if positive { **e > 0 } else { **e < 0 })
            .map(|(e, n)| match e.abs() {
                1 => n.to_string(),
                k => format!("{n}^{k}"),
            })
            .collect()
    };
    let (top, bottom) = (part(true), part(false));
    let top = if top.is_empty() {
        "1".to_string()
    } else {
        top.join(" ")
    };
    if bottom.is_empty() {
        top
    } else {
        format!("{top}/{}", bottom.join(" "))
    }
}

/// The number part of a quantity as typed, and its unit.
fn typed_quantity(typed: &str, unit: &str) -> Math {
    let number = typed.strip_suffix(unit).unwrap_or(typed).trim();
    Math::Row(vec![
        Math::Literal(number.to_string()),
        Math::Unit(unit.to_string()),
    ])
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    problem_blocks(&a.problem, cx)
}

/// The statement of any problem (a model given by files too).
pub(crate) fn problem_blocks(p: &Problem, cx: &Context) -> Vec<Block> {
    let mut out = vec![Block::Heading(cx.level, p.title.clone())];
    if let Some(d) = &p.description {
        out.extend(crate::markup::blocks(d));
    }
    let mut coords = vec![b("Coordinates."), t(" ")];
    for (k, i) in crate::math::abridged(p.coordinates.len())
        .into_iter()
        .enumerate()
    {
        if k > 0 {
            coords.push(t(", "));
        }
        match i {
            Some(i) => coords.push(m(sym(&p.coordinates[i].name))),
            None => coords.push(t("…")),
        }
    }
    coords.push(t("."));
    out.push(para(coords));
    let exact_values = p.exact_values();
    let header = vec![
        vec![t("Parameter")],
        vec![t("Value")],
        vec![t("SI value")],
        vec![t("Description")],
    ];
    let rows = p
        .parameters
        .iter()
        .map(|par| {
            let typed = match (&par.value, &par.unit) {
                (Some(v), Some(u)) => vec![m(typed_quantity(&v.text, u))],
                (Some(v), None) => vec![m(exact(&v.value))],
                (None, _) => vec![t("symbolic")],
            };
            let numeric = exact_values
                .get(&par.var)
                .and_then(|x| x.eval_f64(&|_| None));
            let si = match numeric {
                Some(v) => {
                    let unit = par
                        .unit
                        .as_deref()
                        .and_then(|u| units::parse_unit(u).ok())
                        .map(|u| si_unit(u.dims))
                        .filter(|u| u != "1");
                    match unit {
                        Some(u) => vec![m(Math::Row(vec![short(v), Math::Unit(u)]))],
                        None => vec![m(short(v))],
                    }
                }
                None => vec![t("—")],
            };
            let mut desc = par.description.clone().unwrap_or_default();
            if par.implicit {
                desc = format!("{desc} (not declared; symbolic)")
                    .trim()
                    .to_string();
            }
            vec![vec![m(sym(&par.name))], typed, si, vec![t(desc)]]
        })
        .collect();
    out.extend(table(header, rows));
    out
}

/// The question's part of the JSON: the title, description, coordinates and parameters.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The title, as given.
    pub title: String,
    /// The description, as given (Markdown); null without one.
    pub description: Option<String>,
    /// The generalised coordinates, in order: every vector and matrix row follows it.
    pub coordinates: Vec<String>,
    /// Every parameter: declared, derived, or used without being declared.
    pub parameters: Vec<ParameterJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    problem_json(&a.problem)
}

/// The statement's part of the JSON for any problem.
pub(crate) fn problem_json(p: &Problem) -> Fragment {
    let exact_values = p.exact_values();
    let title = p.title.clone();
    let description = p.description.clone();
    let coordinates = super::coordinates(p);
    let parameters = p
        .parameters
        .iter()
        .map(|par| {
            let resolved = exact_values.get(&par.var);
            let numeric = resolved.and_then(|x| x.eval_f64(&|_| None));
            let is_number = resolved.is_some_and(|x| x.vars().iter().all(|v| v.is_numeric()));
            let dims = par
                .unit
                .as_deref()
                .and_then(|u| units::parse_unit(u).ok())
                .map(|u| u.dims);
            ParameterJson {
                name: par.name.clone(),
                value: par.value.as_ref().map(|v| v.text.clone()),
                unit: par.unit.clone(),
                // from the unit typed, else from the dimensional analysis (a derived
                // parameter, or a symbol whose use fixes its dimension)
                si_unit: dims
                    .map(si_unit)
                    .or_else(|| par.dimension.as_ref().map(|d| d.si())),
                exact: resolved.filter(|_| is_number).map(s),
                expression: par
                    .value
                    .as_ref()
                    .filter(|v| par.unit.is_none() && !v.value.is_constant())
                    .map(|v| s(&v.value)),
                numeric,
                description: par.description.clone(),
                declared: !par.implicit,
            }
        })
        .collect();
    Fragment {
        title,
        description,
        coordinates,
        parameters,
    }
}
