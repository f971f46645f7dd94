//! Answer keys: one problem, or a whole sheet, as Markdown, LaTeX and HTML documents.

use crate::block::Block;
use crate::document::Document;
use crate::render::html::Html;
use crate::render::latex::Latex;
use crate::render::markdown::{self, Markdown, Rendered};
use crate::render::tex::Tex;
use crate::steps::Context;

/// A Markdown document with its figures (name, SVG), linked from `figure_dir`; without a
/// folder the figures are left out (standard output has nowhere to put them).
pub fn markdown(
    title: Option<(&str, Option<&str>)>,
    body: &[Block],
    figure_dir: Option<&str>,
    digits: usize,
) -> Rendered {
    let mut head = String::new();
    if let Some((t, course)) = title {
        head.push_str(&format!("# {}\n\n", markdown::escape(t)));
        if let Some(c) = course {
            head.push_str(&format!("*{}*\n\n", markdown::escape(c)));
        }
    }
    let renderer = Markdown {
        tex: Tex { digits },
        figure_dir: figure_dir.map(str::to_string),
    };
    let mut r = renderer.render(body);
    r.text = format!("{head}{}", r.text);
    r
}

/// A standalone LaTeX document: the title (and course) over the blocks.
pub fn latex(title: &str, course: Option<&str>, body: &[Block], digits: usize) -> String {
    Latex {
        tex: Tex { digits },
    }
    .document(title, course, body)
}

/// One problem's answer key in Markdown, its figures linked from `figure_dir`.
pub fn problem_markdown(doc: &Document, figure_dir: Option<&str>, digits: usize) -> Rendered {
    let mut body = doc.blocks(true, &Context::default());
    if figure_dir.is_none() && body.iter().any(|b| matches!(b, Block::Figure(_))) {
        body.push(crate::block::note(
            crate::note::NoteCode::NoFigureFiles,
            "",
            "The figures are written with the key when it goes to a file (-o FILE.md).",
        ));
    }
    markdown(None, &body, figure_dir, digits)
}

/// One problem's answer key as a standalone LaTeX document titled by the problem.
pub fn problem_latex(doc: &Document, digits: usize) -> String {
    let body = doc.blocks(true, &Context::default());
    // the document's title is the problem's: its own heading would repeat it
    latex(&doc.title, None, &body[1..], digits)
}

/// A self-contained HTML page (formulas as MathML, figures inline).
pub fn html(title: &str, course: Option<&str>, body: &[Block], digits: usize) -> String {
    Html { digits }.document(title, course, body)
}

/// One problem's answer key as a self-contained HTML page titled by the problem.
pub fn problem_html(doc: &Document, digits: usize) -> String {
    let body = doc.blocks(true, &Context::default());
    // the page's title is the problem's: its own heading would repeat it
    html(&doc.title, None, &body[1..], digits)
}
