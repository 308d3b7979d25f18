#!/usr/bin/env python3
"""Reference data for cw::exponential_mass_particular / cw::exponential_mass_propagate.

    python3 gen_exponential_mass.py            writes tests/data/exponential_mass_reference.txt (next to this script)
    python3 gen_exponential_mass.py --errata   checks the corrected dissertation series (40)-(52)

Problem (RSW frame, state [x y z vx vy vz], km, s, km/s). Mass M(s) = m0 (chi + exp(-gamma s))
(dissertation eq. (39), Jesus et al. 2012), thrust acceleration
    a(s) = -A d/ds ln M(s) = A w(s),   w(s) = gamma / (chi exp(gamma s) + 1),   A = sgn * ve (km/s).
The state after an arc of length t is x(t) = Phi(t) x0 + int_0^t Phi(t - s) B a(s) ds, B = [0; I],
which with theta = n (t - s) reduces to the kernels K[h] = int_0^t h(theta) w(s) ds:

    r = (1/n) [ Ax S + 2 Ay C1,  -2 Ax C1 + Ay (4 S - 3 T),  Az S ]
    v = [ Ax C + 2 Ay S,  -2 Ax S + Ay (L0 - 4 C1),  Az C ]

S = K[sin], C = K[cos], C1 = K[1 - cos] = L0 - C, T = K[theta], L0 = K[1] = ln((chi + 1)/(chi + e^(-gamma t))).

How the reference is obtained (mpmath, mp.dps = 50):
  * S + i C... precisely K[exp(i theta)] (one complex quadrature) and T = K[theta] by mp.quad
    (tanh-sinh) on pieces of length <= 3 in gamma s and <= 3 rad in phase (the integrand is analytic
    with poles at gamma s = ln(1/chi) +- i pi (2k+1), so every piece is at least pi/1.5 half-lengths
    away from the nearest pole); the split point s* = ln(1/chi)/gamma is a piece boundary when inside.
    Beyond gamma s = 130 the integrand is below e^-120 of its start and the interval is cut there.
    The quadrature error estimate must be below 1e-32 of the kernel (else retried at higher precision,
    pieces halved).
  * L0 is elementary; C1 = L0 - C and X = T - S at 50 digits (the cancellation, at most ~13 digits
    for n t = 1e-6, is harmless at this precision).
  * Independent check on every 5th case with chi >= 1.5: the series of the dissertation (40)-(52),
    i.e. the geometric expansion w = gamma sum_k (-1)^(k+1) e^(-k gamma s)/chi^k with the elementary
    term integrals (e^(i n t) - e^(-k gamma t))/(k gamma + i n) and n (k gamma t - 1 + e^(-k gamma t))/(k gamma)^2,
    summed at 80 digits to convergence; it must agree to 1e-30 (normwise), else the script aborts.
  * Inputs are doubles printed with repr; every second case has all its inputs rounded to float first
    ("f" in the first column; "d" otherwise).

Grid: phase n t log-spaced in [1e-6, 60] (plus 1, pi, 2 pi), gamma t log-spaced in [1e-8, 1e3],
chi from {1e-3, 0.01, 0.1, 0.5, 0.9, 0.99, 1, 1.01, 1.1, 2, 5, 10, 100, 1e3} and log-uniform random in
[1e-3, 1e3] (6 chi per (n t, gamma t) pair: 4 from the list, cycling, 2 random); mean motions LEO 1.1e-3 and GEO 7.2921e-5 rad/s
alternating; exhaust vector uniformly random in direction, |ve| in [0.3, 4.5] km/s, random sign (every
7th case along a single RSW axis); random initial state (|r0| ~ 1 km, |v0| ~ 1e-3 km/s).
"""

import math
import os
import random
import sys

import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gen_common as gc  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REF_PATH = os.path.join(HERE, "exponential_mass_reference.txt")
DPS = 50


def kernels_quad(n, t, chi, gamma, piece=3):
    """(K[exp(i theta)], K[theta]) by tanh-sinh quadrature on pieces (see module doc)."""
    for attempt in range(4):
        with mp.workdps(DPS + 20 * attempt):
            w = lambda s: gamma / (chi * mp.exp(gamma * s) + 1)
            send = min(t, mp.mpf(130) / gamma)
            pts = {mp.mpf(0), send}
            sstar = mp.log(1 / chi) / gamma
            if 0 < sstar < send:
                pts.add(sstar)
            pts = sorted(pts)
            fine = [pts[0]]
            for a, b in zip(pts[:-1], pts[1:]):
                m = int(mp.ceil(max(gamma * (b - a), n * (b - a)) / piece))
                m = max(m, 1)
                for j in range(1, m + 1):
                    fine.append(a + (b - a) * j / m)
            e, ee = mp.quad(lambda s: mp.expj(n * (t - s)) * w(s), fine, error=True)
            th, et = mp.quad(lambda s: n * (t - s) * w(s), fine, error=True)
            tol = mp.mpf(10) ** -32
            if ee <= tol * abs(e) and et <= tol * abs(th):
                return +e, +th
        piece = piece / 2
    raise RuntimeError("quadrature error estimate too large")


def kernels_series(n, t, chi, gamma):
    """(K[exp(i theta)], K[theta]) from the geometric series (dissertation (40)-(52) form), chi > 1."""
    with mp.workdps(80):
        e = mp.mpc(0)
        th = mp.mpf(0)
        eint = mp.expj(n * t)
        k = 1
        while True:
            beta = k * gamma
            c = (-1) ** (k + 1) * gamma / chi ** k
            te = c * (eint - mp.exp(-beta * t)) / (beta + 1j * n)
            tt = c * n * (beta * t + mp.expm1(-beta * t)) / beta ** 2
            e += te
            th += tt
            if abs(te) < mp.mpf(10) ** -75 * abs(e) and abs(tt) < mp.mpf(10) ** -75 * abs(th):
                break
            k += 1
        return e, th


stm_mp = gc.stm_mp


def evaluate(case):
    mp.mp.dps = DPS
    kind, n, t, chi, gamma, A, x0, check = case
    N, Tt, CH, G = (mp.mpf(v) for v in (n, t, chi, gamma))
    e, i_th = kernels_quad(N, Tt, CH, G)
    if check:
        e2, t2 = kernels_series(N, Tt, CH, G)
        d = mp.sqrt(abs(e2 - e) ** 2 + (t2 - i_th) ** 2) / mp.sqrt(abs(e) ** 2 + i_th ** 2)
        if d > mp.mpf(10) ** -30:
            raise RuntimeError("quadrature vs series mismatch %s at %s" % (d, case))
    i_cos, i_sin = e.real, e.imag
    l0 = mp.log((CH + 1) / (CH + mp.exp(-G * Tt)))
    i_omc = l0 - i_cos
    ax, ay, az = (mp.mpf(v) for v in A)
    part = [
        (ax * i_sin + 2 * ay * i_omc) / N,
        (-2 * ax * i_omc + ay * (4 * i_sin - 3 * i_th)) / N,
        az * i_sin / N,
        ax * i_cos + 2 * ay * i_sin,
        -2 * ax * i_sin + ay * (l0 - 4 * i_omc),
        az * i_cos,
    ]
    phi = stm_mp(N, Tt)
    xv = mp.matrix([mp.mpf(v) for v in x0])
    hom = phi * xv
    total = [hom[i] + part[i] for i in range(6)]
    return gc.output_line(kind, [n, t, chi, gamma] + list(A) + list(x0), part, total)


CHIS = [1e-3, 0.01, 0.1, 0.5, 0.9, 0.99, 1.0, 1.01, 1.1, 2.0, 5.0, 10.0, 100.0, 1e3]


def build_cases():
    rng = random.Random(20261215)
    phases = [10 ** (-6 + i * (math.log10(60) + 6) / 14) for i in range(15)] + [1.0, math.pi,
                                                                                 2 * math.pi]
    gts = [10 ** (-8 + i * 11 / 12) for i in range(13)]
    cases = []
    idx = 0
    ichi = 0
    for ph in phases:
        for gt in gts:
            for j in range(6):
                if j < 4:
                    chi = CHIS[ichi % len(CHIS)]
                    ichi += 1
                else:
                    chi = 10 ** rng.uniform(-3, 3)
                    if j == 5:  # near the depletion point s* = ln(1/chi)/gamma in the arc
                        chi = math.exp(-gt * rng.uniform(0.05, 1.2)) if gt < 6.9 else chi
                n = 1.1e-3 if idx % 2 == 0 else 7.2921e-5
                single = (idx // 2) % 2 == 1
                rnd = gc.rounding(single)
                nn = rnd(n)
                t = rnd(ph / nn)
                gamma = rnd(gt / t)
                chi = rnd(chi)
                A = gc.random_exhaust(rng, idx, rnd)
                x0 = gc.random_initial_state(rng, rnd)
                cases.append(("f" if single else "d", nn, t, chi, gamma, A, x0,
                              idx % 5 == 0 and chi >= 1.5))
                idx += 1
    return cases


def errata_check():
    """Checks the corrected dissertation series (40)-(52) against the Duhamel reference.

    Dissertation frame CW1960 (x_d along-track opposite to the motion, y_d radial, z_d normal;
    RSW = (y_d, -x_d, z_d)); forcing f = +v_e w(t) as in (38). Prints the printed and the corrected
    series' final position next to the reference, and the initial values each form reproduces.
    Corrections (see cw/exponential_mass.hpp): (44) -v_ey/w inside the sum; (46) F_n; (47) the sum
    is +sum (-1)^(n+1) 3 v_ex / (n^2 chi^n gamma); (48) C_n; (49) x0 -> x0'; (50)-(52) H, I, J_n."""
    mp.mp.dps = 30
    w, chi, g = mp.mpf("0.0011"), mp.mpf(5), mp.mpf("0.0023")
    vex, vey, vez = mp.mpf("0.7"), mp.mpf("-1.3"), mp.mpf("0.4")
    x0, y0, z0 = mp.mpf("0.3"), mp.mpf("-0.8"), mp.mpf("0.5")
    xd0, yd0, zd0 = mp.mpf("1e-3"), mp.mpf("-2e-3"), mp.mpf("1.5e-3")
    T = mp.mpf(2000)
    e, ith = kernels_quad(w, T, chi, g)
    ic, isn = e.real, e.imag
    l0 = mp.log((chi + 1) / (chi + mp.exp(-g * T)))
    iomc = l0 - ic
    ax, ay, az = vey, -vex, vez  # RSW components of v_e
    part = [(ax * isn + 2 * ay * iomc) / w, (-2 * ax * iomc + ay * (4 * isn - 3 * ith)) / w,
            az * isn / w]
    h = stm_mp(w, T) * mp.matrix([y0, -x0, z0, yd0, -xd0, zd0])
    r = [h[i] + part[i] for i in range(3)]
    ref = [-r[1], r[0], r[2]]
    L = mp.log((chi + 1) / chi)
    S = lambda fn: mp.fsum(fn(n) for n in range(1, 200))
    sq = lambda n: 1 / (1 + (n * g / w) ** 2)
    sg = lambda n: (-1) ** (n + 1)
    A = 2 * xd0 / w - 3 * y0 + 2 * vex / w * L - S(
        lambda n: sg(n) / (n * chi**n) * (2 * vex / w + n * g * vey / w**2) * sq(n))
    E = 6 * w * y0 - 3 * xd0 - 3 * vex * L
    forms = {}
    # as printed
    B = yd0 / w + vey / w * L + S(lambda n: sg(n) / (n * chi**n) * (2 * n * g * vex / w**2 + vey / w) * sq(n))
    F = lambda n: sg(n) / (n * chi**n) * (4 * vex / (n * g) + 2 * vey / w) * sq(n) - vex / (n * g)
    G = 2 * yd0 / w + x0 + 2 * vey / w * L - S(lambda n: sg(n) / (n**2 * chi**n) * 3 * vex / w)
    C = lambda n: sg(n) / (n * chi**n) * (vex + n * g * vey / w**2) * sq(n)
    D = 4 * y0 - 2 * x0 / w - 2 * vex / w * L
    H = z0 + S(lambda n: sg(n) * vez * g / (chi**n * w**2) * sq(n))
    I = zd0 / w - vez / w * L + S(lambda n: sg(n) / (n**2 * chi**2 * w) * vez * sq(n))
    J = lambda n: sg(n) / (n * chi**n * w) * vez * sq(n)
    forms["printed"] = (B, F, G, C, D, H, I, J)
    # corrected
    B = yd0 / w + vey / w * L + S(lambda n: sg(n) / (n * chi**n) * (2 * n * g * vex / w**2 - vey / w) * sq(n))
    F = lambda n: sg(n) / (n * chi**n) * (vex / (n * g) - (4 * vex / (n * g) + 2 * vey / w) * sq(n))
    G = 2 * yd0 / w + x0 + 2 * vey / w * L + S(lambda n: sg(n) / (n**2 * chi**n) * 3 * vex / g)
    C = lambda n: -sg(n) / (n * chi**n) * (2 * vex / w + n * g * vey / w**2) * sq(n)
    D = 4 * y0 - 2 * xd0 / w - 2 * vex / w * L
    J = lambda n: -sg(n) * g * vez / (chi**n * w**2) * sq(n)
    H = z0 + S(J)
    I = zd0 / w + vez / w * L - S(lambda n: sg(n) / (n * chi**n * w) * vez * sq(n))
    forms["corrected"] = (B, F, G, C, D, H, I, J)
    print("reference (Duhamel)  r_d(T) =", [mp.nstr(v, 15) for v in ref])
    for name, (B, F, G, C, D, H, I, J) in forms.items():
        def at(t):
            x = 2 * A * mp.sin(w * t) - 2 * B * mp.cos(w * t) + E * t + S(lambda n: F(n) * mp.exp(-n * g * t)) + G
            y = A * mp.cos(w * t) + B * mp.sin(w * t) - S(lambda n: C(n) * mp.exp(-n * g * t)) + D
            z = H * mp.cos(w * t) + I * mp.sin(w * t) - S(lambda n: J(n) * mp.exp(-n * g * t))
            return [x, y, z]
        print("%-9s series r_d(T) =" % name, [mp.nstr(v, 15) for v in at(T)],
              " r_d(0) =", [mp.nstr(v, 8) for v in at(mp.mpf(0))])


def main():
    if "--errata" in sys.argv:
        errata_check()
        return 0
    lines = gc.evaluate_all(evaluate, build_cases())
    gc.write_reference(REF_PATH, "cw::exponential_mass", "gen_exponential_mass.py", DPS,
                       "n t chi gamma Ax Ay Az x0[6]",
                       "km, s, km/s; A = sgn*ve; M = m0 (chi + exp(-gamma s))", lines)
    return 0


if __name__ == "__main__":
    sys.exit(main())
