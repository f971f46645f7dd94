//! The bare dotted paths of every null and empty list of a serialisable value, found by
//! serialising it into nothing: the same paths, in the same order, as walking the value's
//! `serde_json::Value` (objects in key order, list indices dropped), without building that
//! tree of values (for a forced response, a megabyte of numbers).

use serde::ser::{self, Serialize};
use std::borrow::Cow;
use std::fmt;

/// One step of a path: a key of an object or an index of a list.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Step {
    Key(Cow<'static, str>),
    Index(usize),
}

/// The paths of `value`'s nulls (None, unit, a non-finite number) and empty lists, each
/// list index dropped, in the order a walk of `serde_json::to_value(value)` meets them
/// (keys sorted, as its map keeps them), skipping the top-level key `skip`; None where
/// `serde_json::to_value` would fail (a map key that is not a string or a number).
pub(crate) fn paths<T: Serialize>(value: &T, skip: &'static str) -> Option<Vec<String>> {
    let mut finder = Finder {
        path: Vec::new(),
        found: Vec::new(),
        skip,
    };
    value.serialize(&mut finder).ok()?;
    // a walk with keys in order meets the leaves in the order of their full paths: no
    // found path is a prefix of another (a null and an empty list have nothing under them)
    finder.found.sort();
    Some(
        finder
            .found
            .iter()
            .map(|p| {
                let keys: Vec<&str> = p
                    .iter()
                    .filter_map(|s| match s {
                        Step::Key(k) => Some(k.as_ref()),
                        Step::Index(_) => None,
                    })
                    .collect();
                keys.join(".")
            })
            .collect(),
    )
}

struct Finder {
    path: Vec<Step>,
    found: Vec<Vec<Step>>,
    skip: &'static str,
}

impl Finder {
    fn record(&mut self) {
        self.found.push(self.path.clone());
    }

    /// `value` under the key `key`, unless it is the top-level key skipped.
    fn under<T: Serialize + ?Sized>(
        &mut self,
        key: Cow<'static, str>,
        value: &T,
    ) -> Result<(), Unsupported> {
        if self.path.is_empty() && key == self.skip {
            return Ok(());
        }
        self.path.push(Step::Key(key));
        let out = value.serialize(&mut *self);
        self.path.pop();
        out
    }
}

/// A value `serde_json::to_value` refuses (a map key that is not a string or a number).
#[derive(Debug)]
pub(crate) struct Unsupported;

impl fmt::Display for Unsupported {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("not representable as JSON")
    }
}

impl std::error::Error for Unsupported {}

impl ser::Error for Unsupported {
    fn custom<M: fmt::Display>(_: M) -> Self {
        Unsupported
    }
}

/// A list being serialised: how many items so far, and whether it sits under a variant's
/// key (`{"Variant": [...]}`) to leave when it ends.
pub(crate) struct List<'a> {
    finder: &'a mut Finder,
    items: usize,
    under_variant: bool,
}

impl List<'_> {
    fn item<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Unsupported> {
        self.finder.path.push(Step::Index(self.items));
        let out = value.serialize(&mut *self.finder);
        self.finder.path.pop();
        self.items += 1;
        out
    }

    fn finish(self) -> Result<(), Unsupported> {
        if self.items == 0 {
            self.finder.record();
        }
        if self.under_variant {
            self.finder.path.pop();
        }
        Ok(())
    }
}

/// An object being serialised: the key of the entry whose value comes next, and whether it
/// sits under a variant's key (`{"Variant": {...}}`) to leave when it ends.
pub(crate) struct Object<'a> {
    finder: &'a mut Finder,
    key: Option<Cow<'static, str>>,
    under_variant: bool,
}

impl Object<'_> {
    fn finish(self) -> Result<(), Unsupported> {
        if self.under_variant {
            self.finder.path.pop();
        }
        Ok(())
    }
}

macro_rules! list_impl {
    ($($trait:ident::$method:ident),*) => {
        $(impl ser::$trait for List<'_> {
            type Ok = ();
            type Error = Unsupported;
            fn $method<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Unsupported> {
                self.item(value)
            }
            fn end(self) -> Result<(), Unsupported> {
                self.finish()
            }
        })*
    };
}

list_impl!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);

impl ser::SerializeMap for Object<'_> {
    type Ok = ();
    type Error = Unsupported;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), Unsupported> {
        self.key = Some(Cow::Owned(key.serialize(KeyText)?));
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Unsupported> {
        let key = self.key.take().ok_or(Unsupported)?;
        self.finder.under(key, value)
    }
    fn end(self) -> Result<(), Unsupported> {
        self.finish()
    }
}

macro_rules! object_impl {
    ($($trait:ident),*) => {
        $(impl ser::$trait for Object<'_> {
            type Ok = ();
            type Error = Unsupported;
            fn serialize_field<T: Serialize + ?Sized>(
                &mut self,
                key: &'static str,
                value: &T,
            ) -> Result<(), Unsupported> {
                self.finder.under(Cow::Borrowed(key), value)
            }
            fn end(self) -> Result<(), Unsupported> {
                self.finish()
            }
        })*
    };
}

object_impl!(SerializeStruct, SerializeStructVariant);

macro_rules! nothing_to_find {
    ($($method:ident($ty:ty)),* $(,)?) => {
        $(fn $method(self, _: $ty) -> Result<(), Unsupported> { Ok(()) })*
    };
}

impl<'a> ser::Serializer for &'a mut Finder {
    type Ok = ();
    type Error = Unsupported;
    type SerializeSeq = List<'a>;
    type SerializeTuple = List<'a>;
    type SerializeTupleStruct = List<'a>;
    type SerializeTupleVariant = List<'a>;
    type SerializeMap = Object<'a>;
    type SerializeStruct = Object<'a>;
    type SerializeStructVariant = Object<'a>;

    nothing_to_find!(
        serialize_bool(bool),
        serialize_i8(i8),
        serialize_i16(i16),
        serialize_i32(i32),
        serialize_i64(i64),
        serialize_i128(i128),
        serialize_u8(u8),
        serialize_u16(u16),
        serialize_u32(u32),
        serialize_u64(u64),
        serialize_u128(u128),
        serialize_char(char),
        serialize_str(&str),
    );

    fn serialize_f32(self, v: f32) -> Result<(), Unsupported> {
        self.serialize_f64(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> Result<(), Unsupported> {
        // serde_json makes a number that is not finite null
        if !v.is_finite() {
            self.record();
        }
        Ok(())
    }
    fn serialize_bytes(self, v: &[u8]) -> Result<(), Unsupported> {
        if v.is_empty() {
            self.record();
        }
        Ok(())
    }
    fn serialize_none(self) -> Result<(), Unsupported> {
        self.record();
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<(), Unsupported> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), Unsupported> {
        self.record();
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), Unsupported> {
        self.serialize_unit()
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
    ) -> Result<(), Unsupported> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<(), Unsupported> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        value: &T,
    ) -> Result<(), Unsupported> {
        self.under(Cow::Borrowed(variant), value)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<List<'a>, Unsupported> {
        Ok(List {
            finder: self,
            items: 0,
            under_variant: false,
        })
    }
    fn serialize_tuple(self, len: usize) -> Result<List<'a>, Unsupported> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_struct(self, _: &'static str, len: usize) -> Result<List<'a>, Unsupported> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        _: usize,
    ) -> Result<List<'a>, Unsupported> {
        self.path.push(Step::Key(Cow::Borrowed(variant)));
        Ok(List {
            finder: self,
            items: 0,
            under_variant: true,
        })
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Object<'a>, Unsupported> {
        Ok(Object {
            finder: self,
            key: None,
            under_variant: false,
        })
    }
    fn serialize_struct(self, _: &'static str, len: usize) -> Result<Object<'a>, Unsupported> {
        self.serialize_map(Some(len))
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        _: usize,
    ) -> Result<Object<'a>, Unsupported> {
        self.path.push(Step::Key(Cow::Borrowed(variant)));
        Ok(Object {
            finder: self,
            key: None,
            under_variant: true,
        })
    }
}

/// A map key as serde_json writes it: a string as it is, a number or a boolean as its
/// text, a unit variant as its name; anything else is refused.
struct KeyText;

macro_rules! key_as_text {
    ($($method:ident($ty:ty)),* $(,)?) => {
        $(fn $method(self, v: $ty) -> Result<String, Unsupported> { Ok(v.to_string()) })*
    };
}

macro_rules! key_refused {
    ($($method:ident($ty:ty)),* $(,)?) => {
        $(fn $method(self, _: $ty) -> Result<String, Unsupported> { Err(Unsupported) })*
    };
}

impl ser::Serializer for KeyText {
    type Ok = String;
    type Error = Unsupported;
    type SerializeSeq = ser::Impossible<String, Unsupported>;
    type SerializeTuple = ser::Impossible<String, Unsupported>;
    type SerializeTupleStruct = ser::Impossible<String, Unsupported>;
    type SerializeTupleVariant = ser::Impossible<String, Unsupported>;
    type SerializeMap = ser::Impossible<String, Unsupported>;
    type SerializeStruct = ser::Impossible<String, Unsupported>;
    type SerializeStructVariant = ser::Impossible<String, Unsupported>;

    key_as_text!(
        serialize_bool(bool),
        serialize_i8(i8),
        serialize_i16(i16),
        serialize_i32(i32),
        serialize_i64(i64),
        serialize_i128(i128),
        serialize_u8(u8),
        serialize_u16(u16),
        serialize_u32(u32),
        serialize_u64(u64),
        serialize_u128(u128),
        serialize_char(char),
        serialize_str(&str),
    );
    key_refused!(
        serialize_f32(f32),
        serialize_f64(f64),
        serialize_bytes(&[u8])
    );

    fn serialize_none(self) -> Result<String, Unsupported> {
        Err(Unsupported)
    }
    fn serialize_some<T: Serialize + ?Sized>(self, _: &T) -> Result<String, Unsupported> {
        Err(Unsupported)
    }
    fn serialize_unit(self) -> Result<String, Unsupported> {
        Err(Unsupported)
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<String, Unsupported> {
        Err(Unsupported)
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
    ) -> Result<String, Unsupported> {
        Ok(variant.to_string())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<String, Unsupported> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<String, Unsupported> {
        Err(Unsupported)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, Unsupported> {
        Err(Unsupported)
    }
    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, Unsupported> {
        Err(Unsupported)
    }
    fn serialize_tuple_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleStruct, Unsupported> {
        Err(Unsupported)
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, Unsupported> {
        Err(Unsupported)
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, Unsupported> {
        Err(Unsupported)
    }
    fn serialize_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStruct, Unsupported> {
        Err(Unsupported)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, Unsupported> {
        Err(Unsupported)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;
    use std::collections::BTreeMap;

    #[derive(Serialize)]
    enum Shape {
        Empty(Vec<u8>),
        Pair(Option<u8>, f64),
        Named { gone: Option<u8>, here: u8 },
    }

    #[derive(Serialize)]
    struct Inner {
        z: Option<u8>,
        a: Vec<u8>,
        m: BTreeMap<u32, Option<f64>>,
    }

    #[derive(Serialize)]
    struct Outer {
        notes: Option<u8>,
        list: Vec<Inner>,
        b: (),
        #[serde(flatten)]
        flat: Inner,
        shapes: Vec<Shape>,
        nan: f64,
    }

    /// The walk of the serde_json value these paths replace.
    use super::super::walk;

    #[test]
    fn the_paths_are_those_of_a_walk_of_the_json_value() {
        let inner = |z: Option<u8>, a: Vec<u8>| Inner {
            z,
            a,
            m: [(10, None), (2, Some(1.0)), (3, None)]
                .into_iter()
                .collect(),
        };
        let value = Outer {
            notes: None,
            list: vec![
                inner(None, vec![]),
                inner(Some(1), vec![1]),
                inner(None, vec![]),
            ],
            b: (),
            flat: inner(None, vec![2]),
            shapes: vec![
                Shape::Empty(vec![]),
                Shape::Pair(None, f64::INFINITY),
                Shape::Named {
                    gone: None,
                    here: 1,
                },
            ],
            nan: f64::NAN,
        };
        let mut expected = Vec::new();
        walk(
            &serde_json::to_value(&value).unwrap(),
            &mut Vec::new(),
            &mut expected,
        );
        assert!(expected.len() > 10, "{expected:?}");
        assert_eq!(paths(&value, "notes"), Some(expected));
    }
}
