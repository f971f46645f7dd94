//! The blocks a worked solution is made of — headings, paragraphs with inline formulas,
//! displayed formulas, tables, lists, figures and notes — holding format-neutral
//! formulas. Every renderer reads the same blocks.

use super::figures::scene::Scene;
use super::math::{Math, Op};
use super::note::{Note, NoteCode, Remark};

/// A piece of a paragraph, a list item or a table cell.
#[derive(Clone, Debug, PartialEq)]
pub enum Inline {
    /// Plain text.
    Text(String),
    /// An inline formula.
    Math(Math),
    /// Bold text.
    Bold(String),
    /// Emphasis (italic), from a description's `*words*`.
    Emph(String),
    /// Typewriter text, from a description's `` `k1` ``.
    Code(String),
    /// TeX math typed in a description (`$\theta$`), passed on to the TeX clients.
    Tex(String),
}

/// One line of a display: a left-hand side and a chain of relations, aligned at the first.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    /// What stands before the first relation.
    pub(crate) lhs: Math,
    /// Each relation and its right-hand side, in order.
    pub(crate) chain: Vec<(Op, Math)>,
}

impl Line {
    /// `lhs = rhs`.
    pub fn eq(lhs: Math, rhs: Math) -> Line {
        Line {
            lhs,
            chain: vec![(Op::Eq, rhs)],
        }
    }

    /// A line with no relation.
    pub(crate) fn just(m: Math) -> Line {
        Line {
            lhs: m,
            chain: Vec::new(),
        }
    }

    /// A further relation: `... = a` then `.then(Op::Approx, b)` gives `... = a ≈ b`.
    pub(crate) fn then(mut self, op: Op, m: Math) -> Line {
        self.chain.push((op, m));
        self
    }
}

/// A table: a header row and rows of cells, each cell a run of inlines.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// The column headings.
    pub header: Vec<Vec<Inline>>,
    /// The rows, each with one cell per column.
    pub rows: Vec<Vec<Vec<Inline>>>,
}

/// A figure: its scene, drawn as SVG or TikZ only by a format that shows it (the Markdown
/// key writes SVG files, the LaTeX embeds TikZ, the HTML inlines SVG; the text has none).
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// File stem, unique within a document.
    pub name: String,
    /// The caption, plain text.
    pub(crate) caption: String,
    /// What is drawn.
    pub(crate) scene: Scene,
}

impl Figure {
    /// The caption, plain text.
    pub fn caption(&self) -> &str {
        &self.caption
    }

    /// The drawing as an SVG document (for Markdown and HTML).
    pub fn svg(&self) -> String {
        crate::figures::svg::render(&self.scene)
    }

    /// The drawing as an SVG document whose moving parts move (SMIL, no script), paused
    /// for reduced motion and in print (for HTML); the same as `svg` for a still figure.
    pub fn animated_svg(&self) -> String {
        crate::figures::svg::animated(&self.scene)
    }

    /// Whether the figure moves in HTML: the mode shapes, each system oscillating in its
    /// mode.
    pub fn is_animated(&self) -> bool {
        self.scene.animated()
    }

    /// The same as a TikZ picture (for LaTeX).
    pub fn tikz(&self) -> String {
        crate::figures::tikz::render(&self.scene)
    }
}

/// One block of a worked solution.
#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    /// A heading: its level and text.
    Heading(u8, String),
    /// A paragraph.
    Para(Vec<Inline>),
    /// Displayed formulas, one per line, aligned at their first relation.
    Display(Vec<Line>),
    /// A table.
    Table(Table),
    /// A bulleted list, one run of inlines per item.
    Bullets(Vec<Vec<Inline>>),
    /// A numbered list.
    Numbered(Vec<Vec<Inline>>),
    /// A figure.
    Figure(Figure),
    /// Why something a reader would expect is not shown.
    Note(Remark),
}

/// A note explaining one key of the JSON.
pub(crate) fn note(code: NoteCode, path: impl Into<String>, message: impl Into<String>) -> Block {
    Block::Note(Note::new(code, path, message).into())
}

/// A note explaining several keys of the JSON at once.
pub(crate) fn remark(code: NoteCode, paths: &[&str], message: impl Into<String>) -> Block {
    Block::Note(Remark {
        code,
        paths: paths.iter().map(|p| p.to_string()).collect(),
        message: message.into(),
    })
}

/// Plain text.
pub(crate) fn t(s: impl Into<String>) -> Inline {
    Inline::Text(s.into())
}

/// An inline formula.
pub(crate) fn m(x: Math) -> Inline {
    Inline::Math(x)
}

/// Bold text.
pub(crate) fn b(s: impl Into<String>) -> Inline {
    Inline::Bold(s.into())
}

/// A paragraph of inlines.
pub(crate) fn para(items: Vec<Inline>) -> Block {
    Block::Para(items)
}

/// A paragraph of plain text.
pub(crate) fn prose(s: impl Into<String>) -> Block {
    Block::Para(vec![t(s)])
}

/// A display of one line.
pub(crate) fn display(line: Line) -> Block {
    Block::Display(vec![line])
}

/// A table, or nothing when it would have only a header.
pub(crate) fn table(header: Vec<Vec<Inline>>, rows: Vec<Vec<Vec<Inline>>>) -> Option<Block> {
    (!rows.is_empty()).then_some(Block::Table(Table { header, rows }))
}
