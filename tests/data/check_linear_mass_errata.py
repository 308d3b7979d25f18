"""Check the errata of the dissertation's linear-mass solution (seed 000, eqs. (55)-(107)).

Evaluates the printed series solutions (65) y(t), (106) x(t) and (107) z(t), as printed and with
the corrections of docs/errata.md, in 60-digit mpmath, against an independent Taylor-series
integration of the dissertation's ODE (53) (mpmath.odefun), in the dissertation's CW1960 frame
(x along-track opposite to the motion, y radial, z normal), with the dissertation's sign
convention mdot < 0 and M(t) = M0 + mdot t. Also checks the Gradshteyn-Ryzhik antiderivatives
(66), (67), (85), (86) by differentiation.

    python3 tests/data/check_linear_mass_errata.py      (needs mpmath; ~10 s)
"""
import mpmath as mp

mp.mp.dps = 60

# A test case with distinct components (so that a v_ex / v_ey swap shows) and a non-zero state.
W = mp.mpf("1.17e-3")          # mean motion omega, rad/s
M0, MDOT = mp.mpf(780), mp.mpf("-0.029")
VEX, VEY, VEZ = mp.mpf("0.31"), mp.mpf("-0.22"), mp.mpf("0.17")
X0, Y0, Z0 = mp.mpf("1.3"), mp.mpf("-0.7"), mp.mpf("2.1")
XD0, YD0, ZD0 = mp.mpf("-1.1e-3"), mp.mpf("0.6e-3"), mp.mpf("0.4e-3")
T = mp.mpf(1500)


def reference(t):
    """Taylor integration of (53) with f = -v_e d/dt ln M."""
    def rhs(s, u):
        g = -MDOT / (M0 + MDOT * s)  # -d/dt ln M
        x, y, z, xd, yd, zd = u
        return [xd, yd, zd, 2 * W * yd + VEX * g, -2 * W * xd + 3 * W**2 * y + VEY * g,
                -W**2 * z + VEZ * g]
    f = mp.odefun(rhs, 0, [X0, Y0, Z0, XD0, YD0, ZD0], tol=mp.mpf(10) ** -40, degree=30)
    return f(t)[:3]


def sums(t, kmax=400):
    """The recurring series of (65), (106), (107) with theta = omega M / mdot."""
    m1 = M0 + MDOT * t
    th0, th1 = W * M0 / MDOT, W * m1 / MDOT
    even = mp.nsum(lambda k: (-1)**k * (th0**(2*k) - th1**(2*k)) / (2*k * mp.factorial(2*k)), [1, mp.inf])
    even_no_2k = mp.nsum(lambda k: (-1)**k * (th0**(2*k) - th1**(2*k)) / mp.factorial(2*k), [1, mp.inf])
    odd = mp.nsum(lambda k: (-1)**k * (th0**(2*k-1) - th1**(2*k-1)) / ((2*k-1) * mp.factorial(2*k-1)), [1, mp.inf])
    return m1, th0, th1, even, even_no_2k, odd


def z_107(t, printed):
    m1, th0, th1, even, even_no_2k, odd = sums(t)
    if printed:
        s1 = mp.nsum(lambda k: (-1)**(k+1) * W**(2*k-1) * M0**(2*k-1) / (mp.factorial(2*k-1) * MDOT**(2*k-1)), [1, mp.inf])
        s2 = mp.nsum(lambda k: (-1)**(k+1) * W**(2*k) * M0**(2*k) / (mp.factorial(2*k) * MDOT**(2*k-1)), [1, mp.inf])
        b = ZD0 / W - VEZ / W**2 * MDOT / M0 * mp.cos(th0) * s1 + mp.sin(th0) * (s2 - 1)
        ser = even_no_2k
    else:
        b, ser = ZD0 / W, even
    return Z0 * mp.cos(W * t) + b * mp.sin(W * t) + VEZ / W * (mp.cos(th1) * odd + mp.sin(th1) * (mp.log(M0 / m1) + ser))


def b_70(printed):
    """B after (70): the bracket as printed, or closed around the v_ey term."""
    th0 = W * M0 / MDOT
    s1 = mp.nsum(lambda k: (-1)**(k+1) * M0**(2*(k-1)) * W**(2*k-1) / (mp.factorial(2*k-1) * MDOT**(2*(k-1))), [1, mp.inf])
    s2 = mp.nsum(lambda k: (-1)**(k+1) * M0**(2*k-1) * W**(2*k) / (mp.factorial(2*k) * MDOT**(2*k-1)), [1, mp.inf])
    a = s1 * (2*VEX*mp.sin(th0) - VEY*mp.cos(th0)) - s2 * (2*VEX*mp.cos(th0) + VEY*mp.sin(th0))
    if printed:
        a += MDOT / M0 * (2*VEX*(mp.cos(th0) - 1)) + VEY * mp.sin(th0)
    else:
        a += MDOT / M0 * (2*VEX*(mp.cos(th0) - 1) + VEY * mp.sin(th0))
    return YD0 / W + a / W**2


def y_65(t, b):
    m1, th0, th1, even, _, odd = sums(t)
    c1 = XD0 - 2*W*Y0 + VEX*mp.log(M0)  # (73)
    return (Y0 * mp.cos(W*t) + b * mp.sin(W*t)
            + 2*VEX/W * (mp.log(m1) - mp.log(M0)*mp.cos(W*t) + mp.cos(th1)*(mp.log(M0/m1) + even) - mp.sin(th1)*odd)
            + VEY/W * (mp.sin(th1)*(mp.log(M0/m1) + even) + mp.cos(th1)*odd)
            + 2*c1/W * (mp.cos(W*t) - 1))


def x_106(t, b, printed):
    m1, th0, th1, even, _, odd = sums(t)
    last = 2*VEX/W if printed else 2*VEY/W
    return ((4*XD0/W - 6*Y0)*mp.sin(W*t) + 2*b*(1 - mp.cos(W*t)) - (3*XD0 - 6*W*Y0 + 3*VEX*mp.log(M0))*t + X0
            + 3*VEX*(M0/MDOT*mp.log(m1/M0) + (mp.log(m1) - 1)*t)
            + 4*VEX/W*(mp.sin(th1)*(mp.log(M0/m1) + even) + mp.cos(th1)*odd)
            + last*(mp.log(m1/M0)*(mp.cos(th1) - 1) - mp.cos(th1)*even + mp.sin(th1)*odd))


def antiderivatives():
    """(66), (67), (85), (86) by differentiation at a few points; returns the worst residuals."""
    k, a, b = mp.mpf("0.7"), mp.mpf("3.1"), mp.mpf("-0.9")
    u = lambda s: k / b * (a + b * s)  # noqa: E731 (68)
    si = lambda x: mp.si(x) - mp.pi / 2  # noqa: E731 (69): si = Si - pi/2
    F66 = lambda s: (mp.cos(k*a/b)*si(u(s)) - mp.sin(k*a/b)*mp.ci(u(s))) / b  # noqa: E731
    F67 = lambda s: (mp.cos(k*a/b)*si(u(s)) + mp.sin(k*a/b)*mp.ci(u(s))) / b  # noqa: E731
    F67c = lambda s: (mp.cos(k*a/b)*mp.ci(u(s)) + mp.sin(k*a/b)*si(u(s))) / b  # noqa: E731
    pts = [mp.mpf("0.3"), mp.mpf("1.7"), mp.mpf("2.9")]
    res = {"(66)": max(abs(mp.diff(F66, s) - mp.sin(k*s)/(a + b*s)) for s in pts),
           "(67) printed": max(abs(mp.diff(F67, s) - mp.cos(k*s)/(a + b*s)) for s in pts),
           "(67) si/ci swapped back": max(abs(mp.diff(F67c, s) - mp.cos(k*s)/(a + b*s)) for s in pts)}
    for kk in (1, 2, 3):
        def f85(th, fact):
            return fact * (mp.cos(th)*mp.fsum((-1)**(i+1)*th**(2*kk-2*i)/mp.factorial(2*kk-2*i) for i in range(kk+1))
                           + mp.sin(th)*mp.fsum((-1)**i*th**(2*kk-2*i-1)/mp.factorial(2*kk-2*i-1) for i in range(kk)))
        def f86(th, fact, sign):
            return fact * (mp.sin(th)*mp.fsum(sign(i)*th**(2*kk-2*i)/mp.factorial(2*kk-2*i) for i in range(kk+1))
                           + mp.cos(th)*mp.fsum((-1)**i*th**(2*kk-2*i-1)/mp.factorial(2*kk-2*i-1) for i in range(kk)))
        fk = mp.factorial(2*kk)
        for th in pts:
            res.setdefault("(85) with (2k)!", 0)
            res["(85) with (2k)!"] = max(res["(85) with (2k)!"], abs(mp.diff(lambda s: f85(s, fk), th) - th**(2*kk)*mp.sin(th)))
            res.setdefault("(86) printed signs", 0)
            res["(86) printed signs"] = max(res["(86) printed signs"], abs(mp.diff(lambda s: f86(s, fk, lambda i: (-1)**(i+1)), th) - th**(2*kk)*mp.cos(th)))
            res.setdefault("(86) signs (-1)^i", 0)
            res["(86) signs (-1)^i"] = max(res["(86) signs (-1)^i"], abs(mp.diff(lambda s: f86(s, fk, lambda i: (-1)**i), th) - th**(2*kk)*mp.cos(th)))
    return res


if __name__ == "__main__":
    for name, r in antiderivatives().items():
        print(f"{name:28s} residual of d/dx(antiderivative) - integrand: {mp.nstr(r, 3)}")
    x_ref, y_ref, z_ref = reference(T)
    print(f"reference (Taylor ODE, t = {T} s): x = {mp.nstr(x_ref, 20)}, y = {mp.nstr(y_ref, 20)}, z = {mp.nstr(z_ref, 20)}")
    bp, bc = b_70(True), b_70(False)
    print(f"B (70): printed {mp.nstr(bp, 15)}, corrected {mp.nstr(bc, 15)}, y0'/omega {mp.nstr(YD0 / W, 15)}")
    for label, val, ref in (("(107) z printed", z_107(T, True), z_ref), ("(107) z corrected", z_107(T, False), z_ref),
                            ("(65) y, printed B", y_65(T, bp), y_ref), ("(65) y, corrected B", y_65(T, bc), y_ref),
                            ("(106) x printed (2 v_ex/w)", x_106(T, bp, True), x_ref),
                            ("(106) x, B corrected only", x_106(T, bc, True), x_ref),
                            ("(106) x corrected (2 v_ey/w)", x_106(T, bc, False), x_ref)):
        print(f"{label:30s} {mp.nstr(val, 20):>28s}  error {mp.nstr(abs(val - ref), 3)} km")
