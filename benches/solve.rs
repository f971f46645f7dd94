//! A whole `mdof solve` of every library problem, in process: read, derive, solve,
//! build the document and render text and JSON.

use criterion::{criterion_group, criterion_main, Criterion};
use mdof_analysis::analyse;
use mdof_input::Problem;
use std::hint::black_box;

fn solve_all(c: &mut Criterion) {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/problems");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .expect("problems/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    let mut group = c.benchmark_group("solve");
    for path in files {
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let path = path.to_string_lossy().into_owned();
        group.bench_function(&name, |b| {
            b.iter(|| {
                let a = analyse(Problem::load(&path).expect("valid")).expect("solves");
                black_box((mdof::render::text(&a, 6), mdof::render::json(&a)))
            })
        });
    }
    group.finish();
    // the whole pipeline on the README's speed problems
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/problems");
    let mut group = c.benchmark_group("pipeline");
    for name in ["chain6", "pendulum5", "chain30"] {
        let path = format!("{dir}/{name}.toml");
        group.bench_function(name, |b| {
            b.iter(|| {
                let a = analyse(Problem::load(&path).expect("valid")).expect("solves");
                black_box((mdof::render::text(&a, 6), mdof::render::json(&a)))
            })
        });
    }
    group.finish();
}

criterion_group!(benches, solve_all);
criterion_main!(benches);
