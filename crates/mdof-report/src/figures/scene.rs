//! A figure as a scene of primitives — lines, polylines, circles, rectangles and text —
//! in one coordinate system: units of 10/12 pt, x to the right and y downwards from the
//! top-left corner, so that 12 units are the body text of a figure (12 px in SVG,
//! `\small` = 10 pt in an 11 pt LaTeX document). Every chart computes its geometry once
//! into a scene; the SVG and TikZ back ends serialise any scene.

/// A colour of the figures' palette.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Colour {
    /// Text and axes.
    Ink,
    /// Secondary text: coordinate names, tick labels.
    Muted,
    /// Zero lines and supports.
    Grey,
    /// Grid lines.
    Faint,
    /// The data: modes, natural frequencies, iterates.
    Blue,
    /// Reference values: the operating speed, an exact value.
    Red,
    /// The resonance band.
    Band,
    White,
}

impl Colour {
    /// `RRGGBB`.
    pub(crate) fn hex(self) -> &'static str {
        match self {
            Colour::Ink => "222222",
            Colour::Muted => "444444",
            Colour::Grey => "8C8C8C",
            Colour::Faint => "E2E2E2",
            Colour::Blue => "1F5FA8",
            Colour::Red => "C0392B",
            Colour::Band => "F6D5D1",
            Colour::White => "FFFFFF",
        }
    }

    /// The name the TikZ back end defines the colour under.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Colour::Ink => "mdofink",
            Colour::Muted => "mdofmuted",
            Colour::Grey => "mdofgrey",
            Colour::Faint => "mdoffaint",
            Colour::Blue => "mdofblue",
            Colour::Red => "mdofred",
            Colour::Band => "mdofband",
            Colour::White => "white",
        }
    }
}

/// A dash pattern: the lengths on and off, in scene units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Dash {
    Solid,
    Pattern(f64, f64),
}

impl Dash {
    pub(crate) const DASHED: Dash = Dash::Pattern(5.0, 3.0);
    pub(crate) const DOTTED: Dash = Dash::Pattern(1.5, 2.0);
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Stroke {
    pub(crate) colour: Colour,
    pub(crate) width: f64,
    pub(crate) dash: Dash,
}

impl Stroke {
    pub(crate) fn solid(colour: Colour, width: f64) -> Stroke {
        Stroke {
            colour,
            width,
            dash: Dash::Solid,
        }
    }
    pub(crate) fn dashed(colour: Colour, width: f64, dash: Dash) -> Stroke {
        Stroke {
            colour,
            width,
            dash,
        }
    }
}

/// A point of a scene, (x, y) in its units.
pub type Point = (f64, f64);

/// One piece of a label.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Span {
    /// Plain text, as given (escaped by each back end).
    Text(String),
    /// A symbol named as in a problem file, rendered the way the LaTeX does: Greek names
    /// as letters, trailing digits (or `_x`) as a subscript, primes as dots.
    Symbol(String),
    /// A number as printed (`-0.5`, `18.70`, `1.581e5`): a true minus sign, exponents raised.
    Number(String),
    /// A whole-number exponent, raised: the `3` of `L^3`.
    Power(String),
}

/// Rich text: a row of spans.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Label(pub Vec<Span>);

impl Label {
    pub(crate) fn text(s: impl Into<String>) -> Label {
        Label(vec![Span::Text(s.into())])
    }
    pub(crate) fn symbol(name: impl Into<String>) -> Label {
        Label(vec![Span::Symbol(name.into())])
    }
    pub(crate) fn number(s: impl Into<String>) -> Label {
        Label(vec![Span::Number(s.into())])
    }
    pub(crate) fn then_text(mut self, s: impl Into<String>) -> Label {
        self.0.push(Span::Text(s.into()));
        self
    }
    pub(crate) fn then_symbol(mut self, name: impl Into<String>) -> Label {
        self.0.push(Span::Symbol(name.into()));
        self
    }
    pub(crate) fn then_number(mut self, s: impl Into<String>) -> Label {
        self.0.push(Span::Number(s.into()));
        self
    }

    /// A label from text in which `$name$` marks a symbol: `"$omega$ estimate (rad/s)"`.
    /// For the program's own captions; names from user files go in as `Span::Symbol`.
    pub(crate) fn markup(s: &str) -> Label {
        let mut spans = Vec::new();
        for (k, part) in s.split('$').enumerate() {
            if part.is_empty() {
                continue;
            }
            spans.push(if k % 2 == 1 {
                Span::Symbol(part.to_string())
            } else {
                Span::Text(part.to_string())
            });
        }
        Label(spans)
    }
}

/// Where a text's position is on its baseline.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Anchor {
    Start,
    Middle,
    End,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Size {
    /// 12 units: `\small` in LaTeX.
    Normal,
    /// 11 units (`\footnotesize`, 9 pt, in LaTeX): on a screen at its drawn size, the
    /// smallest text a figure has is 11 px.
    Small,
}

impl Size {
    pub(crate) fn units(self) -> f64 {
        match self {
            Size::Normal => 12.0,
            Size::Small => 11.0,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Weight {
    Normal,
    Bold,
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Text {
    /// A point on the baseline (on the rotated baseline when `vertical`).
    pub(crate) at: Point,
    pub(crate) label: Label,
    pub(crate) anchor: Anchor,
    pub(crate) size: Size,
    pub(crate) weight: Weight,
    pub(crate) colour: Colour,
    /// Turned a quarter anticlockwise, reading upwards.
    pub(crate) vertical: bool,
}

impl Text {
    pub(crate) fn new(at: Point, label: Label, anchor: Anchor) -> Text {
        Text {
            at,
            label,
            anchor,
            size: Size::Normal,
            weight: Weight::Normal,
            colour: Colour::Ink,
            vertical: false,
        }
    }
    pub(crate) fn size(mut self, size: Size) -> Text {
        self.size = size;
        self
    }
    pub(crate) fn bold(mut self) -> Text {
        self.weight = Weight::Bold;
        self
    }
    pub(crate) fn colour(mut self, colour: Colour) -> Text {
        self.colour = colour;
        self
    }
    pub(crate) fn vertical(mut self) -> Text {
        self.vertical = true;
        self
    }

    /// The box the text covers, by the metrics below.
    pub(crate) fn bounds(&self) -> Rect {
        let s = self.size.units();
        let w = label_width(&self.label, s, self.weight);
        let start = match self.anchor {
            Anchor::Start => 0.0,
            Anchor::Middle => -w / 2.0,
            Anchor::End => -w,
        };
        let (x, y) = self.at;
        if self.vertical {
            // reading upwards: along the text is -y, the ascent is -x
            Rect::new(
                (x - ASCENT * s, y - start - w),
                (x + DESCENT * s, y - start),
            )
        } else {
            Rect::new(
                (x + start, y - ASCENT * s),
                (x + start + w, y + DESCENT * s),
            )
        }
    }
}

/// An axis-aligned rectangle, `min` the top-left corner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rect {
    pub(crate) min: Point,
    pub(crate) max: Point,
}

impl Rect {
    pub(crate) fn new(a: Point, b: Point) -> Rect {
        Rect {
            min: (a.0.min(b.0), a.1.min(b.1)),
            max: (a.0.max(b.0), a.1.max(b.1)),
        }
    }
    pub(crate) fn around(c: Point, r: f64) -> Rect {
        Rect::new((c.0 - r, c.1 - r), (c.0 + r, c.1 + r))
    }
    pub(crate) fn intersects(&self, o: &Rect) -> bool {
        self.min.0 < o.max.0 && o.min.0 < self.max.0 && self.min.1 < o.max.1 && o.min.1 < self.max.1
    }
    pub(crate) fn inside(&self, o: &Rect) -> bool {
        self.min.0 >= o.min.0
            && self.max.0 <= o.max.0
            && self.min.1 >= o.min.1
            && self.max.1 <= o.max.1
    }
    pub(crate) fn width(&self) -> f64 {
        self.max.0 - self.min.0
    }
    pub(crate) fn height(&self) -> f64 {
        self.max.1 - self.min.1
    }
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Item {
    Line {
        from: Point,
        to: Point,
        stroke: Stroke,
    },
    Polyline {
        points: Vec<Point>,
        stroke: Stroke,
        /// Joined back to the first point (and filled, with `fill`).
        closed: bool,
        fill: Option<Colour>,
    },
    Circle {
        centre: Point,
        radius: f64,
        fill: Colour,
        stroke: Option<Stroke>,
    },
    Rect {
        rect: Rect,
        fill: Option<Colour>,
        stroke: Option<Stroke>,
    },
    Text(Text),
    /// An item that moves in an animated figure (the HTML key's mode shapes): drawn at one
    /// extreme of its motion, the still frame every other format shows, it swings
    /// sinusoidally to the other extreme and back.
    Moving {
        item: Box<Item>,
        swing: Swing,
    },
}

/// How a moving item swings: at phase `phi` of its period, it is at `cos(phi)` of its
/// excursion from rest; the still frame is phase 0.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Swing {
    /// Each point of the item (a line's two ends, a polyline's points, a circle's centre)
    /// is displaced by its entry from its place at rest.
    Shift(Vec<Point>),
    /// The item is turned by `degrees` (clockwise on the page, y being downwards) about
    /// `centre` from its place at rest.
    Turn { centre: Point, degrees: f64 },
}

impl Item {
    /// The points a `Swing::Shift` moves, in order.
    pub(crate) fn points(&self) -> Vec<Point> {
        match self {
            Item::Line { from, to, .. } => vec![*from, *to],
            Item::Polyline { points, .. } => points.clone(),
            Item::Circle { centre, .. } => vec![*centre],
            Item::Rect { rect, .. } => vec![rect.min],
            Item::Text(t) => vec![t.at],
            Item::Moving { item, .. } => item.points(),
        }
    }
}

/// A figure: its size and what is drawn, in order (later items on top).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Scene {
    pub(crate) width: f64,
    pub(crate) height: f64,
    pub(crate) items: Vec<Item>,
}

impl Scene {
    pub(crate) fn new(width: f64) -> Scene {
        Scene {
            width,
            height: 0.0,
            items: Vec::new(),
        }
    }
    pub(crate) fn line(&mut self, from: Point, to: Point, stroke: Stroke) {
        self.items.push(Item::Line { from, to, stroke });
    }
    pub(crate) fn polyline(&mut self, points: Vec<Point>, stroke: Stroke) {
        self.items.push(Item::Polyline {
            points,
            stroke,
            closed: false,
            fill: None,
        });
    }
    pub(crate) fn polygon(&mut self, points: Vec<Point>, stroke: Stroke, fill: Option<Colour>) {
        self.items.push(Item::Polyline {
            points,
            stroke,
            closed: true,
            fill,
        });
    }
    pub(crate) fn dot(&mut self, centre: Point, radius: f64, fill: Colour) {
        self.items.push(Item::Circle {
            centre,
            radius,
            fill,
            stroke: None,
        });
    }
    pub(crate) fn ring(&mut self, centre: Point, radius: f64, stroke: Stroke) {
        self.items.push(Item::Circle {
            centre,
            radius,
            fill: Colour::White,
            stroke: Some(stroke),
        });
    }
    pub(crate) fn rect(&mut self, rect: Rect, fill: Option<Colour>, stroke: Option<Stroke>) {
        self.items.push(Item::Rect { rect, fill, stroke });
    }
    pub(crate) fn text(&mut self, t: Text) {
        self.items.push(Item::Text(t));
    }
    /// The last item drawn made to move: shifted by `shift` (one entry per point) in its
    /// still frame from where it rests.
    pub(crate) fn shifting(&mut self, shift: Vec<Point>) {
        self.moving(|_| Swing::Shift(shift));
    }
    /// The last item drawn made to move: turned by `degrees` about `centre` in its still
    /// frame from where it rests.
    pub(crate) fn turning(&mut self, centre: Point, degrees: f64) {
        self.moving(|_| Swing::Turn { centre, degrees });
    }
    fn moving(&mut self, swing: impl FnOnce(&Item) -> Swing) {
        if let Some(item) = self.items.pop() {
            let swing = swing(&item);
            debug_assert!(match &swing {
                Swing::Shift(d) => d.len() == item.points().len(),
                Swing::Turn { .. } => true,
            });
            self.items.push(Item::Moving {
                item: Box::new(item),
                swing,
            });
        }
    }
    /// Whether anything in the scene moves.
    pub(crate) fn animated(&self) -> bool {
        self.items.iter().any(|i| matches!(i, Item::Moving { .. }))
    }

    /// The texts and circles of the scene, for checks of the layout.
    pub(crate) fn marks(&self) -> Vec<Rect> {
        fn mark(i: &Item) -> Option<Rect> {
            match i {
                Item::Text(t) => Some(t.bounds()),
                Item::Circle { centre, radius, .. } => Some(Rect::around(*centre, *radius)),
                Item::Moving { item, .. } => mark(item),
                _ => None,
            }
        }
        self.items.iter().filter_map(mark).collect()
    }

    /// The colours used, in palette order.
    pub(crate) fn colours(&self) -> Vec<Colour> {
        let mut used = Vec::new();
        let mut add = |c: Colour| {
            if !used.contains(&c) {
                used.push(c);
            }
        };
        let mut items: Vec<&Item> = Vec::new();
        for i in &self.items {
            match i {
                Item::Moving { item, .. } => items.push(item),
                i => items.push(i),
            }
        }
        for i in items {
            match i {
                Item::Line { stroke, .. } => add(stroke.colour),
                Item::Polyline { stroke, fill, .. } => {
                    add(stroke.colour);
                    fill.map(&mut add);
                }
                Item::Circle { fill, stroke, .. } => {
                    add(*fill);
                    stroke.map(|s| add(s.colour));
                }
                Item::Rect { fill, stroke, .. } => {
                    fill.map(&mut add);
                    stroke.map(|s| add(s.colour));
                }
                Item::Text(t) => add(t.colour),
                Item::Moving { .. } => {}
            }
        }
        used.sort();
        used
    }
}

/// Font metrics, as fractions of the font size: generous for a sans-serif such as
/// DejaVu Sans (Computer Modern in the LaTeX is narrower), so that boxes that do not meet
/// here do not meet on the page.
pub(crate) const ASCENT: f64 = 0.78;
pub(crate) const DESCENT: f64 = 0.28;

fn char_width(c: char) -> f64 {
    match c {
        'i' | 'j' | 'l' | '\'' | '|' | '!' => 0.30,
        'f' | 't' | 'r' | 'I' => 0.44,
        'm' | 'w' => 0.98,
        'M' | 'W' => 0.92,
        '%' => 1.0,
        ' ' | '.' | ',' | ':' | ';' => 0.34,
        '(' | ')' | '[' | ']' | '-' | '/' => 0.42,
        '=' | '+' | '−' | '±' | '×' | '<' | '>' => 0.86,
        '0'..='9' => 0.66,
        'a'..='z' => 0.64,
        'A'..='Z' => 0.76,
        '₀'..='₉' => 0.44,
        'α'..='ω' | 'Α'..='Ω' => 0.68,
        _ => 0.8,
    }
}

fn str_width(s: &str) -> f64 {
    s.chars().map(char_width).sum()
}

/// A symbol split as the LaTeX splits it: stem, subscript, primes.
pub fn split_symbol(name: &str) -> (&str, Option<&str>, usize) {
    let primes = name.chars().rev().take_while(|&c| c == '\'').count();
    let base = &name[..name.len() - primes];
    if let Some(i) = base.find('_').filter(|&i| i > 0) {
        return (
            &base[..i],
            Some(&base[i + 1..]).filter(|s| !s.is_empty()),
            primes,
        );
    }
    let digits = base
        .chars()
        .rev()
        .take_while(|c| c.is_ascii_digit())
        .count();
    if digits > 0 && digits < base.len() {
        (
            &base[..base.len() - digits],
            Some(&base[base.len() - digits..]),
            primes,
        )
    } else {
        (base, None, primes)
    }
}

/// The size of a subscript in text of size `s`: smaller, but never under the least size
/// of figure text (or the text's own, when that is less).
pub(crate) fn subscript_size(s: f64) -> f64 {
    (0.72 * s).max(Size::Small.units().min(s))
}

/// The width of a label at size `s` (in units).
pub(crate) fn label_width(label: &Label, s: f64, weight: Weight) -> f64 {
    let em: f64 = label
        .0
        .iter()
        .map(|span| match span {
            Span::Text(t) | Span::Number(t) => str_width(t),
            Span::Power(p) => 0.72 * str_width(p),
            Span::Symbol(name) => {
                let (stem, sub, primes) = split_symbol(name);
                let stem = match greek(stem) {
                    Some(_) => 0.68,
                    None => str_width(stem),
                };
                let scale = subscript_size(s) / s.max(f64::MIN_POSITIVE);
                stem + sub.map_or(0.0, |x| scale * str_width(x) + 0.05) + 0.2 * primes as f64
            }
        })
        .sum();
    let bold = if weight == Weight::Bold { 1.1 } else { 1.0 };
    em * s * bold
}

/// The Unicode letter of a Greek name (`theta` is θ), as the formulas write it.
pub fn greek(name: &str) -> Option<char> {
    mdof_algebra::print::greek_letter(name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symbols_split_like_the_latex() {
        assert_eq!(split_symbol("theta1"), ("theta", Some("1"), 0));
        assert_eq!(split_symbol("x_left"), ("x", Some("left"), 0));
        assert_eq!(split_symbol("x12''"), ("x", Some("12"), 2));
        assert_eq!(split_symbol("EI"), ("EI", None, 0));
        assert_eq!(split_symbol("_a"), ("_a", None, 0));
    }

    #[test]
    fn markup_marks_symbols() {
        assert_eq!(
            Label::markup("$omega$ estimate (rad/s)"),
            Label(vec![
                Span::Symbol("omega".into()),
                Span::Text(" estimate (rad/s)".into())
            ])
        );
    }

    #[test]
    fn vertical_text_turns_its_box() {
        let t = Text::new((20.0, 100.0), Label::text("abcd"), Anchor::Middle).vertical();
        let b = t.bounds();
        assert!(b.height() > b.width());
        assert!((b.min.1 + b.max.1) / 2.0 - 100.0 < 1e-9);
    }
}
