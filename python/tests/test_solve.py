"""`mdof.solve` against the command line on every library problem: the JSON byte for byte,
the typed attributes (made from the schema) giving the same JSON back, and the arrays at
the values checked by NumPy and SymPy on their own."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import mdof
from mdof._schema import Record
from conftest import PROBLEMS, ROOT, rel, solved_by_cli

IDS = [p.stem for p in PROBLEMS]


@pytest.fixture(scope="module")
def solutions():
    cache = {}

    def get(path):
        if path not in cache:
            cache[path] = mdof.solve(rel(path))
        return cache[path]

    return get


def test_there_are_library_problems():
    assert len(PROBLEMS) >= 30


@pytest.mark.parametrize("path", PROBLEMS, ids=IDS)
def test_json_is_the_command_lines(path, solutions):
    sol = solutions(path)
    cli = solved_by_cli(rel(path))
    assert sol.to_json().rstrip("\n") == cli.rstrip("\n")
    assert sol.to_dict() == json.loads(cli)


def _plain(v):
    if isinstance(v, Record):
        return v.to_dict()
    if isinstance(v, list):
        return [_plain(x) for x in v]
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    return v


@pytest.mark.parametrize("path", PROBLEMS, ids=IDS)
def test_every_key_is_a_typed_attribute_giving_the_json_back(path, solutions):
    sol = solutions(path)
    data = json.loads(solved_by_cli(rel(path)))
    schema = mdof.schema("solution")
    assert set(data) <= set(schema["properties"])
    for attr, key, hint in type(sol)._fields:
        value = getattr(sol, attr)
        assert _plain(value) == data[key], key
        assert sol[key] == data[key]


def test_records_are_typed_and_read_only(solutions):
    sol = solutions(ROOT / "problems" / "three-sledges.toml")
    f = sol.natural_frequencies[-1]
    assert type(f).__name__ == "Frequency" and type(f) is mdof.types.Frequency
    assert isinstance(f.rad_per_s, float) and f.rad_per_s > 0
    assert f.exact is not None and "k" in f.exact
    assert type(f).__annotations__["rad_per_s"] == "Optional[float]"
    assert "rad_per_s (Optional[float])" in mdof.types.Frequency.__doc__
    with pytest.raises(AttributeError):
        f.rad_per_s = 1.0  # read-only
    assert type(sol).__dict__["natural_frequencies"].__doc__.startswith("(List[Frequency])")


def _values(sol):
    """The parameters' SI values, when every one has a number."""
    out = {}
    for p in sol.parameters:
        if p.numeric is None:
            return None
        out[p.name] = p.numeric
    return out


@pytest.mark.parametrize("path", PROBLEMS, ids=IDS)
def test_matrices_at_the_values_are_the_exact_ones_evaluated(path, solutions):
    sympy = pytest.importorskip("sympy")
    sol = solutions(path)
    values = {
        sympy.Symbol(p.name): sympy.nsimplify(p.numeric, rational=True)
        for p in sol.parameters
        if p.numeric is not None
    }
    for attr, key in (("M", "mass_matrix"), ("K", "stiffness_matrix"), ("C", "damping_matrix")):
        at = sol.exact(key).subs(values)
        got = getattr(sol, attr)
        if at.free_symbols:
            assert got is None, key  # an entry in a parameter without a value
            continue
        expected = np.array(at.evalf(30).tolist(), dtype=float)
        assert got.shape == (len(sol.coordinates), len(sol.coordinates))
        assert np.allclose(got, expected, rtol=1e-12, atol=1e-300), key


def test_most_library_problems_have_matrices_in_numbers(solutions):
    with_numbers = [p for p in PROBLEMS if solutions(p).K is not None]
    assert len(with_numbers) >= 30


@pytest.mark.parametrize("path", PROBLEMS, ids=IDS)
def test_modes_solve_the_eigenproblem(path, solutions):
    sol = solutions(path)
    K, M, modes = sol.K, sol.M, sol.modes
    if modes is None:
        assert _values(sol) is None and K is None
        return
    n = len(sol.coordinates)
    assert modes.shape[0] == n
    freqs = sol.frequencies
    assert freqs.shape == (len(sol.natural_frequencies),)
    lambdas = [e.value for e in sol.eigenvalues]
    for r in range(modes.shape[1]):
        phi, lam = modes[:, r], lambdas[r]
        residual = np.linalg.norm(K @ phi - lam * (M @ phi))
        scale = np.linalg.norm(K) * np.linalg.norm(phi) + abs(lam) * np.linalg.norm(M) * np.linalg.norm(phi)
        assert residual <= 1e-8 * scale, (r, residual, scale)
        if lam >= 0:
            assert math.isclose(freqs[r] ** 2, lam, rel_tol=1e-9, abs_tol=1e-9)
            assert math.isclose(sol.frequencies_hz[r] * 2 * math.pi, freqs[r], rel_tol=1e-12, abs_tol=1e-12)


def test_a_text_and_a_problem_solve_as_the_file_does(solutions):
    path = ROOT / "problems" / "three-sledges.toml"
    text = path.read_text(encoding="utf-8")
    by_text = mdof.solve(text)
    assert by_text.to_dict() == solutions(path).to_dict()
    problem = mdof.Problem.from_file(rel(path))
    assert problem.solve().to_json() == solutions(path).to_json()
    assert mdof.solve(path).to_json() == solutions(path).to_json()  # a pathlib.Path


def test_exact_values_as_sympy(solutions):
    sympy = pytest.importorskip("sympy")
    sol = solutions(ROOT / "problems" / "three-sledges.toml")
    M = sol.exact("mass_matrix")
    assert isinstance(M, sympy.MatrixBase) and M.shape == (3, 3)
    omegas = sol.exact("natural_frequencies.exact")
    assert len(omegas) == 3
    poly = sol.exact("characteristic_polynomial.expanded")
    lam = sympy.Symbol("lambda")
    K = sol.exact("stiffness_matrix")
    det = (K - lam * M).det()
    assert sympy.simplify(det - poly) == 0 or sympy.simplify(det / poly).is_number
    eqs = sol.exact("equations_of_motion")
    assert all(isinstance(e, sympy.Equality) for e in eqs)
    with pytest.raises(KeyError):
        sol.exact("no_such_key")


def test_frequency_equation_in_latex(solutions):
    sol = solutions(ROOT / "problems" / "three-sledges.toml")
    tex = sol._repr_latex_()
    assert tex.startswith("$$\\det(\\mathbf{K} - \\lambda \\mathbf{M}) = ") and tex.endswith("= 0$$")
    assert "\\lambda" in tex[30:]


@pytest.mark.parametrize("path", PROBLEMS[:6], ids=IDS[:6])
def test_the_html_key_in_a_notebook(path, solutions):
    sol = solutions(path)
    page = sol.html()
    frag = sol._repr_html_()
    assert frag.startswith('<div class="mdof">') and "<math" in frag
    assert "<script" not in frag and "<html" not in frag and "<body" not in frag
    assert "http://" not in frag.replace('xmlns="http://www.w3.org/', "")
    assert "https://" not in frag
    # every rule of the stylesheet is confined to the key
    style = frag.split("<style>\n", 1)[1].split("</style>", 1)[0]
    for line in style.splitlines():
        if "{" in line and not line.startswith("@media"):
            assert all(s.strip().startswith(".mdof") for s in line.split("{")[0].split(",")), line
    # the body of the page is all there
    body = page.split("<main>\n", 1)[1].split("</main>", 1)[0]
    assert body in frag
    assert sol._repr_markdown_() == sol.markdown()
    assert sol.markdown().startswith("# ")
