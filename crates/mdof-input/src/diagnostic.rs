//! User-facing errors: what went wrong, where (file, line, column, key), and what to do.
//! Rendered on one screen in the style of compiler diagnostics.

use super::schema::Loc;
use std::fmt;
use std::ops::Range;
use std::path::Path;
use std::sync::Arc;

/// An error of a layer above the input, as the input edge needs it: the message (its
/// `Display`), what to do, and the value of the problem file it concerns.
pub trait Cause: fmt::Display {
    /// What the user can do about it, one line.
    fn help(&self) -> String;
    /// The value of the problem file it concerns; None for the file as a whole.
    fn loc(&self) -> Option<&Loc>;
}

/// A problem file's path and text, shared by every diagnostic pointing into it.
#[derive(Clone, Debug)]
pub struct Source {
    /// The path as given (shown in messages).
    pub path: String,
    /// The whole text of the file.
    pub text: Arc<str>,
    /// For a problem built in code (`Problem::builder`), the builder call that wrote each
    /// line of the text, by the line's first byte: errors name the call, not a file.
    pub(crate) calls: Option<Arc<[(usize, &'static str)]>>,
}

impl Source {
    /// A source from its path and text.
    pub fn new(path: impl Into<String>, text: impl Into<Arc<str>>) -> Self {
        Source {
            path: path.into(),
            text: text.into(),
            calls: None,
        }
    }

    /// The source of a problem built in code: the problem file it amounts to, and the
    /// builder call of each line (by the line's first byte, in order).
    pub(crate) fn built(
        path: impl Into<String>,
        text: impl Into<Arc<str>>,
        calls: Vec<(usize, &'static str)>,
    ) -> Self {
        Source {
            path: path.into(),
            text: text.into(),
            calls: Some(calls.into()),
        }
    }

    /// Whether the problem was built in code, not read from a file.
    pub fn is_built(&self) -> bool {
        self.calls.is_some()
    }

    /// The builder call that wrote the byte at `offset`, for a problem built in code.
    pub fn call_at(&self, offset: usize) -> Option<&'static str> {
        let calls = self.calls.as_ref()?;
        let i = calls.partition_point(|(start, _)| *start <= offset);
        Some(calls.get(i.checked_sub(1)?)?.1)
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = char_floor(&self.text, offset);
        let before = &self.text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let col = self.text[line_start..offset].chars().count() + 1;
        (line, col)
    }
}

/// The largest problem file or sheet mdof reads, in bytes (1 MiB): problem files are short
/// texts, and a limit keeps a wrong path (a device, a log, a disk image) from filling memory.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// The largest file size as people write it.
const MAX_FILE_TEXT: &str = "1 MiB";

/// What kind of file is read, for messages: "a problem file" or "a sheet".
#[derive(Copy, Clone, Debug)]
pub struct FileKind {
    /// "a problem file", "a sheet".
    pub what: &'static str,
    /// Where such files usually live, for the help line.
    pub hint: &'static str,
}

/// A problem file.
pub const PROBLEM_FILE: FileKind = FileKind {
    what: "a problem file",
    hint: "problem files live in problems/",
};

/// A sheet of problems.
pub(crate) const SHEET_FILE: FileKind = FileKind {
    what: "a sheet",
    hint: "sheets live in problems/sheets/",
};

/// An I/O error as one phrase, without Rust's "(os error N)" suffix.
pub fn describe_io(e: &std::io::Error) -> String {
    use std::io::ErrorKind;
    match e.kind() {
        ErrorKind::NotFound => return "there is no such file".into(),
        ErrorKind::PermissionDenied => return "permission denied".into(),
        _ => {}
    }
    let text = e.to_string();
    let text = match text.rfind(" (os error ") {
        Some(i) if text.ends_with(')') => text[..i].to_string(),
        _ => text,
    };
    printable(&text)
}

/// What is at a path that is not a regular file, in words.
pub fn file_type_name(meta: &std::fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_dir() {
        return "a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_fifo() {
            return "a pipe";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    "not a regular file"
}

/// Why a path cannot be read as an input file (a problem file or a sheet), checked before
/// anything is read: it must exist and be a regular file of at most [`MAX_FILE_BYTES`].
/// The message and help; the file's content is never read here.
pub(crate) fn check_input_file(path: &Path, kind: FileKind) -> Result<(), (String, String)> {
    let shown = printable(&path.display().to_string());
    let meta = match std::fs::metadata(path) {
        Ok(m) => m,
        Err(e) => {
            let mut help = format!("check the path; {}", kind.hint);
            if e.kind() == std::io::ErrorKind::PermissionDenied {
                help = "check the file's permissions (ls -l)".into();
            } else if path.extension().is_none() && path.with_extension("toml").is_file() {
                help = format!(
                    "did you mean `{}`?",
                    printable(&path.with_extension("toml").display().to_string())
                );
            }
            return Err((format!("cannot read `{shown}`: {}", describe_io(&e)), help));
        }
    };
    if meta.is_dir() {
        let example = std::fs::read_dir(path).ok().and_then(|entries| {
            let mut tomls: Vec<_> = entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "toml") && p.is_file())
                .collect();
            tomls.sort();
            tomls.into_iter().next()
        });
        let help = match example {
            Some(e) => format!(
                "name a .toml file in it, e.g. `{}`",
                printable(&e.display().to_string())
            ),
            None => format!("name a .toml file; {}", kind.hint),
        };
        return Err((format!("`{shown}` is a folder, not {}", kind.what), help));
    }
    if !meta.is_file() {
        let link = std::fs::read_link(path)
            .map(|to| format!(" (a link to `{}`)", printable(&to.display().to_string())))
            .unwrap_or_default();
        return Err((
            format!(
                "`{shown}`{link} is {}, not {}",
                file_type_name(&meta),
                kind.what
            ),
            format!(
                "mdof reads {} from a regular file (.toml); save the text to a file first",
                kind.what
            ),
        ));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(too_large(&shown, meta.len(), kind));
    }
    Ok(())
}

fn too_large(shown: &str, len: u64, kind: FileKind) -> (String, String) {
    (
        format!(
            "`{shown}` is {len} bytes, more than the limit of {MAX_FILE_TEXT} ({MAX_FILE_BYTES} bytes) for {}",
            kind.what
        ),
        format!(
            "{} is a short TOML text: check that this is the right file",
            kind.what
        ),
    )
}

impl Source {
    /// Read an input file: a regular file of at most [`MAX_FILE_BYTES`] of UTF-8 text
    /// without NUL bytes (a UTF-8 byte-order mark is dropped). Anything else is refused
    /// with a diagnostic that names the file and, for bad bytes, their line and column.
    pub fn read(path: &str, kind: FileKind) -> Result<Source, Diagnostic> {
        use std::io::Read;
        let fail = |(message, help): (String, String)| Diagnostic::new(message).help(help);
        check_input_file(Path::new(path), kind).map_err(fail)?;
        let shown = printable(path);
        let cannot = |e: std::io::Error| {
            fail((
                format!("cannot read `{shown}`: {}", describe_io(&e)),
                format!("check the path; {}", kind.hint),
            ))
        };
        let file = std::fs::File::open(path).map_err(cannot)?;
        // the path may have changed since it was checked: check what was opened
        let meta = file.metadata().map_err(cannot)?;
        if !meta.is_file() {
            return Err(fail((
                format!("`{shown}` is {}, not {}", file_type_name(&meta), kind.what),
                format!("mdof reads {} from a regular file (.toml)", kind.what),
            )));
        }
        let mut bytes = Vec::new();
        file.take(MAX_FILE_BYTES + 1)
            .read_to_end(&mut bytes)
            .map_err(cannot)?;
        if bytes.len() as u64 > MAX_FILE_BYTES {
            // a file that grew, or one whose size the system does not report (/proc)
            return Err(fail(too_large(&shown, bytes.len() as u64, kind)));
        }
        Source::from_bytes(path, bytes, kind)
    }

    /// The source of a file's bytes: UTF-8 without NUL bytes, else a diagnostic pointing
    /// at the first bad byte (shown escaped, never raw).
    pub fn from_bytes(path: &str, bytes: Vec<u8>, kind: FileKind) -> Result<Source, Diagnostic> {
        if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
            return Err(Diagnostic::new(format!(
                "`{}` is UTF-16 text, not UTF-8",
                printable(path)
            ))
            .help(format!("save {} as UTF-8", kind.what)));
        }
        let bytes = match bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]) {
            Some(rest) => rest.to_vec(),
            None => bytes,
        };
        let text = match String::from_utf8(bytes) {
            Ok(t) => t,
            Err(e) => {
                let at = e.utf8_error().valid_up_to();
                let byte = e.as_bytes()[at];
                // the text up to the bad byte is valid; the rest is shown with U+FFFD
                let lossy = String::from_utf8_lossy(e.as_bytes()).into_owned();
                let source = Source::new(path, lossy);
                return Err(Diagnostic::new(format!(
                    "this file is not UTF-8 text: the byte 0x{byte:02X} here is not valid UTF-8"
                ))
                .at(&source, at..at + '\u{FFFD}'.len_utf8())
                .help(format!(
                    "save {} as UTF-8 text (is this a binary file?)",
                    kind.what
                )));
            }
        };
        let source = Source::new(path, text);
        if let Some(at) = source.text.find('\0') {
            return Err(
                Diagnostic::new("this file contains a NUL byte (shown as ␀)")
                    .at(&source, at..at + 1)
                    .help(format!(
                        "{} is text: remove the NUL byte (is this a binary file?)",
                        kind.what
                    )),
            );
        }
        Ok(source)
    }
}

/// The largest char boundary at or before `offset`.
fn char_floor(text: &str, offset: usize) -> usize {
    let mut i = offset.min(text.len());
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// A character as a diagnostic shows it: control characters as their Control Pictures
/// (`␀`, `␛`), tabs as spaces, and the characters that show nothing or change how a line
/// shows (C1 controls, zero-width spaces and joiners, the bidirectional overrides and
/// isolates, the byte-order mark, variation selectors, tags) escaped as `\u{200b}`, so
/// nothing from a file can move the cursor, colour the terminal, reorder the line or hide
/// in it.
fn push_printable(out: &mut String, c: char) {
    match c {
        '\t' => out.push(' '),
        '\u{0}'..='\u{1f}' => out.push(char::from_u32(0x2400 + c as u32).unwrap_or('\u{FFFD}')),
        '\u{7f}' => out.push('\u{2421}'),
        c if invisible(c) => out.push_str(&format!("\\u{{{:x}}}", c as u32)),
        c => out.push(c),
    }
}

/// How many columns a character takes once printable (an escape is wider than one).
fn printable_width(c: char) -> usize {
    if invisible(c) {
        format!("\\u{{{:x}}}", c as u32).chars().count()
    } else {
        1
    }
}

/// Characters that show nothing, or change how the rest of a line shows.
pub(crate) fn invisible(c: char) -> bool {
    matches!(c,
        '\u{80}'..='\u{9f}'
        | '\u{ad}'
        | '\u{34f}'
        | '\u{61c}'
        | '\u{115f}'..='\u{1160}'
        | '\u{17b4}'..='\u{17b5}'
        | '\u{180b}'..='\u{180f}'
        | '\u{200b}'..='\u{200f}'
        | '\u{2028}'..='\u{202e}'
        | '\u{2060}'..='\u{206f}'
        | '\u{3164}'
        | '\u{fe00}'..='\u{fe0f}'
        | '\u{feff}'
        | '\u{ffa0}'
        | '\u{fff9}'..='\u{fffb}'
        | '\u{1d173}'..='\u{1d17a}'
        | '\u{e0000}'..='\u{e0fff}'
    )
}

/// What an invisible character is, for a message (`U+200B, a zero-width space`).
pub(crate) fn invisible_name(c: char) -> String {
    let what = match c {
        '\u{ad}' => "a soft hyphen",
        '\u{200b}' => "a zero-width space",
        '\u{200c}' => "a zero-width non-joiner",
        '\u{200d}' => "a zero-width joiner",
        '\u{200e}' | '\u{200f}' | '\u{61c}' => "a direction mark",
        '\u{202a}'..='\u{202c}' => "a direction embedding",
        '\u{202d}' | '\u{202e}' => "a direction override",
        '\u{2066}'..='\u{2069}' => "a direction isolate",
        '\u{2028}' | '\u{2029}' => "a line or paragraph separator",
        '\u{feff}' => "a byte-order mark",
        c if c.is_control() => "a control character",
        _ => "a character that shows nothing",
    };
    format!("U+{:04X}, {what}", c as u32)
}

/// Text from a file or the command line as a diagnostic may print it (see `push_printable`).
pub fn printable(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        push_printable(&mut out, c);
    }
    out
}

/// At most `max` characters of `s`, printable, with `…` when cut.
fn shortened(s: &str, max: usize) -> String {
    let mut out = String::new();
    for c in s.chars().take(max) {
        push_printable(&mut out, c);
    }
    if s.chars().nth(max).is_some() {
        out.push('…');
    }
    out
}

/// The longest message, key or help line shown, in characters.
const MAX_SHOWN: usize = 400;
/// How much of the offending line is shown around the column.
const SNIPPET_WIDTH: usize = 100;

/// What a diagnostic says and where it points (read through `Diagnostic`'s `Deref`).
#[derive(Clone, Debug)]
pub struct Details {
    /// What went wrong, one line.
    pub message: String,
    /// The file it concerns, if any.
    pub(crate) source: Option<Source>,
    /// The byte range in that file it points at, if any.
    pub(crate) span: Option<Range<usize>>,
    /// The key of the value concerned (`parameters.m`), if any.
    pub key: Option<String>,
    /// What to do about it, if there is advice.
    pub help: Option<String>,
}

/// An error for the user (boxed: it travels through every `Result` of the pipeline).
#[derive(Clone, Debug)]
pub struct Diagnostic(Box<Details>);

impl std::ops::Deref for Diagnostic {
    type Target = Details;
    fn deref(&self) -> &Details {
        &self.0
    }
}

impl Diagnostic {
    /// A diagnostic with its message only.
    pub fn new(message: impl Into<String>) -> Self {
        Diagnostic(Box::new(Details {
            message: message.into(),
            source: None,
            span: None,
            key: None,
            help: None,
        }))
    }
    /// Pointing at a byte range of a file.
    pub fn at(mut self, source: &Source, span: Range<usize>) -> Self {
        self.0.source = Some(source.clone());
        self.0.span = Some(span);
        self
    }
    /// Concerning a file as a whole.
    pub fn in_file(mut self, source: &Source) -> Self {
        self.0.source = Some(source.clone());
        self
    }
    /// Naming the key of the value concerned.
    pub fn key(mut self, key: impl Into<String>) -> Self {
        self.0.key = Some(key.into());
        self
    }
    /// With a line of advice.
    pub fn help(mut self, help: impl Into<String>) -> Self {
        self.0.help = Some(help.into());
        self
    }
    /// The diagnostic of a layer's error, pointing at the value it concerns.
    pub fn caused(source: &Source, cause: &dyn Cause) -> Self {
        let d = Diagnostic::new(cause.to_string()).help(cause.help());
        match cause.loc() {
            Some(loc) => d.at(source, loc.span.clone()).key(loc.key.clone()),
            None => d.in_file(source),
        }
    }

    /// The path of the file it concerns, as its screen shows it (`problem.toml` for a
    /// problem given as text), if it concerns a file.
    pub fn path(&self) -> Option<&str> {
        self.source.as_ref().map(|s| s.path.as_str())
    }

    /// The builder call the diagnostic concerns (`energies` for `.energies(...)`), when the
    /// problem was built in code (`Problem::builder`) and the error points at a value.
    pub fn call(&self) -> Option<&'static str> {
        self.source.as_ref()?.call_at(self.span.as_ref()?.start)
    }

    /// 1-based line and column, when the diagnostic points into a file (for a problem
    /// built in code, into the problem file it amounts to, `Problem::source`).
    pub fn location(&self) -> Option<(usize, usize)> {
        Some(self.source.as_ref()?.line_col(self.span.as_ref()?.start))
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "error: {}", shortened(&self.message, MAX_SHOWN))?;
        let key = |f: &mut fmt::Formatter<'_>| -> fmt::Result {
            match &self.key {
                Some(key) => write!(f, " (key `{}`)", shortened(key, 120)),
                None => Ok(()),
            }
        };
        match (&self.source, &self.span) {
            (Some(src), Some(span)) => {
                let text: &str = &src.text;
                let start = char_floor(text, span.start);
                let (line, col) = src.line_col(start);
                match src.call_at(start) {
                    Some(call) if call.contains("::") => {
                        write!(f, "  --> in the builder call {call}(...)")?
                    }
                    Some(call) => write!(f, "  --> in the builder call .{call}(...)")?,
                    None => write!(f, "  --> {}:{}:{}", printable(&src.path), line, col)?,
                }
                key(f)?;
                writeln!(f)?;
                let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
                let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
                let end = char_floor(text, span.end.clamp(start, line_end));
                let chars: Vec<char> = text[line_start..line_end]
                    .trim_end_matches('\r')
                    .chars()
                    .collect();
                let col0 = (col - 1).min(chars.len());
                let width: usize = text[start..end]
                    .chars()
                    .map(printable_width)
                    .sum::<usize>()
                    .max(1);
                // a window of the line around the column, so a long line stays on screen
                let from = if col0 > SNIPPET_WIDTH / 2 {
                    col0 - SNIPPET_WIDTH / 4
                } else {
                    0
                };
                let to = (from + SNIPPET_WIDTH).min(chars.len());
                let mut shown = String::new();
                for &c in &chars[from..to] {
                    push_printable(&mut shown, c);
                }
                let mut caret_at: usize =
                    chars[from..col0].iter().map(|&c| printable_width(c)).sum();
                if from > 0 {
                    shown.insert(0, '…');
                    caret_at += 1;
                }
                if to < chars.len() {
                    shown.push('…');
                }
                let rest: usize = chars[col0..to].iter().map(|&c| printable_width(c)).sum();
                let width = width.min(rest.max(1));
                let gutter = line.to_string().len();
                writeln!(f, "{:gutter$} |", "")?;
                writeln!(f, "{line} | {shown}")?;
                writeln!(
                    f,
                    "{:gutter$} | {}{}",
                    "",
                    " ".repeat(caret_at),
                    "^".repeat(width)
                )?;
            }
            (Some(src), None) => {
                write!(f, "  --> {}", printable(&src.path))?;
                key(f)?;
                writeln!(f)?;
            }
            _ => {
                if self.key.is_some() {
                    write!(f, " ")?;
                    key(f)?;
                    writeln!(f)?;
                }
            }
        }
        if let Some(help) = &self.help {
            writeln!(f, "  = help: {}", shortened(help, MAX_SHOWN))?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostic {}
