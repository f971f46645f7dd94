//! The `[variants]` section: the values each varied parameter may take (a range
//! `{ from, to, step }` or a list of quantities), what makes a variant acceptable (`nice`)
//! and what a quiz asks (`answers`). Every bad value is refused here, at its line and
//! column; `mdof variants` (the `variants` layer) chooses and writes the variants.

use super::reader::{closest, Context, DeItem, Reader, Symbols};
use super::schema::{Loc, Parameter};
use super::units;
use crate::diagnostic::Diagnostic;
use mdof_algebra::poly::Q;
use mdof_algebra::{RatFunc, Var};
use num_bigint::BigInt;
use num_traits::{One, Zero};
use std::ops::Range;
use toml::de::DeValue;

/// The keys of `[variants]` that are not parameters.
pub(crate) const OPTION_KEYS: &[&str] = &["nice", "answers", "exclude", "coupled"];

/// The most combinations of values a `[variants]` section may describe.
pub(crate) const MAX_COMBINATIONS: u64 = 100_000;

/// What makes a variant's answers clean.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Nice {
    /// Every omega^2 is a rational number at the values.
    Rational,
    /// The frequency equation at the values splits into linear factors over Q.
    Factors,
}

impl Nice {
    /// As written in a problem file.
    pub fn name(self) -> &'static str {
        match self {
            Nice::Rational => "rational",
            Nice::Factors => "factors",
        }
    }
}

/// What a quiz question asks for.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Asked {
    /// omega_r in rad/s.
    NaturalFrequencies,
    /// f_r = omega_r / (2 pi) in Hz.
    FrequenciesHz,
    /// The components of every mode shape, normalised as the problem asks.
    ModeShapes,
}

impl Asked {
    /// What `answers` may list, as written.
    pub(crate) const NAMES: &'static [&'static str] =
        &["natural_frequencies", "frequencies_hz", "mode_shapes"];

    /// As written in a problem file.
    pub fn name(self) -> &'static str {
        match self {
            Asked::NaturalFrequencies => "natural_frequencies",
            Asked::FrequenciesHz => "frequencies_hz",
            Asked::ModeShapes => "mode_shapes",
        }
    }

    fn parse(s: &str) -> Option<Asked> {
        match s {
            "natural_frequencies" => Some(Asked::NaturalFrequencies),
            "frequencies_hz" => Some(Asked::FrequenciesHz),
            "mode_shapes" => Some(Asked::ModeShapes),
            _ => None,
        }
    }
}

/// One value a varied parameter may take.
#[derive(Clone, Debug, PartialEq)]
pub struct Choice {
    /// As it is written into a variant's file (`"1.5 kg"`).
    pub text: String,
    /// The exact SI value (may contain pi, as `"2 Hz"` does).
    pub value: RatFunc,
}

/// A parameter of `[parameters]` with the values it takes in the variants.
#[derive(Clone, Debug)]
pub struct Varied {
    /// The parameter's name.
    pub name: String,
    /// Its symbol.
    pub var: Var,
    /// The values it may take, each variant one of them.
    pub choices: Vec<Choice>,
    /// Where the parameter's value is written in `[parameters]` (replaced in a variant).
    pub value_span: Range<usize>,
    /// Where its choices are written in `[variants]`.
    pub loc: Loc,
}

/// How an `exclude` condition compares its sides.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Relation {
    /// `==`, exactly.
    Equal,
    /// `!=`, exactly.
    NotEqual,
    /// `<`, at the values.
    Less,
    /// `<=`.
    LessOrEqual,
    /// `>`.
    Greater,
    /// `>=`.
    GreaterOrEqual,
}

impl Relation {
    const ALL: [(&'static str, Relation); 6] = [
        ("==", Relation::Equal),
        ("!=", Relation::NotEqual),
        ("<=", Relation::LessOrEqual),
        (">=", Relation::GreaterOrEqual),
        ("<", Relation::Less),
        (">", Relation::Greater),
    ];
}

/// A condition of `exclude`: a variant for which it holds is skipped (`k_f*a == k_r*b`,
/// the uncoupled bounce-pitch model).
#[derive(Clone, Debug)]
pub struct Exclusion {
    /// As written.
    pub text: String,
    /// Its left side, in the parameters.
    pub lhs: RatFunc,
    /// How the sides compare.
    pub relation: Relation,
    /// Its right side.
    pub rhs: RatFunc,
}

impl Exclusion {
    /// Whether it holds at exact parameter values (the difference of the sides a number);
    /// None when it cannot be decided there.
    pub fn holds(&self, values: &std::collections::HashMap<Var, RatFunc>) -> Option<bool> {
        let d = mdof_algebra::calculus::try_substitute(&self.lhs.sub(&self.rhs), values)?;
        let exact = d.as_constant();
        let x = d.eval_f64(&|_| None)?;
        Some(match self.relation {
            Relation::Equal => exact.map_or(x == 0.0, |q| q.is_zero()),
            Relation::NotEqual => !exact.map_or(x == 0.0, |q| q.is_zero()),
            Relation::Less => x < 0.0,
            Relation::LessOrEqual => x <= 0.0,
            Relation::Greater => x > 0.0,
            Relation::GreaterOrEqual => x >= 0.0,
        })
    }
}

/// The variants of a problem (`[variants]`).
#[derive(Clone, Debug)]
pub struct VariantsSpec {
    /// In the order written.
    pub parameters: Vec<Varied>,
    /// What every variant's answers must be exactly, if anything.
    pub nice: Option<Nice>,
    /// What the quiz asks, in the order written (default: the natural frequencies).
    pub answers: Vec<Asked>,
    /// Conditions that skip a variant when they hold (`exclude = ["k_f*a == k_r*b"]`).
    pub exclude: Vec<Exclusion>,
    /// Keep only variants whose equations of motion are coupled (M or K not diagonal at
    /// the values): `coupled = true`.
    pub coupled: bool,
    /// Where the `title` value is written, if it is.
    pub title_span: Option<Range<usize>>,
    /// Where `[variants]` is.
    pub loc: Loc,
}

impl VariantsSpec {
    /// The number of combinations of values (at most `MAX_COMBINATIONS`).
    pub fn combinations(&self) -> u64 {
        self.parameters
            .iter()
            .map(|p| p.choices.len() as u64)
            .product()
    }

    /// The choice of every parameter in combination `index` (mixed radix, the first
    /// parameter varying slowest).
    pub fn combination(&self, mut index: u64) -> Vec<usize> {
        let mut out = vec![0; self.parameters.len()];
        for (i, p) in self.parameters.iter().enumerate().rev() {
            let n = p.choices.len() as u64;
            out[i] = (index % n) as usize;
            index /= n;
        }
        out
    }
}

/// The title of a variant: `Two masses (variant 07)`.
pub fn variant_title(title: &str, id: &str) -> String {
    format!("{title} (variant {id})")
}

/// A rational number as a terminating decimal (`3/2` is `1.5`), if it is one.
pub(crate) fn decimal(q: &Q) -> Option<String> {
    let mut den = q.denom();
    let (two, five) = (BigInt::from(2), BigInt::from(5));
    let (mut twos, mut fives) = (0u32, 0u32);
    while (&den % &two).is_zero() {
        den /= &two;
        twos += 1;
    }
    while (&den % &five).is_zero() {
        den /= &five;
        fives += 1;
    }
    if !den.is_one() {
        return None;
    }
    let places = twos.max(fives);
    let scaled = q.numer() * BigInt::from(10).pow(places) / q.denom();
    let negative = scaled < BigInt::zero();
    let digits = scaled.magnitude().to_string();
    let places = places as usize;
    let text = if places == 0 {
        digits
    } else {
        let digits = format!("{digits:0>width$}", width = places + 1);
        let (int, frac) = digits.split_at(digits.len() - places);
        format!("{int}.{frac}")
    };
    Some(if negative { format!("-{text}") } else { text })
}

/// A value of a range as read: its text, exact SI value, unit and its SI factor.
struct Read {
    loc: Loc,
    value: RatFunc,
    unit: Option<(String, RatFunc, units::Dims)>,
}

impl Reader<'_> {
    /// Read `[variants]` once the problem's parameters (and their dimensions) are known.
    pub(super) fn variants(
        &self,
        item: &DeItem,
        title: Option<&DeItem>,
        parameters: &[Parameter],
        coordinates: &[String],
    ) -> Result<VariantsSpec, Diagnostic> {
        let table = self.table(item, "variants")?;
        let mut spec = VariantsSpec {
            parameters: Vec::new(),
            nice: None,
            answers: vec![Asked::NaturalFrequencies],
            exclude: Vec::new(),
            coupled: false,
            title_span: title.map(|t| t.span()),
            loc: self.loc("variants", item),
        };
        let declared: Vec<&str> = parameters
            .iter()
            .filter(|p| !p.implicit)
            .map(|p| p.name.as_str())
            .collect();
        for (k, v) in Self::entries(table) {
            let name = k.get_ref().as_ref();
            let key = format!("variants.{name}");
            match name {
                "nice" => spec.nice = Some(self.nice(v, &key)?),
                "answers" => spec.answers = self.answers(v, &key)?,
                "exclude" => spec.exclude = self.exclusions(v, &key, parameters)?,
                "coupled" => match v.get_ref() {
                    DeValue::Boolean(b) => spec.coupled = *b,
                    _ => {
                        return Err(self
                            .err("`coupled` must be true or false", v.span(), &key)
                            .help("write coupled = true to skip variants whose M and K are both diagonal (uncoupled equations)"))
                    }
                },
                _ => {
                    let Some(p) = parameters.iter().find(|p| p.name == name && !p.implicit) else {
                        let what = if coordinates.iter().any(|c| c == name) {
                            format!("`{name}` is a coordinate, not a parameter")
                        } else {
                            format!("`{name}` is not a parameter")
                        };
                        let mut help = if declared.is_empty() {
                            "this problem has no parameters to vary (a model given by Matrix Market files is numbers only); declare them under [parameters] and use them in the system".to_string()
                        } else {
                            format!(
                                "[variants] varies parameters of [parameters] ({}) and has the options {}",
                                declared.join(", "),
                                OPTION_KEYS.join(" and ")
                            )
                        };
                        let known = declared.iter().copied().chain(OPTION_KEYS.iter().copied());
                        if let Some(c) = closest(name, known) {
                            help = format!("did you mean `{c}`? ({help})");
                        }
                        return Err(self.err(what, k.span(), &key).help(help));
                    };
                    let Some(value) = &p.value else {
                        return Err(self
                            .err(format!("`{name}` has no value in [parameters], so there is none to vary"), k.span(), &key)
                            .help(format!("give `{name}` a value in [parameters] (e.g. {name} = \"1 kg\"), or leave it out of [variants]")));
                    };
                    let pi = Var::symbol("pi");
                    let from: Vec<String> = value
                        .value
                        .symbols()
                        .into_iter()
                        .filter(|&s| s != pi)
                        .map(|s| format!("`{s}`"))
                        .collect();
                    if !from.is_empty() {
                        return Err(self
                            .err(
                                format!("`{name}` is derived from {} in [parameters] (`{name} = \"{}\"`), so it cannot be varied on its own", from.join(", "), value.text.trim()),
                                k.span(),
                                &key,
                            )
                            .help(format!("vary the parameters it is derived from ({}) instead: `{name}` follows them in every variant", from.join(", "))));
                    }
                    let choices = self.choices(v, &key, p)?;
                    spec.parameters.push(Varied {
                        name: name.to_string(),
                        var: p.var,
                        choices,
                        value_span: value.loc.span.clone(),
                        loc: self.loc(&key, v),
                    });
                    if spec.combinations() > MAX_COMBINATIONS {
                        return Err(self
                            .err(
                                format!(
                                    "[variants] describes {} combinations of values, more than the {MAX_COMBINATIONS} mdof searches",
                                    spec.combinations()
                                ),
                                v.span(),
                                &key,
                            )
                            .help("use a larger step or fewer values"));
                    }
                }
            }
        }
        if spec.parameters.is_empty() {
            return Err(self
                .err("[variants] varies no parameter", item.span(), "variants")
                .help(format!(
                    "give the values of a parameter, e.g. {} = {{ from = \"1 kg\", to = \"4 kg\", step = \"1 kg\" }} or [\"100 N/m\", \"200 N/m\"]",
                    declared.first().copied().unwrap_or("m")
                )));
        }
        Ok(spec)
    }

    fn nice(&self, item: &DeItem, key: &str) -> Result<Nice, Diagnostic> {
        let help = "write nice = \"rational\" (every omega^2 rational) or nice = \"factors\" (the frequency equation splits into linear factors over Q), or leave it out";
        match item.get_ref() {
            DeValue::String(s) if s.as_ref() == "rational" => Ok(Nice::Rational),
            DeValue::String(s) if s.as_ref() == "factors" => Ok(Nice::Factors),
            DeValue::String(s) => Err(self
                .err(format!("unknown criterion `{s}`"), item.span(), key)
                .help(help)),
            _ => Err(self
                .err("`nice` must be a string", item.span(), key)
                .help(help)),
        }
    }

    /// The conditions of `exclude`: `"LHS == RHS"` (or `!=`, `<`, `<=`, `>`, `>=`) in the
    /// problem's parameters.
    fn exclusions(
        &self,
        item: &DeItem,
        key: &str,
        parameters: &[Parameter],
    ) -> Result<Vec<Exclusion>, Diagnostic> {
        let help = "write exclude = [\"k_f*a == k_r*b\"]: a variant for which a condition holds is skipped (==, !=, <, <=, >, >= between expressions in the parameters)";
        let DeValue::Array(items) = item.get_ref() else {
            return Err(self
                .err("`exclude` must be a list of conditions", item.span(), key)
                .help(help));
        };
        let mut out = Vec::new();
        for (i, v) in items.iter().enumerate() {
            let at = format!("{key}[{i}]");
            let DeValue::String(text) = v.get_ref() else {
                return Err(self
                    .err("a condition of `exclude` must be a string", v.span(), &at)
                    .help(help));
            };
            let Some((op, relation, split)) = Relation::ALL
                .iter()
                .find_map(|(op, r)| text.find(op).map(|i| (*op, *r, i)))
            else {
                return Err(self
                    .err(format!("`{text}` compares nothing"), v.span(), &at)
                    .help(help));
            };
            let side = |s: &str| -> Result<RatFunc, Diagnostic> {
                let tree = mdof_algebra::parse::parse(s.trim()).map_err(|e| {
                    self.err(
                        format!("`{}` does not parse: {}", s.trim(), e.message),
                        v.span(),
                        &at,
                    )
                    .help(help)
                })?;
                mdof_algebra::canon::canonical(&tree, &mut |name, primes, span| match parameters
                    .iter()
                    .find(|p| p.name == name && primes == 0)
                {
                    Some(p) => Ok(p.var),
                    None => Err(mdof_algebra::parse::ExprError::new(
                        span,
                        format!("`{name}` is not a parameter"),
                    )),
                })
                .map_err(|e| {
                    self.err(format!("in `{text}`: {}", e.message), v.span(), &at)
                        .help(help)
                })
            };
            out.push(Exclusion {
                text: text.to_string(),
                lhs: side(&text[..split])?,
                relation,
                rhs: side(&text[split + op.len()..])?,
            });
        }
        Ok(out)
    }

    fn answers(&self, item: &DeItem, key: &str) -> Result<Vec<Asked>, Diagnostic> {
        let help = format!(
            "write answers = [\"natural_frequencies\", \"mode_shapes\"] (what may be asked: {})",
            Asked::NAMES.join(", ")
        );
        let DeValue::Array(items) = item.get_ref() else {
            return Err(self
                .err("`answers` must be a list", item.span(), key)
                .help(help));
        };
        let mut out = Vec::new();
        for v in items {
            let asked = match v.get_ref() {
                DeValue::String(s) => Asked::parse(s),
                _ => None,
            };
            match asked {
                Some(a) if !out.contains(&a) => out.push(a),
                Some(_) => {}
                None => {
                    let mut help = help.clone();
                    if let DeValue::String(s) = v.get_ref() {
                        if let Some(c) = closest(s, Asked::NAMES.iter().copied()) {
                            help = format!("did you mean `{c}`? ({help})");
                        }
                    }
                    return Err(self
                        .err("unknown entry of `answers`", v.span(), key)
                        .help(help));
                }
            }
        }
        if out.is_empty() {
            return Err(self.err("`answers` is empty", item.span(), key).help(help));
        }
        Ok(out)
    }

    /// The values of one parameter: a range table or a list.
    fn choices(&self, item: &DeItem, key: &str, p: &Parameter) -> Result<Vec<Choice>, Diagnostic> {
        let example = format!(
            "write {} = {{ from = \"1 kg\", to = \"4 kg\", step = \"1 kg\" }} or {} = [\"1 kg\", \"2 kg\"]",
            p.name, p.name
        );
        match item.get_ref() {
            DeValue::Table(t) => {
                for (k, _) in Self::entries(t) {
                    let name = k.get_ref().as_ref();
                    if !["from", "to", "step"].contains(&name) {
                        let mut help = "a range has from, to and step".to_string();
                        if let Some(c) = closest(name, ["from", "to", "step"].into_iter()) {
                            help = format!("did you mean `{c}`? ({help})");
                        }
                        return Err(self
                            .err(
                                format!("unknown key `{name}` in the range of `{}`", p.name),
                                k.span(),
                                &format!("{key}.{name}"),
                            )
                            .help(help));
                    }
                }
                let get = |name: &str| {
                    t.get(name).ok_or_else(|| {
                        self.err(
                            format!("the range of `{}` has no `{name}`", p.name),
                            item.span(),
                            key,
                        )
                        .help(example.clone())
                    })
                };
                let from = self.read_value(get("from")?, &format!("{key}.from"), p)?;
                let to = self.read_value(get("to")?, &format!("{key}.to"), p)?;
                let step = self.read_value(get("step")?, &format!("{key}.step"), p)?;
                self.allowed(&from, p)?;
                self.allowed(&to, p)?;
                self.range(&from, &to, &step, p)
            }
            DeValue::Array(items) => {
                if items.is_empty() {
                    return Err(self
                        .err(
                            format!("the list of values of `{}` is empty", p.name),
                            item.span(),
                            key,
                        )
                        .help(example));
                }
                let mut out: Vec<Choice> = Vec::new();
                // each value's place in `out`, so that a repeat is found in constant time
                let mut seen: std::collections::HashMap<RatFunc, usize> =
                    std::collections::HashMap::new();
                for (i, v) in items.iter().enumerate() {
                    let read = self.read_value(v, &format!("{key}[{i}]"), p)?;
                    self.allowed(&read, p)?;
                    let text = self.source.text[v.span()].to_string();
                    let text = match v.get_ref() {
                        DeValue::String(s) => s.to_string(),
                        _ => text,
                    };
                    if let Some(&j) = seen.get(&read.value) {
                        return Err(self
                            .err(
                                if text == out[j].text {
                                    format!(
                                        "`{text}` is listed twice: `{key}[{j}]` and `{key}[{i}]`"
                                    )
                                } else {
                                    format!("`{text}` is the value `{}` again", out[j].text)
                                },
                                v.span(),
                                &format!("{key}[{i}]"),
                            )
                            .help("list each value once: variants differ in their values"));
                    }
                    seen.insert(read.value.clone(), out.len());
                    out.push(Choice {
                        text,
                        value: read.value,
                    });
                }
                Ok(out)
            }
            _ => Err(self
                .err(
                    format!("the values of `{}` must be a range or a list", p.name),
                    item.span(),
                    key,
                )
                .help(example)),
        }
    }

    /// One quantity of a range or a list: a number (with a unit when the parameter has one)
    /// whose unit has the parameter's dimension.
    fn read_value(&self, item: &DeItem, key: &str, p: &Parameter) -> Result<Read, Diagnostic> {
        let mut symbols = Symbols::new(Vec::new());
        let unit_help = match &p.unit {
            Some(u) => format!(
                "write it as a number and a unit like `{}`'s, e.g. \"2 {u}\"",
                p.name
            ),
            None => format!("write a number, as `{}` is written in [parameters]", p.name),
        };
        if let DeValue::String(text) = item.get_ref() {
            self.plain_number(text, item, key, &unit_help)?;
        }
        let (e, unit) = self.quantity(item, key, Context::Parameter, &mut symbols)?;
        let pi = Var::symbol("pi");
        if e.value.symbols().iter().any(|&s| s != pi) || !symbols.implicit.is_empty() {
            return Err(self
                .err(
                    "a value of a variant is a number, not an expression",
                    item.span(),
                    key,
                )
                .help(unit_help));
        }
        let unit = match unit {
            Some(u) => {
                let parsed = units::parse_unit(&u).map_err(|err| {
                    self.err(err.message, item.span(), key)
                        .help(unit_help.clone())
                })?;
                let dimension = super::dimensions::Dimension::of_unit(parsed.dims);
                if let Some(d) = &p.dimension {
                    if d.0[..3] != dimension.0[..3] {
                        return Err(self
                            .err(
                                format!(
                                    "`{u}` is the unit of {}, but `{}` is {}",
                                    dimension.describe(),
                                    p.name,
                                    d.describe()
                                ),
                                e.loc.span.clone(),
                                key,
                            )
                            .help(unit_help));
                    }
                }
                Some((u, parsed.factor, parsed.dims))
            }
            None => {
                let dimensioned = p.dimension.as_ref().is_some_and(|d| !d.is_dimensionless());
                if p.unit.is_some() && dimensioned {
                    return Err(self
                        .err(
                            format!(
                                "this value has no unit, but `{}` is {}",
                                p.name,
                                p.dimension.as_ref().expect("dimensioned").describe()
                            ),
                            item.span(),
                            key,
                        )
                        .help(unit_help));
                }
                None
            }
        };
        let what = format!("this value of `{}`", p.name);
        let x = e.value.eval_f64(&|_| None);
        self.representable(&e.value, x, f64::MAX, &what, item.span(), key)?;
        Ok(Read {
            loc: e.loc,
            value: e.value,
            unit,
        })
    }

    /// A value of a variant as text is a decimal number, with a unit or not: not an
    /// expression (`"2*3"`), nor a fraction, which is refused with its decimal if it has one.
    fn plain_number(
        &self,
        text: &str,
        item: &DeItem,
        key: &str,
        unit_help: &str,
    ) -> Result<(), Diagnostic> {
        let number = match units::split_quantity(text) {
            Some((end, _)) => &text[..end],
            None => text,
        };
        let number = number.trim();
        let decimal_number =
            |t: &str| mdof_algebra::parse::parse_decimal(t.trim_start_matches(['+', '-']));
        if decimal_number(number).is_some() {
            return Ok(());
        }
        // a fraction `1/3 kg`: its decimal, when it has one
        let fraction = number.split_once('/').and_then(|(a, b)| {
            let b_end = b
                .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == ' '))
                .unwrap_or(b.len());
            let (b, unit) = b.split_at(b_end);
            let (a, b) = (decimal_number(a.trim())?, decimal_number(b.trim())?);
            let negative = number.trim_start().starts_with('-');
            let q = (!b.is_zero()).then(|| &a * &b.recip())?;
            Some((if negative { -q } else { q }, unit.trim().to_string()))
        });
        let (message, help) = match fraction {
            Some((q, unit)) => {
                let unit = if unit.is_empty() {
                    String::new()
                } else {
                    format!(" {unit}")
                };
                let help = match decimal(&q) {
                    Some(d) => format!("write the decimal, \"{d}{unit}\""),
                    None => format!(
                        "{} has no decimal form (a variant's file writes its values as decimals): choose values that have one, such as \"0.25{unit}\" or \"0.5{unit}\"",
                        text.trim()
                    ),
                };
                (
                    "a value of a variant is a decimal number, not a fraction",
                    help,
                )
            }
            None => (
                "a value of a variant is a number, not an expression",
                unit_help.to_string(),
            ),
        };
        Err(self.err(message, item.span(), key).help(help))
    }

    /// A value a parameter cannot take: a mass, stiffness, inertia, length or other
    /// quantity that is positive by nature, zero or negative (a damping coefficient,
    /// negative), when the parameter's own value is positive.
    fn allowed(&self, value: &Read, p: &Parameter) -> Result<(), Diagnostic> {
        let x = value.value.eval_f64(&|_| None);
        let (Some(d), Some(own)) = (&p.dimension, &p.value) else {
            return Ok(());
        };
        let own_positive = own.value.eval_f64(&|_| None).is_some_and(|x| x > 0.0);
        let Some(x) = x else {
            return Ok(());
        };
        let Some(what) = d.name() else {
            return Ok(());
        };
        let zero_allowed = match what {
            "a mass"
            | "a stiffness"
            | "a torsional stiffness"
            | "a moment of inertia"
            | "a length"
            | "an area"
            | "a volume"
            | "a second moment of area"
            | "a pressure or modulus"
            | "a flexural rigidity"
            | "a density"
            | "a mass per length" => false,
            "a damping coefficient" | "a torsional damping coefficient" => true,
            _ => return Ok(()),
        };
        if !own_positive || x > 0.0 || (zero_allowed && x == 0.0) {
            return Ok(());
        }
        let (is, must) = if x == 0.0 {
            ("zero", "positive")
        } else if zero_allowed {
            ("negative", "zero or positive")
        } else {
            ("negative", "positive")
        };
        Err(self
            .err(
                format!(
                    "this value of `{}` is {is}, but `{}` is {what}, which is {must}",
                    p.name, p.name
                ),
                value.loc.span.clone(),
                &value.loc.key,
            )
            .help(format!(
                "give `{}` values a physical system can have (its value in [parameters] is {})",
                p.name,
                own.text.trim()
            )))
    }

    /// The values from, from + step, ... up to to, written in the unit of `from`.
    fn range(
        &self,
        from: &Read,
        to: &Read,
        step: &Read,
        p: &Parameter,
    ) -> Result<Vec<Choice>, Diagnostic> {
        let ratio = |a: &RatFunc, b: &RatFunc, at: &Read, what: &str| {
            a.div(b).and_then(|r| r.as_constant()).ok_or_else(|| {
                self.err(
                    format!("the {what} is not a rational multiple of `from`'s unit"),
                    at.loc.span.clone(),
                    &at.loc.key,
                )
                .help("write from, to and step in one unit")
            })
        };
        let zero = RatFunc::zero();
        let step_sign = step.value.eval_f64(&|_| None).unwrap_or(0.0);
        if step.value == zero || step_sign <= 0.0 {
            return Err(self
                .err(
                    format!("the step of `{}` is not positive", p.name),
                    step.loc.span.clone(),
                    &step.loc.key,
                )
                .help("a range goes up from `from` to `to` by a positive step"));
        }
        let span = to.value.sub(&from.value);
        let count = if span == zero {
            Q::zero()
        } else {
            ratio(&span, &step.value, step, "step")?
        };
        if count.is_negative() {
            return Err(self
                .err(
                    format!("the range of `{}` is empty: `to` is below `from`", p.name),
                    to.loc.span.clone(),
                    &to.loc.key,
                )
                .help("give `to` at least `from`; a range goes upwards"));
        }
        let count = count.floor().to_integer() + BigInt::one();
        if count > BigInt::from(MAX_COMBINATIONS) {
            return Err(self
                .err(
                    format!("the range of `{}` has {count} values, more than the {MAX_COMBINATIONS} mdof searches", p.name),
                    step.loc.span.clone(),
                    &step.loc.key,
                )
                .help("use a larger step"));
        }
        let count: u64 = count.try_into().expect("below the cap");
        let (unit_text, unit_factor) = match &from.unit {
            Some((u, f, _)) => (format!(" {u}"), f.clone()),
            None => (String::new(), RatFunc::one()),
        };
        let mut out = Vec::with_capacity(count as usize);
        for i in 0..count {
            let value = from
                .value
                .add(&step.value.scale(&Q::from_integer(i.into())));
            let number = ratio(&value, &unit_factor, step, "step")?;
            let Some(digits) = decimal(&number) else {
                return Err(self
                    .err(
                        format!(
                            "the value {number}{unit_text} of the range of `{}` is not a decimal number",
                            p.name
                        ),
                        step.loc.span.clone(),
                        &step.loc.key,
                    )
                    .help("write from, to and step in one unit"));
            };
            out.push(Choice {
                text: format!("{digits}{unit_text}"),
                value,
            });
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimals_are_exact() {
        let q = |n: i64, d: i64| Q::new(n.into(), d.into());
        assert_eq!(decimal(&q(3, 2)).as_deref(), Some("1.5"));
        assert_eq!(decimal(&q(-1, 8)).as_deref(), Some("-0.125"));
        assert_eq!(decimal(&q(7, 1)).as_deref(), Some("7"));
        assert_eq!(decimal(&q(1, 20)).as_deref(), Some("0.05"));
        assert_eq!(decimal(&q(1, 3)), None);
    }
}
