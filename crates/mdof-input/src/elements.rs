//! The `[elements]` section: a system described as the lecturer draws it — masses and
//! inertias at the coordinates, springs and dampers between ends, applied forces — read
//! and located in the file. An end is `"ground"`, a coordinate, a linear expression of the
//! coordinates (a point of a rigid body, a gear ratio), or a base-motion parameter (a
//! moving ground). Stiffnesses may come from the formulas of the notes' appendix.
//!
//! ```toml
//! [elements]
//! masses = [{ at = "y", mass = "m" }, { at = "theta", inertia = "J" }]
//! springs = [{ from = "ground", to = "y - l1*theta", k = "k1" }]
//! dampers = [{ from = "h", to = "y + l2*theta", c = "c2" }]
//! forces = [{ at = "y", force = "f1" }]
//! ```

use super::reader::{likely_misspelling, valid_name, Context, DeItem, Reader, Symbols};
use super::schema::{Coordinate, Expression, Loc};
use crate::diagnostic::Diagnostic;
use mdof_algebra::calculus::{partial, substitute};
use mdof_algebra::{RatFunc, Var};
use std::collections::HashMap;
use toml::de::DeValue;

/// Whether an inertia element is a mass (of a translation) or a moment of inertia (of a
/// rotation).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum InertiaKind {
    /// The inertia of a translation (kg).
    Mass,
    /// The moment of inertia of a rotation (kg m^2).
    Inertia,
}

/// A mass or moment of inertia at a coordinate, or at a multiple of one (a gear turning
/// `n` times as fast: its inertia is reflected as `n^2 J`).
#[derive(Clone, Debug)]
pub struct InertiaElement {
    /// A mass or a moment of inertia.
    pub kind: InertiaKind,
    /// The index of the coordinate it moves with.
    pub coordinate: usize,
    /// The multiple of the coordinate the inertia moves with (1 for most).
    pub ratio: RatFunc,
    /// The coordinate (or multiple of one) as typed in `at`.
    pub at: Expression,
    /// The mass or inertia as typed.
    pub value: Expression,
    /// The name given to the element, if any.
    pub name: Option<String>,
    /// Where the element is written.
    pub loc: Loc,
}

/// A point: a coordinate or a linear expression of the coordinates.
#[derive(Clone, Debug)]
pub struct Point {
    /// The point as typed.
    pub expr: Expression,
    /// The coefficient of each coordinate (a lever arm, a gear ratio, 1).
    pub coefficients: Vec<RatFunc>,
}

/// What an end of a spring or damper is attached to.
#[derive(Clone, Debug)]
pub enum End {
    /// The fixed ground.
    Ground,
    /// A moving ground: a base-motion parameter, a known function of time (`h`).
    Base {
        /// The parameter as typed.
        name: String,
        /// The parameter: its displacement.
        var: Var,
        /// `h'`.
        velocity: Var,
        /// Where the end is written.
        loc: Loc,
    },
    /// A point of the system: a coordinate or a linear expression of them.
    Point(Point),
}

impl End {
    /// The coefficient of coordinate `i` in the end's displacement.
    pub fn coefficient(&self, i: usize) -> RatFunc {
        match self {
            End::Point(p) => p.coefficients[i].clone(),
            _ => RatFunc::zero(),
        }
    }

    /// The end does not move with the coordinates (the ground or a moving ground).
    pub fn is_fixed(&self) -> bool {
        !matches!(self, End::Point(_))
    }
}

/// A support of a beam whose deflection under a point load gives a spring's stiffness.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum BendingSupport {
    /// Clamped at one end, loaded at the tip: 3 EI/L^3.
    Cantilever,
    /// A sway column clamped at both ends, one end sliding (a shear building): 12 EI/L^3.
    FixedGuided,
    /// Simply supported, loaded at mid-span: 48 EI/L^3.
    SimplySupported,
    /// Clamped at both ends, loaded at mid-span: 192 EI/L^3.
    ClampedClamped,
}

impl BendingSupport {
    /// Every support, in the order of the appendix.
    pub(crate) const ALL: [BendingSupport; 4] = [
        BendingSupport::Cantilever,
        BendingSupport::FixedGuided,
        BendingSupport::SimplySupported,
        BendingSupport::ClampedClamped,
    ];

    /// As written in a problem file.
    pub fn key(self) -> &'static str {
        match self {
            BendingSupport::Cantilever => "cantilever",
            BendingSupport::FixedGuided => "fixed-guided",
            BendingSupport::SimplySupported => "simply-supported",
            BendingSupport::ClampedClamped => "clamped-clamped",
        }
    }

    /// The number in `c EI/L^3`.
    pub fn coefficient(self) -> i64 {
        match self {
            BendingSupport::Cantilever => 3,
            BendingSupport::FixedGuided => 12,
            BendingSupport::SimplySupported => 48,
            BendingSupport::ClampedClamped => 192,
        }
    }

    /// Where the load and the deflection are, in words.
    pub fn describe(self) -> &'static str {
        match self {
            BendingSupport::Cantilever => "a cantilever loaded at its tip",
            BendingSupport::FixedGuided => {
                "a column clamped at both ends, one end sliding sideways"
            }
            BendingSupport::SimplySupported => "a simply supported beam loaded at mid-span",
            BendingSupport::ClampedClamped => "a beam clamped at both ends, loaded at mid-span",
        }
    }
}

/// A stiffness from a formula of the notes' appendix, its inputs as given.
#[derive(Clone, Debug)]
pub enum Formula {
    /// A bar in tension or compression: E A / L.
    Axial {
        /// Young's modulus E.
        e: Expression,
        /// The cross-section area A.
        a: Expression,
        /// The length L.
        l: Expression,
    },
    /// A shaft in torsion: G J / L.
    Torsion {
        /// The shear modulus G.
        g: Expression,
        /// The polar second moment of area J.
        j: Expression,
        /// The length L.
        l: Expression,
    },
    /// A beam in bending: c EI / L^3.
    Bending {
        /// How the beam is supported (which gives c).
        support: BendingSupport,
        /// The bending stiffness EI.
        ei: Expression,
        /// The length L.
        l: Expression,
    },
}

impl Formula {
    /// The stiffness the formula gives, exactly.
    pub(crate) fn value(&self) -> RatFunc {
        let div = |a: RatFunc, b: &RatFunc| a.div(b).unwrap_or_else(RatFunc::zero);
        match self {
            Formula::Axial { e, a, l } => div(e.value.mul(&a.value), &l.value),
            Formula::Torsion { g, j, l } => div(g.value.mul(&j.value), &l.value),
            Formula::Bending { support, ei, l } => {
                let l3 = l.value.mul(&l.value).mul(&l.value);
                div(ei.value.scale(&support.coefficient().into()), &l3)
            }
        }
    }

    /// The formula's name and inputs: `("axial", [("E", e), ("A", a), ("L", l)])`.
    pub fn inputs(&self) -> (&'static str, Vec<(&'static str, &Expression)>) {
        match self {
            Formula::Axial { e, a, l } => ("axial", vec![("E", e), ("A", a), ("L", l)]),
            Formula::Torsion { g, j, l } => ("torsion", vec![("G", g), ("J", j), ("L", l)]),
            Formula::Bending { ei, l, .. } => ("bending", vec![("EI", ei), ("L", l)]),
        }
    }

    /// The formula in the problem-file syntax: `E*A/L`, `3*EI/L^3`.
    pub fn text(&self) -> String {
        match self {
            Formula::Axial { .. } => "E*A/L".into(),
            Formula::Torsion { .. } => "G*J/L".into(),
            Formula::Bending { support, .. } => format!("{}*EI/L^3", support.coefficient()),
        }
    }
}

/// Whether a connector is a spring or a damper.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ConnectorKind {
    /// A spring: a force in proportion to its elongation.
    Spring,
    /// A damper: a force in proportion to the rate of its elongation.
    Damper,
}

/// A spring or a damper between two ends. Its elongation is the displacement of `to`
/// less that of `from`.
#[derive(Clone, Debug)]
pub struct Connector {
    /// A spring or a damper.
    pub kind: ConnectorKind,
    /// The end its elongation is measured from.
    pub from: End,
    /// The end its elongation is measured to.
    pub to: End,
    /// The stiffness or damping coefficient, exactly (a formula's result for a formula).
    pub value: RatFunc,
    /// As typed, where the value is not a formula.
    pub typed: Option<Expression>,
    /// The formula of the notes' appendix its stiffness comes from, if any.
    pub formula: Option<Formula>,
    /// The name given to the element, if any.
    pub name: Option<String>,
    /// Where the element is written.
    pub loc: Loc,
}

impl Connector {
    /// The coefficient of coordinate `i` in the elongation (to less from).
    pub fn coefficient(&self, i: usize) -> RatFunc {
        self.to.coefficient(i).sub(&self.from.coefficient(i))
    }
}

/// An applied force (or moment) at a point.
#[derive(Clone, Debug)]
pub struct Load {
    /// Where the force acts.
    pub at: Point,
    /// The force as typed (a moment on a rotation).
    pub force: Expression,
    /// The name given to the force, if any.
    pub name: Option<String>,
    /// Where the force is written.
    pub loc: Loc,
}

/// The `[elements]` section.
#[derive(Clone, Debug)]
pub struct Elements {
    /// The masses and inertias, in the order of the file.
    pub masses: Vec<InertiaElement>,
    /// The springs, in the order of the file.
    pub springs: Vec<Connector>,
    /// The dampers, in the order of the file.
    pub dampers: Vec<Connector>,
    /// The applied forces, in the order of the file.
    pub forces: Vec<Load>,
    /// Whether each coordinate is a rotation (it carries an inertia, not a mass).
    pub rotational: Vec<bool>,
    /// Where the section is written.
    pub loc: Loc,
}

impl Elements {
    /// The springs, then the dampers.
    pub fn connectors(&self) -> impl Iterator<Item = &Connector> {
        self.springs.iter().chain(&self.dampers)
    }

    /// Every value typed in the section (masses, stiffnesses and their formulas' inputs,
    /// damping coefficients, forces).
    pub(crate) fn values(&self) -> impl Iterator<Item = &Expression> {
        let masses = self.masses.iter().map(|m| &m.value);
        let connectors = self.connectors().flat_map(|c| {
            let formula: Vec<&Expression> = c
                .formula
                .as_ref()
                .map(|f| f.inputs().1.into_iter().map(|(_, e)| e).collect())
                .unwrap_or_default();
            c.typed.iter().chain(formula)
        });
        masses
            .chain(connectors)
            .chain(self.forces.iter().map(|f| &f.force))
    }

    /// Where a parameter is used, in words (for the dimension check's messages).
    pub(crate) fn usage(&self, name: &str) -> Option<String> {
        let var = Var::symbol(name);
        let uses = |e: &Expression| e.value.depends_on(var);
        for (i, m) in self.masses.iter().enumerate() {
            if uses(&m.value) {
                let what = match m.kind {
                    InertiaKind::Mass => "mass",
                    InertiaKind::Inertia => "inertia",
                };
                return Some(format!("it is the {what} at `{}` (masses[{i}])", m.at.text));
            }
        }
        for (list, what, word) in [
            (&self.springs, "springs", "stiffness"),
            (&self.dampers, "dampers", "damping coefficient"),
        ] {
            for (i, c) in list.iter().enumerate() {
                for end in [&c.from, &c.to] {
                    if let End::Point(p) = end {
                        if uses(&p.expr) {
                            return Some(format!(
                                "it is in the end `{}` of {what}[{i}]",
                                p.expr.text
                            ));
                        }
                    }
                }
                if c.typed.as_ref().is_some_and(uses) {
                    return Some(format!("it is the {word} of {what}[{i}]"));
                }
                if let Some(f) = &c.formula {
                    let (formula, inputs) = f.inputs();
                    if let Some((input, _)) = inputs.iter().find(|(_, e)| uses(e)) {
                        return Some(format!(
                            "it is {input} in the {formula} formula of {what}[{i}]"
                        ));
                    }
                }
            }
        }
        for (i, f) in self.forces.iter().enumerate() {
            if uses(&f.force) || uses(&f.at.expr) {
                return Some(format!("it is in forces[{i}] (`{}`)", f.force.text));
            }
        }
        None
    }

    /// The base-motion parameters (moving grounds), in order of first use.
    pub fn base_motions(&self) -> Vec<(String, Var, Var)> {
        let mut out: Vec<(String, Var, Var)> = Vec::new();
        for c in self.connectors() {
            for end in [&c.from, &c.to] {
                if let End::Base {
                    name,
                    var,
                    velocity,
                    ..
                } = end
                {
                    if out.iter().all(|(n, _, _)| n != name) {
                        out.push((name.clone(), *var, *velocity));
                    }
                }
            }
        }
        out
    }
}

const ELEMENT_KEYS: &[&str] = &["masses", "springs", "dampers", "forces"];
const SUPPORT_HELP: &str = "the supports are \"cantilever\" (3 EI/L^3), \"fixed-guided\" (12 EI/L^3), \"simply-supported\" (48 EI/L^3) and \"clamped-clamped\" (192 EI/L^3)";

impl Reader<'_> {
    pub(super) fn elements(
        &self,
        item: &DeItem,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
        values: &HashMap<String, bool>,
    ) -> Result<Elements, Diagnostic> {
        let table = self.table(item, "elements")?;
        self.known_keys(table, "elements", ELEMENT_KEYS)?;
        let list = |key: &str| -> Result<Vec<&DeItem>, Diagnostic> {
            let Some(v) = table.get(key) else {
                return Ok(Vec::new());
            };
            match v.get_ref() {
                DeValue::Array(items) => Ok(items.iter().collect()),
                other => Err(self
                    .err(
                        format!("`elements.{key}` must be a list, not {}", other.type_str()),
                        v.span(),
                        &format!("elements.{key}"),
                    )
                    .help(format!(
                        "write {key} = [{{ ... }}, {{ ... }}]; see README.md"
                    ))),
            }
        };
        let mut masses = Vec::new();
        for (i, m) in list("masses")?.into_iter().enumerate() {
            masses.push(self.inertia(m, i, coordinates, symbols)?);
        }
        if masses.is_empty() {
            return Err(self
                .err("[elements] has no masses", item.span(), "elements")
                .help("add masses = [{ at = \"x1\", mass = \"m1\" }, ...], one or more at each coordinate (inertia = \"J\" for an angle)"));
        }
        let mut rotational = vec![None; coordinates.len()];
        for m in &masses {
            let r = m.kind == InertiaKind::Inertia;
            match rotational[m.coordinate] {
                None => rotational[m.coordinate] = Some(r),
                Some(prev) if prev != r => {
                    let c = &coordinates[m.coordinate].name;
                    return Err(self
                        .err(
                            format!("`{c}` has both a mass and a moment of inertia"),
                            m.loc.span.clone(),
                            &m.loc.key,
                        )
                        .help("a coordinate is a translation (give masses at it) or a rotation (give inertias); a rigid body that moves and turns has two coordinates, such as y and theta"));
                }
                Some(_) => {}
            }
        }
        if let Some(i) = rotational.iter().position(Option::is_none) {
            let c = &coordinates[i].name;
            return Err(self
                .err(
                    format!("`{c}` has no mass or inertia"),
                    table.get("masses").map_or(item.span(), |v| v.span()),
                    "elements.masses",
                )
                .help(format!(
                    "every coordinate needs inertia: add {{ at = \"{c}\", mass = \"m\" }} (or inertia = \"J\" for an angle), or remove `{c}` from coordinates"
                )));
        }
        let rotational = rotational.into_iter().map(|r| r == Some(true)).collect();
        let mut springs = Vec::new();
        for (i, s) in list("springs")?.into_iter().enumerate() {
            springs.push(self.connector(
                s,
                ConnectorKind::Spring,
                i,
                coordinates,
                symbols,
                values,
            )?);
        }
        let mut dampers = Vec::new();
        for (i, d) in list("dampers")?.into_iter().enumerate() {
            dampers.push(self.connector(
                d,
                ConnectorKind::Damper,
                i,
                coordinates,
                symbols,
                values,
            )?);
        }
        let mut forces = Vec::new();
        for (i, f) in list("forces")?.into_iter().enumerate() {
            forces.push(self.load(f, i, coordinates, symbols)?);
        }
        Ok(Elements {
            masses,
            springs,
            dampers,
            forces,
            rotational,
            loc: self.loc("elements", item),
        })
    }

    /// `[forces]` beside `[elements]`: the forces are elements too.
    pub(super) fn no_forces_with_elements(
        &self,
        forces: Option<&DeItem>,
    ) -> Result<(), Diagnostic> {
        match forces {
            None => Ok(()),
            Some(f) => Err(self
                .err("[forces] cannot be used with [elements]", f.span(), "forces")
                .help("give the applied forces as elements: forces = [{ at = \"x1\", force = \"f1\" }] under [elements]")),
        }
    }

    /// An entry of a list: a table with known keys, and its optional `name`.
    fn entry<'d>(
        &self,
        item: &'d DeItem<'d>,
        key: &str,
        keys: &[&str],
        example: &str,
    ) -> Result<(&'d toml::de::DeTable<'d>, Option<String>), Diagnostic> {
        let DeValue::Table(t) = item.get_ref() else {
            return Err(self
                .err(
                    format!("`{key}` must be a table, not {}", item.get_ref().type_str()),
                    item.span(),
                    key,
                )
                .help(format!("write each entry as {example}")));
        };
        for (k, _) in Self::entries(t) {
            let name = k.get_ref().as_ref();
            if !keys.contains(&name) {
                return Err(self
                    .err(format!("unknown key `{name}` in `{key}`"), k.span(), key)
                    .help(format!("an entry has {}: {example}", keys.join(", "))));
            }
        }
        let name = t
            .get("name")
            .map(|n| self.string(n, &format!("{key}.name")).map(str::to_string))
            .transpose()?;
        Ok((t, name))
    }

    fn inertia(
        &self,
        item: &DeItem,
        i: usize,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
    ) -> Result<InertiaElement, Diagnostic> {
        let key = format!("elements.masses[{i}]");
        let example = "{ at = \"x1\", mass = \"m1\" } or { at = \"theta\", inertia = \"J\" }";
        let (t, name) = self.entry(item, &key, &["at", "mass", "inertia", "name"], example)?;
        let Some(at_item) = t.get("at") else {
            return Err(self
                .err(format!("`{key}` has no `at`"), item.span(), &key)
                .help(format!("say which coordinate it moves with: {example}")));
        };
        let (kind, value_item, vkey) = match (t.get("mass"), t.get("inertia")) {
            (Some(m), None) => (InertiaKind::Mass, m, "mass"),
            (None, Some(j)) => (InertiaKind::Inertia, j, "inertia"),
            (Some(_), Some(j)) => {
                return Err(self
                    .err(
                        format!("`{key}` has both `mass` and `inertia`"),
                        j.span(),
                        &key,
                    )
                    .help("a mass moves with a translation, an inertia with a rotation: give one, and the other as its own entry at the other coordinate"))
            }
            (None, None) => {
                return Err(self
                    .err(format!("`{key}` has neither `mass` nor `inertia`"), item.span(), &key)
                    .help(format!("write {example}")))
            }
        };
        let at = self.point(at_item, &format!("{key}.at"), coordinates, symbols)?;
        let used: Vec<usize> = (0..coordinates.len())
            .filter(|&j| !at.coefficients[j].is_zero())
            .collect();
        if used.len() != 1 {
            return Err(self
                .err(
                    format!(
                        "a mass moves with one coordinate, but `{}` has {}",
                        at.expr.text,
                        used.len()
                    ),
                    at.expr.loc.span.clone(),
                    &at.expr.loc.key,
                )
                .help("put each mass at one coordinate (or a multiple of one, such as n*theta2 for a gear); a rigid body's mass and inertia go at its own coordinates y and theta"));
        }
        let (value, _) = self.quantity(
            value_item,
            &format!("{key}.{vkey}"),
            Context::ElementValue,
            symbols,
        )?;
        Ok(InertiaElement {
            kind,
            coordinate: used[0],
            ratio: at.coefficients[used[0]].clone(),
            at: at.expr,
            value,
            name,
            loc: self.loc(&key, item),
        })
    }

    /// A coordinate or a linear expression of the coordinates, without a constant.
    fn point(
        &self,
        item: &DeItem,
        key: &str,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
    ) -> Result<Point, Diagnostic> {
        if let DeValue::String(s) = item.get_ref() {
            if s.trim() == "ground" {
                return Err(self
                    .err("the ground does not move: a mass or a force is at a coordinate or a point of a body", item.span(), key)
                    .help("write a coordinate, or a point such as y - l1*theta"));
            }
        }
        let expr = self.expression(item, key, Context::ElementEnd, symbols)?;
        let value = &expr.value;
        let coefficients: Vec<RatFunc> =
            coordinates.iter().map(|c| partial(value, c.var)).collect();
        let linear_help = "an end is a displacement: a coordinate, or a linear expression of the coordinates such as y - l1*theta (a point of a rigid body) or n*theta2 (a gear)";
        let zero: HashMap<Var, RatFunc> = coordinates
            .iter()
            .map(|c| (c.var, RatFunc::zero()))
            .collect();
        let moving = |f: &RatFunc| coordinates.iter().any(|c| f.depends_on(c.var));
        if coefficients.iter().any(moving) {
            return Err(self
                .err(
                    format!("`{}` is not linear in the coordinates", expr.text),
                    expr.loc.inner(&(0..expr.text.len())),
                    key,
                )
                .help(linear_help));
        }
        let rebuilt = coordinates
            .iter()
            .zip(&coefficients)
            .fold(RatFunc::zero(), |s, (c, a)| {
                s.add(&a.mul(&RatFunc::var(c.var)))
            });
        let offset = substitute(value, &zero);
        if &rebuilt != value || !offset.is_zero() {
            return Err(self
                .err(
                    format!("`{}` has a part that is not a coordinate's displacement", expr.text),
                    expr.loc.inner(&(0..expr.text.len())),
                    key,
                )
                .help(format!("{linear_help}; displacements are measured from the static equilibrium, so there is no constant term")));
        }
        if coefficients.iter().all(RatFunc::is_zero) {
            return Err(self
                .err(
                    format!("`{}` does not move: it holds no coordinate", expr.text),
                    expr.loc.inner(&(0..expr.text.len())),
                    key,
                )
                .help("write \"ground\" for a fixed end, or a coordinate"));
        }
        Ok(Point { expr, coefficients })
    }

    /// An end of a spring or damper.
    fn end(
        &self,
        item: &DeItem,
        key: &str,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
        values: &HashMap<String, bool>,
    ) -> Result<End, Diagnostic> {
        let text = self.string(item, key)?.trim();
        if text == "ground" {
            return Ok(End::Ground);
        }
        let is_coordinate = coordinates.iter().any(|c| c.name == text);
        if valid_name(text) && !is_coordinate {
            let loc = self.loc(key, item);
            match values.get(text) {
                Some(false) => {
                    return Ok(End::Base {
                        name: text.to_string(),
                        var: Var::symbol(text),
                        velocity: Var::symbol(&format!("{text}'")),
                        loc,
                    })
                }
                Some(true) => {
                    return Err(self
                        .err(
                            format!("`{text}` has a value, so it cannot be a moving ground"),
                            loc.inner(&(0..text.len())),
                            key,
                        )
                        .help(format!("a base motion is a known function of time: declare it without a value (`{text} = {{ unit = \"m\" }}`), or write \"ground\" for a fixed end")))
                }
                None => {
                    let names = coordinates.iter().map(|c| c.name.as_str());
                    let mut help = format!("an end is \"ground\", a coordinate, a linear expression of the coordinates, or a moving ground declared under [parameters] without a value (`{text} = {{ unit = \"m\" }}`)");
                    if let Some(m) = likely_misspelling(text, names) {
                        help = format!("did you mean the coordinate `{m}`? ({help})");
                    } else if text.eq_ignore_ascii_case("ground") {
                        help = "write \"ground\" in lower case".into();
                    }
                    return Err(self
                        .err(format!("unknown end `{text}`"), loc.inner(&(0..text.len())), key)
                        .help(help));
                }
            }
        }
        Ok(End::Point(self.point(item, key, coordinates, symbols)?))
    }

    fn connector(
        &self,
        item: &DeItem,
        kind: ConnectorKind,
        i: usize,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
        values: &HashMap<String, bool>,
    ) -> Result<Connector, Diagnostic> {
        let (list, vkey, example, what) = match kind {
            ConnectorKind::Spring => (
                "springs",
                "k",
                "{ from = \"x1\", to = \"x2\", k = \"k2\" }",
                "spring",
            ),
            ConnectorKind::Damper => (
                "dampers",
                "c",
                "{ from = \"x1\", to = \"x2\", c = \"c2\" }",
                "damper",
            ),
        };
        let key = format!("elements.{list}[{i}]");
        let (t, name) = self.entry(item, &key, &["from", "to", vkey, "name"], example)?;
        let get = |k: &str| {
            t.get(k).ok_or_else(|| {
                self.err(format!("`{key}` has no `{k}`"), item.span(), &key)
                    .help(format!("a {what} has `from`, `to` and `{vkey}`: {example}"))
            })
        };
        let from = self.end(
            get("from")?,
            &format!("{key}.from"),
            coordinates,
            symbols,
            values,
        )?;
        let to = self.end(
            get("to")?,
            &format!("{key}.to"),
            coordinates,
            symbols,
            values,
        )?;
        if from.is_fixed() && to.is_fixed() {
            return Err(self
                .err(
                    format!("this {what} joins two fixed ends, so it acts on no coordinate"),
                    item.span(),
                    &key,
                )
                .help("attach at least one end to a coordinate (or a point of a rigid body)"));
        }
        let value_item = get(vkey)?;
        let vkey_full = format!("{key}.{vkey}");
        let (typed, formula) = match (kind, value_item.get_ref()) {
            (ConnectorKind::Spring, DeValue::Table(_)) => {
                (None, Some(self.formula(value_item, &vkey_full, symbols)?))
            }
            _ => {
                let (e, _) =
                    self.quantity(value_item, &vkey_full, Context::ElementValue, symbols)?;
                (Some(e), None)
            }
        };
        let value = match (&typed, &formula) {
            (Some(e), _) => e.value.clone(),
            (None, Some(f)) => f.value(),
            (None, None) => RatFunc::zero(),
        };
        let c = Connector {
            kind,
            from,
            to,
            value,
            typed,
            formula,
            name,
            loc: self.loc(&key, item),
        };
        if (0..coordinates.len()).all(|j| c.coefficient(j).is_zero()) {
            return Err(self
                .err(
                    format!("this {what} joins a point to itself: its ends always move together"),
                    item.span(),
                    &key,
                )
                .help("check `from` and `to`: they are different points"));
        }
        Ok(c)
    }

    fn formula(
        &self,
        item: &DeItem,
        key: &str,
        symbols: &mut Symbols,
    ) -> Result<Formula, Diagnostic> {
        let table = self.table(item, key)?;
        let example = "k = { axial = { E = \"E\", A = \"A\", L = \"L\" } }, { torsion = { G, J, L } } or { bending = { support = \"cantilever\", EI, L } }";
        let entries = Self::entries(table);
        if entries.len() != 1 {
            return Err(self
                .err(format!("`{key}` must give one formula"), item.span(), key)
                .help(format!("write a stiffness or one formula: {example}")));
        }
        let (name, inner) = entries[0];
        let formula = name.get_ref().as_ref();
        let fkey = format!("{key}.{formula}");
        let keys: &[&str] = match formula {
            "axial" => &["E", "A", "L"],
            "torsion" => &["G", "J", "L"],
            "bending" => &["support", "EI", "L"],
            other => {
                return Err(self
                    .err(format!("unknown stiffness formula `{other}`"), name.span(), key)
                    .help(format!("the formulas are axial (E A/L), torsion (G J/L) and bending (c EI/L^3): {example}")))
            }
        };
        let t = self.table(inner, &fkey)?;
        self.known_keys(t, &fkey, keys)?;
        let mut read = |k: &str| -> Result<Expression, Diagnostic> {
            let Some(v) = t.get(k) else {
                return Err(self
                    .err(format!("`{fkey}` has no `{k}`"), inner.span(), &fkey)
                    .help(format!("the {formula} formula needs {}", keys.join(", "))));
            };
            Ok(self
                .quantity(v, &format!("{fkey}.{k}"), Context::ElementValue, symbols)?
                .0)
        };
        Ok(match formula {
            "axial" => Formula::Axial {
                e: read("E")?,
                a: read("A")?,
                l: read("L")?,
            },
            "torsion" => Formula::Torsion {
                g: read("G")?,
                j: read("J")?,
                l: read("L")?,
            },
            _ => {
                let support = match t.get("support") {
                    None => {
                        return Err(self
                            .err(format!("`{fkey}` has no `support`"), inner.span(), &fkey)
                            .help(SUPPORT_HELP))
                    }
                    Some(s) => {
                        let text = self.string(s, &format!("{fkey}.support"))?;
                        match BendingSupport::ALL.iter().find(|b| b.key() == text) {
                            Some(b) => *b,
                            None => {
                                return Err(self
                                    .err(
                                        format!("unknown support `{text}`"),
                                        s.span(),
                                        &format!("{fkey}.support"),
                                    )
                                    .help(SUPPORT_HELP))
                            }
                        }
                    }
                };
                Formula::Bending {
                    support,
                    ei: read("EI")?,
                    l: read("L")?,
                }
            }
        })
    }

    fn load(
        &self,
        item: &DeItem,
        i: usize,
        coordinates: &[Coordinate],
        symbols: &mut Symbols,
    ) -> Result<Load, Diagnostic> {
        let key = format!("elements.forces[{i}]");
        let example = "{ at = \"x1\", force = \"f1\" }";
        let (t, name) = self.entry(item, &key, &["at", "force", "name"], example)?;
        let get = |k: &str| {
            t.get(k).ok_or_else(|| {
                self.err(format!("`{key}` has no `{k}`"), item.span(), &key)
                    .help(format!(
                        "a force has `at` (a coordinate or a point) and `force`: {example}"
                    ))
            })
        };
        let at = self.point(get("at")?, &format!("{key}.at"), coordinates, symbols)?;
        let force = self.expression(
            get("force")?,
            &format!("{key}.force"),
            Context::Force,
            symbols,
        )?;
        Ok(Load {
            at,
            force,
            name,
            loc: self.loc(&key, item),
        })
    }
}
