//! The energies an element network implies, element by element: T = sum 1/2 m (r q')^2,
//! U = sum 1/2 k delta^2, D = sum 1/2 c delta'^2 with delta the elongation (to less from),
//! and the generalised forces Q_i of the applied forces and of the moving grounds. They
//! feed Lagrange's equation unchanged (`lagrange::derive`); the terms of U and D in a
//! moving ground h are known functions of time and go to the right-hand side as
//! `k h + c h'`, so the equilibrium stays at q = 0.

use super::error::Error;
use mdof_algebra::calculus::substitute;
use mdof_algebra::print::{self, linear_combination, signed_coefficient, Printer, Style};
use mdof_algebra::{RatFunc, Var};
use mdof_input::elements::{Connector, ConnectorKind, Elements, End, InertiaKind};
use mdof_input::schema::{Energies, Expression, Loc, Problem};

/// A linear combination of named displacements (coordinates and moving grounds), in the
/// order it is written: `x2 - x1`, `y - l1*theta`, `theta3 - n*theta2`.
#[derive(Clone, Debug, PartialEq)]
pub struct Combo(pub Vec<(RatFunc, String)>);

impl Combo {
    /// In the problem-file syntax.
    pub(crate) fn text(&self) -> String {
        linear_combination(&Printer::new(Style::Text), &self.0)
    }

    /// One name with coefficient 1 (`x1`): written without parentheses in a product.
    pub fn is_single(&self) -> bool {
        self.0.len() == 1 && self.0[0].0.is_one()
    }

    /// The combination as an exact expression in its names.
    pub(crate) fn value(&self) -> RatFunc {
        self.0.iter().fold(RatFunc::zero(), |s, (c, n)| {
            s.add(&c.mul(&RatFunc::var(Var::symbol(n))))
        })
    }

    /// The time derivative: every name primed.
    pub(crate) fn rate(&self) -> Combo {
        Combo(
            self.0
                .iter()
                .map(|(c, n)| (c.clone(), format!("{n}'")))
                .collect(),
        )
    }

    /// The combination negated.
    pub(crate) fn neg(&self) -> Combo {
        Combo(self.0.iter().map(|(c, n)| (c.neg(), n.clone())).collect())
    }

    /// Whether the first term is negative (the combination reads better negated).
    pub(crate) fn leads_negative(&self) -> bool {
        self.0
            .first()
            .is_some_and(|(c, _)| signed_coefficient(&Printer::new(Style::Text), c).0)
    }

    /// Without the names of moving grounds.
    pub(crate) fn without(&self, names: &[String]) -> Combo {
        Combo(
            self.0
                .iter()
                .filter(|(_, n)| !names.contains(n))
                .cloned()
                .collect(),
        )
    }

    fn push(&mut self, c: RatFunc, name: &str) {
        match self.0.iter_mut().find(|(_, n)| n == name) {
            Some(t) => t.0 = t.0.add(&c),
            None => self.0.push((c, name.to_string())),
        }
        self.0.retain(|(c, _)| !c.is_zero());
    }
}

/// `c*name` or `c*(a + b)`, in the problem-file syntax, with `c`'s sign in front.
pub(crate) fn product_text(c: &RatFunc, of: &str, single: bool) -> String {
    let (negative, coeff) = signed_coefficient(&Printer::new(Style::Text), c);
    let body = match (coeff, single) {
        (None, _) => of.to_string(),
        (Some(k), true) => format!("{k}*{of}"),
        (Some(k), false) => format!("{k}*({of})"),
    };
    if negative {
        format!("-{body}")
    } else {
        body
    }
}

/// The displacement of an end, as a combination of names.
fn end_combo(end: &End, names: &[String]) -> Combo {
    match end {
        End::Ground => Combo(Vec::new()),
        End::Base { name, .. } => Combo(vec![(RatFunc::one(), name.clone())]),
        End::Point(p) => Combo(
            names
                .iter()
                .zip(&p.coefficients)
                .filter(|(_, c)| !c.is_zero())
                .map(|(n, c)| (c.clone(), n.clone()))
                .collect(),
        ),
    }
}

/// The elongation of a connector: the displacement of `to` less that of `from`.
pub(crate) fn elongation(c: &Connector, names: &[String]) -> Combo {
    let mut out = end_combo(&c.to, names);
    for (k, n) in end_combo(&c.from, names).0 {
        out.push(k.neg(), &n);
    }
    out
}

/// One term of an implied energy, as written: `1/2*k2*(x2 - x1)^2`.
#[derive(Clone, Debug)]
pub struct EnergyTerm {
    /// In the problem-file syntax.
    pub text: String,
    /// The term exactly.
    pub(crate) value: RatFunc,
}

/// The energies and forces the elements imply.
#[derive(Clone, Debug)]
pub struct Implied {
    /// One term per mass, spring and damper, in order (with the moving grounds in U and D).
    pub kinetic: Vec<EnergyTerm>,
    /// One term per spring, with the moving grounds: U.
    pub potential: Vec<EnergyTerm>,
    /// One term per damper, with the moving grounds: D.
    pub dissipation: Vec<EnergyTerm>,
    /// What Lagrange's equation is applied to: U and D without the terms in the moving
    /// grounds, Q with them.
    pub energies: Energies,
    /// The names of the moving grounds.
    pub base_motions: Vec<String>,
    /// Whether any coordinate is driven by a moving ground.
    pub driven: bool,
}

/// `a*b` as text, `a` parenthesised when it is a sum.
fn factor(c: &RatFunc) -> String {
    let (negative, coeff) = signed_coefficient(&Printer::new(Style::Text), c);
    let body = coeff.unwrap_or_else(|| "1".into());
    if negative {
        format!("(-{body})")
    } else {
        body
    }
}

fn squared(of: &Combo) -> String {
    if of.is_single() {
        format!("{}^2", of.text())
    } else {
        format!("({})^2", of.text())
    }
}

fn term(coefficient: &RatFunc, of: &Combo) -> EnergyTerm {
    // squared, so written with its leading term positive: x2^2, not (-x2)^2
    let of = &if of.leads_negative() {
        of.neg()
    } else {
        of.clone()
    };
    let value = coefficient
        .mul(&of.value())
        .mul(&of.value())
        .scale(&mdof_algebra::Q::new(1.into(), 2.into()));
    EnergyTerm {
        text: format!("1/2*{}*{}", factor(coefficient), squared(of)),
        value,
    }
}

/// An expression mdof wrote, read back: its tree for the keys, its exact value.
fn implied_expression(text: String, value: RatFunc, loc: &Loc) -> Expression {
    let tree = mdof_algebra::parse::parse(&text)
        .or_else(|_| mdof_algebra::parse::parse(&print::text(&value)))
        .unwrap_or(mdof_algebra::parse::Expr {
            kind: mdof_algebra::parse::ExprKind::Number(mdof_algebra::Q::zero()),
            span: 0..0,
        });
    Expression {
        text,
        tree,
        value,
        loc: loc.clone(),
    }
}

fn sum_text(terms: &[EnergyTerm]) -> String {
    if terms.is_empty() {
        "0".into()
    } else {
        terms
            .iter()
            .map(|t| t.text.as_str())
            .collect::<Vec<_>>()
            .join(" + ")
    }
}

fn sum_value(terms: &[EnergyTerm]) -> RatFunc {
    terms.iter().fold(RatFunc::zero(), |s, t| s.add(&t.value))
}

/// Every value positive at the parameter values (where it has a number): a mass, a
/// stiffness or a damping coefficient of zero or less is an error of the input.
fn check_positive(problem: &Problem, el: &Elements) -> Result<(), Error> {
    let values = problem.exact_values();
    let check = |value: &RatFunc, what: &str, loc: &Loc| -> Result<(), Error> {
        let v = substitute(value, &values);
        let number = v.eval_f64(&|_| None);
        // zero, negative at the values, or a single term with a minus sign (`-k`)
        let negative =
            v.den().is_one() && v.num().is_monomial() && v.num().leading_coeff().is_negative();
        if v.is_zero() || negative || number.is_some_and(|x| x <= 0.0) {
            return Err(Error::ElementNotPositive {
                what: what.to_string(),
                value: print::text(&v),
                at: loc.clone(),
            });
        }
        Ok(())
    };
    for m in &el.masses {
        let what = match m.kind {
            InertiaKind::Mass => "a mass",
            InertiaKind::Inertia => "a moment of inertia",
        };
        check(&m.value.value, what, &m.value.loc)?;
    }
    for c in el.connectors() {
        let what = match c.kind {
            ConnectorKind::Spring => "a stiffness",
            ConnectorKind::Damper => "a damping coefficient",
        };
        let loc = c.typed.as_ref().map_or(&c.loc, |t| &t.loc);
        check(&c.value, what, loc)?;
        if let Some(f) = &c.formula {
            for (_, e) in f.inputs().1 {
                check(&e.value, "an input of a stiffness formula", &e.loc)?;
            }
        }
    }
    Ok(())
}

/// The energies and forces the elements imply.
pub(crate) fn implied(problem: &Problem, el: &Elements) -> Result<Implied, Error> {
    check_positive(problem, el)?;
    let names: Vec<String> = problem.coordinates.iter().map(|c| c.name.clone()).collect();
    let n = names.len();
    let base: Vec<String> = el.base_motions().into_iter().map(|b| b.0).collect();
    let kinetic: Vec<EnergyTerm> = el
        .masses
        .iter()
        .map(|m| {
            let at = Combo(vec![(m.ratio.clone(), names[m.coordinate].clone())]);
            term(&m.value.value, &at.rate())
        })
        .collect();
    let mut potential = Vec::new();
    let mut potential_used = Vec::new();
    let mut dissipation = Vec::new();
    let mut dissipation_used = Vec::new();
    let mut forces = vec![RatFunc::zero(); n];
    let mut driven = false;
    for c in el.connectors() {
        let full = elongation(c, &names);
        let moving = full.without(&base);
        let ground = Combo(
            full.0
                .iter()
                .filter(|(_, n)| base.contains(n))
                .cloned()
                .collect(),
        );
        let (of, used, list, used_list) = match c.kind {
            ConnectorKind::Spring => (full, moving, &mut potential, &mut potential_used),
            ConnectorKind::Damper => (
                full.rate(),
                moving.rate(),
                &mut dissipation,
                &mut dissipation_used,
            ),
        };
        list.push(term(&c.value, &of));
        used_list.push(term(&c.value, &used));
        if !ground.0.is_empty() {
            driven = true;
            let ground_value = match c.kind {
                ConnectorKind::Spring => ground.value(),
                ConnectorKind::Damper => ground.rate().value(),
            };
            for (i, f) in forces.iter_mut().enumerate() {
                let a = c.coefficient(i);
                *f = f.sub(&c.value.mul(&ground_value).mul(&a));
            }
        }
    }
    for load in &el.forces {
        for (i, f) in forces.iter_mut().enumerate() {
            *f = f.add(&load.force.value.mul(&load.at.coefficients[i]));
        }
    }
    let loc = &el.loc;
    let energies = Energies {
        kinetic: implied_expression(sum_text(&kinetic), sum_value(&kinetic), loc),
        potential: implied_expression(sum_text(&potential_used), sum_value(&potential_used), loc),
        dissipation: (!el.dampers.is_empty()).then(|| {
            implied_expression(
                sum_text(&dissipation_used),
                sum_value(&dissipation_used),
                loc,
            )
        }),
        forces: forces
            .into_iter()
            .map(|f| (!f.is_zero()).then(|| implied_expression(print::text(&f), f, loc)))
            .collect(),
    };
    Ok(Implied {
        kinetic,
        potential,
        dissipation,
        energies,
        base_motions: base,
        driven,
    })
}

/// Whether a connector acts through angles only (a shaft, a torsional damper): every
/// coordinate it moves is a rotation, by a pure number (1, a gear ratio) and not by a
/// lever arm (a parameter the dimension check found to be a length).
pub fn is_rotational(c: &Connector, problem: &Problem, el: &Elements) -> bool {
    let length = |v: Var| {
        problem
            .parameters
            .iter()
            .find(|p| p.var == v)
            .and_then(|p| p.dimension.as_ref())
            .is_some_and(|d| !d.0[1].is_zero())
    };
    (0..el.rotational.len())
        .filter(|&i| !c.coefficient(i).is_zero())
        .all(|i| el.rotational[i] && !c.coefficient(i).symbols().into_iter().any(length))
}

/// Everything the three routes give for an element network.
#[derive(Clone, Debug)]
pub struct Network {
    /// The energies and forces the elements imply, for Lagrange's equation.
    pub implied: Implied,
    /// Newton's second law, per coordinate.
    pub newton: Vec<super::newton::NewtonEquation>,
    /// The stiffness and damping influence coefficients, column by column.
    pub influence: super::influence::Influence,
}

/// The three routes to the equations of motion: Lagrange's equation from the implied
/// energies, Newton's second law per coordinate, the influence coefficients; the last two
/// checked against the first, exactly.
pub(crate) fn derive(
    problem: &Problem,
    el: &Elements,
) -> Result<(super::lagrange::Derivation, Network), Error> {
    let implied = implied(problem, el)?;
    let derivation = super::lagrange::derive(problem, &implied.energies)?;
    let newton = super::newton::equations(problem, el);
    super::newton::check(problem, &newton, &derivation.linear)?;
    let influence = super::influence::influence(problem, el);
    super::influence::check(
        problem,
        &influence,
        &derivation.linear.stiffness,
        &derivation.linear.damping,
    )?;
    Ok((
        derivation,
        Network {
            implied,
            newton,
            influence,
        },
    ))
}
