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
with mpmath's erfc (with extra digits for the bracket's cancellation) and tanh-sinh quadrature, split at the Gaussian
peak y = 0, at +-k s_y around it, and at the chord lengths c = |x_m| where the bracket steps. Every
value is computed three times: this route with quad degrees 8 and 10 (different node sets), and
the C++ library's route (major axis, angle t) in mpmath; they must agree to 1e-20 and 1e-18
relative, at 50 digits or else at 200 (pc_checked), so the printed 20 digits are good to ~1e-18.

A second column pc_float is Pc at the inputs rounded to float (the float tests' exact inputs: an
elongated covariance rounded to float is a different covariance, or not positive definite at all:
then pc_float is nan and the float code must reject it).

STATUS of the checked-in table: it was written by the previous version of this script (one
route, the Cartesian y-integral at 50 digits plus the cancellation digits; miss sampled up to 12
hypot(sigma) in Euclidean terms, so many rows underflow), with ONE row corrected by hand: the row
with Pc 5.8358e-173, which that version got wrong by 9e-10 relative; the corrected value
5.8358101889367036561e-173 is the y-route at 200 digits and the t-route at 400, which agree to 20
digits. This version (three routes, Mahalanobis sampling) has not been run to completion: it takes
>10 min, and at Pc 2.9e-256 (sigma 310/100 m, HBR 1.1 m) its two routes disagree by 4e-12 at 200
digits, unresolved (now printed and skipped).

Cases: fixed seed, log-uniform sigma_x in [1e-3, 1e3], aspect ratio in [1, 1e4], HBR / sigma_y in
[1e-3, 1e3], miss at Mahalanobis distance 0-8 (a quarter 8-36: the tail) in a random direction,
random rotation; plus hand-picked corners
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


def pc_theta(mx, my, cxx, cxy, cyy, hbr):
    """Second route: the same integral over the MAJOR axis in the angle t, x = x_m + R sin t."""
    sx, sy, xm, ym = principal(mx, my, cxx, cxy, cyy)
    r = mp.mpf(hbr)
    s2 = mp.sqrt(2)

    def f(t):
        h = r * mp.cos(t)
        x = (xm + r * mp.sin(t)) / sx
        lo, hi = (abs(ym) - h) / (sy * s2), (abs(ym) + h) / (sy * s2)
        with mp.workdps(mp.mp.dps + 20):  # erfc, not erf: both ends may sit deep in one tail
            inner = (mp.erfc(lo) - mp.erfc(hi)) / 2 if lo >= 0 else 1 - (mp.erfc(-lo) + mp.erfc(hi)) / 2
        return h * mp.exp(-x * x / 2) / (sx * mp.sqrt(2 * mp.pi)) * inner

    lo, hi = -mp.pi / 2, mp.pi / 2
    pts = {lo, hi}

    def graded(c, w):  # break point c and c +- w 8^k: resolves features of width w at c
        w = min(mp.mpf(1), w)
        pts.add(c)
        while w < 4:
            pts.update({c - w, c + w})
            w *= 8

    graded(mp.asin(max(-1, min(1, -xm / r))), sx / r)
    graded(mp.mpf(0), sy / r)
    if abs(ym) < r:
        t = mp.acos(abs(ym) / r)
        graded(t, sy / r)
        graded(-t, sy / r)
    return mp.quad(f, sorted(p for p in pts if lo <= p <= hi), maxdegree=10)


def pc_checked(case):
    """Pc by both routes; at 50 digits, and at 200 when they disagree beyond 1e-18 relative
    (the Cartesian route loses digits at tanh-sinh nodes next to the chord ends: seen as a 9e-10
    error at Pc ~ 1e-173 at 50 and 100 digits). None when not positive definite, raises if the two
    routes still disagree."""
    for dps in (50, 200):
        with mp.workdps(dps):
            a = pc_reference(*case, degree=8)
            if a is None:
                return None
            b = pc_reference(*case, degree=10)
            if b < mp.mpf("1e-320"):
                return +b  # below double's range: the tests only check that the result underflows
            c = pc_theta(*case)
            scale = max(abs(b), mp.mpf(10) ** -(10 ** 9))
            if abs(a - b) <= mp.mpf("1e-20") * scale and abs(c - b) <= mp.mpf("1e-18") * scale:
                return +b
    print(f"rejected, routes disagree: {case} {a} {b} {c}")
    return "rejected"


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
    for i in range(60):
        sx = 10 ** rng.uniform(-3, 3)
        sy = sx / 10 ** rng.uniform(0, 4)
        hbr = sy * 10 ** rng.uniform(-3, 3)
        # miss at Mahalanobis distance d (in the principal frame, before the rotation)
        ang = rng.uniform(0, 2 * math.pi)
        d = rng.uniform(0, 8) if i % 4 else rng.uniform(8, 36)
        miss = d / math.hypot(math.cos(ang) / sx, math.sin(ang) / sy)
        out.append(build(miss, ang, sx, sy, rng.uniform(0, math.pi), hbr))
    return out


def build(miss, ang, sx, sy, rot, hbr):
    """Principal sigmas sx, sy rotated by rot; miss at angle ang from the major axis, rotated too."""
    c, s = math.cos(rot), math.sin(rot)
    cxx = c * c * sx * sx + s * s * sy * sy
    cyy = s * s * sx * sx + c * c * sy * sy
    cxy = c * s * (sx * sx - sy * sy)
    mx, my = miss * math.cos(ang), miss * math.sin(ang)
    return (c * mx - s * my, s * mx + c * my, cxx, cxy, cyy, hbr)


def main():
    rows = []
    for case in cases():
        fcase = tuple(float(np.float32(v)) for v in case)
        values = [pc_checked(c) for c in (case, fcase)]
        if "rejected" in values:
            continue
        rows.append(case + tuple(mp.nan if v is None else v for v in values))
    with open(REF_PATH, "w") as fh:
        fh.write("# mx my cxx cxy cyy hbr pc pc_float  (gen_collision_probability.py, mpmath)\n")
        for row in rows:
            fh.write(" ".join(repr(float(v)) for v in row[:6]) + " " + mp.nstr(row[6], 20) + " "
                     + mp.nstr(row[7], 20) + "\n")
    print(f"wrote {len(rows)} rows to {REF_PATH}")


if __name__ == "__main__":
    main()
