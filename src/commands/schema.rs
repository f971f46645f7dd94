//! `mdof schema`: the JSON Schema (draft 2020-12) of a JSON document mdof writes.

use crate::Outcome;

/// The JSON documents mdof writes.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum SchemaDocument {
    /// `mdof solve --format json` (`mdof.solution/2`).
    Solution,
    /// `mdof check --format json` (`mdof.check/2`).
    Check,
}

/// The schema of a document, for standard output.
pub fn schema(document: SchemaDocument) -> Outcome {
    Outcome::printed(match document {
        SchemaDocument::Solution => mdof_report::json::schema(),
        SchemaDocument::Check => mdof_check::render::schema(),
    })
}
