//! Large sparse models: a clamped plane grid of 100 x 100 lumped masses on springs (10,000
//! degrees of freedom, a five-point stencil, unequal masses), its 30 lowest modes by
//! shift-invert block Lanczos, a 200-point modal FRF at two outputs over those modes, and
//! the direct route (a sparse complex LU of Z(omega) per frequency) at 4 frequencies.
//! `python3 scripts/large_vs_scipy.py` measures the same work at 100,000 DOF beside SciPy.

use criterion::{criterion_group, criterion_main, Criterion};
use mdof_algebra::poly::Q;
use mdof_algebra::RatFunc;
use mdof_input::response::{Frequencies, FrequencySpec, Input, InputKind, Method};
use mdof_input::schema::Loc;
use mdof_model::modal::eigen::Scaling;
use mdof_model::modal::sparse::{self, Lower};
use mdof_model::response::sparse as frf;
use mdof_model::response::{Origin, Request};
use std::hint::black_box;
use std::time::Duration;

const SIDE: usize = 100;

type Csc = (Vec<usize>, Vec<usize>, Vec<f64>);

/// K (lower triangle) and lumped M of the grid, clamped along its first column.
fn grid() -> (Csc, Csc) {
    let n = SIDE * SIDE;
    let id = |i: usize, j: usize| i * SIDE + j;
    let (mut kc, mut kr, mut kv) = (vec![0], Vec::new(), Vec::new());
    for i in 0..SIDE {
        for j in 0..SIDE {
            let rate = |a: usize, b: usize| {
                1.0e6 * (1.0 + 0.3 * ((0.7 * a as f64) + 1.3 * b as f64).sin())
            };
            let mut diagonal = rate(i, j) + if i + 1 < SIDE { rate(i + 1, j) } else { 0.0 };
            diagonal += if j + 1 < SIDE { rate(i, j + 1) } else { 0.0 };
            diagonal += if j > 0 { rate(i, j - 1) } else { 0.0 };
            kr.push(id(i, j));
            kv.push(diagonal);
            if j + 1 < SIDE {
                kr.push(id(i, j + 1));
                kv.push(-rate(i, j + 1));
            }
            if i + 1 < SIDE {
                kr.push(id(i + 1, j));
                kv.push(-rate(i + 1, j));
            }
            kc.push(kr.len());
        }
    }
    let mass = (
        (0..=n).collect(),
        (0..n).collect(),
        (0..n)
            .map(|k| 1.0 + 0.2 * (0.9 * (k / SIDE) as f64 + 0.4 * (k % SIDE) as f64).cos())
            .collect(),
    );
    ((kc, kr, kv), mass)
}

fn lower(c: &Csc) -> Lower<'_> {
    Lower {
        n: c.0.len() - 1,
        col_ptr: &c.0,
        row_idx: &c.1,
        values: &c.2,
    }
}

fn request(method: Method, frequencies: Frequencies) -> Request {
    let loc = Loc {
        key: "response".into(),
        span: 0..1,
        content_start: None,
    };
    let n = SIDE * SIDE;
    Request {
        origin: Origin::Section,
        inputs: vec![Input {
            name: format!("x{n}"),
            kind: InputKind::Force(n - 1),
            loc,
        }],
        outputs: vec![n - 1, n / 2],
        frequencies: FrequencySpec {
            values: frequencies,
            in_hz: false,
            loc: None,
        },
        method,
        modal_damping: None,
        load: Vec::new(),
        forcing: None,
        rest: Vec::new(),
        nyquist: false,
    }
}

fn bench(c: &mut Criterion) {
    let (k, m) = grid();
    let (mass, stiffness) = (lower(&m), lower(&k));
    // Rayleigh damping C = 0.1 M + 1e-5 K, on K's pattern (which holds the diagonal first)
    let mut cv: Vec<f64> = k.2.iter().map(|v| 1.0e-5 * v).collect();
    for j in 0..SIDE * SIDE {
        cv[k.0[j]] += 0.1 * m.2[j];
    }
    let damping = Lower {
        values: &cv,
        ..stiffness
    };
    let ask = sparse::Request {
        count: 30,
        shift: None,
        scaling: Scaling::UnitModalMass,
    };
    let mut group = c.benchmark_group("large");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(20));
    group.bench_function("30 modes of 10,000 DOF", |b| {
        b.iter(|| black_box(sparse::solve(mass, stiffness, ask, &mut |_, _| {}).unwrap()))
    });
    let (modes, factor) = sparse::solve(mass, stiffness, ask, &mut |_, _| {}).unwrap();
    let setup = frf::Setup {
        mass,
        stiffness,
        damping: Some(damping),
        eigenvalues: &modes.eigenvalues,
        modes: modes.modes.as_ref(),
        modal_mass: &modes.modal_mass,
        shift: modes.shift,
        factor: &factor,
        threads: 1,
    };
    let w = |x: f64| {
        RatFunc::constant(Q::from_integer(((x * 1000.0) as i64).into()))
            .div(&RatFunc::constant(Q::from_integer(1000.into())))
            .expect("non-zero")
    };
    let top = modes.eigenvalues[29].sqrt();
    let sweep = Frequencies::Sweep {
        from: w(top / 20.0),
        to: w(top),
        points: 200,
        spacing: mdof_input::response::Spacing::Log,
    };
    group.bench_function("200-point modal FRF at 2 outputs", |b| {
        b.iter(|| {
            black_box(frf::solve(&setup, request(Method::Modal, sweep.clone()), false, 0).unwrap())
        })
    });
    let four = Frequencies::List((1..=4).map(|i| w(top * i as f64 / 5.0)).collect());
    group.bench_function("direct route at 4 frequencies (1 thread)", |b| {
        b.iter(|| {
            black_box(frf::solve(&setup, request(Method::Direct, four.clone()), false, 0).unwrap())
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
