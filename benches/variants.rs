//! `mdof variants` in process: the search for nice variants of the library example (each
//! drawn variant parsed, solved and checked exactly) and the writing of its quiz.

use criterion::{criterion_group, criterion_main, Criterion};
use mdof_input::Problem;
use std::hint::black_box;

fn variants(c: &mut Criterion) {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/problems/variants/two-mass-chain.toml"
    );
    let problem = Problem::load(path).expect("valid");
    let mut group = c.benchmark_group("variants");
    group.sample_size(10);
    group.bench_function("choose-10-rational", |b| {
        b.iter(|| {
            black_box(
                mdof_check::variants::choose(&problem, 10, 1)
                    .expect("chosen")
                    .tried,
            )
        })
    });
    let search = mdof_check::variants::choose(&problem, 10, 1).expect("chosen");
    group.bench_function("moodle-quiz-10", |b| {
        b.iter(|| {
            black_box(mdof_check::variants::moodle::quiz(
                &problem,
                &search.variants,
                0.01,
                4,
                1,
            ))
        })
    });
    group.finish();
}

criterion_group!(benches, variants);
criterion_main!(benches);
