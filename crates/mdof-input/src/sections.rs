//! The sections for beams and for the iterative and approximate methods: `[beam]`,
//! `[matrix_iteration]`, `[dunkerley]`, `[rayleigh]`, `[whirling]`.

use super::reader::{Context, DeItem, Reader, Symbols};
use super::schema::*;
use crate::diagnostic::Diagnostic;
use toml::de::{DeTable, DeValue};

impl Reader<'_> {
    pub(super) fn beam(
        &self,
        item: &DeItem,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
    ) -> Result<BeamSpec, Diagnostic> {
        let table = self.table(item, "beam")?;
        self.known_keys(
            table,
            "beam",
            &[
                "support",
                "length",
                "EI",
                "masses",
                "distributed_mass",
                "stations",
            ],
        )?;
        let support = match table.get("support") {
            None => {
                return Err(self.err("[beam] has no `support`", item.span(), "beam").help("add support = \"cantilever\", \"simply-supported\" or \"clamped-clamped\""))
            }
            Some(s) => match self.string(s, "beam.support")? {
                "cantilever" => Support::Cantilever,
                "simply-supported" | "simply supported" => Support::SimplySupported,
                "clamped-clamped" | "fixed-fixed" => Support::ClampedClamped,
                other => {
                    return Err(self
                        .err(format!("the support `{other}` is not implemented"), s.span(), "beam.support")
                        .help("the supports are \"cantilever\" (clamped at x = 0), \"simply-supported\" and \"clamped-clamped\""))
                }
            },
        };
        let required = |key: &str, help: &str| {
            table.get(key).ok_or_else(|| {
                self.err(format!("[beam] has no `{key}`"), item.span(), "beam")
                    .help(help.to_string())
            })
        };
        let length = self.expression(
            required("length", "add length = \"L\" (a parameter) or a number")?,
            "beam.length",
            Context::Matrix,
            symbols,
        )?;
        let ei = self.expression(
            required("EI", "add EI = \"EI\" (a parameter) or E*I")?,
            "beam.EI",
            Context::Matrix,
            symbols,
        )?;
        let mut masses = Vec::new();
        if let Some(list) = table.get("masses") {
            let DeValue::Array(items) = list.get_ref() else {
                return Err(self
                    .err("`beam.masses` must be a list", list.span(), "beam.masses")
                    .help("write masses = [{ at = \"L/2\", mass = \"m/2\" }, ...]"));
            };
            for (i, m) in items.iter().enumerate() {
                let key = format!("beam.masses[{i}]");
                let t = self.table(m, &key)?;
                self.known_keys(t, &key, &["at", "mass"])?;
                let get = |k: &str| {
                    t.get(k).ok_or_else(|| {
                        self.err(format!("`{key}` has no `{k}`"), m.span(), &key)
                            .help("each point mass has `at` (distance from x = 0) and `mass`")
                    })
                };
                let at =
                    self.expression(get("at")?, &format!("{key}.at"), Context::Matrix, symbols)?;
                let (mass, _) = self.quantity(
                    get("mass")?,
                    &format!("{key}.mass"),
                    Context::Matrix,
                    symbols,
                )?;
                masses.push(PointMass { at, mass });
            }
        }
        let distributed = match (table.get("distributed_mass"), table.get("stations")) {
            (Some(mi), Some(si)) => {
                let (mass, _) =
                    self.quantity(mi, "beam.distributed_mass", Context::Matrix, symbols)?;
                let stations = self.count(si, "beam.stations", 1..=16)?;
                Some(Distributed {
                    mass,
                    stations,
                    loc: self.loc("beam.stations", si),
                })
            }
            (Some(mi), None) => {
                return Err(self
                    .err(
                        "`distributed_mass` needs `stations`",
                        mi.span(),
                        "beam.distributed_mass",
                    )
                    .help("add stations = N, the number of lumped masses along the beam"))
            }
            (None, Some(si)) => {
                return Err(self
                    .err(
                        "`stations` needs `distributed_mass`",
                        si.span(),
                        "beam.stations",
                    )
                    .help("add distributed_mass = \"mB\", the beam's own mass"))
            }
            (None, None) => None,
        };
        if masses.is_empty() && distributed.is_none() {
            return Err(self.err("[beam] has no masses", item.span(), "beam").help("give point masses (masses = [...]) or the beam's own mass (distributed_mass and stations)"));
        }
        let spec = BeamSpec {
            support,
            length,
            ei,
            masses,
            distributed,
            forces: Vec::new(),
            loc: self.loc("beam", item),
        };
        if !coordinates.is_empty() && coordinates.len() != spec.station_count() {
            return Err(self
                .err(format!("the beam has {} lumped masses but there are {} coordinates", spec.station_count(), coordinates.len()), item.span(), "beam")
                .help("give one coordinate per lumped mass, or leave `coordinates` out (then x1, x2, ... from x = 0)"));
        }
        Ok(spec)
    }

    pub(super) fn methods(
        &self,
        doc: &DeTable,
        n: usize,
        symbols: &mut Symbols,
    ) -> Result<Methods, Diagnostic> {
        let mut methods = Methods::default();
        if let Some(item) = doc.get("matrix_iteration") {
            let t = self.table(item, "matrix_iteration")?;
            self.known_keys(
                t,
                "matrix_iteration",
                &[
                    "start",
                    "iterations",
                    "tolerance",
                    "modes",
                    "highest",
                    "shift",
                ],
            )?;
            let start = t
                .get("start")
                .map(|s| self.vector(s, "matrix_iteration.start", n, symbols))
                .transpose()?;
            let iterations = t
                .get("iterations")
                .map(|i| self.count(i, "matrix_iteration.iterations", 1..=MAX_EXACT_ITERATIONS))
                .transpose()?;
            let tolerance = match t.get("tolerance") {
                None => 1e-6,
                Some(v) => {
                    let e = self.number(v, "matrix_iteration.tolerance")?;
                    match e.value.as_constant().and_then(|q| q.to_f64()) {
                        Some(x) if x > 0.0 && x < 1.0 => x,
                        _ => {
                            return Err(self
                                .err(
                                    "`tolerance` must be a number between 0 and 1",
                                    v.span(),
                                    "matrix_iteration.tolerance",
                                )
                                .help("a relative change such as 1e-6"))
                        }
                    }
                }
            };
            let modes = t
                .get("modes")
                .map(|m| self.count(m, "matrix_iteration.modes", 1..=n.max(1)))
                .transpose()?
                .unwrap_or(1);
            let highest = match t.get("highest") {
                None => false,
                Some(h) => match h.get_ref() {
                    DeValue::Boolean(b) => *b,
                    _ => {
                        return Err(self
                            .err(
                                "`highest` must be true or false",
                                h.span(),
                                "matrix_iteration.highest",
                            )
                            .help("write highest = true to converge to the highest mode"))
                    }
                },
            };
            let shift = t
                .get("shift")
                .map(|s| self.expression(s, "matrix_iteration.shift", Context::Matrix, symbols))
                .transpose()?;
            methods.iteration = Some(IterationSpec {
                start,
                iterations,
                tolerance,
                modes,
                highest,
                shift,
                loc: self.loc("matrix_iteration", item),
            });
        }
        if let Some(item) = doc.get("dunkerley") {
            let t = self.table(item, "dunkerley")?;
            self.known_keys(t, "dunkerley", &[])?;
            methods.dunkerley = Some(self.loc("dunkerley", item));
        }
        if let Some(item) = doc.get("rayleigh") {
            let t = self.table(item, "rayleigh")?;
            self.known_keys(t, "rayleigh", &["trial"])?;
            let trial = match t.get("trial") {
                None => Trial::Static,
                Some(v) => match v.get_ref() {
                    DeValue::String(s) if s.as_ref() == "static" => Trial::Static,
                    DeValue::String(_) => return Err(self.err("`trial` must be a list of numbers or \"static\"", v.span(), "rayleigh.trial").help("write trial = [1, 2, 3], or \"static\" for the static deflection under the weights")),
                    _ => Trial::Vector(self.vector(v, "rayleigh.trial", n, symbols)?),
                },
            };
            methods.rayleigh = Some(RayleighSpec {
                trial,
                loc: self.loc("rayleigh", item),
            });
        }
        if let Some(item) = doc.get("whirling") {
            let t = self.table(item, "whirling")?;
            self.known_keys(t, "whirling", &[])?;
            methods.whirling = Some(self.loc("whirling", item));
        }
        Ok(methods)
    }
}
