//! A problem built in code (no TOML): two masses, three springs and a damper as an element
//! network, a harmonic force on the first mass, released from rest with the first mass
//! displaced; solved, and its frequencies, det Z and notes read from the typed JSON
//! document. Then a beam with Dunkerley's and Rayleigh's estimates, and an error of a
//! built problem, which names the builder call and the key:
//! `cargo run -p mdof --example built_in_code`.

use mdof::builder::{Beam, Support};

fn main() -> Result<(), mdof::Diagnostic> {
    let problem = mdof::Problem::builder("Two masses, a damper, a force")
        .coordinates(["x1", "x2"])
        .parameter_described("m", "1 kg", "each mass")
        .parameter_described("k", "100 N/m", "each spring")
        .parameter("c", "2 N s/m")
        .mass("x1", "m")
        .mass("x2", "m")
        .spring("ground", "x1", "k")
        .spring("x1", "x2", "k")
        .spring("x2", "ground", "k")
        .damper("x1", "x2", "c")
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
    beam_estimates()?;
    // a misspelt symbol: the error names the call and the key, and marks the symbol
    let wrong = mdof::Problem::builder("A misspelt spring")
        .coordinates(["x"])
        .parameter("m", "1 kg")
        .parameter("k", "100 N/m")
        .mass("x", "m")
        .spring("ground", "x", "kk")
        .build();
    if let Err(d) = wrong {
        println!(
            "\nthe error of .{}(...), key {}:\n{d}",
            d.call().unwrap_or("?"),
            d.key.as_deref().unwrap_or("?")
        );
    }
    Ok(())
}

/// A cantilever with its own mass lumped at four stations and a tip mass: Dunkerley's
/// lower and Rayleigh's upper estimate of the fundamental frequency.
fn beam_estimates() -> Result<(), mdof::Diagnostic> {
    let cantilever = mdof::Problem::builder("Cantilever with a tip mass")
        .parameter("L", "0.5 m")
        .parameter("EI", "20 N m^2")
        .parameter_described("mB", "0.3 kg", "mass of the strip")
        .parameter_described("ma", "0.05 kg", "tip mass")
        .beam(
            Beam::new(Support::Cantilever, "L", "EI")
                .distributed_mass("mB", 4)
                .mass("L", "ma"),
        )
        .dunkerley()
        .rayleigh()
        .build()?;
    let analysis = mdof::analyse(cantilever)?;
    let solution = mdof::render::solution(&analysis);
    let omega = solution.frequencies.natural_frequencies[0].rad_per_s;
    println!(
        "\ncantilever: omega_1 = {:.3} rad/s",
        omega.unwrap_or(f64::NAN)
    );
    let exact = |x: &mdof::algebra::RatFunc| {
        let values = analysis.problem().numeric_values();
        let value = x.eval_f64(&|v| values.get(&v).copied());
        value.map_or(f64::NAN, f64::sqrt)
    };
    if let Some(methods) = analysis.lumped().map(|l| &l.methods) {
        if let Some(d) = &methods.dunkerley {
            println!("  Dunkerley (below): {:.3} rad/s", exact(&d.omega_squared));
        }
        if let Some(r) = &methods.rayleigh {
            println!("  Rayleigh (above):  {:.3} rad/s", exact(&r.omega_squared));
        }
    }
    Ok(())
}
