//! The linear system M x'' + C x' + K x = f of a problem, whichever way it was described.

use super::beam::{self, BeamModel};
use super::error::Error;
use super::lagrange::{self, Derivation, Linear};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::RatFunc;
use mdof_input::schema::{Problem, StiffnessKind, System};

/// A problem's linear system and how it was obtained.
#[derive(Clone, Debug)]
pub struct LinearSystem {
    /// M, C, K and f, exactly.
    pub linear: Linear,
    /// The Lagrange derivation, for problems given by energies.
    pub derivation: Option<Derivation>,
    /// The flexibility matrix, for problems given by one (or by a beam).
    pub flexibility: Option<Matrix>,
    /// The beam model, for problems given by a beam.
    pub beam: Option<BeamModel>,
    /// Newton's laws, influence coefficients and implied energies, for element networks.
    pub network: Option<super::elements::Network>,
}

/// The linear system of a problem given by energies, matrices, a beam or elements; an
/// error for a model given by files (numeric only) or a derivation that fails.
pub fn linear_system(problem: &Problem) -> Result<LinearSystem, Error> {
    match &problem.system {
        System::MatrixFiles(m) => Err(Error::NumericOnly { at: m.loc.clone() }),
        System::Energies(e) => {
            let d = lagrange::derive(problem, e)?;
            Ok(LinearSystem {
                linear: d.linear.clone(),
                derivation: Some(d),
                flexibility: None,
                beam: None,
                network: None,
            })
        }
        System::Elements(el) => {
            let (d, network) = super::elements::derive(problem, el)?;
            Ok(LinearSystem {
                linear: d.linear.clone(),
                derivation: Some(d),
                flexibility: None,
                beam: None,
                network: Some(network),
            })
        }
        System::Matrices(m) => {
            let n = m.mass.value.rows();
            let (stiffness, flexibility) =
                match m.stiffness_kind {
                    StiffnessKind::Stiffness => (m.stiffness.value.clone(), None),
                    StiffnessKind::Flexibility => {
                        let inv = m.stiffness.value.inverse().ok_or_else(|| {
                            Error::SingularFlexibility {
                                at: m.stiffness.loc.clone(),
                            }
                        })?;
                        (inv, Some(m.stiffness.value.clone()))
                    }
                };
            let damping = m
                .damping
                .as_ref()
                .map_or_else(|| Matrix::zeros(n, n), |d| d.value.clone());
            let forces = m
                .forces
                .iter()
                .map(|f| f.as_ref().map_or_else(RatFunc::zero, |e| e.value.clone()))
                .collect();
            Ok(LinearSystem {
                linear: Linear {
                    mass: m.mass.value.clone(),
                    damping,
                    stiffness,
                    forces,
                },
                derivation: None,
                flexibility,
                beam: None,
                network: None,
            })
        }
        System::Beam(spec) => {
            let model = beam::build(problem, spec)?;
            let n = model.mass.rows();
            let stiffness =
                model
                    .flexibility
                    .inverse()
                    .ok_or_else(|| Error::SingularBeamFlexibility {
                        at: spec.loc.clone(),
                    })?;
            Ok(LinearSystem {
                linear: Linear {
                    mass: model.mass.clone(),
                    damping: Matrix::zeros(n, n),
                    stiffness,
                    forces: (0..n)
                        .map(|i| {
                            spec.forces
                                .get(i)
                                .and_then(|f| f.as_ref())
                                .map_or_else(RatFunc::zero, |e| e.value.clone())
                        })
                        .collect(),
                },
                derivation: None,
                flexibility: Some(model.flexibility.clone()),
                beam: Some(model),
                network: None,
            })
        }
    }
}
