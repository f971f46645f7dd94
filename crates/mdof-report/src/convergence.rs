//! The lumping convergence study as text, Markdown (with figures) and JSON.

use super::block::{m, t, Block, Figure, Inline, Table};
use super::figures::LineChart;
use super::math::{number, row, sub, sym, Math, Op};
use super::render::text::Text;
use mdof_model::methods::convergence::Study;
use serde::Serialize;

fn title(s: &Study) -> String {
    format!("Uniform {} beam lumped at N stations", s.support.name())
}

/// The study as plain text, from the same blocks as the Markdown.
pub fn text(studies: &[Study]) -> String {
    Text { digits: 6 }.render(&blocks(studies))
}

/// The studies as blocks: per beam, a table of the coefficients and errors and a chart of
/// C1 against N.
pub fn blocks(studies: &[Study]) -> Vec<Block> {
    let mut out = vec![
        Block::Heading(1, "Lumped-mass beams: convergence to the Euler-Bernoulli frequencies".into()),
        Block::Para(vec![
            t("Each uniform beam is divided into segments; each segment's mass is shared between its end stations (load sharing), supports drop their shares, and the flexibility influence coefficients come from the beam formulas. The natural frequencies are written "),
            m(row(vec![
                sub(sym("omega"), sym("n")),
                Math::Op(Op::Eq),
                sub(sym("C"), sym("n")),
                Math::Root(Box::new(Math::Frac(
                    Box::new(sym("EI")),
                    Box::new(row(vec![sym("m"), Math::Sup(Box::new(sym("L")), Box::new(Math::Int(3)))])),
                ))),
            ])),
            t(" with m the beam's mass; the last row is the exact continuous beam."),
        ]),
    ];
    for s in studies {
        out.push(Block::Heading(2, title(s)));
        let header = vec![
            vec![t("N")],
            vec![m(sym("C1"))],
            vec![t("error")],
            vec![m(sym("C2"))],
            vec![t("error")],
            vec![m(sym("C3"))],
            vec![t("error")],
        ];
        let mut rows: Vec<Vec<Vec<Inline>>> = s
            .rows
            .iter()
            .map(|r| {
                let mut cells = vec![vec![t(r.stations.to_string())]];
                for k in 0..3 {
                    match (r.coefficients.get(k), r.errors.get(k)) {
                        (Some(c), Some(e)) => {
                            cells.push(vec![m(number(*c))]);
                            cells.push(vec![t(format!("{:+.2}%", e * 100.0))]);
                        }
                        _ => {
                            cells.push(vec![t("—")]);
                            cells.push(vec![t("—")]);
                        }
                    }
                }
                cells
            })
            .collect();
        let mut exact: Vec<Vec<Inline>> = vec![vec![t("exact")]];
        for c in s.exact {
            exact.push(vec![m(number(c))]);
            exact.push(vec![t("")]);
        }
        rows.push(exact);
        out.push(Block::Table(Table { header, rows }));
        let points: Vec<(f64, f64)> = s
            .rows
            .iter()
            .filter_map(|r| r.coefficients.first().map(|c| (r.stations as f64, *c)))
            .collect();
        let chart = LineChart {
            series: vec![crate::figures::Series::dotted(&points)],
            reference: Some(s.exact[0]),
            x_label: "stations $N$",
            y_label: "$C1$",
        };
        let name = s.support.key();
        out.push(Block::Figure(Figure {
            name: format!("convergence-{name}"),
            caption: format!("The first frequency coefficient C1 of the lumped {} beam against N; the dashed line is the exact value.", s.support.name()),
            scene: chart.scene(),
        }));
    }
    out
}

#[derive(Serialize)]
struct RowJson {
    stations: usize,
    coefficients: Vec<f64>,
    relative_errors: Vec<f64>,
}

#[derive(Serialize)]
struct StudyJson {
    support: &'static str,
    exact_coefficients: [f64; 3],
    rows: Vec<RowJson>,
}

/// The studies as JSON (`mdof.beam-convergence/1`), pretty-printed.
pub fn json(studies: &[Study]) -> String {
    let v: Vec<StudyJson> = studies
        .iter()
        .map(|s| StudyJson {
            support: s.support.key(),
            exact_coefficients: s.exact,
            rows: s
                .rows
                .iter()
                .map(|r| RowJson {
                    stations: r.stations,
                    coefficients: r.coefficients.clone(),
                    relative_errors: r.errors.clone(),
                })
                .collect(),
        })
        .collect();
    let mut s = serde_json::to_string_pretty(
        &serde_json::json!({"schema": "mdof.beam-convergence/1", "studies": v}),
    )
    .expect("serialisable");
    s.push('\n');
    s
}
