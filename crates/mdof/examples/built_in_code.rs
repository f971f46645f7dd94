//! A problem built in code (no TOML): two masses with a damper, a harmonic force on the
//! first, released from rest with the first mass displaced; solved, and its frequencies,
//! det Z and free response read from the typed JSON document:
//! `cargo run -p mdof --example built_in_code`.

fn main() -> Result<(), mdof::Diagnostic> {
    let problem = mdof::Problem::builder("Two masses, a damper, a force")
        .coordinates(["x1", "x2"])
        .parameter_described("m", "1 kg", "each mass")
        .parameter_described("k", "100 N/m", "each spring")
        .parameter("c", "2 N s/m")
        .energies(
            "1/2*m*x1'^2 + 1/2*m*x2'^2",
            "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2",
        )
        .dissipation("1/2*c*(x2' - x1')^2")
        .response(["x1"], ["x1", "x2"])
        .response_sweep("1 rad/s", "30 rad/s", 200, "log")
        .initial_displacement("x1", "10 mm")
        .build()?;
    let analysis = mdof::analyse(problem)?;
    let solution = mdof::render::solution(&analysis);
    for (r, f) in solution.frequencies.natural_frequencies.iter().enumerate() {
        let exact = f.exact.as_deref().unwrap_or("(no closed form)");
        println!(
            "omega_{} = {exact} = {:.4} rad/s",
            r + 1,
            f.rad_per_s.unwrap_or(f64::NAN)
        );
    }
    if let Some(r) = &solution.response.response {
        if let Some(z) = &r.impedance {
            println!("det Z = {}", z.determinant);
        }
        for p in &r.peaks {
            println!(
                "peak of H_{},{} at {:.3} rad/s",
                p.output, p.input, p.rad_per_s
            );
        }
    }
    for note in &solution.notes {
        println!("note [{:?}] {}: {}", note.code, note.path, note.message);
    }
    Ok(())
}
