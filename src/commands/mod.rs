//! One module per command of `mdof`, each with its options struct and its function:
//! `solve` (a worked solution in a format), `sheet` (a tutorial sheet's keys), `variants`
//! (a problem's variants), `check` (marking one answer file or a folder of them), `serve`
//! (the course pages), `schema` (the JSON Schemas), `convergence` (the beam lumping
//! study). Here: what they share about outputs.

pub mod check;
pub mod convergence;
pub mod schema;
pub mod serve;
pub mod sheet;
pub mod solve;
pub mod variants;

use crate::{CommandError, Outcome};
use mdof_report::keys::files::{self, Target};
use std::path::Path;

/// The output target of `-o`, checked against the input file: not the input, not a folder.
pub(crate) fn output_target(
    output: Option<&Path>,
    input: &Path,
) -> Result<Option<Target>, CommandError> {
    match output {
        None => Ok(None),
        Some(path) => Ok(Some(files::output_target(path, &[input])?)),
    }
}

/// A rendered output: for standard output, or written whole to its target.
pub(crate) fn emit(rendered: String, target: Option<&Target>) -> Result<Outcome, CommandError> {
    match target {
        None => Ok(Outcome::printed(rendered)),
        Some(t) => {
            files::write_target(t, &rendered)?;
            Ok(Outcome::wrote(vec![t.path().to_path_buf()]))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::check::{check, CheckFormat, CheckOptions};
    use super::sheet::{sheet, SheetOptions};
    use super::variants::{variants, VariantsOptions};
    use crate::{Buffers, CommandError};

    fn usage(result: Result<crate::Outcome, CommandError>) -> String {
        match result {
            Err(e @ CommandError::Usage { .. }) => e.render(),
            other => panic!("not a usage error: {other:?}"),
        }
    }

    #[test]
    fn options_that_cannot_work_are_refused_before_any_work() {
        let mut console = Buffers::default();
        let no_sheet = SheetOptions {
            file: None,
            all: false,
            output: "keys".into(),
            digits: 4,
            pdf: false,
        };
        assert!(usage(sheet(&no_sheet, &mut console)).starts_with("error: no sheet given\n"));
        let tolerance = VariantsOptions {
            file: "no-such-problem.toml".into(),
            count: 3,
            seed: 1,
            output: "out".into(),
            moodle: None,
            tolerance_percent: 0.0,
            digits: 4,
            pdf: false,
        };
        assert!(usage(variants(&tolerance, &mut console))
            .starts_with("error: the tolerance is 0 %: a tolerance must be more than 0 %\n"));
        let gradebook = CheckOptions {
            answers: "no-such-answers.toml".into(),
            problem: None,
            format: CheckFormat::Text,
            tolerance: None,
            output: None,
            gradebook: Some("marks.csv".into()),
            feedback_dir: None,
            time_limit: 10,
        };
        assert!(usage(check(&gradebook)).contains("are for batch marking"));
        assert!(console.out.is_empty() && console.err.is_empty());
    }
}
