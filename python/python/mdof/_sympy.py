"""Exact values of mdof's JSON (strings in the problem-file syntax) as SymPy objects.

The syntax is numbers (``3``, ``-5/2``, ``0.25``), names, ``+ - * / ^``, parentheses,
``sqrt sin cos exp``, ``pi``, ``j`` (the imaginary unit of a receptance), primes for time
derivatives (``x1''``) and one ``=`` in an equation. Each name becomes a ``sympy.Symbol`` of
that name (``x1'`` too), numbers stay exact (``0.25`` is ``1/4``), and nothing is evaluated
but SymPy's own arithmetic: the text is tokenised and rebuilt, never handed to ``eval``
as it is.
"""

from __future__ import annotations

import re
from typing import Any, Callable, Dict, Optional

_TOKEN = re.compile(
    r"\s*(?:(?P<name>[A-Za-z_][A-Za-z0-9_]*'*)"
    r"|(?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)"
    r"|(?P<op>\*\*|[-+*/^(),=]))"
)

_FUNCTIONS = ("sqrt", "sin", "cos", "tan", "exp")


def _sympy():
    try:
        import sympy
    except ImportError as e:  # pragma: no cover - exercised without SymPy
        raise ImportError(
            "exact values as SymPy objects need SymPy: pip install sympy "
            "(the strings themselves are in to_dict() and the typed attributes)"
        ) from e
    return sympy


class Converter:
    """Converts the strings of one solution, its parameters' symbols shared by all of them.

    ``positive=True`` makes the parameters positive symbols (masses, stiffnesses, lengths),
    so that SymPy simplifies ``sqrt(k^2)`` to ``k``; the coordinates, ``lambda``, ``omega``
    and ``t`` stay plain symbols.
    """

    def __init__(self, parameters, positive: bool = False) -> None:
        self.sympy = _sympy()
        self.parameters = set(parameters)
        self.positive = positive
        self.symbols: Dict[str, Any] = {}

    def symbol(self, name: str):
        s = self.symbols.get(name)
        if s is None:
            if self.positive and name in self.parameters:
                s = self.sympy.Symbol(name, positive=True)
            else:
                s = self.sympy.Symbol(name)
            self.symbols[name] = s
        return s

    def __call__(self, text: str):
        """An expression, or an equation (``sympy.Eq``) for a text with ``=``."""
        sp = self.sympy
        pieces = []
        local: Dict[str, Any] = {}
        at = 0
        text = text.strip()
        while at < len(text):
            m = _TOKEN.match(text, at)
            if m is None or m.end() == at:
                raise ValueError(f"not in the problem-file syntax: {text!r} (at {text[at:at + 10]!r})")
            at = m.end()
            if m.group("name"):
                name = m.group("name")
                if name in _FUNCTIONS:
                    value: Any = getattr(sp, name)
                elif name == "pi":
                    value = sp.pi
                elif name == "j":
                    value = sp.I
                else:
                    value = self.symbol(name)
                slot = f"_mdof{len(local)}"
                local[slot] = value
                pieces.append(slot)
            elif m.group("number"):
                slot = f"_mdof{len(local)}"
                local[slot] = sp.Rational(m.group("number"))
                pieces.append(slot)
            else:
                op = m.group("op")
                pieces.append("**" if op == "^" else op)
        source = " ".join(pieces)
        parts = source.split(" = ")
        if source.count("=") > 1 or (source.count("=") == 1 and len(parts) != 2):
            raise ValueError(f"an equation has one '=': {text!r}")
        build: Callable[[str], Any] = lambda s: sp.sympify(s, locals=local, rational=True)  # noqa: E731
        if len(parts) == 2:
            return sp.Eq(build(parts[0]), build(parts[1]))
        return build(source)

    def value(self, v: Any) -> Optional[Any]:
        """A JSON value of exact strings: a string, a list of them (a list), or a list of
        lists (a ``sympy.Matrix``); None stays None."""
        if v is None:
            return None
        if isinstance(v, str):
            return self(v)
        if isinstance(v, list):
            if v and all(isinstance(r, list) for r in v):
                return self.sympy.Matrix([[self.value(x) for x in r] for r in v])
            return [self.value(x) for x in v]
        raise TypeError(f"not an exact value: {v!r}")
