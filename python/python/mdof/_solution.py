"""``mdof.Solution``: a problem solved, its JSON ``mdof.solution`` as typed attributes, its
matrices, frequencies and modes as NumPy arrays, its exact values as strings or SymPy
objects, and its answer key in a notebook (HTML, Markdown, LaTeX)."""

from __future__ import annotations

import json
from typing import Any, Optional

import numpy as np

from . import _html, _mdof
from ._schema import Document, install


class Solution(Document):
    """A worked solution, what ``mdof solve`` computes.

    Every top-level key of the JSON ``mdof solve --format json`` writes is an attribute of
    the same name, typed as the schema (``mdof schema solution``) says: objects are
    read-only records of ``mdof.types``, exact values strings in the problem-file syntax, numbers
    floats, null None. ``to_dict()`` is the JSON itself, ``to_json()`` its text byte for byte.

    At the values of the parameters: ``M``, ``K``, ``C`` (NumPy arrays), ``frequencies``
    (rad/s), ``frequencies_hz`` and ``modes`` (column r the r-th mode). ``exact(key)`` gives
    the exact strings of a key as SymPy objects.

    In Jupyter a solution shows its answer key: ``_repr_html_`` (MathML and inline SVG,
    nothing external), ``_repr_markdown_`` and ``_repr_latex_`` (the frequency equation).
    """

    _fields: tuple = ()

    def __init__(self, analysed: Any) -> None:
        self._analysed = analysed
        self._json = analysed.json
        self._matrices = None

    def __repr__(self) -> str:
        n = len(self._data().get("coordinates") or ())
        return f"<mdof.Solution {self._data().get('title')!r}: {n} coordinates>"

    def __dir__(self):
        return sorted(set(super().__dir__()) | {a for a, _, _ in self._fields})

    # -- the problem --------------------------------------------------------------------

    @property
    def problem(self):
        """The problem solved, an ``mdof.Problem``."""
        from ._problem import Problem

        return Problem._of(self._analysed.problem())

    @property
    def warnings(self) -> list:
        """The input's warnings (a bare number read in SI units), each as the command line
        prints it on standard error; ``mdof.solve`` also issues them as ``InputWarning``."""
        return list(self._analysed.warnings)

    # -- numbers ------------------------------------------------------------------------

    def _matrix(self, i: int) -> Optional[np.ndarray]:
        if self._matrices is None:
            self._matrices = self._analysed.matrices()
        rows = self._matrices[i]
        return None if rows is None else np.array(rows, dtype=float).reshape(len(rows), -1)

    @property
    def M(self) -> Optional[np.ndarray]:
        """The mass matrix at the parameter values (None for a model given by Matrix Market
        files, or when an entry is in a parameter without a value)."""
        return self._matrix(0)

    @property
    def K(self) -> Optional[np.ndarray]:
        """The stiffness matrix at the parameter values (None as for ``M``)."""
        return self._matrix(1)

    @property
    def C(self) -> Optional[np.ndarray]:
        """The damping matrix at the parameter values (zeros without damping; None as for
        ``M``)."""
        return self._matrix(2)

    @property
    def frequencies(self) -> np.ndarray:
        """The natural frequencies in rad/s, lowest first (NaN where a frequency has no
        number: a parameter without a value, an unstable mode)."""
        return _floats(f.get("rad_per_s") for f in self._data()["natural_frequencies"])

    @property
    def frequencies_hz(self) -> np.ndarray:
        """The natural frequencies in Hz (NaN as for ``frequencies``)."""
        return _floats(f.get("hz") for f in self._data()["natural_frequencies"])

    @property
    def modes(self) -> Optional[np.ndarray]:
        """The mode shapes as the columns of an n x N array (column r the r-th mode, scaled
        as the JSON's ``mode_shapes.modes``); for a model given by Matrix Market files every
        computed mode at every coordinate; None when a parameter has no value."""
        sparse = self._analysed.sparse_modes()
        if sparse is not None:
            return np.array(sparse, dtype=float).reshape(len(sparse), -1)
        shapes = self._data().get("mode_shapes")
        modes = None if shapes is None else shapes.get("modes")
        if modes is None:
            return None
        return np.array(modes, dtype=float).reshape(len(modes), -1).T

    # -- exact values -------------------------------------------------------------------

    def exact(self, key: str, positive: bool = False) -> Any:
        """The exact strings at a key of the JSON as SymPy objects: ``"mass_matrix"`` (a
        ``sympy.Matrix``), ``"characteristic_polynomial.factored"`` (an expression),
        ``"natural_frequencies.exact"`` (a list, one per frequency), ``"equations_of_motion"``
        (a list of ``sympy.Eq``). A dotted key goes into objects and maps over lists; a
        list of lists is a ``Matrix`` row by row, null stays None.

        ``positive=True`` makes the parameters positive symbols, so that SymPy simplifies
        ``sqrt(k^2)`` to ``k``. Needs SymPy (``pip install sympy``)."""
        from ._sympy import Converter

        value: Any = self._data()
        for part in key.split("."):
            value = _step(value, part, key)
        names = [p["name"] for p in self._data().get("parameters") or ()]
        return Converter(names, positive=positive).value(value)

    # -- formats ------------------------------------------------------------------------

    def text(self, digits: int = 6) -> str:
        """The worked solution as plain text (``mdof solve``)."""
        return self._analysed.render("text", digits)

    def markdown(self, digits: int = 4) -> str:
        """The answer key in Markdown (``mdof solve --format md`` to standard output:
        figures are not written)."""
        return self._analysed.render("markdown", digits)

    def latex(self, digits: int = 4) -> str:
        """The answer key as a standalone LaTeX document (``mdof solve --format tex``)."""
        return self._analysed.render("latex", digits)

    def html(self, digits: int = 4) -> str:
        """The answer key as one self-contained HTML page (``mdof solve --format html``)."""
        return self._analysed.render("html", digits)

    def _repr_html_(self) -> str:
        return _html.fragment(self.html())

    def _repr_markdown_(self) -> str:
        return self.markdown()

    def _repr_latex_(self) -> Optional[str]:
        return self.frequency_equation()

    def frequency_equation(self) -> Optional[str]:
        """The frequency equation ``det(K - lambda M) = 0`` in LaTeX (``$$...$$``), factored
        where the factors are known, at the parameter values when the polynomial in the
        parameters has values too; None for a model given by files."""
        poly = self._data().get("characteristic_polynomial")
        if poly is None:
            return None
        lines = []
        for form in (poly, poly.get("at_values")):
            if form is None:
                continue
            text = form.get("factored") or form.get("expanded")
            tex = _mdof.tex(text) if text else None
            if tex:
                lines.append(tex)
        if not lines:
            return None
        eq = " = ".join([r"\det(\mathbf{K} - \lambda \mathbf{M})"] + lines + ["0"])
        return f"$${eq}$$"


def _floats(values) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def _step(value: Any, part: str, key: str) -> Any:
    if isinstance(value, list):
        return [None if v is None else _step(v, part, key) for v in value]
    if isinstance(value, dict):
        if part not in value:
            raise KeyError(f"{key!r}: no key {part!r} here (keys: {', '.join(value)})")
        return value[part]
    raise KeyError(f"{key!r}: {part!r} is below a value, not an object")


TYPES = install(Solution, json.loads(_mdof.schema("solution")), "mdof.solution")
