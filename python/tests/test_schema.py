"""The typed classes follow the schema they are made from: a key the JSON gains is an
attribute, variants of a `oneOf` are told apart by their keys, optional and extra keys
survive `to_dict()`; and the schemas the extension carries are those `mdof schema` prints."""

from __future__ import annotations

import copy
import json

import pytest

import mdof
from mdof._schema import Document, Record, install
from conftest import run


@pytest.mark.parametrize("document", ["solution", "check"])
def test_the_extension_carries_the_command_lines_schemas(document):
    out = run("schema", document)
    assert out.returncode == 0, out.stderr
    assert mdof.schema(document) == json.loads(out.stdout)


def _fresh(schema):
    class Doc(Document):
        _fields: tuple = ()

        def __init__(self, data):
            self._json = json.dumps(data)

    types = install(Doc, schema, "test")
    return Doc, types


def test_a_key_added_to_the_schema_is_an_attribute():
    schema = copy.deepcopy(mdof.schema("solution"))
    schema["properties"]["margin"] = {"description": "A new key.", "anyOf": [{"$ref": "#/$defs/Margin"}, {"type": "null"}]}
    schema["$defs"]["Margin"] = {
        "type": "object",
        "properties": {"from": {"type": "number"}, "note": {"type": ["string", "null"]}},
        "required": ["from"],
        "additionalProperties": False,
    }
    schema["$defs"]["FrequencyJson"]["properties"]["period"] = {"type": ["number", "null"], "description": "1/hz."}
    Doc, types = _fresh(schema)
    doc = Doc({"title": "t", "margin": {"from": 2.5}, "natural_frequencies": [{"hz": 2.0, "period": 0.5}]})
    assert doc.margin.from_ == 2.5 and doc.margin.note is None
    assert doc.margin.to_dict() == {"from": 2.5}  # an optional key left out stays out
    assert doc.natural_frequencies[0].period == 0.5
    assert "period (Optional[float]): 1/hz." in types.classes["Frequency"].__doc__
    assert type(doc).margin.__doc__ == "(Optional[Margin]) A new key."
    with pytest.raises(AttributeError):
        doc.sparse  # in the schema, not in this JSON


def test_variants_of_a_one_of_and_extra_keys():
    schema = {
        "type": "object",
        "properties": {
            "items": {
                "type": "array",
                "items": {
                    "oneOf": [
                        {"type": "object", "properties": {"row": {"type": "integer"}, "v": {"type": "string"}}, "required": ["row", "v"], "additionalProperties": False},
                        {"type": "object", "properties": {"mode": {"type": "integer"}, "v": {"type": "string"}}, "required": ["mode", "v"], "additionalProperties": False},
                        {"type": "string"},
                    ]
                },
            },
            "open": {"type": "object", "properties": {"a": {"type": "integer"}}, "required": ["a"]},
        },
    }
    Doc, types = _fresh(schema)
    data = {"items": [{"row": 1, "v": "x"}, {"mode": 2, "v": "y"}, "z"], "open": {"a": 1, "b": [2]}}
    doc = Doc(data)
    a, b, c = doc.items
    assert type(a).__name__ == "ItemRow" and a.row == 1
    assert type(b).__name__ == "ItemMode" and b.mode == 2
    assert c == "z"
    assert doc.open.a == 1 and doc.open["b"] == [2] and doc.open.to_dict() == {"a": 1, "b": [2]}
    assert [x.to_dict() if isinstance(x, Record) else x for x in doc.items] == data["items"]
    with pytest.raises(ValueError):
        Doc({"items": [{"neither": 1}]}).items
