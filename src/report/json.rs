//! The JSON rendering (schema `mdof.solution/1`): exact expressions as strings in the
//! problem-file syntax (they parse back with the same parser), numbers as numbers,
//! null where there is no closed form or no value.

use super::document::{equations_of_motion, Document, Step};
use super::text::equation_text;
use crate::algebra::matrix::Matrix;
use crate::algebra::print::{self, Printer, Style};
use crate::algebra::{Poly, RatFunc};
use crate::analysis::Analysis;
use serde::Serialize;
use std::collections::BTreeMap;

pub const SCHEMA: &str = "mdof.solution/1";

#[derive(Serialize)]
struct Parameter {
    name: String,
    value: Option<String>,
    exact: Option<String>,
    numeric: Option<f64>,
    unit: Option<String>,
    description: Option<String>,
}

#[derive(Serialize)]
struct Characteristic {
    variable: String,
    expanded: String,
    factored: String,
    content: String,
    factors: Vec<FactorJson>,
}

#[derive(Serialize)]
struct FactorJson {
    factor: String,
    multiplicity: u32,
    irreducible: bool,
}

#[derive(Serialize)]
struct Eigenvalue {
    exact: Option<String>,
    exact_value: Option<String>,
    value: Option<f64>,
    rigid_body: bool,
}

#[derive(Serialize)]
struct Frequency {
    rad_per_s: Option<f64>,
    hz: Option<f64>,
    rpm: Option<f64>,
}

#[derive(Serialize)]
struct ModeShapes {
    normalisation: String,
    modes: Option<Vec<Vec<f64>>>,
    exact: Vec<Option<Vec<String>>>,
    exact_value: Vec<Option<Vec<String>>>,
}

#[derive(Serialize)]
struct Residual {
    mass: f64,
    stiffness: f64,
}

#[derive(Serialize)]
struct Lagrange {
    coordinate: String,
    #[serde(rename = "dT_dqdot")]
    momentum: String,
    #[serde(rename = "d_dt_dT_dqdot")]
    momentum_rate: String,
    #[serde(rename = "dT_dq")]
    kinetic_gradient: String,
    #[serde(rename = "dU_dq")]
    potential_gradient: String,
    #[serde(rename = "dD_dqdot")]
    dissipation_gradient: String,
    #[serde(rename = "Q")]
    force: String,
    equation: String,
}

#[derive(Serialize)]
struct Speed {
    text: String,
    rad_per_s: f64,
    hz: f64,
    ratios: Vec<Option<f64>>,
    nearest_mode: usize,
    margin: f64,
    safe: bool,
}

#[derive(Serialize)]
struct SelfCheck {
    eigen_residual: Option<f64>,
    exact_vs_numeric: Option<f64>,
    exact_modes_verified: bool,
}

#[derive(Serialize)]
struct Solution {
    schema: &'static str,
    title: String,
    description: Option<String>,
    coordinates: Vec<String>,
    parameters: Vec<Parameter>,
    lagrange: Vec<Lagrange>,
    equilibrium: BTreeMap<String, String>,
    mass_matrix: Vec<Vec<String>>,
    stiffness_matrix: Vec<Vec<String>>,
    damping_matrix: Vec<Vec<String>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    flexibility_matrix: Option<Vec<Vec<String>>>,
    forces: Vec<String>,
    equations_of_motion: Vec<String>,
    characteristic_polynomial: Characteristic,
    eigenvalues: Vec<Eigenvalue>,
    natural_frequencies: Vec<Frequency>,
    mode_shapes: ModeShapes,
    modal_mass: Option<Vec<f64>>,
    modal_stiffness: Option<Vec<f64>>,
    orthogonality_residual: Option<Residual>,
    #[serde(skip_serializing_if = "Option::is_none")]
    operating_speed: Option<Speed>,
    self_check: SelfCheck,
}

fn strings(m: &Matrix) -> Vec<Vec<String>> {
    m.to_rows()
        .iter()
        .map(|r| r.iter().map(print::text).collect())
        .collect()
}

fn t(f: &RatFunc) -> String {
    print::text(f)
}

pub fn render(a: &Analysis, doc: &Document) -> String {
    let p = &a.problem;
    let lin = &a.system.linear;
    let parameters = doc
        .steps
        .iter()
        .find_map(|s| match s {
            Step::Statement { parameters, .. } => Some(parameters),
            _ => None,
        })
        .map(|rows| {
            rows.iter()
                .map(|r| Parameter {
                    name: r.name.clone(),
                    value: r.typed.clone(),
                    exact: r.exact.as_ref().map(t),
                    numeric: r.numeric,
                    unit: r.unit.clone(),
                    description: r.description.clone(),
                })
                .collect()
        })
        .unwrap_or_default();
    let lagrange = match &a.system.derivation {
        Some(d) => p
            .coordinates
            .iter()
            .zip(&d.terms)
            .map(|(c, x)| Lagrange {
                coordinate: c.name.clone(),
                momentum: t(&x.momentum),
                momentum_rate: t(&x.momentum_rate),
                kinetic_gradient: t(&x.kinetic_gradient),
                potential_gradient: t(&x.potential_gradient),
                dissipation_gradient: t(&x.dissipation_gradient),
                force: t(&x.force),
                equation: format!("{} = {}", t(&x.lhs), t(&x.force)),
            })
            .collect(),
        None => Vec::new(),
    };
    let equilibrium = match &a.system.derivation {
        Some(d) => p
            .coordinates
            .iter()
            .zip(&d.equilibrium)
            .map(|(c, v)| (c.name.clone(), t(v)))
            .collect(),
        None => p
            .coordinates
            .iter()
            .map(|c| (c.name.clone(), "0".to_string()))
            .collect(),
    };
    let printer = Printer::with_main(Style::Text, a.lambda);
    let factors: Vec<(Poly, u32)> = a
        .factored
        .factors
        .iter()
        .map(|f| (f.poly.clone(), f.multiplicity))
        .collect();
    let characteristic = Characteristic {
        variable: "lambda".into(),
        expanded: printer.ratfunc(&a.characteristic),
        factored: printer.product(&a.factored.content, &factors),
        content: t(&a.factored.content),
        factors: a
            .factored
            .factors
            .iter()
            .map(|f| FactorJson {
                factor: printer.poly(&f.poly),
                multiplicity: f.multiplicity,
                irreducible: f.irreducible,
            })
            .collect(),
    };
    let all_numeric = a.modes.iter().all(|m| m.shape.is_some()) && !a.modes.is_empty();
    let solution = Solution {
        schema: SCHEMA,
        title: p.title.clone(),
        description: p.description.clone(),
        coordinates: p.coordinates.iter().map(|c| c.name.clone()).collect(),
        parameters,
        lagrange,
        equilibrium,
        mass_matrix: strings(&lin.mass),
        stiffness_matrix: strings(&lin.stiffness),
        damping_matrix: strings(&lin.damping),
        flexibility_matrix: a.system.flexibility.as_ref().map(strings),
        forces: lin.forces.iter().map(t).collect(),
        equations_of_motion: equations_of_motion(a).iter().map(equation_text).collect(),
        characteristic_polynomial: characteristic,
        eigenvalues: a
            .modes
            .iter()
            .map(|m| Eigenvalue {
                exact: m.exact_eigenvalue.as_ref().map(t),
                exact_value: m.exact_value.as_ref().map(t),
                value: m.eigenvalue,
                rigid_body: m.rigid,
            })
            .collect(),
        natural_frequencies: a
            .modes
            .iter()
            .map(|m| Frequency {
                rad_per_s: m.omega(),
                hz: m.hz(),
                rpm: m.rpm(),
            })
            .collect(),
        mode_shapes: ModeShapes {
            normalisation: a.normalisation().name().into(),
            modes: all_numeric.then(|| {
                a.modes
                    .iter()
                    .map(|m| m.shape.clone().expect("checked"))
                    .collect()
            }),
            exact: a
                .modes
                .iter()
                .map(|m| m.exact_shape.as_ref().map(|s| s.iter().map(t).collect()))
                .collect(),
            exact_value: a
                .modes
                .iter()
                .map(|m| {
                    m.exact_shape_value
                        .as_ref()
                        .map(|s| s.iter().map(t).collect())
                })
                .collect(),
        },
        modal_mass: a.solution.as_ref().map(|s| s.modal_mass.clone()),
        modal_stiffness: a.solution.as_ref().map(|s| s.modal_stiffness.clone()),
        orthogonality_residual: a.solution.as_ref().map(|s| Residual {
            mass: s.orthogonality_mass,
            stiffness: s.orthogonality_stiffness,
        }),
        operating_speed: a.speed.as_ref().map(|s| Speed {
            text: s.text.clone(),
            rad_per_s: s.rad_per_s,
            hz: s.rad_per_s / (2.0 * std::f64::consts::PI),
            ratios: s.ratios.clone(),
            nearest_mode: s.nearest + 1,
            margin: s.margin,
            safe: s.safe,
        }),
        self_check: SelfCheck {
            eigen_residual: a.checks.eigen_residual,
            exact_vs_numeric: a.checks.exact_vs_numeric,
            exact_modes_verified: a.checks.exact_modes_verified,
        },
    };
    let mut s = serde_json::to_string_pretty(&solution).expect("serialisable");
    s.push('\n');
    s
}
