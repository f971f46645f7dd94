//! The forced response of a lumped model: the request (a `[response]` section, or the
//! harmonic forces of `[forces]`) and the setup the response stage needs from the modes.

use crate::damping::Damping;
use crate::lumped::Values;
use crate::modes::Mode;
use crate::{fail, mass_loc, Error, Kind};
use mdof_algebra::{RatFunc, Var};
use mdof_input::schema::{Loc, Problem, System};
use mdof_model::mechanics::system::LinearSystem;
use mdof_model::modal::eigen::ModalSolution;

/// Stage: the forced response, for a `[response]` section or harmonic forces.
pub(crate) fn response_stage(
    problem: &Problem,
    system: &LinearSystem,
    values: &Values,
    modes: &[Mode],
    solution: Option<&ModalSolution>,
    damping: Option<&Damping>,
) -> Result<Option<mdof_model::response::Response>, Error> {
    use mdof_model::response::{self, Request};
    let lin = &system.linear;
    let request = match &problem.response {
        Some(spec) => Request::from_spec(spec),
        None => {
            let names: Vec<String> = problem.coordinates.iter().map(|c| c.name.clone()).collect();
            let locs = force_locs(problem);
            match Request::from_forces(&lin.forces, &names, &locs) {
                Some(r) => r,
                None => return Ok(None),
            }
        }
    };
    let at = request
        .inputs
        .first()
        .map_or_else(|| mass_loc(problem), |i| i.loc.clone());
    let value = |v: Var| values.get(v);
    let all = |f: fn(&Mode) -> Option<&Vec<RatFunc>>| -> Option<Vec<Vec<RatFunc>>> {
        modes
            .iter()
            .map(|m| f(m).cloned())
            .collect::<Option<Vec<_>>>()
            .filter(|s| !s.is_empty())
    };
    let setup = response::Setup {
        linear: lin,
        exact_values: &values.exact,
        value: &value,
        solution,
        shapes: all(|m| m.shape.symbolic.as_ref()),
        shapes_at_values: all(|m| m.shape.at_values.as_ref()),
        proportional: damping.and_then(|d| d.proportional),
    };
    response::solve(&setup, request)
        .map(Some)
        .map_err(|error| fail(problem, Kind::Numeric { error, at }))
}

/// Where each coordinate's force is written: its `[forces]` entry, the first element force
/// acting on it, else the coordinate (a beam has no forces).
fn force_locs(problem: &Problem) -> Vec<Loc> {
    let given = problem.forces();
    problem
        .coordinates
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let written = match &problem.system {
                System::Elements(el) => el
                    .forces
                    .iter()
                    .find(|l| l.at.coefficients.get(i).is_some_and(|a| !a.is_zero()))
                    .map(|l| l.force.loc.clone()),
                _ => given.get(i).and_then(|f| f.as_ref()).map(|f| f.loc.clone()),
            };
            written.unwrap_or_else(|| c.loc.clone())
        })
        .collect()
}
