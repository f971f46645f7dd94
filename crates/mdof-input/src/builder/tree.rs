//! The builder's data as the reader's value tree: each value a builder call set, laid out
//! as the problem file it amounts to (one line per key, or per list entry added by a call
//! of its own), so that every value of the tree has a place in that text and every line
//! the builder call that wrote it. Nothing is parsed: the tree is made from the values and
//! the text only gives errors a line to show (and a built problem the file it could be
//! saved as).

use crate::diagnostic::Source;
use std::borrow::Cow;
use std::fmt::Write;
use std::ops::Range;
use toml::de::{DeArray, DeTable, DeValue};
use toml::Spanned;

/// A value a builder call sets, as a problem file would write it.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Value {
    /// A string: an expression, a quantity with its unit, a name.
    Str(String),
    /// A number, as its literal (`12`, `0.02`, `1e-6`).
    Number(String),
    /// A switch.
    Bool(bool),
    /// A list written on one line.
    List(Vec<Value>),
    /// A list written one entry a line, each entry with the call that added it.
    Lines(Vec<(Value, &'static str)>),
    /// A table written inline, its keys in order.
    Table(Vec<(String, Value)>),
}

impl Value {
    /// A string value.
    pub(crate) fn str(s: impl Into<String>) -> Value {
        Value::Str(s.into())
    }

    /// A whole number (counts).
    pub(crate) fn int(n: usize) -> Value {
        Value::Number(n.to_string())
    }

    /// A decimal number; infinities and NaN as TOML's `inf` and `nan` (refused when read).
    pub(crate) fn float(x: f64) -> Value {
        Value::Number(float_text(x))
    }

    /// A list of strings.
    pub(crate) fn strings<S: AsRef<str>>(items: impl IntoIterator<Item = S>) -> Value {
        Value::List(items.into_iter().map(|s| Value::str(s.as_ref())).collect())
    }

    /// A matrix of strings, row by row.
    pub(crate) fn rows(rows: Vec<Vec<String>>) -> Value {
        Value::List(rows.into_iter().map(Value::strings).collect())
    }

    /// A table of the pairs whose value is given.
    pub(crate) fn table<const N: usize>(pairs: [(&str, Option<Value>); N]) -> Value {
        Value::Table(
            pairs
                .into_iter()
                .filter_map(|(k, v)| v.map(|v| (k.to_string(), v)))
                .collect(),
        )
    }
}

/// A key of a section, its value, and the builder call that set it.
#[derive(Clone, Debug)]
pub(crate) struct Entry {
    pub(crate) key: String,
    pub(crate) value: Value,
    pub(crate) call: &'static str,
}

/// A section (`None`: the top level) and its entries, with the call that opened it.
#[derive(Clone, Debug)]
pub(crate) struct Section {
    pub(crate) name: Option<String>,
    pub(crate) entries: Vec<Entry>,
    pub(crate) call: &'static str,
}

/// A TOML basic string.
pub fn quoted(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A key, quoted unless it is bare.
fn key_text(s: &str) -> String {
    let bare = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if bare {
        s.to_string()
    } else {
        quoted(s)
    }
}

/// A number as a problem file writes it; infinities and NaN as TOML's `inf` and `nan`.
fn float_text(x: f64) -> String {
    match x {
        x if x.is_nan() => "nan".into(),
        x if x.is_infinite() && x > 0.0 => "inf".into(),
        x if x.is_infinite() => "-inf".into(),
        x => format!("{x:?}"),
    }
}

/// The text being laid out, the builder call of each line (by its first byte), and the
/// tree whose values point into the text.
struct Layout {
    text: String,
    calls: Vec<(usize, &'static str)>,
}

type Item<'n> = Spanned<DeValue<'n>>;

impl Layout {
    /// Starts a line written by `call`.
    fn line(&mut self, call: &'static str) {
        self.calls.push((self.text.len(), call));
    }

    /// Writes `s`, returning its span.
    fn write(&mut self, s: &str) -> Range<usize> {
        let start = self.text.len();
        self.text.push_str(s);
        start..self.text.len()
    }

    fn key<'n>(&mut self, k: &str) -> Spanned<Cow<'n, str>> {
        let span = self.write(&key_text(k));
        Spanned::new(span, Cow::Owned(k.to_string()))
    }

    /// A number's value as the reader sees a written number (the literal alone is read).
    fn number<'n>(&mut self, literal: &'n str) -> Item<'n> {
        let span = self.write(literal);
        let v = DeValue::parse(literal)
            .map(Spanned::into_inner)
            .unwrap_or(DeValue::String(Cow::Borrowed(literal)));
        Spanned::new(span, v)
    }

    /// Writes a value inline (a `Lines` list one entry a line), returning it as a tree.
    fn value<'n>(&mut self, v: &'n Value) -> Item<'n> {
        match v {
            Value::Str(s) => {
                let span = self.write(&quoted(s));
                Spanned::new(span, DeValue::String(Cow::Owned(s.clone())))
            }
            Value::Number(literal) => self.number(literal),
            Value::Bool(b) => {
                let span = self.write(if *b { "true" } else { "false" });
                Spanned::new(span, DeValue::Boolean(*b))
            }
            Value::List(items) => {
                let start = self.text.len();
                self.text.push('[');
                let mut array = DeArray::new();
                for (i, x) in items.iter().enumerate() {
                    if i > 0 {
                        self.text.push_str(", ");
                    }
                    array.push(self.value(x));
                }
                self.text.push(']');
                Spanned::new(start..self.text.len(), DeValue::Array(array))
            }
            Value::Lines(items) => {
                let start = self.text.len();
                self.text.push_str("[\n");
                let mut array = DeArray::new();
                for (x, call) in items {
                    self.line(call);
                    self.text.push_str("    ");
                    array.push(self.value(x));
                    self.text.push_str(",\n");
                }
                self.text.push(']');
                Spanned::new(start..self.text.len(), DeValue::Array(array))
            }
            Value::Table(pairs) => {
                let start = self.text.len();
                self.text.push_str("{ ");
                let mut table = DeTable::new();
                for (i, (k, x)) in pairs.iter().enumerate() {
                    if i > 0 {
                        self.text.push_str(", ");
                    }
                    let key = self.key(k);
                    self.text.push_str(" = ");
                    table.insert(key, self.value(x));
                }
                self.text
                    .push_str(if pairs.is_empty() { "}" } else { " }" });
                Spanned::new(start..self.text.len(), DeValue::Table(table))
            }
        }
    }

    /// Writes `key = value` lines into `table`.
    fn entries<'n>(&mut self, entries: &'n [Entry], table: &mut DeTable<'n>) {
        for e in entries {
            self.line(e.call);
            let key = self.key(&e.key);
            self.text.push_str(" = ");
            let value = self.value(&e.value);
            self.text.push('\n');
            table.insert(key, value);
        }
    }
}

/// The sections laid out as a problem file (the top level first, then each `[section]`
/// with its header): the reader's tree of them, and the text as a source whose lines
/// name their builder calls.
pub(crate) fn lay_out<'n>(path: &str, sections: &'n [Section]) -> (DeTable<'n>, Source) {
    let mut layout = Layout {
        text: String::new(),
        calls: Vec::new(),
    };
    let mut doc = DeTable::new();
    for s in sections.iter().filter(|s| s.name.is_none()) {
        layout.entries(&s.entries, &mut doc);
    }
    for s in sections {
        let Some(name) = &s.name else { continue };
        let start = layout.text.len();
        layout.line(s.call);
        layout.text.push('[');
        let key = layout.key(name);
        layout.text.push_str("]\n");
        let mut table = DeTable::new();
        layout.entries(&s.entries, &mut table);
        let end = layout.text.len().saturating_sub(1).max(start + 1);
        doc.insert(key, Spanned::new(start..end, DeValue::Table(table)));
    }
    let source = Source::built(path, layout.text, layout.calls);
    (doc, source)
}
