#!/usr/bin/env python3
"""Reference data for the Schweighart-Sedwick linear-mass thrust arc (cw/schweighart_sedwick_burns.hpp).

    python3 gen_ss_linear_mass.py     writes tests/data/ss_linear_mass_reference.txt (next to this script)

System (RSW, state [x y z vx vy vz], km, s, kg, km/s): the SS equations (Schweighart & Sedwick 2002)

    x'' - kappa w y' - (kappa^2 - 1) w^2 x = ax,   y'' + kappa w x' = ay,   z'' + q^2 z = az,

written with the in-plane frequency w = n sqrt(2 - c^2), the coupling kappa = 2 n c / w (so that
kappa w = 2 n c and (kappa^2 - 1) w^2 = (5 c^2 - 2) n^2, the paper's coefficients) and the
cross-track frequency q. The model is given by (w, kappa, q) as exact doubles (computed here at 50
digits from the orbit and rounded), so the C++ test and this script see the same numbers. Thrust
a(s) = A / (tau - s), tau = m0 / mdot, A = sgn ve.

The state after an arc of length t is x(t) = Phi(t) x0 + int_0^t Phi(t - s) B a(s) ds, B = [0; I].

How the reference is obtained (mpmath, 40 digits):
  * The thrust part from the scalar kernels I[h] = int_0^{f t} h(th) / (b + th) dth at f = w (in-plane)
    and f = q (cross-track), b = f (tau - t), by the tanh-sinh quadratures of gen_linear_mass.py
    (kernels_quad, split towards the pole and into pieces <= 1 rad). The entries of Phi(t - s) B are
    the SS homogeneous solution (docs in cw/schweighart_sedwick.hpp); substituting th = f (t - s)
    gives
        x  = (Ax I[sin] + kappa Ay I[1-cos]) / w,
        y  = (-kappa Ax I[1-cos] + Ay ((1 - kappa^2) I[th] + kappa^2 I[sin])) / w,
        z  = Az Iq[sin] / q,
        vx = Ax (I[1] - I[1-cos]) + kappa Ay I[sin],
        vy = -kappa Ax I[sin] + Ay (I[1] - kappa^2 I[1-cos]),
        vz = Az (Iq[1] - Iq[1-cos]).
  * The homogeneous part Phi(t) x0 as mp.expm(A t) of the system matrix above (not the closed form).
  * Independent check of the whole, on every case: the SS ODE with the thrust integrated directly
    by a Taylor-series method (gen_common.taylor_ode: the recurrence of the series coefficients,
    steps of a quarter of the shortest time scale and of the distance to the pole, 60 terms, 40
    digits); the two must agree to 1e-30 normwise per block, else the script aborts. (mpmath's own
    mp.odefun, used before, took hours for the cases with f t ~ 1-20.)
  * Every second case has all inputs rounded to float ("f"), as in gen_linear_mass.py.

Grid: three LEO reference orbits with Earth's J2 (altitude 220 km / i 0 deg, 400 km / 51.6 deg,
700 km / 98 deg); phase w t log-spaced in [1e-6, 60] (plus 0.5, 1, 2, 2 pi); burnt fraction
u = mdot t / m0 log-spaced in [1e-12, 0.98] (plus 0.5, 0.98); only w tau <= 1e13. Random m0,
exhaust vector (every 7th along one axis) and initial state as in gen_linear_mass.py.
"""

import math
import os
import random
import sys

import mpmath as mp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import gen_common as gc  # noqa: E402
import gen_linear_mass as lm  # noqa: E402  (kernels_quad)

REF_PATH = os.path.join(HERE, "ss_linear_mass_reference.txt")
DPS = 40
MU = mp.mpf("398600.4418")
RE = mp.mpf("6378.137")
J2 = mp.mpf("1.08262668e-3")


def model(alt, inc_deg):
    """(w, kappa, q) of the SS model at 50 digits, rounded to double."""
    with mp.workdps(50):
        r = RE + alt
        i = mp.radians(inc_deg)
        n = mp.sqrt(MU / r ** 3)
        j2r = J2 * (RE / r) ** 2
        s = 3 * j2r / 8 * (1 + 3 * mp.cos(2 * i))
        c = mp.sqrt(1 + s)
        w = n * mp.sqrt(2 - c ** 2)
        kappa = 2 * n * c / w
        q = n * c + mp.mpf(3) / 2 * n * j2r * mp.cos(i) ** 2
        return float(w), float(kappa), float(q)


def system(w, kappa, q):
    a = mp.zeros(6, 6)
    a[0, 3] = a[1, 4] = a[2, 5] = 1
    a[3, 0] = (kappa ** 2 - 1) * w ** 2
    a[3, 4] = kappa * w
    a[4, 3] = -kappa * w
    a[5, 2] = -q ** 2
    return a


def particular(w, kappa, q, t, tau, A):
    ax, ay, az = A
    out = [None] * 6
    th, b = w * t, w * (tau - t)
    i_sin, i_omc = lm.kernels_quad(th, b)
    i_one = mp.log1p(th / b)
    i_th = th - b * i_one
    out[0] = (ax * i_sin + kappa * ay * i_omc) / w
    out[1] = (-kappa * ax * i_omc + ay * ((1 - kappa ** 2) * i_th + kappa ** 2 * i_sin)) / w
    out[3] = ax * (i_one - i_omc) + kappa * ay * i_sin
    out[4] = -kappa * ax * i_sin + ay * (i_one - kappa ** 2 * i_omc)
    thq, bq = q * t, q * (tau - t)
    if az != 0:
        q_sin, q_omc = lm.kernels_quad(thq, bq)
        out[2] = az * q_sin / q
        out[5] = az * (mp.log1p(thq / bq) - q_omc)
    else:
        out[2] = out[5] = mp.mpf(0)
    return out


def taylor_check(w, kappa, q, t, tau, A, x0, total):
    """The whole state against the SS ODE integrated by the Taylor-series method of gen_common (the
    forcing A / (tau - s) has the coefficients A / (tau - s0)^(k+1) and its pole at tau)."""
    y = gc.taylor_ode(system(w, kappa, q), max(w, q, kappa * w), x0, t,
                      lambda s0, h, terms: [[Ai / (tau - s0) ** (k + 1) for Ai in A] for k in range(terms)],
                      lambda s0: tau - s0)
    gc.check_blocks(y, total, mp.mpf(10) ** -30, "Taylor ODE")


def evaluate(case):
    mp.mp.dps = DPS
    kind, w, kappa, q, t, m0, mdot, A, x0, check = case
    W, K, Q, T, M0, MD = (mp.mpf(v) for v in (w, kappa, q, t, m0, mdot))
    Av = [mp.mpf(v) for v in A]
    tau = M0 / MD
    part = particular(W, K, Q, T, tau, Av)
    phi = mp.expm(system(W, K, Q) * T)
    xv = mp.matrix([mp.mpf(v) for v in x0])
    hom = phi * xv
    total = [hom[i] + part[i] for i in range(6)]
    if check:
        taylor_check(W, K, Q, T, tau, Av, x0, total)
    return gc.output_line(kind, [w, kappa, q, t, m0, mdot] + list(A) + list(x0), part, total)


def build_cases():
    rng = random.Random(20261216)
    phases = [10 ** (-6 + i * (math.log10(60) + 6) / 9) for i in range(10)] + [0.5, 1.0, 2.0,
                                                                                 2 * math.pi]
    fracs = [10 ** (-12 + i * (math.log10(0.98) + 12) / 8) for i in range(9)] + [0.5, 0.98]
    cases = []
    idx = 0
    for alt, inc in ((220, 0.0), (400, 51.6), (700, 98.0)):
        wd, kd, qd = model(alt, inc)
        for ph in phases:
            for u in fracs:
                if ph / u > 1e13:
                    continue
                single = idx % 2 == 1
                rnd = gc.rounding(single)
                w, kappa, q = rnd(wd), rnd(kd), rnd(qd)
                t = rnd(ph / w)
                m0 = rnd(rng.uniform(50.0, 5000.0))
                mdot = rnd(u * m0 / t)
                if not (mdot * t < m0):
                    continue
                A = gc.random_exhaust(rng, idx, rnd)
                x0 = gc.random_initial_state(rng, rnd)
                check = True
                cases.append(("f" if single else "d", w, kappa, q, t, m0, mdot, A, x0, check))
                idx += 1
    return cases


def main():
    cases = build_cases()
    if len(sys.argv) > 1 and sys.argv[1] == "--count":
        print(len(cases))
        return 0
    lines = gc.evaluate_all(evaluate, cases)
    gc.write_reference(REF_PATH, "cw SS linear-mass", "gen_ss_linear_mass.py", DPS,
                       "w kappa q t m0 mdot Ax Ay Az x0[6]", "km, s, kg, km/s; A = sgn*ve", lines)
    return 0


if __name__ == "__main__":
    sys.exit(main())
