//! A marking loop over a folder of answer files, each marked against the problem it names:
//! `cargo run -p mdof --example mark_folder -- problems/answers` (the default folder).

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let folder = std::env::args().nth(1).map_or_else(
        || {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../problems/answers"
            ))
        },
        PathBuf::from,
    );
    let files = match mdof::check::answer_files(&folder) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: cannot list {}: {e}", folder.display());
            return ExitCode::from(2);
        }
    };
    for path in files {
        let marked = mdof::check::AnswerFile::load(&path.to_string_lossy()).and_then(|file| {
            let problem = mdof::check::problem_of(&file, None)?;
            let analysis = mdof::analyse(problem)?;
            let lumped = mdof::check::markable(analysis).map_err(mdof::Diagnostic::new)?;
            Ok(mdof::check::check(&lumped, &file, None))
        });
        match marked {
            Ok(report) => {
                let name = path.file_name().unwrap_or_default().to_string_lossy();
                println!("{name}: {} / {}", report.marks, report.max);
                for part in report.parts.iter().filter(|p| p.counted) {
                    println!(
                        "  {:<28} {:?} {}/{}",
                        part.part.name(),
                        part.verdict,
                        part.marks,
                        part.max
                    );
                }
            }
            Err(d) => eprintln!("{d}"),
        }
    }
    ExitCode::SUCCESS
}
