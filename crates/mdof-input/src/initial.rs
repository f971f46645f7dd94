//! The `[initial]` section: the displacements and velocities a free response starts from
//! (the rest zero). Every bad value is refused here, at its line and column.

use super::reader::{closest, Context, DeItem, Reader, Symbols};
use super::schema::{Coordinate, Expression, Loc};
use super::units;
use crate::diagnostic::Diagnostic;
use toml::de::DeValue;

/// The keys of `[initial]`.
pub(crate) const KEYS: &[&str] = &["displacements", "velocities"];

/// x(0) and x'(0), by coordinate index; coordinates not named start at rest at zero.
#[derive(Clone, Debug)]
pub struct InitialSpec {
    /// x_i(0) as typed, by coordinate index.
    pub displacements: Vec<(usize, Expression)>,
    /// x_i'(0) as typed, by coordinate index.
    pub velocities: Vec<(usize, Expression)>,
    /// Where the section is written.
    pub loc: Loc,
}

/// Which of the two lists a value belongs to.
#[derive(Copy, Clone, PartialEq, Eq)]
enum Kind {
    Displacement,
    Velocity,
}

impl Kind {
    fn key(self) -> &'static str {
        match self {
            Kind::Displacement => "displacements",
            Kind::Velocity => "velocities",
        }
    }
    /// Whether a unit's dimensions (kilogram, metre, second, angle) are those of a length or
    /// an angle (or a bare number), or of their rates.
    fn allows(self, dims: units::Dims) -> bool {
        let time = match self {
            Kind::Displacement => 0,
            Kind::Velocity => -1,
        };
        let [mass, length, seconds, angle] = dims;
        mass == 0 && seconds == time && matches!((length, angle), (0, 0) | (1, 0) | (0, 1))
    }
    fn example(self) -> &'static str {
        match self {
            Kind::Displacement => "displacements = { x1 = \"10 mm\", theta = \"2 deg\" }",
            Kind::Velocity => "velocities = { x2 = \"0.5 m/s\", theta = \"3 rad/s\" }",
        }
    }
}

impl Reader<'_> {
    pub(super) fn initial(
        &self,
        item: &DeItem,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
    ) -> Result<InitialSpec, Diagnostic> {
        let table = self.table(item, "initial")?;
        for (k, _) in Self::entries(table) {
            let name = k.get_ref().as_ref();
            if !KEYS.contains(&name) {
                let mut help = format!("[initial] has {}", KEYS.join(" and "));
                if let Some(c) = closest(name, KEYS.iter().copied()) {
                    help = format!("did you mean `{c}`? ({help})");
                }
                return Err(self
                    .err(
                        format!("unknown key `{name}` in [initial]"),
                        k.span(),
                        &format!("initial.{name}"),
                    )
                    .help(help));
            }
        }
        let mut read = |kind: Kind| match table.get(kind.key()) {
            Some(v) => self.initial_values(v, kind, coordinates, symbols),
            None => Ok(Vec::new()),
        };
        let displacements = read(Kind::Displacement)?;
        let velocities = read(Kind::Velocity)?;
        if displacements.is_empty() && velocities.is_empty() {
            return Err(self
                .err(
                    "[initial] gives neither displacements nor velocities",
                    item.span(),
                    "initial",
                )
                .help(format!(
                    "start the free vibration from rest or in motion: {} or {}",
                    Kind::Displacement.example(),
                    Kind::Velocity.example()
                )));
        }
        Ok(InitialSpec {
            displacements,
            velocities,
            loc: self.loc("initial", item),
        })
    }

    fn initial_values(
        &self,
        item: &DeItem,
        kind: Kind,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
    ) -> Result<Vec<(usize, Expression)>, Diagnostic> {
        let key = format!("initial.{}", kind.key());
        let DeValue::Table(table) = item.get_ref() else {
            return Err(self
                .err(
                    format!("`{key}` must be a table of coordinates"),
                    item.span(),
                    &key,
                )
                .help(format!("write {}", kind.example())));
        };
        let mut out = Vec::new();
        for (k, v) in Self::entries(table) {
            let name = k.get_ref().as_ref();
            let key = format!("{key}.{name}");
            let Some(i) = coordinates.iter().position(|c| c.name == name) else {
                let names: Vec<&str> = coordinates.iter().map(|c| c.name.as_str()).collect();
                let mut help = format!("the coordinates are {}", names.join(", "));
                if let Some(c) = closest(name, names.iter().copied()) {
                    help = format!("did you mean `{c}`? ({help})");
                }
                return Err(self
                    .err(format!("`{name}` is not a coordinate"), k.span(), &key)
                    .help(help));
            };
            let (e, unit) = self.quantity(v, &key, Context::Initial, symbols)?;
            if let Some(u) = &unit {
                let dims = units::parse_unit(u).map(|u| u.dims).ok();
                if dims.is_some_and(|d| !kind.allows(d)) {
                    let what = match kind {
                        Kind::Displacement => "a displacement (a length or an angle)",
                        Kind::Velocity => "a velocity (m/s, or rad/s for an angle)",
                    };
                    return Err(self
                        .err(
                            format!("`{u}` is not the unit of {what}"),
                            e.loc.span.clone(),
                            &key,
                        )
                        .help(format!("write {}", kind.example())));
                }
            }
            out.push((i, e));
        }
        Ok(out)
    }
}
