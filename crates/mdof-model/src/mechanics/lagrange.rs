//! Lagrange's equation for every coordinate, term by term and exactly, the static
//! equilibrium, and the linearisation about it: M = d2T/dq'dq', C = d2D/dq'dq',
//! K = d2U/dqdq at the equilibrium, cross-checked against the linear part of the full
//! non-linear equations.

use super::error::Error;
use mdof_algebra::calculus::{self, partial, substitute, time_derivative, TimeDependence};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{print, RatFunc, Var};
use mdof_input::schema::{Coordinate, Energies, Loc, Problem};
use std::borrow::Cow;
use std::collections::HashMap;

/// The worked terms of Lagrange's equation for one coordinate.
#[derive(Clone, Debug)]
pub struct LagrangeTerms {
    /// dT/dq'
    pub momentum: RatFunc,
    /// d/dt (dT/dq')
    pub momentum_rate: RatFunc,
    /// dT/dq
    pub kinetic_gradient: RatFunc,
    /// dU/dq
    pub potential_gradient: RatFunc,
    /// dD/dq'
    pub dissipation_gradient: RatFunc,
    /// Q
    pub force: RatFunc,
    /// The left-hand side d/dt(dT/dq') - dT/dq + dU/dq + dD/dq'.
    pub lhs: RatFunc,
}

/// Where the static equilibrium came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EquilibriumSource {
    /// q = 0 satisfies dU/dq = 0.
    Origin,
    /// Solved from dU/dq = 0.
    Solved,
    /// Given in the `[equilibrium]` section and verified.
    Given,
}

/// The linearised equations M x'' + C x' + K x = f about the equilibrium.
#[derive(Clone, Debug)]
pub struct Linear {
    /// M.
    pub mass: Matrix,
    /// C (zero without a dissipation function).
    pub damping: Matrix,
    /// K.
    pub stiffness: Matrix,
    /// f: the generalised forces, in the coordinates.
    pub forces: Vec<RatFunc>,
}

/// Lagrange's equation applied to the energies: each coordinate's terms, the equilibrium and the linear system about it.
#[derive(Clone, Debug)]
pub struct Derivation {
    /// Each coordinate's terms of Lagrange's equation, in order.
    pub terms: Vec<LagrangeTerms>,
    /// The static equilibrium q0, in the order of the coordinates.
    pub equilibrium: Vec<RatFunc>,
    /// Where the equilibrium came from.
    pub equilibrium_source: EquilibriumSource,
    /// Whether T, U or D are other than quadratic in q and q' (so linearisation changed them).
    pub nonlinear: bool,
    /// For non-quadratic energies: their second-order Taylor polynomials about the
    /// equilibrium (T2, U2, D2), whose Hessians are M, K and C.
    pub quadratic: Option<[RatFunc; 3]>,
    /// The linearised equations about the equilibrium.
    pub(crate) linear: Linear,
}

/// What varies in time: the coordinates, and the base motions.
pub(crate) struct Motion<'a> {
    /// The generalised coordinates.
    pub(crate) coordinates: &'a [Coordinate],
    /// Base motions (a parameter, its velocity, its acceleration): known functions of time.
    pub(crate) moving: &'a [(Var, Var, Var)],
}

impl TimeDependence for Motion<'_> {
    fn derivative_of(&self, v: Var) -> Option<Var> {
        let moved = self.moving.iter().map(|m| (m.0, m.1, m.2));
        let coordinates = self
            .coordinates
            .iter()
            .map(|c| (c.var, c.velocity, c.acceleration));
        coordinates.chain(moved).find_map(|(x, x1, x2)| {
            if x == v {
                Some(x1)
            } else if x1 == v {
                Some(x2)
            } else {
                None
            }
        })
    }
    fn is_time(&self, v: Var) -> bool {
        v.symbol_name().is_some_and(|n| &*n == "t")
    }
}

/// Lagrange's equation for each coordinate of the energies, the static equilibrium, and the linear system about it (cross-checked against the full non-linear equations).
pub(crate) fn derive(problem: &Problem, energies: &Energies) -> Result<Derivation, Error> {
    let coords = &problem.coordinates;
    let moving = problem.base_motion();
    let motion = Motion {
        coordinates: coords,
        moving: &moving,
    };
    // base motions are zero at the equilibrium and in the linearisation
    let still: HashMap<Var, RatFunc> = moving
        .iter()
        .flat_map(|m| [m.0, m.1, m.2])
        .map(|v| (v, RatFunc::zero()))
        .collect();
    let forms = Forms::of(energies);
    let terms = lagrange_terms(energies, &forms, &motion);
    let gradient: Vec<RatFunc> = terms
        .iter()
        .map(|t| substitute(&t.potential_gradient, &still))
        .collect();
    let (equilibrium, source) = equilibrium(problem, &gradient)?;
    let point = Point::at(coords, &equilibrium, &still);
    let linear = point.linear(&forms, &terms, energies, &moving)?;
    point.cross_check(&terms, &linear, forms.kinetic_loc)?;
    let nonlinear = forms.all().iter().any(|f| !is_quadratic(f, coords));
    let quadratic = if nonlinear {
        Some(quadratic_forms(coords, &equilibrium, &forms)?)
    } else {
        None
    };
    Ok(Derivation {
        terms,
        equilibrium,
        equilibrium_source: source,
        nonlinear,
        quadratic,
        linear,
    })
}

/// T, U and D (zero without a dissipation function), each with where it is written.
struct Forms<'a> {
    kinetic: &'a RatFunc,
    potential: &'a RatFunc,
    dissipation: Cow<'a, RatFunc>,
    kinetic_loc: &'a Loc,
    potential_loc: &'a Loc,
    /// Where D is written, else where T is.
    dissipation_loc: &'a Loc,
}

impl<'a> Forms<'a> {
    fn of(energies: &'a Energies) -> Forms<'a> {
        let kinetic_loc = &energies.kinetic.loc;
        Forms {
            kinetic: &energies.kinetic.value,
            potential: &energies.potential.value,
            dissipation: energies
                .dissipation
                .as_ref()
                .map_or(Cow::Owned(RatFunc::zero()), |e| Cow::Borrowed(&e.value)),
            kinetic_loc,
            potential_loc: &energies.potential.loc,
            dissipation_loc: energies
                .dissipation
                .as_ref()
                .map_or(kinetic_loc, |e| &e.loc),
        }
    }

    /// T, U and D.
    fn all(&self) -> [&RatFunc; 3] {
        [self.kinetic, self.potential, &self.dissipation]
    }
}

/// Each coordinate's terms of Lagrange's equation, d/dt(dT/dq') - dT/dq + dU/dq + dD/dq' = Q.
fn lagrange_terms(energies: &Energies, forms: &Forms, motion: &Motion) -> Vec<LagrangeTerms> {
    let (t, u, d) = (forms.kinetic, forms.potential, &*forms.dissipation);
    motion
        .coordinates
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let momentum = partial(t, c.velocity);
            let momentum_rate = time_derivative(&momentum, motion);
            let kinetic_gradient = partial(t, c.var);
            let potential_gradient = partial(u, c.var);
            let dissipation_gradient = partial(d, c.velocity);
            let force = energies.forces[i]
                .as_ref()
                .map_or_else(RatFunc::zero, |f| f.value.clone());
            let lhs = momentum_rate
                .sub(&kinetic_gradient)
                .add(&potential_gradient)
                .add(&dissipation_gradient);
            LagrangeTerms {
                momentum,
                momentum_rate,
                kinetic_gradient,
                potential_gradient,
                dissipation_gradient,
                force,
                lhs,
            }
        })
        .collect()
}

fn undefined(what: &str, at: &Loc) -> Error {
    Error::UndefinedAtEquilibrium {
        what: what.to_string(),
        at: at.clone(),
    }
}

/// The point of linearisation: q = q0, q' = 0, q'' = 0, every base motion zero.
struct Point<'a> {
    coords: &'a [Coordinate],
    at: HashMap<Var, RatFunc>,
}

impl<'a> Point<'a> {
    fn at(
        coords: &'a [Coordinate],
        equilibrium: &[RatFunc],
        still: &HashMap<Var, RatFunc>,
    ) -> Point<'a> {
        let mut at: HashMap<Var, RatFunc> = HashMap::new();
        for (c, q0) in coords.iter().zip(equilibrium) {
            at.insert(c.var, q0.clone());
            at.insert(c.velocity, RatFunc::zero());
            at.insert(c.acceleration, RatFunc::zero());
        }
        at.extend(still.clone());
        Point { coords, at }
    }

    /// f at the point; an energy with a velocity or a coordinate in a denominator may be
    /// undefined there.
    fn value(&self, f: &RatFunc, what: &str, loc: &Loc) -> Result<RatFunc, Error> {
        calculus::try_substitute(f, &self.at).ok_or_else(|| undefined(what, loc))
    }

    /// The Hessian of f in the velocities (or the coordinates) at the point.
    fn hessian(
        &self,
        f: &RatFunc,
        by_velocity: bool,
        what: &str,
        loc: &Loc,
    ) -> Result<Matrix, Error> {
        let var = |c: &Coordinate| if by_velocity { c.velocity } else { c.var };
        let first: Vec<RatFunc> = self.coords.iter().map(|c| partial(f, var(c))).collect();
        let mut rows = Vec::with_capacity(self.coords.len());
        for d in &first {
            let row: Result<Vec<RatFunc>, Error> = self
                .coords
                .iter()
                .map(|c| self.value(&partial(d, var(c)), what, loc))
                .collect();
            rows.push(row?);
        }
        Ok(Matrix::from_rows(rows))
    }

    /// M, K and C as the Hessians of T, U and D, and the forces: Q at the point, moved by
    /// a base motion h's linear terms k h + c h' (+ m h'').
    fn linear(
        &self,
        forms: &Forms,
        terms: &[LagrangeTerms],
        energies: &Energies,
        moving: &[(Var, Var, Var)],
    ) -> Result<Linear, Error> {
        let mass = self.hessian(forms.kinetic, true, "kinetic energy", forms.kinetic_loc)?;
        let stiffness = self.hessian(
            forms.potential,
            false,
            "potential energy",
            forms.potential_loc,
        )?;
        let damping = self.hessian(
            &forms.dissipation,
            true,
            "dissipation function",
            forms.dissipation_loc,
        )?;
        let mut forces: Vec<RatFunc> = Vec::with_capacity(terms.len());
        for (i, x) in terms.iter().enumerate() {
            let loc = energies.forces[i]
                .as_ref()
                .map_or(forms.kinetic_loc, |f| &f.loc);
            let mut f = self.value(&x.force, "generalised force", loc)?;
            for v in moving.iter().flat_map(|m| [m.0, m.1, m.2]) {
                // the base motion's linear terms: on the left (an energy in h) move to the
                // right; in Q (an element network's ground, k h + c h') stay there
                let rate =
                    self.value(&partial(&x.lhs, v), "equation of motion", forms.kinetic_loc)?;
                let given = self.value(&partial(&x.force, v), "generalised force", loc)?;
                f = f.add(&given.sub(&rate).mul(&RatFunc::var(v)));
            }
            forces.push(f);
        }
        Ok(Linear {
            mass,
            damping,
            stiffness,
            forces,
        })
    }

    /// The linear part of each full equation gives the same matrices.
    fn cross_check(
        &self,
        terms: &[LagrangeTerms],
        linear: &Linear,
        kinetic_loc: &Loc,
    ) -> Result<(), Error> {
        let coords = self.coords;
        for (i, term) in terms.iter().enumerate() {
            for (j, c) in coords.iter().enumerate() {
                let checks = [
                    (c.acceleration, linear.mass.get(i, j), "mass"),
                    (c.velocity, linear.damping.get(i, j), "damping"),
                    (c.var, linear.stiffness.get(i, j), "stiffness"),
                ];
                for (v, expected, what) in checks {
                    let got =
                        self.value(&partial(&term.lhs, v), "equation of motion", kinetic_loc)?;
                    if &got != expected {
                        return Err(Error::NotQuadratic {
                            detail: format!(
                                "the {what} term of the equation for {} does not follow from a quadratic form: \
                                 the linearised equation gives {} where d2/d{}d{} gives {}",
                                c.name,
                                print::text(&got),
                                coords[i].name,
                                c.name,
                                print::text(expected)
                            ),
                            at: kinetic_loc.clone(),
                        });
                    }
                }
            }
        }
        Ok(())
    }
}

/// The second-order Taylor polynomials of T, U and D about the equilibrium (q = q0, q' = 0).
fn quadratic_forms(
    coords: &[Coordinate],
    equilibrium: &[RatFunc],
    forms: &Forms,
) -> Result<[RatFunc; 3], Error> {
    let point: Vec<(Var, RatFunc)> = coords
        .iter()
        .zip(equilibrium)
        .flat_map(|(c, q0)| [(c.var, q0.clone()), (c.velocity, RatFunc::zero())])
        .collect();
    let expand = |f: &RatFunc, what: &str, loc: &Loc| {
        calculus::taylor2(f, &point).ok_or_else(|| undefined(what, loc))
    };
    Ok([
        expand(forms.kinetic, "kinetic energy", forms.kinetic_loc)?,
        expand(forms.potential, "potential energy", forms.potential_loc)?,
        expand(
            &forms.dissipation,
            "dissipation function",
            forms.dissipation_loc,
        )?,
    ])
}

/// Whether f is a polynomial of degree <= 2 in the coordinates and velocities, free of kernels.
fn is_quadratic(f: &RatFunc, coords: &[Coordinate]) -> bool {
    if !f.den().is_one() {
        return false;
    }
    let moving: Vec<Var> = coords.iter().flat_map(|c| [c.var, c.velocity]).collect();
    f.num().terms().iter().all(|(m, _)| {
        let deg: u32 = m
            .pairs()
            .iter()
            .filter(|p| moving.contains(&p.0))
            .map(|p| p.1)
            .sum();
        let kernel_moves = m.pairs().iter().any(|p| {
            p.0.as_kernel()
                .is_some_and(|k| moving.iter().any(|&v| k.arg.depends_on(v)))
        });
        deg <= 2 && !kernel_moves
    })
}

fn equilibrium(
    problem: &Problem,
    gradient: &[RatFunc],
) -> Result<(Vec<RatFunc>, EquilibriumSource), Error> {
    let coords = &problem.coordinates;
    let n = coords.len();
    let residual_at = |q0: &[RatFunc]| -> Option<Vec<RatFunc>> {
        let at: HashMap<Var, RatFunc> = coords
            .iter()
            .map(|c| c.var)
            .zip(q0.iter().cloned())
            .collect();
        gradient
            .iter()
            .map(|g| calculus::try_substitute(g, &at))
            .collect()
    };
    if !problem.equilibrium.is_empty() {
        let mut q0 = vec![RatFunc::zero(); n];
        for (i, e) in &problem.equilibrium {
            q0[*i] = e.value.clone();
        }
        let residual = residual_at(&q0);
        let bad = match &residual {
            None => Some(0),
            Some(r) => r.iter().position(|x| !x.is_zero()),
        };
        if let Some(i) = bad {
            let (_, e) = &problem.equilibrium[0];
            let detail = residual
                .map(|r| {
                    format!(
                        "dU/d{} = {} there, not 0",
                        coords[i].name,
                        print::text(&r[i])
                    )
                })
                .unwrap_or_else(|| "the potential energy is undefined there".into());
            return Err(Error::NotEquilibrium {
                detail,
                at: e.loc.clone(),
            });
        }
        return Ok((q0, EquilibriumSource::Given));
    }
    let origin = vec![RatFunc::zero(); n];
    if residual_at(&origin).is_some_and(|r| r.iter().all(RatFunc::is_zero)) {
        return Ok((origin, EquilibriumSource::Origin));
    }
    if let Some(q0) = solve_affine(problem, gradient) {
        if residual_at(&q0).is_some_and(|r| r.iter().all(RatFunc::is_zero)) {
            return Ok((q0, EquilibriumSource::Solved));
        }
    }
    let energies_loc = match &problem.system {
        mdof_input::schema::System::Energies(e) => e.potential.loc.clone(),
        mdof_input::schema::System::Matrices(m) => m.stiffness.loc.clone(),
        mdof_input::schema::System::Beam(b) => b.loc.clone(),
        mdof_input::schema::System::Elements(e) => e.loc.clone(),
        mdof_input::schema::System::MatrixFiles(m) => m.loc.clone(),
    };
    let r = residual_at(&origin).unwrap_or_default();
    let detail = r
        .iter()
        .zip(coords)
        .find(|(x, _)| !x.is_zero())
        .map(|(x, c)| format!(" (at q = 0, dU/d{} = {})", c.name, print::text(x)))
        .unwrap_or_default();
    Err(Error::NoEquilibrium {
        detail,
        at: energies_loc,
    })
}

/// Coordinates that appear inside functions (angles) are set to 0; the gradient must
/// then be affine in the others, which are solved for exactly.
fn solve_affine(problem: &Problem, gradient: &[RatFunc]) -> Option<Vec<RatFunc>> {
    let coords = &problem.coordinates;
    let n = coords.len();
    let in_kernel = |v: Var| {
        gradient.iter().any(|g| {
            g.vars()
                .iter()
                .any(|k| k.as_kernel().is_some_and(|k| k.arg.depends_on(v)))
        })
    };
    let angles: Vec<usize> = (0..n).filter(|&i| in_kernel(coords[i].var)).collect();
    let at: HashMap<Var, RatFunc> = angles
        .iter()
        .map(|&i| (coords[i].var, RatFunc::zero()))
        .collect();
    let g: Vec<RatFunc> = gradient
        .iter()
        .map(|x| calculus::try_substitute(x, &at))
        .collect::<Option<_>>()?;
    let free: Vec<usize> = (0..n).filter(|i| !angles.contains(i)).collect();
    // g = A q + b in the free coordinates
    let rows: Vec<usize> = (0..n).filter(|&i| !g[i].is_zero()).collect();
    if rows.len() != free.len() {
        return None;
    }
    let zero_free: HashMap<Var, RatFunc> = free
        .iter()
        .map(|&i| (coords[i].var, RatFunc::zero()))
        .collect();
    let a = Matrix::from_fn(rows.len(), free.len(), |r, c| {
        partial(&g[rows[r]], coords[free[c]].var)
    });
    if a.to_rows()
        .iter()
        .flatten()
        .any(|x| free.iter().any(|&i| x.depends_on(coords[i].var)))
    {
        return None;
    }
    let b: Vec<RatFunc> = rows
        .iter()
        .map(|&r| substitute(&g[r], &zero_free).neg())
        .collect();
    let inv = a.inverse()?;
    let sol = inv.mul_vec(&b);
    let mut q0 = vec![RatFunc::zero(); n];
    for (k, &i) in free.iter().enumerate() {
        q0[i] = sol[k].clone();
    }
    Some(q0)
}
