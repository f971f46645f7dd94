//! Models given by Matrix Market files (`[matrices] mass = { file = "M.mtx" }`): the
//! streaming reader of a real `coordinate` file, `general` (checked symmetric) or
//! `symmetric` (the lower triangle), into the lower triangle by columns; and the
//! `[matrices]` section that names the files, relative to the problem file. Such a model
//! is numeric only: it never reaches the exact layer.

use super::diagnostic::{describe_io, file_type_name, printable, Diagnostic, Source};
use super::reader::{DeItem, Reader};
use super::schema::Loc;
use std::io::BufRead;
use std::path::{Path, PathBuf};
use toml::de::DeValue;

/// A real symmetric n x n matrix as its lower triangle, by columns (compressed sparse
/// column): the rows of column j are `row_idx[col_ptr[j]..col_ptr[j + 1]]`, ascending,
/// the first at or below the diagonal; duplicates summed, explicit zeros kept.
#[derive(Clone, Debug, PartialEq)]
pub struct SparseSymmetric {
    /// The order of the matrix.
    pub n: usize,
    /// Where each column starts in `row_idx` and `values`; n + 1 entries, the last nnz.
    pub col_ptr: Vec<usize>,
    /// The row of each stored entry.
    pub row_idx: Vec<usize>,
    /// The value of each stored entry.
    pub values: Vec<f64>,
}

impl SparseSymmetric {
    /// The stored entries (the lower triangle).
    pub fn nnz(&self) -> usize {
        self.values.len()
    }

    /// Entry (i, i).
    pub fn diagonal(&self, i: usize) -> f64 {
        let rows = &self.row_idx[self.col_ptr[i]..self.col_ptr[i + 1]];
        match rows.first() {
            Some(&r) if r == i => self.values[self.col_ptr[i]],
            _ => 0.0,
        }
    }

    /// The lower triangle from (row, column, value) triples with row >= column.
    pub(crate) fn from_lower_triplets(n: usize, mut entries: Vec<(usize, usize, f64)>) -> Self {
        entries.sort_unstable_by_key(|&(i, j, _)| (j, i));
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::with_capacity(entries.len());
        let mut values: Vec<f64> = Vec::with_capacity(entries.len());
        let mut last: Option<(usize, usize)> = None;
        for (i, j, v) in entries {
            if last == Some((i, j)) {
                *values.last_mut().expect("an entry") += v;
                continue;
            }
            last = Some((i, j));
            row_idx.push(i);
            values.push(v);
            col_ptr[j + 1] += 1;
        }
        for j in 0..n {
            col_ptr[j + 1] += col_ptr[j];
        }
        SparseSymmetric {
            n,
            col_ptr,
            row_idx,
            values,
        }
    }
}

/// One matrix of the model: the path as written, where it was read, and its entries.
#[derive(Clone, Debug)]
pub struct MatrixFile {
    /// The path as written in the problem file.
    pub path: String,
    /// The path read: relative to the problem file's folder.
    pub resolved: PathBuf,
    /// The symmetry the file's header declares.
    pub symmetry: Symmetry,
    /// The matrix, its lower triangle.
    pub matrix: SparseSymmetric,
    /// Where the file is named.
    pub loc: Loc,
}

/// The symmetry a Matrix Market header declares.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Symmetry {
    /// Every entry is stored.
    General,
    /// Only the lower triangle is stored; the upper mirrors it.
    Symmetric,
}

impl Symmetry {
    /// The name the header gives it.
    pub fn name(self) -> &'static str {
        match self {
            Symmetry::General => "general",
            Symmetry::Symmetric => "symmetric",
        }
    }
}

/// `[matrices]` given by files: numeric, of any size.
#[derive(Clone, Debug)]
pub struct MatrixFiles {
    /// M.
    pub mass: MatrixFile,
    /// K.
    pub stiffness: MatrixFile,
    /// C, if there is damping.
    pub damping: Option<MatrixFile>,
    /// Where `[matrices]` is.
    pub loc: Loc,
}

impl MatrixFiles {
    /// The number of degrees of freedom.
    pub fn n(&self) -> usize {
        self.mass.matrix.n
    }
}

/// A dense matrix as a Matrix Market array file (`array real general`, column by column),
/// each value to the digits that read back to the same double.
pub fn array_text(
    rows: usize,
    cols: usize,
    value: impl Fn(usize, usize) -> f64,
    comment: &str,
) -> String {
    use std::fmt::Write;
    let mut out = String::with_capacity(rows * cols * 24 + 128);
    out.push_str("%%MatrixMarket matrix array real general\n");
    for line in comment.lines() {
        let _ = writeln!(out, "% {line}");
    }
    let _ = writeln!(out, "{rows} {cols}");
    for j in 0..cols {
        for i in 0..rows {
            let _ = writeln!(out, "{:e}", value(i, j));
        }
    }
    out
}

/// Whether a `[matrices]` value names files (`mass = { file = ... }`).
pub(crate) fn names_files(matrices: &DeItem) -> bool {
    let DeValue::Table(t) = matrices.get_ref() else {
        return false;
    };
    t.iter().any(|(_, v)| match v.get_ref() {
        DeValue::Table(m) => m.contains_key("file"),
        _ => false,
    })
}

/// Why a file cannot be read, with where it was.
struct Fault {
    message: String,
    /// 1-based line, the line's text, and the byte range in it.
    line: Option<(usize, String, std::ops::Range<usize>)>,
    help: String,
}

impl Fault {
    fn whole(message: impl Into<String>, help: impl Into<String>) -> Fault {
        Fault {
            message: message.into(),
            line: None,
            help: help.into(),
        }
    }
    fn at(
        message: impl Into<String>,
        line: usize,
        text: &str,
        span: std::ops::Range<usize>,
        help: impl Into<String>,
    ) -> Fault {
        Fault {
            message: message.into(),
            line: Some((line, text.to_string(), span)),
            help: help.into(),
        }
    }
}

const HEADER_HELP: &str = "the first line of a Matrix Market file is `%%MatrixMarket matrix coordinate real symmetric` (or `general`); write it with scipy.io.mmwrite or MATLAB's mmwrite";

/// The spans of the whitespace-separated fields of a line.
fn fields(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in line.char_indices() {
        match (c.is_whitespace(), start) {
            (false, None) => start = Some(i),
            (true, Some(s)) => {
                out.push((s, &line[s..i]));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s, &line[s..]));
    }
    out
}

/// The longest line of a Matrix Market file, in bytes: an entry line is two indices and a
/// number, a comment a line of text.
pub const MAX_LINE_BYTES: usize = 1024;
/// The most bytes the entries of one matrix file may take once read (about 40 bytes an
/// entry while it is read and sorted): the model's matrices and their factor must fit in
/// the address space of a command (3 GiB).
pub const MAX_MATRIX_BYTES: u64 = 1 << 30;
/// The fewest bytes of an entry line (`1 1 1` and its line ending).
const MIN_ENTRY_BYTES: u64 = 6;
/// Bytes per entry while read (the triplet, then its place in the sorted columns).
const ENTRY_BYTES: u64 = 40;
/// Bytes per row (the column pointers, and the rows seen).
const ROW_BYTES: u64 = 16;

/// What a matrix file must be, beyond a symmetric coordinate file.
#[derive(Copy, Clone, Debug)]
pub(crate) struct Expect {
    /// Every row has an entry (M and K: a degree of freedom with no mass, or no stiffness
    /// and no coupling, is a mistake); C may have empty rows.
    pub(crate) full_rows: bool,
    /// The order the other matrices of the model have (the mass matrix's, read first).
    pub(crate) order: Option<usize>,
}

/// Read a Matrix Market coordinate file line by line: memory in proportion to its entries,
/// its size line bounded by the file's length and the memory a matrix may take before
/// anything is allocated, lines of at most [`MAX_LINE_BYTES`].
pub(crate) fn read(path: &Path, expect: Expect) -> Result<(SparseSymmetric, Symmetry), Diagnostic> {
    mdof_algebra::stopwatch::time("read .mtx", || read_faults(path, expect))
        .map_err(|f| diagnostic(path, f))
}

fn diagnostic(path: &Path, f: Fault) -> Diagnostic {
    let shown = path.display().to_string();
    let d = Diagnostic::new(f.message).help(f.help);
    match f.line {
        // a source holding only the line, at its place, so the location reads FILE:LINE:COL
        Some((line, text, span)) => {
            let mut padded = "\n".repeat(line - 1);
            let offset = padded.len();
            padded.push_str(&text);
            let source = Source::new(shown, padded);
            d.at(
                &source,
                offset + span.start..offset + span.end.max(span.start + 1),
            )
        }
        None => d.in_file(&Source::new(shown, "")),
    }
}

/// A matrix file named by the problem file: where it is and what it must hold.
struct Located {
    /// The path as the problem file writes it.
    path: String,
    /// The path from the working directory.
    resolved: PathBuf,
    expect: Expect,
    /// The problem file's key (`matrices.stiffness.file`).
    key: String,
    loc: Loc,
}

impl Located {
    /// The file read; a fault located at its key.
    fn read(self) -> Result<MatrixFile, Diagnostic> {
        let (matrix, symmetry) =
            read(&self.resolved, self.expect).map_err(|d| d.key(self.key.clone()))?;
        Ok(MatrixFile {
            path: self.path,
            resolved: self.resolved,
            symmetry,
            matrix,
            loc: self.loc,
        })
    }
}

/// The stages of reading a file: open it, its header, its size line, its entries, and the
/// check that a `general` file is symmetric.
fn read_faults(path: &Path, expect: Expect) -> Result<(SparseSymmetric, Symmetry), Fault> {
    let shown = printable(&path.display().to_string());
    let mut lines = Lines::open(path, &shown)?;
    let symmetry = header(&mut lines)?;
    let size = size_line(&mut lines)?;
    bounded(&lines, &size, expect)?;
    let triangles = entries(&mut lines, &size, symmetry)?;
    if expect.full_rows {
        full_rows(&lines, &size, &triangles)?;
    }
    let lower = SparseSymmetric::from_lower_triplets(size.n, triangles.lower);
    if symmetry == Symmetry::General {
        let transposed = SparseSymmetric::from_lower_triplets(size.n, triangles.upper);
        symmetric(path, &lower, &transposed, size.line)?;
    }
    Ok((lower, symmetry))
}

/// A file read line by line, each line without its line ending.
struct Lines<'a> {
    reader: std::io::BufReader<std::fs::File>,
    /// The path as shown in a message.
    shown: &'a str,
    /// The file's length in bytes.
    length: u64,
    /// The line read last.
    text: String,
    /// Its 1-based number (one past the last line at the end).
    number: usize,
}

impl<'a> Lines<'a> {
    /// The file at `path`, which must be a readable file.
    fn open(path: &Path, shown: &'a str) -> Result<Lines<'a>, Fault> {
        let meta = std::fs::metadata(path).map_err(|e| {
            Fault::whole(
                format!("cannot read `{shown}`: {}", describe_io(&e)),
                "check the path: it is relative to the problem file",
            )
        })?;
        if !meta.is_file() {
            return Err(Fault::whole(
                format!(
                    "`{shown}` is {}, not a Matrix Market file",
                    file_type_name(&meta)
                ),
                "name a .mtx file",
            ));
        }
        let file = std::fs::File::open(path).map_err(|e| {
            Fault::whole(
                format!("cannot read `{shown}`: {}", describe_io(&e)),
                "check the file's permissions",
            )
        })?;
        Ok(Lines {
            reader: std::io::BufReader::with_capacity(1 << 16, file),
            shown,
            length: meta.len(),
            text: String::new(),
            number: 0,
        })
    }

    /// Reads the next line into `text`; false at the end of the file. A line longer than
    /// [`MAX_LINE_BYTES`] is refused after reading no more of it than that.
    fn next(&mut self) -> Result<bool, Fault> {
        use std::io::Read;
        self.text.clear();
        self.number += 1;
        let limit = MAX_LINE_BYTES as u64 + 2;
        match self.reader.by_ref().take(limit).read_line(&mut self.text) {
            Ok(0) => Ok(false),
            Ok(n) if n as u64 == limit && !self.text.ends_with('\n') => Err(Fault::whole(
                format!(
                    "line {} of `{}` is longer than {MAX_LINE_BYTES} bytes",
                    self.number, self.shown
                ),
                "a Matrix Market line is one entry `ROW COLUMN VALUE` (or a comment): this may not be a Matrix Market file, or its line endings were lost",
            )),
            Ok(_) => {
                let trimmed = self.text.trim_end_matches(['\n', '\r']).len();
                self.text.truncate(trimmed);
                Ok(true)
            }
            Err(e) => Err(Fault::whole(
                format!(
                    "cannot read line {} of `{}`: {}",
                    self.number,
                    self.shown,
                    if e.kind() == std::io::ErrorKind::InvalidData {
                        "it is not text".to_string()
                    } else {
                        describe_io(&e)
                    }
                ),
                "a Matrix Market file is plain text",
            )),
        }
    }
}

/// The header, `%%MatrixMarket matrix coordinate real|integer general|symmetric`: the
/// symmetry it declares.
fn header(lines: &mut Lines) -> Result<Symmetry, Fault> {
    if !lines.next()? {
        return Err(Fault::whole(
            format!("`{}` is empty", lines.shown),
            HEADER_HELP,
        ));
    }
    let line = &lines.text;
    let header = fields(line);
    let words: Vec<String> = header.iter().map(|(_, w)| w.to_ascii_lowercase()).collect();
    if words.first().map(String::as_str) != Some("%%matrixmarket") {
        return Err(Fault::at(
            "this is not a Matrix Market file: the first line does not start with %%MatrixMarket",
            1,
            line,
            0..line.len().min(14),
            HEADER_HELP,
        ));
    }
    let word = |k: usize| -> (&str, std::ops::Range<usize>) {
        match header.get(k) {
            Some(&(s, w)) => (words[k].as_str(), s..s + w.len()),
            None => ("", line.len()..line.len()),
        }
    };
    let (object, r) = word(1);
    if object != "matrix" {
        return Err(Fault::at(
            format!("the object is `{object}`, not `matrix`"),
            1,
            line,
            r,
            HEADER_HELP,
        ));
    }
    let (format, r) = word(2);
    if format != "coordinate" {
        return Err(Fault::at(
            format!("the format is `{format}`: mdof reads the sparse `coordinate` format"),
            1,
            line,
            r,
            "write the matrix in coordinate format (scipy.io.mmwrite of a scipy.sparse matrix does)",
        ));
    }
    let (field, r) = word(3);
    if field != "real" && field != "integer" {
        return Err(Fault::at(
            format!("the field is `{field}`: mass, stiffness and damping matrices are `real`"),
            1,
            line,
            r,
            "write the values as real numbers (a `pattern` file has no values; a `complex` one is not a physical M, C or K)",
        ));
    }
    let (symmetry, r) = word(4);
    match symmetry {
        "general" => Ok(Symmetry::General),
        "symmetric" => Ok(Symmetry::Symmetric),
        other => Err(Fault::at(
            format!("the symmetry is `{other}`: mass, stiffness and damping matrices are `symmetric` (or `general` with both triangles)"),
            1,
            line,
            r,
            HEADER_HELP,
        )),
    }
}

/// What the size line says.
struct Size {
    /// The order of the (square) matrix.
    n: usize,
    /// The entries that follow.
    count: usize,
    /// The size line's number.
    line: usize,
}

/// The size line `ROWS COLUMNS ENTRIES`, after the comments: a square matrix, not empty.
fn size_line(lines: &mut Lines) -> Result<Size, Fault> {
    let size = loop {
        if !lines.next()? {
            return Err(Fault::whole(
                format!("`{}` ends before its size line", lines.shown),
                "after the header and comments comes `ROWS COLUMNS ENTRIES`",
            ));
        }
        if !lines.text.starts_with('%') && !lines.text.trim().is_empty() {
            break lines.number;
        }
    };
    let line = &lines.text;
    let parts = fields(line);
    let size_help = "the size line is `ROWS COLUMNS ENTRIES`, three whole numbers";
    if parts.len() != 3 {
        return Err(Fault::at(
            format!("the size line has {} fields, not 3", parts.len()),
            size,
            line,
            0..line.len(),
            size_help,
        ));
    }
    let mut sizes = [0usize; 3];
    for (k, &(s, w)) in parts.iter().enumerate() {
        sizes[k] = w.parse().map_err(|_| {
            Fault::at(
                format!("`{}` is not a whole number", printable(w)),
                size,
                line,
                s..s + w.len(),
                size_help,
            )
        })?;
    }
    let [rows, cols, count] = sizes;
    if rows != cols {
        return Err(Fault::at(
            format!(
                "the matrix is {rows} x {cols}: mass, stiffness and damping matrices are square"
            ),
            size,
            line,
            0..line.len(),
            "one row and one column per degree of freedom",
        ));
    }
    if rows == 0 {
        return Err(Fault::at(
            "the matrix is 0 x 0",
            size,
            line,
            0..line.len(),
            "one row and one column per degree of freedom",
        ));
    }
    Ok(Size {
        n: rows,
        count,
        line: size,
    })
}

/// The size line within what the file can hold and a matrix may take, before anything is
/// allocated for it: its entries fit in the file's length, fill every row when every row
/// must have one, and fit in [`MAX_MATRIX_BYTES`]; the order is the other matrices'.
fn bounded(lines: &Lines, size: &Size, expect: Expect) -> Result<(), Fault> {
    let (n, count) = (size.n as u64, size.count as u64);
    let whole = |message: String, help: &str| Fault::whole(message, help.to_string());
    let at_most = lines.length.saturating_add(1) / MIN_ENTRY_BYTES;
    if count > at_most {
        return Err(whole(
            format!(
                "the size line (line {}) of `{}` declares {count} entries, but a file of {} bytes holds at most {at_most}",
                size.line, lines.shown, lines.length
            ),
            "correct the count on the size line (ROWS COLUMNS ENTRIES), or write the file again: it may be cut short",
        ));
    }
    if let Some(order) = expect.order {
        if size.n > order {
            return Err(whole(
                format!(
                    "the size line (line {}) of `{}` declares {n} x {n}, but the mass matrix is {order} x {order}",
                    size.line, lines.shown
                ),
                "all matrices have one row and column per degree of freedom",
            ));
        }
    }
    if expect.full_rows && count.saturating_mul(2) < n {
        return Err(whole(
            format!(
                "the size line (line {}) of `{}` declares {n} x {n} with {count} entries: they cannot fill every row, so some degree of freedom would have no entry at all",
                size.line, lines.shown
            ),
            "every row of M and K has an entry (each degree of freedom has a mass, and a spring or coupling): correct the size line",
        ));
    }
    let bytes = count
        .saturating_mul(ENTRY_BYTES)
        .saturating_add(n.saturating_mul(ROW_BYTES));
    if bytes > MAX_MATRIX_BYTES {
        return Err(whole(
            format!(
                "`{}` declares a {n} x {n} matrix of {count} entries: reading it would take about {} MiB, more than the {} MiB a matrix file may take",
                lines.shown,
                bytes >> 20,
                MAX_MATRIX_BYTES >> 20
            ),
            "a model this large does not fit in the memory mdof may use: reduce the model (fewer degrees of freedom)",
        ));
    }
    Ok(())
}

/// Every row (and so every column) of the symmetric matrix holds an entry: else the
/// first that does not.
fn full_rows(lines: &Lines, size: &Size, triangles: &Triangles) -> Result<(), Fault> {
    let mut seen = vec![false; size.n];
    for &(i, j, _) in triangles.lower.iter().chain(&triangles.upper) {
        seen[i] = true;
        seen[j] = true;
    }
    match seen.iter().position(|s| !s) {
        None => Ok(()),
        Some(row) => Err(Fault::whole(
            format!(
                "row {} of `{}` is empty: degree of freedom x{} has no entry in this matrix",
                row + 1,
                lines.shown,
                row + 1
            ),
            "every row of M and K has an entry (each degree of freedom has a mass, and a spring or coupling): add the entry, or remove the degree of freedom",
        )),
    }
}

/// The entries read, 0-based: the lower triangle (with the diagonal), and the upper
/// triangle of a general file transposed, to compare with the lower one.
struct Triangles {
    lower: Vec<(usize, usize, f64)>,
    upper: Vec<(usize, usize, f64)>,
}

/// The entry lines, after the size line: as many as it says, each within the matrix, none
/// above the diagonal of a symmetric file.
fn entries(lines: &mut Lines, size: &Size, symmetry: Symmetry) -> Result<Triangles, Fault> {
    let (n, count) = (size.n, size.count);
    let mut lower: Vec<(usize, usize, f64)> = Vec::new();
    let mut upper: Vec<(usize, usize, f64)> = Vec::new();
    let mut read = 0usize;
    while lines.next()? {
        let (line, number) = (&lines.text, lines.number);
        if line.starts_with('%') || line.trim().is_empty() {
            continue;
        }
        read += 1;
        if read > count {
            return Err(Fault::at(
                format!("more entries than the {count} the size line gives"),
                number,
                line,
                0..line.len(),
                "correct the count on the size line, or remove the extra entries",
            ));
        }
        let Some((i, j, value)) = quick_entry(line, n) else {
            return Err(entry_fault(line, number, read, n));
        };
        match symmetry {
            Symmetry::Symmetric if i < j => {
                return Err(Fault::at(
                    format!(
                        "entry {read} ({}, {}) is above the diagonal: a symmetric file holds the lower triangle",
                        i + 1,
                        j + 1
                    ),
                    number,
                    line,
                    0..line.len(),
                    "write entry (i, j) with i >= j, or declare the file `general` with both triangles",
                ))
            }
            Symmetry::General if i < j => upper.push((j, i, value)),
            _ => lower.push((i, j, value)),
        }
    }
    if read < count {
        return Err(Fault::whole(
            format!(
                "`{}` has {read} entries, fewer than the {count} its size line (line {}) gives",
                lines.shown, size.line
            ),
            "the file may be cut short: write it again",
        ));
    }
    Ok(Triangles { lower, upper })
}

/// The usual entry line `ROW COLUMN VALUE` within an n x n matrix, 0-based, without
/// allocating; None for anything else (diagnosed field by field by `entry_fault`).
fn quick_entry(line: &str, n: usize) -> Option<(usize, usize, f64)> {
    let mut it = line.split_ascii_whitespace();
    match (it.next(), it.next(), it.next(), it.next()) {
        (Some(a), Some(b), Some(c), None) => {
            match (a.parse::<usize>(), b.parse::<usize>(), c.parse::<f64>()) {
                (Ok(i), Ok(j), Ok(v))
                    if (1..=n).contains(&i) && (1..=n).contains(&j) && v.is_finite() =>
                {
                    Some((i - 1, j - 1, v))
                }
                _ => None,
            }
        }
        _ => None,
    }
}

/// A general file's two triangles agree: else the first entry that differs from its
/// mirror, located in the file (at the size line when it cannot be found).
fn symmetric(
    path: &Path,
    lower: &SparseSymmetric,
    transposed: &SparseSymmetric,
    size_line: usize,
) -> Result<(), Fault> {
    let Some((i, j, a, b)) = asymmetry(lower, transposed) else {
        return Ok(());
    };
    let (line_no, text, span) = locate(path, j, i).unwrap_or((size_line, String::new(), 0..0));
    Err(Fault {
        message: format!(
            "the matrix is not symmetric: entry ({}, {}) is {} but entry ({}, {}) is {}",
            j + 1,
            i + 1,
            b,
            i + 1,
            j + 1,
            a
        ),
        line: (!text.is_empty()).then_some((line_no, text, span)),
        help: "mass, stiffness and damping matrices are symmetric; check the entries (or write the lower triangle as a `symmetric` file)".into(),
    })
}

/// Why an entry line is not `ROW COLUMN VALUE` within the matrix.
fn entry_fault(line: &str, number: usize, read: usize, n: usize) -> Fault {
    let entry_help = "an entry is `ROW COLUMN VALUE`, the row and column from 1 to the size";
    let parts = fields(line);
    if parts.len() != 3 {
        return Fault::at(
            format!("entry {read} has {} fields, not 3", parts.len()),
            number,
            line,
            0..line.len(),
            entry_help,
        );
    }
    let mut index = [0usize; 2];
    for k in 0..2 {
        let (s, w) = parts[k];
        match w.parse::<usize>() {
            Ok(i) if (1..=n).contains(&i) => index[k] = i - 1,
            Ok(i) => {
                return Fault::at(
                    format!(
                        "entry {read}: {} {i} is outside the {n} x {n} matrix",
                        if k == 0 { "row" } else { "column" }
                    ),
                    number,
                    line,
                    s..s + w.len(),
                    entry_help,
                )
            }
            Err(_) => {
                return Fault::at(
                    format!("entry {read}: `{}` is not a whole number", printable(w)),
                    number,
                    line,
                    s..s + w.len(),
                    entry_help,
                )
            }
        }
    }
    let (s, w) = parts[2];
    match w.parse::<f64>() {
        Ok(_) => Fault::at(
            format!(
                "entry {read} ({}, {}) is `{}`, not a finite number",
                index[0] + 1,
                index[1] + 1,
                printable(w)
            ),
            number,
            line,
            s..s + w.len(),
            "every entry is a finite number: check the program that wrote the file",
        ),
        Err(_) => Fault::at(
            format!("entry {read}: `{}` is not a number", printable(w)),
            number,
            line,
            s..s + w.len(),
            entry_help,
        ),
    }
}

/// The first entry (i, j) with i > j where the lower triangle and the transposed upper
/// one differ by more than rounding: (i, j, lower value, upper value).
fn asymmetry(lower: &SparseSymmetric, upper: &SparseSymmetric) -> Option<(usize, usize, f64, f64)> {
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs());
    for j in 0..lower.n {
        let column = |m: &SparseSymmetric| -> Vec<(usize, f64)> {
            (m.col_ptr[j]..m.col_ptr[j + 1])
                .map(|k| (m.row_idx[k], m.values[k]))
                .filter(|&(i, v)| i > j && v != 0.0)
                .collect()
        };
        let (a, b) = (column(lower), column(upper));
        let (mut p, mut q) = (0, 0);
        while p < a.len() || q < b.len() {
            let (ia, va) = a.get(p).copied().unwrap_or((usize::MAX, 0.0));
            let (ib, vb) = b.get(q).copied().unwrap_or((usize::MAX, 0.0));
            let i = ia.min(ib);
            let x = if ia == i { va } else { 0.0 };
            let y = if ib == i { vb } else { 0.0 };
            if !close(x, y) {
                return Some((i, j, x, y));
            }
            p += usize::from(ia == i);
            q += usize::from(ib == i);
        }
    }
    None
}

/// The line of a file's entry (row, column), 0-based, read again for an error message.
fn locate(path: &Path, row: usize, col: usize) -> Option<(usize, String, std::ops::Range<usize>)> {
    let file = std::fs::File::open(path).ok()?;
    let reader = std::io::BufReader::new(file);
    for (k, line) in reader.lines().enumerate().skip(1) {
        let line = line.ok()?;
        let parts = fields(&line);
        if parts.len() == 3
            && parts[0].1.parse::<usize>().ok() == Some(row + 1)
            && parts[1].1.parse::<usize>().ok() == Some(col + 1)
        {
            let len = line.len();
            return Some((k + 1, line, 0..len));
        }
    }
    None
}

impl Reader<'_> {
    /// `[matrices]` naming Matrix Market files, relative to the problem file.
    pub(super) fn matrix_files(&self, item: &DeItem) -> Result<MatrixFiles, Diagnostic> {
        let table = self.table(item, "matrices")?;
        self.known_keys(table, "matrices", &["mass", "stiffness", "damping"])
            .map_err(|d| {
                d.help("[matrices] given by files has mass, stiffness and (optionally) damping, each as { file = \"NAME.mtx\" }")
            })?;
        // where each file is and what it must hold, from the problem file
        let locate = |name: &str, order: Option<usize>| -> Result<Option<Located>, Diagnostic> {
            let key = format!("matrices.{name}");
            let Some(v) = table.get(name) else {
                return Ok(None);
            };
            let help = format!("write {name} = {{ file = \"{}.mtx\" }}, a Matrix Market file beside the problem file", &name[..1].to_uppercase());
            let DeValue::Table(t) = v.get_ref() else {
                return Err(self
                    .err(format!("`{key}` must name a file like the other matrices, since this model is given by files"), v.span(), &key)
                    .help(help));
            };
            self.known_keys(t, &key, &["file"])?;
            let Some(f) = t.get("file") else {
                return Err(self
                    .err(format!("`{key}` has no `file`"), v.span(), &key)
                    .help(help));
            };
            let written = self.string(f, &format!("{key}.file"))?;
            let base = Path::new(&self.source.path)
                .parent()
                .unwrap_or(Path::new(""));
            Ok(Some(Located {
                path: written.to_string(),
                resolved: base.join(written),
                expect: Expect {
                    full_rows: name != "damping",
                    order,
                },
                key: format!("{key}.file"),
                loc: self.loc(&format!("{key}.file"), f),
            }))
        };
        let mass = locate("mass", None)?.ok_or_else(|| {
            self.err("[matrices] has no `mass`", item.span(), "matrices")
                .help("add mass = { file = \"M.mtx\" }")
        })?;
        let mass = mass.read()?;
        let order = Some(mass.matrix.n);
        let stiffness = locate("stiffness", order)?.ok_or_else(|| {
            self.err("[matrices] has no `stiffness`", item.span(), "matrices")
                .help("add stiffness = { file = \"K.mtx\" } (a flexibility matrix cannot be given by a file)")
        })?;
        let damping = locate("damping", order)?;
        // the two large files side by side, each on its own thread; the stiffness's fault,
        // if both have one, reported first
        let (stiffness, damping) = match damping {
            Some(d) => std::thread::scope(|scope| {
                let damping = scope.spawn(move || d.read());
                let stiffness = stiffness.read();
                let damping = damping
                    .join()
                    .unwrap_or_else(|p| std::panic::resume_unwind(p));
                (stiffness, damping.map(Some))
            }),
            None => (stiffness.read(), Ok(None)),
        };
        let (stiffness, damping) = (stiffness?, damping?);
        let n = mass.matrix.n;
        for other in std::iter::once(&stiffness).chain(&damping) {
            if other.matrix.n != n {
                let m = other.matrix.n;
                return Err(self
                    .err(
                        format!(
                            "`{}` is {m} x {m} but the mass matrix `{}` is {n} x {n}",
                            printable(&other.path),
                            printable(&mass.path)
                        ),
                        other.loc.span.clone(),
                        &other.loc.key,
                    )
                    .help("all matrices have one row and column per degree of freedom"));
            }
        }
        Ok(MatrixFiles {
            mass,
            stiffness,
            damping,
            loc: self.loc("matrices", item),
        })
    }
}

/// The most modes `[solve] modes` may ask for.
pub(crate) const MAX_MODES: usize = 1000;

/// What a model given by files cannot have: everything the exact layer derives.
const EXACT_ONLY: &[(&str, &str)] = &[
    ("forces", "a force on a coordinate of a model given by files goes under [response] inputs"),
    ("equilibrium", "a model given by files is linear already: it has no equilibrium to find"),
    ("matrix_iteration", "matrix iteration is for small models; [solve] modes = N gives the lowest modes of a large one"),
    ("dunkerley", "Dunkerley's estimate is for small models; [solve] modes = N gives the lowest modes"),
    ("rayleigh", "Rayleigh's estimate is for small models; [solve] modes = N gives the lowest modes"),
    ("whirling", "the whirling speed is for small models given by their matrices or a beam"),
    ("show", "a model given by files has no energies to show"),
    ("initial", "the free response from initial conditions is for models in the problem file"),
];

impl Reader<'_> {
    /// Refuse, for a model given by files, the sections that need the exact matrices.
    pub(super) fn numeric_only(
        &self,
        doc: &toml::de::DeTable,
        coordinates: Option<&DeItem>,
    ) -> Result<(), Diagnostic> {
        for (key, help) in EXACT_ONLY {
            if let Some((k, _)) = doc.get_key_value(*key) {
                return Err(self
                    .err(
                        format!("`{key}` is not available for a model given by Matrix Market files (numeric only)"),
                        k.span(),
                        key,
                    )
                    .help(*help));
            }
        }
        if let Some(DeValue::Table(t)) = doc.get("solve").map(|s| s.get_ref()) {
            if let Some((k, _)) = t.get_key_value("operating_speed") {
                return Err(self
                    .err(
                        "`operating_speed` is not available for a model given by Matrix Market files",
                        k.span(),
                        "solve.operating_speed",
                    )
                    .help("compare the natural frequencies in the output with the operating speed"));
            }
        }
        if let Some(c) = coordinates {
            return Err(self
                .err(
                    "a model given by files names its coordinates x1, x2, ... in the order of the matrices' rows",
                    c.span(),
                    "coordinates",
                )
                .help("remove `coordinates`; refer to degree of freedom i as \"xi\" in [response]"));
        }
        Ok(())
    }

    /// `[solve] shift`: a frequency, exactly in rad/s.
    pub(super) fn shift(
        &self,
        item: &DeItem,
        key: &str,
        symbols: &mut super::reader::Symbols,
    ) -> Result<super::schema::Speed, Diagnostic> {
        let (rad_per_s, _) = self.frequency(item, key, symbols)?;
        let text = match item.get_ref() {
            DeValue::String(s) => s.to_string(),
            _ => self.source.text[item.span()].to_string(),
        };
        Ok(super::schema::Speed {
            text,
            rad_per_s,
            loc: self.loc(key, item),
        })
    }
}

/// The modes found without `[solve] modes`.
pub const DEFAULT_MODES: usize = 10;

/// The most receptances (outputs times inputs) of a model given by files.
pub(crate) const MAX_RECEPTANCES: usize = 100;

impl Reader<'_> {
    /// `[response] residual_flexibility` and `direct_checks`, which only a model given by
    /// files has.
    pub(super) fn large_keys(
        &self,
        table: &toml::de::DeTable,
        files: bool,
        receptances: usize,
    ) -> Result<(bool, Option<usize>), Diagnostic> {
        for key in ["residual_flexibility", "direct_checks"] {
            if let (Some((k, _)), false) = (table.get_key_value(key), files) {
                return Err(self
                    .err(
                        format!("`{key}` is for models given by Matrix Market files, whose modes are found only in part"),
                        k.span(),
                        &format!("response.{key}"),
                    )
                    .help("every mode of a model in the problem file is computed; remove the key"));
            }
        }
        if files && receptances > MAX_RECEPTANCES {
            let (k, _) = table
                .get_key_value("outputs")
                .or_else(|| table.get_key_value("inputs"))
                .expect("outputs given");
            return Err(self
                .err(
                    format!("{receptances} receptances (outputs times inputs) are asked; at most {MAX_RECEPTANCES} for a model given by files"),
                    k.span(),
                    "response.outputs",
                )
                .help("list fewer outputs or inputs"));
        }
        let residual = match table.get("residual_flexibility") {
            None => false,
            Some(v) => match v.get_ref() {
                DeValue::Boolean(b) => *b,
                _ => {
                    return Err(self
                        .err("`residual_flexibility` must be true or false", v.span(), "response.residual_flexibility")
                        .help("write residual_flexibility = true to add the static contribution of the modes not computed"))
                }
            },
        };
        let checks = table
            .get("direct_checks")
            .map(|v| self.count(v, "response.direct_checks", 0..=20))
            .transpose()?;
        Ok((residual, checks))
    }
}

/// The coordinates x1..xn of a model given by files. No expression can name them (the
/// model has no energies, forces or equilibrium), so rather than intern n symbols they
/// share one placeholder whose name is not a valid identifier.
pub(super) fn coordinates(n: usize, loc: &Loc) -> Vec<super::schema::Coordinate> {
    let placeholder = mdof_algebra::Var::symbol("(degree of freedom of a matrix file)");
    (1..=n)
        .map(|i| super::schema::Coordinate {
            name: format!("x{i}"),
            var: placeholder,
            velocity: placeholder,
            acceleration: placeholder,
            loc: loc.clone(),
        })
        .collect()
}
