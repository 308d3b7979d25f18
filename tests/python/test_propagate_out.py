"""cwpy.propagate(..., out=): the coast batch written into a caller's array (docs/simd.md)."""
import numpy as np
import pytest

import cwpy


def _states(rng, count):
    x = rng.normal(size=(count, 6))
    x[:, 3:] *= 1e-3
    return x, rng.uniform(-6000.0, 6000.0, count)


def test_out_receives_the_states_stm_gives(rng, n_leo):
    # 40000 states: the threaded path and more than one check block; reference: the STM times x0
    x, t = _states(rng, 40000)
    out = np.full_like(x, np.nan)
    got = cwpy.propagate(x, t, n_leo, out=out)
    assert got is out
    idx = np.arange(0, 40000, 997)
    ref = np.einsum("kij,kj->ki", cwpy.stm(t[idx], n=n_leo), x[idx])
    np.testing.assert_allclose(out[idx], ref, rtol=1e-12, atol=1e-15)  # measured 1.1e-14 rel.


def test_out_broadcast_shape(n_leo):
    x0 = np.array([1.0, -2.0, 0.5, 0.0, 1e-3, 0.0])
    t = np.linspace(0.0, 3000.0, 12).reshape(3, 4)
    out = np.empty((3, 4, 6))
    cwpy.propagate(x0, t, n_leo, out=out)
    ref = cwpy.stm(t, n=n_leo) @ x0
    np.testing.assert_allclose(out, ref, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("bad,err,text", [
    (lambda: np.empty((5, 6)), ValueError, "out: expected shape"),
    (lambda: np.empty((4, 6), dtype=np.float32), TypeError, "out: expected dtype float64"),
    (lambda: np.empty((6, 4)).T, ValueError, "out: must be C-contiguous"),
    (lambda: np.empty((4, 6)).tolist(), ValueError, "out: expected shape"),
])
def test_out_rejected(n_leo, bad, err, text):
    x, t = np.zeros((4, 6)), np.zeros(4)
    with pytest.raises(err, match=text):
        cwpy.propagate(x, t, n_leo, out=bad())


def test_out_read_only_overlap_and_burns(n_leo):
    x, t = np.zeros((4, 6)), np.zeros(4)
    ro = np.empty((4, 6))
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="out: must be writeable"):
        cwpy.propagate(x, t, n_leo, out=ro)
    with pytest.raises(ValueError, match="out: must not share memory with x0 or t"):
        cwpy.propagate(x, t, n_leo, out=x)
    burn = cwpy.LinearMassBurn(m0=780.0, mdot=0.05, ve=[0.0, 0.0, 1.0], on="chief", start=0.0,
                               duration=100.0, dry_mass=700.0)
    with pytest.raises(TypeError, match="out: supported for a coast only"):
        cwpy.propagate(x, t, n_leo, burns=[burn], out=np.empty((4, 6)))


def test_out_non_finite_input_still_named(n_leo):
    x, t = np.zeros((2000, 6)), np.zeros(2000)
    t[1500] = np.nan
    with pytest.raises(ValueError, match="t: time must be finite"):
        cwpy.propagate(x, t, n_leo, out=np.empty((2000, 6)))
    t[1500] = 0.0
    x[1999, 4] = np.inf
    with pytest.raises(ValueError, match="x0: state must be finite"):
        cwpy.propagate(x, t, n_leo, out=np.empty((2000, 6)))
