//! Why the forced response's part of the JSON has a null or an empty list that the worked
//! solution's notes do not explain: a route the problem's `method` did not ask for, the
//! closed forms not formed (and why), no values, and what a sweep or a driving point
//! alone gives (peaks, half-power points, anti-resonances).

use super::gaps::missing_values;
use crate::note::NoteCode;
use mdof_analysis::Lumped;
use mdof_input::response::Method;
use mdof_model::response::{DampingModel, ExactGap, Response};

type Why = Option<(NoteCode, String, String)>;

/// The reason for one path under `response`, or None when it is not known.
pub(crate) fn explain(a: &Lumped, path: &str) -> Why {
    let r = a.response.as_ref()?;
    let at = |code, message: &str| Some((code, path.to_string(), message.to_string()));
    let key = path.strip_prefix("response.")?;
    match key {
        "frf.modal" | "frf.modal_terms" | "modal_closed_form_verified"
            if r.request.method == Method::Direct => at(
            NoteCode::NotRequested,
            "The problem asks for the direct route only (`method = \"direct\"`, the route harmonic forces take): the modal route is not worked.",
        ),
        "frf.direct" | "exact_check" if r.request.method == Method::Modal => at(
            NoteCode::NotRequested,
            "The problem asks for the modal route only (`method = \"modal\"`): the direct route is not worked.",
        ),
        "agreement" if r.request.method != Method::Both => at(
            NoteCode::NotRequested,
            "The agreement of the two routes needs both (`method = \"both\"`).",
        ),
        "impedance" | "frf.exact" | "frf.exact_value" | "frf.modal_terms" | "exact_check" | "modal.mass_exact"
        | "modal.stiffness_exact" | "modal.damping_exact" | "modal_closed_form_verified"
        | "base_excitation.participation_factors_exact" => closed_forms(a, r, path),
        "antiresonances.omega_squared_exact" => at(
            NoteCode::NotApplicable,
            if r.damping == DampingModel::None {
                "An anti-resonance whose frequency has no closed form is found in numbers."
            } else {
                "With damping an anti-resonance is a minimum of |H| found in the numbers, not a root of the cofactor of Z: it has no exact form."
            },
        ),
        "peaks" => peaks(a, r, path),
        "peaks.lower_rad_per_s" | "peaks.upper_rad_per_s" | "peaks.bandwidth_rad_per_s"
        | "peaks.damping_ratio_estimate" => at(
            NoteCode::NotApplicable,
            "The curve does not fall to |H|max/sqrt(2) on that side of the peak inside the frequencies of the sweep, so a half-power point and what is built from it are not found.",
        ),
        "antiresonances" => antiresonances(a, r, path),
        "amplitudes" => at(
            NoteCode::NotRequested,
            "The problem gives no force amplitudes (`force` in `[response]`), so there are no steady-state amplitudes X = H F.",
        ),
        _ => missing_values(a, path, "the response's numbers"),
    }
}

/// Why the closed forms (or the quantities built from exact modes) are absent.
fn closed_forms(a: &Lumped, r: &Response, path: &str) -> Why {
    let modal = path.contains("modal") || path.contains("participation");
    let gap = if modal {
        r.modal_gap.or(r.direct_gap)
    } else {
        r.direct_gap.or(r.modal_gap)
    };
    let (code, message) = match gap {
        Some(ExactGap::TooLarge) => (
            NoteCode::BudgetExceeded,
            "The system has more coordinates than the closed forms of the response are formed for: they are given in numbers.",
        ),
        Some(ExactGap::NonProportional) => (
            NoteCode::DampingCouples,
            "The damping is not proportional: the modal closed forms need the complex modes, which are found in numbers.",
        ),
        Some(ExactGap::NoModes) => (
            NoteCode::NoClosedForm,
            "Not every mode has a closed form, so the closed forms built from the modes are given in numbers.",
        ),
        None if modal && r.request.method == Method::Direct => (
            NoteCode::NotRequested,
            "The problem asks for the direct route only: the modal quantities are not formed exactly.",
        ),
        None if modal && r.modal_shapes.as_ref().is_some_and(|s| s.1) => (
            NoteCode::NoClosedForm,
            "The modes have closed forms only at the parameter values, so the modal quantities are given in numbers.",
        ),
        None => return missing_values(a, path, "the closed forms at the values"),
    };
    Some((code, path.to_string(), message.to_string()))
}

/// Why there are no peaks.
fn peaks(a: &Lumped, r: &Response, path: &str) -> Why {
    let message = if r.damping == DampingModel::None {
        (NoteCode::Undamped, "An undamped system's receptances are unbounded at the natural frequencies: there are no finite peaks.")
    } else if r.spacing.is_none() || r.omegas.len() < 3 {
        (NoteCode::NotApplicable, "The response is asked at single frequencies, not over a sweep, so there are no peaks to find.")
    } else if !a.numeric || r.omegas.is_empty() {
        return missing_values(a, path, "the peaks");
    } else {
        (
            NoteCode::NotApplicable,
            "No receptance has a maximum inside the frequencies of the sweep.",
        )
    };
    Some((message.0, path.to_string(), message.1.to_string()))
}

/// Why there are no anti-resonances.
fn antiresonances(a: &Lumped, r: &Response, path: &str) -> Why {
    let driving = r.request.inputs.iter().any(|i| {
        matches!(i.kind, mdof_input::response::InputKind::Force(c) if r.request.outputs.contains(&c))
    });
    let message = if a.system.linear.mass.rows() < 2 {
        "With one coordinate the receptance has no zeros: there are no anti-resonances."
    } else if !driving {
        "Anti-resonances are the zeros of a driving-point receptance (the response where the force acts): no input is a force at an output coordinate."
    } else if r.damping != DampingModel::None && (r.spacing.is_none() || r.omegas.len() < 3) {
        "With damping an anti-resonance is a minimum of |H| over a sweep: at single frequencies there is none to find."
    } else {
        "The driving-point receptances have no zero (undamped) or minimum (damped) inside the frequencies."
    };
    Some((
        NoteCode::NotApplicable,
        path.to_string(),
        message.to_string(),
    ))
}
