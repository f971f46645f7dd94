"""mdof: vibration of multi-degree-of-freedom systems, exact and numeric, with worked
solutions and a checker of students' answers, from Python and Jupyter.

    >>> import mdof
    >>> sol = mdof.solve("problems/two-storey-shear-frame.toml")
    >>> sol.K                      # NumPy, at the parameter values
    >>> sol.natural_frequencies    # the JSON mdof.solution as typed records
    >>> sol.exact("mass_matrix")   # SymPy (with SymPy installed)
    >>> sol                        # in Jupyter: the answer key (MathML, inline SVG)
    >>> mdof.check("answers.toml").to_dict()   # == mdof check --format json

Errors in the input are ``mdof.Error`` with ``file``, ``line``, ``column``, ``key`` and
``help``, as the command line reports them with exit status 2.
"""

from __future__ import annotations

import json
import os
import sys
import warnings
from types import ModuleType
from typing import Any, Dict, Optional, Union

from . import _mdof
from ._errors import Error, InputWarning
from ._marking import TYPES as _CHECK_TYPES
from ._marking import Marking
from ._problem import Problem, ProblemBuilder
from ._solution import TYPES as _SOLUTION_TYPES
from ._solution import Solution

__version__: str = _mdof.__version__
__all__ = [
    "solve",
    "check",
    "schema",
    "Problem",
    "ProblemBuilder",
    "Solution",
    "Marking",
    "Error",
    "InputWarning",
    "types",
]

#: The typed classes of the JSON documents, made from their schemas at import
#: (``mdof.types.Frequency``, ``mdof.types.Part``, ...).
types = ModuleType("mdof.types", "The typed classes of mdof's JSON documents, made from their schemas.")
for _name, _cls in _SOLUTION_TYPES.classes.items():
    setattr(types, _name, _cls)
for _name, _cls in _CHECK_TYPES.classes.items():
    if hasattr(types, _name):
        _cls.__name__ = _cls.__qualname__ = _name = "Check" + _name
    setattr(types, _name, _cls)
sys.modules.setdefault("mdof.types", types)

Source = Union[str, "os.PathLike[str]", Problem]


def _is_text(source: Any) -> bool:
    """A string with a line break is the text of a file; any other string is a path."""
    return isinstance(source, str) and "\n" in source


def solve(source: Source) -> Solution:
    """Solve a problem: a problem file's path, its TOML text (a string with a line break,
    named ``problem.toml`` in errors), or an ``mdof.Problem``.

    The work is done with the GIL released. Raises ``mdof.Error`` on bad input; the
    input's warnings are issued as ``mdof.InputWarning``."""
    if isinstance(source, Problem):
        analysed = _mdof.solve_problem(source._p)
    elif _is_text(source):
        analysed = _mdof.solve_text(source)
    elif isinstance(source, (str, os.PathLike)):
        analysed = _mdof.solve_path(os.fspath(source))
    else:
        raise TypeError(f"mdof.solve takes a path, a problem file's text or an mdof.Problem, not {type(source).__name__}")
    for w in analysed.warnings:
        warnings.warn(InputWarning(w), stacklevel=2)
    return Solution(analysed)


def check(
    answers: Union[str, "os.PathLike[str]"],
    problem: Union[None, str, "os.PathLike[str]", Problem, Solution] = None,
    tolerance: Optional[float] = None,
) -> Marking:
    """Mark an answer file (its path, or its TOML text: a string with a line break, named
    ``answers.toml`` in errors) against a problem, as ``mdof check`` does.

    ``problem`` is None (the answer file's own ``problem``, relative to the answer file, or
    the current folder for a text), a problem file or a folder of variants, an
    ``mdof.Problem``, or an ``mdof.Solution`` (its analysis reused). ``tolerance`` is the
    relative tolerance of numeric answers (None: the problem's ``[marking]``)."""
    if isinstance(problem, Solution):
        against: Any = problem._analysed
    elif isinstance(problem, Problem):
        against = problem._p
    elif problem is None:
        against = None
    elif isinstance(problem, (str, os.PathLike)):
        against = os.fspath(problem)
    else:
        raise TypeError(f"problem must be a path, an mdof.Problem or an mdof.Solution, not {type(problem).__name__}")
    if _is_text(answers):
        return Marking(_mdof.check(answers, False, against, tolerance))
    if isinstance(answers, (str, os.PathLike)):
        return Marking(_mdof.check(os.fspath(answers), True, against, tolerance))
    raise TypeError(f"answers must be a path or an answer file's text, not {type(answers).__name__}")


def schema(document: str = "solution") -> Dict[str, Any]:
    """The JSON Schema of ``solution`` (``mdof.solution``) or ``check`` (``mdof.check``),
    as ``mdof schema`` prints it: the schema the typed attributes are made from."""
    return json.loads(_mdof.schema(document))
