//! The worked solution of a model given by Matrix Market files, step by step: what the
//! files hold, how the modes were found (shift-invert Lanczos) with each one's residual,
//! the modes at the output coordinates, and the forced response by the modal route with
//! its check against the direct route. Numeric only: the steps that need exact matrices say
//! so once, in a note.

use super::{abridged_rows, checks, frequencies, modal, mode_shapes, response, statement};
use super::{Context, Fragments, Step};
use crate::block::{b, m, note, para, prose, remark, t, table, Block, Inline};
use crate::math::{bound, number, sub, sym, text};
use crate::note::NoteCode;
use crate::steps::frequencies::{EigenvalueJson, FrequencyJson};
use crate::steps::mode_shapes::{ModeRowJson, ModeShapesJson};
use mdof_analysis::Sparse;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// What the JSON adds for a model given by files (`sparse`).
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct SparseJson {
    /// Degrees of freedom.
    pub dof: usize,
    /// The files as written in the problem file.
    pub mass_file: String,
    /// The stiffness file as written.
    pub stiffness_file: String,
    /// The damping file as written; null without one.
    pub damping_file: Option<String>,
    /// Stored entries (the lower triangle) of M, K and C.
    pub mass_entries: usize,
    /// Stored entries of K.
    pub stiffness_entries: usize,
    /// Stored entries of C; null without C.
    pub damping_entries: Option<usize>,
    /// `shift-invert block Lanczos` or `dense` (a model too small for Lanczos).
    pub method: String,
    /// sigma in (rad/s)^2: the modes found are those nearest it.
    pub shift: f64,
    /// Whether `[solve] shift` gave it (else just below zero: the lowest modes).
    pub shift_given: bool,
    /// The number of modes asked for (`[solve] modes`).
    pub modes_requested: usize,
    /// ||K phi - lambda M phi|| / ||K phi|| per mode.
    pub residuals: Vec<f64>,
    /// Entries of the LDL^T factor of K - sigma M.
    pub factor_entries: usize,
    /// Applications of (K - sigma M)^-1 M.
    pub solves: usize,
    /// Lanczos restarts.
    pub restarts: usize,
    /// The Lanczos block size.
    pub block_size: usize,
    /// The largest Krylov basis kept.
    pub basis_size: usize,
    /// The response's modal route: how many modes it sums, and its check.
    pub response: Option<SparseResponseJson>,
}

/// `sparse.response`: the modal route of a model given by files.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct SparseResponseJson {
    /// The number of computed modes the modal route sums.
    pub modes_summed: usize,
    /// Whether the residual flexibility of the modes left out is added.
    pub residual_flexibility: bool,
    /// The static correction per receptance (in the order of `response.frf`); null
    /// unless asked.
    pub residual: Option<Vec<f64>>,
    /// The largest off-diagonal of Phi^T C Phi relative to its diagonal, which the modal
    /// route leaves out; null without a damping matrix.
    pub damping_coupling: Option<f64>,
    /// The modal route against the direct route at check frequencies.
    pub checks: Vec<CheckJson>,
    /// Modal damping without a damping matrix: the direct route is not computed.
    pub direct_unavailable: bool,
}

/// An entry of `sparse.response.checks`: the two routes at one frequency.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct CheckJson {
    /// The check frequency in rad/s.
    pub rad_per_s: f64,
    /// The same in Hz.
    pub hz: f64,
    /// Per receptance, in the order of `response.frf`.
    pub modal: Vec<Option<response::PointJson>>,
    /// By the direct route, per receptance in the order of `response.frf` (null where Z is
    /// singular).
    pub direct: Vec<Option<response::PointJson>>,
    /// With the residual flexibility: the modal sum without it; null otherwise.
    pub modal_modes_only: Option<Vec<Option<response::PointJson>>>,
    /// max |H_modal - H_direct| / |H_direct| at this frequency.
    pub difference: Option<f64>,
}

fn name(l: &Sparse, c: usize) -> String {
    l.problem.coordinates[c].name.clone()
}

fn files(l: &Sparse) -> Option<&mdof_input::matrix_market::MatrixFiles> {
    match &l.problem.system {
        mdof_input::schema::System::MatrixFiles(f) => Some(f),
        _ => None,
    }
}

/// A step's blocks for a model given by files.
pub(crate) fn blocks(step: Step, l: &Sparse, cx: &Context) -> Vec<Block> {
    match step {
        Step::Statement => statement::problem_blocks(&l.problem, cx),
        Step::Given => given(l),
        Step::Frequencies => frequencies(l, cx),
        Step::ModeShapes => mode_shapes(l, cx),
        Step::Response => forced(l, cx),
        Step::Checks => checks(l),
        // what needs exact matrices, energies or a derivation: none here (the note of
        // `frequencies` says so once); the problem file refuses the rest (damping ratios,
        // initial conditions, an operating speed, the methods) at their keys
        Step::Sketch
        | Step::Energies
        | Step::Beam
        | Step::Newton
        | Step::Influence
        | Step::ElementEnergies
        | Step::Lagrange
        | Step::Routes
        | Step::Equilibrium
        | Step::MatrixForm
        | Step::OneDegree
        | Step::FrequencyEquation
        | Step::Modal
        | Step::Damping
        | Step::FreeResponse
        | Step::OperatingSpeed
        | Step::Iteration
        | Step::Dunkerley
        | Step::Rayleigh
        | Step::Whirling => Vec::new(),
    }
}

fn given(l: &Sparse) -> Vec<Block> {
    let Some(f) = files(l) else {
        return Vec::new();
    };
    let describe = |what: &str, x: &mdof_input::matrix_market::MatrixFile| -> Vec<Inline> {
        vec![
            t(format!("{what} from ")),
            b(x.path.clone()),
            t(format!(
                " ({} x {}, {}, {} stored entries)",
                x.matrix.n,
                x.matrix.n,
                x.symmetry.name(),
                x.matrix.nnz()
            )),
        ]
    };
    let mut items = vec![t("The matrices are given by Matrix Market files: ")];
    items.extend(describe("M", &f.mass));
    items.push(t("; "));
    items.extend(describe("K", &f.stiffness));
    if let Some(c) = &f.damping {
        items.push(t("; "));
        items.extend(describe("C", c));
    }
    items.push(t(format!(
        ". The degrees of freedom are x1 to x{}, in the order of the rows.",
        l.n
    )));
    let mut out = vec![para(items)];
    let asked = match (&l.problem.options.shift, l.requested_given) {
        (Some(s), _) => format!("Find the {} modes nearest {}.", l.requested, s.text),
        (None, true) => format!("Find the {} lowest modes.", l.requested),
        (None, false) => format!(
            "Find the {} lowest modes (the default; [solve] modes = N asks for N).",
            l.requested
        ),
    };
    out.push(prose(asked));
    out
}

/// The keys a numeric-only model leaves null or empty: every exact form.
const NUMERIC_ONLY: &[&str] = &[
    "characteristic_polynomial",
    "mass_matrix",
    "stiffness_matrix",
    "damping_matrix",
    "forces",
    "equations_of_motion",
    "lagrange",
    "eigenvalues.exact",
    "eigenvalues.exact_value",
    "natural_frequencies.exact",
    "mode_shapes.exact",
    "mode_shapes.exact_value",
    "mode_shapes.unit",
    "modal_mass_exact",
    "modal_stiffness_exact",
    "modal_forces",
    "modal_equations",
    "orthogonality_residual",
    "self_check.orthogonality_stiffness",
    "response.impedance",
    "response.excitations",
    "self_check.exact_vs_numeric",
    "self_check.exact_modes_verified",
    "self_check.exact_orthogonal",
];

fn frequencies(l: &Sparse, cx: &Context) -> Vec<Block> {
    let mut out = vec![Block::Heading(cx.sub(), "Natural frequencies".into())];
    out.push(remark(
        NoteCode::NumericOnly,
        NUMERIC_ONLY,
        "A model given by Matrix Market files is numeric only: there are no exact matrices, no frequency equation and no closed forms; the modes are found in floating point, and checked by their residuals and M-orthogonality.",
    ));
    let e = &l.effort;
    let method = if e.dense {
        "The model is small, so every mode is found densely (Cholesky reduction and the symmetric eigensolver) and the nearest kept.".to_string()
    } else {
        format!(
            "K - sigma M is factorised {} (sparse LDL^T after an approximate-minimum-degree ordering, {} entries in the factor), then shift-invert block Lanczos on (K - sigma M)^-1 M in the M inner product (blocks of {}, a basis of {} vectors, full reorthogonalisation, thick restarts) converged after {} solves and {} restart{}.",
            if l.under_shift.is_some() { "at each shift" } else { "once" }, e.factor_entries, e.block, e.basis, e.solves, e.restarts, if e.restarts == 1 { "" } else { "s" }
        )
    };
    let shift = if l.shift_given {
        format!(
            "The shift is sigma = {} (rad/s)^2.",
            crate::number::sig(l.shift, 6)
        )
    } else if let Some(under) = l.under_shift {
        format!(
            "The modes below zero are found with the shift sigma = {} (rad/s)^2, below every eigenvalue, and the others with sigma just below zero, so the modes found are the lowest, the unstable ones first.",
            crate::number::sig(under, 6)
        )
    } else {
        "The shift sigma is just below zero, so the modes found are the lowest, rigid-body modes included.".to_string()
    };
    out.push(prose(format!("{method} {shift} Each mode is checked by its residual ||K phi - lambda M phi|| / ||K phi||.")));
    if l.below_zero > 0 {
        // the unstable modes' frequencies are null: the note is theirs too
        out.push(remark(
            NoteCode::Unstable,
            &["stability", "natural_frequencies"],
            below_zero(l),
        ));
    }
    let header = vec![
        vec![t("Mode")],
        vec![m(sub(sym("omega"), sym("r"))), t(" (rad/s)")],
        vec![m(sub(sym("f"), sym("r"))), t(" (Hz)")],
        vec![t("modal mass")],
        vec![t("residual")],
    ];
    let rows = l
        .modes
        .iter()
        .enumerate()
        .map(|(r, mode)| {
            let w = mode.omega();
            vec![
                vec![t((r + 1).to_string())],
                w.map_or(vec![t("unstable")], |w| vec![m(number(w))]),
                mode.hz().map_or(vec![t("—")], |f| vec![m(number(f))]),
                vec![m(number(l.modal_mass[r]))],
                vec![m(bound(l.residuals[r]))],
            ]
        })
        .collect();
    out.extend(table(header, abridged_rows(rows)));
    if l.modes.len() > super::LARGE {
        out.push(super::abridged_note(&["natural_frequencies"]));
    }
    out
}

/// What the inertia of K - sigma M just below zero says: how many eigenvalues are
/// negative, and whether the modes found hold them all.
fn below_zero(l: &Sparse) -> String {
    let n = l.below_zero;
    let (are, modes) = if n == 1 {
        ("is", "mode")
    } else {
        ("are", "modes")
    };
    let found = l.eigenvalues.iter().filter(|e| **e < 0.0).count();
    let which = if found == n {
        format!("{} found here", if n == 1 { "it is" } else { "all are" })
    } else {
        format!("{found} of them {} found here (ask for more with [solve] modes, or leave out [solve] shift)", if found == 1 { "is" } else { "are" })
    };
    format!(
        "K is not positive semi-definite: by the inertia of the LDL^T factors of K - sigma M just below zero, {n} eigenvalue{} omega^2 {are} negative, so the equilibrium is unstable ({n} unstable {modes}, without a natural frequency); {which}.",
        if n == 1 { "" } else { "s" }
    )
}

fn mode_shapes(l: &Sparse, cx: &Context) -> Vec<Block> {
    let mut out = vec![Block::Heading(cx.sub(), "Mode shapes".into())];
    if l.shapes.is_none() {
        out.push(note(
            NoteCode::ModesAtOutputs,
            "mode_shapes.modes",
            format!("With {} degrees of freedom the modes are given only at the output coordinates of [response] (mode_shapes.at_outputs), not whole.", l.n),
        ));
    }
    if l.at_outputs.is_empty() {
        return out;
    }
    out.push(prose(format!(
        "The modes at the output coordinates ({}):",
        super::mode_shapes::normalisation_rule(l.problem.options.normalise)
    )));
    let count = l.eigenvalues.len();
    let shown: Vec<usize> = (0..count).take(8).collect();
    let mut header = vec![vec![t("coordinate")]];
    header.extend(shown.iter().map(|r| vec![t(format!("mode {}", r + 1))]));
    let rows = l
        .at_outputs
        .iter()
        .map(|(c, v)| {
            let mut row = vec![vec![m(sym(name(l, *c)))]];
            row.extend(shown.iter().map(|&r| vec![m(number(v[r]))]));
            row
        })
        .collect();
    out.extend(table(header, abridged_rows(rows)));
    if count > shown.len() {
        out.push(prose(format!(
            "The first {} of the {count} modes are shown; every one is in {}.",
            shown.len(),
            super::IN_FULL
        )));
    }
    out
}

fn forced(l: &Sparse, cx: &Context) -> Vec<Block> {
    let (Some(r), Some(x)) = (&l.response, &l.extras) else {
        return Vec::new();
    };
    let mut out = vec![Block::Heading(cx.sub(), "Forced response".into())];
    let mut items = vec![t(format!(
        "The modal route sums exactly the {} computed modes, ",
        x.modes
    ))];
    items.push(m(crate::math::row(vec![
        sub(sym("H"), text("jk")),
        text("(omega) = sum_r phi_jr phi_kr / (m_r (omega_r^2 - omega^2) + j omega c_r)"),
    ])));
    let damping = match (r.damping, x.coupling) {
        (mdof_model::response::DampingModel::Modal, _) => {
            " with c_r = 2 zeta_r omega_r m_r from the modal damping ratios".to_string()
        }
        (_, Some(c)) => format!(
            " with c_r = phi_r^T C phi_r, the diagonal of Phi^T C Phi (its largest off-diagonal, relative, is {}, which the modal route leaves out)",
            crate::number::sig(c, 3)
        ),
        _ => " (undamped: c_r = 0)".to_string(),
    };
    items.push(t(format!("{damping}.")));
    if l.residual_flexibility {
        items.push(t(" The residual flexibility of the modes left out, (K - sigma M)^-1 less the computed modes' part of it, is added at every frequency."));
    }
    out.push(para(items));
    out.push(note(
        NoteCode::Truncated,
        "response.frf.modal",
        format!(
            "The modal route is truncated to the {} computed modes: higher modes are left out{}.",
            x.modes,
            if l.residual_flexibility {
                " except for their static (residual) flexibility"
            } else {
                ""
            }
        ),
    ));
    if x.no_direct {
        out.push(note(
            NoteCode::Truncated,
            "response.frf.direct",
            "The damping is given as modal damping ratios, which have no sparse damping matrix, so the direct route is not computed; give damping = { file = ... } for it.",
        ));
    }
    out.extend(response::numbers::blocks(&l.problem, r, cx));
    out.extend(response::peaks::blocks(&l.problem, r));
    out.extend(check_table(l, r, x));
    out
}

fn check_table(
    l: &Sparse,
    r: &mdof_model::response::Response,
    x: &mdof_model::response::sparse::Extras,
) -> Vec<Block> {
    if x.checks.is_empty() {
        return Vec::new();
    }
    let (_, unit) = response::omega_unit(r);
    let mut out = vec![prose(
        "The truncation error: the modal route against the direct route (a sparse complex LU of Z(omega) = K - omega^2 M + j omega C) at check frequencies, each difference relative to the direct value:",
    )];
    let corrected = x.checks.iter().any(|c| c.uncorrected.is_some());
    let mut header = vec![
        vec![t("FRF")],
        vec![m(sym("omega")), t(format!(" ({unit})"))],
    ];
    if corrected {
        header.push(vec![t("modal, modes only")]);
        header.push(vec![t("difference")]);
        header.push(vec![t("with residual flexibility")]);
    } else {
        header.push(vec![t("modal")]);
    }
    header.push(vec![t("direct")]);
    header.push(vec![t("difference")]);
    let cell = |h: &Option<faer::c64>| match h {
        Some(h) => vec![m(response::complex_number(*h))],
        None => vec![t("unbounded")],
    };
    let diff = |p: &Option<faer::c64>, q: &Option<faer::c64>| match (p, q) {
        (Some(p), Some(q)) if q.norm() > 0.0 => vec![m(number((p - q).norm() / q.norm()))],
        _ => vec![t("—")],
    };
    let mut rows = Vec::new();
    for c in &x.checks {
        for (k, (f, (hm, hd))) in r.frf.iter().zip(&c.values).enumerate() {
            let mut row = vec![
                vec![m(response::frf_name(&l.problem, r, f.output, f.input))],
                vec![m(number(response::in_unit(r, c.omega)))],
            ];
            if let Some(u) = &c.uncorrected {
                row.push(cell(&u[k]));
                row.push(diff(&u[k], hd));
            }
            row.push(cell(hm));
            row.push(cell(hd));
            row.push(diff(hm, hd));
            rows.push(row);
        }
    }
    out.extend(table(header, abridged_rows(rows)));
    out
}

fn checks(l: &Sparse) -> Vec<Block> {
    let worst = l.residuals.iter().copied().fold(0.0, f64::max);
    vec![para(vec![
        b("Checks."),
        t(" The modes are M-orthogonal to "),
        m(bound(l.orthogonality)),
        t(" (the largest off-diagonal of Phi^T M Phi relative to the largest modal mass), and every residual ||K phi - lambda M phi|| / ||K phi|| is "),
        m(bound(worst)),
        t("."),
    ])]
}

/// Every step's part of the JSON for a model given by files: one field per step, so a new
/// step must be placed here too.
pub(crate) fn json(l: &Sparse) -> Fragments {
    let count = l.eigenvalues.len();
    Fragments {
        statement: statement::problem_json(&l.problem),
        frequencies: frequencies::Fragment {
            eigenvalues: l
                .modes
                .iter()
                .map(|mode| EigenvalueJson {
                    exact: None,
                    exact_value: None,
                    value: mode.eigenvalue.numeric,
                    rigid_body: mode.rigid,
                    multiplicity: 1,
                })
                .collect(),
            natural_frequencies: l
                .modes
                .iter()
                .map(|mode| FrequencyJson {
                    exact: None,
                    rad_per_s: mode.omega(),
                    hz: mode.hz(),
                    rpm: mode.rpm(),
                    growth_rate: mode.growth_rate(),
                    group: None,
                    group_coefficient: None,
                })
                .collect(),
            stability: frequencies::stability_json(&l.stability),
        },
        mode_shapes: mode_shapes::Fragment {
            mode_shapes: Some(ModeShapesJson {
                normalisation: l.problem.options.normalise.name().to_string(),
                modes: l.shapes.clone(),
                exact: vec![None; count],
                exact_value: vec![None; count],
                unit: vec![None; count],
                nodes: vec![None; count],
                at_outputs: Some(
                    l.at_outputs
                        .iter()
                        .map(|(c, v)| ModeRowJson {
                            coordinate: name(l, *c),
                            values: v.clone(),
                        })
                        .collect(),
                ),
            }),
        },
        modal: modal::Fragment {
            modal_mass: Some(l.modal_mass.clone()),
            modal_stiffness: Some(l.modal_stiffness.clone()),
            ..Default::default()
        },
        response: response::response_json(&l.problem, l.response.as_ref()),
        checks: checks::Fragment {
            self_check: Some(checks::SelfCheckJson {
                eigen_residual: Some(l.residuals.iter().copied().fold(0.0, f64::max)),
                orthogonality_mass: Some(l.orthogonality),
                orthogonality_stiffness: None,
                exact_vs_numeric: None,
                exact_modes_verified: None,
                exact_orthogonal: None,
            }),
        },
        // as in `blocks`: no exact matrices, energies or derivation, and the problem file
        // refuses what a numeric-only model cannot have
        sketch: Default::default(),
        energies: Default::default(),
        given: Default::default(),
        beam: Default::default(),
        newton: Default::default(),
        influence: Default::default(),
        element_energies: Default::default(),
        lagrange: Default::default(),
        routes: Default::default(),
        equilibrium: Default::default(),
        matrix_form: Default::default(),
        one_degree: Default::default(),
        frequency_equation: Default::default(),
        damping: Default::default(),
        free_response: Default::default(),
        speed: Default::default(),
        iteration: Default::default(),
        dunkerley: Default::default(),
        rayleigh: Default::default(),
        whirling: Default::default(),
    }
}

/// What the JSON adds for a model given by files: the `sparse` key.
pub(crate) fn sparse_json(l: &Sparse) -> SparseJson {
    let f = files(l);
    let two_pi = 2.0 * std::f64::consts::PI;
    SparseJson {
        dof: l.n,
        mass_file: f.map(|f| f.mass.path.clone()).unwrap_or_default(),
        stiffness_file: f.map(|f| f.stiffness.path.clone()).unwrap_or_default(),
        damping_file: f.and_then(|f| f.damping.as_ref().map(|d| d.path.clone())),
        mass_entries: l.entries[0].unwrap_or(0),
        stiffness_entries: l.entries[1].unwrap_or(0),
        damping_entries: l.entries[2],
        method: if l.effort.dense {
            "dense".to_string()
        } else {
            "shift-invert block Lanczos".to_string()
        },
        shift: l.shift,
        shift_given: l.shift_given,
        modes_requested: l.requested,
        residuals: l.residuals.clone(),
        factor_entries: l.effort.factor_entries,
        solves: l.effort.solves,
        restarts: l.effort.restarts,
        block_size: l.effort.block,
        basis_size: l.effort.basis,
        response: l.extras.as_ref().map(|x| SparseResponseJson {
            modes_summed: x.modes,
            residual_flexibility: l.residual_flexibility,
            residual: x.residual.clone(),
            damping_coupling: x.coupling,
            checks: x
                .checks
                .iter()
                .map(|c| CheckJson {
                    rad_per_s: c.omega,
                    hz: c.omega / two_pi,
                    modal: c.values.iter().map(|v| response::point(&v.0)).collect(),
                    direct: c.values.iter().map(|v| response::point(&v.1)).collect(),
                    modal_modes_only: c
                        .uncorrected
                        .as_ref()
                        .map(|u| u.iter().map(response::point).collect()),
                    difference: c.difference,
                })
                .collect(),
            direct_unavailable: x.no_direct,
        }),
    }
}
