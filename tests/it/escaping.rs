//! Text from problem files and sheets in the answer keys: LaTeX that always compiles (or a
//! refusal naming the file, key and character) and Markdown without raw HTML or script links.

use mdof_report::render::{latex, markdown};
use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mdof-escaping-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn mdof(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn have_pdflatex() -> bool {
    let ok = Command::new("pdflatex")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        println!("note: pdflatex is not installed; the PDF is not checked");
    }
    ok
}

/// The three sledges with another title, description and one more parameter description
/// (each a TOML string as written).
fn sledges(title: &str, description: &str, parameter: &str) -> String {
    format!(
        r#"title = {title}
description = {description}
coordinates = ["x1", "x2", "x3"]

[parameters]
M = {{ value = "1 kg", description = "mass of the middle sledge" }}
k = {{ value = "1 N/m", description = "coupling stiffness" }}
zz = {{ description = {parameter} }}

[energies]
kinetic = "1/2*(2*M)*x1'^2 + 1/2*M*x2'^2 + 1/2*(2*M)*x3'^2"
potential = "1/2*k*(x1 - x2)^2 + 1/2*k*(x2 - x3)^2"
"#
    )
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn escape_functions() {
    assert_eq!(latex::escape("a\n\n  b\tc"), "a b c");
    assert_eq!(
        latex::escape("50% of $5 & #1_x"),
        "50\\% of $\\$$5 \\& \\#1\\_x"
    );
    assert_eq!(
        latex::escape("é ß Ł ω Δ –"),
        "\\'{e} \\ss{} \\L{} $\\omega$ $\\Delta$ --"
    );
    assert_eq!(latex::escape("[a] <b> | ~^\\"), "{[}a{]} \\textless{}b\\textgreater{} \\textbar{} \\textasciitilde{}\\textasciicircum{}\\textbackslash{}");
    assert_eq!(latex::escape("x😀y"), "x?y");
    assert_eq!(latex::unsupported("Ångström, α ± β … “ok”"), None);
    assert_eq!(latex::unsupported("a 😀"), Some('😀'));
    assert_eq!(latex::unsupported("振動"), Some('振'));
    assert_eq!(latex::unsupported("bell\u{7}"), Some('\u{7}'));
    assert_eq!(
        markdown::escape("<b>&amp;</b> $x$ a\\b"),
        "&lt;b&gt;&amp;amp;&lt;/b&gt; \\$x\\$ a\\\\b"
    );
    assert_eq!(markdown::escape("# a\n\nb"), "# a b");
    assert_eq!(
        markdown::escape("[a](JavaScript:alert(1)) [b](https://x.org) [c]( data:text/html,x \"t\") [d](java\\script:x) [e](javascript\\:x)"),
        "[a] [b](https://x.org) [c] [d](java\\\\script:x) [e]"
    );
    assert_eq!(markdown::escape("[r]: vbscript:x y"), "[r]: y");
}

#[test]
fn latex_refuses_characters_the_fonts_cannot_show() {
    let dir = scratch("refuse");
    let p = write(
        &dir,
        "emoji.toml",
        &sledges("\"Sledges 😀 on ice\"", "\"On ice.\"", "\"spare\""),
    );
    let (status, _, err) = mdof(&["solve", &p, "--format", "tex"]);
    assert_eq!(status, 2, "{err}");
    assert!(
        err.starts_with(
            "error: the title contains 😀 (U+1F600), which the PDF fonts cannot show\n"
        ),
        "{err}"
    );
    assert!(
        err.contains(&format!("--> {p}:1:18 (key `title`)")),
        "{err}"
    );
    assert!(err.contains("= help: "), "{err}");
    // the other formats show it
    for format in ["text", "json", "md"] {
        let (status, out, err) = mdof(&["solve", &p, "--format", format]);
        assert_eq!(status, 0, "{err}");
        assert!(out.contains('😀'), "{format}");
    }
    // written as a TOML escape, in the description; in a parameter's description
    let p = write(
        &dir,
        "cjk.toml",
        &sledges("\"Sledges\"", "\"\\u632F\\u52D5\"", "\"spare\""),
    );
    let (status, _, err) = mdof(&["solve", &p, "--format", "tex"]);
    assert_eq!(status, 2, "{err}");
    assert!(
        err.contains("the description contains 振 (U+632F)")
            && err.contains(&format!("--> {p}:2:15 (key `description`)")),
        "{err}"
    );
    let p = write(
        &dir,
        "param.toml",
        &sledges("\"Sledges\"", "\"On ice.\"", "\"a \\u0007 bell\""),
    );
    let (status, _, err) = mdof(&["solve", &p, "--format", "tex"]);
    assert_eq!(status, 2, "{err}");
    assert!(
        // refused when read, in every format (issue 22: printed raw in text and Markdown)
        err.contains("holds an invisible character (U+0007, a control character)")
            && err.contains("(key `parameters.zz.description`)")
            && !err.contains('\u{7}'),
        "{err}"
    );
    // in a sheet: its own title and course, and its problems
    let emoji = dir.join("emoji.toml");
    for (sheet, key) in [
        (
            format!("title = \"T 🎓\"\nproblems = [{emoji:?}]\n"),
            "title",
        ),
        (
            format!("title = \"T\"\ncourse = \"C ☃\"\nproblems = [{emoji:?}]\n"),
            "course",
        ),
        (format!("title = \"T\"\nproblems = [{emoji:?}]\n"), "title"),
    ] {
        let s = write(&dir, "sheet.toml", &sheet);
        let out = dir.join("out/key");
        let (status, _, err) = mdof(&["sheet", &s, "-o", out.to_str().unwrap(), "--no-pdf"]);
        assert_eq!(status, 2, "{err}");
        assert!(
            err.contains("which the PDF fonts cannot show")
                && err.contains(&format!("(key `{key}`)")),
            "{err}"
        );
    }
}

#[test]
fn latex_typesets_every_special_character_and_blank_lines_in_titles() {
    let dir = scratch("typeset");
    let specials = r#"50 % of $5 & #1 _x_ ^ ~ \\ {a} [b] <c> | "q""#;
    let title = format!(
        "\"\"\"Schlitten — Ångström & Éléonore’s “test” …\n\nα, β, ω; 3 × 2 ± 1 ° µ Łódź Dvořák {specials}\"\"\""
    );
    let p = write(
        &dir,
        "fancy.toml",
        &sledges(
            &title,
            &format!("\"\"\"First – paragraph.\n\n\n[ second ] {specials}\"\"\""),
            &format!(
                "\"stiffness\\n\\nin kN/m {}\"",
                specials.replace('"', "\\\"")
            ),
        ),
    );
    let sheet = write(
        &dir,
        "sheet.toml",
        &format!(
            "title = \"\"\"Tutorial {specials}\n\n— Ω\"\"\"\ncourse = \"Cours d’été: α & ω\"\nproblems = [\"fancy.toml\"]\n"
        ),
    );
    let base = dir.join("out/key");
    let (status, out, err) = mdof(&["sheet", &sheet, "-o", base.to_str().unwrap()]);
    assert_eq!(status, 0, "{err}\n{out}");
    let tex = std::fs::read_to_string(dir.join("out/key.tex")).unwrap();
    assert!(tex.is_ascii(), "non-ASCII in the LaTeX");
    let heading = tex
        .lines()
        .find(|l| l.starts_with("\\subsection*{Problem 1:"))
        .unwrap();
    assert!(
        heading.contains("Schlitten --- \\r{A}ngstr\\\"{o}m \\& \\'{E}l\\'{e}onore's ``test'' \\ldots{} $\\alpha$"),
        "{heading}"
    );
    let single = dir.join("single.tex");
    let (status, _, err) = mdof(&[
        "solve",
        &p,
        "--format",
        "tex",
        "-o",
        single.to_str().unwrap(),
    ]);
    assert_eq!(status, 0, "{err}");
    if have_pdflatex() {
        assert!(
            std::fs::read(dir.join("out/key.pdf"))
                .unwrap()
                .starts_with(b"%PDF"),
            "no PDF: {out}"
        );
        let run = Command::new("pdflatex")
            .current_dir(&dir)
            .args(["-interaction=nonstopmode", "-halt-on-error", "single.tex"])
            .output()
            .unwrap();
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stdout)
        );
    }
}

#[test]
fn markdown_keys_carry_no_raw_html_nor_script_links() {
    let dir = scratch("markdown");
    let p = write(
        &dir,
        "xss.toml",
        &sledges(
            "\"<script>alert(1)</script> [x](javascript:alert(1))\"",
            "\"\"\"<img src=x onerror=alert(1)> [click](JavaScript:alert(1)) [ok](https://example.org) [d](data:text/html,x) [f]( vbscript:x)\n\n[ref]: javascript:alert(2)\n\nA formula $x</math><script>alert(9)</script>$ and $a <b> c$.\n\"\"\"",
            "\"<b onmouseover=alert(1)>bold</b> | pipe\\n\\nnext [l](javascript:x)\"",
        ),
    );
    let sheet = write(
        &dir,
        "sheet.toml",
        "title = \"<i>T</i> [t](javascript:t)\"\ncourse = \"<u>C</u> & [c](vbscript:c)\"\nproblems = [\"xss.toml\"]\n",
    );
    let single = dir.join("single.md");
    let (status, _, err) = mdof(&[
        "solve",
        &p,
        "--format",
        "md",
        "-o",
        single.to_str().unwrap(),
    ]);
    assert_eq!(status, 0, "{err}");
    let (status, stdout, err) = mdof(&["solve", &p, "--format", "md"]);
    assert_eq!(status, 0, "{err}");
    let base = dir.join("out/key");
    let (status, _, err) = mdof(&["sheet", &sheet, "-o", base.to_str().unwrap(), "--no-pdf"]);
    assert_eq!(status, 0, "{err}");
    for (name, text) in [
        ("single.md", std::fs::read_to_string(&single).unwrap()),
        ("stdout", stdout),
        (
            "key.md",
            std::fs::read_to_string(dir.join("out/key.md")).unwrap(),
        ),
        (
            "key-questions.md",
            std::fs::read_to_string(dir.join("out/key-questions.md")).unwrap(),
        ),
    ] {
        let lower = text.to_lowercase();
        for bad in [
            "<script",
            "<img",
            "<b",
            "<i>",
            "<u>",
            "javascript:",
            "vbscript:",
            "data:",
        ] {
            assert!(!lower.contains(bad), "{name} contains `{bad}`:\n{text}");
        }
        assert!(text.contains("[ok](https://example.org)"), "{name}");
        assert!(text.contains("&lt;script&gt;"), "{name}");
        // issue 22: formulas too, read as TeX by a math renderer
        assert!(
            text.contains("$x\\lt /math>\\lt script>alert(9)\\lt /script>$"),
            "{name}:\n{text}"
        );
        assert!(text.contains("$a \\lt b> c$"), "{name}");
        // the parameter's description stays in its table row
        let row = text.lines().find(|l| l.contains("bold")).unwrap();
        assert!(
            row.starts_with('|') && row.ends_with('|') && row.contains("\\| pipe next [l]"),
            "{row}"
        );
    }
    let key = std::fs::read_to_string(dir.join("out/key.md")).unwrap();
    assert!(
        key.starts_with("# &lt;i&gt;T&lt;/i&gt; [t] — answers\n\n*&lt;u&gt;C&lt;/u&gt; &amp; [c]*"),
        "{key}"
    );
}

#[test]
fn math_typed_in_a_description_compiles_or_is_shown_as_typed() {
    let dir = scratch("description-math");
    // a stray alignment tab, a matrix, and TeX pdflatex would stop on (an unknown command,
    // a double subscript, a missing argument, an unpaired \left)
    let description = r#"'''Compare $x < y > z & w$; the mass matrix is $[M] = \begin{bmatrix} m & 0 \\ 0 & m \end{bmatrix}$; not TeX: $\foo$, $x_1_2$, $\frac{a}$, $\left( x$.'''"#;
    let p = write(
        &dir,
        "math.toml",
        &sledges("\"Math\"", description, "\"a spare symbol\""),
    );
    let sheet = write(
        &dir,
        "sheet.toml",
        "title = \"Math sheet\"\nproblems = [\"math.toml\"]\n",
    );
    let base = dir.join("out/key");
    let (status, out, err) = mdof(&["sheet", &sheet, "-o", base.to_str().unwrap()]);
    assert_eq!(status, 0, "{err}\n{out}");
    let tex = std::fs::read_to_string(dir.join("out/key.tex")).unwrap();
    assert!(tex.contains("$x < y > z \\& w$"), "{tex}");
    assert!(
        tex.contains("$[M] = \\begin{bmatrix} m & 0 \\\\ 0 & m \\end{bmatrix}$"),
        "{tex}"
    );
    assert!(tex.contains("$\\$$\\textbackslash{}foo$\\$$"), "{tex}");
    let md = std::fs::read_to_string(dir.join("out/key.md")).unwrap();
    assert!(md.contains("$x < y > z \\& w$"), "{md}");
    assert!(
        md.contains("$[M] = \\begin{bmatrix} m & 0 \\\\ 0 & m \\end{bmatrix}$"),
        "{md}"
    );
    let (status, text, err) = mdof(&["solve", &p]);
    assert_eq!(status, 0, "{err}");
    assert!(
        text.contains("$[M] = \\begin{bmatrix} m & 0 \\\\ 0 & m \\end{bmatrix}$"),
        "{text}"
    );
    if have_pdflatex() {
        assert!(
            std::fs::read(dir.join("out/key.pdf"))
                .unwrap()
                .starts_with(b"%PDF"),
            "no PDF: {out}"
        );
    }
}
