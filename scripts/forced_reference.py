"""Independent reference values for tests/it/response.rs (NumPy/SciPy, no mdof code).

Run: python3 scripts/forced_reference.py. Each block prints the numbers a test asserts, to
more digits than the tests use.
"""
import numpy as np
from scipy.linalg import eig, eigh
from scipy.optimize import minimize_scalar, brentq

np.set_printoptions(precision=12)


def receptance(M, C, K, w, b):
    Z = K - w * w * M + 1j * w * C
    return np.linalg.solve(Z, b)


def peak(f, lo, hi):
    r = minimize_scalar(lambda w: -abs(f(w)), bounds=(lo, hi), method="bounded",
                        options={"xatol": 1e-12})
    return r.x, abs(f(r.x))


def half_power(f, wp, hmax, lo, hi):
    level = hmax / np.sqrt(2)
    a = brentq(lambda w: abs(f(w)) - level, lo, wp, xtol=1e-13)
    b = brentq(lambda w: abs(f(w)) - level, wp, hi, xtol=1e-13)
    return a, b


print("== vibration absorber")
m1, k1, m2, k2, F0, W = 500.0, 2e6, 10.0, 4e4, 100.0, 60.0
M = np.diag([m1, m2]); K = np.array([[k1 + k2, -k2], [-k2, k2]])
X = np.linalg.solve(K - W * W * M, [F0, 0.0])
print("X =", X)
lam = eigh(K, M, eigvals_only=True)
print("omega =", np.sqrt(lam), "Omega/omega =", W / np.sqrt(lam))
print("antiresonance x1 =", np.sqrt(k2 / m2))

print("== Den Hartog absorber")
m1, k1, mu = 100.0, 1e5, 0.05
m2 = mu * m1; f = 1 / (1 + mu); k2 = f * f * mu * k1
zeta = np.sqrt(3 * mu / (8 * (1 + mu) ** 3)); c2 = 2 * zeta * m2 * np.sqrt(k1 / m1)
M = np.diag([m1, m2]); K = np.array([[k1 + k2, -k2], [-k2, k2]])
C = np.array([[c2, -c2], [-c2, c2]])
h11 = lambda w: receptance(M, C, K, w, [1.0, 0.0])[0]
h21 = lambda w: receptance(M, C, K, w, [1.0, 0.0])[1]
for lo, hi in [(20, 30.75), (30.75, 45)]:
    wp, hm = peak(h11, lo, hi)
    print("peak x1: w =", wp, "k1 |H11| =", k1 * hm)
print("sqrt(1 + 2/mu) =", np.sqrt(1 + 2 / mu))
wmin = minimize_scalar(lambda w: abs(h11(w)), bounds=(28.5, 33.5), method="bounded",
                       options={"xatol": 1e-12})
print("minimum of |H11|: w =", wmin.x, "|H11| =", abs(h11(wmin.x)))
wp, hm = peak(h21, 20, 45)
print("peak x2: w =", wp, "|H21| =", hm, "F0|H21| =", 100 * hm)
print("half-power x2:", half_power(h21, wp, hm, 20, 45))
A = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
s = np.linalg.eigvals(A); s = s[s.imag > 0]; s = s[np.argsort(abs(s))]
print("poles", s, "zeta", -s.real / abs(s))

print("== Rayleigh chain")
m, k, alpha, beta = 10.0, 4e4, 2.0, 2e-4
M = m * np.eye(3); K = k * np.array([[2, -1, 0], [-1, 2, -1], [0, -1, 1]], float)
C = alpha * M + beta * K
for w in [20.0, 50.0, 100.0]:
    print("w =", w, "H(:, x3) =", receptance(M, C, K, w, [0, 0, 1.0]))
lam, V = eigh(K, M)
wn = np.sqrt(lam)
print("omega_n =", wn, "zeta =", alpha / (2 * wn) + beta * wn / 2)
h33 = lambda w: receptance(M, C, K, w, [0, 0, 1.0])[2]
for lo, hi, edge in [(20, 40, 10), (70, 95, 64), (110, 140, 109.5)]:
    wp, hm = peak(h33, lo, hi)
    a, b = half_power(h33, wp, hm, edge, hi)
    print("peak x3: w =", wp, "|H| =", hm, "F0|H| =", 50 * hm, "zeta est =", (b - a) / (2 * wp))

print("== car, forced")
m, J, k1, k2, c1, c2, l1, l2 = 1500.0, 2500.0, 35e3, 38e3, 2e3, 2.5e3, 1.2, 1.5
M = np.diag([m, J])
K = np.array([[k1 + k2, -k1 * l1 + k2 * l2], [-k1 * l1 + k2 * l2, k1 * l1 ** 2 + k2 * l2 ** 2]])
C = np.array([[c1 + c2, -c1 * l1 + c2 * l2], [-c1 * l1 + c2 * l2, c1 * l1 ** 2 + c2 * l2 ** 2]])
for w in [3.0, 6.5, 10.0]:
    H = np.linalg.inv(K - w * w * M + 1j * w * C)
    print("w =", w, "H =", H.ravel())
hyy = lambda w: np.linalg.inv(K - w * w * M + 1j * w * C)[0, 0]
wp, hm = peak(hyy, 4, 9)
print("peak H_yy: w =", wp, "f =", wp / (2 * np.pi), "|H| =", hm, "half-power", half_power(hyy, wp, hm, 2, 12))

print("== aircraft on a rough runway")
m, I, a, b, k1, k2, c1, c2 = 4000.0, 1.2e5, 4.0, 1.0, 3e4, 1.2e5, 3e3, 1.2e4
M = np.diag([m, I])
K = np.array([[k1 + k2, -a * k1 + b * k2], [-a * k1 + b * k2, a * a * k1 + b * b * k2]])
C = np.array([[c1 + c2, -a * c1 + b * c2], [-a * c1 + b * c2, a * a * c1 + b * b * c2]])
for w in [1.0, 2.5, 6.0]:
    b1 = np.array([k1, -a * k1]) + 1j * w * np.array([c1, -a * c1])
    b2 = np.array([k2, b * k2]) + 1j * w * np.array([c2, b * c2])
    print("w =", w, "T(h1) =", receptance(M, C, K, w, b1), "T(h2) =", receptance(M, C, K, w, b2))
iota1 = np.linalg.solve(K, [k1, -a * k1]); iota2 = np.linalg.solve(K, [k2, b * k2])
lam, V = eigh(K, M)
for iota in [iota1, iota2]:
    g = V.T @ M @ iota  # V mass-normalised
    print("iota =", iota, "m_eff =", g ** 2, "total =", iota @ M @ iota)

print("== shear building, ground motion")
ms = np.array([2000.0, 2000, 2000, 1500]); ks = np.array([4e6, 4e6, 3e6, 2e6])
M = np.diag(ms); K = np.zeros((4, 4))
for i, kk in enumerate(ks):
    K[i, i] += kk
    if i > 0:
        K[i - 1, i - 1] += kk; K[i - 1, i] -= kk; K[i, i - 1] -= kk
lam, V = eigh(K, M)
print("f =", np.sqrt(lam) / (2 * np.pi))
iota = np.ones(4)
for r in range(4):
    phi = V[:, r] / V[np.argmax(abs(V[:, r])), r]
    mr = phi @ M @ phi
    G = phi @ M @ iota / mr
    print("mode", r + 1, "Gamma =", G, "m_eff =", (phi @ M @ iota) ** 2 / mr)
zeta = 0.05
wn = np.sqrt(lam)
def T(w, j):
    # modal sum with modal damping, base force k1 h on x1
    bvec = np.array([ks[0], 0, 0, 0])
    return sum(V[j, r] * (V[:, r] @ bvec) / (wn[r] ** 2 - w * w + 2j * zeta * wn[r] * w) for r in range(4))
for w in [10.0, 2 * np.pi * 2.47]:
    print("w =", w, "T(x4) =", T(w, 3), "|T| =", abs(T(w, 3)))
