//! The golden answer keys: for every library problem its Markdown and LaTeX key, compared
//! with `tests/golden/NAME.md` and `NAME.tex`, one test each (`golden::NAME`) reporting
//! every difference of the two files (tests/it/math_clients.rs parses their math with KaTeX
//! and MathJax). `UPDATE_GOLDEN=1 cargo test --test it golden::` rewrites the golden files.

use crate::common;
use crate::diff;
use crate::documents::library;
use mdof_report::document;
use mdof_report::keys::key;
use pretty_assertions::assert_eq;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// What is wrong with the golden file `path` against the text generated for it (its diff),
/// or None; with `UPDATE_GOLDEN` set, writes the text and returns None.
fn compare_or_update(path: &Path, generated: &str) -> Option<String> {
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, generated).unwrap();
        return None;
    }
    let Ok(expected) = std::fs::read_to_string(path) else {
        return Some(format!(
            "{} is missing: run UPDATE_GOLDEN=1 cargo test --test it golden::",
            path.display()
        ));
    };
    (expected != generated).then(|| {
        format!(
            "{} differs (- the file, + generated now; \
             UPDATE_GOLDEN=1 cargo test --test it golden:: rewrites it):\n{}",
            path.display(),
            diff::lines(&expected, generated)
        )
    })
}

/// The golden Markdown and LaTeX keys of the library problem `name`: both compared (or
/// written), every difference reported.
fn golden_markdown_and_latex(name: &str) {
    let a = common::analysis(name);
    let doc = document::build(&a, &Default::default());
    let md = key::problem_markdown(&doc, Some(&format!("{name}-figures")), 4);
    let failures: Vec<String> = [
        compare_or_update(&root().join(format!("tests/golden/{name}.md")), &md.text),
        compare_or_update(
            &root().join(format!("tests/golden/{name}.tex")),
            &key::problem_latex(&doc, 4),
        ),
    ]
    .into_iter()
    .flatten()
    .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// One test per library problem, `golden::NAME` (the problem file's name with `_` for `-`),
/// and `GOLDEN`, their names: a new library problem gets its line here (the test
/// `the_golden_keys_are_the_library` says which is missing).
macro_rules! golden {
    ($($problem:ident),* $(,)?) => {
        $(
            #[test]
            fn $problem() {
                golden_markdown_and_latex(&stringify!($problem).replace('_', "-"));
            }
        )*
        const GOLDEN: &[&str] = &[$(stringify!($problem)),*];
    };
}

golden!(
    aircraft_runway,
    aircraft_undercarriage_elements,
    aircraft_undercarriage,
    cantilever_accelerometer,
    cantilever_beam,
    cantilever_two_masses,
    car_bounce_pitch_damped,
    car_bounce_pitch_forced,
    clamped_rotor_iteration,
    clamped_rotor_three_discs,
    double_pendulum,
    elastic_pendulum,
    floor_beam_iteration,
    floor_beam,
    forced_two_masses_dampers,
    geared_rotor,
    half_car,
    inverted_pendulum,
    pivoted_rod,
    quarter_car,
    rail_bogie,
    rayleigh_chain_forced,
    rayleigh_damped_chain,
    released_two_masses,
    ring_three_masses,
    rotor_in_bearings,
    shaft_three_loads,
    shear_building_ground,
    shear_building,
    three_masses_four_springs,
    three_sledges,
    three_storey_building,
    tuned_absorber_den_hartog,
    two_masses_damper,
    two_masses_three_springs_elements,
    two_masses_three_springs,
    valve_train,
    vibration_absorber,
    wing_engine,
);

#[test]
fn the_golden_keys_are_the_library() {
    let listed: BTreeSet<String> = GOLDEN.iter().map(|t| t.replace('_', "-")).collect();
    let library: BTreeSet<String> = library().into_iter().collect();
    assert_eq!(
        listed, library,
        "the tests of golden!(...) in tests/it/golden.rs are not the problems of problems/"
    );
    let expected: BTreeSet<String> = library
        .iter()
        .flat_map(|n| [format!("{n}.md"), format!("{n}.tex")])
        .collect();
    let committed: BTreeSet<String> = std::fs::read_dir(root().join("tests/golden"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        committed, expected,
        "tests/golden/ holds other files than a Markdown and a LaTeX key per library problem"
    );
}
