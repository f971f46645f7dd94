//! Markdown (GitHub-flavoured): math in `$...$` and `$$...$$`, read by GitHub's MathJax and
//! by KaTeX; figures as relative links to SVG files with their captions.

use super::tex::Tex;
use crate::block::{Block, Inline};

/// A rendered document and the figure files it links to (name, SVG).
pub struct Rendered {
    /// The Markdown.
    pub text: String,
    /// The figures it links: file stem and SVG.
    pub figures: Vec<(String, String)>,
}

/// Link targets that run code or embed content when clicked: dropped from text.
const UNSAFE_SCHEMES: &[&str] = &["javascript:", "vbscript:", "data:"];

/// Whether a link destination (as written after `](` or `]:`) starts with an unsafe
/// scheme, read the way a Markdown parser and a browser read it: backslash escapes
/// removed, case ignored, leading white space, controls and `<` skipped.
fn unsafe_target(dest: &[char]) -> bool {
    let mut norm = String::new();
    let mut chars = dest.iter().copied().peekable();
    while let Some(c) = chars.next() {
        if c == '\\' && chars.peek().is_some_and(|n| n.is_ascii_punctuation()) {
            continue;
        }
        if c.is_whitespace() || c.is_control() || (c == '<' && norm.is_empty()) {
            if norm.is_empty() {
                continue;
            }
            break;
        }
        norm.extend(c.to_lowercase());
        if norm.len() >= 12 {
            break;
        }
    }
    UNSAFE_SCHEMES.iter().any(|s| norm.starts_with(s))
}

/// The text without the targets of `[text](javascript:...)` links (and `vbscript:`,
/// `data:`), inline or as reference definitions (`[x]: javascript:...`); the link text stays.
fn drop_unsafe_links(s: &str) -> String {
    let chars: Vec<char> = s.chars().collect();
    let mut out = String::with_capacity(s.len());
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        out.push(c);
        i += 1;
        if c != ']' || !matches!(chars.get(i), Some('(' | ':')) {
            continue;
        }
        if !unsafe_target(&chars[i + 1..]) {
            continue;
        }
        if chars[i] == '(' {
            // skip to the matching parenthesis (destination and title)
            let mut depth = 0;
            while i < chars.len() {
                match chars[i] {
                    '\\' => i += 1,
                    '(' => depth += 1,
                    ')' => {
                        depth -= 1;
                        if depth == 0 {
                            i += 1;
                            break;
                        }
                    }
                    _ => {}
                }
                i += 1;
            }
        } else {
            // `]:` then the destination, up to the next white space after it
            out.push(':');
            i += 1;
            while i < chars.len() && chars[i].is_whitespace() {
                i += 1;
            }
            while i < chars.len() && !chars[i].is_whitespace() {
                i += 1;
            }
        }
    }
    out
}

/// Escape plain text from a problem file (or mdof's own) for Markdown: raw HTML cannot
/// form (`<`, `>`, `&` become entities), `$` and `\` cannot start math or swallow an
/// escape, every run of white space is one space (a heading or table cell stays on its
/// line), control characters become U+FFFD, and links to `javascript:`, `vbscript:` and
/// `data:` URLs lose their target. Other Markdown (emphasis, safe links) is kept.
pub fn escape(s: &str) -> String {
    let s = if s.contains(']') {
        drop_unsafe_links(s)
    } else {
        s.to_string()
    };
    let mut out = String::with_capacity(s.len());
    let mut space = false;
    for c in s.chars() {
        if c.is_whitespace() {
            if !space {
                out.push(' ');
            }
            space = true;
            continue;
        }
        space = false;
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '$' => out.push_str("\\$"),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}

/// The Markdown renderer (GitHub's dialect, formulas as `$...$` TeX).
pub(crate) struct Markdown {
    /// How formulas are written.
    pub(crate) tex: Tex,
    /// Where the figures are linked from; None when they are not written (standard output).
    pub(crate) figure_dir: Option<String>,
}

impl Markdown {
    fn inlines(&self, items: &[Inline]) -> String {
        items
            .iter()
            .map(|i| match i {
                Inline::Text(s) => escape(s),
                Inline::Math(x) => format!("${}$", self.tex.math(x).trim()),
                Inline::Bold(s) => format!("**{}**", escape(s)),
                Inline::Emph(s) => format!("*{}*", escape(s)),
                Inline::Code(s) => format!("`{}`", s.replace('`', "'")),
                Inline::Tex(s) => match crate::markup::engine_tex(s) {
                    Some(tex) => format!("${tex}$"),
                    None => escape(&format!("${s}$")),
                },
            })
            .collect()
    }

    /// The blocks as Markdown, with the figures to write beside it.
    pub(crate) fn render(&self, blocks: &[Block]) -> Rendered {
        let mut text = String::new();
        let mut figures = Vec::new();
        for b in blocks {
            match b {
                Block::Heading(level, s) => {
                    text.push_str(&format!(
                        "{} {}\n\n",
                        "#".repeat(*level as usize),
                        escape(s)
                    ));
                }
                Block::Para(items) => {
                    text.push_str(&self.inlines(items));
                    text.push_str("\n\n");
                }
                Block::Display(lines) => {
                    text.push_str(&format!("$$\n{}\n$$\n\n", self.tex.display(lines)));
                }
                Block::Table(t) => {
                    let cells = |r: &Vec<Vec<Inline>>| -> String {
                        format!(
                            "| {} |",
                            r.iter()
                                .map(|c| self.inlines(c).replace('|', "\\|"))
                                .collect::<Vec<_>>()
                                .join(" | ")
                        )
                    };
                    text.push_str(&cells(&t.header));
                    text.push('\n');
                    text.push_str(&format!("|{}\n", "---|".repeat(t.header.len())));
                    for r in &t.rows {
                        text.push_str(&cells(r));
                        text.push('\n');
                    }
                    text.push('\n');
                }
                Block::Bullets(items) => {
                    for i in items {
                        text.push_str(&format!("- {}\n", self.inlines(i)));
                    }
                    text.push('\n');
                }
                Block::Numbered(items) => {
                    for (k, i) in items.iter().enumerate() {
                        text.push_str(&format!("{}. {}\n", k + 1, self.inlines(i)));
                    }
                    text.push('\n');
                }
                Block::Figure(f) => {
                    if let Some(dir) = &self.figure_dir {
                        let path = if dir.is_empty() {
                            format!("{}.svg", f.name)
                        } else {
                            format!("{dir}/{}.svg", f.name)
                        };
                        let caption = escape(&f.caption);
                        text.push_str(&format!("![{caption}]({path})\n\n*{caption}*\n\n"));
                        figures.push((f.name.clone(), f.svg()));
                    }
                }
                Block::Note(n) => {
                    text.push_str(&format!("*Note.* {}\n\n", escape(&n.message)));
                }
            }
        }
        Rendered { text, figures }
    }
}
