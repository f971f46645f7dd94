//! A problem built in code, without a problem file: every section a problem file has,
//! each by typed calls. The builder keeps each call's values, in any call order, and hands
//! them to the reader of problem files as its tree of values (`tree`), so that a problem
//! built in code is checked exactly as a file is (units, dimensions, symbols, every
//! section's rules) and gets the same error messages; an error names the builder call and
//! the key at fault (`in the builder call .energies(...)`, key `energies.potential`,
//! [`Diagnostic::call`](crate::diagnostic::Diagnostic::call)), and shows the value with
//! the fault marked.
//!
//! The calls cover the parameters (values with units, descriptions, symbols), the
//! energies and dissipation, the forces, the matrices (mass, stiffness, flexibility,
//! damping, each with a common factor if wanted), a beam ([`Beam`]), an element network
//! ([`Element`]), the equilibrium, the initial conditions, the forced response, matrix
//! iteration, Dunkerley, Rayleigh and whirling, the solve options and how answers are
//! marked. A built problem's
//! [`source`](crate::Problem::source) is the problem file it amounts to (nothing parses
//! it), which can be saved and solved as a file.

mod parts;
mod tree;

pub use crate::marking::Part;
pub use parts::{Beam, BendingSupport, Element, MatrixKind, Normalisation, Stiffness, Support};
pub use tree::quoted;

use super::schema::Problem;
use parts::rows;
use tree::{Entry, Section, Value};

/// A problem assembled in code: see [`Problem::builder`] (the front crate `mdof` has
/// examples).
#[derive(Clone, Debug)]
pub struct ProblemBuilder {
    /// The top level (`None`) and each `[section]` with its entries, in call order.
    sections: Vec<Section>,
}

/// The order of the sections in the problem file a built problem amounts to (a problem
/// file's usual order).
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

/// The name of a built problem where a file's path would be (`Diagnostic::path`).
pub const BUILT: &str = "built problem";

impl Problem {
    /// A problem built in code, titled `title`.
    pub fn builder(title: impl Into<String>) -> ProblemBuilder {
        ProblemBuilder {
            sections: vec![Section {
                name: None,
                entries: Vec::new(),
                call: "Problem::builder",
            }],
        }
        .set(None, "title", Value::Str(title.into()), "Problem::builder")
    }
}

impl ProblemBuilder {
    /// The section of that name (`None`: the top level), opened by `call` if it is new.
    fn section(&mut self, name: Option<&str>, call: &'static str) -> &mut Vec<Entry> {
        let i = match self.sections.iter().position(|s| s.name.as_deref() == name) {
            Some(i) => i,
            None => {
                self.sections.push(Section {
                    name: name.map(str::to_string),
                    entries: Vec::new(),
                    call,
                });
                self.sections.len() - 1
            }
        };
        &mut self.sections[i].entries
    }

    /// Sets `key = value` in a section, replacing an earlier one.
    fn set(mut self, section: Option<&str>, key: &str, value: Value, call: &'static str) -> Self {
        let entries = self.section(section, call);
        let entry = Entry {
            key: key.to_string(),
            value,
            call,
        };
        match entries.iter_mut().find(|e| e.key == key) {
            Some(e) => *e = entry,
            None => entries.push(entry),
        }
        self
    }

    /// Sets `[section] key` to a table with `name = value` added or replaced (initial
    /// conditions, response amplitudes).
    fn add_to_table(
        mut self,
        section: &str,
        key: &str,
        pair: (String, Value),
        call: &'static str,
    ) -> Self {
        let entries = self.section(Some(section), call);
        let mut pairs = match entries.iter().find(|e| e.key == key).map(|e| &e.value) {
            Some(Value::Table(pairs)) => pairs.clone(),
            _ => Vec::new(),
        };
        match pairs.iter_mut().find(|(n, _)| *n == pair.0) {
            Some(p) => *p = pair,
            None => pairs.push(pair),
        }
        self.set(Some(section), key, Value::Table(pairs), call)
    }

    /// Adds an entry, on a line of its own, to the list `[section] key`.
    fn push(mut self, section: &str, key: &str, item: Value, call: &'static str) -> Self {
        let entries = self.section(Some(section), call);
        match entries.iter_mut().find(|e| e.key == key) {
            Some(Entry {
                value: Value::Lines(items),
                ..
            }) => items.push((item, call)),
            _ => {
                let value = Value::Lines(vec![(item, call)]);
                return self.set(Some(section), key, value, call);
            }
        }
        self
    }

    /// The question, in the description's Markdown subset (`{{name}}` is filled with a
    /// parameter's value as given).
    pub fn description(self, text: impl Into<String>) -> Self {
        self.set(None, "description", Value::Str(text.into()), "description")
    }

    /// The generalised coordinates, in order (for matrices and a beam they default to x1,
    /// x2, ...).
    pub fn coordinates<S: Into<String>>(self, names: impl IntoIterator<Item = S>) -> Self {
        let names: Vec<String> = names.into_iter().map(Into::into).collect();
        self.set(None, "coordinates", Value::strings(names), "coordinates")
    }

    /// The question states the energies (T, U, D and the forces), which are then not to
    /// be derived (`show = ["energies"]`).
    pub fn show_energies(self) -> Self {
        self.set(None, "show", Value::strings(["energies"]), "show_energies")
    }

    /// A parameter with its value as a problem file writes it: `"2 kg"`, `"G*J/L"`.
    pub fn parameter(self, name: impl Into<String>, value: impl Into<String>) -> Self {
        let value = Value::Str(value.into());
        self.set(Some("parameters"), &name.into(), value, "parameter")
    }

    /// A parameter with its value and what it stands for (shown in the parameter table).
    pub fn parameter_described(
        self,
        name: impl Into<String>,
        value: impl Into<String>,
        description: impl Into<String>,
    ) -> Self {
        let table = Value::table([
            ("value", Some(Value::Str(value.into()))),
            ("description", Some(Value::Str(description.into()))),
        ]);
        self.set(
            Some("parameters"),
            &name.into(),
            table,
            "parameter_described",
        )
    }

    /// A parameter without a value: results stay in it.
    pub fn symbol(self, name: impl Into<String>) -> Self {
        self.set(
            Some("parameters"),
            &name.into(),
            Value::Table(Vec::new()),
            "symbol",
        )
    }

    /// A parameter without a value, with what it stands for.
    pub fn symbol_described(self, name: impl Into<String>, description: impl Into<String>) -> Self {
        let table = Value::table([("description", Some(Value::Str(description.into())))]);
        self.set(Some("parameters"), &name.into(), table, "symbol_described")
    }

    /// A parameter without a value, with its unit (a base motion `h` in m) and, if not
    /// empty, a description.
    pub fn symbol_with_unit(
        self,
        name: impl Into<String>,
        unit: impl Into<String>,
        description: impl Into<String>,
    ) -> Self {
        let description = description.into();
        let table = Value::table([
            ("unit", Some(Value::Str(unit.into()))),
            (
                "description",
                (!description.is_empty()).then_some(Value::Str(description)),
            ),
        ]);
        self.set(Some("parameters"), &name.into(), table, "symbol_with_unit")
    }

    /// The kinetic and potential energies.
    pub fn energies(self, kinetic: impl Into<String>, potential: impl Into<String>) -> Self {
        let kinetic = Value::Str(kinetic.into());
        self.set(Some("energies"), "kinetic", kinetic, "energies")
            .set(
                Some("energies"),
                "potential",
                Value::Str(potential.into()),
                "energies",
            )
    }

    /// Rayleigh's dissipation function (before or after [`energies`](Self::energies)).
    pub fn dissipation(self, d: impl Into<String>) -> Self {
        self.set(
            Some("energies"),
            "dissipation",
            Value::Str(d.into()),
            "dissipation",
        )
    }

    /// The generalised force on a coordinate (an expression, possibly in t).
    pub fn force(self, coordinate: impl Into<String>, force: impl Into<String>) -> Self {
        let force = Value::Str(force.into());
        self.set(Some("forces"), &coordinate.into(), force, "force")
    }

    /// A matrix of `[matrices]`, row by row; entries are expressions (`"m"`, `0`, `"2*M"`).
    pub fn matrix<R, E>(self, kind: MatrixKind, m: impl IntoIterator<Item = R>) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        self.set(Some("matrices"), kind.key(), Value::rows(rows(m)), "matrix")
    }

    /// A matrix of `[matrices]` as a common factor times its entries
    /// (`L^3/(768*EI)` times `[[9, 11, 7], ...]`), the entries shown as given.
    pub fn matrix_with_factor<R, E>(
        self,
        kind: MatrixKind,
        factor: impl Into<String>,
        entries: impl IntoIterator<Item = R>,
    ) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        let table = Value::table([
            ("factor", Some(Value::Str(factor.into()))),
            ("entries", Some(Value::rows(rows(entries)))),
        ]);
        self.set(Some("matrices"), kind.key(), table, "matrix_with_factor")
    }

    /// The mass matrix, row by row.
    pub fn mass_matrix<R, E>(self, m: impl IntoIterator<Item = R>) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        self.set(
            Some("matrices"),
            "mass",
            Value::rows(rows(m)),
            "mass_matrix",
        )
    }

    /// The stiffness matrix, row by row.
    pub fn stiffness_matrix<R, E>(self, k: impl IntoIterator<Item = R>) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        let k = Value::rows(rows(k));
        self.set(Some("matrices"), "stiffness", k, "stiffness_matrix")
    }

    /// The damping matrix, row by row.
    pub fn damping_matrix<R, E>(self, c: impl IntoIterator<Item = R>) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        let c = Value::rows(rows(c));
        self.set(Some("matrices"), "damping", c, "damping_matrix")
    }

    /// The flexibility matrix (influence coefficients), row by row, instead of the stiffness.
    pub fn flexibility_matrix<R, E>(self, a: impl IntoIterator<Item = R>) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        let a = Value::rows(rows(a));
        self.set(Some("matrices"), "flexibility", a, "flexibility_matrix")
    }

    /// The static equilibrium of a coordinate to linearise about (found and verified when
    /// not given).
    pub fn equilibrium(self, coordinate: impl Into<String>, value: impl Into<String>) -> Self {
        let value = Value::Str(value.into());
        self.set(
            Some("equilibrium"),
            &coordinate.into(),
            value,
            "equilibrium",
        )
    }

    /// The system as a beam with lumped masses (`[beam]`), by flexibility influence
    /// coefficients; `coordinates` may be left out (x1, x2, ... from x = 0).
    pub fn beam(mut self, beam: Beam) -> Self {
        for (k, v) in beam.entries() {
            self = self.set(Some("beam"), k, v, "beam");
        }
        self
    }

    /// An element of the system as a network (`[elements]`): a mass, a spring, a damper
    /// or a force, each call adding one.
    pub fn element(self, element: Element) -> Self {
        let (list, entry) = element.entry();
        self.push("elements", list, entry, "element")
    }

    /// A mass `mass` at a coordinate (or a point): [`Element::mass`].
    pub fn mass(self, at: impl Into<String>, mass: impl Into<String>) -> Self {
        let (list, entry) = Element::mass(at, mass).entry();
        self.push("elements", list, entry, "mass")
    }

    /// A moment of inertia at an angle: [`Element::inertia`].
    pub fn inertia(self, at: impl Into<String>, inertia: impl Into<String>) -> Self {
        let (list, entry) = Element::inertia(at, inertia).entry();
        self.push("elements", list, entry, "inertia")
    }

    /// A spring between two ends (a coordinate, `"ground"`, a point): [`Element::spring`].
    pub fn spring(
        self,
        from: impl Into<String>,
        to: impl Into<String>,
        k: impl Into<Stiffness>,
    ) -> Self {
        let (list, entry) = Element::spring(from, to, k).entry();
        self.push("elements", list, entry, "spring")
    }

    /// A viscous damper between two ends: [`Element::damper`].
    pub fn damper(
        self,
        from: impl Into<String>,
        to: impl Into<String>,
        c: impl Into<String>,
    ) -> Self {
        let (list, entry) = Element::damper(from, to, c).entry();
        self.push("elements", list, entry, "damper")
    }

    /// A force on the network at a coordinate or a point: [`Element::force`].
    pub fn element_force(self, at: impl Into<String>, force: impl Into<String>) -> Self {
        let (list, entry) = Element::force(at, force).entry();
        self.push("elements", list, entry, "element_force")
    }

    /// An initial displacement x(0) of a coordinate (`"10 mm"`, `"2 deg"`).
    pub fn initial_displacement(
        self,
        coordinate: impl Into<String>,
        value: impl Into<String>,
    ) -> Self {
        let pair = (coordinate.into(), Value::Str(value.into()));
        self.add_to_table("initial", "displacements", pair, "initial_displacement")
    }

    /// An initial velocity x'(0) of a coordinate (`"3 rad/s"`).
    pub fn initial_velocity(self, coordinate: impl Into<String>, value: impl Into<String>) -> Self {
        let pair = (coordinate.into(), Value::Str(value.into()));
        self.add_to_table("initial", "velocities", pair, "initial_velocity")
    }
}

mod methods;

#[cfg(test)]
mod tests {
    use super::*;

    fn two_masses(b: ProblemBuilder) -> ProblemBuilder {
        b.coordinates(["x1", "x2"])
            .parameter("m", "1 kg")
            .parameter("k", "100 N/m")
    }

    #[test]
    fn strings_are_escaped_and_read_back_as_given() {
        let p = Problem::builder("a \"quoted\" title\\")
            .parameter_described("k2", "1 N/m", "a \"spring\"\nof two lines")
            .mass_matrix([["1"]])
            .stiffness_matrix([["k2"]])
            .build()
            .unwrap_or_else(|d| panic!("{d}"));
        assert_eq!(p.title, "a \"quoted\" title\\");
        let k = p.parameter("k2").expect("declared");
        assert_eq!(k.description.as_deref(), Some("a \"spring\"\nof two lines"));
        assert!(p.source.text.contains(r#"title = "a \"quoted\" title\\""#));
    }

    #[test]
    fn any_call_order_gives_the_same_problem_file() {
        let a = two_masses(Problem::builder("t"))
            .dissipation("1/2*c*(x2' - x1')^2")
            .parameter("c", "2 N s/m")
            .energies(
                "1/2*m*x1'^2 + 1/2*m*x2'^2",
                "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2",
            )
            .dunkerley();
        let b = Problem::builder("t")
            .dunkerley()
            .energies(
                "1/2*m*x1'^2 + 1/2*m*x2'^2",
                "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2",
            )
            .coordinates(["x1", "x2"])
            .parameter("m", "1 kg")
            .parameter("k", "100 N/m")
            .parameter("c", "2 N s/m")
            .dissipation("1/2*c*(x2' - x1')^2");
        let (a, b) = (a.build().expect("valid"), b.build().expect("valid"));
        let text = a.source.text.to_string();
        // the parameters keep their call order; the sections are in a file's order
        assert!(
            text.find("[parameters]") < text.find("[energies]"),
            "{text}"
        );
        assert!(text.find("[energies]") < text.find("[dunkerley]"), "{text}");
        assert_eq!(text.matches("dissipation = ").count(), 1, "{text}");
        assert!(matches!(&a.system, crate::schema::System::Energies(e) if e.dissipation.is_some()));
        assert!(matches!(&b.system, crate::schema::System::Energies(e) if e.dissipation.is_some()));
        assert!(a.methods.dunkerley.is_some() && b.methods.dunkerley.is_some());
    }

    #[test]
    fn a_later_call_replaces_an_earlier_value() {
        let p = two_masses(Problem::builder("t"))
            .parameter("k", "200 N/m")
            .mass_matrix([["m", "0"], ["0", "m"]])
            .stiffness_matrix([["2*k", "-k"], ["-k", "2*k"]])
            .initial_displacement("x1", "1 mm")
            .initial_displacement("x1", "2 mm")
            .build()
            .unwrap_or_else(|d| panic!("{d}"));
        let k = p
            .parameter("k")
            .and_then(|k| k.value.as_ref())
            .expect("a value");
        assert_eq!(k.text, "200 N/m");
        assert_eq!(
            p.source.text.matches("x1 = ").count(),
            1,
            "{}",
            p.source.text
        );
    }

    #[test]
    fn a_number_that_is_not_finite_is_refused_at_its_call() {
        let d = two_masses(Problem::builder("t"))
            .mass_matrix([["m", "0"], ["0", "m"]])
            .stiffness_matrix([["2*k", "-k"], ["-k", "2*k"]])
            .response(["x1"], ["x2"])
            .modal_damping(f64::NAN)
            .build()
            .unwrap_err();
        assert_eq!(d.call(), Some("modal_damping"), "{d}");
        assert_eq!(d.key.as_deref(), Some("response.modal_damping"), "{d}");
    }

    #[test]
    fn marking_by_its_calls() {
        let base = || {
            two_masses(Problem::builder("t"))
                .mass_matrix([["m", "0"], ["0", "m"]])
                .stiffness_matrix([["2*k", "-k"], ["-k", "2*k"]])
        };
        let p = base()
            .marks(Part::NaturalFrequencies, 2.0)
            .marks(Part::ModeShapes, 1.5)
            .tolerance(0.01)
            .carried_forward(0.25)
            .build()
            .unwrap_or_else(|d| panic!("{d}"));
        assert!(p.marking.chosen);
        assert_eq!(
            crate::marking::asked(&p),
            [(Part::NaturalFrequencies, 2.0), (Part::ModeShapes, 1.5)]
        );
        assert_eq!(
            (p.marking.tolerance, p.marking.carried_forward),
            (0.01, 0.25)
        );
        let d = base().tolerance(0.9).build().unwrap_err();
        assert_eq!(d.call(), Some("tolerance"), "{d}");
        assert_eq!(d.key.as_deref(), Some("marking.tolerance"), "{d}");
    }

    #[test]
    fn every_section_has_a_call() {
        let p = two_masses(Problem::builder("forced and released"))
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
            .rayleigh_trial(["1", "2"])
            .normalise(Normalisation::Mass)
            .build()
            .unwrap_or_else(|d| panic!("{d}"));
        assert_eq!(p.parameters.len(), 3);
        assert!(p.initial.is_some() && p.response.is_some());
        assert!(p.methods.iteration.is_some() && p.methods.rayleigh.is_some());
        assert_eq!(p.options.normalise, Normalisation::Mass);
    }
}
