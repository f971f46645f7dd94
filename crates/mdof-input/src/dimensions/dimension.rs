//! A dimension and its names: the exponents of kilogram, metre, second and radian, named
//! as vibration problems name them (a stiffness (N/m)), written in SI base units, and the
//! usual multiples of the SI units for the warning about a bare number.

use super::linear::{energy, power};
use crate::units::Dims;
use mdof_algebra::poly::Q;

/// A dimension: the exponents of kilogram, metre, second and radian. Rational, since a
/// square root halves them. Only the first three are checked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Dimension(pub [Q; 4]);

/// Names of the dimensions met in vibration problems: (kg, m, s), the angle exponent when
/// it matters for the name, the name and the SI unit.
const NAMES: &[([i64; 3], Option<i64>, &str, &str)] = &[
    ([0, 0, 0], Some(1), "an angle", "rad"),
    ([0, 0, 0], None, "a pure number", "1"),
    ([1, 0, 0], None, "a mass", "kg"),
    ([0, 1, 0], None, "a length", "m"),
    ([0, 0, 1], None, "a time", "s"),
    ([1, 1, -2], None, "a force", "N"),
    ([1, 0, -2], None, "a stiffness", "N/m"),
    ([1, 0, -1], None, "a damping coefficient", "N s/m"),
    ([1, 2, -2], Some(-1), "a torsional stiffness", "N m/rad"),
    ([1, 2, -2], None, "a moment or torsional stiffness", "N m"),
    (
        [1, 2, -1],
        Some(-1),
        "a torsional damping coefficient",
        "N m s/rad",
    ),
    ([1, 2, -1], None, "a torsional damping coefficient", "N m s"),
    ([1, 2, 0], None, "a moment of inertia", "kg m^2"),
    ([1, -1, -2], None, "a pressure or modulus", "Pa"),
    ([0, 1, -2], None, "an acceleration", "m/s^2"),
    ([0, 1, -1], None, "a velocity", "m/s"),
    ([0, 0, -1], Some(1), "a speed of rotation", "rad/s"),
    ([0, 0, -1], None, "a frequency", "1/s"),
    ([0, 2, 0], None, "an area", "m^2"),
    ([0, 3, 0], None, "a volume", "m^3"),
    ([0, 4, 0], None, "a second moment of area", "m^4"),
    ([1, 3, -2], None, "a flexural rigidity", "N m^2"),
    ([1, -3, 0], None, "a density", "kg/m^3"),
    ([1, -1, 0], None, "a mass per length", "kg/m"),
    ([-1, 0, 2], None, "a flexibility", "m/N"),
    ([1, 2, -3], None, "a power", "W"),
];

/// A usual multiple of an SI unit, for the warning about a bare number.
pub(super) const MULTIPLES: &[(&str, &str)] = &[
    ("m", "mm"),
    ("kg", "g"),
    ("N", "kN"),
    ("N/m", "kN/m"),
    ("N s/m", "kN s/m"),
    ("Pa", "GPa"),
    ("m^4", "mm^4"),
    ("m^2", "mm^2"),
    ("s", "ms"),
];

pub(super) fn q(n: i64) -> Q {
    Q::int(n)
}

impl Dimension {
    /// The dimension of a unit, as exponents of kg, m, s and rad.
    pub(crate) fn of_unit(d: Dims) -> Dimension {
        Dimension(d.map(|x| q(i64::from(x))))
    }

    pub(super) fn from3(d: &[Q; 3], angle: Q) -> Dimension {
        Dimension([d[0].clone(), d[1].clone(), d[2].clone(), angle])
    }

    /// Mass, length and time are all zero (an angle counts as a pure number).
    pub fn is_dimensionless(&self) -> bool {
        self.0[..3].iter().all(Q::is_zero)
    }

    /// The entry of the table; an entry without an angle exponent names any angle
    /// exponent (angles are pure numbers), but gives the unit only without one.
    fn entry(&self, for_unit: bool) -> Option<(&'static str, &'static str)> {
        NAMES
            .iter()
            .find(|(d, angle, _, _)| {
                d.iter().zip(&self.0).all(|(a, b)| q(*a) == *b)
                    && match angle {
                        Some(a) => q(*a) == self.0[3],
                        None => !for_unit || self.0[3].is_zero(),
                    }
            })
            .map(|(_, _, n, u)| (*n, *u))
    }

    /// "a mass", "a stiffness", or None for a dimension without a usual name.
    pub(crate) fn name(&self) -> Option<&'static str> {
        self.entry(false).map(|e| e.0)
    }

    /// The SI unit: `N/m`, `kg m^2`, `kg m^3/s^2`, `kg^(1/2) m`.
    pub fn si(&self) -> String {
        match self.entry(true) {
            Some((_, u)) => u.to_string(),
            None => self.base_units(),
        }
    }

    /// In base units only: `kg m^3/s^2`.
    fn base_units(&self) -> String {
        let names = ["kg", "m", "s", "rad"];
        let power = |n: &str, e: &Q| {
            if e.is_one() {
                n.to_string()
            } else if e.is_integer() {
                format!("{n}^{e}")
            } else {
                format!("{n}^({e})")
            }
        };
        let top: Vec<String> = names
            .iter()
            .zip(&self.0)
            .filter(|(_, e)| e.is_positive())
            .map(|(n, e)| power(n, e))
            .collect();
        let bottom: Vec<String> = names
            .iter()
            .zip(&self.0)
            .filter(|(_, e)| e.is_negative())
            .map(|(n, e)| power(n, &-e))
            .collect();
        let top = if top.is_empty() {
            "1".to_string()
        } else {
            top.join(" ")
        };
        match bottom.len() {
            0 => top,
            1 => format!("{top}/{}", bottom[0]),
            _ => format!("{top}/({})", bottom.join(" ")),
        }
    }

    /// "a mass (kg)", or "kg m^3/s^2" for a dimension without a name.
    pub(crate) fn describe(&self) -> String {
        match self.name() {
            Some(n) if n == "a pure number" => n.to_string(),
            Some(n) => format!("{n} ({})", self.si()),
            None => self.si(),
        }
    }

    /// As `describe`, for the terms of an energy: J is an energy there, W a power.
    pub(super) fn describe_energy(&self) -> String {
        let e = energy();
        if self.0[..3] == e.known[..3] {
            return "an energy (J)".into();
        }
        if self.0[..3] == power().known[..3] {
            return "a power (W)".into();
        }
        self.base_units()
    }
}
