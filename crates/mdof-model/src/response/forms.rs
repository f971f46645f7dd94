//! The closed-form stage of a forced response: which closed forms are formed (the direct
//! route's Cramer receptances, the modal route's partial fractions over the exact shapes),
//! why one is absent, and whether the modal sum is the direct closed form exactly.

use super::closed::{self, ClosedForm, Direct, Modal, ModalDampingExact, EXACT_RESPONSE_DOF};
use super::{DampingModel, ExactGap, Request, Setup};
use mdof_algebra::calculus::substitute;
use mdof_algebra::complex::Complex;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};
use std::borrow::Cow;
use std::collections::HashMap;

/// The closed forms of the receptances, by each route, or why they are absent.
pub(super) struct ClosedForms {
    /// Z(omega), det Z and Cramer's receptances.
    pub(super) direct: Option<Direct>,
    /// Why the direct closed forms are absent.
    pub(super) direct_gap: Option<ExactGap>,
    /// The partial fractions over the modes.
    pub(super) modal: Option<Modal>,
    /// The exact shapes the modal forms use, and whether they are at the values.
    pub(super) modal_shapes: Option<(Vec<Vec<RatFunc>>, bool)>,
    /// Why the modal closed forms are absent.
    pub(super) modal_gap: Option<ExactGap>,
    /// The modal sum and the direct closed form are the same function.
    pub(super) modal_verified: Option<bool>,
}

impl ClosedForms {
    /// The closed form of receptance `[output][input]` of the damping model used: the modal
    /// one for modal damping, else the direct one, else the modal one in the parameters.
    pub(super) fn receptance(
        &self,
        damping: DampingModel,
        output: usize,
        input: usize,
    ) -> Option<ClosedForm> {
        match damping {
            DampingModel::Modal => self.modal.as_ref().map(|m| m.frf[output][input].clone()),
            _ => self
                .direct
                .as_ref()
                .map(|d| d.frf[output][input].clone())
                .or_else(|| {
                    self.modal
                        .as_ref()
                        .filter(|_| self.modal_shapes.as_ref().is_some_and(|s| !s.1))
                        .map(|m| m.frf[output][input].clone())
                }),
        }
    }
}

/// The closed forms the request and the damping model call for, from the exact excitations.
pub(super) fn closed_forms(
    setup: &Setup,
    request: &Request,
    damping: DampingModel,
    excitations: &[Vec<Complex>],
) -> ClosedForms {
    let small = setup.linear.mass.rows() <= EXACT_RESPONSE_DOF;
    let (direct, direct_gap) = direct_forms(setup, request, damping, excitations, small);
    let modal = modal_forms(setup, request, damping, excitations, small);
    let modal_verified = match (&direct, &modal.forms, &modal.shapes) {
        (Some(d), Some(m), Some((_, at_values))) => {
            Some(modal_is_direct(d, m, *at_values, setup.exact_values))
        }
        _ => None,
    };
    ClosedForms {
        direct,
        direct_gap,
        modal: modal.forms,
        modal_shapes: modal.shapes,
        modal_gap: modal.gap,
        modal_verified,
    }
}

/// The direct closed forms (needed by the direct route, and by the general damping model
/// as the only closed form), or why not.
fn direct_forms(
    setup: &Setup,
    request: &Request,
    damping: DampingModel,
    excitations: &[Vec<Complex>],
    small: bool,
) -> (Option<Direct>, Option<ExactGap>) {
    if damping == DampingModel::Modal
        || !(request.method.direct() || damping == DampingModel::General)
    {
        return (None, None);
    }
    if !small {
        return (None, Some(ExactGap::TooLarge));
    }
    let lin = setup.linear;
    let direct = closed::direct(
        &lin.mass,
        &lin.damping,
        &lin.stiffness,
        excitations,
        &request.outputs,
    );
    let gap = (direct.is_none() && request.method.direct()).then_some(ExactGap::NoModes);
    (direct, gap)
}

/// The modal closed forms, their shapes and whether those are at the values, or why not.
struct ModalForms {
    forms: Option<Modal>,
    shapes: Option<(Vec<Vec<RatFunc>>, bool)>,
    gap: Option<ExactGap>,
}

impl ModalForms {
    fn absent(gap: Option<ExactGap>) -> ModalForms {
        ModalForms {
            forms: None,
            shapes: None,
            gap,
        }
    }
}

/// The partial fractions over the exact shapes: in the parameters where the shapes are,
/// else at the values.
fn modal_forms(
    setup: &Setup,
    request: &Request,
    damping: DampingModel,
    excitations: &[Vec<Complex>],
    small: bool,
) -> ModalForms {
    if !(request.method.modal() || damping == DampingModel::Modal) {
        return ModalForms::absent(None);
    }
    if !small {
        return ModalForms::absent(Some(ExactGap::TooLarge));
    }
    if damping == DampingModel::General {
        return ModalForms::absent(Some(ExactGap::NonProportional));
    }
    let (shapes, at_values) = match (&setup.shapes, &setup.shapes_at_values) {
        (Some(s), _) => (s.clone(), false),
        (None, Some(s)) => (s.clone(), true),
        _ => return ModalForms::absent(Some(ExactGap::NoModes)),
    };
    let lin = setup.linear;
    let values = setup.exact_values;
    let at = |m: &Matrix| {
        if at_values {
            m.map(|x| substitute(x, values))
        } else {
            m.clone()
        }
    };
    let (mm, cc, kk) = (at(&lin.mass), at(&lin.damping), at(&lin.stiffness));
    let b: Cow<[Vec<Complex>]> = if at_values {
        Cow::Owned(excitations_at(excitations, values))
    } else {
        Cow::Borrowed(excitations)
    };
    let ratios: Option<Vec<RatFunc>> = request
        .modal_damping
        .as_ref()
        .map(|d| d.ratios.iter().cloned().map(RatFunc::constant).collect());
    let how = match &ratios {
        Some(z) => ModalDampingExact::Ratios(z),
        None => ModalDampingExact::Matrix(&cc),
    };
    ModalForms {
        forms: closed::modal(&shapes, &mm, &kk, how, &b, &request.outputs),
        shapes: Some((shapes, at_values)),
        gap: None,
    }
}

fn excitations_at(
    excitations: &[Vec<Complex>],
    values: &HashMap<Var, RatFunc>,
) -> Vec<Vec<Complex>> {
    excitations
        .iter()
        .map(|v| {
            v.iter()
                .map(|x| Complex::new(substitute(&x.re, values), substitute(&x.im, values)))
                .collect()
        })
        .collect()
}

/// Every modal sum is the direct closed form (at the values, when the shapes are).
fn modal_is_direct(
    direct: &Direct,
    modal: &Modal,
    at_values: bool,
    values: &HashMap<Var, RatFunc>,
) -> bool {
    let mut ok = true;
    for (o, row) in modal.frf.iter().enumerate() {
        for (i, form) in row.iter().enumerate() {
            let mut target = direct.frf[o][i].clone();
            if at_values {
                match target.substitute(values) {
                    Some(t) => target = t,
                    None => ok = false,
                }
            }
            ok &= form.same(&target) == Some(true);
        }
    }
    ok
}
