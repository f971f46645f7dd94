#!/usr/bin/env python3
"""Writes python/mdof/_types.py, the typed classes of mdof's JSON documents, from their JSON
Schemas (schema/solution.schema.json, schema/check.schema.json at the workspace's root).

Every object of a schema becomes a frozen dataclass whose fields are its keys (``from``
becomes ``from_``), typed as the schema says, with the schema's descriptions as docs; the
top level of each document becomes the properties of a mixin (``SolutionFields``,
``MarkingFields``) that ``mdof.Solution`` and ``mdof.Marking`` inherit, each key read from
the JSON the first time it is asked for.

    python3 python/tools/generate_types.py          # rewrite the file
    python3 python/tools/generate_types.py --check  # exit 1 when the file is stale

The tests run ``--check``: regenerate after a change of the schemas (``mdof schema``).
"""

from __future__ import annotations

import json
import keyword
import sys
import textwrap
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
OUT = HERE.parent / "python" / "mdof" / "_types.py"
SCHEMAS = [
    ("solution", ROOT / "schema" / "solution.schema.json", "SolutionFields"),
    ("check", ROOT / "schema" / "check.schema.json", "MarkingFields"),
]
# names of the objects a schema writes inline (the check schema's parts and entries)
INLINE_NAMES = {
    ("check", "parts[]"): "Part",
}
# the variants of an entry of a marked part, by the key that tells them apart
ENTRY_NAMES = {"row": "MatrixEntry", "step": "StepEntry", "equation": "EquationEntry", "mode": "ModeEntry"}


def attribute(key: str) -> str:
    """A JSON key as a Python attribute."""
    return key + "_" if keyword.iskeyword(key) else key


def class_name(def_name: str) -> str:
    """A schema definition's name as a class name: `FrequencyJson` is `Frequency`."""
    name = def_name[: -len("Json")] if def_name.endswith("Json") else def_name
    return name


def literal(keys) -> str:
    """A set of keys as a Python literal, sorted."""
    return "{" + ", ".join(repr(k) for k in sorted(keys)) + "}"


def doc_text(text: str, indent: str, hanging: str = "") -> str:
    """Text wrapped at 92 columns, its lines after the first indented by `hanging` more."""
    lines = textwrap.wrap(
        " ".join(text.split()),
        92,
        initial_indent=indent,
        subsequent_indent=indent + hanging,
    )
    return "\n".join(lines) or indent


class Generator:
    def __init__(self) -> None:
        self.classes: list[str] = []
        self.done: set[str] = set()
        self.defs: dict[str, dict] = {}
        self.schema = ""

    # -- types and converters -------------------------------------------------------------

    def kind(self, node: dict, path: str) -> tuple[str, str | None]:
        """The type hint of a value and the template of the expression converting its JSON
        value (`{0}` the value; None when the JSON value is kept as it is), at the dotted
        path `path` of the document (`[]` an item of a list)."""
        if "$ref" in node:
            ref = node["$ref"].rsplit("/", 1)[1]
            target = self.defs[ref]
            if "properties" not in target:
                return self.kind(target, path)
            name = class_name(ref)
            self.object_class(name, target, path)
            return name, name + "._from_json({0})"
        if "anyOf" in node:
            options = [o for o in node["anyOf"] if o.get("type") != "null"]
            nullable = len(options) < len(node["anyOf"])
            if len(options) != 1:
                raise SystemExit(f"anyOf with {len(options)} options at {path}")
            hint, conv = self.kind(options[0], path)
            return self.nullable(hint, conv, nullable)
        if "oneOf" in node:
            if all("const" in o for o in node["oneOf"]):
                return "str", None
            return self.entries(node["oneOf"], path)
        if "enum" in node or "const" in node:
            return "str", None
        types = node.get("type")
        if isinstance(types, list):
            nullable = "null" in types
            rest = [t for t in types if t != "null"]
            if len(rest) != 1:
                raise SystemExit(f"types {types} at {path}")
            hint, conv = self.kind({**node, "type": rest[0]}, path)
            return self.nullable(hint, conv, nullable)
        if types == "array":
            items = node.get("items")
            if items is None:
                return "List[Any]", None
            if isinstance(items, list):
                return "List[Any]", None
            hint, conv = self.kind(items, path + "[]")
            if conv is None:
                return f"List[{hint}]", None
            inner = conv.replace("{0}", "x")
            return f"List[{hint}]", "[" + inner + " for x in {0}]"
        if types == "object":
            if "properties" not in node:
                return "Dict[str, Any]", None
            name = INLINE_NAMES.get((self.schema, path))
            if name is None:
                raise SystemExit(f"an inline object without a name at {path}")
            self.object_class(name, node, path)
            return name, name + "._from_json({0})"
        return {
            "string": "str",
            "number": "float",
            "integer": "int",
            "boolean": "bool",
            "null": "None",
        }[types], None

    @staticmethod
    def nullable(hint: str, conv: str | None, nullable: bool) -> tuple[str, str | None]:
        if not nullable:
            return hint, conv
        if conv is None:
            return f"Optional[{hint}]", None
        return f"Optional[{hint}]", "_optional({0}, lambda v: " + conv.replace("{0}", "v") + ")"

    def entries(self, variants: list[dict], path: str) -> tuple[str, str | None]:
        """The variants of a marked part's entry: one class each, told apart by their keys."""
        names = []
        for v in variants:
            keys = set(v["properties"])
            name = next(ENTRY_NAMES[k] for k in ("row", "step", "equation", "mode") if k in keys)
            self.object_class(name, v, path)
            names.append(name)
        if "_entry" not in self.done:
            self.done.add("_entry")
            # the variant with the most required keys first: a step has an equation too
            ordered = sorted(zip(variants, names), key=lambda p: -len(p[0]["required"]))
            body = "\n".join(
                f"    if keys <= {literal(v['properties'])} and keys >= {literal(v['required'])}:\n"
                f"        return {n}._from_json(d)"
                for v, n in ordered
            )
            self.classes.append(
                "def _entry(d: Dict[str, Any]) -> Entry:\n"
                '    """An entry of a marked part, as the variant its keys say."""\n'
                "    keys = set(d)\n"
                f"{body}\n"
                '    raise ValueError(f"an entry with the keys {sorted(keys)}")\n'
            )
            self.classes.append(f"Entry = Union[{', '.join(names)}]\n")
        return "Entry", "_entry({0})"

    # -- classes ----------------------------------------------------------------------------

    def object_class(self, name: str, node: dict, path: str) -> None:
        if name in self.done:
            return
        self.done.add(name)
        fields = []
        for key, prop in sorted(node["properties"].items()):
            hint, conv = self.kind(prop, f"{path}.{key}")
            fields.append((key, hint, conv, prop.get("description", "")))
        lines = ["@dataclass(frozen=True)", f"class {name}(Record):"]
        doc = node.get("description") or f"An item of `{path}` in the JSON." if path.endswith("[]") else node.get("description") or f"The value of `{path}` in the JSON."
        lines.append('    """' + doc_text(doc, "    ").lstrip())
        lines.append("")
        lines.append("    Attributes:")
        for key, hint, _, d in fields:
            text = f"{attribute(key)} ({hint}): {d}" if d else f"{attribute(key)} ({hint})"
            lines.append(doc_text(text, "        ", "    "))
        lines.append('    """')
        lines.append("")
        for key, hint, _, _ in fields:
            lines.append(f"    {attribute(key)}: {hint}")
        keys = ", ".join(f"({attribute(k)!r}, {k!r})" for k, _, _, _ in fields)
        lines.append(f"    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = ({keys},)")
        lines.append("")
        lines.append("    @classmethod")
        lines.append(f"    def _from_json(cls, d: Dict[str, Any]) -> {name}:")
        lines.append("        return cls(")
        for key, _, conv, _ in fields:
            value = f"d[{key!r}]"
            expr = value if conv is None else conv.replace("{0}", value)
            lines.append(f"            {attribute(key)}={expr},")
        lines.append("        )")
        self.classes.append("\n".join(lines) + "\n")

    def fields_mixin(self, name: str, schema: dict) -> str:
        lines = [f"class {name}(Document):"]
        lines.append('    """' + doc_text(schema.get("description", "The document's keys."), "    ").lstrip())
        lines.append("")
        lines.append("    Every key of the JSON is a property of the same name, typed and documented")
        lines.append("    from the JSON Schema; ``to_dict()`` gives the JSON itself.")
        lines.append('    """')
        for key, prop in sorted(schema["properties"].items()):
            hint, conv = self.kind(prop, key)
            lines.append("")
            lines.append("    @property")
            lines.append(f"    def {attribute(key)}(self) -> {hint}:")
            d = prop.get("description") or f"The key `{key}` of the JSON."
            lines.append('        """' + doc_text(d, "        ").lstrip() + '"""')
            if conv is None:
                lines.append(f"        return self._key({key!r})")
            else:
                lines.append(f"        return self._key({key!r}, lambda v: {conv.replace('{0}', 'v')})")
        return "\n".join(lines) + "\n"


HEADER = '''"""The typed classes of mdof's JSON documents (``mdof.solution/2`` and ``mdof.check/1``).

Written by ``python/tools/generate_types.py`` from ``schema/*.schema.json``: do not edit.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar, Dict, List, Optional, Tuple, Union

from ._record import Document, Record, _optional
'''


def generate() -> str:
    parts = [HEADER]
    mixins = []
    for schema_name, path, mixin in SCHEMAS:
        schema = json.loads(path.read_text(encoding="utf-8"))
        g = Generator()
        g.schema = schema_name
        g.defs = schema.get("$defs", {})
        mixin_text = g.fields_mixin(mixin, schema)
        parts.extend(g.classes)
        mixins.append(mixin_text)
    parts.extend(mixins)
    return "\n\n".join(p.rstrip("\n") + "\n" for p in parts)


def main() -> int:
    text = generate()
    if "--check" in sys.argv[1:]:
        current = OUT.read_text(encoding="utf-8") if OUT.exists() else ""
        if current != text:
            print(f"{OUT} is stale: run python3 python/tools/generate_types.py", file=sys.stderr)
            return 1
        return 0
    OUT.write_text(text, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
