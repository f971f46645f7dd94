//! The nodes of a mode: along a chain or a shaft, where the displacement changes sign
//! between neighbouring coordinates (at the interpolated place between them) or a
//! coordinate stays still; for a rigid bar in bounce and pitch (y, theta), the point
//! x = -Y/Theta where y + x theta vanishes.

use mdof_analysis::{Lumped, Mode};
use mdof_input::schema::System;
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
    /// For a bar in bounce and pitch: the node's distance x from the reference point, where
    /// the displacement y + x theta vanishes; null for a pure translation.
    pub position: Option<f64>,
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

pub(crate) fn nodes(layout: Layout, mode: &Mode) -> Option<Vec<NodeJson>> {
    let shape = mode.shape.numeric.as_ref()?;
    if mode.rigid || mode.unstable() {
        return None;
    }
    let biggest = shape.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let tiny = 1e-9 * biggest;
    match layout {
        Layout::Other => None,
        Layout::BounceAndPitch {
            translation,
            rotation,
        } => {
            let (y, th) = (shape[translation], shape[rotation]);
            Some(vec![NodeJson {
                after: None,
                fraction: None,
                position: (th.abs() > tiny).then(|| -y / th),
            }])
        }
        Layout::Chain => {
            let mut out = Vec::new();
            for i in 0..shape.len() {
                let u = shape[i];
                if u.abs() <= tiny {
                    out.push(NodeJson {
                        after: Some(i + 1),
                        fraction: Some(0.0),
                        position: None,
                    });
                    continue;
                }
                if let Some(&v) = shape.get(i + 1) {
                    if v.abs() > tiny && u.signum() != v.signum() {
                        out.push(NodeJson {
                            after: Some(i + 1),
                            fraction: Some(u / (u - v)),
                            position: None,
                        });
                    }
                }
            }
            Some(out)
        }
    }
}
