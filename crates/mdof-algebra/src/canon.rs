//! From expression trees to canonical rational functions, with guards that refuse
//! expressions too large to expand.

use crate::elementary;
use crate::parse::{Expr, ExprError, ExprKind};
use crate::poly::Q;
use crate::ratfunc::RatFunc;
use crate::var::Var;
use num_traits::{Signed, ToPrimitive};
use std::ops::Range;

/// Parses problem-file syntax and canonicalises it, every name a symbol and `'` marking
/// time derivatives (`x1'` is the symbol `x1'`).
///
/// ```
/// use mdof_algebra::RatFunc;
/// let f: RatFunc = "(a^2 - b^2)/(a - b)".parse().expect("valid expression");
/// assert_eq!(f.to_string(), "a + b");
/// assert_eq!("1/2*m*x'^2".parse::<RatFunc>().unwrap().to_string(), "m*x'^2/2");
/// assert!("1/(a - a)".parse::<RatFunc>().is_err());
/// ```
impl std::str::FromStr for RatFunc {
    type Err = ExprError;

    fn from_str(s: &str) -> Result<RatFunc, ExprError> {
        let tree = crate::parse::parse(s)?;
        canonical(&tree, &mut |name, primes, _| {
            Ok(Var::symbol(&format!(
                "{name}{}",
                "'".repeat(primes as usize)
            )))
        })
    }
}

/// The most terms an expanded intermediate may hold.
pub const MAX_TERMS: usize = 200_000;
/// The largest integer exponent accepted.
pub const MAX_EXPONENT: i64 = 100;

/// Resolves a symbol with its number of primes to a variable, or refuses it.
pub type Resolver<'a> = dyn FnMut(&str, u32, Range<usize>) -> Result<Var, ExprError> + 'a;

/// The canonical form of an expression tree, each symbol resolved by `resolve`; an error
/// at the sub-expression that fails (unknown function, division by zero, too large).
pub fn canonical(e: &Expr, resolve: &mut Resolver) -> Result<RatFunc, ExprError> {
    let value = match &e.kind {
        ExprKind::Number(q) => RatFunc::constant(q.clone()),
        ExprKind::Symbol(name, primes) => RatFunc::var(resolve(name, *primes, e.span.clone())?),
        ExprKind::Neg(a) => canonical(a, resolve)?.neg(),
        ExprKind::Add(a, b) => {
            let (x, y) = (canonical(a, resolve)?, canonical(b, resolve)?);
            x.add(&y)
        }
        ExprKind::Sub(a, b) => {
            let (x, y) = (canonical(a, resolve)?, canonical(b, resolve)?);
            x.sub(&y)
        }
        ExprKind::Mul(a, b) => {
            let (x, y) = (canonical(a, resolve)?, canonical(b, resolve)?);
            guard_product(&x, &y, e)?;
            x.mul(&y)
        }
        ExprKind::Div(a, b) => {
            let (x, y) = (canonical(a, resolve)?, canonical(b, resolve)?);
            guard_product(&x, &y, e)?;
            x.div(&y).ok_or_else(|| {
                ExprError::new(b.span.clone(), "division by zero")
                    .with_help("this divisor simplifies to 0")
            })?
        }
        ExprKind::Pow(a, b) => {
            let base = canonical(a, resolve)?;
            let exponent = canonical(b, resolve)?;
            power(&base, &exponent, e, b)?
        }
        ExprKind::Call(name, a) => {
            let arg = canonical(a, resolve)?;
            match name.as_str() {
                "sin" => elementary::sin(&arg),
                "cos" => elementary::cos(&arg),
                "tan" => elementary::sin(&arg)
                    .div(&elementary::cos(&arg))
                    .ok_or_else(|| {
                        ExprError::new(e.span.clone(), "tan is undefined here (cos = 0)")
                    })?,
                "sqrt" => {
                    if arg.as_constant().is_some_and(|c| c.is_negative()) {
                        return Err(ExprError::new(
                            a.span.clone(),
                            "square root of a negative number",
                        ));
                    }
                    elementary::sqrt(&arg)
                }
                "exp" => elementary::exp(&arg),
                _ => {
                    return Err(ExprError::new(
                        e.span.clone(),
                        format!("unknown function `{name}`"),
                    ))
                }
            }
        }
    };
    if value.num().len() + value.den().len() > MAX_TERMS {
        return Err(too_large(e));
    }
    Ok(value)
}

fn too_large(e: &Expr) -> ExprError {
    ExprError::new(
        e.span.clone(),
        format!("this expression expands to more than {MAX_TERMS} terms"),
    )
    .with_help("introduce a parameter for a repeated sub-expression, or lower the powers")
}

/// An upper bound on the terms of the numerator or denominator of `base^n`: a polynomial of
/// t terms to the n-th power has at most t^n terms and at most C(n + t - 1, t - 1), the
/// number of ways to share the power among the terms ((a + 1)^20 has 21).
fn power_terms(base: &RatFunc, n: u64) -> f64 {
    let t = base.num().len().max(base.den().len()).max(1) as f64;
    let naive = t.powi(n.min(64) as i32);
    // C(n + t - 1, t - 1) = prod_{i=1}^{t-1} (n + i) / i, in floating point
    let mut shared = 1.0f64;
    for i in 1..(t as u64) {
        shared *= (n + i) as f64 / i as f64;
        if shared > naive {
            break;
        }
    }
    naive.min(shared)
}

fn guard_product(x: &RatFunc, y: &RatFunc, e: &Expr) -> Result<(), ExprError> {
    let size = |f: &RatFunc| f.num().len().max(f.den().len()) as f64;
    if size(x) * size(y) > MAX_TERMS as f64 * 4.0 {
        return Err(too_large(e));
    }
    Ok(())
}

fn power(base: &RatFunc, exponent: &RatFunc, e: &Expr, b: &Expr) -> Result<RatFunc, ExprError> {
    let Some(q) = exponent.as_constant() else {
        return Err(
            ExprError::new(b.span.clone(), "the exponent must be a number")
                .with_help("write exp(x) for e^x; powers like x^n need a numeric n"),
        );
    };
    let two = Q::from_integer(2.into());
    let (n, half) = if q.is_integer() {
        (q.to_integer(), false)
    } else if (&q * &two).is_integer() {
        ((&q * &two).to_integer(), true)
    } else {
        return Err(
            ExprError::new(b.span.clone(), format!("the exponent {q} is not supported"))
                .with_help("use integer powers, or halves for square roots (x^(1/2) = sqrt(x))"),
        );
    };
    let n = n
        .to_i64()
        .filter(|n| n.abs() <= MAX_EXPONENT)
        .ok_or_else(|| {
            ExprError::new(
                b.span.clone(),
                format!("the exponent is larger than {MAX_EXPONENT}"),
            )
        })?;
    if power_terms(base, n.unsigned_abs()) > MAX_TERMS as f64 * 4.0 {
        return Err(too_large(e));
    }
    let root = if half {
        if base.as_constant().is_some_and(|c| c.is_negative()) {
            return Err(ExprError::new(
                e.span.clone(),
                "square root of a negative number",
            ));
        }
        elementary::sqrt(base)
    } else {
        base.clone()
    };
    root.pow(n)
        .ok_or_else(|| ExprError::new(e.span.clone(), "zero raised to a negative power"))
}
