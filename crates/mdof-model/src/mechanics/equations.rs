//! The equations of motion of a linear system, one per coordinate:
//! `sum_j M_ij x_j'' + C_ij x_j' + K_ij x_j = f_i`; and every expression in the
//! coordinates (a Lagrange step, a non-linear equation) in the lecturer's order: the
//! inertia terms, then the damping (velocity) terms, then the stiffness terms, the
//! coordinates in order within each, each coordinate's terms collected
//! (`m*y'' + (k1 + k2)*y + (b*k2 - a*k1)*theta`). The report and the checker both write
//! equations through this module.

use super::lagrange::Linear;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::print::{collect, combination, Printer, Style};
use mdof_algebra::trig::contract;
use mdof_algebra::{Monomial, Poly, RatFunc, Var};

/// Variables with their exponents.
type Powers = Vec<(Var, u32)>;

/// One equation: coefficients of named symbols (`x1''`, `x1'`, `x1`) and the right-hand side.
#[derive(Clone, Debug)]
pub struct LinearEquation {
    /// Each coefficient and the symbol it multiplies, accelerations first.
    pub terms: Vec<(RatFunc, String)>,
    /// The force f_i.
    pub rhs: RatFunc,
}

impl LinearEquation {
    /// In the problem-file syntax: `m1*x1'' + (k1 + k2)*x1 - k2*x2 = f1`.
    pub fn text(&self) -> String {
        let printer = Printer::new(Style::Text);
        format!(
            "{} = {}",
            combination(&printer, &self.terms),
            mdof_algebra::print::text(&self.rhs)
        )
    }
}

/// The equation of motion of each coordinate (`coordinates` names them), row i of
/// M x'' + C x' + K x = f.
pub fn equations_of_motion(linear: &Linear, coordinates: &[String]) -> Vec<LinearEquation> {
    let matrices = [&linear.mass, &linear.damping, &linear.stiffness];
    (0..coordinates.len())
        .map(|i| equation_of_motion(matrices, &linear.forces[i], coordinates, i))
        .collect()
}

/// Row i of M x'' + C x' + K x = f (`matrices` M, C and K): its terms in the lecturer's
/// order, zeros left out when printed.
pub fn equation_of_motion(
    matrices: [&Matrix; 3],
    force: &RatFunc,
    coordinates: &[String],
    i: usize,
) -> LinearEquation {
    let mut terms = Vec::new();
    for (matrix, suffix) in matrices.into_iter().zip(["''", "'", ""]) {
        for (j, c) in coordinates.iter().enumerate() {
            terms.push((matrix.get(i, j).clone(), format!("{c}{suffix}")));
        }
    }
    LinearEquation {
        terms,
        rhs: force.clone(),
    }
}

/// The lecturer's order of the variables of an equation of motion: every coordinate's
/// acceleration, then every velocity, then every displacement.
pub fn motion_order(coordinates: &[String]) -> Vec<Var> {
    ["''", "'", ""]
        .iter()
        .flat_map(|suffix| {
            coordinates
                .iter()
                .map(move |c| Var::symbol(&format!("{c}{suffix}")))
        })
        .collect()
}

/// A term as written: its coefficient, then its factors side by side (the coordinates'
/// powers, the sines and cosines, then the rates: `g*m*r*sin(theta)`,
/// `L1*L2*m2*cos(theta1 - theta2)*theta2''`); no factors for a term free of the
/// coordinates (`-L0*k`).
#[derive(Clone, Debug, PartialEq)]
pub struct WrittenTerm {
    /// The coefficient, free of the coordinates and their rates.
    pub coefficient: RatFunc,
    /// The factors, each a product printed as one.
    pub factors: Vec<RatFunc>,
}

/// `f`, an expression in the coordinates and their rates, as a lecturer writes it (see
/// the module): products of sines and cosines of two angles contracted
/// (`cos(theta1 - theta2)`). One term, `f` itself, where a denominator holds a coordinate.
pub fn written(f: &RatFunc, coordinates: &[String]) -> Vec<WrittenTerm> {
    let order = motion_order(coordinates);
    let Some(collected) = collect(f, &order) else {
        return vec![WrittenTerm {
            coefficient: contract(f),
            factors: Vec::new(),
        }];
    };
    let displacements = &order[2 * coordinates.len()..];
    let mut out = Vec::new();
    for t in collected {
        let c = contract(&t.coefficient);
        let (at, rates): (Powers, Powers) = t
            .power
            .pairs()
            .iter()
            .partition(|(v, _)| displacements.contains(v));
        let product = |pairs: Vec<(Var, u32)>| {
            let m = Monomial::from_pairs(pairs);
            (!m.is_one())
                .then(|| RatFunc::new(Poly::term(m, mdof_algebra::poly::q_int(1)), Poly::one()))
        };
        let (at, rates) = (product(at), product(rates));
        let parts: Vec<RatFunc> = if t.power.is_one() && c.den().is_one() {
            c.num()
                .terms()
                .iter()
                .map(|(m, q)| RatFunc::new(Poly::term(m.clone(), q.clone()), Poly::one()))
                .collect()
        } else {
            vec![c]
        };
        for c in parts {
            let (c, kernels) = kernels_apart(&c);
            let factors = [at.clone(), kernels, rates.clone()]
                .into_iter()
                .flatten()
                .collect();
            out.push(WrittenTerm {
                coefficient: c,
                factors,
            });
        }
    }
    out
}

/// A coefficient whose numerator is one term with sines, cosines or other functions in
/// it: the rest, and the functions' product. Otherwise the coefficient as it is.
fn kernels_apart(c: &RatFunc) -> (RatFunc, Option<RatFunc>) {
    if !c.num().is_monomial() {
        return (c.clone(), None);
    }
    let (m, q) = &c.num().terms()[0];
    let (kernels, rest): (Powers, Powers) = m
        .pairs()
        .iter()
        .partition(|(v, _)| v.is_kernel() && !v.is_numeric());
    if kernels.is_empty() {
        return (c.clone(), None);
    }
    let one = mdof_algebra::poly::q_int(1);
    (
        RatFunc::new(
            Poly::term(Monomial::from_pairs(rest), q.clone()),
            c.den().clone(),
        ),
        Some(RatFunc::new(
            Poly::term(Monomial::from_pairs(kernels), one),
            Poly::one(),
        )),
    )
}

/// The equation `lhs = rhs` as a lecturer writes it: on the left the terms in the
/// coordinates, in the lecturer's order; on the right the forces, with every term of the
/// left free of the coordinates (a moving ground's `h1*k1`, a constant) taken across.
pub fn written_equation(
    lhs: &RatFunc,
    rhs: &RatFunc,
    coordinates: &[String],
) -> (Vec<WrittenTerm>, Vec<WrittenTerm>) {
    let order = motion_order(coordinates);
    let moves = |f: &RatFunc| order.iter().any(|v| f.depends_on(*v));
    let (left, across): (Vec<WrittenTerm>, Vec<WrittenTerm>) = written(lhs, coordinates)
        .into_iter()
        .partition(|t| moves(&t.coefficient) || t.factors.iter().any(&moves));
    let right = across.iter().fold(rhs.clone(), |r, t| r.sub(&t.value()));
    (left, written(&right, coordinates))
}

impl WrittenTerm {
    /// The term's value: its coefficient times its factors.
    pub fn value(&self) -> RatFunc {
        self.factors
            .iter()
            .fold(self.coefficient.clone(), |p, x| p.mul(x))
    }
}

/// Written terms in the problem-file syntax.
fn terms_text(terms: Vec<WrittenTerm>) -> String {
    let printer = Printer::new(Style::Text);
    let terms: Vec<(RatFunc, String)> = terms
        .into_iter()
        .map(|t| {
            let factors: Vec<String> = t.factors.iter().map(|x| printer.ratfunc(x)).collect();
            (t.coefficient, factors.join("*"))
        })
        .collect();
    combination(&printer, &terms)
}

/// [`written`] in the problem-file syntax: `m*y'' + (k1 + k2)*y + (b*k2 - a*k1)*theta`.
pub fn written_text(f: &RatFunc, coordinates: &[String]) -> String {
    terms_text(written(f, coordinates))
}

/// [`written_equation`] in the problem-file syntax: `m*y'' + k*y = k*h`.
pub fn written_equation_text(lhs: &RatFunc, rhs: &RatFunc, coordinates: &[String]) -> String {
    let (left, right) = written_equation(lhs, rhs, coordinates);
    format!("{} = {}", terms_text(left), terms_text(right))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(n: &[&str]) -> Vec<String> {
        n.iter().map(|s| s.to_string()).collect()
    }

    fn ex(s: &str) -> RatFunc {
        s.parse().expect("parses")
    }

    #[test]
    fn a_bounce_pitch_equation_is_written_as_a_lecturer_writes_it() {
        let q = names(&["y", "theta"]);
        assert_eq!(
            written_text(&ex("-a*k1*theta + b*k2*theta + k1*y + k2*y + m*y''"), &q),
            "m*y'' + (k1 + k2)*y + (b*k2 - a*k1)*theta"
        );
        assert_eq!(
            written_text(
                &ex("-c1*l1*theta' + c1*y' + c2*l2*theta' + c2*y' - k1*l1*theta + k1*y + k2*l2*theta + k2*y + m*y''"),
                &q
            ),
            "m*y'' + (c1 + c2)*y' + (c2*l2 - c1*l1)*theta' + (k1 + k2)*y + (k2*l2 - k1*l1)*theta"
        );
    }

    #[test]
    fn forces_go_to_the_right() {
        let q = names(&["y", "theta"]);
        assert_eq!(
            written_equation_text(
                &ex("m*y'' + k1*y - a*k1*theta - h1*k1 - c1*h1'"),
                &ex("F"),
                &q
            ),
            "m*y'' + k1*y - a*k1*theta = F + c1*h1' + h1*k1"
        );
        let q = names(&["r", "theta"]);
        assert_eq!(
            written_equation_text(&ex("m*r'' + k*r - L0*k - g*m*cos(theta)"), &ex("0"), &q),
            "m*r'' + k*r - g*m*cos(theta) = L0*k"
        );
    }

    #[test]
    fn a_non_linear_equation_keeps_its_functions_beside_their_terms() {
        let q = names(&["r", "theta"]);
        assert_eq!(
            written_text(
                &ex("-L0*k - g*m*cos(theta) + k*r - m*r*theta'^2 + m*r''"),
                &q
            ),
            "m*r'' - m*r*theta'^2 + k*r - L0*k - g*m*cos(theta)"
        );
        assert_eq!(
            written_text(
                &ex("g*m*r*sin(theta) + m*r^2*theta'' + 2*m*r*r'*theta'"),
                &q
            ),
            "m*r^2*theta'' + 2*m*r*r'*theta' + g*m*r*sin(theta)"
        );
        let q = names(&["theta1", "theta2"]);
        assert_eq!(
            written_text(
                &ex("L1*L2*m2*(cos(theta1)*cos(theta2) + sin(theta1)*sin(theta2))*theta2'' + L1^2*(m1 + m2)*theta1''"),
                &q
            ),
            "L1^2*(m1 + m2)*theta1'' + L1*L2*m2*cos(theta1 - theta2)*theta2''"
        );
    }
}
