//! A solution read back from its JSON, typed, as a Rust auto-grader would:
//! `mdof solve problems/three-sledges.toml --format json > s.json` and
//! `cargo run -p mdof --example read_json -- s.json` (without an argument it solves
//! `problems/three-sledges.toml` itself and reads its own JSON).

use std::process::ExitCode;

fn main() -> ExitCode {
    let text = match std::env::args().nth(1) {
        Some(path) => match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) => {
                eprintln!("error: cannot read {path}: {e}");
                return ExitCode::from(2);
            }
        },
        None => {
            let here = concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../problems/three-sledges.toml"
            );
            let solved = mdof::Problem::from_path(here).and_then(|p| Ok(mdof::analyse(p)?));
            let analysis = match solved {
                Ok(a) => a,
                Err(d) => {
                    eprintln!("{d}");
                    return ExitCode::from(2);
                }
            };
            mdof::render::json(&analysis)
        }
    };
    let solution: mdof::json::Solution = match serde_json::from_str(&text) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: not an mdof.solution/2 document: {e}");
            return ExitCode::from(2);
        }
    };
    println!("{}", solution.statement.title);
    for (r, f) in solution.frequencies.natural_frequencies.iter().enumerate() {
        println!(
            "mode {}: omega = {} ({} Hz)",
            r + 1,
            f.exact.as_deref().unwrap_or("-"),
            f.hz.map_or("-".to_string(), |h| format!("{h:.4}"))
        );
    }
    if let Some(masses) = &solution.modal.modal_mass_exact {
        println!("modal masses: {}", masses.join(", "));
    }
    for note in &solution.notes {
        println!("note {}: {}", note.path, note.message);
    }
    ExitCode::SUCCESS
}
