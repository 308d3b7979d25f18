"""numba peers of bench/bench_python.py: what a Python power user writes instead of cwpy.

* the homogeneous CW propagation as a jitted loop over states (textbook STM, RSW), on one thread
  and with ``prange`` on every core;
* the linear-mass burn in the textbook Si/Ci closed form (as ``np_linear_mass`` in bench_python.py),
  jitted, with scipy's own Si/Ci called from the jitted loop through its Cython C entry point
  (``scipy.special.cython_special``: the usual numba recipe, no Python call per state).

numba is optional: ``available()`` says why a peer is skipped. Frame RSW, state
[x, y, z, vx, vy, vz], km, km/s, s; n in rad/s.
"""
import ctypes
import math

import numpy as np

try:
    import numba
    from numba.extending import get_cython_function_address
    _REASON = None
except ImportError as exc:  # pragma: no cover - depends on the environment
    numba = None
    _REASON = f"numba not importable ({exc}); pip install numba"


def available():
    """(True, version) if the peers can run, else (False, the reason)."""
    if numba is None:
        return False, _REASON
    return True, numba.__version__


if numba is not None:
    @numba.njit(cache=False, fastmath=False)
    def _propagate_one(x0, t, n, out):
        nt = n * t
        s, c = math.sin(nt), math.cos(nt)
        x, y, z, vx, vy, vz = x0[0], x0[1], x0[2], x0[3], x0[4], x0[5]
        out[0] = (4 - 3 * c) * x + s / n * vx + 2 * (1 - c) / n * vy
        out[1] = 6 * (s - nt) * x + y + 2 * (c - 1) / n * vx + (4 * s - 3 * nt) / n * vy
        out[2] = c * z + s / n * vz
        out[3] = 3 * n * s * x + c * vx + 2 * s * vy
        out[4] = 6 * n * (c - 1) * x - 2 * s * vx + (4 * c - 3) * vy
        out[5] = -n * s * z + c * vz

    @numba.njit
    def propagate(x0, t, n, out):
        """out[i] = Phi(t[i]) x0[i] (x0, out: (N, 6); t: (N,)), one thread."""
        for i in range(t.shape[0]):
            _propagate_one(x0[i], t[i], n, out[i])

    @numba.njit(parallel=True)
    def propagate_parallel(x0, t, n, out):
        """The same with numba.prange over the states (every core)."""
        for i in numba.prange(t.shape[0]):
            _propagate_one(x0[i], t[i], n, out[i])

    _sici_c = ctypes.CFUNCTYPE(None, ctypes.c_double, ctypes.POINTER(ctypes.c_double),
                               ctypes.POINTER(ctypes.c_double))(
        get_cython_function_address("scipy.special.cython_special", "__pyx_fuse_1sici"))

    @numba.njit
    def _sici(x, buf):
        _sici_c(x, buf[0:].ctypes, buf[1:].ctypes)
        return buf[0], buf[1]

    @numba.njit
    def linear_mass(x0, t, n, m0, mdot, a, out):
        """Coast plus the textbook Si/Ci particular solution of a linear-mass burn from t = 0 (as
        bench_python.np_linear_mass), per state, one thread."""
        tau = m0 / mdot
        ntau = n * tau
        buf = np.empty(2)
        si1, ci1 = _sici(ntau, buf)
        ax, ay, az = a[0], a[1], a[2]
        for i in range(t.shape[0]):
            ti = t[i]
            _propagate_one(x0[i], ti, n, out[i])
            b = n * (tau - ti)
            si0, ci0 = _sici(b, buf)
            cb, sb = math.cos(b), math.sin(b)
            S = cb * (si1 - si0) - sb * (ci1 - ci0)
            C = cb * (ci1 - ci0) + sb * (si1 - si0)
            L0 = -math.log1p(-ti / tau)
            T = n * ti - b * L0
            C1 = L0 - C
            X = T - S
            out[i, 0] += (ax * S + 2 * ay * C1) / n
            out[i, 1] += (-2 * ax * C1 + ay * (T - 4 * X)) / n
            out[i, 2] += az * S / n
            out[i, 3] += ax * C + 2 * ay * S
            out[i, 4] += -2 * ax * S + ay * (L0 - 4 * C1)
            out[i, 5] += az * C


# --- the cases, called from bench_python.py (record, state_error, best are its helpers) ------------
def _skip(section):
    ok, why = available()
    if not ok:
        import sys
        print(f"  numba peers ({section}) skipped: {why}", file=sys.stderr)
    return not ok


def bench_homogeneous(h, x, t, n, idx, truth):
    """h: bench_python (record, best, state_error, THREADS, BATCH)."""
    if _skip("homogeneous"):
        return
    import time
    out = np.empty_like(x)
    propagate(x, t, n, out)  # compile
    # a fresh output per call, as cwpy.propagate returns one
    per = h.best(lambda: propagate(x, t, n, np.empty_like(x)), repeat=3) / h.BATCH
    acc = h.state_error(out[idx], truth) if truth is not None else None
    h.record("py.numba.propagate.batch_1e6", per, h.BATCH, acc, "py.propagate.batch_1e6.cpu",
             f"numba {numba.__version__} @njit loop over states, textbook STM, one thread, fresh output")
    propagate_parallel(x, t, n, out)
    per = h.best(lambda: propagate_parallel(x, t, n, np.empty_like(x)), repeat=3,
                 clock=time.perf_counter) / h.BATCH
    h.record("py.numba.propagate.batch_1e6.parallel", per, h.BATCH, acc, "py.propagate.batch_1e6",
             f"the same with numba.prange; wall, {numba.get_num_threads()} threads", clock="wall")


def bench_linear_mass(h, x, t, n, m0, mdot, a, idx, truth):
    if _skip("linear_mass"):
        return
    x = np.ascontiguousarray(x)
    out = np.empty_like(x)
    a = np.asarray(a, dtype=float)
    linear_mass(x, t, n, m0, mdot, a, out)
    per = h.best(lambda: linear_mass(x, t, n, m0, mdot, a, np.empty_like(x)), repeat=3) / h.BATCH
    acc = h.state_error(out[idx], truth) if truth is not None else None
    h.record("py.numba.linear_mass.batch_1e6", per, h.BATCH, acc, "py.linear_mass.batch_1e6.cpu",
             f"numba {numba.__version__} @njit loop, textbook Si/Ci closed form, scipy's sici "
             "through cython_special; one thread")
