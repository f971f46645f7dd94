//! What each part of a problem must be: an energy (T, U) or a power (D), the entries of the
//! mass, stiffness (or flexibility) and damping matrices, the beam's data, the elements'
//! values and ends, the generalised forces, the equilibrium positions, `g` and the shift of
//! matrix iteration; each a constraint on the unknowns.

use super::dimension::{q, Dimension};
use super::equations::{terms, unit_of, Builder, Check, Kind, Role, Side};
use super::linear::{energy, power, time, Lin};
use crate::elements::{Connector, ConnectorKind, Elements, End, Formula, InertiaKind};
use crate::schema::*;

impl<'p> Builder<'p> {
    /// Every constraint of the problem, the parameters' own first.
    pub(super) fn build(mut self) -> Builder<'p> {
        self.parameters();
        match &self.problem.system {
            System::Energies(e) => self.energies(e),
            System::Matrices(m) => self.matrices(m),
            System::Elements(el) => self.elements(el),
            System::MatrixFiles(_) => {}
            System::Beam(b) => self.beam(b),
        }
        self.forces();
        self.equilibrium();
        self.gravity();
        self.shift();
        self
    }

    /// Each parameter's dimension; an expression with a `unit` key has that unit's.
    fn parameters(&mut self) {
        let problem = self.problem;
        // each link of a chain after those it names: the recursion of `param` stays shallow
        for p in problem.in_dependency_order() {
            self.param(&p.name);
        }
        for p in &problem.parameters {
            self.param(&p.name);
            if let (Some(Kind::Defined), Some(v), Some(u)) = (
                self.kinds.get(p.name.as_str()).cloned(),
                &p.value,
                p.unit.as_deref(),
            ) {
                if let Some(unit) = unit_of(u) {
                    if let Some(lin) = self.params.get(&p.name).cloned().flatten() {
                        let value = Side::whole(lin, v);
                        let what = format!("the value of `{}`", p.name);
                        let target = Lin::known(&Dimension::of_unit(unit.dims));
                        let role = Role::UnitKey(p.name.clone(), u.to_string());
                        self.role_of(value, v, &what, target, role);
                    }
                }
            }
        }
    }

    /// T and U are energies, D a power; the kinetic energy fixes the coordinates.
    fn energies(&mut self, e: &Energies) {
        let energies = [
            (Some(&e.kinetic), "the kinetic energy", energy()),
            (Some(&e.potential), "the potential energy", energy()),
            (e.dissipation.as_ref(), "the dissipation function", power()),
        ];
        for (k, (x, what, target)) in energies.into_iter().enumerate() {
            if let Some(x) = x {
                self.trusted = k == 0;
                self.role(x, what, target, Role::Energy(what));
            }
        }
        self.trusted = false;
    }

    /// Entry (i, j) of M is an energy times s^2 over the coordinates i and j, of K an
    /// energy over them, of a flexibility matrix their product over an energy, of C an
    /// energy times s over them; the mass matrix fixes the coordinates.
    fn matrices(&mut self, m: &Matrices) {
        let stiffness = match m.stiffness_kind {
            StiffnessKind::Stiffness => ("the stiffness matrix", energy()),
            StiffnessKind::Flexibility => ("the flexibility matrix", energy().scale(&q(-1))),
        };
        let mut list = vec![
            (
                &m.mass,
                "the mass matrix",
                energy().add(&time().scale(&q(2))),
            ),
            (&m.stiffness, stiffness.0, stiffness.1),
        ];
        if let Some(c) = &m.damping {
            list.push((c, "the damping matrix", energy().add(&time())));
        }
        let flexibility = m.stiffness_kind == StiffnessKind::Flexibility;
        for (k, (mi, name, base)) in list.into_iter().enumerate() {
            self.trusted = k == 0;
            let inverted = flexibility && k == 1;
            self.matrix(mi, name, &base, inverted);
        }
        self.trusted = false;
    }

    /// The entries of one matrix, `base` the dimension of an entry times (or, `inverted`,
    /// over) its coordinates'; with a factor, the entries are its coefficients.
    fn matrix(&mut self, mi: &MatrixInput, name: &'static str, base: &Lin, inverted: bool) {
        let n = self.problem.coordinates.len();
        let factor = mi.factor.as_ref().map(|f| {
            let what = format!("the factor of {name}");
            let sides = self.terms_of(f, &what, 1);
            self.sum(sides, f, &what, 1).map(|s| s.lin)
        });
        for (i, row) in mi.cells.iter().enumerate() {
            for (j, cell) in row.iter().enumerate() {
                if i >= n || j >= n {
                    continue;
                }
                let coords = Lin::unknown(i).add(&Lin::unknown(j));
                let target = if inverted {
                    base.add(&coords)
                } else {
                    base.sub(&coords)
                };
                let what = format!("entry ({}, {}) of {name}", i + 1, j + 1);
                let role = Role::Matrix(name, i, j);
                match &factor {
                    None => self.role(cell, &what, target, role),
                    Some(None) => {}
                    Some(Some(f)) => {
                        // the entries are coefficients of the factor
                        let sides: Vec<Side> = terms(&cell.tree)
                            .into_iter()
                            .filter_map(|t| self.side(t, cell, &what, 1))
                            .collect();
                        if let Some(first) = self.sum(sides, cell, &what, 1) {
                            let value = Side {
                                lin: first.lin.add(f),
                                ..first
                            };
                            self.role_of(value, cell, &what, target, role);
                        }
                    }
                }
            }
        }
    }

    /// The beam's length and the point masses' positions are lengths, its EI a flexural
    /// rigidity, the masses masses.
    fn beam(&mut self, b: &BeamSpec) {
        let length = Lin::of([0, 1, 0, 0]);
        let mass = Lin::of([1, 0, 0, 0]);
        self.role(
            &b.length,
            "the beam's length",
            length.clone(),
            Role::Beam("a length"),
        );
        let ei = Lin::of([1, 3, -2, 0]);
        self.role(
            &b.ei,
            "the beam's EI",
            ei,
            Role::Beam("a flexural rigidity (N m^2)"),
        );
        for (i, pm) in b.masses.iter().enumerate() {
            let what = format!("the position of point mass {}", i + 1);
            self.role(&pm.at, &what, length.clone(), Role::Beam("a length"));
            let what = format!("point mass {}", i + 1);
            self.role(&pm.mass, &what, mass.clone(), Role::Beam("a mass"));
        }
        if let Some(d) = &b.distributed {
            self.role(&d.mass, "the beam's mass", mass, Role::Beam("a mass"));
        }
    }

    /// Q_i is an energy per unit of q_i.
    fn forces(&mut self) {
        let problem = self.problem;
        for (i, f) in problem.forces().iter().enumerate() {
            if let Some(f) = f {
                let what = format!("the generalised force on {}", problem.coordinates[i].name);
                let target = energy().sub(&Lin::unknown(i));
                self.role(f, &what, target, Role::Force(i));
            }
        }
    }

    /// An equilibrium position has its coordinate's dimension.
    fn equilibrium(&mut self) {
        let problem = self.problem;
        for (i, x) in &problem.equilibrium {
            let what = format!(
                "the equilibrium position of {}",
                problem.coordinates[*i].name
            );
            self.role(x, &what, Lin::unknown(*i), Role::Equilibrium(*i));
        }
    }

    /// `g` is an acceleration, where the static deflection or the whirling speed uses it.
    fn gravity(&mut self) {
        let problem = self.problem;
        let static_trial = matches!(
            problem.methods.rayleigh.as_ref().map(|r| &r.trial),
            Some(Trial::Static)
        );
        if static_trial || problem.methods.whirling.is_some() {
            if let Some(v) = problem.parameter("g").and_then(|g| g.value.as_ref()) {
                if let Some(lin) = self.param("g") {
                    let value = Side::whole(lin, v);
                    let target = Lin::of([0, 1, -2, 0]);
                    self.role_of(value, v, "`g`", target, Role::Gravity);
                }
            }
        }
    }

    /// The shift of matrix iteration is an omega^2.
    fn shift(&mut self) {
        if let Some(s) = self
            .problem
            .methods
            .iteration
            .as_ref()
            .and_then(|i| i.shift.as_ref())
        {
            let what = "the shift of matrix iteration";
            self.role(s, what, Lin::of([0, 0, -2, 0]), Role::Shift);
        }
    }

    /// The dimension of a point (an element's end): its terms alike.
    fn point(&mut self, x: &Expression, what: &str) -> Option<Lin> {
        let sides = self.terms_of(x, what, 1);
        self.sum(sides, x, what, 1).map(|s| s.lin)
    }

    /// Elements: each mass m at q makes m q'^2 an energy, each spring's k times its
    /// elongation squared an energy, each damper's c times its rate squared a power, each
    /// force times its point's displacement an energy; a spring's ends move alike, and the
    /// inputs of a stiffness formula are what the formula says.
    fn elements(&mut self, el: &Elements) {
        self.trusted = true;
        for (i, m) in el.masses.iter().enumerate() {
            let what = format!("mass {} (at `{}`)", i + 1, m.at.text);
            if let Some(d) = self.point(&m.at, &what) {
                let target = energy().add(&time().scale(&q(2))).sub(&d.scale(&q(2)));
                let role = match m.kind {
                    InertiaKind::Mass => Role::Element("a mass"),
                    InertiaKind::Inertia => Role::Element("a moment of inertia"),
                };
                self.role(&m.value, &what, target, role);
            }
        }
        self.trusted = false;
        for (kind, list) in [
            (ConnectorKind::Spring, &el.springs),
            (ConnectorKind::Damper, &el.dampers),
        ] {
            for (i, c) in list.iter().enumerate() {
                self.connector(kind, i, c);
            }
        }
        for (i, f) in el.forces.iter().enumerate() {
            let what = format!("force {} (at `{}`)", i + 1, f.at.expr.text);
            if let Some(d) = self.point(&f.at.expr, &what) {
                let mut sides = self.terms_of(&f.force, &what, 1);
                // a magnitude without a unit (`10*sin(w*t)`) is SI: a force or a moment
                sides.retain(|s| s.lin != Lin::one());
                if let Some(first) = self.sum(sides, &f.force, &what, 1) {
                    let target = energy().sub(&d);
                    self.role_of(
                        first,
                        &f.force,
                        &what,
                        target,
                        Role::Element("a force or a moment"),
                    );
                }
            }
        }
    }

    /// Spring or damper `i`: its ends move alike, and its value (typed, or by a formula)
    /// times the first end's dimension squared is an energy (a spring) or a power (a damper).
    fn connector(&mut self, kind: ConnectorKind, i: usize, c: &Connector) {
        let name = match kind {
            ConnectorKind::Spring => format!("spring {}", i + 1),
            ConnectorKind::Damper => format!("damper {}", i + 1),
        };
        let ends = self.ends(c, &name);
        let Some((first, _)) = ends.first().cloned() else {
            return;
        };
        if let Some((other, loc)) = ends.get(1).cloned() {
            let what = format!("the ends of {name}");
            let check = Check::Role {
                target: first.lin.clone(),
                value: other.clone(),
                role: Role::ElementEnds,
            };
            self.constrain(other.lin.sub(&first.lin), 2, &loc, &what, check);
        }
        let d = first.lin;
        let (target, role) = match kind {
            ConnectorKind::Spring => (energy().sub(&d.scale(&q(2))), Role::Element("a stiffness")),
            ConnectorKind::Damper => (
                energy().add(&time()).sub(&d.scale(&q(2))),
                Role::Element("a damping coefficient"),
            ),
        };
        let vkey = match kind {
            ConnectorKind::Spring => "stiffness",
            ConnectorKind::Damper => "damping coefficient",
        };
        let what = format!("the {vkey} of {name}");
        if let Some(typed) = &c.typed {
            self.role(typed, &what, target, role);
        } else if let Some(f) = &c.formula {
            self.formula(f, &name, &what, target, role);
        }
    }

    /// The ends of a connector that move: a base motion's parameter, or a point.
    fn ends(&mut self, c: &Connector, name: &str) -> Vec<(Side, Loc)> {
        let mut ends: Vec<(Side, Loc)> = Vec::new();
        for end in [&c.from, &c.to] {
            match end {
                End::Ground => {}
                End::Base { name: b, loc, .. } => {
                    if let Some(lin) = self.param(b) {
                        let side = Side {
                            lin,
                            span: 0..b.len(),
                            text: b.clone(),
                            constant: false,
                        };
                        ends.push((side, loc.clone()));
                    }
                }
                End::Point(p) => {
                    let what = format!("an end of {name}");
                    if let Some(lin) = self.point(&p.expr, &what) {
                        ends.push((Side::whole(lin, &p.expr), p.expr.loc.clone()));
                    }
                }
            }
        }
        ends
    }

    /// A stiffness formula's inputs are what it says (a modulus, an area, a length, ...),
    /// and its result is the connector's value, of dimension `target`.
    fn formula(&mut self, f: &Formula, name: &str, what: &str, target: Lin, role: Role) {
        let pa = Lin::of([1, -1, -2, 0]);
        let length = Lin::of([0, 1, 0, 0]);
        let inputs: Vec<(&Expression, Lin, &'static str)> = match f {
            Formula::Axial { e, a, l } => vec![
                (e, pa.clone(), "a modulus (Pa)"),
                (a, length.scale(&q(2)), "an area (m^2)"),
                (l, length.clone(), "a length"),
            ],
            Formula::Torsion { g, j, l } => vec![
                (g, pa.clone(), "a modulus (Pa)"),
                (j, length.scale(&q(4)), "a second moment of area (m^4)"),
                (l, length.clone(), "a length"),
            ],
            Formula::Bending { ei, l, .. } => vec![
                (ei, Lin::of([1, 3, -2, 0]), "a flexural rigidity (N m^2)"),
                (l, length.clone(), "a length"),
            ],
        };
        let (formula, names) = f.inputs();
        for ((x, dim, role), (input, _)) in inputs.iter().zip(names) {
            let what = format!("{input} of {name}'s {formula} formula");
            self.role(x, &what, dim.clone(), Role::Element(role));
        }
        // the formula's result is a stiffness for the spring's ends
        let result = match f {
            Formula::Axial { .. } => pa.add(&length),
            Formula::Torsion { .. } => pa.add(&length.scale(&q(3))),
            Formula::Bending { .. } => Lin::of([1, 0, -2, 0]),
        };
        let (x, _, _) = inputs[0];
        let value = Side {
            lin: result,
            span: 0..x.text.len(),
            text: f.text(),
            constant: false,
        };
        self.role_of(value, x, what, target, role);
    }
}
