//! Benchmarks of the exact layer: the characteristic polynomial of an n-mass chain with
//! every mass and spring distinct, and the linearised n-link pendulum (M, K by Lagrange,
//! then det(K - lambda M)), and the whole analysis of many-symbol chains (each mass and
//! spring a sum of three of sixteen symbols: frequency equation, factors, closed-form
//! roots and modes, under the budgets; `scripts/many_symbols.py` runs SymPy beside it).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};
use mdof_input::diagnostic::Source;
use mdof_input::Problem;
use mdof_model::mechanics::system::linear_system;
use std::hint::black_box;

/// Fixed-fixed chain: k0 - m1 - k1 - m2 - ... - mn - kn.
fn chain_characteristic(n: usize) -> RatFunc {
    let lambda = RatFunc::var(Var::symbol("lambda"));
    let k = |i: usize| RatFunc::symbol(&format!("k{i}"));
    let m = |i: usize| RatFunc::symbol(&format!("m{i}"));
    let pencil = Matrix::from_fn(n, n, |i, j| {
        if i == j {
            k(i).add(&k(i + 1)).sub(&m(i + 1).mul(&lambda))
        } else if i.abs_diff(j) == 1 {
            k(i.max(j)).neg()
        } else {
            RatFunc::zero()
        }
    });
    pencil.det()
}

/// An n-link pendulum with distinct masses and lengths, as a problem file.
pub fn pendulum_problem(n: usize) -> String {
    let mut params = String::from("g = {}\n");
    for i in 1..=n {
        params += &format!("m{i} = {{}}\nL{i} = {{}}\n");
    }
    let mut kinetic = Vec::new();
    let mut potential = Vec::new();
    for i in 1..=n {
        let vx: Vec<String> = (1..=i)
            .map(|j| format!("L{j}*cos(theta{j})*theta{j}'"))
            .collect();
        let vy: Vec<String> = (1..=i)
            .map(|j| format!("L{j}*sin(theta{j})*theta{j}'"))
            .collect();
        kinetic.push(format!(
            "1/2*m{i}*(({})^2 + ({})^2)",
            vx.join(" + "),
            vy.join(" + ")
        ));
        let y: Vec<String> = (1..=i).map(|j| format!("L{j}*cos(theta{j})")).collect();
        potential.push(format!("-m{i}*g*({})", y.join(" + ")));
    }
    let coords: Vec<String> = (1..=n).map(|i| format!("\"theta{i}\"")).collect();
    format!(
        "title = \"{n}-link pendulum\"\ncoordinates = [{}]\n[parameters]\n{params}[energies]\nkinetic = \"{}\"\npotential = \"{}\"\n",
        coords.join(", "),
        kinetic.join(" + "),
        potential.join(" + ")
    )
}

fn pendulum_characteristic(text: &str) -> RatFunc {
    let problem = Problem::parse(Source::new("pendulum.toml", text)).expect("valid problem");
    let system = linear_system(&problem).expect("linearises");
    let lambda = RatFunc::var(Var::symbol("lambda"));
    let lin = system.linear;
    lin.stiffness.sub(&lin.mass.scale(&lambda)).det()
}

fn chain(c: &mut Criterion) {
    let mut group = c.benchmark_group("chain_characteristic_polynomial");
    for n in 2..=8 {
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter(|| black_box(chain_characteristic(n)))
        });
    }
    group.finish();
}

fn pendulum(c: &mut Criterion) {
    let mut group = c.benchmark_group("pendulum_linearised_determinant");
    group.sample_size(10);
    for n in 2..=5 {
        let text = pendulum_problem(n);
        group.bench_with_input(BenchmarkId::from_parameter(n), &text, |b, text| {
            b.iter(|| black_box(pendulum_characteristic(text)))
        });
    }
    group.finish();
}

/// An n-mass chain grounded at both ends whose masses and springs are sums of three of
/// sixteen symbols (`3*a + b + c`), the symbols picked by a fixed stride.
pub fn many_symbol_problem(n: usize) -> String {
    const NAMES: [&str; 16] = [
        "a", "b", "c", "d", "e", "f", "g", "h", "l", "n", "o", "p", "q", "r", "s", "u",
    ];
    let mut next = 0;
    let mut sum = || {
        let picked: Vec<&str> = (0..3).map(|i| NAMES[(next * 5 + i * 7) % 16]).collect();
        next += 1;
        format!("3*{} + {} + {}", picked[0], picked[1], picked[2])
    };
    let masses: Vec<String> = (0..n).map(|_| sum()).collect();
    let springs: Vec<String> = (0..=n).map(|_| sum()).collect();
    let kinetic: Vec<String> = (1..=n)
        .map(|i| format!("1/2*({})*x{i}'^2", masses[i - 1]))
        .collect();
    let mut potential = vec![format!("1/2*({})*x1^2", springs[0])];
    potential.extend((2..=n).map(|i| format!("1/2*({})*(x{i} - x{})^2", springs[i - 1], i - 1)));
    potential.push(format!("1/2*({})*x{n}^2", springs[n]));
    let coords: Vec<String> = (1..=n).map(|i| format!("\"x{i}\"")).collect();
    let params: String = NAMES.iter().map(|s| format!("{s} = {{}}\n")).collect();
    format!(
        "title = \"chain\"\ncoordinates = [{}]\n[parameters]\n{params}[energies]\nkinetic = \"{}\"\npotential = \"{}\"\n",
        coords.join(", "),
        kinetic.join(" + "),
        potential.join(" + ")
    )
}

fn many_symbols(c: &mut Criterion) {
    let mut group = c.benchmark_group("many_symbol_chain_analysis");
    group.sample_size(10);
    for n in [2, 3, 4] {
        let text = many_symbol_problem(n);
        group.bench_with_input(BenchmarkId::from_parameter(n), &text, |b, text| {
            b.iter(|| {
                let problem = Problem::parse(Source::new("chain.toml", text.as_str()))
                    .expect("valid problem");
                black_box(mdof_analysis::analyse(problem).expect("analysed"))
            })
        });
    }
    group.finish();
}

criterion_group!(benches, chain, pendulum, many_symbols);
criterion_main!(benches);
