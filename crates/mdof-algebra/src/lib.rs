//! The exact symbolic layer: expressions, their parser, canonical rational functions
//! over Q (with kernels for sin, cos, sqrt, exp), calculus, exact matrices,
//! factorisation and printing. It imports nothing from the layers above it.
//!
//! The modules, one concern each (after SymPy's `polys` package):
//!
//! - work budgets: [`budget`] (every exact operation below charges it); where a run's time
//!   goes: [`stopwatch`] (`MDOF_TIMINGS=1`);
//! - numbers and variables: [`rational`] (Q), [`var`] (interned symbols and kernels);
//! - polynomials: [`poly`] (sparse multivariate, dense univariate), `galois` (dense
//!   over GF(p)), [`gcd`], `sqfree` (Yun), `rootisolation` (Sturm sequences),
//!   `rational_roots` (p-adic and parametric), `search` (every factor of degree 1 or 2
//!   with parameters: homogeneity, Kronecker substitution, p-adic lifting), [`factor`]
//!   (the driver);
//! - expressions: [`ratfunc`] (canonical rational functions), [`elementary`]
//!   (sin, cos, exp, sqrt), [`parse`], [`canon`] (trees to canonical forms),
//!   [`complex`] (exact `re + j im`),
//!   [`calculus`], [`matrix`], [`print`](mod@print).
//!
//! Values behave like numbers: `+ - *` by reference or by value, division by a
//! [`NonZeroQ`](rational::NonZeroQ) (division by an expression that may be zero is
//! [`RatFunc::div`], which returns an `Option`), `Display` in the problem-file syntax
//! and `FromStr` for [`RatFunc`].
//!
//! ```
//! use mdof_algebra::matrix::Matrix;
//! use mdof_algebra::{RatFunc, Var};
//!
//! let k: RatFunc = "k".parse().unwrap();
//! let m: RatFunc = "m".parse().unwrap();
//! let lambda = RatFunc::var(Var::symbol("lambda"));
//! // two equal masses on three equal springs
//! let pencil = Matrix::from_rows(vec![
//!     vec![&k * RatFunc::int(2) - &m * &lambda, -&k],
//!     vec![-&k, &k * RatFunc::int(2) - &m * &lambda],
//! ]);
//! let det = pencil.det();
//! assert_eq!(det.to_string(), "3*k^2 - 4*k*lambda*m + lambda^2*m^2");
//! let roots = mdof_algebra::factor::factor(&det, Var::symbol("lambda")).exact_roots();
//! let roots: Vec<String> = roots.iter().map(|(r, _)| r.to_string()).collect();
//! assert_eq!(roots, ["k/m", "3*k/m"]);
//! ```

#![warn(missing_docs)]

pub mod budget;
pub mod calculus;
pub mod canon;
pub mod complex;
pub mod elementary;
pub mod factor;
mod galois;
pub mod gcd;
mod hash;
pub mod matrix;
mod ops;
pub mod parse;
pub mod poly;
pub mod print;
pub mod ratfunc;
pub mod rational;
mod rational_roots;
mod rootisolation;
mod search;
mod sqfree;
pub mod stopwatch;
pub mod trig;
pub mod var;

pub use poly::{Monomial, Poly, Q};
pub use ratfunc::RatFunc;
pub use var::Var;
