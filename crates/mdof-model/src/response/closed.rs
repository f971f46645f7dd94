//! The receptances in closed form, exactly in the parameters and `omega`, with `j` the
//! imaginary unit: by the direct route, `H_ki = det(Z with column k replaced by b_i) / det Z`
//! (Cramer's rule; for a unit force at coordinate l the cofactor of Z), and by the modal
//! route, the partial-fraction sum over modes `phi_k^(r) (phi^(r)T b) / (k_r - omega^2 m_r +
//! j omega c_r)`. Each ratio is simplified: real denominators cleared, common factors
//! cancelled, the denominator's leading coefficient positive.

use faer::c64;
use mdof_algebra::calculus::substitute;
use mdof_algebra::complex::Complex;
use mdof_algebra::factor::{self, Factorisation};
use mdof_algebra::gcd::{gcd_all, lcm};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{print, Poly, RatFunc, Var};
use std::collections::HashMap;

/// Up to this many coordinates the closed forms are formed.
pub const EXACT_RESPONSE_DOF: usize = 4;

/// The imaginary unit's symbol in closed forms.
pub(crate) fn unit() -> Var {
    Var::symbol("j")
}

/// The frequency's symbol.
pub fn omega() -> Var {
    Var::symbol("omega")
}

/// A ratio of complex polynomials.
#[derive(Clone, Debug, PartialEq)]
pub struct Ratio {
    /// The numerator, a polynomial in omega (and the parameters) with complex coefficients.
    pub num: Complex,
    /// The denominator, likewise.
    pub den: Complex,
}

fn parts(c: &Complex) -> [&RatFunc; 2] {
    [&c.re, &c.im]
}

fn map(c: &Complex, f: impl Fn(&RatFunc) -> RatFunc) -> Complex {
    Complex::new(f(&c.re), f(&c.im))
}

impl Ratio {
    /// num/den simplified; None when den is zero.
    pub(crate) fn new(num: Complex, den: Complex) -> Option<Ratio> {
        Ratio::simplified(num, den, true)
    }

    /// num/den with common factors cancelled but the scale kept (a modal term keeps its
    /// modal mass, stiffness and damping in the denominator).
    pub(crate) fn scaled(num: Complex, den: Complex) -> Option<Ratio> {
        Ratio::simplified(num, den, false)
    }

    fn simplified(num: Complex, den: Complex, content: bool) -> Option<Ratio> {
        if den.is_zero() {
            return None;
        }
        if num.is_zero() {
            return Some(Ratio {
                num,
                den: Complex::one(),
            });
        }
        // clear the parts' denominators
        let all: Vec<&RatFunc> = parts(&num).into_iter().chain(parts(&den)).collect();
        let l = all.iter().fold(Poly::one(), |l, x| lcm(&l, x.den()));
        let l = RatFunc::from(l);
        let (num, den) = (map(&num, |x| x.mul(&l)), map(&den, |x| x.mul(&l)));
        // cancel the common factor of the four polynomials
        let polys: Vec<&Poly> = parts(&num)
            .into_iter()
            .chain(parts(&den))
            .filter(|x| !x.is_zero())
            .map(|x| x.num())
            .collect();
        let g = gcd_all(polys.iter().copied());
        let (mut num, mut den) = if g.is_one() || g.is_zero() {
            (num, den)
        } else {
            let g = RatFunc::from(g);
            let d = |x: &RatFunc| x.div(&g).unwrap_or_else(|| x.clone());
            (map(&num, d), map(&den, d))
        };
        // the denominator's first non-zero part starts, in its lowest power of omega, with
        // a positive coefficient (k - m omega^2 + j c omega)
        let lead = if den.re.is_zero() { &den.im } else { &den.re };
        let low = lead
            .num()
            .coefficients_in(omega())
            .into_iter()
            .find(|p| !p.is_zero())
            .unwrap_or_else(Poly::one);
        let negative = low.leading_coeff() < mdof_algebra::Q::from_integer(0.into());
        let mut k = if content {
            lead.num().content().recip()
        } else {
            mdof_algebra::Q::from_integer(1.into())
        };
        if negative {
            k = -k;
        }
        if k != mdof_algebra::Q::from_integer(1.into()) {
            let k = RatFunc::constant(k);
            num = num.scale(&k);
            den = den.scale(&k);
        }
        Some(Ratio { num, den })
    }

    /// The value as one rational function in `j`.
    pub fn ratfunc(&self) -> RatFunc {
        let j = unit();
        self.num
            .to_ratfunc(j)
            .div(&self.den.to_ratfunc(j))
            .unwrap_or_default()
    }

    /// In the problem-file syntax, `j` the imaginary unit.
    pub fn text(&self) -> String {
        let n = complex_text(&self.num);
        if self.den == Complex::one() {
            return n;
        }
        let n = if terms(&self.num) > 1 {
            format!("({n})")
        } else {
            n
        };
        format!("{n}/({})", complex_text(&self.den))
    }

    /// The ratio with parameter values substituted exactly; None if the denominator vanishes.
    pub(crate) fn substitute(&self, values: &HashMap<Var, RatFunc>) -> Option<Ratio> {
        let s = |c: &Complex| map(c, |x| substitute(x, values));
        Ratio::new(s(&self.num), s(&self.den))
    }

    /// Its value at omega = `w` (rad/s) and the parameter values; None where one is missing.
    pub(crate) fn eval(&self, w: f64, value: &dyn Fn(Var) -> Option<f64>) -> Option<c64> {
        let o = omega();
        let at = |v: Var| if v == o { Some(w) } else { value(v) };
        let (nr, ni) = self.num.eval_f64(&at)?;
        let (dr, di) = self.den.eval_f64(&at)?;
        let d = c64::new(dr, di);
        (d.norm() > 0.0).then(|| c64::new(nr, ni) / d)
    }
}

/// How many terms a complex polynomial prints with.
fn terms(c: &Complex) -> usize {
    parts(c)
        .iter()
        .filter(|x| !x.is_zero())
        .map(|x| x.num().len())
        .sum()
}

/// A real part in the problem-file syntax, grouped by ascending powers of omega
/// (`k1*k2 - (k1*m2 + k2*m1 + k2*m2)*omega^2 + m1*m2*omega^4`).
pub(crate) fn text(x: &RatFunc) -> String {
    let w = omega();
    if !x.den().is_constant() || !x.depends_on(w) {
        return print::text(x);
    }
    let zero = mdof_algebra::Q::from_integer(0.into());
    let d = RatFunc::from(x.den().clone());
    let mut out = String::new();
    let mut push = |negative: bool, term: &str| match (out.is_empty(), negative) {
        (true, false) => out.push_str(term),
        (true, true) => {
            out.push('-');
            out.push_str(term);
        }
        (false, false) => {
            out.push_str(" + ");
            out.push_str(term);
        }
        (false, true) => {
            out.push_str(" - ");
            out.push_str(term);
        }
    };
    for (p, c) in x.num().coefficients_in(w).iter().enumerate() {
        if c.is_zero() {
            continue;
        }
        let c = RatFunc::from(c.clone()).div(&d).unwrap_or_default();
        let body = print::text(&c);
        if p == 0 {
            // a flat sum: its signs stand as they are
            match body.strip_prefix('-') {
                Some(rest) => push(true, rest),
                None => push(false, &body),
            }
            continue;
        }
        let power = if p == 1 {
            "omega".to_string()
        } else {
            format!("omega^{p}")
        };
        let (negative, body) = if c.num().len() == 1 {
            match body.strip_prefix('-') {
                Some(rest) => (true, rest.to_string()),
                None => (false, body),
            }
        } else if c.num().terms().iter().all(|t| t.1 < zero) {
            (true, format!("({})", print::text(&c.neg())))
        } else {
            (false, format!("({body})"))
        };
        let term = if body == "1" {
            power
        } else {
            format!("{body}*{power}")
        };
        push(negative, &term);
    }
    out
}

/// `re + j*(im)`, in the problem-file syntax (it parses back, `j` a symbol).
pub fn complex_text(c: &Complex) -> String {
    let re = text(&c.re);
    if c.im.is_zero() {
        return re;
    }
    let im = text(&c.im);
    // one term, or one product such as `(c1 + c2)*omega`: no brackets round it after j
    let single = c.im.num().len() == 1 || !top_level_sum(&im);
    let (negative, body) = match im.strip_prefix('-') {
        Some(rest) if single => (true, rest.to_string()),
        _ => (false, im),
    };
    let body = if single {
        let numeric = body.chars().next().is_some_and(|c| c.is_ascii_digit());
        match body.split_once('*') {
            _ if body == "1" => "j".to_string(),
            Some((n, rest)) if numeric && !n.contains('/') => format!("{n}*j*{rest}"),
            None if numeric && !body.contains('/') => format!("{body}*j"),
            _ => format!("j*{body}"),
        }
    } else {
        format!("j*({body})")
    };
    match (c.re.is_zero(), negative) {
        (true, false) => body,
        (true, true) => format!("-{body}"),
        (false, false) => format!("{re} + {body}"),
        (false, true) => format!("{re} - {body}"),
    }
}

/// Whether printed text is a sum or difference at its top level (a leading sign aside):
/// `a + b` and `(a + b)/c - d` are, `(c1 + c2)*omega` and `-k*(a - b)` are not.
fn top_level_sum(s: &str) -> bool {
    let mut depth = 0i32;
    let mut previous = None;
    for (i, c) in s.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            // a sign after an operator belongs to its operand (`x^-1`, `a*-b`)
            '+' | '-' if depth == 0 && i > 0 && !matches!(previous, Some('*' | '/' | '^')) => {
                return true
            }
            _ => {}
        }
        if c != ' ' {
            previous = Some(c);
        }
    }
    false
}

/// A sum of ratios: one for the direct route, one per mode for the modal route.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct ClosedForm {
    /// The terms of the sum (none for zero).
    pub terms: Vec<Ratio>,
}

impl ClosedForm {
    /// In the problem-file syntax, term by term.
    pub fn text(&self) -> String {
        if self.terms.is_empty() {
            return "0".into();
        }
        let mut out = String::new();
        for (i, t) in self.terms.iter().enumerate() {
            let s = t.text();
            match (i, s.strip_prefix('-')) {
                (0, _) => out.push_str(&s),
                (_, Some(rest)) if !s.starts_with("-(") || terms(&t.num) == 1 => {
                    out.push_str(" - ");
                    out.push_str(rest);
                }
                _ => {
                    out.push_str(" + ");
                    out.push_str(&s);
                }
            }
        }
        out
    }

    /// The sum as one ratio.
    pub fn combined(&self) -> Option<Ratio> {
        let mut acc = Ratio {
            num: Complex::zero(),
            den: Complex::one(),
        };
        for t in &self.terms {
            acc = Ratio::new(
                acc.num.mul(&t.den).add(&t.num.mul(&acc.den)),
                acc.den.mul(&t.den),
            )?;
        }
        Some(acc)
    }

    /// The sum as one rational function, `j` a symbol.
    pub fn ratfunc(&self) -> RatFunc {
        self.terms
            .iter()
            .fold(RatFunc::zero(), |s, t| s.add(&t.ratfunc()))
    }

    /// The closed form with parameter values substituted exactly, vanishing terms dropped.
    pub(crate) fn substitute(&self, values: &HashMap<Var, RatFunc>) -> Option<ClosedForm> {
        let terms = self
            .terms
            .iter()
            .map(|t| t.substitute(values))
            .collect::<Option<Vec<Ratio>>>()?;
        Some(ClosedForm {
            terms: terms.into_iter().filter(|t| !t.num.is_zero()).collect(),
        })
    }

    /// Its value at omega = `w` (rad/s) and the parameter values.
    pub(crate) fn eval(&self, w: f64, value: &dyn Fn(Var) -> Option<f64>) -> Option<c64> {
        self.terms
            .iter()
            .try_fold(c64::new(0.0, 0.0), |s, t| Some(s + t.eval(w, value)?))
    }

    /// The two sums are the same function (cross-multiplied, exactly).
    pub(crate) fn same(&self, other: &ClosedForm) -> Option<bool> {
        let (a, b) = (self.combined()?, other.combined()?);
        Some(a.num.mul(&b.den).sub(&b.num.mul(&a.den)).is_zero())
    }

    /// The printed length, for the presentability rule.
    pub fn chars(&self) -> usize {
        self.text().len()
    }
}

/// The impedance `Z(omega) = K - omega^2 M + j omega C`.
pub(crate) fn impedance(m: &Matrix, c: &Matrix, k: &Matrix) -> Vec<Vec<Complex>> {
    let w = RatFunc::var(omega());
    let w2 = w.mul(&w);
    let n = m.rows();
    (0..n)
        .map(|a| {
            (0..n)
                .map(|b| Complex::new(k.get(a, b).sub(&w2.mul(m.get(a, b))), w.mul(c.get(a, b))))
                .collect()
        })
        .collect()
}

fn as_matrix(z: &[Vec<Complex>]) -> Matrix {
    let j = unit();
    Matrix::from_fn(z.len(), z.len(), |a, b| z[a][b].to_ratfunc(j))
}

/// The direct route's closed forms.
#[derive(Clone, Debug)]
pub struct Direct {
    /// Z(omega) = K - omega^2 M + j omega C.
    pub impedance: Vec<Vec<Complex>>,
    /// det Z.
    pub det: Complex,
    /// det Z factored over the rationals in omega, when it is real (undamped) and factors.
    pub factored: Option<Factorisation>,
    /// `[output][input]`.
    pub(crate) frf: Vec<Vec<ClosedForm>>,
}

/// `det(Z with column k replaced by b) / det Z` simplified.
fn cramer(zm: &Matrix, det: &Complex, k: usize, b: &[Complex]) -> Option<Ratio> {
    let j = unit();
    let mut zk = zm.clone();
    for (a, x) in b.iter().enumerate() {
        zk.set(a, k, x.to_ratfunc(j));
    }
    let num = Complex::from_ratfunc(&zk.det(), j)?;
    Ratio::new(num, det.clone())
}

/// The receptances of each output to each excitation by Cramer's rule over det Z; None when
/// det Z is zero or an entry has no complex form.
pub(crate) fn direct(
    m: &Matrix,
    c: &Matrix,
    k: &Matrix,
    excitations: &[Vec<Complex>],
    outputs: &[usize],
) -> Option<Direct> {
    let z = impedance(m, c, k);
    let zm = as_matrix(&z);
    let det = Complex::from_ratfunc(&zm.det(), unit())?;
    if det.is_zero() {
        return None;
    }
    let factored = det
        .is_real()
        .then(|| factor::factor(&det.re, omega()))
        .filter(|f| f.factors.len() > 1 || f.factors.iter().any(|x| x.multiplicity > 1));
    let frf = outputs
        .iter()
        .map(|&o| {
            excitations
                .iter()
                .map(|b| {
                    cramer(&zm, &det, o, b).map(|r| ClosedForm {
                        terms: if r.num.is_zero() { Vec::new() } else { vec![r] },
                    })
                })
                .collect::<Option<Vec<ClosedForm>>>()
        })
        .collect::<Option<Vec<Vec<ClosedForm>>>>()?;
    Some(Direct {
        impedance: z,
        det,
        factored,
        frf,
    })
}

/// The steady-state amplitude `X_k = det(Z with column k replaced by F) / det Z`.
pub(crate) fn amplitude(direct: &Direct, k: usize, load: &[Complex]) -> Option<ClosedForm> {
    let zm = as_matrix(&direct.impedance);
    let r = cramer(&zm, &direct.det, k, load)?;
    Some(ClosedForm {
        terms: if r.num.is_zero() { Vec::new() } else { vec![r] },
    })
}

/// The modal route's closed forms.
#[derive(Clone, Debug)]
pub struct Modal {
    /// m_r = phi_r^T M phi_r.
    pub mass: Vec<RatFunc>,
    /// k_r = phi_r^T K phi_r.
    pub stiffness: Vec<RatFunc>,
    /// c_r: phi_r^T C phi_r, or 2 zeta_r omega_r m_r for modal damping.
    pub damping: Vec<RatFunc>,
    /// The modal forces phi_r^T b of each input: `[input][mode]`.
    pub(crate) forces: Vec<Vec<Complex>>,
    /// `[output][input]`, one term per mode that the pair sees.
    pub frf: Vec<Vec<ClosedForm>>,
    /// The mode of each term: `[output][input][term]`.
    pub term_modes: Vec<Vec<Vec<usize>>>,
}

/// What damps the modes in the modal route.
pub(crate) enum ModalDampingExact<'a> {
    /// phi^T C phi (zero for an undamped system).
    Matrix(&'a Matrix),
    /// zeta_r: c_r = 2 zeta_r sqrt(k_r m_r).
    Ratios(&'a [RatFunc]),
}

/// The receptances as partial fractions over the exact mode shapes, one term per mode.
pub(crate) fn modal(
    shapes: &[Vec<RatFunc>],
    m: &Matrix,
    k: &Matrix,
    damping: ModalDampingExact,
    excitations: &[Vec<Complex>],
    outputs: &[usize],
) -> Option<Modal> {
    let mass: Vec<RatFunc> = shapes.iter().map(|u| m.inner(u, u)).collect();
    let stiffness: Vec<RatFunc> = shapes.iter().map(|u| k.inner(u, u)).collect();
    let damping: Vec<RatFunc> = match damping {
        ModalDampingExact::Matrix(c) => shapes.iter().map(|u| c.inner(u, u)).collect(),
        ModalDampingExact::Ratios(z) => z
            .iter()
            .zip(mass.iter().zip(&stiffness))
            .map(|(z, (mr, kr))| {
                mdof_algebra::elementary::sqrt(&kr.mul(mr))
                    .mul(z)
                    .mul(&RatFunc::int(2))
            })
            .collect(),
    };
    let w = RatFunc::var(omega());
    let w2 = w.mul(&w);
    let dens: Vec<Complex> = (0..shapes.len())
        .map(|r| Complex::new(stiffness[r].sub(&w2.mul(&mass[r])), w.mul(&damping[r])))
        .collect();
    let forces: Vec<Vec<Complex>> = excitations
        .iter()
        .map(|b| {
            shapes
                .iter()
                .map(|u| {
                    u.iter()
                        .zip(b)
                        .fold(Complex::zero(), |s, (x, y)| s.add(&y.scale(x)))
                })
                .collect()
        })
        .collect();
    let mut frf = Vec::new();
    let mut term_modes = Vec::new();
    for &o in outputs {
        let mut row = Vec::new();
        let mut modes_row = Vec::new();
        for f in &forces {
            let mut terms = Vec::new();
            let mut which = Vec::new();
            for r in 0..shapes.len() {
                let num = f[r].scale(&shapes[r][o]);
                if num.is_zero() {
                    continue;
                }
                terms.push(Ratio::scaled(num, dens[r].clone())?);
                which.push(r);
            }
            row.push(ClosedForm { terms });
            modes_row.push(which);
        }
        frf.push(row);
        term_modes.push(modes_row);
    }
    Some(Modal {
        mass,
        stiffness,
        damping,
        forces,
        frf,
        term_modes,
    })
}

/// The modal sum for a load `F` (by input): the amplitude of output `k`.
pub(crate) fn modal_amplitude(
    shapes: &[Vec<RatFunc>],
    modal: &Modal,
    k: usize,
    load: &[(usize, Complex)],
) -> Option<ClosedForm> {
    let w = RatFunc::var(omega());
    let w2 = w.mul(&w);
    let mut terms = Vec::new();
    for (r, shape) in shapes.iter().enumerate() {
        let f = load.iter().fold(Complex::zero(), |s, (i, a)| {
            s.add(&modal.forces[*i][r].mul(a))
        });
        let num = f.scale(&shape[k]);
        if num.is_zero() {
            continue;
        }
        let den = Complex::new(
            modal.stiffness[r].sub(&w2.mul(&modal.mass[r])),
            w.mul(&modal.damping[r]),
        );
        terms.push(Ratio::scaled(num, den)?);
    }
    Some(ClosedForm { terms })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rf(s: &str) -> RatFunc {
        s.parse().unwrap()
    }

    fn mat(rows: &[&[&str]]) -> Matrix {
        Matrix::from_rows(
            rows.iter()
                .map(|r| r.iter().map(|s| rf(s)).collect())
                .collect(),
        )
    }

    #[test]
    fn an_imaginary_product_has_one_pair_of_brackets() {
        // issue 26: `j*((c1 + c2)*omega)` read as doubled brackets
        let z = Complex::new(rf("k1 + k2 - m*omega^2"), rf("c1*omega + c2*omega"));
        assert_eq!(complex_text(&z), "k1 + k2 - m*omega^2 + j*(c1 + c2)*omega");
        let z = Complex::new(rf("k"), rf("-a*c1*omega - b*c1*omega"));
        assert_eq!(complex_text(&z), "k - j*(a*c1 + b*c1)*omega");
        let z = Complex::new(rf("k"), rf("6*c*k*omega - 4*c*m*omega^3"));
        assert_eq!(complex_text(&z), "k + j*(6*c*k*omega - 4*c*m*omega^3)");
    }

    #[test]
    fn two_masses_with_proportional_dampers() {
        // M = m I, K = k [[2, -1], [-1, 2]], C = c [[2, -1], [-1, 2]], force on x1
        let m = mat(&[&["m", "0"], &["0", "m"]]);
        let k = mat(&[&["2*k", "-k"], &["-k", "2*k"]]);
        let c = mat(&[&["2*c", "-c"], &["-c", "2*c"]]);
        let b = vec![vec![Complex::one(), Complex::zero()]];
        let d = direct(&m, &c, &k, &b, &[0, 1]).unwrap();
        // det Z = (k - m w^2 + j c w)(3k - m w^2 + 3 j c w)
        let expect = Complex::new(rf("k - m*omega^2"), rf("c*omega"))
            .mul(&Complex::new(rf("3*k - m*omega^2"), rf("3*c*omega")));
        assert_eq!(d.det, expect);
        assert_eq!(
            d.frf[0][0].text(),
            "(2*k - m*omega^2 + 2*j*c*omega)/(3*k^2 - (3*c^2 + 4*k*m)*omega^2 + m^2*omega^4 + j*(6*c*k*omega - 4*c*m*omega^3))"
        );
        let shapes = vec![vec![rf("1"), rf("1")], vec![rf("1"), rf("-1")]];
        let md = modal(&shapes, &m, &k, ModalDampingExact::Matrix(&c), &b, &[0, 1]).unwrap();
        assert_eq!(md.mass, vec![rf("2*m"), rf("2*m")]);
        assert_eq!(md.damping, vec![rf("2*c"), rf("6*c")]);
        assert_eq!(md.frf[0][0].terms.len(), 2);
        for o in 0..2 {
            assert_eq!(md.frf[o][0].same(&d.frf[o][0]), Some(true));
        }
        // the printed forms parse back to the same value (j a symbol)
        for form in [&d.frf[0][0], &d.frf[1][0], &md.frf[0][0], &md.frf[1][0]] {
            let back: RatFunc = form.text().parse().unwrap();
            assert_eq!(back, form.ratfunc(), "{}", form.text());
        }
        let v = |x: Var| match x.name() {
            "m" => Some(1.0),
            "k" => Some(100.0),
            "c" => Some(0.5),
            _ => None,
        };
        let h = d.frf[0][0].eval(7.0, &v).unwrap();
        let hm = md.frf[0][0].eval(7.0, &v).unwrap();
        assert!((h - hm).norm() < 1e-14 * h.norm());
    }

    #[test]
    fn complex_text_signs() {
        assert_eq!(complex_text(&Complex::new(rf("a"), rf("-b"))), "a - j*b");
        assert_eq!(
            complex_text(&Complex::new(rf("k - m*omega^2"), rf("-2*c*omega"))),
            "k - m*omega^2 - 2*j*c*omega"
        );
        assert_eq!(text(&rf("-k1 - k2 + m*omega^2")), "-k1 - k2 + m*omega^2");
        assert_eq!(
            text(&rf("k - (a + b)*omega^2 - (c + d)*omega^4")),
            "k + (-a - b)*omega^2 - (c + d)*omega^4".replace("+ (-a - b)", "- (a + b)")
        );
        assert_eq!(complex_text(&Complex::new(rf("0"), rf("1"))), "j");
        assert_eq!(
            complex_text(&Complex::new(rf("a"), rf("b + c"))),
            "a + j*(b + c)"
        );
        for s in ["a - j*b", "a + j*(b + c)", "-j*b/2"] {
            let _: RatFunc = s.parse().unwrap();
        }
    }
}
