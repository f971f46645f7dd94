//! `mdof sheet`: a tutorial sheet's question sheet and answer key (Markdown with figures,
//! LaTeX, HTML, PDF), one variant each when the sheet asks for variants; or every sheet of
//! `problems/sheets/` into a folder.

use crate::outcome::wrote_lines;
use crate::{CommandError, Console, Outcome};
use mdof_input::diagnostic::{describe_io, printable};
use mdof_input::sheet::Sheet;
use mdof_input::Problem;
use std::path::{Path, PathBuf};

/// The folder of the sheets `--all` writes, relative to the working folder.
pub const SHEETS: &str = "problems/sheets";

/// The options of `mdof sheet`.
#[derive(Clone, Debug)]
pub struct SheetOptions {
    /// The sheet file (TOML); None with `all`.
    pub file: Option<PathBuf>,
    /// Every sheet in `problems/sheets/` (the file is then not read).
    pub all: bool,
    /// The path of the keys without an extension (one sheet), or their folder (`all`).
    pub output: PathBuf,
    /// Significant figures.
    pub digits: usize,
    /// Compile the LaTeX keys to PDF (when pdflatex is on the PATH).
    pub pdf: bool,
}

/// Write the keys of a sheet, or of every sheet. Each sheet's `wrote PATH` lines go to the
/// console's standard output as it is written, then its problems' warnings to standard
/// error; the outcome lists every file written.
pub fn sheet(options: &SheetOptions, console: &mut dyn Console) -> Result<Outcome, CommandError> {
    let mut written = Vec::new();
    for (file, base) in jobs(options)? {
        let sheet = Sheet::load(&file.to_string_lossy())?;
        let files = mdof_check::variants::sheet::write(&sheet, &base, options.digits, options.pdf)?;
        console.out(&wrote_lines(&files))?;
        // the problems' warnings (bare numbers read as SI), as `mdof solve` gives them
        console.err(&warnings(&sheet));
        written.extend(files);
    }
    Ok(Outcome::wrote(written))
}

/// The sheets to write, each with the base of its keys.
fn jobs(options: &SheetOptions) -> Result<Vec<(PathBuf, PathBuf)>, CommandError> {
    if !options.all {
        return match &options.file {
            Some(f) => Ok(vec![(f.clone(), options.output.clone())]),
            None => Err(CommandError::Usage {
                message: "no sheet given".into(),
                help: "name a sheet file, or use --all for every sheet in problems/sheets/".into(),
            }),
        };
    }
    let dir = Path::new(SHEETS);
    let mut sheets: Vec<PathBuf> =
        match std::fs::read_dir(dir) {
            Ok(entries) => entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "toml"))
                .collect(),
            Err(e) => return Err(CommandError::Unreadable {
                message: format!("cannot read `{}`: {}", dir.display(), describe_io(&e)),
                help: Some(
                    "run `mdof sheet --all` from the project folder, which has problems/sheets/"
                        .into(),
                ),
            }),
        };
    sheets.sort();
    if let Ok(m) = std::fs::metadata(&options.output) {
        if !m.is_dir() {
            return Err(CommandError::Usage {
                message: format!(
                    "`{}` is not a folder: with --all, -o names the folder for the keys",
                    printable(&options.output.to_string_lossy())
                ),
                help: "e.g. --all -o solutions".into(),
            });
        }
    }
    Ok(sheets
        .into_iter()
        .filter_map(|p| {
            let stem = p.file_stem()?.to_string_lossy().into_owned();
            let base = options.output.join(stem);
            Some((p, base))
        })
        .collect())
}

/// The warnings of a sheet's problems, in their order.
fn warnings(sheet: &Sheet) -> String {
    sheet
        .problems
        .iter()
        .filter_map(|path| Problem::load(&path.to_string_lossy()).ok())
        .flat_map(|p| {
            p.warnings
                .iter()
                .map(|w| w.render(&p.source))
                .collect::<Vec<_>>()
        })
        .collect()
}
