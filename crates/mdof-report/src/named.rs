//! Long factors named, as a lecturer writes `(a - sqrt(Delta))/(2 m1 m2)` with the
//! discriminant Delta given once: a display line too wide to read has its long square-root
//! arguments, then the long polynomial factors of its fractions, replaced by names, each
//! defined under the display that first uses it. A pass over the finished blocks, so every
//! format shows the same names; the JSON keeps the expressions whole.

use super::block::{t, Block, Line};
use super::math::Math;
use super::render::tex::{visible_width, Tex, LINE_WIDTH};
use mdof_algebra::elementary::sqrt;
use mdof_algebra::var::Func;
use mdof_algebra::{Poly, RatFunc, Var};
use std::collections::BTreeSet;

/// A factor shorter than this (visible characters in LaTeX) is never named.
const SHORTEST_NAMED: usize = 24;

/// The names given so far, and what they stand for.
struct Names {
    taken: BTreeSet<String>,
    /// (name, the expression, its symbol, the replacement for the kernel or factor)
    given: Vec<Given>,
}

struct Given {
    symbol: Var,
    stands_for: RatFunc,
    /// The variable whose powers lead in the definition (lambda for a factor of the
    /// frequency equation).
    main: Option<Var>,
    /// A square root's argument (the kernel becomes sqrt(symbol)), or a factor.
    radicand: bool,
}

impl Names {
    fn fresh(&mut self, stem: &str) -> String {
        let first = if stem == "Delta" {
            "Delta".to_string()
        } else {
            format!("{stem}1")
        };
        let mut name = first;
        let mut k = 1;
        while self.taken.contains(&name) {
            k += 1;
            name = format!("{stem}{k}");
        }
        self.taken.insert(name.clone());
        name
    }

    /// The name of `stands_for`: the one given before, or (when `create`) a new one.
    fn symbol_for(
        &mut self,
        stands_for: &RatFunc,
        radicand: bool,
        create: bool,
    ) -> Option<(Var, bool)> {
        if let Some(g) = self
            .given
            .iter()
            .find(|g| g.radicand == radicand && &g.stands_for == stands_for)
        {
            return Some((g.symbol, false));
        }
        if !create {
            return None;
        }
        let name = self.fresh(if radicand { "Delta" } else { "P" });
        let symbol = Var::symbol(&name);
        self.given.push(Given {
            symbol,
            stands_for: stands_for.clone(),
            main: None,
            radicand,
        });
        Some((symbol, true))
    }
}

/// The width a formula takes on the line, in visible characters: a matrix its widest row,
/// a fraction its wider part. An exact value of more terms than fit on a line is not
/// printed to be measured: its terms and signs, at least one character each, are a lower
/// bound wider than every threshold this module compares a width with, so every decision
/// is the same as with the printed width.
fn width(m: &Math) -> usize {
    match m {
        Math::Exact { value, .. } if value.num().len() > LINE_WIDTH => 2 * value.num().len() - 1,
        Math::Matrix(_, rows) => {
            4 + rows
                .iter()
                .map(|r| r.iter().map(|x| width(x) + 2).sum::<usize>())
                .max()
                .unwrap_or(0)
        }
        Math::Row(items) => items.iter().map(width).sum(),
        Math::Frac(a, b) => width(a).max(width(b)),
        Math::Fenced(_, a) => width(a) + 2,
        Math::List(_, items) => items.iter().map(|x| width(x) + 2).sum(),
        _ => visible_width(&Tex { digits: 4 }.math(m)),
    }
}

fn line_width(l: &Line) -> usize {
    width(&l.lhs) + l.chain.iter().map(|(_, x)| width(x) + 3).sum::<usize>()
}

fn exact_width(f: &RatFunc) -> usize {
    width(&super::math::exact(f))
}

/// p with the variable `old` replaced by `new`.
fn rename(p: &Poly, old: Var, new: Var) -> Poly {
    Poly::from_coefficients(&p.coefficients_in(old), new)
}

fn rename_ratfunc(f: &RatFunc, old: Var, new: Var) -> Option<RatFunc> {
    RatFunc::from(rename(f.num(), old, new)).div(&RatFunc::from(rename(f.den(), old, new)))
}

/// f with its long square-root arguments named (only by names given before unless `create`).
fn name_radicands(f: &RatFunc, names: &mut Names, new: &mut Vec<usize>, create: bool) -> RatFunc {
    let mut out = f.clone();
    for v in f.vars() {
        let Some(k) = v.as_kernel() else { continue };
        if k.func != Func::Sqrt || exact_width(&k.arg) < SHORTEST_NAMED {
            continue;
        }
        let Some((symbol, fresh)) = names.symbol_for(&k.arg, true, create) else {
            continue;
        };
        if fresh {
            new.push(names.given.len() - 1);
        }
        let root = sqrt(&RatFunc::var(symbol));
        let Some(w) = root.vars().into_iter().next() else {
            continue;
        };
        if let Some(r) = rename_ratfunc(&out, v, w) {
            out = r;
        }
    }
    out
}

/// The polynomial part of p left when its content and monomial factor are taken out.
fn long_part(p: &Poly) -> Option<Poly> {
    if p.len() < 2 {
        return None;
    }
    let mono = p.monomial_content();
    let rest = p
        .primitive()
        .exact_div(&Poly::term(mono, mdof_algebra::Q::one()))?;
    let positive = if rest.leading_coeff().is_negative() {
        rest.neg()
    } else {
        rest
    };
    (exact_width(&RatFunc::from(positive.clone())) >= SHORTEST_NAMED).then_some(positive)
}

/// f with the long polynomial factors of its numerator and denominator named (only by
/// names given before unless `create`).
fn name_factors(f: &RatFunc, names: &mut Names, new: &mut Vec<usize>, create: bool) -> RatFunc {
    if f.den().is_constant() {
        return f.clone();
    }
    let mut out = f.clone();
    for (part, in_numerator) in [(f.num().clone(), true), (f.den().clone(), false)] {
        let Some(p) = long_part(&part) else { continue };
        let Some((symbol, fresh)) = names.symbol_for(&RatFunc::from(p.clone()), false, create)
        else {
            continue;
        };
        if fresh {
            new.push(names.given.len() - 1);
        }
        let (s, p) = (RatFunc::var(symbol), RatFunc::from(p));
        let replaced = if in_numerator {
            out.mul(&s).div(&p)
        } else {
            out.mul(&p).div(&s)
        };
        if let Some(r) = replaced {
            out = r;
        }
    }
    out
}

/// A factorisation with its long factors named (`-lambda P1/(L1 L2)`).
fn name_polynomial_factors(m: &Math, names: &mut Names, new: &mut Vec<usize>) -> Math {
    match m {
        Math::Factored(f) => {
            let mut f = (**f).clone();
            for factor in &mut f.factors {
                let stands_for = RatFunc::from(factor.poly.clone());
                if factor.poly.len() < 2 || exact_width(&stands_for) < SHORTEST_NAMED {
                    continue;
                }
                let Some((symbol, fresh)) = names.symbol_for(&stands_for, false, true) else {
                    continue;
                };
                if fresh {
                    let i = names.given.len() - 1;
                    names.given[i].main = Some(f.var);
                    new.push(i);
                }
                factor.poly = Poly::var(symbol);
            }
            Math::Factored(Box::new(f))
        }
        Math::Row(items) => Math::Row(
            items
                .iter()
                .map(|x| name_polynomial_factors(x, names, new))
                .collect(),
        ),
        other => other.clone(),
    }
}

/// Every exact value in `m`, rewritten by `f`.
fn rewrite(m: &Math, f: &mut dyn FnMut(&RatFunc) -> RatFunc) -> Math {
    let mut go = |x: &Math| rewrite(x, f);
    match m {
        Math::Exact { value, main } => Math::Exact {
            value: f(value),
            main: *main,
        },
        Math::Row(items) => Math::Row(items.iter().map(&mut go).collect()),
        Math::Combination(terms) => {
            Math::Combination(terms.iter().map(|(c, x)| (f(c), rewrite(x, f))).collect())
        }
        Math::Frac(a, b) => Math::Frac(Box::new(go(a)), Box::new(go(b))),
        Math::Root(a) => Math::Root(Box::new(go(a))),
        Math::Sub(a, b) => Math::Sub(Box::new(go(a)), Box::new(go(b))),
        Math::Sup(a, b) => Math::Sup(Box::new(go(a)), Box::new(go(b))),
        Math::Fenced(fence, a) => Math::Fenced(*fence, Box::new(go(a))),
        Math::List(fence, items) => Math::List(*fence, items.iter().map(&mut go).collect()),
        Math::Matrix(fence, rows) => Math::Matrix(
            *fence,
            rows.iter()
                .map(|r| r.iter().map(&mut go).collect())
                .collect(),
        ),
        other => other.clone(),
    }
}

fn rewrite_line(l: &Line, f: &mut dyn FnMut(&RatFunc) -> RatFunc) -> Line {
    Line {
        lhs: rewrite(&l.lhs, f),
        chain: l.chain.iter().map(|(o, x)| (*o, rewrite(x, f))).collect(),
    }
}

/// The display lines with long factors named; the indices of the names first given here.
fn name_line(l: &Line, names: &mut Names) -> (Line, Vec<usize>) {
    let mut new = Vec::new();
    // a name once given stands for its expression from there on
    let mut l = rewrite_line(l, &mut |f| {
        let f = name_radicands(f, names, &mut new, false);
        name_factors(&f, names, &mut new, false)
    });
    if line_width(&l) > LINE_WIDTH {
        l = rewrite_line(&l, &mut |f| name_radicands(f, names, &mut new, true));
    }
    if line_width(&l) > LINE_WIDTH {
        l = rewrite_line(&l, &mut |f| name_factors(f, names, &mut new, true));
    }
    if line_width(&l) > LINE_WIDTH {
        l = Line {
            lhs: name_polynomial_factors(&l.lhs, names, &mut new),
            chain: l
                .chain
                .iter()
                .map(|(o, x)| (*o, name_polynomial_factors(x, names, &mut new)))
                .collect(),
        };
    }
    (l, new)
}

/// Whether f is short enough to print once its long square-root arguments are named.
pub(crate) fn readable_when_named(f: &RatFunc, longest: usize) -> bool {
    let mut names = Names {
        taken: BTreeSet::new(),
        given: Vec::new(),
    };
    let named = name_radicands(f, &mut names, &mut Vec::new(), true);
    let definitions: usize = names
        .given
        .iter()
        .map(|g| super::steps::s(&g.stands_for).len())
        .max()
        .unwrap_or(0);
    super::steps::s(&named).len() <= longest && definitions <= 2 * longest
}

/// A discriminant in factors where it has some (`(m1 + m2)*((m1 + m2)*(L1 + L2)^2 -
/// 4*m1*L1*L2)`): factored in each of its symbols in turn, the split with the most factors
/// (a content in the other symbols counts); None when no symbol splits it. Only for a
/// radicand of a few symbols and terms, so the search stays small.
fn factored_radicand(f: &RatFunc) -> Option<Math> {
    let vars: Vec<Var> = f
        .vars()
        .into_iter()
        .filter(|v| v.as_kernel().is_none())
        .collect();
    if vars.len() > 6 || f.num().len() > 30 || vars.len() < f.vars().len() {
        return None;
    }
    let pieces = |x: &mdof_algebra::factor::Factorisation| {
        let content = usize::from(!x.content.num().is_monomial() || !x.content.den().is_monomial());
        x.factors.len() + content
    };
    vars.into_iter()
        .map(|v| mdof_algebra::factor::factor(f, v))
        .filter(|x| pieces(x) > 1 || x.factors.iter().any(|p| p.multiplicity > 1))
        .max_by_key(|x| pieces(x))
        .map(|x| lecturer_product(&x))
}

/// A factorisation as a lecturer writes it: the content, then each factor with its terms
/// led by a positive one (`(m1 + m2)`), a factor linear in a family of symbols (m1, m2)
/// collected by them with each coefficient in its factors (`m1*(L1 - L2)^2 + m2*(L1 +
/// L2)^2`).
fn lecturer_product(f: &mdof_algebra::factor::Factorisation) -> Math {
    use super::math::{exact, paren, sup, Math as M};
    let factor = |p: &RatFunc| {
        if p.num().len() > 1 {
            paren(collected_by_family(p).unwrap_or_else(|| exact(p)))
        } else {
            exact(p)
        }
    };
    let mut items = Vec::new();
    let (negative, content) = if f.content.num().terms().iter().all(|(_, q)| q.is_negative()) {
        (true, f.content.neg())
    } else {
        (false, f.content.clone())
    };
    if !content.is_one() {
        items.push(factor(&content));
    }
    for x in &f.factors {
        let body = factor(&RatFunc::from(x.poly.clone()));
        items.push(match x.multiplicity {
            1 => body,
            k => sup(body, M::Int(i64::from(k))),
        });
    }
    let product = M::product(items);
    match negative {
        true => M::Row(vec![M::Op(super::math::Op::Minus), product]),
        false => product,
    }
}

/// The name of a symbol without its trailing digits: its family (`m` of m1 and m2).
fn family(v: Var) -> String {
    v.name()
        .trim_end_matches(|c: char| c.is_ascii_digit())
        .to_string()
}

/// A polynomial linear in each term in one family of symbols (m1, m2: every term holds
/// exactly one of them, once), written as the sum over them of its coefficient in its
/// factors, where some coefficient has factors (`(L1 + L2)^2`); None otherwise.
fn collected_by_family(p: &RatFunc) -> Option<Math> {
    use super::math::{exact, Math as M, Op};
    if !p.den().is_one() {
        return None;
    }
    let symbols: Vec<Var> = p
        .vars()
        .into_iter()
        .filter(|v| v.as_kernel().is_none() && !v.is_numeric())
        .collect();
    let families: BTreeSet<String> = symbols.iter().map(|v| family(*v)).collect();
    for name in families {
        let members: Vec<Var> = symbols
            .iter()
            .copied()
            .filter(|v| family(*v) == name)
            .collect();
        let linear = p
            .num()
            .terms()
            .iter()
            .all(|(m, _)| members.iter().map(|v| m.degree(*v)).sum::<u32>() == 1);
        if !linear || members.len() < 2 {
            continue;
        }
        let terms = mdof_algebra::print::collect(p, &members)?;
        let mut items = Vec::new();
        let mut factored = false;
        for (k, t) in terms.iter().enumerate() {
            let c = &t.coefficient;
            let negative = c.num().terms().iter().all(|(_, q)| q.is_negative());
            let c = if negative { c.neg() } else { c.clone() };
            match (k, negative) {
                (0, true) => items.push(M::Op(Op::Minus)),
                (0, false) => {}
                (_, true) => items.push(M::Op(Op::Minus)),
                (_, false) => items.push(M::Op(Op::Plus)),
            }
            let power = exact(&RatFunc::from(Poly::term(
                t.power.clone(),
                mdof_algebra::poly::q_int(1),
            )));
            let split = c
                .vars()
                .into_iter()
                .find(|v| v.as_kernel().is_none() && !v.is_numeric())
                .map(|v| mdof_algebra::factor::factor(&c, v))
                .filter(|x| {
                    c.num().len() > 1
                        && (x.factors.len() > 1 || x.factors.iter().any(|f| f.multiplicity > 1))
                });
            match split {
                Some(x) => {
                    factored = true;
                    items.push(M::product(vec![power, lecturer_product(&x)]));
                }
                None if c.is_one() => items.push(power),
                None if c.num().len() > 1 => {
                    items.push(M::product(vec![power, super::math::paren(exact(&c))]));
                }
                None => items.push(M::product(vec![exact(&c), power])),
            }
        }
        if factored {
            return Some(M::Row(items));
        }
    }
    None
}

/// The blocks with long factors named, each defined after the display that first uses it.
/// `taken` holds the names already in use (the problem's symbols).
pub(crate) fn name_long_factors(blocks: Vec<Block>, taken: BTreeSet<String>) -> Vec<Block> {
    let mut names = Names {
        taken,
        given: Vec::new(),
    };
    let mut out = Vec::with_capacity(blocks.len());
    for block in blocks {
        let Block::Display(lines) = block else {
            out.push(block);
            continue;
        };
        let mut fresh = Vec::new();
        let lines: Vec<Line> = lines
            .iter()
            .map(|l| {
                let (l, new) = name_line(l, &mut names);
                fresh.extend(new);
                l
            })
            .collect();
        out.push(Block::Display(lines));
        if fresh.is_empty() {
            continue;
        }
        out.push(super::block::para(vec![t("where")]));
        out.push(Block::Display(
            fresh
                .iter()
                .flat_map(|&i| {
                    let g = &names.given[i];
                    let value = match g.main {
                        Some(v) => super::math::exact_in(&g.stands_for, v),
                        None => super::math::exact(&g.stands_for),
                    };
                    let mut lines =
                        vec![Line::eq(Math::Symbol(g.symbol.name().to_string()), value)];
                    // a discriminant that factors: its factors on the next line
                    if let Some(f) = factored_radicand(&g.stands_for).filter(|_| g.radicand) {
                        lines.push(Line {
                            lhs: Math::Text(String::new()),
                            chain: vec![(super::math::Op::Eq, f)],
                        });
                    }
                    lines
                })
                .collect(),
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bound `width` takes for a long exact value is below its printed width.
    #[test]
    fn a_long_sum_is_at_least_as_wide_as_its_bound() {
        for text in [
            (1..=70)
                .map(|i| format!("a{i}"))
                .collect::<Vec<_>>()
                .join(" + "),
            (1..=90)
                .map(|i| format!("x^{i}"))
                .collect::<Vec<_>>()
                .join(" - "),
        ] {
            let tree = mdof_algebra::parse::parse(&text).unwrap();
            let value =
                mdof_algebra::canon::canonical(&tree, &mut |n, _, _| Ok(Var::symbol(n))).unwrap();
            let terms = value.num().len();
            assert!(terms > LINE_WIDTH);
            let printed =
                visible_width(&Tex { digits: 4 }.math(&super::super::math::exact(&value)));
            assert!(printed >= 2 * terms - 1, "{printed} < {}", 2 * terms - 1);
            assert_eq!(exact_width(&value), 2 * terms - 1);
        }
    }
}
