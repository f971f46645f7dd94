//! The equations of motion of a linear system, one per coordinate:
//! `sum_j M_ij x_j'' + C_ij x_j' + K_ij x_j = f_i`.

use super::lagrange::Linear;
use mdof_algebra::print::{linear_combination, Printer, Style};
use mdof_algebra::RatFunc;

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
            linear_combination(&printer, &self.terms),
            mdof_algebra::print::text(&self.rhs)
        )
    }
}

/// The equation of motion of each coordinate (`coordinates` names them), row i of
/// M x'' + C x' + K x = f.
pub fn equations_of_motion(linear: &Linear, coordinates: &[String]) -> Vec<LinearEquation> {
    (0..coordinates.len())
        .map(|i| {
            let mut terms = Vec::new();
            for (matrix, suffix) in [
                (&linear.mass, "''"),
                (&linear.damping, "'"),
                (&linear.stiffness, ""),
            ] {
                for (j, c) in coordinates.iter().enumerate() {
                    terms.push((matrix.get(i, j).clone(), format!("{c}{suffix}")));
                }
            }
            LinearEquation {
                terms,
                rhs: linear.forces[i].clone(),
            }
        })
        .collect()
}
