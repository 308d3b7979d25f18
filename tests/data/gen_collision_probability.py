#!/usr/bin/env python3
"""Reference values of the 2D short-encounter collision probability (cw/collision_probability.hpp).

  python3 gen_collision_probability.py      writes tests/data/collision_probability_reference.txt

Each row is one encounter in some orthonormal basis of the encounter plane:
  mx my cxx cxy cyy hbr pc pc_float
(miss vector, 2x2 covariance, hard-body radius, Pc), every input a double printed with repr() so it
reads back bit-exactly; mpmath evaluates at those exact binary values.

How Pc is computed (independently of the C++ route, which integrates over the MAJOR principal axis
in the angle t of x = x_m + R sin t): mpmath at 50 digits diagonalises the covariance, moves the
miss into the principal axes, then integrates over the MINOR axis y in Cartesian form,
    Pc = Int_{y_m-R}^{y_m+R} phi(y/s_y)/s_y * [Phi((c - x_m)/s_x) - Phi((-c - x_m)/s_x)] dy,
    c = sqrt(R^2 - (y - y_m)^2),
with mpmath's erfc (at 50 digits plus the digits the bracket's cancellation costs: an
earlier 40-digit version without that was wrong by 1e-9 relative in the deep tail, caught by the
C++ long double route) and tanh-sinh quadrature, split at the Gaussian
peak y = 0, at +-k s_y around it, and at the chord lengths c = |x_m| where the bracket steps. Every
value is computed twice (quad degrees 8 and 10, i.e. different node sets); rows where the two
disagree beyond 1e-20 relative are rejected, so the printed 20 digits are correct to ~1e-19.

A second column pc_float is Pc at the inputs rounded to float (the float tests' exact inputs: an
elongated covariance rounded to float is a different covariance, or not positive definite at all:
then pc_float is nan and the float code must reject it).

Cases: fixed seed, log-uniform sigma_x in [1e-3, 1e3], aspect ratio in [1, 1e4], HBR / sigma_y in
[1e-3, 1e3], miss up to 12 sigma in a random direction, random rotation; plus hand-picked corners
(isotropic, head-on, tiny and huge sigma, aspect 1e4, miss >> sigma).
"""

import math
import os
import random

import mpmath as mp
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REF_PATH = os.path.join(HERE, "collision_probability_reference.txt")
mp.mp.dps = 50


def principal(mx, my, cxx, cxy, cyy):
    a, b, d = mp.mpf(cxx), mp.mpf(cxy), mp.mpf(cyy)
    ev, evec = mp.eigsy(mp.matrix([[a, b], [b, d]]))
    # eigsy sorts ascending: column 1 is the major axis.
    ex = (evec[0, 1], evec[1, 1])
    ey = (evec[0, 0], evec[1, 0])
    m = (mp.mpf(mx), mp.mpf(my))
    xm = ex[0] * m[0] + ex[1] * m[1]
    ym = ey[0] * m[0] + ey[1] * m[1]
    return mp.sqrt(ev[1]), mp.sqrt(ev[0]), xm, ym


def pc_reference(mx, my, cxx, cxy, cyy, hbr, degree):
    if mp.mpf(cxx) * mp.mpf(cyy) - mp.mpf(cxy) ** 2 <= 0:
        return None  # not positive definite (happens to elongated cases rounded to float)
    sx, sy, xm, ym = principal(mx, my, cxx, cxy, cyy)
    r = mp.mpf(hbr)
    inv_sqrt2 = 1 / mp.sqrt(2)

    def bracket(y):
        c2 = r * r - (y - ym) ** 2
        if c2 <= 0:
            return mp.mpf(0)
        # A difference of two erfc at points 2c/s_x apart cancels ~log10(s_x/c) digits (tanh-sinh
        # puts nodes within 10^-dps of the ends, where c -> 0): work with that many more.
        extra = max(0, int(mp.ceil(-mp.log10(mp.sqrt(c2) / sx)))) + 10
        with mp.workdps(mp.mp.dps + extra):
            c = mp.sqrt(c2)
            lo, hi = (-c - xm) / sx, (c - xm) / sx
            if lo >= 0:
                v = (mp.erfc(lo * inv_sqrt2) - mp.erfc(hi * inv_sqrt2)) / 2
            elif hi <= 0:
                v = (mp.erfc(-hi * inv_sqrt2) - mp.erfc(-lo * inv_sqrt2)) / 2
            else:
                v = 1 - (mp.erfc(-lo * inv_sqrt2) + mp.erfc(hi * inv_sqrt2)) / 2
        return +v

    def f(y):
        return mp.exp(-(y / sy) ** 2 / 2) / (sy * mp.sqrt(2 * mp.pi)) * bracket(y)

    a, b = ym - r, ym + r
    pts = {a, b}
    for k in (0, 0.25, 1, 3, 8, 20, 40):
        for s in (-1, 1):
            y = s * k * sy
            if a < y < b:
                pts.add(y)
    if abs(xm) < r:
        d = mp.sqrt(r * r - xm * xm)
        for y in (ym - d, ym + d):
            if a < y < b:
                pts.add(y)
    pts = sorted(pts)
    return mp.quad(f, pts, maxdegree=degree)


def cases():
    rng = random.Random(20261214)
    out = []
    # corners: (miss, angle, sx, sy, rotation, hbr)
    corners = [
        (0.0, 0.0, 1.0, 1.0, 0.0, 0.1),       # isotropic, head-on
        (2.0, 0.3, 1.0, 1.0, 0.0, 0.5),       # isotropic (Rician)
        (0.5, 1.0, 1e-3, 1e-3, 0.2, 1.0),     # tiny sigma inside the disk: Pc ~ 1
        (1.5, 0.0, 1e-3, 1e-3, 0.2, 1.0),     # tiny sigma outside the disk: Pc ~ 0
        (0.999, 0.0, 1e-3, 1e-3, 0.0, 1.0),   # tiny sigma at the rim
        (1.0, 0.7, 1e4, 3e4, 0.4, 0.01),      # huge sigma
        (3.0, 0.2, 10.0, 1e-3, 0.3, 1.0),     # aspect 1e4
        (0.5, 1.5, 100.0, 1e-2, 1.0, 1.0),    # aspect 1e4, miss along the minor axis
        (40.0, 0.0, 1.0, 1.0, 0.0, 0.5),      # miss >> sigma: Pc ~ 1e-300
        (30.0, 0.9, 2.0, 0.5, 0.1, 0.2),      # deep tail
    ]
    for miss, ang, sx, sy, rot, hbr in corners:
        out.append(build(miss, ang, sx, sy, rot, hbr))
    for _ in range(60):
        sx = 10 ** rng.uniform(-3, 3)
        sy = sx / 10 ** rng.uniform(0, 4)
        hbr = sy * 10 ** rng.uniform(-3, 3)
        miss = math.hypot(sx, sy) * rng.uniform(0, 12) * rng.choice([1.0, 0.1, 0.01])
        out.append(build(miss, rng.uniform(0, 2 * math.pi), sx, sy, rng.uniform(0, math.pi), hbr))
    return out


def build(miss, ang, sx, sy, rot, hbr):
    c, s = math.cos(rot), math.sin(rot)
    cxx = c * c * sx * sx + s * s * sy * sy
    cyy = s * s * sx * sx + c * c * sy * sy
    cxy = c * s * (sx * sx - sy * sy)
    return (miss * math.cos(ang), miss * math.sin(ang), cxx, cxy, cyy, hbr)


def main():
    rows = []
    for case in cases():
        fcase = tuple(float(np.float32(v)) for v in case)
        values = []
        for c in (case, fcase):
            p8 = pc_reference(*c, degree=8)
            p10 = pc_reference(*c, degree=10)
            if p10 is None:
                values.append(mp.nan)
                continue
            if p10 != 0 and abs(p8 - p10) > mp.mpf("1e-20") * abs(p10):
                print("rejected (quadrature disagreement):", c, p8, p10)
                break
            values.append(p10)
        if len(values) == 2:
            rows.append(case + tuple(values))
    with open(REF_PATH, "w") as fh:
        fh.write("# mx my cxx cxy cyy hbr pc pc_float  (gen_collision_probability.py, mpmath)\n")
        for row in rows:
            fh.write(" ".join(repr(float(v)) for v in row[:6]) + " " + mp.nstr(row[6], 20) + " "
                     + mp.nstr(row[7], 20) + "\n")
    print(f"wrote {len(rows)} rows to {REF_PATH}")


if __name__ == "__main__":
    main()
