//! LaTeX: a standalone article (amsmath, booktabs, tikz, all in a standard TeX Live) that
//! compiles with pdflatex; figures are drawn in TikZ.

use super::tex::{strip_alignment, visible_width, Tex};
use crate::block::{Block, Inline, Line};

/// Wider display lines are scaled to the text width.
const MAX_DISPLAY_WIDTH: usize = 66;
/// The most rows of one `align*`: it cannot break across pages, so a longer display (the
/// frequency equation of a long chain in symbols) is set as several, each within a page.
const ALIGN_ROWS: usize = 30;

const PREAMBLE: &str = r"\documentclass[11pt,a4paper]{article}
\usepackage[margin=2.2cm]{geometry}
\usepackage{amsmath,amssymb}
\usepackage{booktabs}
\usepackage{graphicx}
\usepackage{tikz}
\setlength{\parindent}{0pt}
\setlength{\parskip}{0.5em}
\renewcommand{\arraystretch}{1.35}
\setcounter{MaxMatrixCols}{64}
\renewcommand{\labelitemi}{$\bullet$}
\sloppy
% a display wider than the line is scaled down to it, never up
\newsavebox{\mdofbox}
\newcommand{\fitdisplay}[1]{\par\nopagebreak\begin{center}\sbox{\mdofbox}{$\displaystyle #1$}%
\ifdim\wd\mdofbox>\linewidth\typeout{mdof-shrunk \the\wd\mdofbox\space to \the\linewidth}\resizebox{\linewidth}{!}{\usebox{\mdofbox}}\else\usebox{\mdofbox}\fi\end{center}}
";

/// Latin letters with an accent that pdflatex's default (OT1) fonts build with an accent
/// command: the accent, the letters, and their base letters in the same order.
const ACCENTED: &[(&str, &str, &str)] = &[
    ("`", "ÀÈÌÒÙàèìòù", "AEIOUaeiou"),
    ("'", "ÁÉÍÓÚÝáéíóúýĆćĹĺŃńŔŕŚśŹź", "AEIOUYaeiouyCcLlNnRrSsZz"),
    ("^", "ÂÊÎÔÛâêîôûĈĉĜĝĤĥĴĵŜŝŴŵŶŷ", "AEIOUaeiouCcGgHhJjSsWwYy"),
    ("~", "ÃÑÕãñõĨĩŨũ", "ANOanoIiUu"),
    ("\"", "ÄËÏÖÜäëïöüÿŸ", "AEIOUaeiouyY"),
    ("r", "ÅåŮů", "AaUu"),
    ("c", "ÇçĢģĶķĻļŅņŖŗŞşŢţ", "CcGgKkLlNnRrSsTt"),
    ("=", "ĀāĒēĪīŌōŪū", "AaEeIiOoUu"),
    ("u", "ĂăĔĕĞğĬĭŎŏŬŭ", "AaEeGgIiOoUu"),
    (".", "ĊċĖėĠġİŻż", "CcEeGgIZz"),
    ("v", "ČčĎďĚěĽľŇňŘřŠšŤťŽž", "CcDdEeLlNnRrSsTtZz"),
    ("H", "ŐőŰű", "OoUu"),
];

/// Letters and symbols with a command of their own (text or math), all in the fonts of a
/// standard pdflatex run (OT1, OML, OMS: no TS1 companion font, no T1).
const NAMED: &[(char, &str)] = &[
    ('ß', "\\ss{}"),
    ('æ', "\\ae{}"),
    ('Æ', "\\AE{}"),
    ('ø', "\\o{}"),
    ('Ø', "\\O{}"),
    ('œ', "\\oe{}"),
    ('Œ', "\\OE{}"),
    ('ł', "\\l{}"),
    ('Ł', "\\L{}"),
    ('ı', "\\i{}"),
    ('ȷ', "\\j{}"),
    ('Ĳ', "IJ"),
    ('ĳ', "ij"),
    ('–', "--"),
    ('—', "---"),
    ('‐', "-"),
    ('‑', "-"),
    ('‒', "--"),
    ('―', "---"),
    ('‘', "`"),
    ('’', "'"),
    ('‚', ","),
    ('‛', "`"),
    ('“', "``"),
    ('”', "''"),
    ('„', ",,"),
    ('′', "$'$"),
    ('″', "$''$"),
    ('…', "\\ldots{}"),
    ('¡', "!`"),
    ('¿', "?`"),
    ('•', "$\\bullet$"),
    ('·', "$\\cdot$"),
    ('†', "$\\dagger$"),
    ('‡', "$\\ddagger$"),
    ('§', "$\\S$"),
    ('¶', "$\\P$"),
    ('°', "$^\\circ$"),
    ('±', "$\\pm$"),
    ('∓', "$\\mp$"),
    ('×', "$\\times$"),
    ('÷', "$\\div$"),
    ('−', "$-$"),
    ('¹', "$^1$"),
    ('²', "$^2$"),
    ('³', "$^3$"),
    ('¼', "$\\frac14$"),
    ('½', "$\\frac12$"),
    ('¾', "$\\frac34$"),
    ('≤', "$\\leq$"),
    ('≥', "$\\geq$"),
    ('≠', "$\\neq$"),
    ('≈', "$\\approx$"),
    ('≡', "$\\equiv$"),
    ('∼', "$\\sim$"),
    ('∝', "$\\propto$"),
    ('∞', "$\\infty$"),
    ('∂', "$\\partial$"),
    ('∇', "$\\nabla$"),
    ('∑', "$\\sum$"),
    ('∫', "$\\int$"),
    ('√', "$\\surd$"),
    ('∈', "$\\in$"),
    ('→', "$\\rightarrow$"),
    ('←', "$\\leftarrow$"),
    ('↔', "$\\leftrightarrow$"),
    ('⇒', "$\\Rightarrow$"),
    ('⇔', "$\\Leftrightarrow$"),
    ('µ', "$\\mu$"),
    ('\u{2126}', "$\\Omega$"),
    ('∆', "$\\Delta$"),
    ('α', "$\\alpha$"),
    ('β', "$\\beta$"),
    ('γ', "$\\gamma$"),
    ('δ', "$\\delta$"),
    ('ε', "$\\varepsilon$"),
    ('ϵ', "$\\epsilon$"),
    ('ζ', "$\\zeta$"),
    ('η', "$\\eta$"),
    ('θ', "$\\theta$"),
    ('ϑ', "$\\vartheta$"),
    ('ι', "$\\iota$"),
    ('κ', "$\\kappa$"),
    ('λ', "$\\lambda$"),
    ('μ', "$\\mu$"),
    ('ν', "$\\nu$"),
    ('ξ', "$\\xi$"),
    ('ο', "$o$"),
    ('π', "$\\pi$"),
    ('ϖ', "$\\varpi$"),
    ('ρ', "$\\rho$"),
    ('ϱ', "$\\varrho$"),
    ('σ', "$\\sigma$"),
    ('ς', "$\\varsigma$"),
    ('τ', "$\\tau$"),
    ('υ', "$\\upsilon$"),
    ('φ', "$\\varphi$"),
    ('ϕ', "$\\phi$"),
    ('χ', "$\\chi$"),
    ('ψ', "$\\psi$"),
    ('ω', "$\\omega$"),
    ('Γ', "$\\Gamma$"),
    ('Δ', "$\\Delta$"),
    ('Θ', "$\\Theta$"),
    ('Λ', "$\\Lambda$"),
    ('Ξ', "$\\Xi$"),
    ('Π', "$\\Pi$"),
    ('Σ', "$\\Sigma$"),
    ('Υ', "$\\Upsilon$"),
    ('Φ', "$\\Phi$"),
    ('Ψ', "$\\Psi$"),
    ('Ω', "$\\Omega$"),
    // capitals that look like Latin ones
    ('Α', "A"),
    ('Β', "B"),
    ('Ε', "E"),
    ('Ζ', "Z"),
    ('Η', "H"),
    ('Ι', "I"),
    ('Κ', "K"),
    ('Μ', "M"),
    ('Ν', "N"),
    ('Ο', "O"),
    ('Ρ', "P"),
    ('Τ', "T"),
    ('Χ', "X"),
    // spaces and invisible marks
    ('\u{a0}', "~"),
    ('\u{2009}', "\\,"),
    ('\u{202f}', "\\,"),
    ('\u{ad}', "\\-"),
    ('\u{200b}', ""),
    ('\u{2060}', ""),
    ('\u{feff}', ""),
];

/// Push the LaTeX for one character; false (and nothing pushed) when the PDF fonts cannot
/// show it.
fn push_latex(out: &mut String, c: char) -> bool {
    match c {
        '\\' => out.push_str("\\textbackslash{}"),
        // the text dollar is in the TS1 companion font; the math one is in the default fonts
        '$' => out.push_str("$\\$$"),
        '&' | '%' | '#' | '_' | '{' | '}' => {
            out.push('\\');
            out.push(c);
        }
        '~' => out.push_str("\\textasciitilde{}"),
        '^' => out.push_str("\\textasciicircum{}"),
        '<' => out.push_str("\\textless{}"),
        '>' => out.push_str("\\textgreater{}"),
        '|' => out.push_str("\\textbar{}"),
        // braced, so that text after \item or \\ is never read as an optional argument
        '[' => out.push_str("{[}"),
        ']' => out.push_str("{]}"),
        ' '..='~' => out.push(c),
        _ => {
            if let Some((_, latex)) = NAMED.iter().find(|(n, _)| *n == c) {
                out.push_str(latex);
                return true;
            }
            for (accent, letters, bases) in ACCENTED {
                if let Some(i) = letters.chars().position(|l| l == c) {
                    let base = bases.chars().nth(i).unwrap_or('?');
                    let base = match base {
                        'i' => "\\i".to_string(),
                        'j' => "\\j".to_string(),
                        b => b.to_string(),
                    };
                    out.push_str(&format!("\\{accent}{{{base}}}"));
                    return true;
                }
            }
            return false;
        }
    }
    true
}

/// Escape text for LaTeX: every special character, the Unicode letters and symbols the
/// default fonts can show (accented Latin letters, Greek letters, dashes, quotes, common
/// symbols; see `NAMED` and `ACCENTED`), every run of white space as one space (so a blank
/// line never ends a paragraph inside a heading or a table cell). Anything else becomes
/// `?`: the input edge refuses such text first (see [`unsupported`]), naming the file and key.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut space = false;
    for c in s.chars() {
        if c.is_whitespace() && !matches!(c, '\u{a0}' | '\u{2009}' | '\u{202f}') {
            if !space {
                out.push(' ');
            }
            space = true;
            continue;
        }
        space = false;
        if !push_latex(&mut out, c) {
            out.push('?');
        }
    }
    out
}

/// The first character of `s` that [`escape`] cannot write for pdflatex's default fonts
/// (an emoji, a CJK character, a control character, ...), if any.
pub fn unsupported(s: &str) -> Option<char> {
    let mut scratch = String::new();
    s.chars()
        .find(|&c| !(c.is_whitespace() || push_latex(&mut scratch, c)))
}

/// The LaTeX renderer: blocks as a document body or a whole document.
pub(crate) struct Latex {
    /// How formulas are written.
    pub(crate) tex: Tex,
}

impl Latex {
    fn inlines(&self, items: &[Inline]) -> String {
        items
            .iter()
            .map(|i| match i {
                Inline::Text(s) => escape(s),
                Inline::Math(x) => format!("${}$", self.tex.math(x).trim()),
                Inline::Bold(s) => format!("\\textbf{{{}}}", escape(s)),
                Inline::Emph(s) => format!("\\emph{{{}}}", escape(s)),
                Inline::Code(s) => format!("\\texttt{{{}}}", escape(s)),
                Inline::Tex(s) => match crate::markup::engine_tex(s) {
                    Some(tex) => format!("${tex}$"),
                    None => escape(&format!("${s}$")),
                },
            })
            .collect()
    }

    fn display(&self, lines: &[Line]) -> String {
        let rows: Vec<String> = self.tex.lines(lines);
        let wide = rows.iter().any(|l| visible_width(l) > MAX_DISPLAY_WIDTH);
        if wide {
            // each line on its own, scaled down to the line width
            return rows
                .iter()
                .map(|l| {
                    let body = strip_alignment(l);
                    if visible_width(l) > MAX_DISPLAY_WIDTH {
                        format!("\\fitdisplay{{{body}}}\n")
                    } else {
                        format!("\\[ {body} \\]\n")
                    }
                })
                .collect();
        }
        if rows.len() == 1 {
            format!("\\[ {} \\]\n", strip_alignment(&rows[0]))
        } else {
            // an align* does not break across pages: a longer display is set in parts
            rows.chunks(ALIGN_ROWS)
                .map(|part| {
                    format!(
                        "\\begin{{align*}}\n{}\n\\end{{align*}}\n",
                        part.join(" \\\\\n")
                    )
                })
                .collect()
        }
    }

    /// The blocks as LaTeX body text.
    pub(crate) fn blocks(&self, blocks: &[Block]) -> String {
        let mut out = String::new();
        for (i, b) in blocks.iter().enumerate() {
            match b {
                Block::Heading(level, s) => {
                    let cmd = match level {
                        0 | 1 => "section",
                        2 => "subsection",
                        _ => "subsubsection",
                    };
                    out.push_str(&format!("\\{cmd}*{{{}}}\n", escape(s)));
                }
                Block::Para(items) => {
                    out.push_str(&self.inlines(items));
                    // a lead-in stays in its paragraph with the display it introduces, so
                    // no page break falls between them
                    let lead_in = matches!(blocks.get(i + 1), Some(Block::Display(_)));
                    out.push_str(if lead_in { "\n" } else { "\n\n" });
                }
                Block::Display(lines) => out.push_str(&self.display(lines)),
                Block::Table(t) => {
                    let long_text = |j: usize| {
                        t.rows.iter().any(|r| {
                            r.get(j).is_some_and(|c| {
                                c.iter()
                                    .any(|i| matches!(i, Inline::Text(s) if s.chars().count() > 24))
                            })
                        })
                    };
                    let spec: String = (0..t.header.len())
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
                            r.iter()
                                .map(|c| self.inlines(c))
                                .collect::<Vec<_>>()
                                .join(" & ")
                        )
                    };
                    out.push_str(&row(&t.header));
                    out.push_str("\\midrule\n");
                    for r in &t.rows {
                        out.push_str(&row(r));
                    }
                    out.push_str("\\bottomrule\n\\end{tabular}\n\\end{center}\n\n");
                }
                Block::Bullets(items) | Block::Numbered(items) => {
                    let env = if matches!(b, Block::Numbered(_)) {
                        "enumerate"
                    } else {
                        "itemize"
                    };
                    out.push_str(&format!("\\begin{{{env}}}\n"));
                    for i in items {
                        out.push_str(&format!("\\item {}\n", self.inlines(i)));
                    }
                    out.push_str(&format!("\\end{{{env}}}\n\n"));
                }
                Block::Figure(f) => {
                    out.push_str(&format!(
                        "\\begin{{center}}\n{}\\par\\smallskip {{\\small {}}}\n\\end{{center}}\n\n",
                        f.tikz(),
                        escape(&f.caption)
                    ));
                }
                Block::Note(n) => {
                    out.push_str(&format!("\\emph{{Note.}} {}\n\n", escape(&n.message)));
                }
            }
        }
        out
    }

    /// A standalone document: title, optional course line, and the body blocks.
    pub(crate) fn document(&self, title: &str, course: Option<&str>, body: &[Block]) -> String {
        let mut out = String::from(PREAMBLE);
        out.push_str("\\begin{document}\n\\begin{center}\n");
        out.push_str(&format!("{{\\Large\\bfseries {}}}", escape(title)));
        if let Some(c) = course {
            out.push_str(&format!("\\\\[0.4em]\n{}", escape(c)));
        }
        out.push_str("\n\\end{center}\n\n");
        out.push_str(&self.blocks(body));
        out.push_str("\\end{document}\n");
        out
    }
}
