//! The receptances of a forced response, every output against every input: the closed form
//! of the damping model used (in the parameters and at the values) beside the numbers of
//! each route, and the checks between them (the routes against each other, the closed
//! forms against the numbers).

use super::closed::ClosedForm;
use super::forms::ClosedForms;
use super::routes::Routes;
use super::sweep::Sweep;
use super::ByRoute;
use super::{DampingModel, Frf, Request};
use crate::Forms;
use faer::c64;
use mdof_algebra::{RatFunc, Var};
use std::collections::HashMap;

/// The closed form at the parameter values, where that differs from the form itself.
pub(super) fn at_values(
    exact: Option<&ClosedForm>,
    values: &HashMap<Var, RatFunc>,
) -> Option<ClosedForm> {
    exact
        .and_then(|e| e.substitute(values))
        .filter(|e| e != exact.expect("present"))
}

/// Every receptance asked for, outputs first: its closed form and each route's numbers.
pub(super) fn receptances(
    values: &HashMap<Var, RatFunc>,
    request: &Request,
    damping: DampingModel,
    forms: &ClosedForms,
    routes: &Routes,
) -> Vec<Frf> {
    let mut frf = Vec::new();
    for (oi, &o) in request.outputs.iter().enumerate() {
        for i in 0..request.inputs.len() {
            let exact = forms.receptance(damping, oi, i);
            let exact_value = at_values(exact.as_ref(), values);
            frf.push(Frf {
                output: o,
                input: i,
                h: Forms {
                    symbolic: exact,
                    at_values: exact_value,
                    numeric: ByRoute::of(
                        routes.direct.as_ref().map(|s| pairs_of(s, i, oi)),
                        routes.modal.as_ref().map(|s| pairs_of(s, i, oi)),
                    ),
                },
            });
        }
    }
    frf
}

fn pairs_of(s: &Sweep, input: usize, output: usize) -> Vec<Option<c64>> {
    s.iter()
        .map(|x| x.as_ref().map(|v| v[input][output]))
        .collect()
}

/// How far the numbers are from each other and from the closed forms.
pub(super) struct Checks {
    /// max |H_direct - H_modal| / |H| over every receptance and frequency.
    pub(super) agreement: Option<f64>,
    /// max |H_closed form - H_numbers| / |H| at sampled frequencies.
    pub(super) exact_check: Option<f64>,
    /// Some frequency makes Z singular (an undamped resonance).
    pub(super) singular: bool,
}

/// The checks of the receptances `frf` at the frequencies `omegas`.
pub(super) fn checks(
    frf: &[Frf],
    omegas: &[f64],
    routes: &Routes,
    value: &dyn Fn(Var) -> Option<f64>,
) -> Checks {
    Checks {
        agreement: routes.agreement(),
        exact_check: exact_check(frf, omegas, value),
        singular: routes.singular(),
    }
}

/// The closed forms against the numbers, at up to 25 frequencies.
fn exact_check(frf: &[Frf], omegas: &[f64], value: &dyn Fn(Var) -> Option<f64>) -> Option<f64> {
    let mut worst: Option<f64> = None;
    let step = (omegas.len() / 25).max(1);
    for f in frf {
        let (Some(e), Some(v)) = (f.h.at_values.as_ref().or(f.h.symbolic.as_ref()), f.values())
        else {
            continue;
        };
        for (idx, w) in omegas.iter().enumerate().step_by(step) {
            if let (Some(x), Some(y)) = (e.eval(*w, value), v[idx]) {
                let s = x.norm().max(y.norm());
                let d = if s == 0.0 { 0.0 } else { (x - y).norm() / s };
                worst = Some(worst.unwrap_or(0.0).max(d));
            }
        }
    }
    worst
}
