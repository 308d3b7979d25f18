#!/usr/bin/env python3
"""Reference data for the Schweighart-Sedwick exponential-mass and constant-acceleration thrust arcs
(cw/schweighart_sedwick_burns.hpp).

    python3 gen_ss_burns.py     writes tests/data/ss_exponential_mass_reference.txt and
                                tests/data/ss_constant_acceleration_reference.txt (next to this script)

System and model: those of gen_ss_linear_mass.py (the SS equations written with the in-plane frequency
w, the coupling kappa and the cross-track frequency q, exact doubles from the orbit at 50 digits).

Exponential mass (M(s) = m0 (chi + exp(-gamma s)), a(s) = A gamma / (chi exp(gamma s) + 1), as
gen_exponential_mass.py): the thrust part from the kernels K_f[exp(i theta)], K_f[theta] of
gen_exponential_mass.kernels_quad (tanh-sinh, 50 digits, error estimate below 1e-32) at f = w (x, y)
and f = q (z), with theta = f (t - s) and the entries of Phi_SS(t - s) B:
    x  = (Ax S + kappa Ay C1) / w,              vx = Ax C + kappa Ay S,
    y  = (-kappa Ax C1 + Ay ((1 - kappa^2) T + kappa^2 S)) / w,
    vy = -kappa Ax S + Ay (L0 - kappa^2 C1),
    z  = Az Sq / q,                             vz = Az Cq,
S = Im K[exp(i theta)], C = Re K[exp(i theta)], T = K[theta], L0 = ln((chi + 1) / (chi + e^(-gamma t))),
C1 = L0 - C. The homogeneous part by mp.expm of the system matrix. Independent check of the whole on
every second case with gamma t <= 30 (the step of the check is ~1/gamma): the SS ODE with the thrust integrated by
the Taylor-series method gen_common.taylor_ode (the forcing's coefficients by series division, steps
of a quarter of the distance to its poles); agreement to 1e-30 per block, else the script aborts.

Constant acceleration: the particular state is exp(G t) [0; 0; a] of the 9x9 augmented system
G = [[A, B], [0, 0]] (a' = 0) by mp.expm at 40 digits: no kernel and no closed form involved.

Grid (both): the three LEO reference orbits of gen_ss_linear_mass.py; phase w t log-spaced in
[1e-6, 60] (plus 1, 2 pi); exponential mass: gamma t in {1e-8, 1e-4, 0.1, 2, 30, 300} and chi cycling
through gen_exponential_mass.CHIS (so the quadrature, series and mixed regimes of
cw/detail/exponential_mass_impl.hpp are all reached); constant acceleration: a random direction (never along an
axis) of magnitude 1e-7..1e-4 km/s^2. Exhaust vectors, initial states and the float rounding of every second
case as in gen_linear_mass.py.
"""

import math
import os
import random
import sys

import mpmath as mp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import gen_common as gc  # noqa: E402
import gen_exponential_mass as em  # noqa: E402  (kernels_quad, CHIS)
import gen_ss_linear_mass as sslm  # noqa: E402  (model, system)

EM_PATH = os.path.join(HERE, "ss_exponential_mass_reference.txt")
CA_PATH = os.path.join(HERE, "ss_constant_acceleration_reference.txt")
DPS = 40
ORBITS = ((220, 0.0), (400, 51.6), (700, 98.0))


def em_kernels(f, t, chi, gamma):
    """(S, C, C1, T, L0) of the exponential-mass arc at frequency f."""
    e, i_th = em.kernels_quad(f, t, chi, gamma)
    l0 = mp.log((chi + 1) / (chi + mp.exp(-gamma * t)))
    return e.imag, e.real, l0 - e.real, i_th, l0


def em_particular(w, kappa, q, t, chi, gamma, A):
    ax, ay, az = A
    s, c, c1, th, l0 = em_kernels(w, t, chi, gamma)
    out = [(ax * s + kappa * ay * c1) / w,
           (-kappa * ax * c1 + ay * ((1 - kappa ** 2) * th + kappa ** 2 * s)) / w,
           mp.mpf(0),
           ax * c + kappa * ay * s,
           -kappa * ax * s + ay * (l0 - kappa ** 2 * c1),
           mp.mpf(0)]
    if az != 0:
        sq, cq, _, _, _ = em_kernels(q, t, chi, gamma)
        out[2] = az * sq / q
        out[5] = az * cq
    return out


def em_forcing(A, chi, gamma):
    """Taylor coefficients of a(s0 + u) = A gamma / (chi e^(gamma s0) e^(gamma u) + 1): the series
    division 1 / D(u), D = 1 + E e^(gamma u), E = chi e^(gamma s0)."""
    def coefficients(s0, h, terms):
        e = chi * mp.exp(gamma * s0)
        d = [1 + e] + [e * gamma ** k / mp.factorial(k) for k in range(1, terms)]
        r = [1 / d[0]]
        for k in range(1, terms):
            r.append(-sum(d[j] * r[k - j] for j in range(1, k + 1)) / d[0])
        return [[Ai * gamma * rk for Ai in A] for rk in r]

    return coefficients


def em_radius(chi, gamma):
    """Distance from s0 to the nearest pole of a(s): chi e^(gamma s) = -1 at
    gamma s = ln(1/chi) +- i pi (2k + 1)."""
    return lambda s0: mp.sqrt((mp.log(chi) + gamma * s0) ** 2 + mp.pi ** 2) / gamma


def evaluate_em(case):
    mp.mp.dps = DPS
    kind, w, kappa, q, t, chi, gamma, A, x0, check = case
    W, K, Q, T, CH, G = (mp.mpf(v) for v in (w, kappa, q, t, chi, gamma))
    Av = [mp.mpf(v) for v in A]
    part = em_particular(W, K, Q, T, CH, G, Av)
    a = sslm.system(W, K, Q)
    hom = mp.expm(a * T) * mp.matrix([mp.mpf(v) for v in x0])
    total = [hom[i] + part[i] for i in range(6)]
    if check:
        y = gc.taylor_ode(a, max(W, Q, K * W), x0, T, em_forcing(Av, CH, G), em_radius(CH, G))
        gc.check_blocks(y, total, mp.mpf(10) ** -30, "Taylor ODE")
    return gc.output_line(kind, [w, kappa, q, t, chi, gamma] + list(A) + list(x0), part, total)


def evaluate_ca(case):
    mp.mp.dps = DPS
    kind, w, kappa, q, t, acc, x0 = case
    W, K, Q, T = (mp.mpf(v) for v in (w, kappa, q, t))
    g = mp.zeros(9, 9)
    a = sslm.system(W, K, Q)
    for i in range(6):
        for j in range(6):
            g[i, j] = a[i, j]
    for k in range(3):
        g[3 + k, 6 + k] = 1
    e = mp.expm(g * T)
    part = [sum(e[i, 6 + k] * mp.mpf(acc[k]) for k in range(3)) for i in range(6)]
    hom = [sum(e[i, j] * mp.mpf(x0[j]) for j in range(6)) for i in range(6)]
    total = [hom[i] + part[i] for i in range(6)]
    return gc.output_line(kind, [w, kappa, q, t] + list(acc) + list(x0), part, total)


def phases():
    return [10 ** (-6 + i * (math.log10(60) + 6) / 7) for i in range(8)] + [1.0, 2 * math.pi]


def build_em_cases():
    rng = random.Random(20261217)
    gts = [1e-8, 1e-4, 0.1, 2.0, 30.0, 300.0]
    cases = []
    idx = 0
    for alt, inc in ORBITS:
        wd, kd, qd = sslm.model(alt, inc)
        for ph in phases():
            for gt in gts:
                rnd = gc.rounding(idx % 2 == 1)
                w, kappa, q = rnd(wd), rnd(kd), rnd(qd)
                t = rnd(ph / w)
                gamma = rnd(gt / t)
                chi = rnd(em.CHIS[idx % len(em.CHIS)])
                A = gc.random_exhaust(rng, idx, rnd)
                x0 = gc.random_initial_state(rng, rnd)
                check = gt <= 30 and idx % 2 == 0
                cases.append(("f" if idx % 2 == 1 else "d", w, kappa, q, t, chi, gamma, A, x0, check))
                idx += 1
    return cases


def build_ca_cases():
    rng = random.Random(20261218)
    cases = []
    idx = 0
    for alt, inc in ORBITS:
        wd, kd, qd = sslm.model(alt, inc)
        for ph in phases():
            for _ in range(2):
                rnd = gc.rounding(idx % 2 == 1)
                w, kappa, q = rnd(wd), rnd(kd), rnd(qd)
                t = rnd(ph / w)
                mag = 10 ** rng.uniform(-7, -4)
                # generic directions only (as tests/cw/test_linear_mass.cpp's expm check): along an
                # axis a block nearly vanishes at zeros of sin(w t), where the rounding of the phase
                # w t (relative eps) makes the relative error of the block unbounded
                acc = [rnd(mag * v / 4.5) for v in gc.random_exhaust(rng, idx, lambda v: v, False)]
                x0 = gc.random_initial_state(rng, rnd)
                cases.append(("f" if idx % 2 == 1 else "d", w, kappa, q, t, acc, x0))
                idx += 1
    return cases


def main():
    if "--count" in sys.argv:
        print(len(build_em_cases()), len(build_ca_cases()))
        return 0
    ca = gc.evaluate_all(evaluate_ca, build_ca_cases())
    gc.write_reference(CA_PATH, "cw SS constant-acceleration", "gen_ss_burns.py", DPS,
                       "w kappa q t ax ay az x0[6]", "km, s, km/s; a in km/s^2", ca)
    em_lines = gc.evaluate_all(evaluate_em, build_em_cases())
    gc.write_reference(EM_PATH, "cw SS exponential-mass", "gen_ss_burns.py", DPS,
                       "w kappa q t chi gamma Ax Ay Az x0[6]",
                       "km, s, km/s; A = sgn*ve; M = m0 (chi + exp(-gamma s))", em_lines)
    return 0


if __name__ == "__main__":
    sys.exit(main())
