//! The builder's calls for what is asked of a system: the forced response, matrix
//! iteration, Dunkerley, Rayleigh and whirling, the solve options; and `build`.

use super::tree::{lay_out, Value};
use super::{Normalisation, ProblemBuilder, BUILT, ORDER};
use crate::diagnostic::Diagnostic;
use crate::marking::Part;
use crate::reader::Reader;
use crate::schema::Problem;

impl ProblemBuilder {
    /// The forced response: where unit harmonic forces (or base motions) act, and the
    /// coordinates whose response is asked (empty: every coordinate).
    pub fn response<S: AsRef<str>, T: AsRef<str>>(
        self,
        inputs: impl IntoIterator<Item = S>,
        outputs: impl IntoIterator<Item = T>,
    ) -> Self {
        let outputs: Vec<String> = outputs
            .into_iter()
            .map(|s| s.as_ref().to_string())
            .collect();
        let b = self.set(
            Some("response"),
            "inputs",
            Value::strings(inputs),
            "response",
        );
        if outputs.is_empty() {
            return b;
        }
        b.set(
            Some("response"),
            "outputs",
            Value::strings(outputs),
            "response",
        )
    }

    /// The response's frequencies as a sweep: `from` and `to` with units (`"1 Hz"`), the
    /// number of points and the spacing (`"log"` or `"linear"`).
    pub fn response_sweep(
        self,
        from: impl Into<String>,
        to: impl Into<String>,
        points: usize,
        spacing: &str,
    ) -> Self {
        let table = Value::table([
            ("from", Some(Value::Str(from.into()))),
            ("to", Some(Value::Str(to.into()))),
            ("points", Some(Value::int(points))),
            ("spacing", Some(Value::str(spacing))),
        ]);
        self.set(Some("response"), "frequencies", table, "response_sweep")
    }

    /// The response's frequencies as a list (`["5 rad/s", "1.5 Hz"]`).
    pub fn response_frequencies<S: AsRef<str>>(self, list: impl IntoIterator<Item = S>) -> Self {
        let list = Value::strings(list);
        self.set(
            Some("response"),
            "frequencies",
            list,
            "response_frequencies",
        )
    }

    /// The route or routes of the response: `"direct"`, `"modal"` or `"both"`.
    pub fn response_method(self, method: &str) -> Self {
        self.set(
            Some("response"),
            "method",
            Value::str(method),
            "response_method",
        )
    }

    /// One modal damping ratio for every mode, replacing the damping matrix in the response.
    pub fn modal_damping(self, ratio: f64) -> Self {
        let ratio = Value::float(ratio);
        self.set(Some("response"), "modal_damping", ratio, "modal_damping")
    }

    /// A modal damping ratio for each mode, lowest first.
    pub fn modal_damping_ratios(self, ratios: impl IntoIterator<Item = f64>) -> Self {
        let ratios = Value::List(ratios.into_iter().map(Value::float).collect());
        self.set(
            Some("response"),
            "modal_damping",
            ratios,
            "modal_damping_ratios",
        )
    }

    /// The amplitude of the harmonic force on an input (an expression), for X = H F.
    pub fn response_force(self, input: impl Into<String>, amplitude: impl Into<String>) -> Self {
        let pair = (input.into(), Value::Str(amplitude.into()));
        self.add_to_table("response", "force", pair, "response_force")
    }

    /// A Nyquist plot of each driving-point receptance.
    pub fn nyquist(self) -> Self {
        self.set(Some("response"), "nyquist", Value::Bool(true), "nyquist")
    }

    /// Matrix iteration from a start vector (empty: all ones), a fixed number of
    /// iterations (exact) or, with `None`, to the tolerance (in numbers).
    pub fn matrix_iteration<S: AsRef<str>>(
        self,
        start: impl IntoIterator<Item = S>,
        iterations: Option<usize>,
    ) -> Self {
        let start: Vec<String> = start.into_iter().map(|s| s.as_ref().to_string()).collect();
        let call = "matrix_iteration";
        let mut b = self;
        b.section(Some("matrix_iteration"), call);
        if !start.is_empty() {
            b = b.set(
                Some("matrix_iteration"),
                "start",
                Value::strings(start),
                call,
            );
        }
        match iterations {
            Some(n) => b.set(Some("matrix_iteration"), "iterations", Value::int(n), call),
            None => b,
        }
    }

    /// Matrix iteration's relative tolerance (default 1e-6), when the iterations are not
    /// counted.
    pub fn iteration_tolerance(self, tolerance: f64) -> Self {
        let t = Value::float(tolerance);
        self.set(
            Some("matrix_iteration"),
            "tolerance",
            t,
            "iteration_tolerance",
        )
    }

    /// How many modes matrix iteration finds, by sweeping (default 1).
    pub fn iteration_modes(self, modes: usize) -> Self {
        let m = Value::int(modes);
        self.set(Some("matrix_iteration"), "modes", m, "iteration_modes")
    }

    /// Matrix iteration with D^-1, towards the highest mode.
    pub fn iteration_highest(self) -> Self {
        let h = Value::Bool(true);
        self.set(Some("matrix_iteration"), "highest", h, "iteration_highest")
    }

    /// Matrix iteration with (K + s M)^-1 M, the shift s an expression (needed when K is
    /// singular).
    pub fn iteration_shift(self, shift: impl Into<String>) -> Self {
        let s = Value::Str(shift.into());
        self.set(Some("matrix_iteration"), "shift", s, "iteration_shift")
    }

    /// Dunkerley's estimate of the lowest natural frequency.
    pub fn dunkerley(mut self) -> Self {
        self.section(Some("dunkerley"), "dunkerley");
        self
    }

    /// Rayleigh's quotient with the static deflection under the weights as trial vector.
    pub fn rayleigh(self) -> Self {
        self.set(Some("rayleigh"), "trial", Value::str("static"), "rayleigh")
    }

    /// Rayleigh's quotient with a trial vector, one number per coordinate.
    pub fn rayleigh_trial<S: AsRef<str>>(self, trial: impl IntoIterator<Item = S>) -> Self {
        let trial = Value::strings(trial);
        self.set(Some("rayleigh"), "trial", trial, "rayleigh_trial")
    }

    /// The whirling speed of a shaft with point loads (a beam), by the energy method.
    pub fn whirling(mut self) -> Self {
        self.section(Some("whirling"), "whirling");
        self
    }

    /// A `[solve]` option as a string: `normalise` (`"max"`, `"first"`, `"mass"`) or
    /// `operating_speed` (`"1800 rpm"`).
    pub fn solve_option(self, option: &str, value: impl Into<String>) -> Self {
        self.set(
            Some("solve"),
            option,
            Value::Str(value.into()),
            "solve_option",
        )
    }

    /// How mode shapes are scaled (default: largest magnitude 1).
    pub fn normalise(self, n: Normalisation) -> Self {
        self.set(
            Some("solve"),
            "normalise",
            Value::str(n.name()),
            "normalise",
        )
    }

    /// The speed to compare the natural frequencies with (`"1800 rpm"`).
    pub fn operating_speed(self, speed: impl Into<String>) -> Self {
        let speed = Value::Str(speed.into());
        self.set(Some("solve"), "operating_speed", speed, "operating_speed")
    }

    /// A damping that is not positive semi-definite is intended (a self-excited system).
    pub fn allow_negative_damping(self) -> Self {
        let yes = Value::Bool(true);
        self.set(
            Some("solve"),
            "allow_negative_damping",
            yes,
            "allow_negative_damping",
        )
    }

    /// The marks of a part asked (`[marking.parts]`): once one is given, only the parts
    /// given are asked, in call order.
    pub fn marks(self, part: Part, marks: f64) -> Self {
        let pair = (part.name().to_string(), Value::float(marks));
        self.add_to_table("marking", "parts", pair, "marks")
    }

    /// The share (0 to 1) of an item's marks for work carried forward (default 0.5).
    pub fn carried_forward(self, share: f64) -> Self {
        let share = Value::float(share);
        self.set(Some("marking"), "carried_forward", share, "carried_forward")
    }

    /// The relative tolerance of numeric answers (0.005 for half a per cent).
    pub fn tolerance(self, relative: f64) -> Self {
        let t = Value::float(relative);
        self.set(Some("marking"), "tolerance", t, "tolerance")
    }

    /// The marks lost per wrong entry of a matrix.
    pub fn per_entry(self, marks: f64) -> Self {
        let m = Value::float(marks);
        self.set(Some("marking"), "per_entry", m, "per_entry")
    }

    /// The problem, checked as a problem file is; an error names the builder call
    /// ([`Diagnostic::call`]) and the key at fault.
    pub fn build(self) -> Result<Problem, Diagnostic> {
        let mut sections = self.sections;
        sections.sort_by_key(|s| match &s.name {
            None => 0,
            Some(n) => 1 + ORDER.iter().position(|o| o == n).unwrap_or(ORDER.len()),
        });
        let (doc, source) = lay_out(BUILT, &sections);
        Reader { source: &source }.problem(&doc)
    }
}
