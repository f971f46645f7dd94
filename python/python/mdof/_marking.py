"""``mdof.Marking``: an answer file marked, its JSON ``mdof.check`` as typed attributes and
its feedback shown in a notebook."""

from __future__ import annotations

import json
from typing import Any

from . import _html, _mdof
from ._schema import Document, install


class Marking(Document):
    """A student's answer file marked against its problem, what ``mdof check`` computes.

    Every top-level key of the JSON ``mdof check --format json`` writes is an attribute of
    the same name, typed as the schema (``mdof schema check``) says (``marks``, ``max``,
    ``parts`` with their verdicts, entries and feedback); ``to_dict()`` is the JSON itself.
    ``all_correct`` is the command's exit status 0. In Jupyter a marking shows its feedback
    (HTML, with the expressions in MathML; Markdown).
    """

    _fields: tuple = ()

    def __init__(self, marked: Any) -> None:
        self._marked = marked
        self._json = marked.json

    def __repr__(self) -> str:
        d = self._data()
        return f"<mdof.Marking {d.get('student')!r}: {d.get('marks')} / {d.get('max')}>"

    def __dir__(self):
        return sorted(set(super().__dir__()) | {a for a, _, _ in self._fields})

    @property
    def all_correct(self) -> bool:
        """Every part given is correct (``mdof check`` exits with status 0)."""
        return self._marked.all_correct

    def text(self) -> str:
        """The marked script as text (``mdof check``)."""
        return self._marked.text()

    def markdown(self) -> str:
        """The feedback sheet in Markdown (``mdof check --format md``)."""
        return self._marked.markdown()

    def html(self, digits: int = 4) -> str:
        """The feedback as an HTML fragment (``id="feedback"``, a ``data-verdict`` per
        part, expressions in MathML), as ``mdof serve`` shows it."""
        return self._marked.html(digits)

    def _repr_html_(self) -> str:
        return _html.feedback(self.html())

    def _repr_markdown_(self) -> str:
        return self.markdown()


TYPES = install(Marking, json.loads(_mdof.schema("check")), "mdof.check")
