//! `mdof check` of the example answer files, in process, against an analysis made once:
//! the marking of one file (a correct answer, and one with mistakes whose carried-forward
//! check analyses the student's own matrices).

use criterion::{criterion_group, criterion_main, Criterion};
use mdof_analysis::analyse;
use mdof_check::answers::AnswerFile;
use mdof_check::{check, render};
use mdof_input::Problem;
use std::hint::black_box;

fn check_examples(c: &mut Criterion) {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/problems/answers");
    let mut group = c.benchmark_group("check");
    for name in [
        "three-sledges-correct",
        "three-sledges-mistakes",
        "rotor-in-bearings-s017",
    ] {
        let file = AnswerFile::load(&format!("{dir}/{name}.toml")).expect("valid");
        let problem = format!("{dir}/{}", file.problem.as_ref().expect("named").0);
        let analysis =
            mdof_check::markable(analyse(Problem::load(&problem).expect("valid")).expect("solves"))
                .expect("a lumped model");
        group.bench_function(name, |b| {
            b.iter(|| {
                let r = check(&analysis, &file, None);
                black_box((render::json(&r), render::markdown(&r)))
            })
        });
    }
    group.finish();
}

criterion_group!(benches, check_examples);
criterion_main!(benches);
