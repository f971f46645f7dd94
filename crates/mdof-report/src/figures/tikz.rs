//! A scene as TikZ: the scene's own coordinates, with one unit 10/12 pt and y downwards
//! (`x=0.83333pt, y=-0.83333pt`), so that 12 units of text are `\small` (10 pt in an
//! 11 pt document) and a 560-unit figure is 16.4 cm wide, inside an A4 page's 16.6 cm
//! text width. The picture's bounding box is the scene's: nothing needs scaling.

use super::scene::{Anchor, Colour, Dash, Item, Label, Scene, Size, Span, Stroke, Text, Weight};
use super::svg::f2;
use crate::render::latex::escape;
use mdof_algebra::print::latex_symbol;
use std::fmt::Write;

/// Points per scene unit.
pub(crate) const PT_PER_UNIT: f64 = 10.0 / 12.0;

fn pt(units: f64) -> String {
    format!("{}pt", f2(units * PT_PER_UNIT))
}

fn at((x, y): (f64, f64)) -> String {
    format!("({},{})", f2(x), f2(y))
}

fn stroke(s: &Stroke) -> String {
    let mut out = format!("draw={},line width={}", s.colour.name(), pt(s.width));
    if let Dash::Pattern(on, off) = s.dash {
        let _ = write!(out, ",dash pattern=on {} off {}", pt(on), pt(off));
    }
    out
}

/// A name as the problem files allow (letters, digits, `_`, trailing primes), which
/// `latex_symbol` typesets; anything else is set as escaped text.
fn is_identifier(name: &str) -> bool {
    let base = name.trim_end_matches('\'');
    base.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
        && base.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn number(s: &str) -> String {
    let (mantissa, exponent) = match s.split_once('e') {
        Some((m, e)) => (m, Some(e.trim_start_matches('+'))),
        None => (s, None),
    };
    let digits = |t: &str| {
        t.chars()
            .all(|c| c.is_ascii_digit() || c == '.' || c == '-')
    };
    if !digits(mantissa) || !exponent.is_none_or(digits) {
        return escape(s);
    }
    let m = match mantissa.strip_prefix('-') {
        Some(rest) => format!("$-${rest}"),
        None => mantissa.to_string(),
    };
    match exponent {
        Some(e) => format!("{m}$\\times10^{{{e}}}$"),
        None => m,
    }
}

fn content(label: &Label) -> String {
    label
        .0
        .iter()
        .map(|span| match span {
            Span::Text(t) => escape(t),
            Span::Number(n) => number(n),
            Span::Power(p) => format!("$^{{{}}}$", escape(p)),
            Span::Symbol(name) if is_identifier(name) => format!("${}$", latex_symbol(name)),
            Span::Symbol(name) => escape(name),
        })
        .collect()
}

fn node(t: &Text) -> String {
    let anchor = match t.anchor {
        Anchor::Start => "base west",
        Anchor::Middle => "base",
        Anchor::End => "base east",
    };
    let font = match (t.size, t.weight) {
        (Size::Normal, Weight::Normal) => "\\small",
        (Size::Normal, Weight::Bold) => "\\small\\bfseries",
        (Size::Small, Weight::Normal) => "\\footnotesize",
        (Size::Small, Weight::Bold) => "\\footnotesize\\bfseries",
    };
    format!(
        "\\node[anchor={anchor},font={font},text={}{}] at {} {{{}}};",
        t.colour.name(),
        if t.vertical { ",rotate=90" } else { "" },
        at(t.at),
        content(&t.label)
    )
}

pub(crate) fn render(scene: &Scene) -> String {
    let mut s = format!(
        "\\begin{{tikzpicture}}[x={u}pt,y=-{u}pt,inner sep=0pt,line cap=butt]\n",
        u = "0.83333"
    );
    for c in scene.colours() {
        if c != Colour::White {
            let _ = writeln!(s, "\\definecolor{{{}}}{{HTML}}{{{}}}", c.name(), c.hex());
        }
    }
    let _ = writeln!(
        s,
        "\\path[use as bounding box] (0,0) rectangle {};",
        at((scene.width, scene.height))
    );
    for item in &scene.items {
        let item = match item {
            Item::Moving { item, .. } => item,
            i => i,
        };
        let line = match item {
            Item::Line {
                from,
                to,
                stroke: st,
            } => {
                format!("\\draw[{}] {} -- {};", stroke(st), at(*from), at(*to))
            }
            Item::Polyline {
                points,
                stroke: st,
                closed,
                fill,
            } => {
                let path = points
                    .iter()
                    .map(|p| at(*p))
                    .collect::<Vec<_>>()
                    .join(" -- ");
                let fill = fill.map_or(String::new(), |f| format!(",fill={}", f.name()));
                format!(
                    "\\path[{}{fill},line join=round] {path}{};",
                    stroke(st),
                    if *closed { " -- cycle" } else { "" }
                )
            }
            Item::Circle {
                centre,
                radius,
                fill,
                stroke: st,
            } => format!(
                "\\path[fill={}{}] {} circle[radius={}];",
                fill.name(),
                st.as_ref()
                    .map_or(String::new(), |x| format!(",{}", stroke(x))),
                at(*centre),
                pt(*radius)
            ),
            Item::Rect {
                rect,
                fill,
                stroke: st,
            } => {
                let mut style = Vec::new();
                if let Some(f) = fill {
                    style.push(format!("fill={}", f.name()));
                }
                if let Some(x) = st {
                    style.push(stroke(x));
                }
                format!(
                    "\\path[{}] {} rectangle {};",
                    style.join(","),
                    at(rect.min),
                    at(rect.max)
                )
            }
            Item::Text(t) => node(t),
            Item::Moving { .. } => unreachable!("a moving item is drawn at its still frame"),
        };
        s.push_str(&line);
        s.push('\n');
    }
    s.push_str("\\end{tikzpicture}\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_typeset_like_the_latex() {
        let l = Label::symbol("theta1").then_text(" 100% & more");
        assert_eq!(content(&l), "$\\theta_{1}$ 100\\% \\& more");
        assert_eq!(content(&Label::symbol("a{b}")), "a\\{b\\}");
        assert_eq!(content(&Label::number("-0.5")), "$-$0.5");
        assert_eq!(content(&Label::number("1.581e5")), "1.581$\\times10^{5}$");
    }
}
