//! The `[response]` section: where a unit harmonic force (or a base motion) acts, which
//! coordinates respond, at which frequencies, by which route, with which modal damping and
//! force amplitudes. Every bad value is refused here, at its line and column.

use super::reader::{closest, Context, DeItem, Reader, Symbols};
use super::schema::{Coordinate, Expression, Loc, Parameter, Problem, System};
use super::units;
use crate::diagnostic::Diagnostic;
use mdof_algebra::poly::Q;
use mdof_algebra::{RatFunc, Var};
use toml::de::{DeTable, DeValue};

/// The keys of `[response]`.
pub(crate) const KEYS: &[&str] = &[
    "inputs",
    "outputs",
    "frequencies",
    "method",
    "modal_damping",
    "force",
    "nyquist",
    "residual_flexibility",
    "direct_checks",
];

/// The most frequencies a sweep may have.
pub(crate) const MAX_POINTS: usize = 20_000;

/// Where an input acts.
#[derive(Clone, Debug, PartialEq)]
pub enum InputKind {
    /// A unit harmonic force on a coordinate (by index).
    Force(usize),
    /// A base (support) motion: a parameter of the energies that moves with time, with the
    /// symbols of its velocity and acceleration.
    Base {
        /// The moving parameter h.
        var: Var,
        /// Its velocity h'.
        velocity: Var,
        /// Its acceleration h''.
        acceleration: Var,
    },
}

/// An input of the response (`inputs = ["x1", "h"]`).
#[derive(Clone, Debug)]
pub struct Input {
    /// As listed: the coordinate forced, or the base-motion parameter.
    pub name: String,
    /// Where it acts.
    pub kind: InputKind,
    /// Where it is listed.
    pub loc: Loc,
}

impl Input {
    /// A base motion (the response is a transmissibility), not a force.
    pub fn is_base(&self) -> bool {
        matches!(self.kind, InputKind::Base { .. })
    }
}

/// How the frequencies of a sweep are spaced.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Spacing {
    /// Geometric: equal ratios, both ends included.
    Log,
    /// Equal steps, both ends included.
    Linear,
}

impl Spacing {
    /// As written in a problem file (`log`, `linear`).
    pub fn name(self) -> &'static str {
        match self {
            Spacing::Log => "log",
            Spacing::Linear => "linear",
        }
    }
}

/// The frequencies, exact in rad/s (numbers, possibly with pi).
#[derive(Clone, Debug)]
pub enum Frequencies {
    /// A sweep (`{ from, to, points, spacing }`).
    Sweep {
        /// The lowest frequency.
        from: RatFunc,
        /// The highest frequency.
        to: RatFunc,
        /// How many frequencies, both ends included.
        points: usize,
        /// How they are spaced.
        spacing: Spacing,
    },
    /// The frequencies listed, in order.
    List(Vec<RatFunc>),
    /// Not given: a sweep around the natural frequencies.
    Default,
}

/// The `frequencies` of `[response]`.
#[derive(Clone, Debug)]
pub struct FrequencySpec {
    /// The frequencies, in rad/s.
    pub values: Frequencies,
    /// The frequencies were written in Hz (the plots use Hz then).
    pub in_hz: bool,
    /// Where they are given; None for the default sweep.
    pub loc: Option<Loc>,
}

/// The route to the receptances (`method`).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Method {
    /// H = Z^-1 at each frequency.
    Direct,
    /// The sum over the modes.
    Modal,
    /// Both, and their agreement.
    Both,
}

impl Method {
    /// As written in a problem file.
    pub fn name(self) -> &'static str {
        match self {
            Method::Direct => "direct",
            Method::Modal => "modal",
            Method::Both => "both",
        }
    }
    /// The direct route is asked for.
    pub fn direct(self) -> bool {
        self != Method::Modal
    }
    /// The modal route is asked for.
    pub fn modal(self) -> bool {
        self != Method::Direct
    }
}

/// Damping ratios given per mode (`modal_damping`), in place of a damping matrix.
#[derive(Clone, Debug)]
pub struct ModalDamping {
    /// One ratio per mode (a single value given is repeated).
    pub ratios: Vec<Q>,
    /// A single value for every mode.
    pub uniform: bool,
    /// Where they are given.
    pub loc: Loc,
}

/// The forced response asked for (`[response]`).
#[derive(Clone, Debug)]
pub struct ResponseSpec {
    /// The forces and base motions, each one column of H.
    pub inputs: Vec<Input>,
    /// Coordinate indices, in the order given.
    pub outputs: Vec<usize>,
    /// The frequencies to evaluate at.
    pub frequencies: FrequencySpec,
    /// The route or routes.
    pub method: Method,
    /// Damping ratios per mode, if given.
    pub modal_damping: Option<ModalDamping>,
    /// Amplitudes by input index: X = H F.
    pub force: Vec<(usize, Expression)>,
    /// Draw Nyquist plots as well as Bode plots.
    pub nyquist: bool,
    /// For a model given by files: add the static contribution of the modes not computed.
    pub residual_flexibility: bool,
    /// For a model given by files and the modal route: how many frequencies the direct
    /// route checks it at (None: the default).
    pub direct_checks: Option<usize>,
    /// Where `[response]` is.
    pub loc: Loc,
}

impl Problem {
    /// The base-motion inputs: (the parameter, its velocity, its acceleration).
    pub fn base_motion(&self) -> Vec<(Var, Var, Var)> {
        self.response
            .iter()
            .flat_map(|r| &r.inputs)
            .filter_map(|i| match i.kind {
                InputKind::Base {
                    var,
                    velocity,
                    acceleration,
                } => Some((var, velocity, acceleration)),
                InputKind::Force(_) => None,
            })
            .collect()
    }
}

/// The names under `[response] inputs` that are declared parameters: base motions, whose
/// time derivatives the energies may use. Read before the energies; errors come later.
pub(super) fn moving_names(doc: &DeTable, symbols: &Symbols) -> Vec<String> {
    let Some(DeValue::Table(t)) = doc.get("response").map(|r| r.get_ref()) else {
        return Vec::new();
    };
    let Some(DeValue::Array(items)) = t.get("inputs").map(|i| i.get_ref()) else {
        return Vec::new();
    };
    items
        .iter()
        .filter_map(|i| match i.get_ref() {
            DeValue::String(s) => Some(s.to_string()),
            _ => None,
        })
        .filter(|s| symbols.declared.contains(s) && !symbols.coordinates.contains(s))
        .collect()
}

fn derivative(name: &str, primes: usize) -> Var {
    Var::symbol(&format!("{name}{}", "'".repeat(primes)))
}

/// Whether an expression of the system moves with the base-motion parameter `v`.
fn moves(system: &System, var: Var, velocity: Var) -> bool {
    let uses = |e: &Expression| e.value.depends_on(var) || e.value.depends_on(velocity);
    match system {
        System::Energies(e) => {
            uses(&e.kinetic)
                || uses(&e.potential)
                || e.dissipation.as_ref().is_some_and(uses)
                || e.forces.iter().flatten().any(uses)
        }
        System::Matrices(m) => m.forces.iter().flatten().any(uses),
        System::Beam(_) | System::MatrixFiles(_) => false,
        System::Elements(e) => e
            .base_motions()
            .iter()
            .any(|(_, v, dv)| *v == var || *dv == velocity),
    }
}

impl Reader<'_> {
    pub(super) fn response(
        &self,
        item: &DeItem,
        coordinates: &[Coordinate],
        parameters: &[Parameter],
        system: &System,
        modes: usize,
        symbols: &mut Symbols,
    ) -> Result<ResponseSpec, Diagnostic> {
        let table = self.table(item, "response")?;
        self.known_keys(table, "response", KEYS)?;
        let files = matches!(system, System::MatrixFiles(_));
        let names: Vec<&str> = coordinates.iter().map(|c| c.name.as_str()).collect();
        let inputs = self.inputs(table.get("inputs"), item, coordinates, parameters, system)?;
        let outputs = match table.get("outputs") {
            None if files => {
                return Err(self
                    .err("[response] of a model given by files needs `outputs`", item.span(), "response")
                    .help("list the coordinates whose response is wanted, e.g. outputs = [\"x1\", \"x250\"]"))
            }
            None => (0..coordinates.len()).collect(),
            Some(o) => self.outputs(o, &names)?,
        };
        let (residual_flexibility, direct_checks) =
            self.large_keys(table, files, inputs.len() * outputs.len())?;
        let frequencies = match table.get("frequencies") {
            None => FrequencySpec {
                values: Frequencies::Default,
                in_hz: false,
                loc: None,
            },
            Some(f) => self.frequencies(f, symbols)?,
        };
        let method = match table.get("method") {
            None if files => Method::Modal,
            None => Method::Both,
            Some(m) => match self.string(m, "response.method")? {
                "direct" => Method::Direct,
                "modal" => Method::Modal,
                "both" => Method::Both,
                other => {
                    return Err(self
                        .err(format!("unknown method `{other}`"), m.span(), "response.method")
                        .help("use \"direct\" (H = Z^-1 in physical coordinates), \"modal\" (the sum over modes) or \"both\""))
                }
            },
        };
        let modal_damping = table
            .get("modal_damping")
            .map(|d| self.modal_damping(d, modes, symbols))
            .transpose()?;
        let force = match table.get("force") {
            None => Vec::new(),
            Some(f) => self.amplitudes(f, &inputs, symbols)?,
        };
        let nyquist = match table.get("nyquist") {
            None => false,
            Some(n) => match n.get_ref() {
                DeValue::Boolean(b) => *b,
                _ => return Err(self
                    .err(
                        "`nyquist` must be true or false",
                        n.span(),
                        "response.nyquist",
                    )
                    .help(
                        "write nyquist = true for a Nyquist plot of each driving-point receptance",
                    )),
            },
        };
        Ok(ResponseSpec {
            inputs,
            outputs,
            frequencies,
            method,
            modal_damping,
            force,
            nyquist,
            residual_flexibility,
            direct_checks,
            loc: self.loc("response", item),
        })
    }

    fn inputs(
        &self,
        item: Option<&DeItem>,
        section: &DeItem,
        coordinates: &[Coordinate],
        parameters: &[Parameter],
        system: &System,
    ) -> Result<Vec<Input>, Diagnostic> {
        let help = "list where a unit harmonic force acts (coordinates), or base motions (parameters of the energies such as the ground displacement h): inputs = [\"x1\"]";
        let Some(item) = item else {
            return Err(self
                .err("[response] has no `inputs`", section.span(), "response")
                .help(help));
        };
        let DeValue::Array(items) = item.get_ref() else {
            return Err(self
                .err(
                    "`response.inputs` must be a list of names",
                    item.span(),
                    "response.inputs",
                )
                .help(help));
        };
        if items.is_empty() {
            return Err(self
                .err("`response.inputs` is empty", item.span(), "response.inputs")
                .help(help));
        }
        let mut out: Vec<Input> = Vec::new();
        for (i, x) in items.iter().enumerate() {
            let key = format!("response.inputs[{i}]");
            let name = self.string(x, &key)?;
            if out.iter().any(|o| o.name == name) {
                return Err(self
                    .err(format!("`{name}` is listed twice"), x.span(), &key)
                    .help("give each input once"));
            }
            let loc = self.loc(&key, x);
            if let Some(c) = coordinates.iter().position(|c| c.name == name) {
                out.push(Input {
                    name: name.to_string(),
                    kind: InputKind::Force(c),
                    loc,
                });
                continue;
            }
            let Some(p) = parameters.iter().find(|p| p.name == name) else {
                let known = coordinates
                    .iter()
                    .map(|c| c.name.as_str())
                    .chain(parameters.iter().map(|p| p.name.as_str()));
                let hint = closest(name, known)
                    .map(|c| format!("did you mean `{c}`? "))
                    .unwrap_or_default();
                return Err(self
                    .err(format!("`{name}` is neither a coordinate nor a parameter"), x.span(), &key)
                    .help(format!("{hint}an input is a coordinate (a force acts on it) or a base-motion parameter declared under [parameters] and used in the energies")));
            };
            if let Some(v) = &p.value {
                return Err(self
                    .err(
                        format!("`{name}` has a value (`{}`), but a base motion is a function of time", v.text),
                        v.loc.span.clone(),
                        &v.loc.key,
                    )
                    .help(format!("declare the base motion without a value, e.g. {name} = {{ unit = \"m\", description = \"ground displacement\" }}; its amplitude goes under [response] force")));
            }
            let (var, velocity, acceleration) = (p.var, derivative(name, 1), derivative(name, 2));
            if !moves(system, var, velocity) {
                let help = match system {
                    System::Beam(_) => "a beam problem has no energies for a base motion to enter; give the system by [energies] or [matrices] with [forces]".to_string(),
                    System::Matrices(_) => format!("with [matrices], a base motion enters through [forces], e.g. x1 = \"k1*{name}\""),
                    System::Energies(_) => format!("a base motion enters the energies through the springs and dampers it moves, e.g. 1/2*k1*(y - {name})^2 and 1/2*c1*(y' - {name}')^2"),
                    System::Elements(_) => format!("in an element network a base motion is a moving ground end: from = \"{name}\" on a spring or damper"),
                    System::MatrixFiles(_) => "a model given by files takes forces on its coordinates: inputs = [\"x1\"]".to_string(),
                };
                return Err(self
                    .err(
                        format!(
                            "the base motion `{name}` does not appear in the energies or forces"
                        ),
                        x.span(),
                        &key,
                    )
                    .help(help));
            }
            out.push(Input {
                name: name.to_string(),
                kind: InputKind::Base {
                    var,
                    velocity,
                    acceleration,
                },
                loc,
            });
        }
        Ok(out)
    }

    fn outputs(&self, item: &DeItem, names: &[&str]) -> Result<Vec<usize>, Diagnostic> {
        let help = format!(
            "list coordinates, e.g. outputs = [{}] (the default is every coordinate)",
            names
                .iter()
                .map(|n| format!("\"{n}\""))
                .collect::<Vec<_>>()
                .join(", ")
        );
        let DeValue::Array(items) = item.get_ref() else {
            return Err(self
                .err(
                    "`response.outputs` must be a list of coordinates",
                    item.span(),
                    "response.outputs",
                )
                .help(help));
        };
        if items.is_empty() {
            return Err(self
                .err(
                    "`response.outputs` is empty",
                    item.span(),
                    "response.outputs",
                )
                .help(help));
        }
        let mut out: Vec<usize> = Vec::new();
        for (i, x) in items.iter().enumerate() {
            let key = format!("response.outputs[{i}]");
            let name = self.string(x, &key)?;
            let Some(c) = names.iter().position(|n| *n == name) else {
                let hint = closest(name, names.iter().copied())
                    .map(|c| format!("did you mean `{c}`? "))
                    .unwrap_or_default();
                return Err(self
                    .err(format!("`{name}` is not a coordinate"), x.span(), &key)
                    .help(format!("{hint}{help}")));
            };
            if out.contains(&c) {
                return Err(self
                    .err(format!("`{name}` is listed twice"), x.span(), &key)
                    .help("give each output once"));
            }
            out.push(c);
        }
        Ok(out)
    }

    /// A frequency: a number with a unit of frequency (a bare number is rad/s), exactly in
    /// rad/s, and whether it was written in Hz.
    pub(super) fn frequency(
        &self,
        item: &DeItem,
        key: &str,
        symbols: &mut Symbols,
    ) -> Result<(RatFunc, bool), Diagnostic> {
        let help = "write a frequency as a number with its unit: \"5 rad/s\", \"1.5 Hz\", \"600 rpm\" (a bare number is rad/s)";
        let (e, unit) = self.quantity(item, key, Context::Parameter, symbols)?;
        if let Some(u) = &unit {
            let dims = units::parse_unit(u).map(|u| u.dims).ok();
            if dims.is_some_and(|d| d[0] != 0 || d[1] != 0 || d[2] != -1) {
                return Err(self
                    .err(
                        format!("`{u}` is not a unit of frequency"),
                        e.loc.span.clone(),
                        key,
                    )
                    .help(help));
            }
        }
        if !e.value.vars().iter().all(|v| v.is_numeric()) {
            return Err(self
                .err(
                    format!("`{}` is not a number", e.text),
                    e.loc.span.clone(),
                    key,
                )
                .help(help));
        }
        let value = e.value.eval_f64(&|_| None).unwrap_or(f64::NAN);
        if let Some(problem) = units::frequency_out_of_range(value) {
            return Err(self
                .err(
                    format!("the frequency `{}` {problem}", e.text),
                    e.loc.span.clone(),
                    key,
                )
                .help(units::FREQUENCY_RANGE_HELP));
        }
        let hz = unit.as_deref().is_some_and(|u| u.trim().ends_with("Hz"));
        Ok((e.value, hz))
    }

    fn frequencies(
        &self,
        item: &DeItem,
        symbols: &mut Symbols,
    ) -> Result<FrequencySpec, Diagnostic> {
        let key = "response.frequencies";
        let help = "write frequencies = { from = \"0.1 Hz\", to = \"20 Hz\", points = 400, spacing = \"log\" }, or a list: [\"5 rad/s\", \"1.5 Hz\"]";
        let loc = Some(self.loc(key, item));
        match item.get_ref() {
            DeValue::Array(items) => {
                if items.is_empty() {
                    return Err(self
                        .err("`response.frequencies` is empty", item.span(), key)
                        .help(help));
                }
                if items.len() > MAX_POINTS {
                    return Err(self
                        .err(
                            format!(
                                "`response.frequencies` lists {} frequencies; at most {MAX_POINTS}",
                                items.len()
                            ),
                            item.span(),
                            key,
                        )
                        .help("use a sweep with fewer points"));
                }
                let mut values = Vec::new();
                let mut in_hz = true;
                for (i, x) in items.iter().enumerate() {
                    let (v, hz) = self.frequency(x, &format!("{key}[{i}]"), symbols)?;
                    in_hz &= hz;
                    values.push(v);
                }
                Ok(FrequencySpec {
                    values: Frequencies::List(values),
                    in_hz,
                    loc,
                })
            }
            DeValue::Table(t) => {
                self.known_keys(t, key, &["from", "to", "points", "spacing"])?;
                let get = |k: &str| {
                    t.get(k).ok_or_else(|| {
                        self.err(format!("`{key}` has no `{k}`"), item.span(), key)
                            .help(help)
                    })
                };
                let from_item = get("from")?;
                let to_item = get("to")?;
                let (from, hz_from) = self.frequency(from_item, &format!("{key}.from"), symbols)?;
                let (to, hz_to) = self.frequency(to_item, &format!("{key}.to"), symbols)?;
                let points = match t.get("points") {
                    None => 400,
                    Some(p) => self.count(p, &format!("{key}.points"), 2..=MAX_POINTS)?,
                };
                let spacing = match t.get("spacing") {
                    None => Spacing::Log,
                    Some(s) => match self.string(s, &format!("{key}.spacing"))? {
                        "log" | "logarithmic" | "geometric" => Spacing::Log,
                        "linear" => Spacing::Linear,
                        other => {
                            return Err(self
                                .err(format!("unknown spacing `{other}`"), s.span(), &format!("{key}.spacing"))
                                .help("use \"log\" (equal ratios) or \"linear\" (equal steps); for chosen frequencies give a list"))
                        }
                    },
                };
                let f = |x: &RatFunc| x.eval_f64(&|_| None).unwrap_or(0.0);
                if f(&to) <= f(&from) {
                    return Err(self
                        .err(
                            "the sweep ends below where it starts",
                            to_item.span(),
                            &format!("{key}.to"),
                        )
                        .help("`to` must be higher than `from`"));
                }
                if spacing == Spacing::Log && f(&from) <= 0.0 {
                    return Err(self
                        .err(
                            "a logarithmic sweep cannot start at 0",
                            from_item.span(),
                            &format!("{key}.from"),
                        )
                        .help(
                            "start above 0 (e.g. from = \"0.1 Hz\"), or use spacing = \"linear\"",
                        ));
                }
                Ok(FrequencySpec {
                    values: Frequencies::Sweep {
                        from,
                        to,
                        points,
                        spacing,
                    },
                    in_hz: hz_from && hz_to,
                    loc,
                })
            }
            other => Err(self
                .err(
                    format!(
                        "`{key}` must be a table or a list, not {}",
                        other.type_str()
                    ),
                    item.span(),
                    key,
                )
                .help(help)),
        }
    }

    fn modal_damping(
        &self,
        item: &DeItem,
        n: usize,
        symbols: &mut Symbols,
    ) -> Result<ModalDamping, Diagnostic> {
        let key = "response.modal_damping";
        let ratio = |x: &DeItem, key: &str, symbols: &mut Symbols| -> Result<Q, Diagnostic> {
            let help =
                "a modal damping ratio is a fraction of critical damping from 0 to 1, e.g. 0.02";
            let e = self.expression(x, key, Context::Matrix, symbols)?;
            match e.value.as_constant() {
                Some(q) if q >= Q::from_integer(0.into()) && q <= Q::from_integer(1.into()) => {
                    Ok(q)
                }
                Some(_) => Err(self
                    .err(
                        format!("the damping ratio `{}` is not between 0 and 1", e.text),
                        x.span(),
                        key,
                    )
                    .help(help)),
                None => Err(self
                    .err(format!("`{}` is not a number", e.text), x.span(), key)
                    .help(help)),
            }
        };
        let loc = self.loc(key, item);
        match item.get_ref() {
            DeValue::Array(items) => {
                if items.len() != n {
                    return Err(self
                        .err(format!("`{key}` has {} ratios but there are {n} modes", items.len()), item.span(), key)
                        .help("give one ratio per mode, lowest mode first, or one number for every mode"));
                }
                let ratios = items
                    .iter()
                    .enumerate()
                    .map(|(i, x)| ratio(x, &format!("{key}[{i}]"), symbols))
                    .collect::<Result<Vec<Q>, Diagnostic>>()?;
                Ok(ModalDamping {
                    ratios,
                    uniform: false,
                    loc,
                })
            }
            _ => {
                let z = ratio(item, key, symbols)?;
                Ok(ModalDamping {
                    ratios: vec![z; n],
                    uniform: true,
                    loc,
                })
            }
        }
    }

    fn amplitudes(
        &self,
        item: &DeItem,
        inputs: &[Input],
        symbols: &mut Symbols,
    ) -> Result<Vec<(usize, Expression)>, Diagnostic> {
        let table = self.table(item, "response.force")?;
        let names: Vec<&str> = inputs.iter().map(|i| i.name.as_str()).collect();
        let mut out = Vec::new();
        for (k, v) in Self::entries(table) {
            let name = k.get_ref().as_ref();
            let key = format!("response.force.{name}");
            let Some(i) = names.iter().position(|n| *n == name) else {
                return Err(self
                    .err(format!("`{name}` is not one of the inputs"), k.span(), &key)
                    .help(format!(
                        "give amplitudes for the inputs {}",
                        names.join(", ")
                    )));
            };
            let e = self.expression(v, &key, Context::Force, symbols)?;
            if e.value.depends_on(Var::symbol("t")) {
                return Err(self
                    .err("an amplitude cannot depend on the time t", v.span(), &key)
                    .help("give the amplitude F of F e^{j omega t}, e.g. \"F0\" or \"100\""));
            }
            out.push((i, e));
        }
        Ok(out)
    }
}
