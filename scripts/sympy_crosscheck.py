"""Cross-check mdof against SymPy (BSD licensed), an independent implementation: for every
problem in problems/, the characteristic polynomial det(K - lambda M) that SymPy computes
from mdof's M and K must equal mdof's expanded and factored forms, and every closed-form
eigenvalue mdof reports must be a root of it.

    python3 scripts/sympy_crosscheck.py [path/to/mdof]      # exits 1 on any disagreement
"""
import json
import pathlib
import re
import subprocess
import sys

import sympy as sp

FUNCTIONS = {"sqrt": sp.sqrt, "sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "exp": sp.exp, "pi": sp.pi}


def expr(text, symbols):
    """An mdof expression string in SymPy, every name a plain symbol (so I, E are not SymPy's)."""
    names = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text)) - set(FUNCTIONS)
    for n in names:
        symbols.setdefault(n, sp.Symbol(n, positive=True) if n != "lambda" else sp.Symbol("lambda_"))
    local = dict(FUNCTIONS)
    local.update({("lambda_" if n == "lambda" else n): s for n, s in symbols.items()})
    source = text.replace("^", "**").replace("lambda", "lambda_")
    return sp.parse_expr(source, local_dict=local, evaluate=True)


def check(mdof, problem):
    out = subprocess.run([mdof, "solve", str(problem), "--format", "json"], capture_output=True, text=True, check=True)
    v = json.loads(out.stdout)
    symbols = {}
    lam = expr("lambda", symbols)
    m = sp.Matrix([[expr(x, symbols) for x in row] for row in v["mass_matrix"]])
    k = sp.Matrix([[expr(x, symbols) for x in row] for row in v["stiffness_matrix"]])
    det = sp.factor(sp.together((k - lam * m).det(method="berkowitz")))
    problems = []
    for key in ("expanded", "factored"):
        ours = expr(v["characteristic_polynomial"][key], symbols)
        if sp.simplify(sp.together(ours - det)) != 0:
            problems.append(f"{key} differs from SymPy's det: {ours} vs {det}")
    for e in v["eigenvalues"]:
        if e["exact"] is not None:
            root = expr(e["exact"], symbols)
            residual = sp.simplify(sp.radsimp(det.subs(lam, root)))
            if residual != 0:
                problems.append(f"eigenvalue {e['exact']} is not a root (residual {residual})")
    return problems


def main():
    mdof = sys.argv[1] if len(sys.argv) > 1 else "target/release/mdof"
    failures = 0
    for problem in sorted(pathlib.Path("problems").glob("*.toml")):
        issues = check(mdof, problem)
        status = "agrees" if not issues else "DISAGREES"
        print(f"{problem.name}: {status}")
        for i in issues:
            print(f"  {i}")
        failures += bool(issues)
    print(f"sympy cross-check: {failures} disagreement(s)")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
