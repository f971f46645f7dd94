//! The typed parts a builder call takes where one string is not enough: a matrix's kind,
//! a beam with its masses, an element of a network (a mass, a spring with its stiffness or
//! a stiffness formula, a damper, a force).

use super::tree::Value;
pub use crate::elements::BendingSupport;
pub use crate::schema::{Normalisation, Support};

/// Which matrix of `[matrices]` a call gives.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum MatrixKind {
    /// The mass matrix M (`mass`).
    Mass,
    /// The stiffness matrix K (`stiffness`).
    Stiffness,
    /// The flexibility matrix, influence coefficients a = K^-1 (`flexibility`), instead of K.
    Flexibility,
    /// The damping matrix C (`damping`).
    Damping,
}

impl MatrixKind {
    /// Its key under `[matrices]`.
    pub fn key(self) -> &'static str {
        match self {
            MatrixKind::Mass => "mass",
            MatrixKind::Stiffness => "stiffness",
            MatrixKind::Flexibility => "flexibility",
            MatrixKind::Damping => "damping",
        }
    }
}

/// A matrix's rows, each entry an expression (`"m"`, `0`, `"2*M"`) as text.
pub(crate) fn rows<R, E>(m: impl IntoIterator<Item = R>) -> Vec<Vec<String>>
where
    R: IntoIterator<Item = E>,
    E: ToString,
{
    m.into_iter()
        .map(|r| r.into_iter().map(|e| e.to_string()).collect())
        .collect()
}

/// A beam with lumped masses (`[beam]`): its support, span L and flexural rigidity EI,
/// point masses and, if it is not negligible, its own mass lumped at stations.
///
/// ```
/// use mdof_input::builder::{Beam, Support};
/// let beam = Beam::new(Support::SimplySupported, "L", "E*I")
///     .mass("L/4", "m1")
///     .mass("L/2", "m2");
/// # let _ = beam;
/// ```
#[derive(Clone, Debug)]
pub struct Beam {
    support: Support,
    length: String,
    ei: String,
    masses: Vec<(String, String)>,
    distributed: Option<(String, usize)>,
}

impl Beam {
    /// A beam of span `length` and flexural rigidity `ei` (expressions), without masses.
    pub fn new(support: Support, length: impl Into<String>, ei: impl Into<String>) -> Beam {
        Beam {
            support,
            length: length.into(),
            ei: ei.into(),
            masses: Vec::new(),
            distributed: None,
        }
    }

    /// A point mass `mass` at the distance `at` from x = 0 (the clamped end of a cantilever).
    pub fn mass(mut self, at: impl Into<String>, mass: impl Into<String>) -> Beam {
        self.masses.push((at.into(), mass.into()));
        self
    }

    /// The beam's own mass, lumped by load sharing at `stations` active stations.
    pub fn distributed_mass(mut self, mass: impl Into<String>, stations: usize) -> Beam {
        self.distributed = Some((mass.into(), stations));
        self
    }

    /// The keys of `[beam]`, in a problem file's order.
    pub(crate) fn entries(self) -> Vec<(&'static str, Value)> {
        let mut out = vec![
            ("support", Value::str(self.support.key())),
            ("length", Value::Str(self.length)),
            ("EI", Value::Str(self.ei)),
        ];
        if let Some((mass, stations)) = self.distributed {
            out.push(("distributed_mass", Value::Str(mass)));
            out.push(("stations", Value::int(stations)));
        }
        if !self.masses.is_empty() {
            let masses = self.masses.into_iter().map(|(at, mass)| {
                Value::table([
                    ("at", Some(Value::Str(at))),
                    ("mass", Some(Value::Str(mass))),
                ])
            });
            out.push(("masses", Value::List(masses.collect())));
        }
        out
    }
}

/// A spring's stiffness: a value, or a formula of the member it stands for.
#[derive(Clone, Debug)]
pub enum Stiffness {
    /// A stiffness as an expression or a quantity (`"k2"`, `"500 N/m"`).
    Value(String),
    /// A bar in tension: E A / L.
    Axial {
        /// Young's modulus E.
        e: String,
        /// The cross-section's area A.
        a: String,
        /// The length L.
        l: String,
    },
    /// A shaft in torsion: G J / L.
    Torsion {
        /// The shear modulus G.
        g: String,
        /// The polar second moment of area J.
        j: String,
        /// The length L.
        l: String,
    },
    /// A beam in bending: c EI / L^3, c from its support.
    Bending {
        /// How the beam is supported and loaded.
        support: BendingSupport,
        /// The flexural rigidity EI.
        ei: String,
        /// The length L.
        l: String,
    },
}

impl From<&str> for Stiffness {
    fn from(s: &str) -> Stiffness {
        Stiffness::Value(s.to_string())
    }
}

impl From<String> for Stiffness {
    fn from(s: String) -> Stiffness {
        Stiffness::Value(s)
    }
}

impl Stiffness {
    fn value(self) -> Value {
        let formula = |name: &str, pairs: [(&str, String); 3]| {
            let inner = pairs
                .into_iter()
                .map(|(k, v)| (k.to_string(), Value::Str(v)))
                .collect();
            Value::Table(vec![(name.to_string(), Value::Table(inner))])
        };
        match self {
            Stiffness::Value(s) => Value::Str(s),
            Stiffness::Axial { e, a, l } => formula("axial", [("E", e), ("A", a), ("L", l)]),
            Stiffness::Torsion { g, j, l } => formula("torsion", [("G", g), ("J", j), ("L", l)]),
            Stiffness::Bending { support, ei, l } => formula(
                "bending",
                [("support", support.key().to_string()), ("EI", ei), ("L", l)],
            ),
        }
    }
}

/// An element of a network (`[elements]`): a mass or a moment of inertia at a coordinate,
/// a spring or a damper between two ends (a coordinate, `"ground"`, a point of a rigid body
/// such as `"y - a*theta"`, or a base motion), or a force at a coordinate or a point.
///
/// ```
/// use mdof_input::builder::Element;
/// let spring = Element::spring("x1", "x2", "k2").named("coupling");
/// # let _ = spring;
/// ```
#[derive(Clone, Debug)]
pub struct Element {
    list: &'static str,
    fields: Vec<(&'static str, Value)>,
}

impl Element {
    /// A mass `mass` moving with the coordinate (or point) `at`.
    pub fn mass(at: impl Into<String>, mass: impl Into<String>) -> Element {
        Element::of("masses", [("at", at.into()), ("mass", mass.into())])
    }

    /// A moment of inertia `inertia` turning with the angle `at`.
    pub fn inertia(at: impl Into<String>, inertia: impl Into<String>) -> Element {
        Element::of("masses", [("at", at.into()), ("inertia", inertia.into())])
    }

    /// A spring from one end to another, of stiffness `k` (a value or a formula).
    pub fn spring(
        from: impl Into<String>,
        to: impl Into<String>,
        k: impl Into<Stiffness>,
    ) -> Element {
        let mut e = Element::of("springs", [("from", from.into()), ("to", to.into())]);
        e.fields.push(("k", k.into().value()));
        e
    }

    /// A viscous damper from one end to another, of rate `c`.
    pub fn damper(from: impl Into<String>, to: impl Into<String>, c: impl Into<String>) -> Element {
        Element::of(
            "dampers",
            [("from", from.into()), ("to", to.into()), ("c", c.into())],
        )
    }

    /// A force `force` (an expression, possibly in t) at the coordinate or point `at`.
    pub fn force(at: impl Into<String>, force: impl Into<String>) -> Element {
        Element::of("forces", [("at", at.into()), ("force", force.into())])
    }

    /// The element's name in the worked solution (`k2`, `coupling`).
    pub fn named(mut self, name: impl Into<String>) -> Element {
        self.fields.retain(|(k, _)| *k != "name");
        self.fields.push(("name", Value::Str(name.into())));
        self
    }

    fn of<const N: usize>(list: &'static str, fields: [(&'static str, String); N]) -> Element {
        Element {
            list,
            fields: fields
                .into_iter()
                .map(|(k, v)| (k, Value::Str(v)))
                .collect(),
        }
    }

    /// Its list under `[elements]` and its entry.
    pub(crate) fn entry(self) -> (&'static str, Value) {
        let fields = self
            .fields
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect();
        (self.list, Value::Table(fields))
    }
}
