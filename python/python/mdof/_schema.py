"""Typed Python classes made from the JSON Schemas of mdof's documents.

The extension module carries the schemas it writes by (``mdof schema solution``, ``mdof
schema check``); at import, every object of a schema becomes a class of read-only records
(a ``Record``) whose fields are its keys (``from`` is ``from_``), annotated with the schema's
types and documented by its descriptions, and every top-level key of a document becomes a
property of ``Solution`` or ``Marking``. Nothing is listed by hand, so a key added to the
JSON is an attribute as soon as the extension that writes it is built.

Classes are named after the schema's definitions (``FrequencyJson`` is ``Frequency``);
an object written inline is named after its key (the items of ``parts`` are ``Part``), and
the variants of a ``oneOf`` after the keys that set them apart (``EntryMode``).
"""

from __future__ import annotations

import copy
import json
import keyword
from typing import Any, Callable, Dict, List, Optional, Tuple

Convert = Callable[[Any], Any]


def attribute(key: str) -> str:
    """A JSON key as a Python attribute name (``from`` is ``from_``)."""
    name = key if key.isidentifier() else "".join(c if c.isalnum() else "_" for c in key)
    return name + "_" if keyword.iskeyword(name) else name


def _camel(key: str) -> str:
    return "".join(p[:1].upper() + p[1:] for p in key.replace("-", "_").split("_") if p)


def _singular(word: str) -> str:
    if word.endswith("ies"):
        return word[:-3] + "y"
    if word.endswith("s") and not word.endswith("ss"):
        return word[:-1]
    return word


def _plain(value: Any) -> Any:
    """A value of a typed class as JSON data again."""
    if isinstance(value, Record):
        return value.to_dict()
    if isinstance(value, list):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


class Record:
    """An object of an mdof JSON document: its keys as typed, read-only attributes (its class
    lists them in ``__annotations__`` and documents them), ``to_dict()`` the JSON object
    back, ``record["key"]`` a key by its JSON name. Equal when of one class with equal
    values."""

    _keys: Tuple[Tuple[str, str], ...] = ()

    def __init__(self, **values: Any) -> None:
        for attr, _ in self._keys:
            object.__setattr__(self, attr, values.pop(attr, None))
        if values:
            raise TypeError(f"{type(self).__name__} has no attribute {sorted(values)[0]!r}")

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"{type(self).__name__} is read-only (a record of the JSON)")

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"{type(self).__name__} is read-only (a record of the JSON)")

    def _values(self) -> Tuple[Any, ...]:
        return tuple(getattr(self, a) for a, _ in self._keys)

    def __eq__(self, other: Any) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return self._values() == other._values() and getattr(self, "_extra", None) == getattr(other, "_extra", None)

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        inner = ", ".join(f"{a}={getattr(self, a)!r}" for a, k in self._keys if k not in getattr(self, "_absent", ()))
        return f"{type(self).__name__}({inner})"

    def __reduce__(self):
        return (_rebuild, (type(self), self.to_dict()))

    def to_dict(self) -> Dict[str, Any]:
        """The JSON object, equal to what the command line writes."""
        absent = getattr(self, "_absent", ())
        out = {key: _plain(getattr(self, attr)) for attr, key in self._keys if key not in absent}
        out.update(copy.deepcopy(getattr(self, "_extra", {})))
        return out

    def __getitem__(self, key: str) -> Any:
        for attr, k in self._keys:
            if k == key:
                return getattr(self, attr)
        extra = getattr(self, "_extra", {})
        if key in extra:
            return extra[key]
        raise KeyError(key)

    def keys(self) -> List[str]:
        """The JSON keys of this object, in the schema's order."""
        absent = getattr(self, "_absent", ())
        return [k for _, k in self._keys if k not in absent] + list(getattr(self, "_extra", {}))


def _rebuild(cls: type, data: Dict[str, Any]) -> Any:
    return cls._from_json(data)


def _doc(description: Optional[str], fallback: str) -> str:
    return " ".join((description or fallback).split())


class Types:
    """The classes of one schema, made once."""

    def __init__(self, schema: Dict[str, Any], document: str) -> None:
        self.schema = schema
        self.document = document
        self.defs: Dict[str, Any] = schema.get("$defs", {})
        self.classes: Dict[str, type] = {}
        self._by_node: Dict[int, type] = {}

    # -- resolving ----------------------------------------------------------------------

    def resolve(self, node: Dict[str, Any]) -> Tuple[Dict[str, Any], Optional[str]]:
        """A node with its ``$ref`` followed, and the definition's name if it had one."""
        name = None
        while "$ref" in node:
            ref = node["$ref"]
            if not ref.startswith("#/$defs/"):
                raise ValueError(f"the schema of {self.document} has a reference {ref!r}")
            name = ref.rsplit("/", 1)[1]
            node = self.defs[name]
        return node, name

    # -- converters and annotations -----------------------------------------------------

    def converter(self, node: Dict[str, Any], name_hint: str) -> Tuple[str, Optional[Convert]]:
        """The annotation of a value and the function turning its JSON value into the typed
        one (None when the JSON value is kept as it is)."""
        node, ref_name = self.resolve(node)
        if ref_name is not None:
            name_hint = ref_name[:-4] if ref_name.endswith("Json") and len(ref_name) > 4 else ref_name
        for combiner in ("anyOf", "oneOf"):
            if combiner in node:
                return self.union(node[combiner], name_hint)
        if "allOf" in node and len(node["allOf"]) == 1:
            return self.converter(node["allOf"][0], name_hint)
        if "const" in node or "enum" in node:
            return _scalar_hint(node), None
        types = node.get("type")
        if isinstance(types, list):
            rest = [t for t in types if t != "null"]
            if len(rest) == 1:
                hint, conv = self.converter({**node, "type": rest[0]}, name_hint)
                return self.optional(hint, conv, "null" in types)
            return "Any", None
        if types == "array":
            items = node.get("items")
            if not isinstance(items, dict):
                return "List[Any]", None
            hint, conv = self.converter(items, _singular(name_hint))
            if conv is None:
                return f"List[{hint}]", None
            return f"List[{hint}]", lambda v, c=conv: [c(x) for x in v]
        if types == "object" or "properties" in node:
            if "properties" in node:
                cls = self.record(node, _camel(name_hint))
                return cls.__name__, cls._from_json
            extra = node.get("additionalProperties")
            if isinstance(extra, dict):
                hint, conv = self.converter(extra, name_hint)
                if conv is not None:
                    return f"Dict[str, {hint}]", lambda v, c=conv: {k: c(x) for k, x in v.items()}
                return f"Dict[str, {hint}]", None
            return "Dict[str, Any]", None
        return _scalar_hint(node), None

    @staticmethod
    def optional(hint: str, conv: Optional[Convert], nullable: bool) -> Tuple[str, Optional[Convert]]:
        if not nullable:
            return hint, conv
        if conv is None:
            return f"Optional[{hint}]", None
        return f"Optional[{hint}]", lambda v, c=conv: None if v is None else c(v)

    def union(self, options: List[Dict[str, Any]], name_hint: str) -> Tuple[str, Optional[Convert]]:
        """``anyOf``/``oneOf``: null, scalars, and objects told apart by their keys."""
        nullable = any(self.resolve(o)[0].get("type") == "null" for o in options)
        rest = [o for o in options if self.resolve(o)[0].get("type") != "null"]
        if len(rest) == 1:
            hint, conv = self.converter(rest[0], name_hint)
            return self.optional(hint, conv, nullable)
        resolved = [self.resolve(o) for o in rest]
        objects = [(n, r) for n, r in resolved if "properties" in n]
        if not objects:
            hints = sorted({self.converter(o, name_hint)[0] for o in rest})
            hint = hints[0] if len(hints) == 1 else f"Union[{', '.join(hints)}]"
            return self.optional(hint, None, nullable)
        common = set.intersection(*(set(n["properties"]) for n, _ in objects))
        variants = []
        for node, ref_name in objects:
            if ref_name is not None:
                hint, conv = self.converter({"$ref": f"#/$defs/{ref_name}"}, name_hint)
                cls = self.classes[hint]
            else:
                own = sorted(set(node["properties"]) - common) or ["variant"]
                cls = self.record(node, _camel(name_hint) + "".join(_camel(k) for k in own))
            variants.append((set(node.get("required", ())), set(node["properties"]), node, cls))
        # the variant with the most required keys first: its keys say the most
        variants.sort(key=lambda v: -len(v[0]))
        others = [self.converter(o, name_hint) for o in rest if "properties" not in self.resolve(o)[0]]

        def convert(value: Any) -> Any:
            if isinstance(value, dict):
                keys = set(value)
                for required, allowed, node, cls in variants:
                    if required <= keys <= allowed or (
                        required <= keys and node.get("additionalProperties", True) is not False
                    ):
                        return cls._from_json(value)
                raise ValueError(f"{self.document}: an object with the keys {sorted(keys)} fits no variant of {name_hint}")
            for _, conv in others:
                if conv is not None:
                    return conv(value)
            return value

        hints = [v[3].__name__ for v in variants] + [h for h, _ in others]
        hint = hints[0] if len(hints) == 1 else f"Union[{', '.join(hints)}]"
        return self.optional(hint, convert, nullable)

    # -- classes -------------------------------------------------------------------------

    def record(self, node: Dict[str, Any], name: str) -> type:
        """The record class of an object of the schema (made once per node)."""
        made = self._by_node.get(id(node))
        if made is not None:
            return made
        base, n = name or "Object", 2
        while name in self.classes:
            name, n = f"{base}{n}", n + 1
        props: Dict[str, Any] = node["properties"]
        required = set(node.get("required", props))
        keys = tuple((attribute(k), k) for k in props)
        # made before its fields are converted, so that a recursive schema terminates
        cls = type(name, (Record,), {"_keys": keys, "__module__": "mdof.types", "__annotations__": {}})
        cls.__qualname__ = name
        self.classes[name] = cls
        self._by_node[id(node)] = cls
        converters: Dict[str, Optional[Convert]] = {}
        lines = []
        for attr, key in keys:
            hint, conv = self.converter(props[key], key)
            converters[key] = conv
            cls.__annotations__[attr] = hint
            text = _doc(props[key].get("description"), "")
            lines.append(f"    {attr} ({hint}){': ' + text if text else ''}")
        doc = _doc(node.get("description"), f"An object of {self.document}'s JSON.")
        cls.__doc__ = doc + "\n\nAttributes:\n" + "\n".join(lines)
        known = {k for _, k in keys}

        def from_json(klass, d: Dict[str, Any]) -> Any:
            values = {}
            for attr, key in keys:
                if key in d:
                    conv = converters[key]
                    v = d[key]
                    values[attr] = v if conv is None or v is None and key not in required else conv(v)
            made = klass(**values)
            absent = tuple(k for _, k in keys if k not in d)
            if absent:
                object.__setattr__(made, "_absent", absent)
            extra = {k: v for k, v in d.items() if k not in known}
            if extra:
                object.__setattr__(made, "_extra", extra)
            return made

        cls._from_json = classmethod(from_json)
        return cls


def _scalar_hint(node: Dict[str, Any]) -> str:
    if "const" in node:
        return type(node["const"]).__name__ if node["const"] is not None else "None"
    if "enum" in node:
        kinds = sorted({type(v).__name__ for v in node["enum"] if v is not None})
        return kinds[0] if len(kinds) == 1 else "Any"
    return {
        "string": "str",
        "number": "float",
        "integer": "int",
        "boolean": "bool",
        "null": "None",
    }.get(node.get("type", ""), "Any")


class Document:
    """A JSON document of mdof (``mdof.solution``, ``mdof.check``): its text, parsed the
    first time a key is read, each key converted to its typed value once."""

    _json: str

    def _data(self) -> Dict[str, Any]:
        data = self.__dict__.get("_parsed")
        if data is None:
            data = json.loads(self._json)
            self.__dict__["_parsed"] = data
        return data

    def _key(self, key: str, convert: Optional[Convert]) -> Any:
        cache = self.__dict__.setdefault("_typed", {})
        if key not in cache:
            data = self._data()
            if key not in data:
                raise AttributeError(f"this {type(self).__name__} has no key {key!r} in its JSON")
            value = data[key]
            cache[key] = value if convert is None or value is None else convert(value)
        return cache[key]

    def to_dict(self) -> Dict[str, Any]:
        """The JSON document as Python data (a new copy each time): equal to ``json.loads``
        of what the command line writes."""
        return json.loads(self._json)

    def to_json(self) -> str:
        """The JSON document, byte for byte what the command line writes."""
        return self._json

    def __getitem__(self, key: str) -> Any:
        """A key of the JSON document as JSON data (``solution["natural_frequencies"]``),
        a copy."""
        return copy.deepcopy(self._data()[key])

    def keys(self) -> List[str]:
        """The top-level keys of the JSON, in its order."""
        return list(self._data())


def install(cls: type, schema: Dict[str, Any], document: str) -> Types:
    """Make the classes of a schema and a typed property on ``cls`` for each of its
    top-level keys (``attr_`` where a method of ``cls`` has the key's name)."""
    types = Types(schema, document)
    taken = set(dir(cls))
    fields = []
    for key, node in schema.get("properties", {}).items():
        hint, conv = types.converter(node, key)
        attr = attribute(key)
        if attr in taken:
            attr += "_"

        def get(self, key=key, conv=conv):
            return self._key(key, conv)

        text = _doc(node.get("description"), f"The key `{key}` of the JSON.")
        get.__name__ = attr
        get.__doc__ = f"({hint}) {text}"
        setattr(cls, attr, property(get, doc=get.__doc__))
        fields.append((attr, key, hint))
    cls._fields = tuple(fields)
    return types
