#!/usr/bin/env python3
"""Reference data for cw::sici / cw::sici_aux, with mpmath at >= 50 significant digits:

  python3 gen_sici.py            writes tests/data/sici_reference.txt (next to this script)

The coefficient tables of the implementation are generated separately, by
tools/gen_sici_tables.py (include/cw/detail/sici_tables.hpp); the zeros of Ci come from there.

Definitions (DLMF 6.2.5, 6.2.11, 6.2.17, 6.2.18), x > 0:
  Si(x) = int_0^x sin t / t dt,          si(x) = Si(x) - pi/2
  Ci(x) = -int_x^inf cos t / t dt = gamma + ln x + sum_{k>=1} (-x^2)^k / (2k (2k)!)   (DLMF 6.6.6)
  f(x)  = Ci(x) sin x - si(x) cos x,     g(x) = -Ci(x) cos x - si(x) sin x

How the reference values are obtained:
  * x < 200: mpmath's si/ci at 90 digits, f and g from the definitions (the cancellation in g is at
    most a factor x, i.e. < 3 digits, far inside the 90-digit working precision).
  * x >= 200: f and g from their asymptotic series (DLMF 6.12.3-6.12.4)
        f ~ (1/x) sum_k (-1)^k (2k)! / x^(2k),   g ~ (1/x^2) sum_k (-1)^k (2k+1)! / x^(2k);
    the series is enveloping for real x > 0 (remainder smaller than the first omitted term), and at
    x >= 200 its smallest term is ~e^-x < 1e-86, so summing until the terms drop below 1e-80 relative
    gives > 75 correct digits. Then Ci = f sin x - g cos x and Si = pi/2 - f cos x - g sin x (DLMF 6.2.19-
    6.2.20). mpmath reduces sin/cos of huge arguments exactly. The two routes are cross-checked on
    [200, 300] at the start of every run.
  * Every x is a double (log-spaced points are generated in floating point and, for half of them,
    rounded to the nearest float so that the float tests have exact inputs); it is printed with repr()
    so that it reads back bit-exactly, and mpmath evaluates at that exact binary value.
"""

import math
import os
import struct
import sys

import mpmath as mp

sys.path.insert(0, os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                                 "tools")))
from gen_sici_tables import ci_zeros  # noqa: E402  (the zeros of Ci, also used by the tables)

HERE = os.path.dirname(os.path.abspath(__file__))
REF_PATH = os.path.join(HERE, "sici_reference.txt")

WORK_DPS = 90          # working precision for the mpmath evaluations (>= 50 as required)
ASYMPTOTIC_FROM = 200  # from here on, f and g come from the asymptotic series


# ------------------------------------------------------------------------------------------------
# high-precision reference functions
# ------------------------------------------------------------------------------------------------
def fg_asymptotic(x):
    """f(x), g(x) from the enveloping asymptotic series; x an mpf >= ASYMPTOTIC_FROM.

    Summation stops when both terms fall below 1e-(WORK_DPS-10) relative; the series must not reach
    its smallest term before that (checked), so the truncation error is below that bound too."""
    t = 1 / (x * x)
    fs = mp.mpf(0)
    gs = mp.mpf(0)
    term_f = mp.mpf(1)  # (-1)^k (2k)! t^k
    term_g = mp.mpf(1)  # (-1)^k (2k+1)! t^k
    k = 0
    eps = mp.mpf(10) ** (-(WORK_DPS - 10))
    while abs(term_f) >= eps or abs(term_g) >= eps:
        fs += term_f
        gs += term_g
        k += 1
        new_f = -term_f * (2 * k - 1) * (2 * k) * t
        new_g = -term_g * (2 * k) * (2 * k + 1) * t
        if abs(new_f) > abs(term_f) or abs(new_g) > abs(term_g):
            raise RuntimeError("asymptotic series diverges before converging at x=%s" % x)
        term_f, term_g = new_f, new_g
    return fs / x, gs * t


def reference(x):
    """(Si, Ci, f, g) at the exact binary value of the double x > 0, as mpf."""
    with mp.workdps(WORK_DPS):
        X = mp.mpf(x)
        if X >= ASYMPTOTIC_FROM:
            f, g = fg_asymptotic(X)
            s, c = mp.sin(X), mp.cos(X)
            Ci = f * s - g * c
            si = -f * c - g * s
            Si = mp.pi / 2 + si
        else:
            Si = mp.si(X)
            Ci = mp.ci(X)
            si = Si - mp.pi / 2
            s, c = mp.sin(X), mp.cos(X)
            f = Ci * s - si * c
            g = -Ci * c - si * s
        return Si, Ci, f, g


def cross_check():
    with mp.workdps(WORK_DPS):
        worst = mp.mpf(0)
        for x in mp.linspace(200, 300, 11):
            X = mp.mpf(x)
            f1, g1 = fg_asymptotic(X)
            Si = mp.si(X)
            Ci = mp.ci(X)
            si = Si - mp.pi / 2
            f2 = Ci * mp.sin(X) - si * mp.cos(X)
            g2 = -Ci * mp.cos(X) - si * mp.sin(X)
            worst = max(worst, abs(f1 / f2 - 1), abs(g1 / g2 - 1))
        assert worst < mp.mpf(10) ** -(WORK_DPS - 15), worst
        return worst


# ------------------------------------------------------------------------------------------------
# reference data file
# ------------------------------------------------------------------------------------------------
def to_float32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def sample_points():
    pts = set()
    # 10^4 log-spaced points over [1e-300, 1e300]; every other one rounded to float when in range.
    n = 10000
    lo, hi = math.log(1e-300), math.log(1e300)
    for i in range(n):
        x = math.exp(lo + (hi - lo) * i / (n - 1))
        x = min(max(x, 1e-300), 1e300)
        if i % 2 == 0 and 1.2e-38 < x < 3.4e38:
            x = to_float32(x)
        pts.add(x)
    pts.add(1e-300)
    pts.add(1e300)
    # dense points in [0.1, 100] (log-spaced, alternately float-exact)
    m = 2000
    lo, hi = math.log(0.1), math.log(100.0)
    for i in range(m):
        x = math.exp(lo + (hi - lo) * i / (m - 1))
        if i % 2 == 0:
            x = to_float32(x)
        pts.add(x)
    # points around the zeros of Ci: the nearest double and float, and relative offsets.
    for z in ci_zeros(40):
        zd = float(z)
        pts.add(zd)
        pts.add(to_float32(zd))
        pts.add(math.nextafter(zd, 0.0))
        pts.add(math.nextafter(zd, math.inf))
        for e in (1e-13, 1e-10, 1e-7, 1e-5, 1e-3, 1e-2):
            for sgn in (-1, 1):
                x = zd * (1 + sgn * e)
                pts.add(x)
                pts.add(to_float32(x))
    # breakpoints of the implementation and their neighbours
    for b in (0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 2.0 ** 500, 2.0 ** 511, 2.0 ** 512):
        pts.add(b)
        pts.add(math.nextafter(b, 0.0))
        pts.add(math.nextafter(b, math.inf))
    return sorted(p for p in pts if 1e-300 <= p <= 1e300)


def fmt(v):
    return mp.nstr(v, 20, strip_zeros=False, min_fixed=1, max_fixed=0)


def write_reference():
    cross_check()
    pts = sample_points()
    with open(REF_PATH, "w") as out:
        out.write("# cw::sici reference values, generated by tests/data/gen_sici.py (mpmath %s, %d digits).\n"
                  % (mp.__version__, WORK_DPS))
        out.write("# columns: x (exact double, repr) Si(x) Ci(x) f(x) g(x); 20 significant digits.\n")
        out.write("# f = Ci sin x - (Si - pi/2) cos x, g = -Ci cos x - (Si - pi/2) sin x (DLMF 6.2.17-18).\n")
        out.write("# count %d\n" % len(pts))
        for x in pts:
            Si, Ci, f, g = reference(x)
            out.write("%r %s %s %s %s\n" % (x, fmt(Si), fmt(Ci), fmt(f), fmt(g)))
    print("wrote %d points to %s" % (len(pts), REF_PATH))


if __name__ == "__main__":
    write_reference()
