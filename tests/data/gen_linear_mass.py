#!/usr/bin/env python3
"""Reference data for cw::linear_mass_particular / cw::linear_mass_propagate.

    python3 gen_linear_mass.py          writes tests/data/linear_mass_reference.txt (next to this script)

Problem (RSW frame, state [x y z vx vy vz], km, s, kg, km/s). Mass M(s) = m0 - mdot s, thrust
acceleration a(s) = A / (tau - s) with A = sgn * ve (km/s) and tau = m0 / mdot. The state after an
arc of length t is

    x(t) = Phi(t) x0 + int_0^t Phi(t - s) B a(s) ds,      B = [0; I].

Every entry of Phi(t - s) B is a linear combination of sin(theta), 1 - cos(theta), theta and 1 with
theta = n (t - s). Substituting theta, ds = dtheta / n and tau - s = (b + theta) / n with
b = n (tau - t), the Duhamel integral reduces to the four scalar kernels

    I[h] = int_0^{n t} h(theta) / (b + theta) dtheta,   h = sin, 1 - cos, theta, 1,

so that (Phi entries of homework eq. (3) / cw/stm.hpp, integrated):

    r  = (1/n) [ Ax I[sin] + 2 Ay I[1-cos],  -2 Ax I[1-cos] + Ay (4 I[sin] - 3 I[theta]),  Az I[sin] ]
    v  = [ Ax (I[1] - I[1-cos]) + 2 Ay I[sin],  -2 Ax I[sin] + Ay (I[1] - 4 I[1-cos]),  Az (I[1] - I[1-cos]) ].

How the reference is obtained (mpmath, mp.dps = 50):
  * I[sin] and I[1-cos] by mp.quad (tanh-sinh). The interval [0, n t] is split geometrically towards
    the pole side, at b (2^k - 1) (near depletion b is as small as n t / 49, and the integrand varies on
    the scale b near theta = 0), and every piece is further cut to length <= 1 rad (up to 60 rad of
    oscillation). 1 - cos is evaluated as 2 sin^2(theta / 2), so it keeps its relative precision for tiny
    theta. The quadrature error estimate must be below 1e-35 relative (else retried at higher precision).
  * I[1] = ln(1 + n t / b) and I[theta] = n t - b I[1] are elementary; at 50 digits the cancellation
    in the latter (at most ~13 digits, for burnt fraction 1e-12) is harmless.
  * As an independent check, every 10th case is recomputed from the Si/Ci closed form
    I[sin] = cos b (Si(a) - Si(b)) - sin b (Ci(a) - Ci(b)),  I[cos] = cos b (Ci(a) - Ci(b)) + sin b (Si(a) - Si(b))
    (a = n tau) at 90 digits; the two must agree to 1e-30 (normwise), else the script aborts.
  * Inputs are doubles printed with repr (read back bit-exactly); mpmath evaluates at those exact
    binary values. Every second case has all its inputs rounded to float first, so the float tests
    have exact inputs ("f" in the first column; "d" otherwise).

Grid: two mean motions (LEO 1.1e-3 rad/s and GEO 7.2921e-5 rad/s); phase n t log-spaced in
[1e-6, 60] (plus 0.5, 1, 2, 2 pi); burnt fraction u = mdot t / m0 log-spaced in [1e-12, 0.98] (plus 0.5,
0.9, 0.98); only cases with n tau = n t / u <= 1e13. Random m0 in [50, 5000] kg, exhaust vector with a
uniformly random direction and |ve| in [0.3, 4.5] km/s with a random sign (chief or deputy thrusting;
every 7th case along a single RSW axis instead),
and a random initial state (|r0| ~ 1 km, |v0| ~ 1e-3 km/s).
"""

import math
import os
import random
import sys

import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gen_common as gc  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REF_PATH = os.path.join(HERE, "linear_mass_reference.txt")
DPS = 50


def kernels_quad(theta, b, piece=1):
    """(I[sin], I[1-cos]) by tanh-sinh quadrature on split pieces; theta, b are mpf.

    The pieces: geometric towards theta = 0 (the side nearest the pole at theta = -b), then cut to
    length <= piece rad. If mp.quad's error estimate exceeds 1e-35 of the kernel, the quadrature is
    redone at 30 more digits with pieces half as long (and so on, three times at most)."""
    for attempt in range(4):
        with mp.workdps(DPS + 30 * attempt):
            pts = [mp.mpf(0)]
            k = 1
            while b * (2 ** k - 1) < theta and k < 200:
                pts.append(b * (2 ** k - 1))
                k += 1
            pts.append(theta)
            fine = [pts[0]]
            for x0, x1 in zip(pts[:-1], pts[1:]):
                m = int(mp.ceil((x1 - x0) / piece))
                for j in range(1, m + 1):
                    fine.append(x0 + (x1 - x0) * j / m)
            s, es = mp.quad(lambda th: mp.sin(th) / (b + th), fine, error=True)
            c, ec = mp.quad(lambda th: 2 * mp.sin(th / 2) ** 2 / (b + th), fine, error=True)
            if es <= mp.mpf(10) ** -35 * abs(s) and ec <= mp.mpf(10) ** -35 * abs(c):
                return +s, +c
        piece = piece / 2
    raise RuntimeError("quadrature error estimate too large: %s %s" % (es / s, ec / c))


def kernels_sici(theta, b):
    """(I[sin], I[1-cos]) from the Si/Ci closed form at 90 digits (cross-check)."""
    with mp.workdps(90):
        a = b + theta
        dsi = mp.si(a) - mp.si(b)
        dci = mp.ci(a) - mp.ci(b)
        s = mp.cos(b) * dsi - mp.sin(b) * dci
        c = mp.cos(b) * dci + mp.sin(b) * dsi
        return s, mp.log1p(theta / b) - c


stm_mp = gc.stm_mp


def evaluate(case):
    """case = (kind, n, t, m0, mdot, A[3], x0[6]) with double inputs; returns the output line."""
    mp.mp.dps = DPS
    kind, n, t, m0, mdot, A, x0, check = case
    N, Tt, M0, MD = (mp.mpf(v) for v in (n, t, m0, mdot))
    Av = [mp.mpf(v) for v in A]
    tau = M0 / MD
    theta = N * Tt
    b = N * (tau - Tt)
    assert b > 0
    i_sin, i_omc = kernels_quad(theta, b)
    if check:
        s2, c2 = kernels_sici(theta, b)
        d = mp.sqrt((s2 - i_sin) ** 2 + (c2 - i_omc) ** 2) / mp.sqrt(i_sin ** 2 + i_omc ** 2)
        if d > mp.mpf(10) ** -30:
            raise RuntimeError("quadrature vs Si/Ci mismatch %s at %s" % (d, case))
    i_one = mp.log1p(theta / b)
    i_th = theta - b * i_one
    ax, ay, az = Av
    part = [
        (ax * i_sin + 2 * ay * i_omc) / N,
        (-2 * ax * i_omc + ay * (4 * i_sin - 3 * i_th)) / N,
        az * i_sin / N,
        ax * (i_one - i_omc) + 2 * ay * i_sin,
        -2 * ax * i_sin + ay * (i_one - 4 * i_omc),
        az * (i_one - i_omc),
    ]
    phi = stm_mp(N, Tt)
    xv = mp.matrix([mp.mpf(v) for v in x0])
    hom = phi * xv
    total = [hom[i] + part[i] for i in range(6)]
    return gc.output_line(kind, [n, t, m0, mdot] + list(A) + list(x0), part, total)


def build_cases():
    rng = random.Random(20261214)
    phases = [10 ** (-6 + i * (math.log10(60) + 6) / 21) for i in range(22)] + [0.5, 1.0, 2.0,
                                                                                 2 * math.pi]
    fracs = [10 ** (-12 + i * (math.log10(0.98) + 12) / 21) for i in range(22)] + [0.5, 0.9, 0.98]
    cases = []
    idx = 0
    for n in (1.1e-3, 7.2921e-5):
        for ph in phases:
            for u in fracs:
                if ph / u > 1e13:
                    continue
                single = idx % 2 == 1
                rnd = gc.rounding(single)
                nn = rnd(n)
                t = rnd(ph / nn)
                m0 = rnd(rng.uniform(50.0, 5000.0))
                mdot = rnd(u * m0 / t)
                if not (mdot * t < m0):
                    continue
                A = gc.random_exhaust(rng, idx, rnd)
                x0 = gc.random_initial_state(rng, rnd)
                cases.append(("f" if single else "d", nn, t, m0, mdot, A, x0, idx % 10 == 0))
                idx += 1
    return cases


def main():
    lines = gc.evaluate_all(evaluate, build_cases(), chunksize=4)
    gc.write_reference(REF_PATH, "cw::linear_mass", "gen_linear_mass.py", DPS,
                       "n t m0 mdot Ax Ay Az x0[6]", "km, s, kg, km/s; A = sgn*ve", lines)


if __name__ == "__main__":
    sys.exit(main())
