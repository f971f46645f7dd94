//! Markdown rendering (GitHub-flavoured; math in `$...$` and `$$...$$` for GitHub and
//! KaTeX; figures as relative links to SVG files).

use super::blocks::{Block, Inline};

/// A rendered document and the figure files it links to (name, SVG).
pub struct Rendered {
    pub text: String,
    pub figures: Vec<(String, String)>,
}

fn inlines(items: &[Inline]) -> String {
    items
        .iter()
        .map(|i| match i {
            Inline::Text(s) => s.clone(),
            Inline::Math(s) => format!("${}$", s.trim()),
            Inline::Bold(s) => format!("**{s}**"),
        })
        .collect()
}

/// Remove the alignment `&` outside environments (a single display line needs none).
pub fn strip_alignment(line: &str) -> String {
    let mut depth = 0i32;
    let mut out = String::with_capacity(line.len());
    let mut rest = line;
    while let Some(c) = rest.chars().next() {
        if rest.starts_with("\\begin{") {
            depth += 1;
        } else if rest.starts_with("\\end{") {
            depth -= 1;
        }
        if c == '&' && depth == 0 && !out.ends_with('\\') {
            rest = &rest[1..];
            continue;
        }
        out.push(c);
        rest = &rest[c.len_utf8()..];
    }
    out
}

/// Display math: one line as is, several in an aligned environment.
pub fn display_body(lines: &[String]) -> String {
    if lines.len() == 1 {
        strip_alignment(&lines[0])
    } else {
        format!(
            "\\begin{{aligned}}\n{}\n\\end{{aligned}}",
            lines.join(" \\\\\n")
        )
    }
}

pub fn render(blocks: &[Block], figure_dir: &str) -> Rendered {
    let mut text = String::new();
    let mut figures = Vec::new();
    for b in blocks {
        match b {
            Block::Heading(level, s) => {
                text.push_str(&format!("{} {s}\n\n", "#".repeat(*level as usize)));
            }
            Block::Para(items) => {
                text.push_str(&inlines(items));
                text.push_str("\n\n");
            }
            Block::Math(lines) => {
                text.push_str(&format!("$$\n{}\n$$\n\n", display_body(lines)));
            }
            Block::Table { header, rows } => {
                let cells = |r: &Vec<Vec<Inline>>| -> String {
                    format!(
                        "| {} |",
                        r.iter()
                            .map(|c| inlines(c).replace('|', "\\|"))
                            .collect::<Vec<_>>()
                            .join(" | ")
                    )
                };
                text.push_str(&cells(header));
                text.push('\n');
                text.push_str(&format!("|{}\n", "---|".repeat(header.len())));
                for r in rows {
                    text.push_str(&cells(r));
                    text.push('\n');
                }
                text.push('\n');
            }
            Block::Bullets(items) => {
                for i in items {
                    text.push_str(&format!("- {}\n", inlines(i)));
                }
                text.push('\n');
            }
            Block::Figure(f) => {
                let path = if figure_dir.is_empty() {
                    format!("{}.svg", f.name)
                } else {
                    format!("{figure_dir}/{}.svg", f.name)
                };
                text.push_str(&format!("![{}]({path})\n\n", f.caption));
                figures.push((f.name.clone(), f.svg.clone()));
            }
        }
    }
    Rendered { text, figures }
}
