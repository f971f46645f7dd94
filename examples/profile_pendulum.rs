use mdof::algebra::{RatFunc, Var};
use mdof::diagnostic::Source;
use mdof::mechanics::system::linear_system;
use mdof::model::Problem;
use std::time::Instant;
include!("/tmp/pp.rs");
fn main() {
    let text = pendulum_problem(5);
    let t0 = Instant::now();
    let problem = Problem::parse(Source::new("p.toml", text.as_str())).unwrap();
    let t1 = Instant::now();
    let system = linear_system(&problem).unwrap();
    let t2 = Instant::now();
    let lambda = RatFunc::var(Var::symbol("lambda"));
    let lin = system.linear;
    let d = lin.stiffness.sub(&lin.mass.scale(&lambda)).det();
    let t3 = Instant::now();
    println!("parse {:?} derive {:?} det {:?} terms {}", t1 - t0, t2 - t1, t3 - t2, d.num().len());
}
