//! A sheet's variants (`variants = 30` with a `seed` in a sheet file), for paper tutorials:
//! one question sheet and one answer key per variant, in which every problem with
//! `[variants]` takes its own variant and the others stay as they are, and a table of the
//! values each variant has. The `k`-th problem's variants (from 0) are those `mdof variants
//! PROBLEM --count N --seed S+k` chooses, with the same ids, so that the folder it writes
//! marks the students' answers (`variant = "07"` in an answer file).

use super::{cells, choose, columns, csv_table, Variant};
use mdof_analysis::analyse;
use mdof_input::diagnostic::Diagnostic;
use mdof_input::sheet::Sheet;
use mdof_input::variants::VariantsSpec;
use mdof_input::Problem;
use mdof_report::document::{self, Document};
use mdof_report::keys::files::{self, Target, WriteError};
use std::path::{Path, PathBuf};

/// A problem of the sheet: the same in every variant, or one variant each.
enum Part {
    Fixed(Document),
    Varied {
        problem: Box<Problem>,
        spec: VariantsSpec,
        variants: Vec<Variant>,
    },
}

/// The seed that chooses the variants of the sheet's `k`-th problem (from 0).
pub(crate) fn problem_seed(seed: u64, k: usize) -> u64 {
    seed.wrapping_add(k as u64)
}

/// The variant ids of a sheet of `count` variants: `01` ... as `mdof variants` numbers them.
fn ids(count: usize) -> Vec<String> {
    (1..=count).map(|i| super::variant_id(i, count)).collect()
}

/// The refusal of a sheet's `variants`, at its key.
fn refuse(sheet: &Sheet, message: String, help: &str) -> WriteError {
    let span = sheet.variants.as_ref().map_or(0..0, |(_, s)| s.clone());
    Diagnostic::new(message)
        .at(&sheet.source, span)
        .key("variants")
        .help(help)
        .into()
}

fn parts(sheet: &Sheet, count: usize) -> Result<Vec<Part>, WriteError> {
    let mut parts = Vec::new();
    for (k, path) in sheet.problems.iter().enumerate() {
        let problem = files::sheet_problem(sheet, path)?;
        let Some(spec) = problem.variants.clone() else {
            let analysis = analyse(problem).map_err(Diagnostic::from)?;
            parts.push(Part::Fixed(document::build(
                &analysis,
                &files::sheet_context(k),
            )));
            continue;
        };
        let search = choose(&problem, count, problem_seed(sheet.seed, k))?;
        if search.variants.len() < count {
            let nice = spec
                .nice
                .map(|n| format!(" with nice = \"{}\"", n.name()))
                .unwrap_or_default();
            let why = if search.exhausted {
                format!(
                    "it has only {} distinct variant(s){nice}",
                    search.variants.len()
                )
            } else {
                format!(
                    "the search found {} variant(s){nice} in its budget of {} tries",
                    search.variants.len(),
                    super::SEARCH_BUDGET
                )
            };
            return Err(refuse(
                sheet,
                format!(
                    "problem {} (`{}`) cannot give {count} variants: {why}",
                    k + 1,
                    mdof_input::diagnostic::printable(&path.display().to_string())
                ),
                "ask for fewer variants, or widen that problem's [variants] ranges",
            ));
        }
        let mut variants = search.variants;
        for v in &mut variants {
            files::show_on_sheet(sheet, v.analysis.problem_mut());
        }
        parts.push(Part::Varied {
            problem: Box::new(problem),
            spec,
            variants,
        });
    }
    if !parts.iter().any(|p| matches!(p, Part::Varied { .. })) {
        return Err(refuse(
            sheet,
            "no problem of this sheet has a [variants] section".into(),
            "add [variants] to a problem of the sheet (see README.md, \"Variants\"), or remove variants",
        ));
    }
    Ok(parts)
}

/// The table of the variants: the id, then for each varied problem its parameters and
/// answers, headed `P2 m1 (kg)`.
fn table(parts: &[Part], ids: &[String]) -> String {
    let mut head = vec!["variant".to_string()];
    for (k, part) in parts.iter().enumerate() {
        if let Part::Varied {
            problem,
            spec,
            variants,
        } = part
        {
            let cols = columns(problem, spec, variants.first());
            head.extend(cols.into_iter().map(|c| format!("P{} {c}", k + 1)));
        }
    }
    let rows: Vec<Vec<String>> = ids
        .iter()
        .enumerate()
        .map(|(i, id)| {
            let mut row = vec![id.clone()];
            for part in parts {
                if let Part::Varied { spec, variants, .. } = part {
                    row.extend(cells(spec, &variants[i]));
                }
            }
            row
        })
        .collect();
    csv_table(&head, &rows)
}

/// Write the variants of a sheet at `base`: `base-variant-07.md`, `.tex`, `.pdf` and
/// `base-variant-07-questions.*` for each, and `base-variants.csv`. Returns the files
/// written.
pub fn write(
    sheet: &Sheet,
    base: &Path,
    digits: usize,
    pdf: bool,
) -> Result<Vec<PathBuf>, WriteError> {
    let Some((count, _)) = sheet.variants else {
        return files::write_sheet(sheet, base, digits, pdf);
    };
    files::check_sheet(sheet, base)?;
    let parts = parts(sheet, count)?;
    let name = base
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let ids = ids(count);
    let mut written = Vec::new();
    for (i, id) in ids.iter().enumerate() {
        let docs: Vec<Document> = parts
            .iter()
            .enumerate()
            .map(|(k, part)| match part {
                Part::Fixed(doc) => doc.clone(),
                Part::Varied { variants, .. } => {
                    document::build(&variants[i].analysis, &files::sheet_context(k))
                }
            })
            .collect();
        let title = mdof_input::variants::variant_title(&sheet.title, id);
        let at = base.with_file_name(format!("{name}-variant-{id}"));
        written.extend(files::write_sheet_documents(
            sheet, &title, &at, &docs, digits, pdf,
        )?);
    }
    let csv = base.with_file_name(format!("{name}-variants.csv"));
    let inputs: Vec<&Path> = std::iter::once(Path::new(&sheet.source.path))
        .chain(sheet.problems.iter().map(PathBuf::as_path))
        .collect();
    let target = files::output_target(&csv, &inputs)?;
    files::write_target(&target, &table(&parts, &ids))?;
    if let Target::File(p) = target {
        written.push(p);
    }
    Ok(written)
}
