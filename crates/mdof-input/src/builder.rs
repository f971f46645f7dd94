//! A problem built in code, without a problem file: every section a problem file has. The
//! builder keeps each call's data, in any call order, writes the problem as its file would
//! read and reads it back, so a problem built in code is checked exactly as a file is
//! (units, dimensions, symbols, every section's rules); an error names the builder call and
//! the key at fault (`in the builder call .energies(...)`, key `energies.potential`).
//!
//! Typed calls cover the parameters (values with units, descriptions, symbols), the
//! energies and dissipation, the forces, the matrices (mass, stiffness, damping,
//! flexibility), the initial conditions, the forced response, matrix iteration, the solve
//! options; [`ProblemBuilder::section`] adds any other table (`beam`, `elements`,
//! `dunkerley`, `rayleigh`, `whirling`, `marking`, ...) as a TOML table.

use super::diagnostic::{Diagnostic, Source};
use super::schema::Problem;
use std::collections::HashMap;
use std::fmt::Write;

/// A matrix as expressions, row by row.
type Rows = Vec<Vec<String>>;

/// A key of a section, its value in TOML, and the builder call that set it.
#[derive(Clone, Debug)]
struct Entry {
    key: String,
    value: String,
    call: &'static str,
}

/// A problem assembled in code: see [`Problem::builder`] (the front crate `mdof` has an
/// example).
#[derive(Clone, Debug)]
pub struct ProblemBuilder {
    title: String,
    description: Option<String>,
    coordinates: Vec<String>,
    /// `[section]` and its entries, in the order a problem file writes them.
    sections: Vec<(String, Vec<Entry>)>,
    /// The pairs of the inline tables built a call at a time, by section and key.
    pairs: HashMap<(String, String), Vec<(String, String)>>,
}

/// The order of the sections in the file written (a problem file's usual order).
const ORDER: &[&str] = &[
    "parameters",
    "energies",
    "matrices",
    "forces",
    "equilibrium",
    "beam",
    "elements",
    "initial",
    "response",
    "matrix_iteration",
    "dunkerley",
    "rayleigh",
    "whirling",
    "solve",
    "marking",
];

fn rows<R, E>(m: impl IntoIterator<Item = R>) -> Rows
where
    R: IntoIterator<Item = E>,
    E: ToString,
{
    m.into_iter()
        .map(|r| r.into_iter().map(|e| e.to_string()).collect())
        .collect()
}

/// A TOML basic string.
pub fn quoted(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A TOML key, quoted unless it is bare.
fn key(s: &str) -> String {
    let bare = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if bare {
        s.to_string()
    } else {
        quoted(s)
    }
}

fn matrix(m: &[Vec<String>]) -> String {
    let rows: Vec<String> = m
        .iter()
        .map(|r| {
            let cells: Vec<String> = r.iter().map(|e| quoted(e)).collect();
            format!("[{}]", cells.join(", "))
        })
        .collect();
    format!("[{}]", rows.join(", "))
}

fn list<S: AsRef<str>>(items: impl IntoIterator<Item = S>) -> String {
    let cells: Vec<String> = items.into_iter().map(|s| quoted(s.as_ref())).collect();
    format!("[{}]", cells.join(", "))
}

/// An inline table of strings: `{ x1 = "10 mm" }`.
fn inline(pairs: &[(String, String)]) -> String {
    let cells: Vec<String> = pairs
        .iter()
        .map(|(k, v)| format!("{} = {}", key(k), quoted(v)))
        .collect();
    format!("{{ {} }}", cells.join(", "))
}

/// A TOML value written inline: strings quoted, arrays and tables on one line.
fn value_text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => quoted(s),
        toml::Value::Integer(n) => n.to_string(),
        toml::Value::Float(x) => format!("{x:?}"),
        toml::Value::Boolean(b) => b.to_string(),
        toml::Value::Datetime(d) => d.to_string(),
        toml::Value::Array(items) => {
            let cells: Vec<String> = items.iter().map(value_text).collect();
            format!("[{}]", cells.join(", "))
        }
        toml::Value::Table(t) => {
            let cells: Vec<String> = t
                .iter()
                .map(|(k, x)| format!("{} = {}", key(k), value_text(x)))
                .collect();
            format!("{{ {} }}", cells.join(", "))
        }
    }
}

impl Problem {
    /// A problem built in code, titled `title`.
    pub fn builder(title: impl Into<String>) -> ProblemBuilder {
        ProblemBuilder {
            title: title.into(),
            description: None,
            coordinates: Vec::new(),
            sections: Vec::new(),
            pairs: HashMap::new(),
        }
    }
}

impl ProblemBuilder {
    /// Sets `[section] key = value` (a TOML value), replacing an earlier one.
    fn set(&mut self, section: &str, k: &str, value: String, call: &'static str) {
        let entries = match self.sections.iter().position(|(s, _)| s == section) {
            Some(i) => &mut self.sections[i].1,
            None => {
                self.sections.push((section.to_string(), Vec::new()));
                &mut self.sections.last_mut().expect("just pushed").1
            }
        };
        let entry = Entry {
            key: k.to_string(),
            value,
            call,
        };
        match entries.iter_mut().find(|e| e.key == k) {
            Some(e) => *e = entry,
            None => entries.push(entry),
        }
    }

    /// The inline table of `[section] k`, with `name = value` added (initial conditions,
    /// response amplitudes).
    fn add_to_table(&mut self, section: &str, k: &str, pair: (String, String), call: &'static str) {
        let mut pairs = self
            .pairs
            .remove(&(section.to_string(), k.to_string()))
            .unwrap_or_default();
        pairs.retain(|(n, _)| *n != pair.0);
        pairs.push(pair);
        self.set(section, k, inline(&pairs), call);
        self.pairs
            .insert((section.to_string(), k.to_string()), pairs);
    }

    /// The question, in the description's Markdown subset.
    pub fn description(mut self, text: impl Into<String>) -> Self {
        self.description = Some(text.into());
        self
    }

    /// The generalised coordinates, in order (for matrices they default to x1, x2, ...).
    pub fn coordinates<S: Into<String>>(mut self, names: impl IntoIterator<Item = S>) -> Self {
        self.coordinates = names.into_iter().map(Into::into).collect();
        self
    }

    /// A parameter with its value as a problem file writes it: `"2 kg"`, `"G*J/L"`.
    pub fn parameter(mut self, name: impl Into<String>, value: impl Into<String>) -> Self {
        let name = name.into();
        self.set("parameters", &name, quoted(&value.into()), "parameter");
        self
    }

    /// A parameter with its value and what it stands for (shown in the parameter table).
    pub fn parameter_described(
        mut self,
        name: impl Into<String>,
        value: impl Into<String>,
        description: impl Into<String>,
    ) -> Self {
        let name = name.into();
        let table = format!(
            "{{ value = {}, description = {} }}",
            quoted(&value.into()),
            quoted(&description.into())
        );
        self.set("parameters", &name, table, "parameter_described");
        self
    }

    /// A parameter without a value: results stay in it.
    pub fn symbol(mut self, name: impl Into<String>) -> Self {
        let name = name.into();
        self.set("parameters", &name, "{}".into(), "symbol");
        self
    }

    /// A parameter without a value, with its unit (a base motion `h` in m) and, if not
    /// empty, a description.
    pub fn symbol_with_unit(
        mut self,
        name: impl Into<String>,
        unit: impl Into<String>,
        description: impl Into<String>,
    ) -> Self {
        let name = name.into();
        let description = description.into();
        let mut table = format!("{{ unit = {}", quoted(&unit.into()));
        if !description.is_empty() {
            let _ = write!(table, ", description = {}", quoted(&description));
        }
        table.push_str(" }");
        self.set("parameters", &name, table, "symbol_with_unit");
        self
    }

    /// The kinetic and potential energies.
    pub fn energies(mut self, kinetic: impl Into<String>, potential: impl Into<String>) -> Self {
        self.set("energies", "kinetic", quoted(&kinetic.into()), "energies");
        self.set(
            "energies",
            "potential",
            quoted(&potential.into()),
            "energies",
        );
        self
    }

    /// Rayleigh's dissipation function (before or after [`energies`](Self::energies)).
    pub fn dissipation(mut self, d: impl Into<String>) -> Self {
        self.set("energies", "dissipation", quoted(&d.into()), "dissipation");
        self
    }

    /// The generalised force on a coordinate.
    pub fn force(mut self, coordinate: impl Into<String>, force: impl Into<String>) -> Self {
        let c = coordinate.into();
        self.set("forces", &c, quoted(&force.into()), "force");
        self
    }

    /// The mass matrix, row by row; entries are expressions (`"m"`, `0`, `"2*M"`).
    pub fn mass_matrix<R, E>(mut self, m: impl IntoIterator<Item = R>) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        self.set("matrices", "mass", matrix(&rows(m)), "mass_matrix");
        self
    }

    /// The stiffness matrix, row by row.
    pub fn stiffness_matrix<R, E>(mut self, k: impl IntoIterator<Item = R>) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        self.set(
            "matrices",
            "stiffness",
            matrix(&rows(k)),
            "stiffness_matrix",
        );
        self
    }

    /// The damping matrix, row by row.
    pub fn damping_matrix<R, E>(mut self, c: impl IntoIterator<Item = R>) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        self.set("matrices", "damping", matrix(&rows(c)), "damping_matrix");
        self
    }

    /// The flexibility matrix (influence coefficients), row by row, instead of the stiffness.
    pub fn flexibility_matrix<R, E>(mut self, a: impl IntoIterator<Item = R>) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        self.set(
            "matrices",
            "flexibility",
            matrix(&rows(a)),
            "flexibility_matrix",
        );
        self
    }

    /// An initial displacement x(0) of a coordinate (`"10 mm"`, `"2 deg"`).
    pub fn initial_displacement(
        mut self,
        coordinate: impl Into<String>,
        value: impl Into<String>,
    ) -> Self {
        let pair = (coordinate.into(), value.into());
        self.add_to_table("initial", "displacements", pair, "initial_displacement");
        self
    }

    /// An initial velocity x'(0) of a coordinate (`"3 rad/s"`).
    pub fn initial_velocity(
        mut self,
        coordinate: impl Into<String>,
        value: impl Into<String>,
    ) -> Self {
        let pair = (coordinate.into(), value.into());
        self.add_to_table("initial", "velocities", pair, "initial_velocity");
        self
    }

    /// The forced response: where unit harmonic forces (or base motions) act, and the
    /// coordinates whose response is asked (empty: every coordinate).
    pub fn response<S: AsRef<str>, T: AsRef<str>>(
        mut self,
        inputs: impl IntoIterator<Item = S>,
        outputs: impl IntoIterator<Item = T>,
    ) -> Self {
        self.set("response", "inputs", list(inputs), "response");
        let outputs = list(outputs);
        if outputs != "[]" {
            self.set("response", "outputs", outputs, "response");
        }
        self
    }

    /// The response's frequencies as a sweep: `from` and `to` with units (`"1 Hz"`), the
    /// number of points and the spacing (`"log"` or `"linear"`).
    pub fn response_sweep(
        mut self,
        from: impl Into<String>,
        to: impl Into<String>,
        points: usize,
        spacing: &str,
    ) -> Self {
        let table = format!(
            "{{ from = {}, to = {}, points = {points}, spacing = {} }}",
            quoted(&from.into()),
            quoted(&to.into()),
            quoted(spacing)
        );
        self.set("response", "frequencies", table, "response_sweep");
        self
    }

    /// The response's frequencies as a list (`["5 rad/s", "1.5 Hz"]`).
    pub fn response_frequencies<S: AsRef<str>>(
        mut self,
        list_: impl IntoIterator<Item = S>,
    ) -> Self {
        self.set(
            "response",
            "frequencies",
            list(list_),
            "response_frequencies",
        );
        self
    }

    /// The route or routes of the response: `"direct"`, `"modal"` or `"both"`.
    pub fn response_method(mut self, method: &str) -> Self {
        self.set("response", "method", quoted(method), "response_method");
        self
    }

    /// One modal damping ratio for every mode, replacing the damping matrix in the response.
    pub fn modal_damping(mut self, ratio: f64) -> Self {
        self.set(
            "response",
            "modal_damping",
            format!("{ratio:?}"),
            "modal_damping",
        );
        self
    }

    /// The amplitude of the harmonic force on an input (an expression), for X = H F.
    pub fn response_force(
        mut self,
        input: impl Into<String>,
        amplitude: impl Into<String>,
    ) -> Self {
        let pair = (input.into(), amplitude.into());
        self.add_to_table("response", "force", pair, "response_force");
        self
    }

    /// Matrix iteration from a start vector, a fixed number of iterations (exact) or, with
    /// `None`, to the default tolerance (in numbers).
    pub fn matrix_iteration<S: AsRef<str>>(
        mut self,
        start: impl IntoIterator<Item = S>,
        iterations: Option<usize>,
    ) -> Self {
        self.set("matrix_iteration", "start", list(start), "matrix_iteration");
        if let Some(n) = iterations {
            self.set(
                "matrix_iteration",
                "iterations",
                n.to_string(),
                "matrix_iteration",
            );
        }
        self
    }

    /// A `[solve]` option as a string: `normalise` (`"max"`, `"first"`, `"mass"`) or
    /// `operating_speed` (`"1800 rpm"`).
    pub fn solve_option(mut self, option: &str, value: impl Into<String>) -> Self {
        self.set("solve", option, quoted(&value.into()), "solve_option");
        self
    }

    /// Any other section as a TOML table (`beam`, `elements`, `equilibrium`, `dunkerley`,
    /// `rayleigh`, `whirling`, `marking`): each key set as it is given, checked as the
    /// problem file's section is.
    pub fn section(mut self, name: &str, table: toml::Table) -> Self {
        for (k, v) in table {
            self.set(name, &k, value_text(&v), "section");
        }
        self
    }

    /// The problem as its file would read, with the builder call of each line (1-based).
    fn to_toml(&self) -> (String, Vec<(usize, &'static str)>) {
        let mut out = String::new();
        let mut calls = Vec::new();
        let _ = writeln!(out, "title = {}", quoted(&self.title));
        if let Some(d) = &self.description {
            let _ = writeln!(out, "description = {}", quoted(d));
            calls.push((out.lines().count(), "description"));
        }
        if !self.coordinates.is_empty() {
            let names: Vec<String> = self.coordinates.iter().map(|c| quoted(c)).collect();
            let _ = writeln!(out, "coordinates = [{}]", names.join(", "));
            calls.push((out.lines().count(), "coordinates"));
        }
        let mut sections: Vec<&(String, Vec<Entry>)> = self.sections.iter().collect();
        sections.sort_by_key(|(s, _)| ORDER.iter().position(|o| o == s).unwrap_or(ORDER.len()));
        for (name, entries) in sections {
            let _ = writeln!(out, "[{}]", key(name));
            for e in entries {
                let _ = writeln!(out, "{} = {}", key(&e.key), e.value);
                calls.push((out.lines().count(), e.call));
            }
        }
        (out, calls)
    }

    /// The problem, checked as a problem file is; an error names the builder call and the
    /// key at fault.
    pub fn build(self) -> Result<Problem, Diagnostic> {
        let (text, calls) = self.to_toml();
        Problem::parse(Source::new("built problem", text)).map_err(|d| {
            let call = d
                .location()
                .and_then(|(line, _)| calls.iter().find(|(l, _)| *l == line))
                .map(|(_, c)| *c);
            let mut out = Diagnostic::new(d.message.clone());
            if let Some(k) = &d.key {
                out = out.key(k.clone());
            }
            let help = match (call, &d.help) {
                (Some(c), Some(h)) => format!("in the builder call .{c}(...): {h}"),
                (Some(c), None) => format!("in the builder call .{c}(...)"),
                (None, Some(h)) => h.clone(),
                (None, None) => return out,
            };
            out.help(help)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings_are_escaped() {
        let b = Problem::builder("a \"quoted\" title\\").parameter("k 2", "1 N/m");
        let (t, _) = b.to_toml();
        assert!(t.contains(r#"title = "a \"quoted\" title\\""#), "{t}");
        assert!(t.contains(r#""k 2" = "1 N/m""#), "{t}");
    }

    #[test]
    fn an_error_names_the_call_and_the_key() {
        let e = Problem::builder("t")
            .coordinates(["x"])
            .parameter("m", "1 kg")
            .energies("1/2*m*x'^2", "1/2*kk*x^2")
            .build()
            .unwrap_err();
        let text = e.to_string();
        assert!(text.contains("unknown symbol `kk`"), "{text}");
        assert!(text.contains("energies.potential"), "{text}");
        assert!(
            text.contains("in the builder call .energies(...)"),
            "{text}"
        );
        assert!(!text.contains("built problem"), "{text}");
    }

    #[test]
    fn any_call_order_gives_the_same_problem() {
        let a = Problem::builder("t")
            .coordinates(["x1", "x2"])
            .dissipation("1/2*c*(x2' - x1')^2")
            .parameter("c", "2 N s/m")
            .energies(
                "1/2*m*x1'^2 + 1/2*m*x2'^2",
                "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2",
            )
            .parameter("m", "1 kg")
            .parameter("k", "100 N/m");
        let b = Problem::builder("t")
            .parameter("m", "1 kg")
            .parameter("k", "100 N/m")
            .parameter("c", "2 N s/m")
            .coordinates(["x1", "x2"])
            .energies(
                "1/2*m*x1'^2 + 1/2*m*x2'^2",
                "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2",
            )
            .dissipation("1/2*c*(x2' - x1')^2");
        let (ta, _) = a.to_toml();
        let (tb, _) = b.to_toml();
        assert!(ta.contains("dissipation = \"1/2*c*(x2' - x1')^2\""), "{ta}");
        assert_eq!(
            ta.lines().filter(|l| l.starts_with("dissipation")).count(),
            1
        );
        assert!(a.build().is_ok());
        assert!(b.build().is_ok());
        // the parameters keep their call order; every section is written in the file's order
        assert!(ta.find("[parameters]") < ta.find("[energies]"), "{ta}");
        assert!(tb.find("[parameters]") < tb.find("[energies]"), "{tb}");
    }

    #[test]
    fn every_section_has_a_call() {
        let p = Problem::builder("forced and released")
            .coordinates(["x1", "x2"])
            .parameter_described("m", "1 kg", "each mass")
            .parameter("k", "100 N/m")
            .symbol("F0")
            .mass_matrix([["m", "0"], ["0", "m"]])
            .stiffness_matrix([["2*k", "-k"], ["-k", "2*k"]])
            .initial_displacement("x1", "10 mm")
            .initial_velocity("x2", "0.1 m/s")
            .response(["x1"], ["x1", "x2"])
            .response_sweep("1 rad/s", "30 rad/s", 50, "log")
            .response_method("both")
            .modal_damping(0.02)
            .response_force("x1", "F0")
            .matrix_iteration(["1", "1"], Some(3))
            .solve_option("normalise", "mass")
            .build()
            .unwrap_or_else(|d| panic!("{d}"));
        assert_eq!(p.parameters.len(), 3);
        assert_eq!(p.parameters[0].description.as_deref(), Some("each mass"));
        assert!(p.initial.is_some());
        assert!(p.response.is_some());
        assert!(p.methods.iteration.is_some());
    }
}
