//! A problem built in code, solved, and its natural frequencies read from the analysis:
//! `cargo run --example two_masses`.

use mdof::{analyse, render, Problem};

fn main() -> Result<(), mdof::Diagnostic> {
    let problem: Problem = r#"
        title = "Two masses, three springs"
        coordinates = ["x1", "x2"]
        [parameters]
        m = "2 kg"
        k = "1 kN/m"
        [energies]
        kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
        potential = "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2"
    "#
    .parse()?;
    let analysis = analyse(problem)?;
    for (r, mode) in analysis.modes().iter().enumerate() {
        let exact = mode
            .eigenvalue
            .symbolic
            .as_ref()
            .map(mdof_algebra::print::text)
            .unwrap_or_default();
        println!(
            "mode {}: omega^2 = {exact} = {:.4} 1/s^2, f = {:.4} Hz",
            r + 1,
            mode.eigenvalue.numeric.unwrap_or(f64::NAN),
            mode.hz().unwrap_or(f64::NAN)
        );
    }
    // the whole worked solution, as the command line prints it
    let text = render::text(&analysis, 4);
    println!("{} lines of worked solution", text.lines().count());
    Ok(())
}
