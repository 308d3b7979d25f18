"""Hypothesis strategies for hostile arguments (issue 13): masked arrays, strings, complex values,
huge integers, oversized arrays and grids, and extreme magnitudes, drawn for any parameter of any public entry point (the
generated baselines of test_input_contract.py). Each call raises the package's own TypeError /
ValueError naming a parameter, or returns a finite result; nothing else (no OverflowError, no
pybind11 signature dump, no silent NaN)."""
import math
import time

import numpy as np
import pytest

import cwpy

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from test_input_contract import (BASELINES, ENTRY_POINTS, INTEGER, N, TOTAL, _call,  # noqa: E402
                                 _finite, _names)

HOSTILE = settings(max_examples=600, deadline=None, derandomize=True, database=None,
                   suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])

CALLS = [(f, fn, p) for f, fn in ENTRY_POINTS for p, v in BASELINES[f].items() if v is not None]

#: one (function, parameter) pair of the generated list
target_st = st.sampled_from(CALLS)


def _shaped(v, values):
    """An array of the baseline's shape filled from ``values`` (a list), or one of them."""
    a = np.asarray(v)
    if a.ndim == 0:
        return values[0]
    return np.resize(np.asarray(values, dtype=object), a.shape).tolist()


masked_st = st.builds(lambda seed: seed, st.integers(0, 2 ** 16))
text_st = st.one_of(st.text(max_size=6), st.binary(max_size=6))
complex_st = st.complex_numbers(allow_nan=False, allow_infinity=False,
                                min_magnitude=1e-3).filter(lambda z: z.imag != 0)
huge_int_st = st.one_of(st.integers(min_value=2 ** 31), st.integers(max_value=-(2 ** 31)))
extreme_st = st.sampled_from([0.0, -0.0, 5e-324, -5e-324, 1e-300, 1e300, -1e300, 1.7e308,
                              -1.7e308, math.nan, math.inf, -math.inf])


def _check(fname, param, kwargs, expect=(TypeError, ValueError)):
    try:
        r = _call(dict(ENTRY_POINTS)[fname], kwargs)
    except expect as exc:
        assert ":" in str(exc) and "incompatible function arguments" not in str(exc), str(exc)
        return None
    return r


@HOSTILE
@given(target=target_st, seed=masked_st)
def test_masked_elements_never_reach_the_core(target, seed):
    fname, fn, param = target
    v = BASELINES[fname][param]
    if isinstance(v, str) or np.asarray(v).dtype.kind not in "fiu" or param in INTEGER:
        return
    a = np.asarray(v, dtype=float)
    rng = np.random.default_rng(seed)
    mask = rng.random(a.shape) < 0.5 if a.ndim else True
    if not np.any(mask):
        mask = np.ones(a.shape, bool) if a.ndim else True
    m = np.ma.array(a, mask=mask) if a.ndim else np.ma.masked
    with pytest.raises(ValueError, match=f"^{param}"):
        _call(fn, dict(BASELINES[fname], **{param: m}))


@HOSTILE
@given(target=target_st, text=text_st)
def test_strings_are_type_errors_or_names(target, text):
    fname, fn, param = target
    v = BASELINES[fname][param]
    bad = _shaped(v, [text])
    if isinstance(v, str) and isinstance(text, str):
        _check(fname, param, dict(BASELINES[fname], **{param: bad}))  # a name: may be unknown
        return
    with pytest.raises((TypeError, ValueError)) as info:
        _call(fn, dict(BASELINES[fname], **{param: bad}))
    if not isinstance(v, str):
        assert info.type is TypeError, str(info.value)


@HOSTILE
@given(target=target_st, z=complex_st)
def test_complex_values_are_type_errors(target, z):
    fname, fn, param = target
    v = BASELINES[fname][param]
    if isinstance(v, str) or np.asarray(v).dtype.kind not in "fiu":
        return
    bad = z if np.ndim(v) == 0 else np.asarray(v, dtype=complex) + z
    with pytest.raises(TypeError):
        _call(fn, dict(BASELINES[fname], **{param: bad}))


@HOSTILE
@given(target=st.sampled_from([c for c in CALLS if c[2] in INTEGER]), k=huge_int_st)
def test_huge_integers_are_named_value_errors(target, k):
    fname, fn, param = target
    with pytest.raises(ValueError, match=f"^{param}: "):
        _call(fn, dict(BASELINES[fname], **{param: k}))


#: Lengths of the oversized arrays: zero-stride views (np.broadcast_to) of 2^44 and 2^48 rows,
#: which cost nothing to make and which no allocation could serve (>= 128 TB), so a call that
#: tried to copy one would fail at once instead of filling the machine's memory.
oversized_st = st.sampled_from([2 ** 44, 2 ** 48])
ARRAY_CALLS = [c for c in CALLS if c[2] not in INTEGER and not isinstance(BASELINES[c[0]][c[2]], str)
               and np.ndim(BASELINES[c[0]][c[2]]) >= 1
               and np.asarray(BASELINES[c[0]][c[2]]).dtype.kind in "fiu"]
OVERSIZED = settings(HOSTILE, max_examples=200)


@OVERSIZED
@given(target=st.sampled_from(ARRAY_CALLS), length=oversized_st)
def test_oversized_arrays_are_refused_before_anything_is_allocated(target, length):
    fname, fn, param = target
    a = np.asarray(BASELINES[fname][param], dtype=float)
    big = np.broadcast_to(a.reshape(-1)[0], (length,) + a.shape[1:])
    t0 = time.perf_counter()
    with pytest.raises((TypeError, ValueError, MemoryError)) as info:
        _call(fn, dict(BASELINES[fname], **{param: big}))
    assert time.perf_counter() - t0 < 1.0
    assert _names(str(info.value), param), str(info.value)


@OVERSIZED
@given(sizes=st.tuples(st.integers(10, 10 ** 5), st.integers(10, 10 ** 5), st.integers(10, 10 ** 4))
       .filter(lambda s: s[0] * s[1] * s[2] * 57 > 4 * 2 ** 30))
def test_oversized_collision_grids_are_memory_errors(sizes):
    th, ph, tc = (np.linspace(lo, hi, k) for (lo, hi), k in
                  zip([(0.0, 359.0), (0.0, 179.0), (1200.0, 3000.0)], sizes))
    t0 = time.perf_counter()
    with pytest.raises(MemoryError, match=r"^theta_deg, phi_deg, tc: \d+ x \d+ x \d+ cases need "):
        cwpy.collision_map(3.0, th, ph, tc, N, a=6598.0)
    assert time.perf_counter() - t0 < 1.0


@HOSTILE
@given(target=st.sampled_from([c for c in CALLS if c[0] not in TOTAL
                               and c[2] not in INTEGER]),
       x=extreme_st, index=st.integers(0, 35))
def test_extreme_magnitudes_give_a_finite_result_or_a_named_error(target, x, index):
    fname, fn, param = target
    v = BASELINES[fname][param]
    if isinstance(v, str) or np.asarray(v).dtype.kind not in "fiu":
        return
    a = np.array(v, dtype=float)
    a.flat[index % max(a.size, 1)] = x
    r = _check(fname, param, dict(BASELINES[fname], **{param: a if a.ndim else float(a)}),
               expect=(ValueError,))
    if r is not None:
        assert _finite(r), f"{fname}({param} = {x}) returned non-finite values"
