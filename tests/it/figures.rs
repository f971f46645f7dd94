//! The figures, checked on the SVG and TikZ text they write: nothing overlaps, names are
//! typeset as in the LaTeX and escaped, numbers carry the tables' significant figures,
//! axes tick at round values, fixed ends and rigid-body modes are shown, every figure
//! fits an A4 text width, and SVG and TikZ draw the same scene.

use crate::common;
use mdof_input::schema::Support;
use mdof_model::methods::convergence::study;
use mdof_report::block::Block;
use mdof_report::figures::{End, Ends, Frequencies, LineChart, ModeShapes, ModeTrace};
use mdof_report::steps::Context;
use mdof_report::{convergence, document};

// --- a small reader of the SVG the figures write --------------------------------------

fn attr(tag: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let i = tag.find(&key)? + key.len();
    let j = tag[i..].find('"')?;
    Some(tag[i..i + j].to_string())
}

fn num(tag: &str, name: &str) -> f64 {
    attr(tag, name)
        .unwrap_or_else(|| panic!("no {name} in {tag}"))
        .parse()
        .unwrap_or_else(|_| panic!("{name} is not a number in {tag}"))
}

/// The elements `<name .../>` or `<name ...>content</name>`: (the opening tag, content).
fn elements(svg: &str, name: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let open = format!("<{name} ");
    let mut rest = svg;
    while let Some(i) = rest.find(&open) {
        let from = &rest[i..];
        let end = from.find('>').expect("closed tag");
        let tag = from[..=end].to_string();
        if tag.ends_with("/>") {
            out.push((tag, String::new()));
            rest = &from[end + 1..];
        } else {
            let close = format!("</{name}>");
            let stop = from.find(&close).expect("closing tag");
            out.push((tag, from[end + 1..stop].to_string()));
            rest = &from[stop + close.len()..];
        }
    }
    out
}

/// Text content without tags, entities decoded.
fn plain(content: &str) -> String {
    let mut out = String::new();
    let mut in_tag = false;
    for c in content.chars() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            c if !in_tag => out.push(c),
            _ => {}
        }
    }
    out.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

#[derive(Debug, Clone, Copy)]
struct Box2 {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
}

impl Box2 {
    fn meets(&self, o: &Box2) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
}

#[derive(Debug)]
struct SvgText {
    x: f64,
    y: f64,
    text: String,
    bounds: Box2,
}

/// Texts with their boxes by ordinary sans-serif metrics (0.6 em a character, less for
/// subscript digits; ascent 0.75 em, descent 0.25 em), independent of the layout's own.
fn texts(svg: &str) -> Vec<SvgText> {
    elements(svg, "text")
        .into_iter()
        .map(|(tag, content)| {
            let (x, y) = (num(&tag, "x"), num(&tag, "y"));
            let size = attr(&tag, "font-size").map_or(12.0, |s| s.parse().unwrap());
            let bold = attr(&tag, "font-weight").is_some_and(|w| w == "bold");
            let text = plain(&content);
            let em: f64 = text
                .chars()
                .map(|c| {
                    if ('₀'..='₉').contains(&c) {
                        0.4
                    } else {
                        0.6
                    }
                })
                .sum();
            let w = em * size * if bold { 1.06 } else { 1.0 };
            let start = match attr(&tag, "text-anchor").as_deref() {
                Some("middle") => -w / 2.0,
                Some("end") => -w,
                _ => 0.0,
            };
            let (asc, desc) = (0.75 * size, 0.25 * size);
            let bounds = if attr(&tag, "transform").is_some_and(|t| t.starts_with("rotate(-90")) {
                Box2 {
                    x0: x - asc,
                    x1: x + desc,
                    y0: y - start - w,
                    y1: y - start,
                }
            } else {
                Box2 {
                    x0: x + start,
                    x1: x + start + w,
                    y0: y - asc,
                    y1: y + desc,
                }
            };
            SvgText { x, y, text, bounds }
        })
        .collect()
}

fn circles(svg: &str) -> Vec<(f64, f64, f64)> {
    elements(svg, "circle")
        .into_iter()
        .map(|(t, _)| (num(&t, "cx"), num(&t, "cy"), num(&t, "r")))
        .collect()
}

fn size_of(svg: &str) -> (f64, f64) {
    let (tag, _) = elements(svg, "svg").remove(0);
    (num(&tag, "width"), num(&tag, "height"))
}

/// No two texts or circles of a figure meet, and all are inside it.
fn assert_nothing_overlaps(svg: &str, what: &str) {
    let (w, h) = size_of(svg);
    let mut marks: Vec<(String, Box2)> = texts(svg)
        .into_iter()
        .map(|t| (format!("text {:?}", t.text), t.bounds))
        .collect();
    for (x, y, r) in circles(svg) {
        marks.push((
            format!("circle at ({x}, {y})"),
            Box2 {
                x0: x - r,
                y0: y - r,
                x1: x + r,
                y1: y + r,
            },
        ));
    }
    for (i, (a, ba)) in marks.iter().enumerate() {
        assert!(
            ba.x0 >= 0.0 && ba.y0 >= 0.0 && ba.x1 <= w && ba.y1 <= h,
            "{what}: {a} {ba:?} leaves the {w}×{h} figure"
        );
        for (b, bb) in &marks[i + 1..] {
            assert!(!ba.meets(bb), "{what}: {a} {ba:?} meets {b} {bb:?}");
        }
    }
}

/// The TikZ picture's bounding box in cm, from its unit and `use as bounding box`.
fn tikz_size_cm(tikz: &str) -> (f64, f64) {
    let head = tikz.lines().next().unwrap();
    let unit: f64 = head
        .split("x=")
        .nth(1)
        .and_then(|s| s.split("pt").next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no x unit in {head}"));
    let line = tikz
        .lines()
        .find(|l| l.starts_with("\\path[use as bounding box] (0,0) rectangle ("))
        .expect("a bounding box");
    let inner = line
        .split("rectangle (")
        .nth(1)
        .unwrap()
        .trim_end_matches(");");
    let (w, h) = inner.split_once(',').unwrap();
    let cm = unit / 72.27 * 2.54;
    (
        w.parse::<f64>().unwrap() * cm,
        h.parse::<f64>().unwrap() * cm,
    )
}

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

fn trace(label: &str, hz: Option<f64>, shape: &[f64]) -> ModeTrace {
    ModeTrace {
        label: label.into(),
        hz,
        shape: shape.to_vec(),
    }
}

/// The three-disc rotor's modes, whose labels once ran into the next panel's title and
/// whose point at -1 sat on its own label.
fn rotor_modes() -> Vec<ModeTrace> {
    vec![
        trace("Mode 1", Some(18.6994), &[0.5, 0.85, 1.0]),
        trace("Mode 2", Some(57.88), &[1.0, 1.0, -1.0]),
        trace("Mode 3", Some(89.59), &[1.0, -0.6, 0.2]),
    ]
}

// --- the defects ----------------------------------------------------------------------

#[test]
fn mode_shape_labels_titles_and_points_never_overlap() {
    let three = names(&["theta1", "theta2", "theta3"]);
    let modes = rotor_modes();
    let many = names(&[
        "theta10", "theta11", "theta12", "theta13", "theta14", "theta15", "theta16", "theta17",
        "theta18", "theta19", "theta20", "theta21",
    ]);
    let wiggle: Vec<ModeTrace> = (0..4)
        .map(|k| {
            let shape: Vec<f64> = (0..12)
                .map(|i| ((i * (k + 1)) as f64 * 0.7).cos())
                .collect();
            trace(
                &format!("Mode {}", k + 1),
                Some(10.0 * (k + 1) as f64),
                &shape,
            )
        })
        .collect();
    let long = names(&["x_left_end", "x_middle", "x_right_end", "y_top", "phi"]);
    let five = vec![trace("Mode 1", None, &[-1.0, 1.0, -1.0, 1.0, -1.0])];
    for ends in [
        Ends::FREE,
        Ends::CLAMPED,
        Ends {
            left: End::Supported,
            right: End::Free,
        },
    ] {
        for (coordinates, modes) in [(&three, &modes), (&many, &wiggle), (&long, &five)] {
            let svg = ModeShapes {
                coordinates,
                modes,
                ends,
                ..Default::default()
            }
            .svg();
            assert_nothing_overlaps(
                &svg,
                &format!("{ends:?}, {} coordinates", coordinates.len()),
            );
            // each mode has its title, then its dots, then its names, top to bottom
            let t = texts(&svg);
            let titles: Vec<&SvgText> = t.iter().filter(|x| x.text.starts_with("Mode")).collect();
            assert_eq!(titles.len(), modes.len());
            let c = circles(&svg);
            for (k, title) in titles.iter().enumerate() {
                let next = titles.get(k + 1).map_or(f64::INFINITY, |n| n.bounds.y0);
                let own_names = t
                    .iter()
                    .filter(|x| !x.text.starts_with("Mode") && x.y > title.y && x.bounds.y1 < next);
                assert_eq!(
                    own_names.count(),
                    coordinates.len(),
                    "names of {}",
                    title.text
                );
                let own_dots = c
                    .iter()
                    .filter(|d| d.1 > title.bounds.y1 && d.1 + d.2 < next && d.2 > 3.0);
                assert_eq!(own_dots.count(), coordinates.len());
            }
        }
    }
}

#[test]
fn names_in_svg_are_typeset_like_the_latex() {
    let coords = names(&["theta1", "x2", "omega12", "phi_a", "EI"]);
    let modes = vec![trace("Mode 1", Some(3.0), &[1.0, 0.5, 0.2, -0.1, 0.3])];
    let chart = ModeShapes {
        coordinates: &coords,
        modes: &modes,
        ..Default::default()
    };
    let svg = chart.svg();
    let shown: Vec<String> = texts(&svg).into_iter().map(|t| t.text).collect();
    for want in ["θ1", "x2", "ω12", "ϕa", "EI"] {
        assert!(shown.iter().any(|s| s == want), "{want} not in {shown:?}");
    }
    assert!(!svg.contains("theta") && !svg.contains("omega"), "{svg}");
    // the subscript of `phi_a` is lowered, the Greek letters italic like LaTeX's
    // subscripts (digits too) lowered at 11 units: drawn at 11 px or more, never a font's
    // subscript digits (about 8 px)
    assert!(svg.contains(
        r#"<tspan font-style="italic">θ</tspan><tspan dy="3.60" font-size="11.00">1</tspan>"#
    ));
    assert!(!svg.contains('₁'), "{svg}");
    assert!(
        svg.contains(r#"<tspan dy="3.60" font-size="11.00">a</tspan>"#),
        "{svg}"
    );
    let tikz = chart.tikz();
    for want in [
        "$\\theta_{1}$",
        "$x_{2}$",
        "$\\omega_{12}$",
        "$\\phi_{a}$",
        "$\\mathit{EI}$",
    ] {
        assert!(tikz.contains(want), "{want} not in {tikz}");
    }

    // the iteration's axis: ω, not `omega`
    let pts = [(1.0, 102.17), (2.0, 92.39), (3.0, 92.25)];
    let chart = LineChart {
        series: vec![mdof_report::figures::Series::dotted(&pts)],
        reference: Some(92.25),
        x_label: "iteration",
        y_label: "$omega$ estimate (rad/s)",
    };
    let svg = chart.svg();
    let y_title = texts(&svg)
        .into_iter()
        .find(|t| t.text.contains("estimate"))
        .unwrap();
    assert_eq!(y_title.text, "ω estimate (rad/s)");
    assert!(chart.tikz().contains("{$\\omega$ estimate (rad/s)}"));
}

#[test]
fn names_and_labels_from_files_are_escaped() {
    let coords = names(&["<x&y>", "a\"b'c", "100%_{#}$"]);
    let modes = vec![trace("Mode 1 & <2> 50%", Some(1.0), &[1.0, -1.0, 0.5])];
    let chart = ModeShapes {
        coordinates: &coords,
        modes: &modes,
        ..Default::default()
    };
    let svg = chart.svg();
    assert!(
        svg.contains("&lt;x&amp;y&gt;") && !svg.contains("<x&"),
        "{svg}"
    );
    assert!(svg.contains("a&quot;b&apos;c"));
    assert!(svg.contains("Mode 1 &amp; &lt;2&gt; 50%"));
    // the XML stays well formed: every text closes, nothing stray
    assert_eq!(svg.matches("<text").count(), svg.matches("</text>").count());
    let shown: Vec<String> = texts(&svg).into_iter().map(|t| t.text).collect();
    assert!(shown.contains(&"<x&y>".to_string()), "{shown:?}");
    let tikz = chart.tikz();
    assert!(
        tikz.contains("{\\textless{}x\\&y\\textgreater{}}"),
        "{tikz}"
    );
    assert!(tikz.contains("100\\%\\_\\{\\#\\}$\\$$"), "{tikz}");
    assert!(tikz.contains("{Mode 1 \\& \\textless{}2\\textgreater{} 50\\%: $f$ = 1.000 Hz}"));
}

#[test]
fn figure_numbers_have_the_tables_significant_figures() {
    let coords = names(&["theta1", "theta2"]);
    let modes = vec![
        trace("Mode 1", Some(18.7), &[1.0, 0.5]),
        trace("Mode 2", Some(128.0), &[1.0, -1.0]),
    ];
    let chart = ModeShapes {
        coordinates: &coords,
        modes: &modes,
        ..Default::default()
    };
    let shown: Vec<String> = texts(&chart.svg()).into_iter().map(|t| t.text).collect();
    assert!(
        shown.contains(&"Mode 1: f = 18.70 Hz".to_string()),
        "{shown:?}"
    );
    assert!(shown.contains(&"Mode 2: f = 128.0 Hz".to_string()));
    assert!(chart.tikz().contains("Mode 1: $f$ = 18.70 Hz"));
    let three = ModeShapes { digits: 3, ..chart };
    assert!(three.svg().contains("18.7 Hz") && !three.svg().contains("18.70"));

    let f = Frequencies {
        hz: &[18.7, 57.88],
        operating: Some(30.0),
        ..Default::default()
    };
    let shown: Vec<String> = texts(&f.svg()).into_iter().map(|t| t.text).collect();
    for want in ["f1 = 18.70 Hz", "f2 = 57.88 Hz", "operating 30.00 Hz"] {
        assert!(shown.iter().any(|s| s == want), "{want} not in {shown:?}");
    }
    assert!(f.tikz().contains("{$f_{1}$ = 18.70 Hz}"));
    assert!(f.tikz().contains("{operating 30.00 Hz}"));
}

/// Is `step` 1, 2, 2.5 or 5 times a power of ten?
fn round_step(step: f64) -> bool {
    let p = 10f64.powf(step.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .any(|m| (step / p - m).abs() < 1e-9)
}

/// Tick labels of an axis: consistent decimals, evenly spaced by a round step, each a
/// multiple of it.
fn assert_round_ticks(labels: &[String], what: &str) {
    assert!(labels.len() >= 3, "{what}: ticks {labels:?}");
    let decimals = |s: &str| s.split_once('.').map_or(0, |(_, d)| d.len());
    assert!(
        labels.iter().all(|l| decimals(l) == decimals(&labels[0])),
        "{what}: mixed decimals {labels:?}"
    );
    let values: Vec<f64> = labels
        .iter()
        .map(|l| l.replace('−', "-").parse().unwrap())
        .collect();
    let step = (values[1] - values[0]).abs();
    assert!(round_step(step), "{what}: step {step} in {labels:?}");
    for w in values.windows(2) {
        assert!(
            ((w[1] - w[0]).abs() - step).abs() < 1e-9 * step.max(1.0),
            "{what}: {labels:?}"
        );
    }
    for v in &values {
        assert!(
            ((v / step) - (v / step).round()).abs() < 1e-6,
            "{what}: {v} in {labels:?}"
        );
    }
}

/// The y tick labels (the only end-anchored texts), bottom to top.
fn y_tick_labels(svg: &str) -> Vec<String> {
    elements(svg, "text")
        .into_iter()
        .filter(|(tag, _)| tag.contains("text-anchor=\"end\""))
        .map(|(_, c)| plain(&c))
        .collect()
}

fn x_tick_labels(svg: &str) -> Vec<String> {
    let mut ticks: Vec<SvgText> = elements(svg, "text")
        .into_iter()
        .filter(|(tag, c)| {
            tag.contains("text-anchor=\"middle\"")
                && plain(c).replace('−', "-").parse::<f64>().is_ok()
        })
        .map(|(tag, c)| SvgText {
            x: num(&tag, "x"),
            y: num(&tag, "y"),
            text: plain(&c),
            bounds: Box2 {
                x0: 0.0,
                y0: 0.0,
                x1: 0.0,
                y1: 0.0,
            },
        })
        .collect();
    ticks.sort_by(|a, b| a.x.total_cmp(&b.x));
    ticks.into_iter().map(|t| t.text).collect()
}

#[test]
fn axis_ticks_sit_at_round_values() {
    // the floor beam's iteration, which once ticked at 91.46, 97.21, 103
    let pts = [
        (1.0, 102.17),
        (2.0, 92.39),
        (3.0, 92.25),
        (4.0, 92.25),
        (5.0, 92.25),
    ];
    let chart = LineChart {
        series: vec![mdof_report::figures::Series::dotted(&pts)],
        reference: Some(92.25),
        x_label: "iteration",
        y_label: "$omega$ estimate (rad/s)",
    };
    let svg = chart.svg();
    let y = y_tick_labels(&svg);
    assert_eq!(y, ["90.0", "92.5", "95.0", "97.5", "100.0", "102.5"]);
    assert_round_ticks(&y, "iteration y");
    assert_eq!(x_tick_labels(&svg), ["1", "2", "3", "4", "5"]);
    for (points, reference) in [
        (
            vec![
                (1.0, 2.45),
                (2.0, 3.16),
                (4.0, 3.42),
                (8.0, 3.49),
                (16.0, 3.51),
            ],
            Some(3.516),
        ),
        (
            vec![(0.5, -0.0021), (1.0, 0.0013), (1.5, 0.0004)],
            Some(0.0),
        ),
        (vec![(10.0, 1234.0), (20.0, 1234.0)], None),
        (vec![(1.0, 7.0)], None),
    ] {
        let svg = LineChart {
            series: vec![mdof_report::figures::Series::dotted(&points)],
            reference,
            x_label: "x",
            y_label: "y",
        }
        .svg();
        assert_round_ticks(&y_tick_labels(&svg), &format!("y of {points:?}"));
        let x = x_tick_labels(&svg);
        if x.len() >= 3 {
            assert_round_ticks(&x, &format!("x of {points:?}"));
        }
        assert_nothing_overlaps(&svg, &format!("{points:?}"));
    }
    let f = Frequencies {
        hz: &[14.68, 67.37, 128.0],
        operating: Some(30.0),
        ..Default::default()
    }
    .svg();
    assert_eq!(x_tick_labels(&f), ["0", "50", "100", "150"]);
}

#[test]
fn frequency_labels_stay_apart_however_many() {
    for hz in [
        vec![14.68, 67.37, 128.0],
        vec![0.0, 28.0, 29.0, 31.0, 33.0, 90.0],
        (1..=16).map(|i| 3.0 * (i * i) as f64).collect::<Vec<_>>(),
        (1..=60).map(|i| i as f64).collect(),
        vec![f64::NAN, 5.0],
    ] {
        for operating in [None, Some(30.0), Some(0.5)] {
            let svg = Frequencies {
                hz: &hz,
                operating,
                ..Default::default()
            }
            .svg();
            assert_nothing_overlaps(&svg, &format!("{hz:?} at {operating:?}"));
            assert!(!svg.contains("NaN"), "{svg}");
            let blue_lines = elements(&svg, "line")
                .iter()
                .filter(|(t, _)| t.contains("#1f5fa8") && t.contains("stroke-width=\"2.00\""))
                .count();
            assert_eq!(blue_lines, hz.iter().filter(|f| f.is_finite()).count());
            if operating.is_some() {
                assert!(
                    svg.contains(">operating"),
                    "the operating speed is always named"
                );
            }
        }
    }
}

/// The polylines of an SVG, as point lists.
fn polylines(svg: &str) -> Vec<Vec<(f64, f64)>> {
    elements(svg, "polyline")
        .into_iter()
        .map(|(tag, _)| {
            attr(&tag, "points")
                .unwrap()
                .split(' ')
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

/// The dashed horizontal lines (the zero lines), by their y.
fn zero_lines(svg: &str) -> Vec<f64> {
    elements(svg, "line")
        .into_iter()
        .filter(|(t, _)| {
            t.contains("stroke-dasharray=\"5.00 3.00\"") && num(t, "y1") == num(t, "y2")
        })
        .map(|(t, _)| num(&t, "y1"))
        .collect()
}

#[test]
fn fixed_ends_sit_at_zero_with_a_hatched_support() {
    let coords = names(&["theta1", "theta2", "theta3"]);
    let modes = rotor_modes();
    let free = ModeShapes {
        coordinates: &coords,
        modes: &modes,
        ..Default::default()
    };
    let clamped = ModeShapes {
        ends: Ends::CLAMPED,
        ..free.clone()
    };
    let (free_svg, clamped_svg) = (free.svg(), clamped.svg());
    let zeros = zero_lines(&clamped_svg);
    assert_eq!(zeros.len(), 3);
    for (line, y0) in polylines(&clamped_svg).iter().zip(&zeros) {
        // the ends, then the three masses
        assert_eq!(line.len(), 5);
        assert_eq!(line[0].1, *y0, "left end at zero");
        assert_eq!(line[4].1, *y0, "right end at zero");
        assert!(line[0].0 < line[1].0 && line[3].0 < line[4].0);
    }
    for (line, y0) in polylines(&free_svg).iter().zip(&zero_lines(&free_svg)) {
        assert_eq!(line.len(), 3);
        assert!(line.iter().any(|p| p.1 != *y0));
    }
    // a wall at each end of each panel, hatched by short slanted strokes
    let hatch = |svg: &str| {
        elements(svg, "line")
            .into_iter()
            .filter(|(t, _)| {
                let (dx, dy) = (num(t, "x2") - num(t, "x1"), num(t, "y2") - num(t, "y1"));
                dx != 0.0 && dy != 0.0 && (dx.abs() - dy.abs()).abs() < 1e-9
            })
            .count()
    };
    assert_eq!(hatch(&free_svg), 0);
    assert!(hatch(&clamped_svg) >= 2 * 3 * 4, "hatched walls");
    // the masses are the only dots; the supports are drawn in grey
    assert_eq!(circles(&clamped_svg).len(), 9);
    assert!(clamped.tikz().contains("draw=mdofgrey"));

    // a simply supported end: a pin (triangle) and its hinge
    let pinned = ModeShapes {
        ends: Ends {
            left: End::Supported,
            right: End::Free,
        },
        ..free.clone()
    }
    .svg();
    assert_eq!(
        elements(&pinned, "polygon").len(),
        3,
        "a triangle per panel"
    );
    let lines = polylines(&pinned);
    assert_eq!(lines[0].len(), 4);
    assert_eq!(lines[0][0].1, zero_lines(&pinned)[0]);
    assert_nothing_overlaps(&pinned, "pinned");
}

#[test]
fn many_modes_go_in_columns_within_a_page() {
    let mut heights = Vec::new();
    // (modes and masses, columns, modes drawn)
    for (n, want_columns, drawn) in [(2usize, 1, 2), (4, 1, 4), (6, 2, 6), (9, 2, 9), (16, 2, 10)] {
        let coords: Vec<String> = (1..=n).map(|i| format!("x{i}")).collect();
        let modes: Vec<ModeTrace> = (1..=n)
            .map(|k| {
                let shape: Vec<f64> = (1..=n)
                    .map(|i| (std::f64::consts::PI * (i * k) as f64 / (n + 1) as f64).sin())
                    .collect();
                trace(&format!("Mode {k}"), Some(12.345 * (k * k) as f64), &shape)
            })
            .collect();
        let chart = ModeShapes {
            coordinates: &coords,
            modes: &modes,
            ends: Ends::CLAMPED,
            ..Default::default()
        };
        let svg = chart.svg();
        assert_nothing_overlaps(&svg, &format!("{n} modes"));
        let (_, hcm) = tikz_size_cm(&chart.tikz());
        assert!(hcm <= 20.0, "{n} modes: {hcm} cm high");
        let columns: std::collections::BTreeSet<i64> = texts(&svg)
            .iter()
            .filter(|t| t.text.starts_with("Mode"))
            .map(|t| t.x.round() as i64)
            .collect();
        assert_eq!(columns.len(), want_columns, "{n} modes");
        assert_eq!(circles(&svg).len(), drawn * n);
        let note = format!("The first {drawn} of the {n} modes are drawn.");
        assert_eq!(svg.contains(&note), drawn < n, "{n} modes");
        heights.push(hcm);
    }
    assert!(heights[0] < heights[1], "{heights:?}");
}

#[test]
fn rigid_body_modes_are_titled_so() {
    let coords = names(&["x1", "x2"]);
    let modes = vec![
        trace("Mode 1", Some(0.0), &[1.0, 1.0]),
        trace("Mode 2", Some(2.5), &[1.0, -1.0]),
    ];
    let chart = ModeShapes {
        coordinates: &coords,
        modes: &modes,
        ..Default::default()
    };
    let shown: Vec<String> = texts(&chart.svg()).into_iter().map(|t| t.text).collect();
    assert!(
        shown.contains(&"Mode 1: rigid-body mode (f = 0)".to_string()),
        "{shown:?}"
    );
    assert!(shown.contains(&"Mode 2: f = 2.500 Hz".to_string()));
    assert!(chart.tikz().contains("{Mode 1: rigid-body mode ($f$ = 0)}"));
}

// --- every figure of the library ------------------------------------------------------

fn library_figures() -> Vec<(String, String, String)> {
    let mut out = Vec::new();
    let mut names: Vec<String> =
        std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/problems"))
            .unwrap()
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
            .collect();
    names.sort();
    let mut blocks: Vec<(String, Block)> = Vec::new();
    for name in names {
        let a = common::solve(&name);
        let doc = document::build(&common::whole(&a), &Context::default());
        for b in doc.blocks(true, &Context::default()) {
            blocks.push((name.clone(), b));
        }
    }
    let studies = [
        study(Support::Cantilever, &[1, 2, 4, 8, 16]),
        study(Support::SimplySupported, &[1, 2, 4, 8, 16]),
    ];
    for b in convergence::blocks(&studies) {
        blocks.push(("beam-convergence".into(), b));
    }
    for (name, b) in blocks {
        if let Block::Figure(f) = b {
            out.push((format!("{name}/{}", f.name), f.svg(), f.tikz()));
        }
    }
    assert!(out.len() >= 20, "the library has figures: {}", out.len());
    out
}

/// An A4 page with 2.2 cm margins.
const TEXT_WIDTH_CM: f64 = 21.0 - 2.0 * 2.2;

#[test]
fn library_figures_fit_the_page_and_nothing_overlaps() {
    for (name, svg, tikz) in library_figures() {
        let (w, h) = size_of(&svg);
        assert!(w <= 560.0 && h > 0.0, "{name}: {w}×{h}");
        assert_nothing_overlaps(&svg, &name);
        let (wcm, hcm) = tikz_size_cm(&tikz);
        assert!(wcm <= TEXT_WIDTH_CM, "{name}: {wcm} cm wide");
        assert!(hcm < 24.0, "{name}: {hcm} cm high");
        assert!(
            !tikz.contains("scale") && !tikz.contains("resizebox"),
            "{name}"
        );
        // no ASCII Greek names left in the SVG's words
        let words: Vec<String> = texts(&svg).into_iter().map(|t| t.text).collect();
        for greek in ["theta", "omega", "phi", "lambda"] {
            assert!(
                words.iter().all(|x| !x.contains(greek)),
                "{name}: {greek} in {words:?}"
            );
        }
        for (t, c) in elements(&svg, "text") {
            let text = plain(&c);
            if attr(&t, "text-anchor").as_deref() == Some("end") {
                // y ticks use fixed decimals
                assert!(
                    text.replace('−', "-").parse::<f64>().is_ok(),
                    "{name}: {text}"
                );
            }
        }
    }
}

/// The circles of a TikZ picture: centre and radius in scene units.
fn tikz_circles(tikz: &str) -> Vec<(f64, f64, f64)> {
    tikz.lines()
        .filter_map(|l| {
            let (head, rest) = l.split_once("] (")?;
            let (xy, rest) = rest.split_once(") circle[radius=")?;
            let r: f64 = rest.strip_suffix("pt];")?.parse().ok()?;
            let (x, y) = xy.split_once(',')?;
            let _ = head;
            Some((x.parse().ok()?, y.parse().ok()?, r / (10.0 / 12.0)))
        })
        .collect()
}

#[test]
fn svg_and_tikz_draw_one_scene() {
    for (name, svg, tikz) in library_figures() {
        let a = circles(&svg);
        let b = tikz_circles(&tikz);
        assert_eq!(a.len(), b.len(), "{name}");
        for (p, q) in a.iter().zip(&b) {
            assert!(
                (p.0 - q.0).abs() < 1e-9 && (p.1 - q.1).abs() < 1e-9,
                "{name}: {p:?} {q:?}"
            );
            assert!((p.2 - q.2).abs() < 0.01, "{name}: radius {p:?} {q:?}");
        }
        assert_eq!(
            elements(&svg, "text").len(),
            tikz.matches("\\node[").count(),
            "{name}: texts"
        );
        let (w, _) = size_of(&svg);
        assert!(tikz.contains(&format!("rectangle ({w:.2},")), "{name}");
    }
}

#[test]
fn figures_are_deterministic() {
    let a: Vec<_> = library_figures();
    let b: Vec<_> = library_figures();
    assert_eq!(a, b);
}

/// The caption and the still SVG of a library problem's mode-shape figure.
fn modes_figure(name: &str) -> (String, String) {
    let a = common::solve(name);
    let doc = document::build(&common::whole(&a), &Context::default());
    doc.blocks(true, &Context::default())
        .into_iter()
        .find_map(|b| match b {
            Block::Figure(f) if f.name.ends_with("modes") => {
                Some((f.caption().to_string(), f.svg()))
            }
            _ => None,
        })
        .expect("a mode-shape figure")
}

#[test]
fn a_half_car_is_drawn_as_its_body_on_springs_and_wheels() {
    let (caption, svg) = modes_figure("half-car");
    assert!(
        caption.starts_with("Mode shapes: the body displaced (dashed at rest) on its suspension springs, the wheels on their tyres"),
        "{caption}"
    );
    // four panels, each the body (at rest and moved), two wheels on two springs each
    let wheels: Vec<(f64, f64, f64)> = circles(&svg).into_iter().filter(|c| c.2 == 7.0).collect();
    assert_eq!(wheels.len(), 8, "{svg}");
    let springs = polylines(&svg)
        .into_iter()
        .filter(|p| p.len() == 10)
        .count();
    assert_eq!(springs, 16, "{svg}");
    let bodies = elements(&svg, "polygon").len();
    assert!(bodies >= 8, "{bodies}");
    let shown: Vec<String> = texts(&svg).into_iter().map(|t| t.text).collect();
    assert_eq!(shown.iter().filter(|t| *t == "z1").count(), 4, "{shown:?}");
    assert_eq!(shown.iter().filter(|t| *t == "z2").count(), 4, "{shown:?}");
    // the front wheel (z1, at the left) hops in mode 3 (11.51 Hz) and the rear one
    // hardly; in mode 1 (1.093 Hz, bounce) both wheels ride with the body, close together
    let by_panel: Vec<&[(f64, f64, f64)]> = wheels.chunks(2).collect();
    let (front, rear) = (by_panel[2][0], by_panel[2][1]);
    assert!(front.0 < rear.0 && front.1 - rear.1 > 10.0, "{wheels:?}");
    assert!(
        (by_panel[0][0].1 - by_panel[0][1].1).abs() < 5.0,
        "{wheels:?}"
    );
    assert_nothing_overlaps(&svg, "half-car");
}

#[test]
fn an_aircraft_stands_on_its_undercarriage_in_its_mode_shapes() {
    for name in ["aircraft-undercarriage", "aircraft-undercarriage-elements"] {
        let (caption, svg) = modes_figure(name);
        assert!(
            caption.starts_with("Mode shapes: the body displaced (dashed at rest) on its springs"),
            "{name}: {caption}"
        );
        // the nose gear 4 m ahead and the main gear 1 m behind the centre of mass: a spring
        // at each end of the body, the body from x = -4 m to 1 m across the panel
        let springs: Vec<Vec<(f64, f64)>> = polylines(&svg)
            .into_iter()
            .filter(|p| p.len() == 10)
            .collect();
        assert_eq!(springs.len(), 4, "{name}: {svg}");
        let (nose, main) = (springs[0][0].0, springs[1][0].0);
        assert!(
            (nose - 48.0).abs() < 5.0 && (main - 512.0).abs() < 5.0,
            "{name}: {nose} {main}"
        );
        assert_nothing_overlaps(&svg, name);
    }
}
