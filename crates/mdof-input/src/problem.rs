//! Problem files (TOML): reading, validating and resolving every symbol, so that the
//! layers above get exact expressions and every error names the file, line, column and key.

use super::dimensions;
use super::reader::{closest, valid_name, Context, DeItem, Reader, Symbols};
use super::schema::*;
use super::units;
use crate::diagnostic::{Diagnostic, Source, PROBLEM_FILE};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::parse::FUNCTIONS;
use mdof_algebra::{calculus, RatFunc, Var};
use std::collections::{HashMap, HashSet};
use toml::de::{DeTable, DeValue};

const TOP_KEYS: &[&str] = &[
    "title",
    "description",
    "coordinates",
    "parameters",
    "energies",
    "forces",
    "matrices",
    "equilibrium",
    "solve",
    "beam",
    "matrix_iteration",
    "dunkerley",
    "rayleigh",
    "whirling",
    "show",
    "elements",
    "response",
    "initial",
    "variants",
    "marking",
];

/// The largest size of an initial displacement or velocity, in SI units: beyond it the
/// modal sums of a free response would leave floating point for no physical reason.
const MAX_INITIAL: f64 = 1e100;

const RESERVED: &[&str] = &["t", "pi", "lambda", "omega", "j"];

/// The power of ten of a rational number's size, from its bit lengths.
fn decimal_exponent(value: &RatFunc) -> Option<i64> {
    let q = value.as_constant()?;
    let bits = q.numer().bits() as i64 - q.denom().bits() as i64;
    Some((bits as f64 * std::f64::consts::LOG10_2).round() as i64)
}

/// Why a parameter's chain of definitions does not resolve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ChainError {
    /// Its definition divides by zero at the values of the parameters it names.
    ZeroDenominator,
    /// Its expansion exceeds the expression budget.
    TooLarge,
}

impl std::str::FromStr for Problem {
    type Err = Diagnostic;

    /// A problem from the text of a problem file (named `problem.toml` in errors).
    fn from_str(text: &str) -> Result<Problem, Diagnostic> {
        Problem::parse(Source::new("problem.toml", text))
    }
}

impl Problem {
    /// Read and validate a problem file.
    pub fn from_path(path: impl AsRef<std::path::Path>) -> Result<Problem, Diagnostic> {
        Problem::load(&path.as_ref().to_string_lossy())
    }

    /// Read and validate a problem file: a regular file of at most
    /// [`MAX_FILE_BYTES`](crate::diagnostic::MAX_FILE_BYTES) of UTF-8 text.
    pub fn load(path: &str) -> Result<Problem, Diagnostic> {
        Problem::parse(Source::read(path, PROBLEM_FILE)?)
    }

    /// Parse and validate a problem file's text; a diagnostic at the first bad key or value.
    pub fn parse(source: Source) -> Result<Problem, Diagnostic> {
        let text = source.text.clone();
        let doc = DeTable::parse(&text).map_err(|e| {
            let d = Diagnostic::new(format!("this is not valid TOML: {}", e.message().trim()))
                .help("see the problem-file reference in README.md");
            match e.span() {
                Some(span) => d.at(&source, span),
                None => d.in_file(&source),
            }
        })?;
        let doc = doc.get_ref();
        // a sheet given where a problem file is expected
        if let Some((k, _)) = doc.iter().find(|(k, _)| k.get_ref().as_ref() == "problems") {
            if !doc.contains_key("coordinates") {
                return Err(Diagnostic::new("this is a sheet, not a problem file")
                    .at(&source, k.span())
                    .key("problems")
                    .help("write a sheet's keys with `mdof sheet FILE -o OUT`; `mdof solve` takes one problem file"));
            }
        }
        Reader { source: &source }.problem(doc)
    }

    /// The parameter of that name.
    pub fn parameter(&self, name: &str) -> Option<&Parameter> {
        self.parameters.iter().find(|p| p.name == name)
    }

    /// Each parameter's exact value with the chain of definitions resolved, leaving only
    /// `pi` and parameters without values.
    ///
    /// A file's chains were resolved when it was read (`Problem::resolve_values`); a
    /// chain changed since that no longer resolves keeps the parameters it names.
    pub fn exact_values(&self) -> HashMap<Var, RatFunc> {
        let mut out = HashMap::new();
        let index = self.definitions();
        for p in self.in_dependency_order() {
            if p.value.is_some() && self.resolve_value(p.var, &index, &mut out).is_err() {
                out.insert(p.var, RatFunc::var(p.var));
            }
        }
        out
    }

    /// Resolves every parameter's chain of definitions exactly, each under the expression
    /// budget: the first parameter whose chain divides by zero, or whose expansion is too
    /// large, with what went wrong.
    pub(crate) fn resolve_values(&self) -> Result<HashMap<Var, RatFunc>, (&Parameter, ChainError)> {
        let mut out = HashMap::new();
        let index = self.definitions();
        for p in self.in_dependency_order() {
            if p.value.is_none() {
                continue;
            }
            match mdof_algebra::budget::run(super::expression_budget(), || {
                self.resolve_value(p.var, &index, &mut out)
            }) {
                Ok(Ok(_)) => {}
                Ok(Err(culprit)) => {
                    let culprit = self
                        .parameters
                        .iter()
                        .find(|q| q.var == culprit)
                        .unwrap_or(p);
                    return Err((culprit, ChainError::ZeroDenominator));
                }
                Err(_) => return Err((p, ChainError::TooLarge)),
            }
        }
        Ok(out)
    }

    /// Every parameter, each after the parameters its value names (a circle cut where it
    /// closes), found without recursion: a chain of any length is then resolved link by
    /// link, each link's definitions already known, in linear time and on a bounded stack.
    pub(crate) fn in_dependency_order(&self) -> Vec<&Parameter> {
        let index = self.definitions();
        let mut seen: HashSet<Var> = HashSet::new();
        let mut order = Vec::with_capacity(self.parameters.len());
        for p in &self.parameters {
            let mut stack = vec![(p, false)];
            while let Some((q, named_done)) = stack.pop() {
                if named_done {
                    order.push(q);
                    continue;
                }
                if !seen.insert(q.var) {
                    continue;
                }
                stack.push((q, true));
                for s in q.value.iter().flat_map(|v| v.value.symbols()) {
                    if let Some(r) = index.get(&s).filter(|_| !seen.contains(&s)) {
                        stack.push((r, false));
                    }
                }
            }
        }
        order
    }

    /// The parameters by their symbol, so that a chain is followed in linear time.
    fn definitions(&self) -> HashMap<Var, &Parameter> {
        self.parameters.iter().map(|p| (p.var, p)).collect()
    }

    /// v's value with its chain resolved (memoised in `out`); the parameter whose
    /// definition a substitution makes divide by zero.
    fn resolve_value(
        &self,
        v: Var,
        index: &HashMap<Var, &Parameter>,
        out: &mut HashMap<Var, RatFunc>,
    ) -> Result<RatFunc, Var> {
        if let Some(x) = out.get(&v) {
            return Ok(x.clone());
        }
        let Some(def) = index.get(&v).and_then(|p| p.value.as_ref()) else {
            return Ok(RatFunc::var(v));
        };
        // a chain that comes back to v (refused when the file is read) stays symbolic
        out.insert(v, RatFunc::var(v));
        let mut subs = HashMap::new();
        for s in def.value.symbols() {
            if index.get(&s).is_some_and(|p| p.value.is_some()) {
                subs.insert(s, self.resolve_value(s, index, out)?);
            }
        }
        let value = calculus::try_substitute(&def.value, &subs).ok_or(v)?;
        out.insert(v, value.clone());
        Ok(value)
    }

    /// Floating-point values of the parameters that have one (through the chain).
    pub fn numeric_values(&self) -> HashMap<Var, f64> {
        self.exact_values()
            .into_iter()
            .filter_map(|(v, x)| x.eval_f64(&|_| None).map(|f| (v, f)))
            .collect()
    }

    /// The force on each coordinate as given, for a system given by energies or matrices
    /// (empty otherwise).
    pub fn forces(&self) -> &[Option<Expression>] {
        match &self.system {
            System::Energies(e) => &e.forces,
            System::Matrices(m) => &m.forces,
            System::Beam(b) => &b.forces,
            System::Elements(_) | System::MatrixFiles(_) => &[],
        }
    }
}

impl Reader<'_> {
    pub(crate) fn problem(&self, doc: &DeTable) -> Result<Problem, Diagnostic> {
        self.top_level_keys(doc)?;
        let get = |k: &str| doc.get(k);
        let title = self.title(get("title"))?;
        let description = get("description")
            .map(|d| self.text(d, "description").map(str::to_string))
            .transpose()?;
        self.one_system(doc)?;
        let matrices = get("matrices").or(get("beam"));
        let coordinates = self.coordinates(get("coordinates"), matrices)?;
        let mut symbols = Symbols::new(coordinates.iter().map(|c| c.name.clone()).collect());
        let mut parameters = self.parameters(get("parameters"), &mut symbols)?;
        let written = description.clone();
        let description = self.filled(get("description"), description, &parameters)?;
        symbols.moving = super::response::moving_names(doc, &symbols);
        if let (Some(f), Some(_)) = (
            get("forces"),
            matrices.filter(|m| super::matrix_market::names_files(m)),
        ) {
            return Err(self
                .err(
                    "[forces] needs named coordinates, and a model given by Matrix Market files has none in the problem",
                    f.span(),
                    "forces",
                )
                .help("give the forced response in [response]: inputs = [\"x1\"] with the amplitudes under force = { x1 = \"10 N\" }"));
        }
        let forces = self.forces(get("forces"), &coordinates, &mut symbols)?;
        let system = self.system(doc, forces, &coordinates, &parameters, &mut symbols)?;
        let coordinates = implied_coordinates(&system, coordinates);
        let methods = self.methods(doc, coordinates.len(), &mut symbols)?;
        let equilibrium = self.equilibrium(get("equilibrium"), &coordinates, &mut symbols)?;
        let mut options = self.options(get("solve"), &mut symbols)?;
        options.show = self.shown(get("show"))?;
        let response = get("response")
            .map(|r| {
                let modes = match &system {
                    System::MatrixFiles(_) => options
                        .modes
                        .as_ref()
                        .map_or(super::matrix_market::DEFAULT_MODES, |m| m.0),
                    _ => coordinates.len(),
                };
                self.response(r, &coordinates, &parameters, &system, modes, &mut symbols)
            })
            .transpose()?;
        let initial = get("initial")
            .map(|i| self.initial(i, &coordinates, &mut symbols))
            .transpose()?;
        let marking = self.marking(get("marking"))?;
        implicit_parameters(&mut parameters, &symbols.implicit);
        let mut problem = Problem {
            source: self.source.clone(),
            title,
            description,
            coordinates,
            parameters,
            system,
            equilibrium,
            options,
            methods,
            response,
            initial,
            variants: None,
            marking,
            warnings: Vec::new(),
        };
        self.check_values(&problem)?;
        let checked = dimensions::check(&problem)?;
        problem.warnings = checked.warnings;
        for (p, d) in problem.parameters.iter_mut().zip(checked.dimensions) {
            p.dimension = d;
        }
        if let Some(v) = get("variants") {
            let coordinates: Vec<String> =
                problem.coordinates.iter().map(|c| c.name.clone()).collect();
            let spec = self.variants(v, get("title"), &problem.parameters, &coordinates)?;
            self.no_literal_values(get("description"), written.as_deref(), &spec)?;
            problem.marking.mark_only_asked(&spec.answers);
            problem.variants = Some(spec);
        }
        Ok(problem)
    }

    /// A parameter's value as written in `[parameters]` (`2 kg`), without its quotes.
    fn written_value(&self, p: &Parameter) -> Option<String> {
        let v = p.value.as_ref()?;
        let raw = self.source.text.get(v.loc.span.clone())?.trim();
        Some(
            raw.trim_matches(|c| c == '"' || c == '\'')
                .trim()
                .to_string(),
        )
    }

    /// The description with its `{{name}}` placeholders filled with the parameters' values
    /// as written; a placeholder naming no parameter with a value is refused.
    fn filled(
        &self,
        item: Option<&DeItem>,
        description: Option<String>,
        parameters: &[Parameter],
    ) -> Result<Option<String>, Diagnostic> {
        let (Some(item), Some(text)) = (item, description) else {
            return Ok(None);
        };
        let value = |name: &str| {
            parameters
                .iter()
                .find(|p| p.name == name)
                .and_then(|p| self.written_value(p))
        };
        super::placeholders::fill(&text, value).map(Some).map_err(|name| {
            let names: Vec<&str> = parameters
                .iter()
                .filter(|p| p.value.is_some())
                .map(|p| p.name.as_str())
                .collect();
            self.err(
                format!("`{{{{{name}}}}}` in the description names no parameter with a value"),
                item.span(),
                "description",
            )
            .help(format!(
                "a placeholder {{{{name}}}} is filled with a parameter's value as written in [parameters] ({}); outside $...$ only",
                names.join(", ")
            ))
        })
    }

    /// A description does not write a varied parameter's value literally: each variant
    /// changes it, so the question would contradict its own data.
    fn no_literal_values(
        &self,
        item: Option<&DeItem>,
        written: Option<&str>,
        spec: &super::variants::VariantsSpec,
    ) -> Result<(), Diagnostic> {
        let (Some(item), Some(text)) = (item, written) else {
            return Ok(());
        };
        for v in &spec.parameters {
            let Some(value) = self
                .source
                .text
                .get(v.value_span.clone())
                .map(|r| r.trim().trim_matches('"').trim().to_string())
            else {
                continue;
            };
            if super::placeholders::writes_literally(text, &value) {
                return Err(self
                    .err(
                        format!("the description writes `{value}`, the value of `{}`, literally, and [variants] changes it", v.name),
                        item.span(),
                        "description",
                    )
                    .help(format!("write {{{{{}}}}} instead: each variant's description then states its own value", v.name)));
            }
        }
        Ok(())
    }

    /// Every top-level key is one a problem file has.
    fn top_level_keys(&self, doc: &DeTable) -> Result<(), Diagnostic> {
        for (k, _) in Self::entries(doc) {
            if !TOP_KEYS.contains(&k.get_ref().as_ref()) {
                let name = k.get_ref().as_ref();
                let mut help = format!("the known keys are {}", TOP_KEYS.join(", "));
                if let Some(c) = closest(name, TOP_KEYS.iter().copied()) {
                    help = format!("did you mean `{c}`? ({help})");
                }
                return Err(self
                    .err(format!("unknown key `{name}`"), k.span(), name)
                    .help(help));
            }
        }
        Ok(())
    }

    /// `title`, else the file's name.
    fn title(&self, item: Option<&DeItem>) -> Result<String, Diagnostic> {
        Ok(match item {
            Some(t) => self.text(t, "title")?.to_string(),
            None => std::path::Path::new(&self.source.path)
                .file_stem()
                .map_or_else(
                    || "Untitled problem".into(),
                    |s| crate::diagnostic::printable(&s.to_string_lossy()),
                ),
        })
    }

    /// A problem describes its system once: by energies, matrices, a beam or elements.
    fn one_system(&self, doc: &DeTable) -> Result<(), Diagnostic> {
        let given: Vec<&str> = ["energies", "matrices", "beam", "elements"]
            .into_iter()
            .filter(|k| doc.get(*k).is_some())
            .collect();
        if given.len() > 1 {
            let second = doc.get(given[1]).expect("present");
            return Err(self
                .err(
                    format!("a problem gives one of [energies], [matrices], [beam] or [elements]; this one gives [{}] and [{}]", given[0], given[1]),
                    second.span(),
                    given[1],
                )
                .help("keep one description of the system"));
        }
        if given.is_empty() {
            return Err(Diagnostic::new("the problem has neither [energies] nor [matrices] nor [beam] nor [elements]")
                .in_file(self.source)
                .help("add an [energies] section with kinetic and potential, a [matrices] section with mass and stiffness, a [beam], or [elements] with masses and springs (see README.md)"));
        }
        Ok(())
    }

    /// The system as described: energies, elements, a beam, matrix files or matrices.
    fn system(
        &self,
        doc: &DeTable,
        forces: Vec<Option<Expression>>,
        coordinates: &[Coordinate],
        parameters: &[Parameter],
        symbols: &mut Symbols,
    ) -> Result<System, Diagnostic> {
        let get = |k: &str| doc.get(k);
        let matrices = get("matrices").or(get("beam"));
        Ok(if let Some(e) = get("energies") {
            System::Energies(Box::new(self.energies(e, forces, coordinates, symbols)?))
        } else if let Some(e) = get("elements") {
            self.no_forces_with_elements(get("forces"))?;
            let values = parameters
                .iter()
                .map(|p| (p.name.clone(), p.value.is_some()))
                .collect();
            System::Elements(Box::new(self.elements(e, coordinates, symbols, &values)?))
        } else if let Some(b) = get("beam") {
            let mut beam = self.beam(b, coordinates, symbols)?;
            beam.forces = forces;
            System::Beam(Box::new(beam))
        } else if let Some(m) = matrices.filter(|m| super::matrix_market::names_files(m)) {
            self.numeric_only(doc, get("coordinates"))?;
            System::MatrixFiles(Box::new(self.matrix_files(m)?))
        } else {
            System::Matrices(Box::new(self.matrices(
                matrices.expect("checked"),
                forces,
                coordinates,
                symbols,
            )?))
        })
    }
}

/// The coordinates a system implies: one per degree of freedom of matrix files, else
/// x1, x2, ... for matrices or a beam without `coordinates`; else those given.
fn implied_coordinates(system: &System, coordinates: Vec<Coordinate>) -> Vec<Coordinate> {
    let implied = match system {
        System::Matrices(m) => Some((m.mass.value.rows(), m.mass.loc.clone())),
        System::Beam(b) => Some((b.station_count(), b.loc.clone())),
        System::MatrixFiles(m) => Some((m.n(), m.loc.clone())),
        System::Energies(_) | System::Elements(_) => None,
    };
    let Some((n, loc)) = implied else {
        return coordinates;
    };
    if let System::MatrixFiles(_) = system {
        return super::matrix_market::coordinates(n, &loc);
    }
    if !coordinates.is_empty() {
        return coordinates;
    }
    (1..=n)
        .map(|i| {
            let name = format!("x{i}");
            Coordinate {
                var: Var::symbol(&name),
                velocity: Var::symbol(&format!("{name}'")),
                acceleration: Var::symbol(&format!("{name}''")),
                loc: loc.clone(),
                name,
            }
        })
        .collect()
}

/// The symbols used without a `[parameters]` entry become parameters without a value.
fn implicit_parameters(parameters: &mut Vec<Parameter>, implicit: &[String]) {
    for name in implicit {
        if parameters.iter().all(|p| &p.name != name) {
            parameters.push(Parameter {
                name: name.clone(),
                var: Var::symbol(name),
                value: None,
                unit: None,
                description: None,
                loc: None,
                implicit: true,
                dimension: None,
            });
        }
    }
}

impl Reader<'_> {
    fn coordinates(
        &self,
        item: Option<&DeItem>,
        matrices: Option<&DeItem>,
    ) -> Result<Vec<Coordinate>, Diagnostic> {
        let Some(item) = item else {
            if matrices.is_some() {
                return Ok(Vec::new()); // named x1..xn once the size is known
            }
            return Err(Diagnostic::new("the problem has no `coordinates`")
                .in_file(self.source)
                .help("list the generalised coordinates, e.g. coordinates = [\"x1\", \"x2\"]"));
        };
        let DeValue::Array(arr) = item.get_ref() else {
            return Err(self
                .err(
                    "`coordinates` must be a list of names",
                    item.span(),
                    "coordinates",
                )
                .help("write coordinates = [\"x1\", \"x2\"]"));
        };
        if arr.is_empty() {
            return Err(self
                .err("`coordinates` is empty", item.span(), "coordinates")
                .help("list at least one generalised coordinate"));
        }
        let mut out: Vec<Coordinate> = Vec::new();
        for (i, c) in arr.iter().enumerate() {
            let key = format!("coordinates[{i}]");
            let name = self.string(c, &key)?;
            if !valid_name(name) || RESERVED.contains(&name) || FUNCTIONS.contains(&name) {
                return Err(self
                    .err(format!("`{name}` cannot be a coordinate name"), c.span(), &key)
                    .help("use a name of letters, digits and `_` starting with a letter, other than t, pi, lambda, omega, j and the function names"));
            }
            if out.iter().any(|o| o.name == name) {
                return Err(self
                    .err(
                        format!("coordinate `{name}` is listed twice"),
                        c.span(),
                        &key,
                    )
                    .help("each generalised coordinate appears once"));
            }
            out.push(Coordinate {
                name: name.to_string(),
                var: Var::symbol(name),
                velocity: Var::symbol(&format!("{name}'")),
                acceleration: Var::symbol(&format!("{name}''")),
                loc: self.loc(&key, c),
            });
        }
        Ok(out)
    }

    /// Every parameter's chain of definitions resolves exactly, within the budget, and a
    /// value that is a number fits floating point.
    fn check_values(&self, problem: &Problem) -> Result<(), Diagnostic> {
        let at = |p: &Parameter| {
            p.value
                .as_ref()
                .map(|v| v.loc.clone())
                .or_else(|| p.loc.clone())
                .map_or_else(|| (0..0, p.name.clone()), |l| (l.span, l.key))
        };
        let values = match problem.resolve_values() {
            Ok(v) => v,
            Err((p, error)) => {
                let (span, key) = at(p);
                let name = &p.name;
                // the chain divided by zero, so it resolved within budget
                let resolved = match error {
                    ChainError::ZeroDenominator => problem.exact_values(),
                    ChainError::TooLarge => HashMap::new(),
                };
                let zeros: Vec<String> = p
                    .value
                    .iter()
                    .flat_map(|v| v.value.symbols())
                    .filter(|s| resolved.get(s).is_some_and(RatFunc::is_zero))
                    .map(|s| format!("`{s}` is 0"))
                    .collect();
                let because = if zeros.is_empty() {
                    String::new()
                } else {
                    format!(": {}", zeros.join(", "))
                };
                return Err(match error {
                    ChainError::ZeroDenominator => self
                        .err(
                            format!("the value of `{name}` divides by zero{because}"),
                            span,
                            &key,
                        )
                        .help("with the values of the parameters it is defined from, a denominator of its definition is 0: correct the value it divides by (a parameter that is 0, a length that is 0 m)"),
                    ChainError::TooLarge => self
                        .err(
                            format!("the value of `{name}` is too large to expand exactly"),
                            span,
                            &key,
                        )
                        .help("with its chain of definitions substituted it exceeds the exact layer's work budget (repeated powers of sums, huge numbers): write a smaller expression, or leave a parameter symbolic"),
                });
            }
        };
        for p in &problem.parameters {
            let Some(value) = values.get(&p.var) else {
                continue;
            };
            if !value.vars().iter().all(|v| v.is_numeric()) {
                continue;
            }
            let (span, key) = at(p);
            let what = format!("the value of `{}`", p.name);
            self.representable(
                value,
                value.eval_f64(&|_| None),
                f64::MAX,
                &what,
                span,
                &key,
            )?;
        }
        let Some(initial) = &problem.initial else {
            return Ok(());
        };
        let lists = [
            ("displacement", &initial.displacements),
            ("velocity", &initial.velocities),
        ];
        for (own, list) in lists {
            for (i, e) in list {
                let x = e.value.eval_f64(&|v| values.get(&v)?.eval_f64(&|_| None));
                let what = format!("the initial {own} of `{}`", problem.coordinates[*i].name);
                self.representable(
                    &e.value,
                    x,
                    MAX_INITIAL,
                    &what,
                    e.loc.span.clone(),
                    &e.loc.key,
                )?;
            }
        }
        Ok(())
    }

    /// Refuses a value (exactly `value`, `x` in floating point, SI) that floating point
    /// cannot hold or that is above `limit` in size; zero is always held.
    pub(super) fn representable(
        &self,
        value: &RatFunc,
        x: Option<f64>,
        limit: f64,
        what: &str,
        span: std::ops::Range<usize>,
        key: &str,
    ) -> Result<(), Diagnostic> {
        let Some(x) = x.filter(|_| !value.is_zero()) else {
            return Ok(());
        };
        let size = decimal_exponent(value).map_or_else(String::new, |e| format!(" (about 1e{e})"));
        if !x.is_finite() || x.abs() > limit {
            let help = if limit < f64::MAX {
                format!("numbers are computed in floating point; an initial value above {limit:e} in SI units (m, rad, m/s, rad/s) is no vibration: check the value and its unit")
            } else {
                "numbers are computed in floating point, which reaches 1.8e308 in SI units: check the value and its unit".to_string()
            };
            return Err(self
                .err(
                    format!("{what} is too large for the numeric solution{size}"),
                    span,
                    key,
                )
                .help(help));
        }
        if x == 0.0 || x.abs() < f64::MIN_POSITIVE {
            return Err(self
                .err(format!("{what} is too small for the numeric solution{size}"), span, key)
                .help("numbers are computed in floating point, in which SI values below 2.2e-308 are lost (underflow): check the value and its unit, or give 0 if it is meant to be zero"));
        }
        Ok(())
    }

    fn parameters(
        &self,
        item: Option<&DeItem>,
        symbols: &mut Symbols,
    ) -> Result<Vec<Parameter>, Diagnostic> {
        let Some(item) = item else {
            return Ok(Vec::new());
        };
        let table = self.table(item, "parameters")?;
        let entries = Self::entries(table);
        for (k, _) in &entries {
            let name = k.get_ref().as_ref();
            let key = format!("parameters.{name}");
            if !valid_name(name) || RESERVED.contains(&name) || FUNCTIONS.contains(&name) {
                return Err(self
                    .err(format!("`{name}` cannot be a parameter name"), k.span(), &key)
                    .help("use letters, digits and `_`, starting with a letter; t, pi, lambda, omega, j and function names are reserved"));
            }
            if symbols.coordinates.iter().any(|c| c == name) {
                return Err(self
                    .err(
                        format!("`{name}` is both a coordinate and a parameter"),
                        k.span(),
                        &key,
                    )
                    .help("rename the parameter or remove it from [parameters]"));
            }
            symbols.declare(name);
        }
        let mut out = Vec::new();
        for (k, v) in entries {
            let name = k.get_ref().as_ref();
            let key = format!("parameters.{name}");
            let (value_item, description, unit_override) = match v.get_ref() {
                DeValue::Table(t) => {
                    for (tk, _) in Self::entries(t) {
                        if !["value", "description", "unit"].contains(&tk.get_ref().as_ref()) {
                            return Err(self
                                .err(
                                    format!("unknown key `{}` in parameter `{name}`", tk.get_ref()),
                                    tk.span(),
                                    &key,
                                )
                                .help("a parameter table may have value, description and unit"));
                        }
                    }
                    let d = t
                        .get("description")
                        .map(|d| {
                            self.text(d, &format!("{key}.description"))
                                .map(str::to_string)
                        })
                        .transpose()?;
                    let u = t
                        .get("unit")
                        .map(|d| self.string(d, &format!("{key}.unit")).map(str::to_string))
                        .transpose()?;
                    (t.get("value"), d, u)
                }
                _ => (Some(v), None, None),
            };
            let (value, unit) = match value_item {
                None => (None, unit_override),
                Some(vi) => {
                    let vkey = if value_item.map(|x| x.span()) == Some(v.span()) {
                        key.clone()
                    } else {
                        format!("{key}.value")
                    };
                    let (e, unit) = self.quantity(vi, &vkey, Context::Parameter, symbols)?;
                    (Some(e), unit.or(unit_override))
                }
            };
            out.push(Parameter {
                name: name.to_string(),
                var: Var::symbol(name),
                value,
                unit,
                description,
                loc: Some(Loc {
                    key: key.clone(),
                    span: k.span(),
                    content_start: None,
                }),
                implicit: false,
                dimension: None,
            });
        }
        self.check_cycles(&out)?;
        Ok(out)
    }

    fn check_cycles(&self, params: &[Parameter]) -> Result<(), Diagnostic> {
        let index: HashMap<Var, usize> =
            params.iter().enumerate().map(|(i, p)| (p.var, i)).collect();
        // 0 = unvisited, 1 = in progress, 2 = done
        let mut state = vec![0u8; params.len()];
        fn visit(
            i: usize,
            params: &[Parameter],
            index: &HashMap<Var, usize>,
            state: &mut [u8],
            path: &mut Vec<usize>,
        ) -> Option<Vec<usize>> {
            if state[i] == 2 {
                return None;
            }
            if state[i] == 1 {
                let start = path.iter().position(|&p| p == i).unwrap_or(0);
                return Some(path[start..].to_vec());
            }
            state[i] = 1;
            path.push(i);
            if let Some(v) = &params[i].value {
                for s in v.value.symbols() {
                    if let Some(&j) = index.get(&s) {
                        if let Some(c) = visit(j, params, index, state, path) {
                            return Some(c);
                        }
                    }
                }
            }
            path.pop();
            state[i] = 2;
            None
        }
        for i in 0..params.len() {
            if let Some(cycle) = visit(i, params, &index, &mut state, &mut Vec::new()) {
                let names: Vec<&str> = cycle.iter().map(|&j| params[j].name.as_str()).collect();
                let p = &params[cycle[0]];
                let loc = p
                    .value
                    .as_ref()
                    .map(|v| v.loc.clone())
                    .or(p.loc.clone())
                    .expect("declared");
                return Err(self
                    .err(
                        format!(
                            "the parameter values refer to each other in a circle: {} -> {}",
                            names.join(" -> "),
                            names[0]
                        ),
                        loc.span,
                        &loc.key,
                    )
                    .help("give one of them a number, or leave it symbolic with `{}`"));
            }
        }
        Ok(())
    }

    fn forces(
        &self,
        item: Option<&DeItem>,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
    ) -> Result<Vec<Option<Expression>>, Diagnostic> {
        let mut out = vec![None; coordinates.len()];
        let Some(item) = item else {
            return Ok(out);
        };
        let table = self.table(item, "forces")?;
        for (k, v) in Self::entries(table) {
            let name = k.get_ref().as_ref();
            let key = format!("forces.{name}");
            let Some(i) = coordinates.iter().position(|c| c.name == name) else {
                let names: Vec<&str> = coordinates.iter().map(|c| c.name.as_str()).collect();
                return Err(self
                    .err(format!("`{name}` is not a coordinate"), k.span(), &key)
                    .help(format!(
                        "[forces] gives the generalised force on each coordinate: {}",
                        names.join(", ")
                    )));
            };
            out[i] = Some(self.expression(v, &key, Context::Force, symbols)?);
        }
        Ok(out)
    }

    fn energies(
        &self,
        item: &DeItem,
        forces: Vec<Option<Expression>>,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
    ) -> Result<Energies, Diagnostic> {
        let table = self.table(item, "energies")?;
        for (k, _) in Self::entries(table) {
            if !["kinetic", "potential", "dissipation"].contains(&k.get_ref().as_ref()) {
                return Err(self
                    .err(
                        format!("unknown key `{}` in [energies]", k.get_ref()),
                        k.span(),
                        "energies",
                    )
                    .help("[energies] has kinetic, potential and (optionally) dissipation"));
            }
        }
        let required = |name: &str| {
            table.get(name).ok_or_else(|| {
                Diagnostic::new(format!("[energies] has no `{name}`"))
                    .at(self.source, item.span().start..item.span().start + 1)
                    .key("energies")
                    .help(format!("add {name} = \"...\" (use \"0\" if there is none)"))
            })
        };
        let kinetic = self.expression(
            required("kinetic")?,
            "energies.kinetic",
            Context::Kinetic,
            symbols,
        )?;
        let potential = self.expression(
            required("potential")?,
            "energies.potential",
            Context::Potential,
            symbols,
        )?;
        let dissipation = table
            .get("dissipation")
            .map(|d| self.expression(d, "energies.dissipation", Context::Dissipation, symbols))
            .transpose()?;
        for c in coordinates {
            if !kinetic.value.depends_on(c.velocity) {
                return Err(self
                    .err(
                        format!("the velocity {}' does not appear in the kinetic energy", c.name),
                        kinetic.loc.span.clone(),
                        "energies.kinetic",
                    )
                    .help(format!(
                        "every coordinate needs inertia: add its term, e.g. 1/2*m*{}'^2, or remove `{}` from coordinates",
                        c.name, c.name
                    )));
            }
        }
        Ok(Energies {
            kinetic,
            potential,
            dissipation,
            forces,
        })
    }

    fn matrices(
        &self,
        item: &DeItem,
        forces: Vec<Option<Expression>>,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
    ) -> Result<Matrices, Diagnostic> {
        let table = self.table(item, "matrices")?;
        for (k, _) in Self::entries(table) {
            if !["mass", "stiffness", "flexibility", "damping"].contains(&k.get_ref().as_ref()) {
                return Err(self
                    .err(
                        format!("unknown key `{}` in [matrices]", k.get_ref()),
                        k.span(),
                        "matrices",
                    )
                    .help(
                        "[matrices] has mass, stiffness or flexibility, and (optionally) damping",
                    ));
            }
        }
        let Some(mass_item) = table.get("mass") else {
            return Err(self
                .err("[matrices] has no `mass`", item.span(), "matrices")
                .help(
                    "add mass = [[m1, 0], [0, m2]] or mass = { factor = \"m\", entries = [...] }",
                ));
        };
        let mass = self.matrix(mass_item, "matrices.mass", symbols)?;
        let (kind, stiff_item, skey) = match (table.get("stiffness"), table.get("flexibility")) {
            (Some(s), None) => (StiffnessKind::Stiffness, s, "matrices.stiffness"),
            (None, Some(f)) => (StiffnessKind::Flexibility, f, "matrices.flexibility"),
            (Some(_), Some(f)) => {
                return Err(self
                    .err("give either `stiffness` or `flexibility`, not both", f.span(), "matrices.flexibility")
                    .help("the stiffness matrix is the inverse of the flexibility matrix; keep one"))
            }
            (None, None) => {
                return Err(self
                    .err("[matrices] has neither `stiffness` nor `flexibility`", item.span(), "matrices")
                    .help("add stiffness = [[...]] or flexibility = { factor = \"...\", entries = [[...]] }"))
            }
        };
        let stiffness = self.matrix(stiff_item, skey, symbols)?;
        let damping = table
            .get("damping")
            .map(|d| self.matrix(d, "matrices.damping", symbols))
            .transpose()?;
        let n = mass.value.rows();
        if !coordinates.is_empty() && coordinates.len() != n {
            return Err(self
                .err(
                    format!(
                        "the mass matrix is {n} x {n} but there are {} coordinates",
                        coordinates.len()
                    ),
                    mass.loc.span.clone(),
                    "matrices.mass",
                )
                .help("give one row and column per coordinate"));
        }
        for other in std::iter::once((&stiffness, skey))
            .chain(damping.as_ref().map(|d| (d, "matrices.damping")))
        {
            if other.0.value.rows() != n {
                let m = other.0.value.rows();
                return Err(self
                    .err(
                        format!("this matrix is {m} x {m} but the mass matrix is {n} x {n}"),
                        other.0.loc.span.clone(),
                        other.1,
                    )
                    .help("all matrices have one row and column per coordinate"));
            }
        }
        let forces = if coordinates.is_empty() {
            vec![None; n]
        } else {
            forces
        };
        Ok(Matrices {
            mass,
            stiffness_kind: kind,
            stiffness,
            damping,
            forces,
        })
    }

    fn matrix(
        &self,
        item: &DeItem,
        key: &str,
        symbols: &mut Symbols,
    ) -> Result<MatrixInput, Diagnostic> {
        let (factor, entries_item) = match item.get_ref() {
            DeValue::Table(t) => {
                for (k, _) in Self::entries(t) {
                    if !["factor", "entries"].contains(&k.get_ref().as_ref()) {
                        return Err(self
                            .err(
                                format!("unknown key `{}` in `{key}`", k.get_ref()),
                                k.span(),
                                key,
                            )
                            .help("a matrix table has `factor` and `entries`"));
                    }
                }
                let f = t
                    .get("factor")
                    .map(|f| self.expression(f, &format!("{key}.factor"), Context::Matrix, symbols))
                    .transpose()?;
                let Some(e) = t.get("entries") else {
                    return Err(self
                        .err(format!("`{key}` has no `entries`"), item.span(), key)
                        .help("add entries = [[...], [...]]"));
                };
                (f, e)
            }
            _ => (None, item),
        };
        let shape_help = "write a square matrix as a list of rows, e.g. [[2, -1], [-1, 2]]";
        let DeValue::Array(rows) = entries_item.get_ref() else {
            return Err(self
                .err(
                    format!("`{key}` must be a list of rows"),
                    entries_item.span(),
                    key,
                )
                .help(shape_help));
        };
        let n = rows.len();
        if n == 0 {
            return Err(self
                .err(format!("`{key}` is empty"), entries_item.span(), key)
                .help(shape_help));
        }
        let mut values = Vec::with_capacity(n);
        let mut texts = Vec::with_capacity(n);
        let mut cells_read = Vec::with_capacity(n);
        for (i, row) in rows.iter().enumerate() {
            let DeValue::Array(cells) = row.get_ref() else {
                return Err(self
                    .err(
                        format!("row {} of `{key}` is not a list", i + 1),
                        row.span(),
                        key,
                    )
                    .help(shape_help));
            };
            if cells.len() != n {
                return Err(self
                    .err(
                        format!("row {} of `{key}` has {} entries; the matrix has {n} rows, so it must be {n} x {n}", i + 1, cells.len()),
                        row.span(),
                        key,
                    )
                    .help(shape_help));
            }
            let mut vrow = Vec::with_capacity(n);
            let mut trow = Vec::with_capacity(n);
            let mut crow = Vec::with_capacity(n);
            for (j, cell) in cells.iter().enumerate() {
                let ckey = format!("{key}[{i}][{j}]");
                let e = self.expression(cell, &ckey, Context::Matrix, symbols)?;
                trow.push(e.text.clone());
                vrow.push(match &factor {
                    Some(f) => e.value.mul(&f.value),
                    None => e.value.clone(),
                });
                crow.push(e);
            }
            values.push(vrow);
            texts.push(trow);
            cells_read.push(crow);
        }
        let value = Matrix::from_rows(values);
        if let Some((i, j)) = value.asymmetry() {
            let cell = match rows[i].get_ref() {
                DeValue::Array(c) => c[j].span(),
                _ => item.span(),
            };
            return Err(self
                .err(format!("`{key}` is not symmetric: entry ({}, {}) differs from entry ({}, {})", i + 1, j + 1, j + 1, i + 1), cell, key)
                .help("mass, stiffness, flexibility and damping matrices are symmetric (Maxwell's reciprocal theorem); check the entry"));
        }
        Ok(MatrixInput {
            value,
            factor,
            entries: texts,
            cells: cells_read,
            loc: self.loc(key, item),
        })
    }

    fn equilibrium(
        &self,
        item: Option<&DeItem>,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
    ) -> Result<Vec<(usize, Expression)>, Diagnostic> {
        let Some(item) = item else {
            return Ok(Vec::new());
        };
        let table = self.table(item, "equilibrium")?;
        let mut out = Vec::new();
        for (k, v) in Self::entries(table) {
            let name = k.get_ref().as_ref();
            let key = format!("equilibrium.{name}");
            let Some(i) = coordinates.iter().position(|c| c.name == name) else {
                return Err(self
                    .err(format!("`{name}` is not a coordinate"), k.span(), &key)
                    .help("[equilibrium] gives the static position of each coordinate"));
            };
            out.push((i, self.expression(v, &key, Context::Equilibrium, symbols)?));
        }
        Ok(out)
    }

    /// `show = ["energies"]`: what the question states.
    fn shown(&self, item: Option<&DeItem>) -> Result<Vec<Shown>, Diagnostic> {
        let Some(item) = item else {
            return Ok(Vec::new());
        };
        let help = format!("write show = [\"energies\"] to state the energies on the question sheet (what may be shown: {})", Shown::NAMES);
        let DeValue::Array(items) = item.get_ref() else {
            return Err(self
                .err("`show` must be a list", item.span(), "show")
                .help(help));
        };
        let mut out = Vec::new();
        for v in items {
            let shown = match v.get_ref() {
                DeValue::String(s) => Shown::parse(s),
                _ => None,
            };
            match shown {
                Some(s) if !out.contains(&s) => out.push(s),
                Some(_) => {}
                None => {
                    return Err(self
                        .err("unknown entry of `show`", v.span(), "show")
                        .help(help.clone()))
                }
            }
        }
        Ok(out)
    }

    fn options(&self, item: Option<&DeItem>, symbols: &mut Symbols) -> Result<Options, Diagnostic> {
        let mut options = Options {
            show: Vec::new(),
            normalise: Normalisation::Max,
            operating_speed: None,
            allow_negative_damping: None,
            modes: None,
            shift: None,
        };
        let Some(item) = item else {
            return Ok(options);
        };
        let table = self.table(item, "solve")?;
        for (k, v) in Self::entries(table) {
            let name = k.get_ref().as_ref();
            let key = format!("solve.{name}");
            match name {
                "normalise" | "normalize" => {
                    let s = self.string(v, &key)?;
                    options.normalise = match s {
                        "max" => Normalisation::Max,
                        "first" => Normalisation::First,
                        "mass" => Normalisation::Mass,
                        _ => {
                            return Err(self
                                .err(format!("unknown normalisation `{s}`"), v.span(), &key)
                                .help("use \"max\" (largest component 1), \"first\" (first component 1) or \"mass\" (u^T M u = 1)"))
                        }
                    };
                }
                "allow_negative_damping" => match v.get_ref() {
                    DeValue::Boolean(true) => {
                        options.allow_negative_damping = Some(self.loc(&key, v));
                    }
                    DeValue::Boolean(false) => {}
                    _ => {
                        return Err(self
                            .err("`allow_negative_damping` must be true or false", v.span(), &key)
                            .help("write allow_negative_damping = true for a self-excited system with negative damping"))
                    }
                },
                "operating_speed" => {
                    let (e, _) = self.quantity(v, &key, Context::Parameter, symbols)?;
                    let unit_dims = match units::split_quantity(&e.text) {
                        Some((_, us)) => units::parse_unit(e.text[us..].trim_end())
                            .map(|u| u.dims)
                            .ok(),
                        None => None,
                    };
                    if let Some(d) = unit_dims {
                        if d[0] != 0 || d[1] != 0 || d[2] != -1 {
                            return Err(self
                                .err(
                                    "the operating speed must be a speed of rotation",
                                    v.span(),
                                    &key,
                                )
                                .help("write it in rev/min, rpm, Hz or rad/s, e.g. \"1800 rpm\""));
                        }
                    }
                    // a number is checked here; a speed in the parameters at the analysis
                    let value = e.value.eval_f64(&|_| None);
                    if let Some(problem) = value.and_then(units::frequency_out_of_range) {
                        return Err(self
                            .err(
                                format!("the operating speed `{}` {problem}", e.text),
                                v.span(),
                                &key,
                            )
                            .help(units::FREQUENCY_RANGE_HELP));
                    }
                    options.operating_speed = Some(Speed {
                        text: e.text.clone(),
                        rad_per_s: e.value,
                        loc: e.loc,
                    });
                }
                "modes" => {
                    let n = self.count(v, &key, 1..=super::matrix_market::MAX_MODES)?;
                    options.modes = Some((n, self.loc(&key, v)));
                }
                "shift" => options.shift = Some(self.shift(v, &key, symbols)?),
                _ => {
                    return Err(self
                        .err(format!("unknown key `{name}` in [solve]"), k.span(), &key)
                        .help("[solve] has normalise, operating_speed, allow_negative_damping, and for models given by files modes and shift"))
                }
            }
        }
        Ok(options)
    }
}
