//! A problem built in code, without a problem file: coordinates, parameters and either
//! energies or matrices. The builder writes the problem as its file would read and reads it
//! back, so a problem built in code is checked exactly as a file is (units, dimensions,
//! symbols), and its errors name the key at fault.

use super::diagnostic::{Diagnostic, Source};
use super::schema::Problem;
use std::fmt::Write;

/// A matrix as expressions, row by row.
type Rows = Vec<Vec<String>>;

/// The system of a built problem.
#[derive(Clone, Debug)]
enum Given {
    Energies {
        kinetic: String,
        potential: String,
        dissipation: Option<String>,
    },
    Matrices {
        mass: Vec<Vec<String>>,
        stiffness: Vec<Vec<String>>,
        damping: Option<Vec<Vec<String>>>,
    },
}

/// A problem assembled in code: see [`Problem::builder`] (the front crate `mdof` has an
/// example).
#[derive(Clone, Debug)]
pub struct ProblemBuilder {
    title: String,
    description: Option<String>,
    coordinates: Vec<String>,
    parameters: Vec<(String, Option<String>)>,
    forces: Vec<(String, String)>,
    given: Option<Given>,
}

fn rows<R, E>(m: impl IntoIterator<Item = R>) -> Vec<Vec<String>>
where
    R: IntoIterator<Item = E>,
    E: ToString,
{
    m.into_iter()
        .map(|r| r.into_iter().map(|e| e.to_string()).collect())
        .collect()
}

/// A TOML basic string.
pub fn quoted(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A TOML key, quoted unless it is bare.
fn key(s: &str) -> String {
    let bare = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if bare {
        s.to_string()
    } else {
        quoted(s)
    }
}

fn matrix(m: &[Vec<String>]) -> String {
    let rows: Vec<String> = m
        .iter()
        .map(|r| {
            let cells: Vec<String> = r.iter().map(|e| quoted(e)).collect();
            format!("[{}]", cells.join(", "))
        })
        .collect();
    format!("[{}]", rows.join(", "))
}

impl Problem {
    /// A problem built in code, titled `title`.
    pub fn builder(title: impl Into<String>) -> ProblemBuilder {
        ProblemBuilder {
            title: title.into(),
            description: None,
            coordinates: Vec::new(),
            parameters: Vec::new(),
            forces: Vec::new(),
            given: None,
        }
    }
}

impl ProblemBuilder {
    /// The question, in the description's Markdown subset.
    pub fn description(mut self, text: impl Into<String>) -> Self {
        self.description = Some(text.into());
        self
    }

    /// The generalised coordinates, in order (for matrices they default to x1, x2, ...).
    pub fn coordinates<S: Into<String>>(mut self, names: impl IntoIterator<Item = S>) -> Self {
        self.coordinates = names.into_iter().map(Into::into).collect();
        self
    }

    /// A parameter with its value as a problem file writes it: `"2 kg"`, `"G*J/L"`.
    pub fn parameter(mut self, name: impl Into<String>, value: impl Into<String>) -> Self {
        self.parameters.push((name.into(), Some(value.into())));
        self
    }

    /// A parameter without a value: results stay in it.
    pub fn symbol(mut self, name: impl Into<String>) -> Self {
        self.parameters.push((name.into(), None));
        self
    }

    /// The kinetic and potential energies.
    pub fn energies(mut self, kinetic: impl Into<String>, potential: impl Into<String>) -> Self {
        let dissipation = match self.given.take() {
            Some(Given::Energies { dissipation, .. }) => dissipation,
            _ => None,
        };
        self.given = Some(Given::Energies {
            kinetic: kinetic.into(),
            potential: potential.into(),
            dissipation,
        });
        self
    }

    /// Rayleigh's dissipation function (after [`energies`](Self::energies)).
    pub fn dissipation(mut self, d: impl Into<String>) -> Self {
        if let Some(Given::Energies { dissipation, .. }) = &mut self.given {
            *dissipation = Some(d.into());
        }
        self
    }

    /// The generalised force on a coordinate.
    pub fn force(mut self, coordinate: impl Into<String>, force: impl Into<String>) -> Self {
        self.forces.push((coordinate.into(), force.into()));
        self
    }

    fn matrices(&mut self) -> (&mut Rows, &mut Rows, &mut Option<Rows>) {
        if !matches!(self.given, Some(Given::Matrices { .. })) {
            self.given = Some(Given::Matrices {
                mass: Vec::new(),
                stiffness: Vec::new(),
                damping: None,
            });
        }
        match &mut self.given {
            Some(Given::Matrices {
                mass,
                stiffness,
                damping,
            }) => (mass, stiffness, damping),
            _ => unreachable!("set just above"),
        }
    }

    /// The mass matrix, row by row; entries are expressions (`"m"`, `0`, `"2*M"`).
    pub fn mass_matrix<R, E>(mut self, m: impl IntoIterator<Item = R>) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        *self.matrices().0 = rows(m);
        self
    }

    /// The stiffness matrix, row by row.
    pub fn stiffness_matrix<R, E>(mut self, k: impl IntoIterator<Item = R>) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        *self.matrices().1 = rows(k);
        self
    }

    /// The damping matrix, row by row.
    pub fn damping_matrix<R, E>(mut self, c: impl IntoIterator<Item = R>) -> Self
    where
        R: IntoIterator<Item = E>,
        E: ToString,
    {
        *self.matrices().2 = Some(rows(c));
        self
    }

    /// The problem as its file would read.
    pub(crate) fn to_toml(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(out, "title = {}", quoted(&self.title));
        if let Some(d) = &self.description {
            let _ = writeln!(out, "description = {}", quoted(d));
        }
        if !self.coordinates.is_empty() {
            let names: Vec<String> = self.coordinates.iter().map(|c| quoted(c)).collect();
            let _ = writeln!(out, "coordinates = [{}]", names.join(", "));
        }
        if !self.parameters.is_empty() {
            out.push_str("[parameters]\n");
            for (name, value) in &self.parameters {
                let v = value.as_deref().map_or("{}".to_string(), quoted);
                let _ = writeln!(out, "{} = {v}", key(name));
            }
        }
        match &self.given {
            Some(Given::Energies {
                kinetic,
                potential,
                dissipation,
            }) => {
                out.push_str("[energies]\n");
                let _ = writeln!(out, "kinetic = {}", quoted(kinetic));
                let _ = writeln!(out, "potential = {}", quoted(potential));
                if let Some(d) = dissipation {
                    let _ = writeln!(out, "dissipation = {}", quoted(d));
                }
            }
            Some(Given::Matrices {
                mass,
                stiffness,
                damping,
            }) => {
                out.push_str("[matrices]\n");
                let _ = writeln!(out, "mass = {}", matrix(mass));
                let _ = writeln!(out, "stiffness = {}", matrix(stiffness));
                if let Some(c) = damping {
                    let _ = writeln!(out, "damping = {}", matrix(c));
                }
            }
            None => {}
        }
        if !self.forces.is_empty() {
            out.push_str("[forces]\n");
            for (q, f) in &self.forces {
                let _ = writeln!(out, "{} = {}", key(q), quoted(f));
            }
        }
        out
    }

    /// The problem, checked as a problem file is; an error names the key at fault (in the
    /// file `to_toml` writes, called `built problem`).
    pub fn build(self) -> Result<Problem, Diagnostic> {
        Problem::parse(Source::new("built problem", self.to_toml()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings_are_escaped() {
        let b = Problem::builder("a \"quoted\" title\\").parameter("k 2", "1 N/m");
        let t = b.to_toml();
        assert!(t.contains(r#"title = "a \"quoted\" title\\""#), "{t}");
        assert!(t.contains(r#""k 2" = "1 N/m""#), "{t}");
    }

    #[test]
    fn an_error_names_the_key() {
        let e = Problem::builder("t")
            .coordinates(["x"])
            .parameter("m", "1 kg")
            .energies("1/2*m*x'^2", "1/2*kk*x^2")
            .build()
            .unwrap_err();
        let text = e.to_string();
        assert!(text.contains("unknown symbol `kk`"), "{text}");
        assert!(text.contains("energies.potential"), "{text}");
    }
}
