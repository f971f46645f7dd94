//! HTML: one self-contained HTML5 file (XML-well-formed, so a strict parser reads it
//! too) with inline CSS for screens, phones and print, formulas as MathML (`mathml`),
//! figures as inline SVG. Nothing external: no script, no font, no link, no image file.
//! Everything from a problem file is escaped.

use super::mathml::MathMl;
use super::tex::{visible_width, Tex};
use crate::block::{Block, Figure, Inline, Table};
use crate::figures::scene::Item;

/// The inline stylesheet of every mdof page: a readable column on a screen or a phone, wide
/// formulas and tables scrolling in their own box, and a print layout that keeps a
/// derivation, a table or a figure on one page.
pub const STYLE: &str = r#":root { color-scheme: light; --ink: #1b1f24; --muted: #57606a; --rule: #d0d7de; --note: #fff8e5; --note-rule: #d4a72c; }
* { box-sizing: border-box; }
html { -webkit-text-size-adjust: 100%; text-size-adjust: 100%; }
body { container-type: inline-size; margin: 0; color: var(--ink); background: #fff; font: 17px/1.55 Charter, "Bitstream Charter", Georgia, "DejaVu Serif", serif; }
main { max-width: 48rem; margin: 0 auto; padding: 1.5rem 1rem 3rem; }
h1, h2, h3, h4 { font-family: system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif; line-height: 1.25; margin: 1.6em 0 0.6em; break-after: avoid; }
h1 { font-size: 1.7rem; margin-top: 0.4em; }
h2 { font-size: 1.35rem; border-bottom: 1px solid var(--rule); padding-bottom: 0.2em; }
h3 { font-size: 1.12rem; }
h4 { font-size: 1rem; }
.course { color: var(--muted); font-style: italic; margin-top: -0.3em; }
p, li { overflow-wrap: break-word; }
math { font-family: "STIX Two Math", "Cambria Math", "Latin Modern Math", "STIX Math", "DejaVu Serif", math; font-size: 1.05em; }
mover[accent="true"] > mo:last-child { font-weight: bold; font-size: 1.3em; padding-bottom: 0.12em; }
.display { overflow-x: auto; overflow-y: hidden; margin: 0.8em 0; padding: 0.45em 0; text-align: center; }
.display, .table, figure, .wide { background: linear-gradient(to right, #fff 40%, rgba(255, 255, 255, 0)) left center / 2.5em 100% no-repeat local, linear-gradient(to left, #fff 40%, rgba(255, 255, 255, 0)) right center / 2.5em 100% no-repeat local, radial-gradient(farthest-side at 0 50%, rgba(27, 31, 36, 0.3), rgba(27, 31, 36, 0)) left center / 0.8em 100% no-repeat scroll, radial-gradient(farthest-side at 100% 50%, rgba(27, 31, 36, 0.3), rgba(27, 31, 36, 0)) right center / 0.8em 100% no-repeat scroll; background-color: #fff; scrollbar-width: thin; scrollbar-color: #8c959f transparent; }
.display > math { display: inline math; text-align: initial; }
mtable.align, mtable.broken { math-style: normal; }
.display mtable.broken { display: none; }
mtable.broken > mtr > mtd { padding: 0.2em 0; text-align: left; }
mtable.align > mtr > mtd { padding: 0.3em 0; }
mtable.align > mtr > mtd:first-child { text-align: right; }
mtable.align > mtr > mtd:last-child { text-align: left; }
mtable.matrix, mtable.det, mtable.stack { math-style: normal; }
mtable.matrix > mtr > mtd { padding: 0.3em 0.55em; }
mtable.det { border-left: 1.5px solid currentColor; border-right: 1.5px solid currentColor; margin: 0 0.2em; }
mtable.det > mtr > mtd { padding: 0.3em 0.55em; }
mtable.stack > mtr > mtd { padding: 0.25em 0; }
.table { overflow-x: auto; margin: 1em 0; }
.display, .table { margin-inline: min(0px, (100% - 100vw) / 2 + 1rem); margin-inline: min(0px, (100% - 100cqw) / 2 + 1rem); }
table { border-collapse: collapse; margin: 0 auto; }
th, td { padding: 0.35em 0.8em; text-align: left; vertical-align: top; border-bottom: 1px solid var(--rule); }
thead th { border-bottom: 2px solid var(--ink); font-family: system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif; font-size: 0.92em; }
figure { margin: 1.2em 0; text-align: center; overflow-x: auto; }
figure svg { max-width: 100%; height: auto; }
@media (max-width: 600px) { figure svg { max-width: none; } }
figcaption { color: var(--muted); font-size: 0.92em; margin-top: 0.3em; }
.note { background: var(--note); border-left: 4px solid var(--note-rule); padding: 0.5em 0.9em; margin: 1em 0; }
.note > strong { font-family: system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif; font-size: 0.9em; }
code { font-family: ui-monospace, "DejaVu Sans Mono", monospace; font-size: 0.9em; background: #f3f4f6; padding: 0.05em 0.3em; border-radius: 3px; }
.wide { display: inline-block; max-width: 100%; overflow-x: auto; overflow-y: hidden; padding: 0.25em 0; vertical-align: bottom; }
@media (max-width: 600px) { .display mrow.line { display: none; } .display mtable.broken { display: inline-table; } mtable.matrix > mtr > mtd, mtable.det > mtr > mtd { padding: 0.25em 0.3em; } mtable.det.dense { font-size: 0.85em; } }
@media (max-width: 600px) { body { font-size: 16px; } main { padding: 1rem 0.75rem 2rem; } h1 { font-size: 1.4rem; } h2 { font-size: 1.2rem; } th, td { padding: 0.3em 0.5em; } }
@media print {
  body { font-size: 11pt; }
  main { max-width: none; padding: 0; }
  .display, .table, figure, .note, table, li { break-inside: avoid; }
  .display, .table, figure, .wide { overflow: visible; background: none; }
  .display, .table { margin-inline: 0; }
  p:has(+ .display), p:has(+ .table), h1, h2, h3, h4 { break-after: avoid; }
  .note { background: none; }
  a { color: inherit; }
}
"#;

/// Escape text for HTML content or an attribute value: `<`, `>`, `&` and both quotes as
/// references, control characters as U+FFFD (white space stays as it is).
pub fn escape(s: &str) -> String {
    mdof_algebra::print::xml_escape(s)
}

/// The HTML renderer, numbers to `digits` significant figures.
pub struct Html {
    /// Significant figures of computed numbers.
    pub digits: usize,
}

/// An inline SVG with its ids (and the references to them) prefixed, so that several
/// figures on one page never share an id, and without an XML declaration.
fn inline_svg(svg: &str, prefix: &str) -> String {
    let body = match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => return String::new(),
    };
    let mut out = body.trim_end().to_string();
    for reference in [" id=\"", "url(#", "href=\"#"] {
        out = out.replace(reference, &format!("{reference}{prefix}-"));
    }
    out
}

/// The least size, in CSS pixels, of a figure's text as drawn on the screen.
pub const LEAST_FIGURE_TEXT: f64 = 11.0;

/// The width (in whole CSS pixels) below which a figure may not be scaled, so that its
/// smallest text is drawn at [`LEAST_FIGURE_TEXT`] or more; `None` for a figure without
/// text. A column narrower than this scrolls the figure in its box instead of shrinking it.
fn least_width(f: &Figure) -> Option<u32> {
    let smallest = f
        .scene
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Text(t) => Some(t.size.units()),
            _ => None,
        })
        .reduce(f64::min)?;
    // one scene unit is one SVG pixel at the drawing's own width
    let least = (f.scene.width * LEAST_FIGURE_TEXT / smallest).ceil();
    Some(least.max(1.0) as u32)
}

/// Inline formulas wider than this (in LaTeX's visible characters) get a scrolling box.
const WIDE_INLINE: usize = 32;

impl Html {
    fn tex(&self) -> Tex {
        Tex {
            digits: self.digits,
        }
    }

    fn math(&self) -> MathMl {
        MathMl {
            digits: self.digits,
        }
    }

    fn inlines(&self, items: &[Inline]) -> String {
        items
            .iter()
            .map(|i| match i {
                Inline::Text(s) => escape(s),
                Inline::Math(x) => {
                    let formula = self.math().inline(x);
                    // a long formula in a line scrolls in its own box on a narrow screen
                    if visible_width(&self.tex().math(x)) > WIDE_INLINE {
                        format!("<span class=\"wide\">{formula}</span>")
                    } else {
                        formula
                    }
                }
                Inline::Bold(s) => format!("<strong>{}</strong>", escape(s)),
                Inline::Emph(s) => format!("<em>{}</em>", escape(s)),
                Inline::Code(s) => format!("<code>{}</code>", escape(s)),
                Inline::Tex(s) => self
                    .math()
                    .typed_tex(s)
                    .unwrap_or_else(|| format!(r#"<code class="tex">{}</code>"#, escape(s))),
            })
            .collect()
    }

    fn table(&self, t: &Table) -> String {
        let cells = |r: &[Vec<Inline>], tag: &str| -> String {
            r.iter()
                .map(|c| format!("<{tag}>{}</{tag}>", self.inlines(c)))
                .collect()
        };
        let mut out = format!(
            "<div class=\"table\"><table>\n<thead><tr>{}</tr></thead>\n<tbody>\n",
            cells(&t.header, "th")
        );
        for r in &t.rows {
            out.push_str(&format!("<tr>{}</tr>\n", cells(r, "td")));
        }
        out.push_str("</tbody>\n</table></div>\n");
        out
    }

    fn figure(&self, f: &Figure) -> String {
        let caption = escape(&f.caption);
        let svg = inline_svg(&f.animated_svg(), &format!("fig-{}", escape(&f.name)));
        let mut svg = svg.replacen(
            "<svg ",
            &format!(r#"<svg role="img" aria-label="{caption}" "#),
            1,
        );
        // the least width as the start tag's last attribute
        if let (Some(w), Some(end)) = (least_width(f), svg.find('>')) {
            svg.insert_str(end, &format!(r#" style="min-width: {w}px""#));
        }
        // an animated figure is the mode shapes, each system oscillating in its mode
        let class = if f.is_animated() {
            r#" class="mode-shapes""#
        } else {
            ""
        };
        format!("<figure{class}>\n{svg}\n<figcaption>{caption}</figcaption>\n</figure>\n")
    }

    /// The blocks as an HTML fragment (no `<html>` or `<head>`), formulas as MathML.
    pub fn blocks(&self, blocks: &[Block]) -> String {
        let mut out = String::new();
        for b in blocks {
            match b {
                Block::Heading(level, s) => {
                    let h = (*level).clamp(1, 6);
                    out.push_str(&format!("<h{h}>{}</h{h}>\n", escape(s)));
                }
                Block::Para(items) => {
                    out.push_str(&format!("<p>{}</p>\n", self.inlines(items)));
                }
                Block::Display(lines) => {
                    out.push_str(&format!(
                        "<div class=\"display\">{}</div>\n",
                        self.math().display(lines)
                    ));
                }
                Block::Table(t) => out.push_str(&self.table(t)),
                Block::Bullets(items) | Block::Numbered(items) => {
                    let tag = if matches!(b, Block::Numbered(_)) {
                        "ol"
                    } else {
                        "ul"
                    };
                    out.push_str(&format!("<{tag}>\n"));
                    for i in items {
                        out.push_str(&format!("<li>{}</li>\n", self.inlines(i)));
                    }
                    out.push_str(&format!("</{tag}>\n"));
                }
                Block::Figure(f) => out.push_str(&self.figure(f)),
                Block::Note(n) => {
                    out.push_str(&format!(
                        "<aside class=\"note\"><strong>Note.</strong> {}</aside>\n",
                        escape(&n.message)
                    ));
                }
            }
        }
        out
    }

    /// A complete page: doctype, character set, viewport, title, the inline stylesheet
    /// ([`STYLE`]), the title as a heading with the course under it, and the body.
    pub fn document(&self, title: &str, course: Option<&str>, body: &[Block]) -> String {
        let mut out = String::from(
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n\
             <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n",
        );
        out.push_str(&format!("<title>{}</title>\n", escape(title)));
        out.push_str(&format!(
            "<style>\n{STYLE}</style>\n</head>\n<body>\n<main>\n"
        ));
        out.push_str(&format!("<h1>{}</h1>\n", escape(title)));
        if let Some(c) = course {
            out.push_str(&format!("<p class=\"course\">{}</p>\n", escape(c)));
        }
        out.push_str(&self.blocks(body));
        out.push_str("</main>\n</body>\n</html>\n");
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_of_inline_figures_are_their_own() {
        let svg = r##"<?xml version="1.0"?>
<svg xmlns="http://www.w3.org/2000/svg"><defs><clipPath id="c"><rect/></clipPath><path id="p"/></defs><g clip-path="url(#c)"><use href="#p"/></g></svg>
"##;
        assert_eq!(
            inline_svg(svg, "fig-modes"),
            r##"<svg xmlns="http://www.w3.org/2000/svg"><defs><clipPath id="fig-modes-c"><rect/></clipPath><path id="fig-modes-p"/></defs><g clip-path="url(#fig-modes-c)"><use href="#fig-modes-p"/></g></svg>"##
        );
        assert_eq!(inline_svg("not a drawing", "x"), "");
    }

    #[test]
    fn a_figure_is_never_narrower_than_its_smallest_text_at_11_px_needs() {
        use crate::figures::scene::{Anchor, Label, Scene, Size, Text};
        let mut scene = Scene::new(560.0);
        let figure = |scene: &Scene| Figure {
            name: "f".into(),
            caption: "c".into(),
            scene: scene.clone(),
        };
        assert_eq!(least_width(&figure(&scene)), None);
        scene.text(Text::new((10.0, 10.0), Label::text("a"), Anchor::Start));
        // 12 units drawn at 11 px: 560 * 11 / 12 = 513.3
        assert_eq!(least_width(&figure(&scene)), Some(514));
        scene.text(Text::new((10.0, 30.0), Label::text("b"), Anchor::Start).size(Size::Small));
        // small text is 11 units: the drawing's own width
        assert_eq!(least_width(&figure(&scene)), Some(560));
        let html = Html { digits: 4 }.figure(&figure(&scene));
        assert!(html.contains(r#" style="min-width: 560px">"#), "{html}");
    }
}
