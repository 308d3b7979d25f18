#!/usr/bin/env python3
"""Reference data and approximation coefficients for cw::sici / cw::sici_aux.

Two jobs, both with mpmath at >= 50 significant digits:

  python3 gen_sici.py            writes tests/data/sici_reference.txt (next to this script)
  python3 gen_sici.py --coeffs   regenerates the coefficient block of include/cw/detail/sici_impl.hpp
                                 (the text between the BEGIN/END GENERATED markers)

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
import re
import struct
import sys

import mpmath as mp

HERE = os.path.dirname(os.path.abspath(__file__))
REF_PATH = os.path.join(HERE, "sici_reference.txt")
IMPL_PATH = os.path.normpath(os.path.join(HERE, "..", "..", "include", "cw", "detail", "sici_impl.hpp"))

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


def ci_zeros(count):
    """The first `count` positive zeros of Ci (0.6165, 3.3842, 6.4270, ...), as mpf."""
    zeros = []
    with mp.workdps(WORK_DPS):
        zeros.append(mp.findroot(mp.ci, mp.mpf("0.6165")))
        for k in range(1, count):
            # Ci(x) ~ sin(x)/x for large x, so the zeros approach k*pi from above.
            zeros.append(mp.findroot(mp.ci, k * mp.pi + mp.mpf(1) / (k * mp.pi)))
    return zeros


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


# ------------------------------------------------------------------------------------------------
# coefficients
# ------------------------------------------------------------------------------------------------
def chebyshev(func, a, b, rel_tol=mp.mpf("2e-19"), nodes=64):
    """Chebyshev coefficients c_k (c_0 already halved) of func on [a, b], truncated so that the sum
    of the dropped |c_k| is below rel_tol * min |func| on the nodes."""
    with mp.workdps(WORK_DPS):
        a, b = mp.mpf(a), mp.mpf(b)
        mid, half = (a + b) / 2, (b - a) / 2
        th = [mp.pi * (j + mp.mpf(1) / 2) / nodes for j in range(nodes)]
        vals = [func(mid + half * mp.cos(t)) for t in th]
        c = []
        for k in range(nodes):
            c.append(2 * mp.fsum(v * mp.cos(k * t) for v, t in zip(vals, th)) / nodes)
        c[0] /= 2
        fmin = min(abs(v) for v in vals)
        tail = mp.mpf(0)
        keep = nodes
        for k in range(nodes - 1, 0, -1):
            tail += abs(c[k])
            if tail > rel_tol * fmin:
                keep = k + 1
                break
        if keep > nodes - 8:
            raise RuntimeError("Chebyshev series on [%s, %s] needs more nodes" % (a, b))
        return c[:keep]


def taylor_si(count):
    return [mp.mpf((-1) ** k) / ((2 * k + 1) * mp.factorial(2 * k + 1)) for k in range(count)]


def taylor_cin(count):
    # S(x) = Ci(x) - gamma - ln x = sum_{k>=1} (-1)^k x^(2k) / (2k (2k)!) = x^2 * sum_j c_j x^(2j)
    return [mp.mpf((-1) ** (j + 1)) / ((2 * j + 2) * mp.factorial(2 * j + 2)) for j in range(count)]


def taylor_terms_needed(coef, t_max, rel_tol):
    # smallest count such that every dropped term |c_k| t_max^k is below rel_tol*|c_0|
    k = 0
    while abs(coef(k)) * mp.mpf(t_max) ** k > rel_tol:
        k += 1
    return k


def reference_mp(X):
    Si = mp.si(X)
    Ci = mp.ci(X)
    si = Si - mp.pi / 2
    s, c = mp.sin(X), mp.cos(X)
    return Si, Ci, Ci * s - si * c, -Ci * c - si * s


def cxx_array(name, coeffs, doc):
    lines = ["/// %s" % doc, "inline constexpr double %s[] = {" % name]
    for v in coeffs:
        lines.append("    %s," % repr(float(v)))
    lines.append("};")
    return "\n".join(lines)


def split(v):
    hi = float(v)
    lo = float(v - mp.mpf(hi))
    return hi, lo


def write_coeffs():
    out = []
    with mp.workdps(WORK_DPS):
        # Taylor series
        n_si = taylor_terms_needed(lambda k: mp.mpf(1) / ((2 * k + 1) * mp.factorial(2 * k + 1)), 4,
                                   mp.mpf("1e-19"))
        out.append(cxx_array("kSiTaylor", taylor_si(n_si),
                             "Si(x)/x = sum_k kSiTaylor[k] x^(2k), |x| < 2 (DLMF 6.6.5)."))
        n_cin = taylor_terms_needed(lambda j: mp.mpf(1) / ((2 * j + 2) * mp.factorial(2 * j + 2)), 0.25,
                                    mp.mpf("1e-19") / 4)
        out.append(cxx_array("kCinTaylor", taylor_cin(n_cin),
                             "(Ci(x) - gamma - ln x)/x^2 = sum_j kCinTaylor[j] x^(2j), |x| <= 1/2 (DLMF 6.6.6)."))
        # asymptotic series: f x = sum (-1)^k (2k)! t^k,  g x^2 = sum (-1)^k (2k+1)! t^k,  t = 1/x^2
        t64 = mp.mpf(1) / 64 ** 2
        nf = taylor_terms_needed(lambda k: mp.factorial(2 * k), t64, mp.mpf("1e-19"))
        ng = taylor_terms_needed(lambda k: mp.factorial(2 * k + 1), t64, mp.mpf("1e-19"))
        out.append(cxx_array("kFAsymptotic", [(-1) ** k * mp.factorial(2 * k) for k in range(nf)],
                             "x f(x) ~ sum_k kFAsymptotic[k] x^(-2k), used for x >= 64 (DLMF 6.12.3)."))
        out.append(cxx_array("kGAsymptotic", [(-1) ** k * mp.factorial(2 * k + 1) for k in range(ng)],
                             "x^2 g(x) ~ sum_k kGAsymptotic[k] x^(-2k), used for x >= 64 (DLMF 6.12.4)."))
        # zeros of Ci used by the zero-factored fits
        z0, z1 = ci_zeros(2)
        # Chebyshev fits on octaves
        def F(x):
            return reference_mp(x)[2]

        def G(x):
            return reference_mp(x)[3]

        # On [1/2, 2] f and g themselves; from x = 2 on the flatter x f(x) and x^2 g(x), which
        # approach 1 (DLMF 6.12.3-6.12.4), so the Chebyshev tail is small next to c_0.
        def XF(x):
            return x * F(x)

        def XXG(x):
            return x * x * G(x)

        for a in (0.5, 1, 2, 4, 8, 16, 32):
            name = {0.5: "Half", 1: "1", 2: "2", 4: "4", 8: "8", 16: "16", 32: "32"}[a]
            if a < 2:
                fs, gs, fd, gd = F, G, "f", "g"
            else:
                fs, gs, fd, gd = XF, XXG, "x f(x)", "x^2 g(x)"
            out.append(cxx_array("kFCheb%s" % name, chebyshev(fs, a, 2 * a),
                                 "%s on [%g, %g]: Chebyshev series in u = 2x/%g - 3 (c_0 halved)." % (fd, a, 2 * a, a)))
            out.append(cxx_array("kGCheb%s" % name, chebyshev(gs, a, 2 * a),
                                 "%s on [%g, %g]: Chebyshev series in u = 2x/%g - 3 (c_0 halved)." % (gd, a, 2 * a, a)))

        def Q0(x):
            return mp.ci(x) / (x - z0)

        def Q1(x):
            return mp.ci(x) / (x - z1)

        out.append(cxx_array("kCiChebHalf", chebyshev(Q0, 0.5, 1),
                             "Ci(x)/(x - x0) on [1/2, 1], x0 = first zero of Ci: Chebyshev in u = 4x - 3."))
        out.append(cxx_array("kCiCheb1", chebyshev(mp.ci, 1, 2),
                             "Ci(x) on [1, 2]: Chebyshev in u = 2x - 3."))
        out.append(cxx_array("kCiCheb2", chebyshev(Q1, 2, 4),
                             "Ci(x)/(x - x1) on [2, 4], x1 = second zero of Ci: Chebyshev in u = x - 3."))
        z0h, z0l = split(z0)
        z1h, z1l = split(z1)
        egh, egl = split(mp.exp(mp.euler))
        out.append("/// First zero of Ci (DLMF 6.13), as hi + lo.\n"
                   "inline constexpr double kCiZero0Hi = %r;\ninline constexpr double kCiZero0Lo = %r;" % (z0h, z0l))
        out.append("/// Second zero of Ci, as hi + lo.\n"
                   "inline constexpr double kCiZero1Hi = %r;\ninline constexpr double kCiZero1Lo = %r;" % (z1h, z1l))
        out.append("/// exp(gamma), as hi + lo (gamma = Euler's constant).\n"
                   "inline constexpr double kExpGammaHi = %r;\ninline constexpr double kExpGammaLo = %r;" % (egh, egl))
        ph, pl = split(mp.pi / 2)
        out.append("/// pi/2, as hi + lo.\n"
                   "inline constexpr double kHalfPiHi = %r;\ninline constexpr double kHalfPiLo = %r;" % (ph, pl))
        out.append("/// Euler's constant gamma.\ninline constexpr double kEulerGamma = %r;" % float(mp.euler))
    block = "\n\n".join(out)
    with open(IMPL_PATH) as fh:
        text = fh.read()
    begin = "// BEGIN GENERATED (tests/data/gen_sici.py --coeffs)\n"
    end = "// END GENERATED\n"
    i, j = text.index(begin) + len(begin), text.index(end)
    text = text[:i] + block + "\n" + text[j:]
    with open(IMPL_PATH, "w") as fh:
        fh.write(text)
    print("updated", IMPL_PATH)
    for chunk in out:
        m = re.search(r"inline constexpr double (\w+)\[\] = \{", chunk)
        if m:
            print("  %s: %d terms" % (m.group(1), sum(1 for ln in chunk.splitlines() if ln.startswith("    "))))


if __name__ == "__main__":
    if "--coeffs" in sys.argv[1:]:
        write_coeffs()
    else:
        write_reference()
