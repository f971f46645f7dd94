"""SymPy baselines for the benchmarks in benches/exact.rs and scripts/compare_sympy.py (an
independent implementation, BSD licensed): the characteristic polynomial of an n-mass chain
with distinct parameters, and the linearised n-link pendulum's M, K and det(K - lambda M).

Both cases do the derivation mdof does from a problem file: the kinetic and potential
energies T and U written out, M and K as their second derivatives (Lagrange's equation,
linearised at the origin for the pendulum), then det(K - lambda M) by Berkowitz and
expanded. Nothing is handed to SymPy ready-made (the chain's matrix is not written down),
and nothing mdof does beyond this (factors, roots, modes, the worked solution) is asked of
SymPy.

    python3 scripts/sympy_baseline.py          # prints seconds per case
"""
import time
import sympy as sp


def chain(n):
    """The n-mass chain as mdof derives it from its problem file
    (benches/problems/chain6.toml): T and U written as energies, M and K their second
    derivatives by Lagrange's equation, then the expanded Berkowitz det(K - lambda M)."""
    lam = sp.Symbol("lambda")
    x = sp.symbols(f"x1:{n + 1}")
    dx = sp.symbols(f"dx1:{n + 1}")
    k = sp.symbols(f"k1:{n + 2}")
    m = sp.symbols(f"m1:{n + 1}")
    T = sum(sp.Rational(1, 2) * m[i] * dx[i] ** 2 for i in range(n))
    U = sp.Rational(1, 2) * k[0] * x[0] ** 2 + sp.Rational(1, 2) * k[n] * x[n - 1] ** 2
    U += sum(sp.Rational(1, 2) * k[i] * (x[i] - x[i - 1]) ** 2 for i in range(1, n))
    M = sp.Matrix(n, n, lambda i, j: sp.diff(T, dx[i], dx[j]))
    K = sp.Matrix(n, n, lambda i, j: sp.diff(U, x[i], x[j]))
    return sp.expand((K - lam * M).det(method="berkowitz"))


def pendulum(n):
    lam, g = sp.symbols("lambda g")
    th = sp.symbols(f"theta1:{n + 1}")
    dth = sp.symbols(f"dtheta1:{n + 1}")
    m = sp.symbols(f"m1:{n + 1}")
    L = sp.symbols(f"L1:{n + 1}")
    T = 0
    U = 0
    for i in range(n):
        vx = sum(L[j] * sp.cos(th[j]) * dth[j] for j in range(i + 1))
        vy = sum(L[j] * sp.sin(th[j]) * dth[j] for j in range(i + 1))
        T += sp.Rational(1, 2) * m[i] * (vx**2 + vy**2)
        U += -m[i] * g * sum(L[j] * sp.cos(th[j]) for j in range(i + 1))
    at = {t: 0 for t in th}
    M = sp.Matrix(n, n, lambda i, j: sp.diff(T, dth[i], dth[j]).subs(at))
    K = sp.Matrix(n, n, lambda i, j: sp.diff(U, th[i], th[j]).subs(at))
    return sp.expand((K - lam * M).det(method="berkowitz"))


if __name__ == "__main__":
    for n in range(2, 7):
        t = time.perf_counter()
        p = chain(n)
        print(f"chain n={n}: {time.perf_counter() - t:.3f} s, {len(sp.Add.make_args(p))} terms")
    for n in range(2, 6):
        t = time.perf_counter()
        p = pendulum(n)
        print(f"pendulum n={n}: {time.perf_counter() - t:.3f} s, {len(sp.Add.make_args(p))} terms")
