"""`mdof.Problem` built in Python (the library's builder) solves as the same problem file
does; matrices from NumPy and SymPy; a built problem's file text."""

from __future__ import annotations

import numpy as np
import pytest

import mdof

KINETIC = "1/2*m*x1'^2 + 1/2*m*x2'^2"
POTENTIAL = "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2 + 1/2*k*x2^2"
TEXT = f'''title = "Two masses"
coordinates = ["x1", "x2"]
[parameters]
m = "1 kg"
k = "100 N/m"
[energies]
kinetic = "{KINETIC}"
potential = "{POTENTIAL}"
'''


def test_built_by_keywords_and_by_steps_as_the_file():
    by_file = mdof.solve(TEXT)
    built = mdof.Problem(
        "Two masses",
        coordinates=["x1", "x2"],
        parameters={"m": "1 kg", "k": "100 N/m"},
        kinetic=KINETIC,
        potential=POTENTIAL,
    )
    assert built.title == "Two masses" and built.coordinates == ["x1", "x2"]
    assert set(built.parameters) == {"m", "k"}
    assert built.path == "built problem"
    assert "coordinates" in built.toml
    stepped = (
        mdof.Problem.builder("Two masses")
        .coordinates(["x1", "x2"])
        .parameter("m", "1 kg")
        .parameter("k", "100 N/m")
        .energies(KINETIC, POTENTIAL)
        .build()
    )
    for p in (built, stepped):
        sol = mdof.solve(p)
        assert sol.to_dict() == by_file.to_dict()
    sol = built.solve()
    assert np.allclose(sol.frequencies, [10.0, np.sqrt(300.0)])
    assert np.allclose(sol.M, np.eye(2)) and np.allclose(sol.K, [[200, -100], [-100, 200]])


def test_a_symbol_without_a_value_and_matrices_from_python_objects():
    sympy = pytest.importorskip("sympy")
    m, k = sympy.symbols("m k")
    p = mdof.Problem(
        "Given matrices",
        coordinates=["x1", "x2"],
        parameters={"m": None, "k": None},
        mass_matrix=sympy.Matrix([[2 * m, 0], [0, m]]),
        stiffness_matrix=[[3 * k, -k], ["-k", k]],
    )
    sol = p.solve()
    assert sol.M is None and sol.modes is None
    assert np.isnan(sol.frequencies).all()
    omegas = sol.exact("natural_frequencies.exact", positive=True)
    mp, kp = sympy.Symbol("m", positive=True), sympy.Symbol("k", positive=True)
    lam = sympy.Symbol("lambda")
    roots = sympy.solve(sympy.Matrix([[3 * kp - 2 * mp * lam, -kp], [-kp, kp - mp * lam]]).det(), lam)
    assert sorted(sympy.simplify(w**2 - r) == 0 for w in omegas for r in roots).count(True) == 2

    numbers = mdof.Problem(
        "Numbers",
        coordinates=["x1", "x2"],
        mass_matrix=np.diag([2.0, 1.0]),
        stiffness_matrix=np.array([[300, -100], [-100, 100]]),
    ).solve()
    assert np.allclose(numbers.K, [[300, -100], [-100, 100]])
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(numbers.M, numbers.K)).real)
    assert np.allclose(numbers.frequencies**2, w2)


def test_a_builder_step_out_of_order_is_an_error():
    with pytest.raises(mdof.Error) as caught:
        mdof.Problem.builder("No system").coordinates(["x1"]).build()
    assert caught.value.file == "built problem" and caught.value.help


SHAFT = """A steel shaft of diameter 40 mm runs in bearings 1.2 m apart (simply supported) and
carries rotors of 20 kg, 30 kg and 15 kg at 0.3 m, 0.6 m and 0.9 m from the left bearing.
Neglecting the shaft's mass, estimate its first whirling speed from the static deflections
by the energy method and by Dunkerley's method, and compare them with the exact value."""


def test_a_beam_and_its_methods_built_in_steps_as_the_file():
    b = mdof.Problem.builder("Shaft with three point loads: whirling speed").description(SHAFT)
    for name, value in [("E", "200 GPa"), ("d", "40 mm")]:
        b = b.parameter(name, value)
    b = b.parameter_described("I", "pi*d^4/64", "second moment of area")
    for name, value in [("L", "1.2 m"), ("g", "9.81 m/s^2"), ("m1", "20 kg"), ("m2", "30 kg"), ("m3", "15 kg")]:
        b = b.parameter(name, value)
    built = (
        b.beam("simply-supported", "L", "E*I", [("L/4", "m1"), ("L/2", "m2"), ("3*L/4", "m3")])
        .whirling()
        .dunkerley()
        .build()
    )
    assert mdof.solve(built).to_dict() == mdof.solve("problems/shaft-three-loads.toml").to_dict()


def test_elements_built_in_steps_name_the_call_in_an_error():
    with pytest.raises(mdof.Error) as caught:
        (
            mdof.Problem.builder("Bad spring")
            .coordinates(["x1"])
            .parameter("m", "1 kg")
            .mass("x1", "m")
            .spring("ground", "x1", "kk")
            .build()
        )
    e = caught.value
    assert e.key == "elements.springs[0].k"
    assert "in the builder call .spring(...)" in str(e)
