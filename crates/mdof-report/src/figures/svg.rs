//! A scene as SVG: one unit is one pixel.

use super::scene::{
    greek, split_symbol, Anchor, Colour, Dash, Item, Label, Scene, Size, Span, Stroke, Swing, Text,
    Weight,
};
use std::fmt::Write;

/// A number with two decimals, never `-0.00`.
pub(super) fn f2(x: f64) -> String {
    let s = format!("{x:.2}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0.00".into()
    } else {
        s
    }
}

/// Text escaped for XML: `&`, `<`, `>` and the quotes.
pub fn escape_xml(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if c.is_control() => {}
            c => out.push(c),
        }
    }
    out
}

fn colour(c: Colour) -> String {
    match c {
        Colour::White => "white".into(),
        c => format!("#{}", c.hex().to_ascii_lowercase()),
    }
}

fn stroke(s: &Stroke) -> String {
    let mut out = format!(
        r#"stroke="{}" stroke-width="{}""#,
        colour(s.colour),
        f2(s.width)
    );
    if let Dash::Pattern(on, off) = s.dash {
        let _ = write!(out, r#" stroke-dasharray="{} {}""#, f2(on), f2(off));
    }
    out
}

const SUPERSCRIPTS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];

fn digits_as(s: &str, table: &[char; 10]) -> String {
    s.chars()
        .map(|c| match c.to_digit(10) {
            Some(d) => table[d as usize],
            None if c == '-' => '⁻',
            None => c,
        })
        .collect()
}

/// A number with a true minus and a raised exponent (`1.581×10⁵`).
fn number(s: &str) -> String {
    let (mantissa, exponent) = match s.split_once('e') {
        Some((m, e)) => (m, Some(e.trim_start_matches('+'))),
        None => (s, None),
    };
    let mut out = escape_xml(mantissa).replacen('-', "−", 1);
    if let Some(e) = exponent {
        out.push_str("×10");
        out.push_str(&digits_as(e, &SUPERSCRIPTS));
    }
    out
}

/// The content of a `<text>`: spans as tspans, symbols as the LaTeX shows them.
fn content(label: &Label, size: f64) -> String {
    // pieces of markup, each on the baseline or lowered as a subscript
    let mut pieces: Vec<(String, bool)> = Vec::new();
    for span in &label.0 {
        match span {
            Span::Text(t) => pieces.push((escape_xml(t), false)),
            Span::Number(n) => pieces.push((number(n), false)),
            Span::Power(p) => pieces.push((digits_as(p, &SUPERSCRIPTS), false)),
            Span::Symbol(name) => {
                let (stem, sub, primes) = split_symbol(name);
                let letter = match greek(stem) {
                    Some(g) => g.to_string(),
                    None => escape_xml(stem),
                };
                let dots = match primes {
                    0 => String::new(),
                    1 => "\u{307}".into(),
                    2 => "\u{308}".into(),
                    n => format!("⁽{}⁾", digits_as(&n.to_string(), &SUPERSCRIPTS)),
                };
                let italic =
                    stem.chars().count() == 1 || greek(stem).is_some_and(char::is_lowercase);
                let piece = if italic {
                    format!(r#"<tspan font-style="italic">{letter}{dots}</tspan>"#)
                } else {
                    format!("{letter}{dots}")
                };
                match sub {
                    Some(x) => {
                        pieces.push((piece, false));
                        pieces.push((escape_xml(x), true));
                    }
                    None => pieces.push((piece, false)),
                }
            }
        }
    }
    let shift = f2(0.3 * size);
    // a subscript is lowered and smaller, but never under the least size of figure text (a
    // font's own subscript digits, about 0.65 of the size, would be drawn at 8 px)
    let small = f2(super::scene::subscript_size(size));
    let mut out = String::new();
    let mut lowered = false;
    for (piece, low) in pieces {
        match (lowered, low) {
            (false, true) => {
                let _ = write!(
                    out,
                    r#"<tspan dy="{shift}" font-size="{small}">{piece}</tspan>"#
                );
            }
            (true, false) => {
                let _ = write!(out, r#"<tspan dy="-{shift}">{piece}</tspan>"#);
            }
            (true, true) => {
                let _ = write!(out, r#"<tspan font-size="{small}">{piece}</tspan>"#);
            }
            (false, false) => out.push_str(&piece),
        }
        lowered = low;
    }
    out
}

fn text(t: &Text) -> String {
    let (x, y) = (f2(t.at.0), f2(t.at.1));
    let mut attrs = format!(r#"x="{x}" y="{y}""#);
    match t.anchor {
        Anchor::Start => {}
        Anchor::Middle => attrs.push_str(r#" text-anchor="middle""#),
        Anchor::End => attrs.push_str(r#" text-anchor="end""#),
    }
    if t.size != Size::Normal {
        let _ = write!(attrs, r#" font-size="{}""#, f2(t.size.units()));
    }
    if t.weight == Weight::Bold {
        attrs.push_str(r#" font-weight="bold""#);
    }
    if t.colour != Colour::Ink {
        let _ = write!(attrs, r#" fill="{}""#, colour(t.colour));
    }
    if t.vertical {
        let _ = write!(attrs, r#" transform="rotate(-90 {x} {y})""#);
    }
    format!("<text {attrs}>{}</text>", content(&t.label, t.size.units()))
}

fn points(ps: &[(f64, f64)]) -> String {
    ps.iter()
        .map(|(x, y)| format!("{},{}", f2(*x), f2(*y)))
        .collect::<Vec<_>>()
        .join(" ")
}

/// One item as an SVG element (a moving item at its still frame).
fn item(it: &Item) -> String {
    match it {
        Item::Line {
            from,
            to,
            stroke: st,
        } => format!(
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}" {}/>"#,
            f2(from.0),
            f2(from.1),
            f2(to.0),
            f2(to.1),
            stroke(st)
        ),
        Item::Polyline {
            points: ps,
            stroke: st,
            closed,
            fill,
        } => format!(
            r#"<{} points="{}" fill="{}" {} stroke-linejoin="round"/>"#,
            if *closed { "polygon" } else { "polyline" },
            points(ps),
            fill.map_or("none".into(), colour),
            stroke(st)
        ),
        Item::Circle {
            centre,
            radius,
            fill,
            stroke: st,
        } => format!(
            r#"<circle cx="{}" cy="{}" r="{}" fill="{}"{}/>"#,
            f2(centre.0),
            f2(centre.1),
            f2(*radius),
            colour(*fill),
            st.as_ref()
                .map_or(String::new(), |x| format!(" {}", stroke(x)))
        ),
        Item::Rect {
            rect,
            fill,
            stroke: st,
        } => format!(
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{}"{}/>"#,
            f2(rect.min.0),
            f2(rect.min.1),
            f2(rect.width()),
            f2(rect.height()),
            fill.map_or("none".into(), colour),
            st.as_ref()
                .map_or(String::new(), |x| format!(" {}", stroke(x)))
        ),
        Item::Text(t) => text(t),
        Item::Moving { item: inner, .. } => item(inner),
    }
}

/// The period of an animated figure's motion, in seconds, and the frames of one period.
const PERIOD: &str = "2.4s";
const FRAMES: usize = 24;

/// The rules that show an animated figure's motion, or its still frame to a reader who
/// asked for reduced motion and on paper.
const MOTION_STYLE: &str = ".mdof-still{display:none}@media (prefers-reduced-motion: reduce){.mdof-moving{display:none}.mdof-still{display:inline}}@media print{.mdof-moving{display:none}.mdof-still{display:inline}}";

/// `element` (one empty element or a `<text>`) with a class and, inside it, `children`.
fn dressed(element: &str, class: &str, children: &str) -> String {
    let open = element.find(' ').unwrap_or(element.len());
    let mut out = format!(
        r#"{} class="{class}"{}"#,
        &element[..open],
        &element[open..]
    );
    if children.is_empty() {
        return out;
    }
    if let Some(body) = out.strip_suffix("/>") {
        let tag = &element[1..open];
        out = format!("{body}>{children}</{tag}>");
    } else if let Some(i) = out.rfind("</") {
        out.insert_str(i, children);
    }
    out
}

fn animate(attribute: &str, values: &[String]) -> String {
    format!(
        r#"<animate attributeName="{attribute}" values="{}" dur="{PERIOD}" repeatCount="indefinite"/>"#,
        values.join(";")
    )
}

/// The cosines of one period's frames, from phase 0 back to phase 0.
fn phases() -> Vec<f64> {
    (0..=FRAMES)
        .map(|k| (2.0 * std::f64::consts::PI * k as f64 / FRAMES as f64).cos())
        .collect()
}

/// A moving item in an animated figure: the element that moves (SMIL) and the still frame
/// shown instead with reduced motion and in print.
fn moving(inner: &Item, swing: &Swing) -> String {
    let still = item(inner);
    let moving = match swing {
        Swing::Shift(shift) => {
            let rest: Vec<(f64, f64)> = inner
                .points()
                .iter()
                .zip(shift)
                .map(|(p, d)| (p.0 - d.0, p.1 - d.1))
                .collect();
            let frames: Vec<Vec<(f64, f64)>> = phases()
                .into_iter()
                .map(|c| {
                    rest.iter()
                        .zip(shift)
                        .map(|(p, d)| (p.0 + c * d.0, p.1 + c * d.1))
                        .collect()
                })
                .collect();
            let coordinate = |k: usize, x: bool| -> Vec<String> {
                frames
                    .iter()
                    .map(|f| f2(if x { f[k].0 } else { f[k].1 }))
                    .collect()
            };
            let children = match inner {
                Item::Line { .. } => ["x1", "y1", "x2", "y2"]
                    .iter()
                    .enumerate()
                    .map(|(i, a)| animate(a, &coordinate(i / 2, i % 2 == 0)))
                    .collect(),
                Item::Polyline { .. } => {
                    let values: Vec<String> = frames.iter().map(|f| points(f)).collect();
                    animate("points", &values)
                }
                Item::Circle { .. } => {
                    animate("cx", &coordinate(0, true)) + &animate("cy", &coordinate(0, false))
                }
                _ => animate("x", &coordinate(0, true)) + &animate("y", &coordinate(0, false)),
            };
            dressed(&still, "mdof-moving", &children)
        }
        Swing::Turn { centre, degrees } => {
            let (cx, cy) = (f2(centre.0), f2(centre.1));
            let values: Vec<String> = phases()
                .into_iter()
                .map(|c| format!("{} {cx} {cy}", f2((c - 1.0) * degrees)))
                .collect();
            format!(
                r#"<g class="mdof-moving">{still}<animateTransform attributeName="transform" type="rotate" values="{}" dur="{PERIOD}" repeatCount="indefinite"/></g>"#,
                values.join(";")
            )
        }
    };
    format!("{moving}\n{}", dressed(&still, "mdof-still", ""))
}

/// A scene as a still SVG document: a moving item at its still frame (for the Markdown
/// key's files).
pub(crate) fn render(scene: &Scene) -> String {
    document(scene, false)
}

/// A scene as an SVG document in which the moving items move (SMIL, no script), paused
/// at the still frame for a reader who asked for reduced motion and in print (for the
/// HTML key).
pub(crate) fn animated(scene: &Scene) -> String {
    document(scene, true)
}

fn document(scene: &Scene, animated: bool) -> String {
    let mut s = String::new();
    let (w, h) = (f2(scene.width), f2(scene.height));
    let _ = writeln!(
        s,
        r##"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif" font-size="12" fill="#{}">"##,
        Colour::Ink.hex().to_ascii_lowercase()
    );
    let animated = animated && scene.animated();
    if animated {
        let _ = writeln!(s, "<style>{MOTION_STYLE}</style>");
    }
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    for i in &scene.items {
        match i {
            Item::Moving { item: inner, swing } if animated => s.push_str(&moving(inner, swing)),
            i => s.push_str(&item(i)),
        }
        s.push('\n');
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symbols_are_letters_with_subscripts() {
        let l = Label::symbol("theta12");
        assert_eq!(
            content(&l, 12.0),
            r#"<tspan font-style="italic">θ</tspan><tspan dy="3.60" font-size="11.00">12</tspan>"#
        );
        let l = Label::symbol("x_left").then_text(" & more");
        assert_eq!(
            content(&l, 10.0),
            r#"<tspan font-style="italic">x</tspan><tspan dy="3.00" font-size="10.00">left</tspan><tspan dy="-3.00"> &amp; more</tspan>"#
        );
        assert_eq!(content(&Label::symbol("EI"), 12.0), "EI");
        assert_eq!(content(&Label::symbol("Omega"), 12.0), "Ω");
    }

    #[test]
    fn numbers_have_a_true_minus() {
        assert_eq!(number("-0.50"), "−0.50");
        assert_eq!(number("1.581e5"), "1.581×10⁵");
        assert_eq!(number("2.0e-7"), "2.0×10⁻⁷");
        assert_eq!(f2(-0.001), "0.00");
    }
}
