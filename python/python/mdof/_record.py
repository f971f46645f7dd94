"""The bases of the typed classes of ``_types.py``: a ``Record`` (one object of a JSON
document, a frozen dataclass) and a ``Document`` (a whole JSON document, its keys read the
first time they are asked for)."""

from __future__ import annotations

import copy
import json
from typing import Any, Callable, ClassVar, Dict, Optional, Tuple, TypeVar

T = TypeVar("T")


def _optional(value: Any, convert: Callable[[Any], T]) -> Optional[T]:
    """``convert(value)``, or None for a JSON null."""
    return None if value is None else convert(value)


def _plain(value: Any) -> Any:
    """A value of a typed class as JSON data again."""
    if isinstance(value, Record):
        return value.to_dict()
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


class Record:
    """An object of an mdof JSON document, its keys as typed attributes (``from`` is
    ``from_``); ``to_dict()`` gives the JSON object back."""

    __slots__ = ()
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = ()

    def to_dict(self) -> Dict[str, Any]:
        """The JSON object, as the command line writes it."""
        return {key: _plain(getattr(self, attr)) for attr, key in self._keys}

    def __getitem__(self, key: str) -> Any:
        """A key of the JSON object by its name in the JSON (``record["from"]``)."""
        for attr, k in self._keys:
            if k == key:
                return getattr(self, attr)
        raise KeyError(key)


class Document:
    """A JSON document of mdof (``mdof.solution/2``, ``mdof.check/1``): its text, parsed
    the first time a key is read, each key converted to its typed value once."""

    _json: str

    def _data(self) -> Dict[str, Any]:
        data = self.__dict__.get("_parsed")
        if data is None:
            data = json.loads(self._json)
            self.__dict__["_parsed"] = data
        return data

    def _key(self, key: str, convert: Optional[Callable[[Any], Any]] = None) -> Any:
        cache = self.__dict__.setdefault("_typed", {})
        if key not in cache:
            value = self._data()[key]
            cache[key] = value if convert is None else convert(value)
        return cache[key]

    def to_dict(self) -> Dict[str, Any]:
        """The JSON document as Python data (a new copy each time): equal to
        ``json.loads`` of what the command line writes."""
        return json.loads(self._json)

    def to_json(self) -> str:
        """The JSON document, byte for byte what the command line writes."""
        return self._json

    def __getitem__(self, key: str) -> Any:
        """A key of the JSON document as JSON data (``solution["natural_frequencies"]``), a
        copy."""
        return copy.deepcopy(self._data()[key])
