//! Answer keys and question sheets: one problem or a whole sheet, assembled from the
//! report's blocks and written to files (Markdown, LaTeX, PDF, figures).

pub mod files;
pub mod key;
