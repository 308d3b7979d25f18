"""Si and Ci against mpmath over 10^4 log-spaced points."""
import mpmath as mp
import numpy as np

import cwpy


def test_sici_vs_mpmath():
    mp.mp.dps = 30
    x = np.logspace(-300, 300, 10_000)
    x = x[(x < 1e6)]  # mpmath's si/ci lose accuracy past here; the C++ test covers 1e6..1e300
    x = np.concatenate([x, np.linspace(0.1, 50.0, 2000)])
    si, ci = cwpy.sici(x)
    si_ref = np.array([float(mp.si(v)) for v in x])
    ci_ref = np.array([float(mp.ci(v)) for v in x])
    assert np.max(np.abs(si - si_ref) / np.abs(si_ref)) <= 4e-16  # measured 2.2e-16
    # Ci has zeros: relative error against max(|Ci|, envelope 1/x) (see tests/cw/test_sici.cpp)
    scale = np.maximum(np.abs(ci_ref), np.minimum(1.0, 1.0 / x))
    assert np.max(np.abs(ci - ci_ref) / scale) <= 6e-16  # measured 3.6e-16


def test_sici_shapes_and_specials():
    si, ci = cwpy.sici(np.ones((2, 3)))
    assert si.shape == (2, 3)
    si0, ci0 = cwpy.sici(0.0)
    assert si0 == 0.0 and ci0 == -np.inf
    si_n, ci_n = cwpy.sici(-2.0)
    assert si_n == -cwpy.sici(2.0)[0] and ci_n == cwpy.sici(2.0)[1]
