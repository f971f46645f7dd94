"""Bad input is `mdof.Error`, saying what the command line says: every error case of
`tests/errors/` that `mdof solve` refuses gives the same screen, and the attributes
`file`, `line`, `column`, `key` and `help` are the place it points at."""

from __future__ import annotations

import pickle
import re

import pytest

import mdof
from conftest import ROOT

CASES = sorted(
    p for p in (ROOT / "tests" / "errors").glob("*.toml") if not p.with_suffix(".args").exists()
)
ARROW = re.compile(r"^  --> (.*?)(?::(\d+):(\d+))?(?: \(key `(.*)`\))?$", re.M)


def test_there_are_cases():
    assert len(CASES) >= 60


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_each_case_is_the_command_lines_refusal(path):
    expected = path.with_suffix(".stderr").read_text(encoding="utf-8")
    with pytest.raises(mdof.Error) as caught:
        mdof.solve(str(path.relative_to(ROOT)))
    e = caught.value
    assert str(e) + "\n" == expected
    if e.message.isprintable():  # the screen shows control characters as symbols
        assert expected.startswith(f"error: {e.message[:60]}")
    if e.help is not None:
        assert f"= help: {e.help}" in expected
    arrow = ARROW.search(expected)
    if arrow is None:
        assert e.file is None and e.line is None
        return
    assert e.file == arrow.group(1)
    if arrow.group(2):
        assert (e.line, e.column) == (int(arrow.group(2)), int(arrow.group(3)))
    if arrow.group(4):
        assert e.key == arrow.group(4)


def test_a_text_is_named_problem_toml():
    text = 'title = "t"\ncoordinates = ["x1"]\n[parameters]\nm = "2 kg"\n[energies]\nkinetic = "1/2*m*x1\'^2"\npotential = "1/2*k*x1^2 +"\n'
    with pytest.raises(mdof.Error) as caught:
        mdof.solve(text)
    e = caught.value
    assert (e.file, e.line, e.key) == ("problem.toml", 7, "energies.potential")
    assert e.column is not None and e.column > 13
    assert e.help
    assert repr(e).startswith("mdof.Error(")
    again = pickle.loads(pickle.dumps(e))
    assert (again.file, again.line, again.column, again.key, str(again)) == (e.file, e.line, e.column, e.key, str(e))


def test_a_missing_file():
    with pytest.raises(mdof.Error) as caught:
        mdof.solve("no/such/problem.toml")
    assert "no/such/problem.toml" in str(caught.value)
    assert caught.value.help


def test_a_built_problem_names_its_key():
    with pytest.raises(mdof.Error) as caught:
        mdof.Problem(
            "Bad",
            coordinates=["x1"],
            parameters={"m": "2 kg", "k": "100 N/m"},
            kinetic="1/2*m*x1'^2",
            potential="1/2*k*x1^2 + q",
        )
    e = caught.value
    assert e.file == "built problem"
    assert e.key == "energies.potential"
    assert e.line is not None and e.help


def test_an_error_is_an_exception_with_its_attributes():
    assert issubclass(mdof.Error, Exception)
    with pytest.raises(TypeError):
        mdof.solve(42)
