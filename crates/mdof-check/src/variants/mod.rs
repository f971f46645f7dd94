//! A different problem for every student (`mdof variants`): the combinations of the
//! `[variants]` values drawn in a seeded random order, each variant written as a complete
//! problem file (the original text with the chosen values), solved by the whole pipeline
//! and kept only when its answers are as clean as `nice` asks (checked exactly); then the
//! table of the variants, each one's question sheet and answer key, and a Moodle quiz.
//! `choose_and_write` does both (what `mdof variants` does).

pub mod moodle;
pub(crate) mod random;
pub mod sheet;

use mdof_analysis::{analyse, Analysis, Lumped};
use mdof_input::builder::quoted;
use mdof_input::diagnostic::{Diagnostic, Source};
use mdof_input::variants::{Asked, Nice, VariantsSpec};
use mdof_input::Problem;
use mdof_report::document::{self, Document};
use mdof_report::keys::files::{self, Target, WriteError};
use mdof_report::keys::key;
use mdof_report::steps::Context;
use std::path::{Path, PathBuf};

/// The most variants solved in one search: a search stops there even when fewer than the
/// variants asked for were found.
pub(crate) const SEARCH_BUDGET: usize = 2000;

/// One answer a variant's quiz question asks for.
#[derive(Clone, Debug)]
pub(crate) struct Answer {
    /// The CSV column: `omega1 (rad/s)`, `mode1 x2`.
    pub(crate) column: String,
    /// What the question asks, in words: `ω1 (rad/s)`.
    pub(crate) label: String,
    /// The answer, in the unit its column names.
    pub(crate) value: f64,
}

/// A chosen variant, solved.
#[derive(Clone, Debug)]
pub struct Variant {
    /// `01`, `02`, ...: its place in the order chosen.
    pub(crate) id: String,
    /// The index of each varied parameter's value (as `[variants]` lists them).
    pub(crate) choice: Vec<usize>,
    /// Its problem file.
    pub(crate) text: String,
    /// Its analysis.
    pub analysis: Analysis,
    /// The answers its quiz question asks for, in the order of `answers`.
    pub(crate) answers: Vec<Answer>,
}

impl Variant {
    /// `variant-07`: the stem of its files.
    pub(crate) fn stem(&self) -> String {
        format!("variant-{}", self.id)
    }
}

/// The variants found, and what the search cost.
pub struct Search {
    /// The variants chosen, in order.
    pub variants: Vec<Variant>,
    /// How many variants were solved.
    pub tried: usize,
    /// Of those, how many failed the `nice` criterion.
    pub not_nice: usize,
    /// Of those, how many could not be solved (the first reason kept).
    pub failed: usize,
    /// Why the first of those could not be solved.
    pub(crate) first_failure: Option<String>,
    /// The number of combinations of values.
    pub(crate) space: u64,
    /// Every combination was tried.
    pub exhausted: bool,
}

impl Search {
    /// One paragraph for the user: what was chosen, from how many, after how many tries.
    pub fn summary(&self, spec: &VariantsSpec, asked: usize) -> String {
        let nice = match spec.nice {
            Some(n) => format!(" with nice = \"{}\"", n.name()),
            None => String::new(),
        };
        let mut out = format!(
            "chose {} of {asked} variant(s){nice} from {} combination(s) of values, solving {}",
            self.variants.len(),
            self.space,
            self.tried
        );
        if self.not_nice > 0 {
            out.push_str(&format!(" ({} not nice", self.not_nice));
            out.push_str(if self.failed > 0 { ", " } else { ")" });
        }
        if self.failed > 0 {
            out.push_str(&format!(
                "{}{} not solvable: {})",
                if self.not_nice > 0 { "" } else { " (" },
                self.failed,
                self.first_failure.as_deref().unwrap_or("")
            ));
        }
        out.push('\n');
        if self.variants.len() < asked {
            if self.exhausted {
                let wrote = if self.variants.is_empty() {
                    ""
                } else {
                    "; wrote those"
                };
                out.push_str(&format!(
                    "only {} distinct variant(s) exist{nice}{wrote}\n",
                    self.variants.len()
                ));
            } else {
                out.push_str(&format!(
                    "stopped after {SEARCH_BUDGET} variants (the search budget); widen the ranges or drop `nice` for more\n"
                ));
            }
        }
        out
    }
}

/// The problem file of a variant: the original text with each varied parameter's value
/// replaced by the chosen one and the variant's id added to the title.
pub(crate) fn variant_text(
    problem: &Problem,
    spec: &VariantsSpec,
    choice: &[usize],
    id: &str,
) -> String {
    let text = &problem.source.text;
    let title = quoted(&mdof_input::variants::variant_title(&problem.title, id));
    let mut edits: Vec<(std::ops::Range<usize>, String)> = spec
        .parameters
        .iter()
        .zip(choice)
        .map(|(p, &i)| (p.value_span.clone(), quoted(&p.choices[i].text)))
        .collect();
    match &spec.title_span {
        Some(span) => edits.push((span.clone(), title)),
        None => edits.push((0..0, format!("title = {title}\n"))),
    }
    edits.sort_by_key(|(span, _)| std::cmp::Reverse(span.start));
    let mut out = text.to_string();
    for (span, new) in edits {
        out.replace_range(span, &new);
    }
    out
}

/// Whether a solved variant is as clean as `nice` asks, decided exactly.
pub fn is_nice(a: &Lumped, nice: Nice) -> bool {
    match nice {
        Nice::Rational => {
            !a.modes.is_empty()
                && a.modes.iter().all(|m| {
                    m.eigenvalue
                        .at_values
                        .as_ref()
                        .is_some_and(|v| v.as_constant().is_some())
                })
        }
        Nice::Factors => a
            .frequency_equation
            .at_values
            .as_ref()
            .and_then(|p| p.factored.as_ref())
            .is_some_and(|f| {
                let degree: u32 = f
                    .factors
                    .iter()
                    .map(|x| x.poly.degree(f.var) * x.multiplicity)
                    .sum();
                degree as usize == a.problem.coordinates.len()
                    && f.factors.iter().all(|x| {
                        x.poly.degree(f.var) == 1 && x.poly.vars().iter().all(|&v| v == f.var)
                    })
            }),
    }
}

/// The answers a variant's question asks for; None when a frequency is not real (an
/// unstable mode).
fn answers(a: &Lumped, asked: &[Asked]) -> Option<Vec<Answer>> {
    let mut out = Vec::new();
    let modes: Vec<(usize, &mdof_analysis::Mode)> = a
        .modes
        .iter()
        .enumerate()
        .filter(|(_, m)| !m.rigid)
        .map(|(i, m)| (i + 1, m))
        .collect();
    for ask in asked {
        for &(r, m) in &modes {
            match ask {
                Asked::NaturalFrequencies => out.push(Answer {
                    column: format!("omega{r} (rad/s)"),
                    label: format!("ω{r} (rad/s)"),
                    value: m.omega()?,
                }),
                Asked::FrequenciesHz => out.push(Answer {
                    column: format!("f{r} (Hz)"),
                    label: format!("f{r} (Hz)"),
                    value: m.hz()?,
                }),
                Asked::ModeShapes => {
                    // the exact shape at the values where there is one, else the numeric one
                    let exact: Option<Vec<f64>> = m
                        .shape
                        .at_values
                        .as_ref()
                        .and_then(|s| s.iter().map(|x| x.eval_f64(&|_| None)).collect());
                    let shape = exact.or_else(|| m.shape.numeric.clone())?;
                    for (c, x) in a.problem.coordinates.iter().zip(shape) {
                        out.push(Answer {
                            column: format!("mode{r} {}", c.name),
                            label: format!("mode {r}, {}", c.name),
                            value: x,
                        });
                    }
                }
            }
        }
    }
    Some(out)
}

/// The id of the `i`-th variant (from 1) of `count`: `07`, zero-padded to at least two
/// digits and to the width of `count`.
pub(crate) fn variant_id(i: usize, count: usize) -> String {
    let width = count.to_string().len().max(2);
    format!("{i:0width$}")
}

/// Choose `count` distinct variants of a problem with `[variants]`, in the order a
/// SplitMix64 stream from `seed` draws them, solving each and keeping those that are nice.
pub fn choose(problem: &Problem, count: usize, seed: u64) -> Result<Search, Diagnostic> {
    let Some(spec) = &problem.variants else {
        return Err(Diagnostic::new("the problem has no [variants] section")
            .in_file(&problem.source)
            .help("add [variants] with the values of the parameters to vary, e.g. m1 = { from = \"1 kg\", to = \"4 kg\", step = \"1 kg\" } (see README.md, \"Variants\")"));
    };
    let space = spec.combinations();
    let mut search = Search {
        variants: Vec::new(),
        tried: 0,
        not_nice: 0,
        failed: 0,
        first_failure: None,
        space,
        exhausted: false,
    };
    let mut order = random::Shuffle::new(space, seed);
    while search.variants.len() < count {
        if search.tried == SEARCH_BUDGET {
            return Ok(search);
        }
        let Some(index) = order.next() else {
            search.exhausted = true;
            return Ok(search);
        };
        search.tried += 1;
        let id = variant_id(search.variants.len() + 1, count);
        let choice = spec.combination(index);
        let text = variant_text(problem, spec, &choice, &id);
        let values: Vec<String> = spec
            .parameters
            .iter()
            .zip(&choice)
            .map(|(p, &i)| format!("{} = {}", p.name, p.choices[i].text))
            .collect();
        let solved = Problem::parse(Source::new(format!("variant-{id}.toml"), text.as_str()))
            .and_then(|p| analyse(p).map_err(Diagnostic::from));
        let analysis = match solved {
            Ok(a) => a,
            Err(d) => {
                search.failed += 1;
                search
                    .first_failure
                    .get_or_insert_with(|| format!("{}: {}", values.join(", "), d.message));
                continue;
            }
        };
        let Some(lumped) = analysis.lumped() else {
            search.failed += 1;
            search.first_failure.get_or_insert_with(|| {
                "a model given by Matrix Market files has no exact answers to vary".into()
            });
            continue;
        };
        if spec.nice.is_some_and(|n| !is_nice(lumped, n)) {
            search.not_nice += 1;
            continue;
        }
        let Some(answers) = answers(lumped, &spec.answers) else {
            search.failed += 1;
            search
                .first_failure
                .get_or_insert_with(|| format!("{}: a mode is unstable", values.join(", ")));
            continue;
        };
        search.variants.push(Variant {
            id,
            choice,
            text,
            analysis,
            answers,
        });
    }
    Ok(search)
}

/// Where and how the variants are written.
pub struct Output<'a> {
    /// The folder the variants' files are written to.
    pub dir: &'a Path,
    /// Where the Moodle quiz is written, if one is asked for.
    pub moodle: Option<&'a Path>,
    /// Compile each variant's question sheet and key to PDF.
    pub pdf: bool,
    /// Significant figures of the numbers.
    pub digits: usize,
    /// The relative tolerance of a quiz answer (0.01 is 1 %).
    pub tolerance: f64,
}

/// A number as the CSV gives it: the shortest text that reads back as the same f64.
fn csv_number(x: f64) -> String {
    format!("{x}")
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// `variants.csv`: the id, each varied parameter's value in SI units, each answer, and
/// each omega^2 exactly where it is known.
pub(crate) fn csv(problem: &Problem, spec: &VariantsSpec, variants: &[Variant]) -> String {
    let mut head = vec!["id".to_string()];
    head.extend(columns(problem, spec, variants.first()));
    let mut rows = Vec::new();
    for v in variants {
        let mut row = vec![v.id.clone()];
        row.extend(cells(spec, v));
        rows.push(row);
    }
    csv_table(&head, &rows)
}

/// A CSV table.
pub(crate) fn csv_table(head: &[String], rows: &[Vec<String>]) -> String {
    let line = |fields: &[String]| {
        let mut l = fields
            .iter()
            .map(|f| csv_field(f))
            .collect::<Vec<_>>()
            .join(",");
        l.push('\n');
        l
    };
    let mut out = line(head);
    for r in rows {
        out.push_str(&line(r));
    }
    out
}

/// The CSV columns of a variant: each varied parameter with its SI unit, each answer, each
/// omega^2 exactly.
pub(crate) fn columns(
    problem: &Problem,
    spec: &VariantsSpec,
    first: Option<&Variant>,
) -> Vec<String> {
    let mut head = Vec::new();
    for p in &spec.parameters {
        let unit = problem
            .parameter(&p.name)
            .and_then(|q| q.dimension.as_ref())
            .filter(|d| !d.is_dimensionless())
            .map(|d| format!(" ({})", d.si()))
            .unwrap_or_default();
        head.push(format!("{}{unit}", p.name));
    }
    if let Some(v) = first {
        head.extend(v.answers.iter().map(|a| a.column.clone()));
        for (r, _) in v.analysis.modes().iter().enumerate() {
            head.push(format!("omega{}^2 exact", r + 1));
        }
    }
    head
}

/// A variant's cells under `columns`.
pub(crate) fn cells(spec: &VariantsSpec, v: &Variant) -> Vec<String> {
    let mut row = Vec::new();
    for (p, &i) in spec.parameters.iter().zip(&v.choice) {
        let value = &p.choices[i].value;
        row.push(
            value
                .eval_f64(&|_| None)
                .map_or_else(String::new, csv_number),
        );
    }
    row.extend(v.answers.iter().map(|a| csv_number(a.value)));
    for m in v.analysis.modes() {
        row.push(
            m.eigenvalue
                .at_values
                .as_ref()
                .map_or_else(String::new, mdof_algebra::print::text),
        );
    }
    row
}

/// Whether a file name is one `mdof variants` writes for a variant (`variant-07.toml`,
/// `variant-07-questions.pdf`, `variant-07-figures`): its id.
fn variant_file_id(name: &str) -> Option<&str> {
    let rest = name.strip_prefix("variant-")?;
    let end = rest
        .find(|c: char| !c.is_ascii_digit())
        .unwrap_or(rest.len());
    let (id, tail) = rest.split_at(end);
    let known = [
        ".toml",
        ".md",
        ".tex",
        ".html",
        ".pdf",
        ".log",
        "-figures",
        "-questions.md",
        "-questions.tex",
        "-questions.html",
        "-questions.pdf",
        "-questions.log",
        "-questions-figures",
    ];
    (id.len() >= 2 && known.contains(&tail)).then_some(id)
}

/// Remove the files of variants an earlier run wrote into `dir` that this run does not
/// write, so that `dir` holds exactly the variants chosen.
fn remove_stale(dir: &Path, ids: &[&str], plan: &files::Plan) -> Result<(), WriteError> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Ok(());
    };
    let stale: Vec<PathBuf> = entries
        .flatten()
        .filter(|e| {
            variant_file_id(&e.file_name().to_string_lossy()).is_some_and(|id| !ids.contains(&id))
        })
        .map(|e| e.path())
        .collect();
    // nothing is removed when one of them is an input (the problem given is a variant file)
    if let Some(input) = stale.iter().find(|p| plan.is_read(p)) {
        return Err(Diagnostic::new(format!(
            "the folder `{}` holds the problem given, `{}`, which writing the new variants would remove",
            dir.display(),
            input.display()
        ))
        .help("write the variants to another folder, e.g. -o variants/new")
        .into());
    }
    for path in stale {
        let removed = if path.is_dir() {
            std::fs::remove_dir_all(&path)
        } else {
            std::fs::remove_file(&path)
        };
        removed.map_err(|err| {
            WriteError::Io(format!(
                "cannot remove the earlier variant file `{}`: {err}",
                path.display()
            ))
        })?;
    }
    Ok(())
}

/// Claim every file the variants will be written to, before any is: no output is the
/// problem given or another output (the quiz onto a variant's problem file).
fn claim_outputs(search: &Search, out: &Output, plan: &mut files::Plan) -> Result<(), WriteError> {
    for v in &search.variants {
        plan.claim(
            &out.dir.join(format!("{}.toml", v.stem())),
            "a variant's problem file",
        )?;
        for base in [v.stem(), format!("{}-questions", v.stem())] {
            for ext in ["md", "tex", "html", "pdf"] {
                plan.claim(&out.dir.join(format!("{base}.{ext}")), "a variant's key")?;
            }
        }
    }
    plan.claim(&out.dir.join("variants.csv"), "the table of variants")?;
    if let Some(path) = out.moodle {
        plan.claim(path, "--moodle")?;
    }
    Ok(())
}

/// One variant's question sheet and answer key (Markdown with figures, LaTeX, HTML, PDF).
fn write_keys(
    v: &Variant,
    doc: &Document,
    out: &Output,
    inputs: &[&Path],
) -> Result<Vec<PathBuf>, WriteError> {
    let cx = Context::default();
    let mut written = Vec::new();
    let base = out.dir.join(v.stem());
    let questions = out.dir.join(format!("{}-questions", v.stem()));
    for p in [&base, &questions] {
        for ext in ["md", "tex", "html", "pdf"] {
            files::output_target(&p.with_extension(ext), inputs)?;
        }
    }
    let md = base.with_extension("md");
    written.extend(files::write_problem_markdown(
        &Target::File(md),
        doc,
        out.digits,
    )?);
    let tex = base.with_extension("tex");
    files::write_target(
        &Target::File(tex.clone()),
        &key::problem_latex(doc, out.digits),
    )?;
    written.push(tex.clone());
    let html = base.with_extension("html");
    files::write_target(
        &Target::File(html.clone()),
        &key::problem_html(doc, out.digits),
    )?;
    written.push(html);
    let blocks = doc.blocks(false, &cx);
    let body = blocks.get(1..).unwrap_or(&[]);
    written.extend(files::write_markdown(
        &Target::File(questions.with_extension("md")),
        Some((&doc.title, None)),
        body,
        out.digits,
    )?);
    let qtex = questions.with_extension("tex");
    files::write_target(
        &Target::File(qtex.clone()),
        &key::latex(&doc.title, None, body, out.digits),
    )?;
    written.push(qtex.clone());
    let qhtml = questions.with_extension("html");
    files::write_target(
        &Target::File(qhtml.clone()),
        &key::html(&doc.title, None, body, out.digits),
    )?;
    written.push(qhtml);
    if out.pdf {
        for t in [&tex, &qtex] {
            written.extend(files::compile_pdf(t)?);
        }
    }
    Ok(written)
}

/// Write every chosen variant: its problem file, question sheet and answer key, the table
/// `variants.csv`, and the Moodle quiz when asked for. Returns the files written.
pub fn write(
    problem: &Problem,
    search: &Search,
    out: &Output,
    seed: u64,
) -> Result<Vec<PathBuf>, WriteError> {
    let spec = problem.variants.as_ref().expect("chosen from [variants]");
    files::check_problem_latex(problem)?;
    let input = Path::new(&problem.source.path);
    let inputs = [input];
    let dir_meta = std::fs::metadata(out.dir);
    if dir_meta.as_ref().is_ok_and(|m| !m.is_dir()) {
        return Err(Diagnostic::new(format!(
            "`{}` is not a folder: -o names the folder for the variants",
            out.dir.display()
        ))
        .help("e.g. -o variants/tutorial-3")
        .into());
    }
    let mut plan = files::Plan::reading(inputs);
    claim_outputs(search, out, &mut plan)?;
    let ids: Vec<&str> = search.variants.iter().map(|v| v.id.as_str()).collect();
    remove_stale(out.dir, &ids, &plan)?;
    let mut written = Vec::new();
    for v in &search.variants {
        let path = out.dir.join(format!("{}.toml", v.stem()));
        let target = files::output_target(&path, &inputs)?;
        files::write_target(&target, &v.text)?;
        written.push(path);
        let doc = document::build(&v.analysis, &Context::default());
        written.extend(write_keys(v, &doc, out, &inputs)?);
    }
    let csv_path = out.dir.join("variants.csv");
    let target = files::output_target(&csv_path, &inputs)?;
    files::write_target(&target, &csv(problem, spec, &search.variants))?;
    written.push(csv_path);
    if let Some(path) = out.moodle {
        let target = files::output_target(path, &inputs)?;
        let quiz = moodle::quiz(problem, &search.variants, out.tolerance, out.digits, seed);
        files::write_target(&target, &quiz)?;
        written.push(path.to_path_buf());
    }
    Ok(written)
}

/// Choose `count` variants of a problem and write them (what `mdof variants` does):
/// `summary` is handed the search's paragraph (what was chosen, from how many, why fewer)
/// before anything is written; a search that finds no variant writes nothing and is an
/// error. Returns the files written.
pub fn choose_and_write(
    problem: &Problem,
    count: usize,
    seed: u64,
    out: &Output,
    summary: &mut dyn FnMut(&str),
) -> Result<Vec<PathBuf>, WriteError> {
    let search = choose(problem, count, seed)?;
    let spec = problem.variants.as_ref().expect("chosen from [variants]");
    summary(&search.summary(spec, count));
    if search.variants.is_empty() {
        return Err(Diagnostic::new("no variant to write")
            .help("widen the ranges of [variants], or drop `nice` for variants whose answers are not as clean")
            .into());
    }
    write(problem, &search, out, seed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variant_files_are_recognised_by_name() {
        assert_eq!(variant_file_id("variant-07.toml"), Some("07"));
        assert_eq!(variant_file_id("variant-123-questions.pdf"), Some("123"));
        assert_eq!(variant_file_id("variant-07-figures"), Some("07"));
        assert_eq!(variant_file_id("variants.csv"), None);
        assert_eq!(variant_file_id("variant-7.toml"), None);
        assert_eq!(variant_file_id("variant-07.txt"), None);
        assert_eq!(variant_file_id("variant-07-questions.html"), Some("07"));
    }
}
