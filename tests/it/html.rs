//! HTML keys: for every library and regression problem the page is well-formed XML (so a
//! strict parser reads it as a browser does), self-contained (no script, no link, no
//! resource from elsewhere), shows no raw LaTeX, carries every formula of the Markdown key
//! as a `<math>` (its LaTeX in the annotation), and has the Markdown's headings, displays
//! and tables; text from problem files stays text; and the MathML of a fraction, a square
//! root and a matrix is exactly what MathML Core draws.

use mdof::{analyse, render, Analysis, Problem};
use mdof_report::block::Line;
use mdof_report::math::{self, Fence, Math};
use mdof_report::render::html::{self, Html};
use mdof_report::render::mathml::MathMl;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn problems() -> Vec<PathBuf> {
    let mut out = Vec::new();
    for dir in ["problems", "tests/problems"] {
        let mut v: Vec<PathBuf> = std::fs::read_dir(root().join(dir))
            .unwrap()
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        v.sort();
        out.extend(v);
    }
    out
}

fn load(path: &Path) -> Analysis {
    analyse(Problem::from_path(path).unwrap_or_else(|d| panic!("{d}")))
        .unwrap_or_else(|d| panic!("{d}"))
}

/// How many children a MathML element must have: a fraction, a script, an accent, and the
/// formula with its annotation (a browser shows only the first child of `<semantics>`).
fn arity(name: &str) -> Option<usize> {
    match name {
        "mfrac" | "msup" | "msub" | "mover" | "munder" | "mroot" | "semantics" => Some(2),
        "msubsup" | "munderover" => Some(3),
        _ => None,
    }
}

/// Check that `page` is well-formed XML (after its doctype): every tag closed in order,
/// attributes quoted and unique, every `&` a known reference, no `<` in text; and that
/// every MathML fraction, script and accent has its number of children. Returns the error
/// with its byte offset.
fn well_formed(page: &str) -> Result<(), String> {
    let body = page
        .strip_prefix("<!DOCTYPE html>\n")
        .ok_or("no <!DOCTYPE html> first")?;
    let b = body.as_bytes();
    // open elements with their count of children so far
    let mut stack: Vec<(&str, usize)> = Vec::new();
    let mut i = 0;
    let at = |i: usize, what: &str| {
        format!(
            "at byte {i}: {what}: {}",
            &body[i..(i + 80).min(body.len())]
        )
    };
    let name_end = |from: usize| {
        (from..b.len())
            .find(|&j| !(b[j].is_ascii_alphanumeric() || b[j] == b'-' || b[j] == b':'))
            .unwrap_or(b.len())
    };
    let check_refs = |text: &str, i: usize| -> Result<(), String> {
        let mut rest = text;
        while let Some(k) = rest.find('&') {
            let after = &rest[k + 1..];
            let end = after.find(';').ok_or_else(|| at(i, "& without ;"))?;
            let name = &after[..end];
            let ok = matches!(name, "amp" | "lt" | "gt" | "quot" | "apos")
                || name
                    .strip_prefix("#x")
                    .is_some_and(|h| !h.is_empty() && h.chars().all(|c| c.is_ascii_hexdigit()))
                || name
                    .strip_prefix('#')
                    .is_some_and(|d| !d.is_empty() && d.chars().all(|c| c.is_ascii_digit()));
            if !ok {
                return Err(at(i, &format!("unknown reference &{name};")));
            }
            rest = &after[end + 1..];
        }
        Ok(())
    };
    while i < b.len() {
        if b[i] != b'<' {
            let next = body[i..].find('<').map_or(b.len(), |k| i + k);
            check_refs(&body[i..next], i)?;
            i = next;
            continue;
        }
        if body[i..].starts_with("</") {
            let end = name_end(i + 2);
            let name = &body[i + 2..end];
            if b.get(end) != Some(&b'>') {
                return Err(at(i, "bad end tag"));
            }
            match stack.pop() {
                Some((open, children)) if open == name => {
                    if arity(name).is_some_and(|n| n != children) {
                        return Err(at(i, &format!("<{name}> with {children} children")));
                    }
                }
                other => return Err(at(i, &format!("</{name}> closes {other:?}"))),
            }
            i = end + 1;
            continue;
        }
        let end = name_end(i + 1);
        let name = &body[i + 1..end];
        if name.is_empty() {
            return Err(at(i, "< in text"));
        }
        // attributes
        let mut j = end;
        let mut seen = Vec::new();
        loop {
            while b.get(j).is_some_and(u8::is_ascii_whitespace) {
                j += 1;
            }
            match b.get(j) {
                Some(b'>') => {
                    if let Some(parent) = stack.last_mut() {
                        parent.1 += 1;
                    }
                    stack.push((name, 0));
                    j += 1;
                    break;
                }
                Some(b'/') if b.get(j + 1) == Some(&b'>') => {
                    if let Some(parent) = stack.last_mut() {
                        parent.1 += 1;
                    }
                    j += 2;
                    break;
                }
                Some(_) => {
                    let a_end = name_end(j);
                    let attr = &body[j..a_end];
                    if attr.is_empty()
                        || b.get(a_end) != Some(&b'=')
                        || b.get(a_end + 1) != Some(&b'"')
                    {
                        return Err(at(j, "attribute not name=\"value\""));
                    }
                    if seen.contains(&attr) {
                        return Err(at(j, &format!("attribute {attr} twice")));
                    }
                    seen.push(attr);
                    let v_end = body[a_end + 2..]
                        .find('"')
                        .map(|k| a_end + 2 + k)
                        .ok_or_else(|| at(j, "unclosed attribute value"))?;
                    let value = &body[a_end + 2..v_end];
                    if value.contains('<') {
                        return Err(at(j, "< in an attribute value"));
                    }
                    check_refs(value, j)?;
                    j = v_end + 1;
                }
                None => return Err(at(i, "unclosed tag")),
            }
        }
        i = j;
        // the stylesheet is text up to its end tag
        if name == "style" {
            let close = body[i..].find("</style>").ok_or("unclosed <style>")?;
            if body[i..i + close].contains('<') {
                return Err(at(i, "< in the stylesheet"));
            }
            i += close;
        }
    }
    match stack.as_slice() {
        [] => Ok(()),
        open => Err(format!("unclosed elements at the end: {open:?}")),
    }
}

fn unescape(s: &str) -> String {
    let mut out = String::new();
    let mut rest = s;
    while let Some(k) = rest.find('&') {
        out.push_str(&rest[..k]);
        let after = &rest[k + 1..];
        let end = after.find(';').unwrap();
        let name = &after[..end];
        let c = match name {
            "amp" => '&',
            "lt" => '<',
            "gt" => '>',
            "quot" => '"',
            "apos" => '\'',
            _ => {
                let code = match name.strip_prefix("#x") {
                    Some(h) => u32::from_str_radix(h, 16).unwrap(),
                    None => name[1..].parse().unwrap(),
                };
                char::from_u32(code).unwrap()
            }
        };
        out.push(c);
        rest = &after[end + 1..];
    }
    out.push_str(rest);
    out
}

/// The LaTeX annotations of the page's `<math>` elements: (block?, LaTeX).
fn annotations(page: &str) -> Vec<(bool, String)> {
    let mut out = Vec::new();
    let mut rest = page;
    while let Some(k) = rest.find("<math") {
        rest = &rest[k..];
        let block = rest.starts_with("<math display=\"block\"");
        let head = &rest[..rest.find('>').unwrap()];
        assert!(
            head.contains(" alttext=\""),
            "every <math> has its spoken form: {head}"
        );
        let open = "<annotation encoding=\"application/x-tex\">";
        let a = rest.find(open).expect("every <math> has an annotation") + open.len();
        let end = rest[a..].find("</annotation>").unwrap() + a;
        assert!(
            !rest[..a].contains("</math>"),
            "a <math> without its annotation"
        );
        out.push((block, unescape(&rest[a..end])));
        rest = &rest[end..];
    }
    out
}

/// The page without its annotations and stylesheet: what a reader sees as text and tags.
fn shown(page: &str) -> String {
    let mut out = String::new();
    let mut rest = page;
    loop {
        let next = ["<annotation", "<style"]
            .iter()
            .filter_map(|t| rest.find(t).map(|k| (k, *t)))
            .min();
        let Some((k, tag)) = next else { break };
        out.push_str(&rest[..k]);
        let close = if tag == "<style" {
            "</style>"
        } else {
            "</annotation>"
        };
        let e = rest[k..].find(close).unwrap() + k + close.len();
        rest = &rest[e..];
    }
    out.push_str(rest);
    out
}

/// The formulas of a Markdown key: displays (`$$ ... $$`) and inline `$...$`.
fn markdown_formulas(md: &str) -> Vec<(bool, String)> {
    let mut out = Vec::new();
    let mut parts = md.split("$$\n");
    let mut inline_text = vec![parts.next().unwrap_or("").to_string()];
    while let (Some(display), Some(after)) = (parts.next(), parts.next()) {
        out.push((true, display.trim_end_matches('\n').to_string()));
        inline_text.push(after.to_string());
    }
    for text in inline_text {
        for line in text.lines() {
            // a table cell escapes `|` in its formulas
            let line = if line.starts_with('|') {
                line.replace("\\|", "|")
            } else {
                line.to_string()
            };
            let chars: Vec<char> = line.chars().collect();
            let (mut i, mut start) = (0, None);
            while i < chars.len() {
                match chars[i] {
                    '\\' => i += 1,
                    '$' => match start.take() {
                        None => start = Some(i + 1),
                        Some(s) => out.push((false, chars[s..i].iter().collect())),
                    },
                    _ => {}
                }
                i += 1;
            }
        }
    }
    out
}

fn counts(items: &[(bool, String)]) -> BTreeMap<(bool, String), usize> {
    let mut m = BTreeMap::new();
    for x in items {
        *m.entry(x.clone()).or_insert(0) += 1;
    }
    m
}

/// The headings of a Markdown key, as text.
fn markdown_headings(md: &str) -> Vec<String> {
    md.lines()
        .filter(|l| l.starts_with('#'))
        .map(|l| {
            l.trim_start_matches('#')
                .trim()
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&amp;", "&")
                .replace("\\$", "$")
                .replace("\\\\", "\\")
        })
        .collect()
}

fn html_headings(page: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = page;
    while let Some(k) = rest.find("<h") {
        rest = &rest[k..];
        let level = rest.as_bytes()[2];
        if level.is_ascii_digit() && rest.as_bytes()[3] == b'>' {
            let end = rest.find("</h").unwrap();
            out.push(unescape(&rest[4..end]));
        }
        rest = &rest[2..];
    }
    out
}

#[test]
fn every_problem_gives_a_well_formed_self_contained_page_with_every_formula() {
    for path in problems() {
        let name = path.display().to_string();
        let a = load(&path);
        let page = render::html(&a, 4);
        well_formed(&page).unwrap_or_else(|e| panic!("{name}: not well-formed: {e}"));
        let lower = page.to_lowercase();
        for bad in [
            "<script", "src=", "href=", "<link", "@import", "<iframe", "<object", "<img",
        ] {
            assert!(!lower.contains(bad), "{name}: the page has {bad}");
        }
        assert!(
            !lower.replace("url(#", "").contains("url("),
            "{name}: a url() to a resource"
        );
        let seen = shown(&page);
        // what a problem file types as text (`F e^{j omega t}`) is shown as typed
        let typed = &a.problem().source.text;
        for raw in [
            "$", "\\frac", "\\begin", "\\left", "\\sqrt", "^{", "_{", "\\mathrm",
        ] {
            assert!(
                seen.matches(raw).count() <= typed.matches(raw).count(),
                "{name}: raw LaTeX {raw:?} outside the annotations"
            );
        }
        // every formula of the Markdown key is a <math>, with the same LaTeX
        let md = render::markdown(&a, 4);
        let ours = annotations(&page);
        let (html_formulas, md_formulas) = (counts(&ours), counts(&markdown_formulas(&md)));
        let only = |a: &BTreeMap<(bool, String), usize>, b: &BTreeMap<(bool, String), usize>| {
            a.iter()
                .filter(|(k, n)| b.get(*k) != Some(n))
                .map(|(k, n)| format!("{n} x {k:?}"))
                .collect::<Vec<_>>()
        };
        assert!(
            html_formulas == md_formulas,
            "{name}: formulas only in the HTML: {:#?}\nonly in the Markdown: {:#?}",
            only(&html_formulas, &md_formulas),
            only(&md_formulas, &html_formulas)
        );
        // the headings, displays and tables of the Markdown
        let mut md_headings = markdown_headings(&md);
        // the page's title is the problem's first heading
        md_headings.remove(0);
        let mut ours = html_headings(&page);
        assert_eq!(
            ours.remove(0),
            a.problem().title,
            "{name}: the page's heading"
        );
        assert_eq!(ours, md_headings, "{name}: headings");
        assert_eq!(
            page.matches("<div class=\"display\">").count(),
            md.matches("$$\n").count() / 2,
            "{name}: displays"
        );
        assert_eq!(
            page.matches("<table>").count(),
            md.lines().filter(|l| l.starts_with("|---|")).count(),
            "{name}: tables"
        );
        assert_eq!(
            page.matches("<figure").count(),
            page.matches("<svg ").count(),
            "{name}: a figure without its drawing"
        );
        assert!(
            page.contains("@media print") && page.contains("break-inside: avoid"),
            "{name}: no print layout"
        );
    }
}

#[test]
fn the_checker_refuses_broken_pages() {
    let ok = "<!DOCTYPE html>\n<html><p a=\"1\">x &amp; <br/> y</p></html>";
    assert_eq!(well_formed(ok), Ok(()));
    for bad in [
        "<!DOCTYPE html>\n<html><p>x</html></p>",
        "<!DOCTYPE html>\n<html><p>x</p>",
        "<!DOCTYPE html>\n<html>a < b</html>",
        "<!DOCTYPE html>\n<html>a & b</html>",
        "<!DOCTYPE html>\n<html><p a=1>x</p></html>",
        "<!DOCTYPE html>\n<html><p a=\"1\" a=\"2\">x</p></html>",
        "<html></html>",
        "<!DOCTYPE html>\n<math><msup><mi>x</mi><mn>2</mn><mn>3</mn></msup></math>",
        "<!DOCTYPE html>\n<math><mfrac><mi>x</mi></mfrac></math>",
        "<!DOCTYPE html>\n<math><semantics><mn>5</mn><mi>L</mi><annotation>5 L</annotation></semantics></math>",
    ] {
        assert!(well_formed(bad).is_err(), "accepted {bad}");
    }
}

#[test]
fn text_from_a_problem_file_stays_text() {
    let hostile = "<script>alert(1)</script>";
    let toml = format!(
        r#"title = "{hostile} & co"
description = """Watch <img src=x onerror=alert(1)> and $\\alpha$ and $\\input{{x}}$ and "quotes" ' """
coordinates = ["x1", "x2"]

[parameters]
m = {{ value = "1 kg", description = "{hostile}" }}
k = "100 N/m"

[energies]
kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
potential = "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2"
"#
    );
    let problem: Problem = toml.parse().unwrap_or_else(|d| panic!("{d}"));
    let page = render::html(&analyse(problem).unwrap(), 4);
    well_formed(&page).unwrap();
    let lower = page.to_lowercase();
    assert!(
        !lower.contains("<script") && !lower.contains("<img"),
        "{page}"
    );
    assert!(page.contains("<title>&lt;script&gt;alert(1)&lt;/script&gt; &amp; co</title>"));
    assert!(page.contains("<h1>&lt;script&gt;alert(1)&lt;/script&gt; &amp; co</h1>"));
    assert!(page.contains("Watch &lt;img src=x onerror=alert(1)&gt;"));
    assert!(page.contains("&quot;quotes&quot; &#39;"));
    // TeX this renderer reads becomes MathML; TeX it does not is shown as typed
    assert!(
        page.contains("<mi>α</mi><annotation encoding=\"application/x-tex\">\\alpha</annotation>")
    );
    assert!(page.contains("<code class=\"tex\">\\input{x}</code>"));
    assert_eq!(
        html::escape("<a href=\"x\">'&'</a>"),
        "&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;"
    );
}

fn mathml(m: &Math) -> String {
    MathMl { digits: 4 }.math(m)
}

#[test]
fn fractions_roots_and_matrices_in_mathml() {
    let x1 = math::indexed("x", 1);
    assert_eq!(
        mathml(&math::frac(math::sym("k"), math::indexed("m", 1))),
        "<mfrac><mi>k</mi><msub><mi>m</mi><mn>1</mn></msub></mfrac>"
    );
    assert_eq!(
        mathml(&Math::Root(Box::new(math::frac(
            math::sym("k"),
            math::sym("m")
        )))),
        "<msqrt><mfrac><mi>k</mi><mi>m</mi></mfrac></msqrt>"
    );
    assert_eq!(
        mathml(&Math::Matrix(
            Fence::Bracket,
            vec![vec![x1.clone(), math::int(0)], vec![Math::Int(-1), math::sym("theta2'")]]
        )),
        "<mrow><mo>[</mo><mtable class=\"matrix\"><mtr><mtd><msub><mi>x</mi><mn>1</mn></msub></mtd><mtd><mn>0</mn></mtd></mtr>\
         <mtr><mtd><mrow><mo>&#x2212;</mo><mn>1</mn></mrow></mtd><mtd><msub><mover accent=\"true\"><mi>θ</mi><mo>&#x2D9;</mo></mover><mn>2</mn></msub></mtd></mtr></mtable><mo>]</mo></mrow>"
    );
    // a determinant's bars are the table's borders: they never depend on a math font
    assert_eq!(
        mathml(&Math::Matrix(Fence::Bar, vec![vec![math::sym("a")]])),
        "<mrow><mtable class=\"det\"><mtr><mtd><mi>a</mi></mtd></mtr></mtable></mrow>"
    );
    // numbers as the other formats print them, a true minus and a raised exponent
    assert_eq!(mathml(&math::number(18.69937)), "<mn>18.70</mn>");
    assert_eq!(
        mathml(&math::number(-1.5e-7)),
        "<mrow><mrow><mo>&#x2212;</mo><mn>1.500</mn></mrow><mo>&#xD7;</mo><msup><mn>10</mn><mrow><mo>&#x2212;</mo><mn>7</mn></mrow></msup></mrow>"
    );
    assert_eq!(
        mathml(&math::quantity(math::number(3.93), "kg m^2")),
        "<mrow><mn>3.930</mn><mrow><mspace width=\"0.3333em\"/><mrow><mi mathvariant=\"normal\">kg</mi><mspace width=\"0.1667em\"/><msup><mi mathvariant=\"normal\">m</mi><mn>2</mn></msup></mrow></mrow></mrow>"
    );
    // Greek capitals upright, lower case italic, as LaTeX sets them
    assert_eq!(
        mathml(&math::row(vec![math::sym("Phi"), math::sym("omega")])),
        "<mrow><mi mathvariant=\"normal\">Φ</mi><mi>ω</mi></mrow>"
    );
}

#[test]
fn exact_values_of_a_small_problem_in_mathml() {
    let a = load(&root().join("problems/two-masses-three-springs.toml"));
    let page = render::html(&a, 4);
    // omega_1^2 = 125 (9 - sqrt 17): a square root inside parentheses that keep their size
    assert!(page.contains(
        "<mo>=</mo><mrow><mn>125</mn><mrow><mo stretchy=\"false\">(</mo><mrow><mn>9</mn><mo>&#x2212;</mo><msqrt><mn>17</mn></msqrt></mrow><mo stretchy=\"false\">)</mo></mrow></mrow><mo>&#x2248;</mo><mrow><mn>609.6</mn>"
    ));
    // [M] as a bracketed table, aligned with [K] at the equals sign
    assert!(page.contains(
        "<mtr><mtd><mrow><mo stretchy=\"false\">[</mo><mi>M</mi><mo stretchy=\"false\">]</mo></mrow></mtd><mtd><mrow><mo>=</mo><mrow><mo>[</mo><mtable class=\"matrix\"><mtr><mtd><msub><mi>m</mi><mn>1</mn></msub></mtd><mtd><mn>0</mn></mtd></mtr><mtr><mtd><mn>0</mn></mtd><mtd><msub><mi>m</mi><mn>2</mn></msub></mtd></mtr></mtable><mo>]</mo></mrow></mrow></mtd></mtr>"
    ));
    // the kinetic energy as typed: 1/2 m1 x1'^2, the exponent over the subscript
    assert!(page.contains(
        "<mfrac><mn>1</mn><mn>2</mn></mfrac><msub><mi>m</mi><mn>1</mn></msub></mrow><msubsup><mover accent=\"true\"><mi>x</mi><mo>&#x2D9;</mo></mover><mn>1</mn><mn>2</mn></msubsup>"
    ));
}

#[test]
fn a_display_of_several_lines_is_an_aligned_table_with_its_latex() {
    let lines = vec![
        Line::eq(math::sym("a"), math::int(1)),
        Line::eq(math::sym("b"), math::frac(math::int(1), math::int(2))),
    ];
    let out = MathMl { digits: 4 }.display(&lines);
    assert_eq!(
        out,
        "<math display=\"block\" alttext=\"a equals 1; b equals one half\"><semantics><mtable class=\"align\" columnalign=\"right left\">\
         <mtr><mtd><mi>a</mi></mtd><mtd><mrow><mo>=</mo><mn>1</mn></mrow></mtd></mtr>\
         <mtr><mtd><mi>b</mi></mtd><mtd><mrow><mo>=</mo><mfrac><mn>1</mn><mn>2</mn></mfrac></mrow></mtd></mtr></mtable>\
         <annotation encoding=\"application/x-tex\">\\begin{aligned}\na &amp;= 1 \\\\\nb &amp;= \\frac{1}{2}\n\\end{aligned}</annotation></semantics></math>"
    );
}

#[test]
fn figures_are_inline_svg_with_their_captions() {
    let a = load(&root().join("problems/two-masses-three-springs.toml"));
    let page = Html { digits: 4 }.document(
        "t",
        Some("course <b>"),
        &render::document(&a).blocks(true, &Default::default()),
    );
    assert!(page.contains("<p class=\"course\">course &lt;b&gt;</p>"));
    let figure = page.find("<figure>").expect("a figure");
    let rest = &page[figure..];
    assert!(rest.starts_with("<figure>\n<svg role=\"img\" aria-label=\"Natural frequencies.\" xmlns=\"http://www.w3.org/2000/svg\""));
    assert!(rest.contains("</svg>\n<figcaption>Natural frequencies.</figcaption>\n</figure>"));
}

#[test]
fn solve_writes_one_html_file_and_nothing_beside_it() {
    let dir = std::env::temp_dir().join(format!("mdof-html-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("key.html");
    let problem = root().join("problems/two-masses-three-springs.toml");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(["solve", problem.to_str().unwrap(), "--format", "html", "-o"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let page = std::fs::read_to_string(&out).unwrap();
    assert_eq!(page, render::html(&load(&problem), 4));
    let files: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert_eq!(
        files.len(),
        1,
        "the figures are inside the page, not beside it"
    );
    // standard output has the same page
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args([
            "solve",
            problem.to_str().unwrap(),
            "--format",
            "html",
            "--digits",
            "6",
        ])
        .output()
        .unwrap();
    assert!(run.status.success());
    assert_eq!(
        String::from_utf8(run.stdout).unwrap(),
        render::html(&load(&problem), 6)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_determinant_wider_than_a_phone_is_stacked_in_the_phone_form() {
    // the half car's 4x4 det(K - lambda M): on a screen one line, on a phone (the broken
    // form) each sum on two lines, its lambda term under the rest, set a little smaller
    let a = load(&root().join("problems/half-car.toml"));
    let page = Html { digits: 4 }.document(
        "t",
        None,
        &render::document(&a).blocks(true, &Default::default()),
    );
    let stacked = "<mtable class=\"det dense\"><mtr><mtd><mtable class=\"stack\" columnalign=\"left\"><mtr><mtd><mrow><msub><mi>k</mi><mn>1</mn></msub><mo>+</mo><msub><mi>k</mi><mn>2</mn></msub></mrow></mtd></mtr><mtr><mtd><mrow><mo>&#x2212;</mo><mi>m</mi><mi>λ</mi></mrow></mtd></mtr></mtable></mtd>";
    assert!(page.contains(stacked), "{page}");
    let det = page.find(stacked).expect("stacked");
    let broken = page[..det]
        .rfind("<mtable class=\"broken\"")
        .expect("a phone form");
    let line = page[..broken]
        .rfind("<mrow class=\"line\">")
        .expect("the screen form");
    assert!(line < broken && broken < det);
    // the screen form keeps the entry on one line
    assert!(page[line..broken].contains("<mtable class=\"det\"><mtr><mtd><mrow><mrow><msub><mi>k</mi><mn>1</mn></msub><mo>+</mo><msub><mi>k</mi><mn>2</mn></msub></mrow><mo>&#x2212;</mo><mi>m</mi><mi>λ</mi></mrow></mtd>"));
    assert!(page.contains("mtable.det.dense { font-size: 0.85em; }"));
}
