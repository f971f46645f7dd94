//! The sketches' labels: names and expressions as rich text, their widths, and the
//! placer that puts each where it meets no other label; the labels of masses and
//! connectors as typed.

use crate::figures::scene::{
    label_width, split_symbol, Anchor, Label, Rect, Scene, Size, Span, Text, Weight, ASCENT,
    DESCENT,
};
use mdof_input::elements::{ConnectorKind, Elements};

/// A label from a name or an expression in the problem-file syntax: names as symbols,
/// whole-number powers raised, the rest as text (`*` dropped): `2*m` is 2m, `m1 + me` is
/// m₁ + mₑ, `L^3` is L³.
pub(crate) fn label_of(text: &str) -> Label {
    let mut spans = Vec::new();
    let mut rest = text;
    let mut plain = String::new();
    while let Some(c) = rest.chars().next() {
        if c == '^' {
            let digits: String = rest[1..].chars().take_while(char::is_ascii_digit).collect();
            if !digits.is_empty() {
                if !plain.is_empty() {
                    spans.push(Span::Text(std::mem::take(&mut plain)));
                }
                rest = &rest[1 + digits.len()..];
                spans.push(Span::Power(digits));
                continue;
            }
        }
        if c.is_ascii_alphabetic() || c == '_' {
            let end = rest
                .char_indices()
                .find(|(_, ch)| !(ch.is_ascii_alphanumeric() || *ch == '_' || *ch == '\''))
                .map_or(rest.len(), |(i, _)| i);
            if !plain.is_empty() {
                spans.push(Span::Text(std::mem::take(&mut plain)));
            }
            spans.push(Span::Symbol(rest[..end].to_string()));
            rest = &rest[end..];
            continue;
        }
        if c != '*' {
            plain.push(c);
        }
        rest = &rest[c.len_utf8()..];
    }
    if !plain.is_empty() {
        spans.push(Span::Text(plain));
    }
    Label(spans)
}

/// A conservative width of a label: the larger of the scene's metrics and a plain
/// 0.6 em a character.
pub(super) fn width(label: &Label, size: f64) -> f64 {
    let chars: f64 = label
        .0
        .iter()
        .map(|s| match s {
            Span::Text(t) | Span::Number(t) => t.chars().count() as f64 * 0.6,
            Span::Power(p) => p.chars().count() as f64 * 0.45,
            Span::Symbol(n) => {
                let (stem, sub, primes) = split_symbol(n);
                let stem = if crate::figures::scene::greek(stem).is_some() {
                    1
                } else {
                    stem.chars().count()
                };
                0.6 * stem as f64
                    + sub.map_or(0.0, |x| 0.6 * x.chars().count() as f64)
                    + 0.2 * primes as f64
            }
        })
        .sum();
    label_width(label, size, Weight::Normal).max(chars * size) + 2.0
}

/// Places texts where they meet no other text and stay inside the figure.
pub(super) struct Placer {
    pub(super) taken: Vec<Rect>,
    pub(super) width: f64,
}

impl Placer {
    pub(super) fn bounds(label: &Label, at: (f64, f64), anchor: Anchor) -> Rect {
        let s = Size::Normal.units();
        let w = width(label, s);
        let x0 = match anchor {
            Anchor::Start => at.0,
            Anchor::Middle => at.0 - w / 2.0,
            Anchor::End => at.0 - w,
        };
        Rect::new(
            (x0, at.1 - ASCENT * s - 1.0),
            (x0 + w, at.1 + DESCENT * s + 1.0),
        )
    }

    /// The first candidate position that is free; the first one when none is.
    pub(super) fn place(
        &mut self,
        scene: &mut Scene,
        label: Label,
        candidates: &[((f64, f64), Anchor)],
    ) {
        let inside = |r: &Rect, w: f64| r.min.0 >= 1.0 && r.max.0 <= w - 1.0;
        let mut chosen = None;
        for &(at, anchor) in candidates {
            let r = Self::bounds(&label, at, anchor);
            if inside(&r, self.width) && self.taken.iter().all(|t| !t.intersects(&r)) {
                chosen = Some((at, anchor, r));
                break;
            }
        }
        let (at, anchor, r) = chosen.unwrap_or_else(|| {
            // move the last candidate up until it is free
            let (mut at, anchor) = candidates[candidates.len() - 1];
            let mut r = Self::bounds(&label, at, anchor);
            let mut tries = 0;
            while self.taken.iter().any(|t| t.intersects(&r)) && tries < 40 {
                at.1 -= 4.0;
                r = Self::bounds(&label, at, anchor);
                tries += 1;
            }
            (at, anchor, r)
        });
        self.taken.push(r);
        scene.text(Text::new(at, label, anchor));
    }
}

/// The label of the masses at a coordinate.
pub(super) fn mass_label(el: &Elements, i: usize) -> Label {
    let parts: Vec<String> = el
        .masses
        .iter()
        .filter(|m| m.coordinate == i && m.ratio.is_one())
        .map(|m| m.value.text.trim().to_string())
        .collect();
    let text = if parts.is_empty() {
        el.masses
            .iter()
            .find(|m| m.coordinate == i)
            .map(|m| m.value.text.trim().to_string())
            .unwrap_or_default()
    } else {
        parts.join(" + ")
    };
    quantity_label(&text)
}

/// A value as typed: a number with a unit, or an expression.
pub(super) fn quantity_label(text: &str) -> Label {
    match mdof_input::units::split_quantity(text) {
        Some((n, u)) => Label(vec![
            Span::Number(text[..n].trim().to_string()),
            Span::Text(format!(" {}", text[u..].trim())),
        ]),
        None => label_of(text),
    }
}

pub(super) fn connector_label(el: &Elements, kind: ConnectorKind, k: usize) -> Label {
    let c = match kind {
        ConnectorKind::Spring => &el.springs[k],
        ConnectorKind::Damper => &el.dampers[k],
    };
    match &c.typed {
        Some(t) => quantity_label(t.text.trim()),
        // a stiffness from a formula: the formula in the parameters (12 EI/h^3)
        None => label_of(&mdof_algebra::print::text(&c.value)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_label_raises_whole_powers() {
        assert_eq!(
            label_of("3*EI_r/L_r^3").0,
            vec![
                Span::Text("3".into()),
                Span::Symbol("EI_r".into()),
                Span::Text("/".into()),
                Span::Symbol("L_r".into()),
                Span::Power("3".into()),
            ]
        );
        // a caret before anything but digits stays as written
        assert_eq!(
            label_of("k^n").0,
            vec![
                Span::Symbol("k".into()),
                Span::Text("^".into()),
                Span::Symbol("n".into())
            ]
        );
    }
}
