"""``mdof.Problem``: a problem read from a problem file or its text, or built in Python by the
library's builder (``mdof::Problem::builder``), checked as a problem file is checked."""

from __future__ import annotations

import os
from typing import Any, Iterable, List, Mapping, Optional, Sequence, Union

from . import _mdof

Value = Union[str, int, float, Any]


def _text(v: Value) -> str:
    """A value or expression as a problem file writes it: strings as they are, numbers and
    SymPy expressions by ``str`` (``**`` is read as ``^``)."""
    if isinstance(v, bool):
        raise TypeError(f"{v!r} is not a value or an expression")
    return v if isinstance(v, str) else str(v)


def _rows(m: Sequence[Sequence[Value]]) -> List[List[str]]:
    if hasattr(m, "tolist"):  # a NumPy array or a SymPy Matrix
        m = m.tolist()
    return [[_text(x) for x in row] for row in m]


class ProblemBuilder:
    """The library's builder: each method returns the builder, ``build()`` the problem.

    >>> p = (mdof.Problem.builder("Two masses")
    ...      .coordinates(["x1", "x2"])
    ...      .parameter("m", "1 kg").parameter("k", "100 N/m")
    ...      .energies("1/2*m*x1'^2 + 1/2*m*x2'^2",
    ...                "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2")
    ...      .build())
    """

    def __init__(self, title: str) -> None:
        self._b = _mdof.ProblemBuilder(title)

    def _do(self, method: str, *args: Any) -> "ProblemBuilder":
        getattr(self._b, method)(*args)
        return self

    def description(self, text: str) -> "ProblemBuilder":
        """The question, in the description's Markdown subset."""
        return self._do("description", text)

    def coordinates(self, names: Iterable[str]) -> "ProblemBuilder":
        """The generalised coordinates, in order."""
        return self._do("coordinates", [str(n) for n in names])

    def parameter(self, name: str, value: Value) -> "ProblemBuilder":
        """A parameter with its value as a problem file writes it (``"2 kg"``, ``"G*J/L"``,
        or a number in SI units)."""
        return self._do("parameter", name, _text(value))

    def parameter_described(self, name: str, value: Value, description: str) -> "ProblemBuilder":
        """A parameter with its value and what it stands for (shown in the parameter table)."""
        return self._do("parameter_described", name, _text(value), description)

    def symbol(self, name: str) -> "ProblemBuilder":
        """A parameter without a value: results stay in it."""
        return self._do("symbol", name)

    def energies(self, kinetic: Value, potential: Value) -> "ProblemBuilder":
        """The kinetic and potential energies (``x1'`` the velocity of ``x1``)."""
        return self._do("energies", _text(kinetic), _text(potential))

    def dissipation(self, d: Value) -> "ProblemBuilder":
        """Rayleigh's dissipation function (after ``energies``)."""
        return self._do("dissipation", _text(d))

    def force(self, coordinate: str, force: Value) -> "ProblemBuilder":
        """The generalised force on a coordinate."""
        return self._do("force", coordinate, _text(force))

    def mass_matrix(self, rows: Sequence[Sequence[Value]]) -> "ProblemBuilder":
        """The mass matrix, row by row (strings, numbers, SymPy expressions, a NumPy array)."""
        return self._do("mass_matrix", _rows(rows))

    def stiffness_matrix(self, rows: Sequence[Sequence[Value]]) -> "ProblemBuilder":
        """The stiffness matrix, row by row."""
        return self._do("stiffness_matrix", _rows(rows))

    def damping_matrix(self, rows: Sequence[Sequence[Value]]) -> "ProblemBuilder":
        """The damping matrix, row by row."""
        return self._do("damping_matrix", _rows(rows))

    def mass(self, at: str, mass: Value) -> "ProblemBuilder":
        """A mass at a coordinate (or a point) of an element network."""
        return self._do("mass", at, _text(mass))

    def inertia(self, at: str, inertia: Value) -> "ProblemBuilder":
        """A moment of inertia at an angle of an element network."""
        return self._do("inertia", at, _text(inertia))

    def spring(self, start: str, end: str, k: Value) -> "ProblemBuilder":
        """A spring of stiffness ``k`` between two ends (a coordinate, ``"ground"``, a point)."""
        return self._do("spring", start, end, _text(k))

    def damper(self, start: str, end: str, c: Value) -> "ProblemBuilder":
        """A viscous damper of rate ``c`` between two ends."""
        return self._do("damper", start, end, _text(c))

    def element_force(self, at: str, force: Value) -> "ProblemBuilder":
        """A force on an element network at a coordinate or a point."""
        return self._do("element_force", at, _text(force))

    def beam(
        self,
        support: str,
        length: Value,
        ei: Value,
        masses: Iterable[Any] = (),
        distributed: Any = None,
    ) -> "ProblemBuilder":
        """A beam with lumped masses: ``support`` (``"cantilever"``, ``"simply-supported"``,
        ``"clamped-clamped"``), its span and EI, point masses ``(at, mass)`` and, if given,
        its own mass lumped at stations, ``(mass, stations)``."""
        point = [(_text(at), _text(m)) for at, m in masses]
        own = None if distributed is None else (_text(distributed[0]), int(distributed[1]))
        return self._do("beam", support, _text(length), _text(ei), point, own)

    def initial_displacement(self, coordinate: str, value: Value) -> "ProblemBuilder":
        """An initial displacement x(0) of a coordinate (``"10 mm"``)."""
        return self._do("initial_displacement", coordinate, _text(value))

    def initial_velocity(self, coordinate: str, value: Value) -> "ProblemBuilder":
        """An initial velocity x'(0) of a coordinate (``"0.1 m/s"``)."""
        return self._do("initial_velocity", coordinate, _text(value))

    def response(self, inputs: Iterable[str], outputs: Iterable[str] = ()) -> "ProblemBuilder":
        """The forced response: its inputs and the outputs asked (none: every coordinate)."""
        return self._do("response", [str(i) for i in inputs], [str(o) for o in outputs])

    def dunkerley(self) -> "ProblemBuilder":
        """Dunkerley's estimate of the lowest natural frequency."""
        return self._do("dunkerley")

    def rayleigh(self) -> "ProblemBuilder":
        """Rayleigh's quotient from the static deflection."""
        return self._do("rayleigh")

    def whirling(self) -> "ProblemBuilder":
        """The whirling speed of a shaft with point loads."""
        return self._do("whirling")

    def build(self) -> "Problem":
        """The problem, checked as a problem file is (``mdof.Error`` naming the builder call
        and the key at fault; its file is ``built problem``)."""
        return Problem._of(self._b.build())


class Problem:
    """A problem, validated: every symbol resolved, every unit and dimension checked.

    ``mdof.Problem(title, coordinates=..., parameters=..., kinetic=..., potential=...)``
    builds one in Python (or ``mdof.Problem.builder(title)...build()``, step by step);
    ``Problem.from_file(path)`` and ``Problem.from_toml(text)`` read one. ``parameters`` maps
    names to values (``"2 kg"``, ``"G*J/L"``, a number in SI units) or to None for a symbol
    without a value; ``forces`` maps coordinates to generalised forces; a system is given by
    its energies (``kinetic``, ``potential``, ``dissipation``) or its matrices
    (``mass_matrix``, ``stiffness_matrix``, ``damping_matrix``).
    """

    def __init__(
        self,
        title: str,
        *,
        coordinates: Iterable[str],
        parameters: Optional[Mapping[str, Optional[Value]]] = None,
        description: Optional[str] = None,
        kinetic: Optional[Value] = None,
        potential: Optional[Value] = None,
        dissipation: Optional[Value] = None,
        forces: Optional[Mapping[str, Value]] = None,
        mass_matrix: Optional[Sequence[Sequence[Value]]] = None,
        stiffness_matrix: Optional[Sequence[Sequence[Value]]] = None,
        damping_matrix: Optional[Sequence[Sequence[Value]]] = None,
    ) -> None:
        b = ProblemBuilder(title)
        if description is not None:
            b.description(description)
        b.coordinates(coordinates)
        for name, value in (parameters or {}).items():
            if value is None:
                b.symbol(name)
            else:
                b.parameter(name, value)
        if kinetic is not None or potential is not None:
            b.energies(kinetic if kinetic is not None else "0", potential if potential is not None else "0")
        if dissipation is not None:
            b.dissipation(dissipation)
        for coordinate, force in (forces or {}).items():
            b.force(coordinate, force)
        for method, rows in (
            ("mass_matrix", mass_matrix),
            ("stiffness_matrix", stiffness_matrix),
            ("damping_matrix", damping_matrix),
        ):
            if rows is not None:
                getattr(b, method)(rows)
        self._p = b._b.build()

    @classmethod
    def _of(cls, parsed: Any) -> "Problem":
        p = cls.__new__(cls)
        p._p = parsed
        return p

    @staticmethod
    def builder(title: str) -> ProblemBuilder:
        """The library's builder, step by step (``.coordinates(...).parameter(...)...build()``)."""
        return ProblemBuilder(title)

    @classmethod
    def from_file(cls, path: Union[str, os.PathLike]) -> "Problem":
        """Read and validate a problem file."""
        return cls._of(_mdof.parse_path(os.fspath(path)))

    @classmethod
    def from_toml(cls, text: str) -> "Problem":
        """Validate a problem file's text (named ``problem.toml`` in errors)."""
        return cls._of(_mdof.parse_text(text))

    @property
    def title(self) -> str:
        """The problem's title."""
        return self._p.title

    @property
    def coordinates(self) -> List[str]:
        """The generalised coordinates, in order."""
        return list(self._p.coordinates)

    @property
    def parameters(self) -> List[str]:
        """The parameters' names."""
        return list(self._p.parameters)

    @property
    def toml(self) -> str:
        """The problem file's text (for a built problem, the problem file it amounts to)."""
        return self._p.toml

    @property
    def path(self) -> str:
        """Where the problem was read from (``problem.toml`` for a text, ``built problem``
        for a built one)."""
        return self._p.path

    def solve(self):
        """The worked solution (``mdof.solve(problem)``)."""
        from . import solve

        return solve(self)

    def __repr__(self) -> str:
        return f"<mdof.Problem {self.title!r}: {', '.join(self.coordinates)}>"
