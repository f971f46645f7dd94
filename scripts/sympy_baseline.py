"""SymPy baselines for the benchmarks in benches/exact.rs (an independent implementation,
BSD licensed): the characteristic polynomial of an n-mass chain with distinct parameters,
and the linearised n-link pendulum's M, K and det(K - lambda M).

    python3 scripts/sympy_baseline.py          # prints seconds per case
"""
import time
import sympy as sp


def chain(n):
    lam = sp.Symbol("lambda")
    k = sp.symbols(f"k0:{n + 1}")
    m = sp.symbols(f"m1:{n + 1}")
    a = sp.zeros(n, n)
    for i in range(n):
        a[i, i] = k[i] + k[i + 1] - m[i] * lam
        if i + 1 < n:
            a[i, i + 1] = a[i + 1, i] = -k[i + 1]
    return sp.expand(a.det(method="berkowitz"))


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
