//! LaTeX rendering: a standalone article (amsmath, booktabs, tikz, all in a standard TeX
//! Live) that compiles with pdflatex; figures are drawn in TikZ.

use super::blocks::{visible_width, Block, Inline};
use super::figures::escape_tex;
use super::markdown::strip_alignment;

/// Wider display lines are scaled to the text width.
const MAX_DISPLAY_WIDTH: usize = 66;

const PREAMBLE: &str = r"\documentclass[11pt,a4paper]{article}
\usepackage[margin=2.2cm]{geometry}
\usepackage{amsmath,amssymb}
\usepackage{booktabs}
\usepackage{graphicx}
\usepackage{tikz}
\setlength{\parindent}{0pt}
\setlength{\parskip}{0.5em}
\renewcommand{\arraystretch}{1.35}
\allowdisplaybreaks
\sloppy
";

fn inlines(items: &[Inline]) -> String {
    items
        .iter()
        .map(|i| match i {
            Inline::Text(s) => escape_tex(s),
            Inline::Math(s) => format!("${}$", s.trim()),
            Inline::Bold(s) => format!("\\textbf{{{}}}", escape_tex(s)),
        })
        .collect()
}

fn display(lines: &[String]) -> String {
    let wide = lines.iter().any(|l| visible_width(l) > MAX_DISPLAY_WIDTH);
    if wide {
        // each line on its own, scaled down to the line width
        return lines
            .iter()
            .map(|l| {
                let body = strip_alignment(l);
                if visible_width(l) > MAX_DISPLAY_WIDTH {
                    format!("\\begin{{center}}\\resizebox{{\\linewidth}}{{!}}{{$\\displaystyle {body}$}}\\end{{center}}\n")
                } else {
                    format!("\\[ {body} \\]\n")
                }
            })
            .collect();
    }
    if lines.len() == 1 {
        format!("\\[ {} \\]\n", strip_alignment(&lines[0]))
    } else {
        format!(
            "\\begin{{align*}}\n{}\n\\end{{align*}}\n",
            lines.join(" \\\\\n")
        )
    }
}

pub fn blocks(blocks: &[Block]) -> String {
    let mut out = String::new();
    for b in blocks {
        match b {
            Block::Heading(level, s) => {
                let cmd = match level {
                    0 | 1 => "section",
                    2 => "subsection",
                    _ => "subsubsection",
                };
                out.push_str(&format!("\\{cmd}*{{{}}}\n", escape_tex(s)));
            }
            Block::Para(items) => {
                out.push_str(&inlines(items));
                out.push_str("\n\n");
            }
            Block::Math(lines) => out.push_str(&display(lines)),
            Block::Table { header, rows } => {
                let long_text = |j: usize| {
                    rows.iter().any(|r| {
                        r.get(j).is_some_and(|c| {
                            c.iter()
                                .any(|i| matches!(i, Inline::Text(s) if s.chars().count() > 24))
                        })
                    })
                };
                let spec: String = (0..header.len())
                    .map(|j| {
                        if long_text(j) {
                            "p{0.36\\linewidth}"
                        } else {
                            "l"
                        }
                    })
                    .collect::<Vec<_>>()
                    .join(" ");
                out.push_str(&format!(
                    "\\begin{{center}}\n\\begin{{tabular}}{{{spec}}}\n\\toprule\n"
                ));
                let row = |r: &Vec<Vec<Inline>>| {
                    format!(
                        "{} \\\\\n",
                        r.iter().map(|c| inlines(c)).collect::<Vec<_>>().join(" & ")
                    )
                };
                out.push_str(&row(header));
                out.push_str("\\midrule\n");
                for r in rows {
                    out.push_str(&row(r));
                }
                out.push_str("\\bottomrule\n\\end{tabular}\n\\end{center}\n\n");
            }
            Block::Bullets(items) => {
                out.push_str("\\begin{itemize}\n");
                for i in items {
                    out.push_str(&format!("\\item {}\n", inlines(i)));
                }
                out.push_str("\\end{itemize}\n\n");
            }
            Block::Figure(f) => {
                out.push_str(&format!(
                    "\\begin{{center}}\n{}\\par\\smallskip {{\\small {}}}\n\\end{{center}}\n\n",
                    f.tikz,
                    escape_tex(&f.caption)
                ));
            }
        }
    }
    out
}

/// A standalone document: title, optional course line, and the body blocks.
pub fn document(title: &str, course: Option<&str>, body: &[Block]) -> String {
    let mut out = String::from(PREAMBLE);
    out.push_str("\\begin{document}\n\\begin{center}\n");
    out.push_str(&format!("{{\\Large\\bfseries {}}}", escape_tex(title)));
    if let Some(c) = course {
        out.push_str(&format!("\\\\[0.4em]\n{}", escape_tex(c)));
    }
    out.push_str("\n\\end{center}\n\n");
    out.push_str(&blocks(body));
    out.push_str("\\end{document}\n");
    out
}
