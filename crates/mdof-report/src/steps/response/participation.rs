//! The participation of the modes in a base motion: the influence vector, the
//! participation factors and the effective modal masses, which sum to the total mass.

use super::input_name;
use crate::block::{m, note, para, t, table, Block, Line};
use crate::math::{
    bound, frac, named_matrix, named_vector, number, op, paren, row, sub, sup, sym, text, Math, Op,
};
use crate::note::NoteCode;
use crate::steps::{abridged_rows, presentable};
use mdof_model::response::Response;

pub(super) fn blocks(r: &Response) -> Vec<Block> {
    let mut out = Vec::new();
    for p in &r.participation {
        let h = input_name(r, p.input);
        out.push(para(vec![
            t("Participation of the modes in the base motion "),
            m(h.clone()),
            t(": the influence vector "),
            m(row(vec![
                sym("iota"),
                op(Op::Eq),
                sup(named_matrix("K"), Math::Int(-1)),
                sub(named_vector("b"), h.clone()),
            ])),
            t(" is the static motion for a unit base displacement, "),
            m(row(vec![
                sub(sym("Gamma"), sym("r")),
                op(Op::Eq),
                frac(
                    row(vec![
                        sup(
                            sub(sym("phi"), sym("r")),
                            Math::Notation(crate::math::Notation::Transpose),
                        ),
                        named_matrix("M"),
                        sym("iota"),
                    ]),
                    sub(sym("m"), sym("r")),
                ),
            ])),
            t(" and the effective modal mass "),
            m(row(vec![
                sub(sym("m"), text("eff,r")),
                op(Op::Eq),
                frac(
                    sup(
                        paren(row(vec![
                            sup(
                                sub(sym("phi"), sym("r")),
                                Math::Notation(crate::math::Notation::Transpose),
                            ),
                            named_matrix("M"),
                            sym("iota"),
                        ])),
                        Math::Int(2),
                    ),
                    sub(sym("m"), sym("r")),
                ),
            ])),
            t(":"),
        ]));
        if let Some(iota) = p
            .influence
            .symbolic
            .as_ref()
            .filter(|v| v.iter().all(presentable))
        {
            out.push(Block::Display(vec![Line::eq(
                sym("iota"),
                crate::math::tuple(iota),
            )]));
        } else if let Some(iota) = &p.influence.numeric {
            out.push(Block::Display(vec![Line::eq(
                sym("iota"),
                crate::math::number_tuple(iota),
            )]));
        }
        if let (Some(g), Some(me)) = (&p.factors.numeric, &p.effective_masses) {
            let header = vec![
                vec![t("Mode")],
                vec![m(sub(sym("Gamma"), sym("r")))],
                vec![m(sub(sym("m"), text("eff,r")))],
                vec![t("share")],
            ];
            let total = p.total.unwrap_or(0.0);
            let rows = g
                .iter()
                .zip(me)
                .enumerate()
                .map(|(k, (g, e))| {
                    vec![
                        vec![t((k + 1).to_string())],
                        vec![m(number(*g))],
                        vec![m(number(*e))],
                        if total > 0.0 {
                            vec![t(format!("{} %", crate::number::sig(100.0 * e / total, 3)))]
                        } else {
                            vec![t("—")]
                        },
                    ]
                })
                .collect();
            out.extend(table(header, abridged_rows(rows)));
            if let Some(tot) = p.total {
                let sum: f64 = me.iter().sum();
                out.push(para(vec![
                    t("Check: the effective masses sum to "),
                    m(number(sum)),
                    t(", which is "),
                    m(row(vec![
                        sup(
                            sym("iota"),
                            Math::Notation(crate::math::Notation::Transpose),
                        ),
                        named_matrix("M"),
                        sym("iota"),
                        op(Op::Eq),
                        number(tot),
                    ])),
                    t(" (to a relative difference "),
                    m(bound(
                        ((sum - tot) / tot.abs().max(f64::MIN_POSITIVE)).abs(),
                    )),
                    t(")."),
                ]));
            }
        } else {
            out.push(note(
                NoteCode::NoValues,
                "response.base_excitation.participation_factors",
                "Some parameters have no value, so the participation factors are not given in numbers.",
            ));
        }
    }
    out
}
