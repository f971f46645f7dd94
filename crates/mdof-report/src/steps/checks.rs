//! The self-checks of the answer: residuals of the numeric eigen-solution and of its
//! orthogonality, written as bounds, the agreement of exact and numeric eigenvalues, and
//! the exact verification of the exact mode shapes.

use crate::block::{b, m, para, remark, t, Block, Inline};
use crate::math::{bound, eigen_equation, phi_t};
use crate::note::NoteCode;
use mdof_analysis::{Cut, Lumped};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `self_check`: the checks of the numeric and the exact solution.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct SelfCheckJson {
    /// max |K u - lambda M u| relative, over the numeric modes; null without numbers.
    pub eigen_residual: Option<f64>,
    /// The largest off-diagonal of Phi^T M Phi relative to its diagonal.
    pub orthogonality_mass: Option<f64>,
    /// The largest off-diagonal of Phi^T K Phi relative to its diagonal; null without
    /// numbers.
    pub orthogonality_stiffness: Option<f64>,
    /// The largest relative difference of an exact eigenvalue's value and the numeric one.
    pub exact_vs_numeric: Option<f64>,
    /// Every exact mode shape satisfies (K - lambda M) X = 0 exactly; null without exact modes.
    pub exact_modes_verified: Option<bool>,
    /// Phi^T M Phi and Phi^T K Phi of the exact modes are exactly diagonal; null unless
    /// every mode is exact.
    pub exact_orthogonal: Option<bool>,
}

fn any_exact_mode(a: &Lumped) -> bool {
    a.modes
        .iter()
        .any(|x| x.shape.symbolic.is_some() || x.shape.at_values.is_some())
}

pub(crate) fn blocks(a: &Lumped, _cx: &super::Context) -> Vec<Block> {
    let c = &a.checks;
    let mut items: Vec<Vec<Inline>> = Vec::new();
    let one = super::one_degree::applies(a);
    if let (Some(x), Some(y), false) = (c.orthogonality_mass, c.orthogonality_stiffness, one) {
        items.push(vec![
            t("the numeric modes are orthogonal: the off-diagonal terms of "),
            m(phi_t("M")),
            t(" and "),
            m(phi_t("K")),
            t(" are "),
            m(bound(x.max(y))),
            t(" of the diagonal"),
        ]);
    }
    if let Some(r) = c.eigen_residual {
        items.push(vec![
            t("the numeric modes satisfy "),
            m(eigen_equation()),
            t(" to a relative residual "),
            m(bound(r)),
        ]);
    }
    if let Some(r) = c.exact_vs_numeric {
        items.push(vec![
            t("the exact and numeric eigenvalues agree to "),
            m(bound(r)),
            t(" (relative)"),
        ]);
    }
    if any_exact_mode(a) {
        items.push(if c.exact_modes_verified {
            vec![
                t("the exact mode shapes satisfy "),
                m(eigen_equation()),
                t(" exactly"),
            ]
        } else {
            vec![t("an exact mode shape FAILED its exact check")]
        });
    }
    if let (Some(o), false) = (c.exact_orthogonal, one) {
        items.push(vec![t(if o {
            "the exact modes are exactly M- and K-orthogonal"
        } else {
            "the exact modes are NOT exactly orthogonal"
        })]);
    }
    let mut out = if items.is_empty() {
        Vec::new()
    } else {
        vec![para(vec![b("Self-check.")]), Block::Bullets(items)]
    };
    out.extend(cut_notes(a));
    out
}

/// What the budgets of the exact layer left out besides the frequency equation (which
/// says so itself).
fn cut_notes(a: &Lumped) -> Vec<Block> {
    a.cuts
        .iter()
        .filter_map(|cut| {
            let (paths, message) = match cut {
                Cut::AtValues => (
                    vec!["characteristic_polynomial.at_values", "eigenvalues.exact_value", "mode_shapes.exact_value"],
                    "Solving again exactly with the parameter values substituted exceeds the exact layer's work budget: the results at the values are numeric.",
                ),
                Cut::ModalMatrices => {
                    let mut paths = vec!["modal_mass_exact"];
                    paths.extend(super::gaps::from_exact_shapes(a));
                    (paths, "Forming Phi^T M Phi and Phi^T K Phi exactly exceeds the exact layer's work budget: the modal matrices are numeric.")
                }
                Cut::Methods => (vec!["matrix_iteration", "dunkerley", "rayleigh", "whirling"], "The exact working of matrix iteration and the approximate methods exceeds the exact layer's work budget, so they are not worked here: the natural frequencies above are the determinant method's."),
                Cut::Factorisation | Cut::Expansion => return None,
            };
            Some(remark(NoteCode::BudgetExceeded, &paths, message))
        })
        .collect()
}

/// The self-checks in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The checks of the solution: residuals of the numeric modes, and the exact
    /// verification of the exact ones.
    pub self_check: Option<SelfCheckJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let c = &a.checks;
    let self_check = Some(SelfCheckJson {
        eigen_residual: c.eigen_residual,
        orthogonality_mass: c.orthogonality_mass,
        orthogonality_stiffness: c.orthogonality_stiffness,
        exact_vs_numeric: c.exact_vs_numeric,
        exact_modes_verified: any_exact_mode(a).then_some(c.exact_modes_verified),
        exact_orthogonal: c.exact_orthogonal,
    });
    Fragment { self_check }
}
