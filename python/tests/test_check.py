"""`mdof.check` against `mdof check --format json` on the library's answer files, a round
trip (a solution's own answers marked correct, one entry changed marked incorrect), and
the feedback shown in a notebook."""

from __future__ import annotations

import json
import re

import pytest

import mdof
from mdof._schema import Record
from conftest import ROOT, run

ANSWERS = sorted((ROOT / "problems" / "answers").glob("*.toml"))
SLEDGES = "problems/three-sledges.toml"


def _plain(v):
    if isinstance(v, Record):
        return v.to_dict()
    if isinstance(v, list):
        return [_plain(x) for x in v]
    return v


def test_there_are_answer_files():
    assert len(ANSWERS) >= 2


@pytest.mark.parametrize("path", ANSWERS, ids=[p.stem for p in ANSWERS])
def test_marking_is_the_command_lines(path):
    rel = str(path.relative_to(ROOT))
    out = run("check", rel, "--format", "json")
    assert out.returncode in (0, 1), out.stderr
    marking = mdof.check(rel)
    assert marking.to_json().rstrip("\n") == out.stdout.rstrip("\n")
    assert marking.to_dict() == json.loads(out.stdout)
    assert marking.all_correct == (out.returncode == 0)
    data = json.loads(out.stdout)
    for attr, key, _ in type(marking)._fields:
        assert _plain(getattr(marking, attr)) == data[key], key
    for part in marking.parts:
        assert type(part).__name__ == "Part"
        assert part.verdict in ("correct", "incorrect", "carried_forward", "missing", "invalid")
        for entry in part.entries:
            assert type(entry).__name__.startswith("Entr")
            assert entry.to_dict() in [e for p in data["parts"] for e in p["entries"]]
    # the same marked against the problem given, and against the problem solved
    named = re.search(r'^problem = "(.*)"', path.read_text(encoding="utf-8"), re.M)
    if named and not re.search(r"^variant =", path.read_text(encoding="utf-8"), re.M):
        problem = (path.parent / named.group(1)).resolve()
        given = run("check", rel, "--problem", str(problem.relative_to(ROOT)), "--format", "json")
        assert mdof.check(rel, problem=str(problem.relative_to(ROOT))).to_dict() == json.loads(given.stdout)
        assert mdof.check(rel, problem=mdof.solve(problem)).to_dict()["parts"] == data["parts"]


def _answers(sol, stiffness=None):
    K = stiffness or sol.stiffness_matrix
    rows = lambda m: "[" + ", ".join("[" + ", ".join(json.dumps(x) for x in r) + "]" for r in m) + "]"  # noqa: E731
    freqs = ", ".join(json.dumps(f.exact) for f in sol.natural_frequencies)
    return (
        'student = "round trip"\n[answers]\n'
        f"mass_matrix = {rows(sol.mass_matrix)}\n"
        f"stiffness_matrix = {rows(K)}\n"
        f"natural_frequencies = [{freqs}]\n"
    )


def test_a_solutions_own_answers_are_correct_and_a_changed_one_is_not():
    sol = mdof.solve(SLEDGES)
    marking = mdof.check(_answers(sol), problem=sol)
    verdicts = {p.part: p.verdict for p in marking.parts}
    assert verdicts["mass_matrix"] == verdicts["stiffness_matrix"] == "correct"
    assert verdicts["natural_frequencies"] == "correct"
    assert marking.all_correct
    assert marking.marks == sum(p.marks for p in marking.parts) > 0
    # the same text marked against the problem file and a Problem
    assert mdof.check(_answers(sol), problem=SLEDGES).to_dict() == marking.to_dict()
    assert mdof.check(_answers(sol), problem=mdof.Problem.from_file(SLEDGES)).to_dict() == marking.to_dict()

    K = [list(r) for r in sol.stiffness_matrix]
    K[0][0] = f"3*({K[0][0]})"
    wrong = mdof.check(_answers(sol, K), problem=sol)
    part = next(p for p in wrong.parts if p.part == "stiffness_matrix")
    assert part.verdict == "incorrect" and not wrong.all_correct
    assert any(getattr(e, "row", None) == 1 and getattr(e, "col", None) == 1 and e.verdict == "incorrect" for e in part.entries)
    assert wrong.marks < marking.marks


def test_the_feedback_in_a_notebook():
    marking = mdof.check(str((ROOT / "problems/answers/three-sledges-mistakes.toml").relative_to(ROOT)))
    html = marking._repr_html_()
    assert html.startswith('<div class="mdof-feedback">')
    assert '<section id="feedback">' in html and 'data-verdict="incorrect"' in html
    assert "<math" in html and "<script" not in html
    assert marking._repr_markdown_() == marking.markdown()
    assert "s02" in marking.text()


def test_answer_errors_name_the_place():
    with pytest.raises(mdof.Error) as caught:
        mdof.check('student = "x"\n[answers]\nmass_matrix = [["2*M", 0\n', problem=SLEDGES)
    e = caught.value
    assert e.file == "answers.toml" and e.line is not None and e.help
    with pytest.raises(ValueError):
        mdof.check(_answers(mdof.solve(SLEDGES)), problem=SLEDGES, tolerance=2.0)
    with pytest.raises(TypeError):
        mdof.check("answers.toml", problem=3)
