//! The nodes of a mode: along a chain or a shaft, where the displacement changes sign
//! between neighbouring coordinates (at the interpolated place between them) or a
//! coordinate stays still; for a rigid bar in bounce and pitch (y, theta), the point
//! d = -Y/Theta where y + d theta vanishes. Each node is placed in the geometry of the
//! problem where it has one: metres from the centre of mass (or the point whose
//! displacement is y), along a beam from its clamp or left support, along a shaft from its
//! clamp (its sections' lengths read from stiffnesses G J / L of one rigidity).

use mdof_algebra::{RatFunc, Var, Q};
use mdof_analysis::{Lumped, Mode};
use mdof_input::schema::{Support, System};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Angles, by the names the library uses for them.
pub(crate) fn is_angle(name: &str) -> bool {
    let stem: String = name
        .chars()
        .take_while(|c| c.is_ascii_alphabetic())
        .collect();
    matches!(
        stem.as_str(),
        "theta" | "th" | "phi" | "psi" | "alpha" | "beta" | "gamma" | "varphi" | "vartheta"
    )
}

/// A node of a mode (an entry of `mode_shapes.nodes[]`).
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize, JsonSchema)]
pub struct NodeJson {
    /// Along a chain: the node lies between this coordinate (1-based) and the next.
    pub after: Option<usize>,
    /// How far from `after` towards the next, 0 to 1 (0: the coordinate itself is still).
    pub fraction: Option<f64>,
    /// The node's place, in `unit` from the point `from`: for a bar in bounce and pitch the
    /// signed distance d where the displacement y + d theta vanishes (positive where a
    /// positive rotation raises the body); for a beam or a shaft the distance along it
    /// (between the stations, interpolated). Null for a pure translation, a chain of masses
    /// (no geometry: `after` and `fraction` place it) or without parameter values.
    pub position: Option<f64>,
    /// The unit of `position` (`"m"`); null without a position or when the problem has no
    /// units.
    pub unit: Option<String>,
    /// The named point `position` is measured from: `"the centre of mass"`,
    /// `"the point whose displacement is y"`, `"the clamp"`, `"the left support"`,
    /// `"the left clamp"` or `"the first disc"`; null without a position.
    pub from: Option<String>,
}

/// Where the coordinates of a layout sit: the point distances are measured from, the
/// unit, and for a beam or a shaft each coordinate's distance along it.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Geometry {
    /// The named point (`the clamp`).
    pub from: Option<String>,
    /// `m` when the problem has units.
    pub unit: Option<String>,
    /// Each coordinate's distance from `from`, for a beam or a shaft with values.
    pub stations: Option<Vec<f64>>,
    /// The name of the node's distance in bounce and pitch (`d`, unless a parameter has it).
    pub letter: String,
}

/// Whether any parameter has a unit, so numbers are in SI and lengths in metres.
fn has_units(a: &Lumped) -> bool {
    a.problem.parameters.iter().any(|p| p.unit.is_some())
}

fn is_length(a: &Lumped, v: Var) -> bool {
    let metre = [
        Q::from_integer(0.into()),
        Q::from_integer(1.into()),
        Q::from_integer(0.into()),
        Q::from_integer(0.into()),
    ];
    a.problem.parameters.iter().any(|p| {
        p.var == v
            && (p.dimension.as_ref().is_some_and(|d| d.0 == metre)
                || p.unit
                    .as_deref()
                    .and_then(|u| mdof_input::units::parse_unit(u).ok())
                    .is_some_and(|u| u.dims == [0, 1, 0, 0]))
    })
}

/// A section's stiffness as its torsional (or axial) rigidity over one length parameter:
/// `k` with `k = G*J/L` (or `G*J/L` itself, or `2*k`, half a section) is `G*J` over L; None
/// when no single length divides it.
fn rigidity(a: &Lumped, s: &RatFunc) -> Option<RatFunc> {
    let num = s.num();
    let one_parameter = s.den().is_one() && num.is_monomial() && {
        let (m, _) = &num.terms()[0];
        m.pairs().len() == 1 && m.pairs()[0].1 == 1
    };
    // the section's form with its stiffness parameter's definition: `2*k` is 2 G J/L, so
    // its rigidity is G J and its length L/2
    let form = match one_parameter {
        true => {
            let (m, c) = &num.terms()[0];
            let v = m.pairs()[0].0;
            a.problem
                .parameters
                .iter()
                .find(|p| p.var == v)
                .and_then(|p| p.value.as_ref())
                .map(|e| e.value.clone())
                .filter(|d| !d.is_constant())
                .map_or_else(|| s.clone(), |d| d.scale(c))
        }
        false => s.clone(),
    };
    let lengths: Vec<Var> = form
        .den()
        .vars()
        .into_iter()
        .filter(|&v| is_length(a, v))
        .collect();
    if lengths.len() != 1 || form.num().vars().into_iter().any(|v| is_length(a, v)) {
        return None;
    }
    let r = form.mul(&RatFunc::var(lengths[0]));
    (!r.depends_on(lengths[0])).then_some(r)
}

/// The distance of each disc along a shaft whose sections share one rigidity R (each
/// section's length R/k_i), from the clamp when the first disc is held by one.
fn shaft(a: &Lumped) -> Option<(Vec<f64>, &'static str)> {
    let k = &a.system.linear.stiffness;
    let n = k.rows();
    if n < 2 {
        return None;
    }
    let value = |x: &RatFunc| x.eval_f64(&|v| a.values.get(v));
    let clamp = k.get(0, 0).add(k.get(0, 1));
    let sections: Vec<RatFunc> = (0..n - 1).map(|i| k.get(i, i + 1).neg()).collect();
    let r = rigidity(a, &sections[0])?;
    let length = |s: &RatFunc| -> Option<f64> {
        if s.is_zero() || rigidity(a, s)? != r {
            return None;
        }
        value(&r.div(s)?)
    };
    let (start, from) = if clamp.is_zero() {
        (0.0, "the first disc")
    } else {
        (length(&clamp)?, "the clamp")
    };
    let mut at = vec![start];
    for s in &sections {
        let next = at[at.len() - 1] + length(s)?;
        at.push(next);
    }
    Some((at, from))
}

/// A letter for the node's distance on a rigid body that no parameter or coordinate has.
fn free_letter(a: &Lumped) -> String {
    ["d", "s", "e", "l_n"]
        .into_iter()
        .find(|n| {
            !a.problem.parameters.iter().any(|p| p.name == *n)
                && !a.problem.coordinates.iter().any(|c| c.name == *n)
        })
        .unwrap_or("l_n")
        .to_string()
}

/// The geometry nodes of this layout are placed in.
pub(crate) fn geometry(a: &Lumped, layout: Layout) -> Geometry {
    let unit = has_units(a).then(|| "m".to_string());
    let letter = free_letter(a);
    match layout {
        Layout::BounceAndPitch {
            translation,
            rotation,
        } => {
            let centre = a.system.linear.mass.get(translation, rotation).is_zero();
            let from = if centre {
                "the centre of mass".to_string()
            } else {
                format!(
                    "the point whose displacement is {}",
                    a.problem.coordinates[translation].name
                )
            };
            Geometry {
                from: Some(from),
                unit,
                stations: None,
                letter,
            }
        }
        Layout::Chain => {
            let placed = match (&a.system.beam, &a.problem.system) {
                (Some(beam), _) => {
                    let from = match beam.support {
                        Support::Cantilever => "the clamp",
                        Support::SimplySupported => "the left support",
                        Support::ClampedClamped => "the left clamp",
                    };
                    beam.stations
                        .iter()
                        .map(|s| s.at.eval_f64(&|v| a.values.get(v)))
                        .collect::<Option<Vec<f64>>>()
                        .map(|at| (at, from))
                }
                (None, System::Energies(_)) if is_angle(&a.problem.coordinates[0].name) => shaft(a),
                _ => None,
            };
            match placed {
                Some((at, from)) => Geometry {
                    from: Some(from.to_string()),
                    unit,
                    stations: Some(at),
                    letter,
                },
                None => Geometry {
                    letter,
                    ..Geometry::default()
                },
            }
        }
        Layout::Other => Geometry::default(),
    }
}

#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Layout {
    /// Coordinates of one kind, in order: a chain of masses or discs on a shaft.
    Chain,
    /// A translation and a rotation of one rigid body, in this order of coordinates.
    BounceAndPitch { translation: usize, rotation: usize },
    /// Anything else: nodes are not defined simply.
    Other,
}

/// Whether the energies are those of a linear model as typed: polynomials of degree at
/// most two in the coordinates and velocities, with no sine, cosine or root of a coordinate
/// (a pendulum's angle or a spring's length is not a place along a body).
fn linear_model(a: &Lumped) -> bool {
    let System::Energies(e) = &a.problem.system else {
        return true;
    };
    let moving: Vec<mdof_algebra::Var> = a
        .problem
        .coordinates
        .iter()
        .flat_map(|c| [c.var, c.velocity])
        .collect();
    let polynomial = |f: &mdof_algebra::RatFunc| {
        let kernel_of_motion = f.vars().iter().any(|v| {
            v.as_kernel()
                .is_some_and(|k| k.arg.symbols().iter().any(|s| moving.contains(s)))
        });
        let degree = f.num().terms().iter().map(|(m, _)| {
            m.pairs()
                .iter()
                .filter(|(v, _)| moving.contains(v))
                .map(|(_, e)| *e)
                .sum::<u32>()
        });
        !kernel_of_motion
            && f.den().vars().iter().all(|v| !moving.contains(v))
            && degree.max().unwrap_or(0) <= 2
    };
    polynomial(&e.kinetic.value) && polynomial(&e.potential.value)
}

/// Whether each coordinate is coupled only to its neighbours in K (a chain or a shaft).
fn neighbours_only(a: &Lumped) -> bool {
    let k = &a.system.linear.stiffness;
    let n = k.rows();
    (0..n).all(|i| (0..n).all(|j| i.abs_diff(j) <= 1 || k.get(i, j).is_zero()))
}

pub(crate) fn layout(a: &Lumped) -> Layout {
    if !linear_model(a) {
        return Layout::Other;
    }
    let names: Vec<&str> = a
        .problem
        .coordinates
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    let angles: Vec<bool> = names.iter().map(|n| is_angle(n)).collect();
    if names.len() == 2 && angles[0] != angles[1] {
        let rotation = usize::from(angles[1]);
        return Layout::BounceAndPitch {
            translation: 1 - rotation,
            rotation,
        };
    }
    let beam = matches!(a.problem.system, System::Beam(_));
    if names.len() >= 2 && angles.iter().all(|&x| x == angles[0]) && (beam || neighbours_only(a)) {
        Layout::Chain
    } else {
        Layout::Other
    }
}

pub(crate) fn nodes(layout: Layout, geometry: &Geometry, mode: &Mode) -> Option<Vec<NodeJson>> {
    let shape = mode.shape.numeric.as_ref()?;
    if mode.rigid || mode.unstable() {
        return None;
    }
    let biggest = shape.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let tiny = 1e-9 * biggest;
    let placed = |position: Option<f64>| NodeJson {
        after: None,
        fraction: None,
        position,
        unit: position.and(geometry.unit.clone()),
        from: position.and(geometry.from.clone()),
    };
    // along a beam or a shaft: between stations i and i + 1, a fraction f of the way
    let along = |i: usize, f: f64| {
        geometry.stations.as_ref().and_then(|at| {
            let here = *at.get(i)?;
            let next = at.get(i + 1).copied().unwrap_or(here);
            Some(here + f * (next - here))
        })
    };
    match layout {
        Layout::Other => None,
        Layout::BounceAndPitch {
            translation,
            rotation,
        } => {
            let (y, th) = (shape[translation], shape[rotation]);
            // a still translation puts the node at the point itself (pure pitch)
            let d = if y.abs() <= tiny { 0.0 } else { -y / th };
            Some(vec![placed((th.abs() > tiny).then_some(d))])
        }
        Layout::Chain => {
            let mut out = Vec::new();
            for i in 0..shape.len() {
                let u = shape[i];
                if u.abs() <= tiny {
                    out.push(NodeJson {
                        after: Some(i + 1),
                        fraction: Some(0.0),
                        ..placed(along(i, 0.0))
                    });
                    continue;
                }
                if let Some(&v) = shape.get(i + 1) {
                    if v.abs() > tiny && u.signum() != v.signum() {
                        let f = u / (u - v);
                        out.push(NodeJson {
                            after: Some(i + 1),
                            fraction: Some(f),
                            ..placed(along(i, f))
                        });
                    }
                }
            }
            Some(out)
        }
    }
}
