//! The response to the loads given: the steady-state amplitude X = sum H F of each output
//! (in closed form and at every frequency), and at a single forcing frequency the steady
//! state in time, x(t) = a sin(w t) + b cos(w t).

use super::closed;
use super::forms::ClosedForms;
use super::receptances::at_values;
use super::{Amplitude, DampingModel, Frf, Origin, Request, Setup, TimeResponse};
use faer::c64;
use mdof_algebra::calculus::substitute;
use mdof_algebra::complex::Complex;
use mdof_algebra::{RatFunc, Var};
use mdof_input::response::Frequencies;
use std::collections::HashMap;

/// The amplitude of each output under the request's loads (none without loads).
pub(super) fn amplitudes(
    setup: &Setup,
    request: &Request,
    damping: DampingModel,
    excitations: &[Vec<Complex>],
    forms: &ClosedForms,
    frf: &[Frf],
    frequencies: usize,
) -> Vec<Amplitude> {
    if request.load.is_empty() {
        return Vec::new();
    }
    let load_vector = load_vector(&request.load, excitations, setup.linear.mass.rows());
    let loads = numeric_loads(&request.load, setup.value);
    request
        .outputs
        .iter()
        .map(|&o| {
            let exact = match damping {
                DampingModel::Modal => match (&forms.modal, &forms.modal_shapes) {
                    (Some(md), Some((shapes, _))) => {
                        closed::modal_amplitude(shapes, md, o, &request.load)
                    }
                    _ => None,
                },
                _ => forms
                    .direct
                    .as_ref()
                    .and_then(|d| closed::amplitude(d, o, &load_vector)),
            };
            let exact_value = at_values(exact.as_ref(), setup.exact_values);
            let values = loads
                .as_ref()
                .and_then(|loads| superposed(loads, frf, o, frequencies));
            Amplitude {
                output: o,
                exact,
                exact_value,
                values,
            }
        })
        .collect()
}

/// F = sum of the loads times their inputs' excitations, one entry per coordinate.
fn load_vector(load: &[(usize, Complex)], excitations: &[Vec<Complex>], n: usize) -> Vec<Complex> {
    (0..n)
        .map(|a| {
            load.iter().fold(Complex::zero(), |s, (i, f)| {
                s.add(&excitations[*i][a].mul(f))
            })
        })
        .collect()
}

/// The loads in numbers, None without every value.
fn numeric_loads(
    load: &[(usize, Complex)],
    value: &dyn Fn(Var) -> Option<f64>,
) -> Option<Vec<(usize, c64)>> {
    load.iter()
        .map(|(i, f)| Some((*i, c64::new(f.re.eval_f64(value)?, f.im.eval_f64(value)?))))
        .collect()
}

/// X = sum H F of output `o` at each of the `frequencies`, None where a receptance has no
/// value; absent when a loaded input's receptance has no numbers.
fn superposed(
    loads: &[(usize, c64)],
    frf: &[Frf],
    o: usize,
    frequencies: usize,
) -> Option<Vec<Option<c64>>> {
    let pairs: Vec<&Frf> = frf.iter().filter(|f| f.output == o).collect();
    (0..frequencies)
        .map(|k| {
            let mut s = c64::new(0.0, 0.0);
            for (i, f) in loads {
                let h = pairs.iter().find(|p| p.input == *i)?.values()?;
                match h[k] {
                    Some(h) => s += h * f,
                    None => return Some(None),
                }
            }
            Some(Some(s))
        })
        .collect()
}

/// The steady state in time of each amplitude, at a single forcing frequency (the harmonic
/// forces' Omega, or a list of one frequency); none otherwise.
pub(super) fn time_responses(
    setup: &Setup,
    request: &Request,
    amplitudes: &[Amplitude],
) -> Vec<TimeResponse> {
    let single = match (&request.forcing, &request.frequencies.values) {
        (Some(w), _) => Some(w.clone()),
        (None, Frequencies::List(v)) if v.len() == 1 => Some(v[0].clone()),
        _ => None,
    };
    let Some(w) = single.filter(|_| !amplitudes.is_empty()) else {
        return Vec::new();
    };
    let sine = request.origin == Origin::Forces;
    amplitudes
        .iter()
        .map(|a| time_response(a, &w, sine, setup))
        .collect()
}

/// x(t) from the amplitude at the forcing frequency: Im(X e^{j w t}) for sine forcing,
/// Re(X e^{j w t}) for e^{j w t} forcing.
fn time_response(a: &Amplitude, w: &RatFunc, sine: bool, setup: &Setup) -> TimeResponse {
    let o = closed::omega();
    let chosen = match (&a.exact_value, &a.exact) {
        (Some(f), _) => Some((f, substitute(w, setup.exact_values))),
        (None, Some(f)) => Some((f, w.clone())),
        _ => None,
    };
    let exact = chosen.and_then(|(f, w)| {
        let at_w: HashMap<Var, RatFunc> = [(o, w.clone())].into_iter().collect();
        let f = f.substitute(&at_w)?;
        let x = f.combined()?;
        let z = x.num.div(&x.den)?;
        let t = RatFunc::var(Var::symbol("t"));
        let wt = w.mul(&t);
        let (s, c) = (
            mdof_algebra::elementary::sin(&wt),
            mdof_algebra::elementary::cos(&wt),
        );
        Some(if sine {
            z.re.mul(&s).add(&z.im.mul(&c))
        } else {
            z.re.mul(&c).sub(&z.im.mul(&s))
        })
    });
    let phasor = a.values.as_ref().and_then(|v| v.first().copied().flatten());
    TimeResponse {
        output: a.output,
        exact,
        amplitude: phasor.map(|x| x.norm()),
        phase: phasor.map(|x| x.arg()),
        phasor,
    }
}
