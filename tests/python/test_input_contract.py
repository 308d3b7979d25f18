"""The input contract, generated from the list of public entry points (issue 13, classes 3, 4, 7).

Every callable in ``cwpy.__all__`` (functions, and the records that check their fields in
``__post_init__``, such as ``Vehicle``) is called once with valid arguments built from its signature
(the table ``VALID`` gives candidate values by parameter name; the first combination the function
accepts is the baseline). Each parameter of the baseline is then replaced by hostile values:

- class 3 (one conversion layer): complex numbers, strings, bytes and masked arrays are rejected
  with an error naming the parameter; a masked array without masked elements is accepted and gives
  the baseline's result; an enumeration given as bytes is a TypeError;
- class 4 (no silent NaN): NaN and +-inf either raise (ValueError naming a parameter) or give a
  finite result;
- class 7 (integer arguments): non-integral, infinite and huge values give the package's
  ``name: rule`` message (TypeError / ValueError), never an OverflowError or a pybind11 dump.

A new public function is covered automatically: ``test_every_entry_point_is_covered`` fails until
its parameters have entries in ``VALID`` (or the function is listed in ``NOT_NUMERIC`` with why).
"""
from __future__ import annotations

import inspect
import itertools
import math
import warnings
from dataclasses import fields, is_dataclass
from typing import Any, Callable, Dict, List, Tuple

import numpy as np
import pytest

import cwpy

N = cwpy.mean_motion(6378.0 + 220.0)
X0 = np.array([1.0, -2.0, 0.5, 1e-3, 2e-3, -1e-3])
R3 = np.array([1.0, -2.0, 0.5])
#: A collision geometry at 220 km (debris at R3 reaching the origin at t_c = 2000 s).
TC = 2000.0
XC = np.concatenate([R3, cwpy.collision_velocity(R3, TC, N)])
CHIEF = np.array([6598.0, 0.0, 0.0, 0.0, 7.77, 0.0])


#: A real fast LEO conjunction (CARA's public test CDM, with its COMMENT HBR) and a vehicle.
CONJ = cwpy.read_cdm(__import__("pathlib").Path(__file__).parents[1] / "data" / "cdm" / "cara"
                     / "000025994_conj_000037558_20210324_151047_20210323_154356.cdm")
VEHICLE = cwpy.Vehicle(m0=1000.0, dry_mass=900.0, ve=2.2, mdot_range=(0.005, 0.05))
DESIGN = cwpy.design_cam(CONJ, VEHICLE, lead_time=(600.0, 3000.0))


def _burn():
    return cwpy.LinearMassBurn(m0=780.0, mdot=0.05, ve=[0.3, -1.0, 0.9], on="chief",
                               duration=100.0, dry_mass=700.0)


#: Candidate valid values by parameter name (tried in order; the first accepted call is kept).
VALID: Dict[str, List[Any]] = {
    "x0": [XC, X0], "x": [X0, 1.0], "rel": [X0], "deputy": [CHIEF + X0], "chief": [CHIEF],
    "r0": [R3, 1.0], "rf": [np.array([0.5, 0.1, -0.2])], "target": [None],
    "r": [np.array([7000.0, 10.0, 0.0]), R3], "v": [np.array([0.1, 7.5, 0.2]), np.array([0.0, 1.0, 0.0])],
    "r1": [np.array([7000.0, 0.0, 0.0])], "r2": [np.array([0.0, 7000.0, 0.0])],
    "r3": [np.array([-7000.0, 0.0, 0.0])],
    "P0": [np.diag([1e-2, 1e-2, 1e-2, 1e-8, 1e-8, 1e-8])],
    "cov": [np.diag([0.04, 0.01, 0.02]), np.array([[0.04, 0.01], [0.01, 0.02]])],
    "miss": [np.array([0.1, -0.05])], "hbr": [0.02],
    "t": [100.0, np.array([0.0, 50.0, 100.0])], "tc": [TC], "t0": [0.0], "t1": [3000.0],
    "t_min": [100.0], "t_max": [5000.0], "window": [(1900.0, 2100.0)],
    "n": [N], "e": [0.1], "nu0": [0.3], "a": [6598.0], "mu": [398600.4418], "period": [5400.0],
    "M": [1.0], "E": [1.0], "nu": [1.0],
    "z0": [1.0], "vz0": [1e-3], "v0x": [0.0], "dr": [0.1], "dv": [1e-4],
    "theta_deg": [np.array([0.0, 90.0])], "phi_deg": [np.array([45.0])],
    "tc_grid": [np.array([1000.0, 2000.0])], "no_P0": [None],
    "rtol": [1e-10], "atol_position": [1e-12], "atol_velocity": [1e-15], "atol_mass": [1e-12],
    "start_min": [0.0], "end_max": [1900.0], "max_step": [1.0],
    "m0": [780.0], "dry_mass": [700.0], "mdot": [0.05], "ve": [1.7, np.array([0.3, -1.0, 0.9])],
    "m1": [700.0], "M0": [780.0], "isp": [300.0], "g0": [9.80665e-3], "duration": [100.0],
    "start": [0.0], "mdot_range": [(0.02, 0.05)], "required_miss": [0.5], "misses": [[0.3, 0.5]],
    "chi": [5.0], "gamma": [1e-3], "accel": [np.array([1e-5, 0.0, 0.0])],
    "c": [R3], "G": [np.eye(3)], "inc_deg": [51.6], "raan_deg": [10.0], "u0_deg": [20.0],
    "burns": [None], "on": ["chief"], "frm": ["rsw"], "to": ["lvlh"], "method": [None],
    "model": [None], "direction": ["free"], "metric": [None],
    "starts": [64], "start_samples": [8], "mdot_samples": [3], "duration_samples": [8],
    "threads": [1], "r_max_limit": [2000.0], "threshold": [1.0],
    "edges": [np.array([0.0, 0.5, 1.0, 5.0])],
    "conj": [CONJ], "vehicle": [VEHICLE], "pc_max": [1e-4], "margin": [60.0], "pc_margin": [0.05],
    "lead_time": [(600.0, 3000.0)], "lead_times": [np.array([900.0, 2700.0])], "tles": [None],
    "design": [DESIGN], "tca_window": [(-600.0, 600.0)],
    "covariance": [np.diag([1e-2, 1e-2, 1e-2, 1e-8, 1e-8, 1e-8])], "samples": [2000], "seed": [3],
    "client": [None], "confidence": [0.999], "chunk_size": [512], "progress": [None],
    "radius": [6778.0], "inclination": [0.9], "j2": [1.08262668e-3], "r_earth": [6378.137],
    "conj_window": [None, (-1.0, 1.0)],
    "truth_samples": [0], "ecc_window": [(0.0, 3000.0)], "gravity": ["two-body"],
}
#: propagate(out=) is a caller's output array, not an input (tests/python/test_propagate_out.py).
VALID["out"] = [None]
#: tc of collision_map is a grid (1-D), everywhere else a time.
SPECIAL = {("collision_map", "tc"): "tc_grid", ("evaluate_burn", "P0"): "no_P0",
           ("verify_cam", "window"): "tca_window",
           ("conjunction_monte_carlo_pc", "window"): "conj_window",
           ("conjunction_pc_3d", "window"): "conj_window",
           ("eccentric_monte_carlo_pc", "window"): "ecc_window",
           ("conjunction_eccentric_monte_carlo_pc", "window"): "conj_window"}
#: Callables of cwpy.__all__ that take no numeric arguments of their own (types, result records,
#: enumerations, warnings) or whose inputs are documents, not numbers (tested in their own files).
NOT_NUMERIC = {
    "read_cdm": "text input (tests/python/test_cdm.py fuzzes it)",
    "screen_tle": "TLE text input (tests/python/test_tle.py)",
    "conjunction_pc": "takes a Conjunction record (tests/python/test_conjunction.py)",
    "burn_plan": "takes burns only (covered through every `burns=` argument)",
    "equal_components_direction": "no arguments",
    "Conjunction": "a record read from a CDM (tests/python/test_cdm.py)",
    "ConjunctionObject": "a record read from a CDM (tests/python/test_cdm.py)",
}
#: Parameters whose default is kept (options that are flags or objects, not numbers).
FLAGS = {"full_output", "arccos_principal", "radial_impulse", "out_of_plane", "check_covariance",
         "names", "coplanar_tol", "keep_states", "name"}
INTEGER = {"starts", "start_samples", "mdot_samples", "duration_samples", "threads", "samples",
           "seed", "chunk_size", "truth_samples"}
ENUM = {"on", "frm", "to", "method", "model", "direction", "metric", "gravity"}


def _entry_points() -> List[Tuple[str, Callable]]:
    out = []
    for name in cwpy.__all__:
        obj = getattr(cwpy, name)
        if not callable(obj) or name in NOT_NUMERIC:
            continue
        validated = is_dataclass(obj) and "__post_init__" in vars(obj)  # a checked record
        if isinstance(obj, type) and ((is_dataclass(obj) and not validated)
                                      or issubclass(obj, (Warning, tuple))
                                      or not obj.__module__.startswith("cwpy")
                                      or obj.__module__ == "cwpy._core"):
            continue  # result records, warnings, bound enumerations and classes
        if not (name.startswith("integrate") or name == "verify_cam") or cwpy.HAS_CVODE:
            out.append((name, obj))
    # the public methods of the result objects that take arguments
    cmap = cwpy.collision_map(1.0, [0.0, 90.0], [45.0], [1000.0, 2000.0], N, 6598.0, threads=1)
    for name in dir(cmap):
        meth = getattr(cmap, name)
        if not name.startswith("_") and inspect.ismethod(meth) and _params(meth):
            out.append((f"CollisionMap.{name}", meth))
    return out


def _params(fn) -> List[inspect.Parameter]:
    return [p for p in inspect.signature(fn).parameters.values()
            if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD) and p.name not in FLAGS]


ENTRY_POINTS = _entry_points()


def _key(fname: str, pname: str) -> str:
    return SPECIAL.get((fname, pname), pname)


def _call(fn, kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # CwpyWarnings of a geometry are not the subject here
        return fn(**{k: v for k, v in kwargs.items() if v is not None})


def _baseline(fname: str, fn) -> Dict[str, Any]:
    params = _params(fn)
    keys = [p.name for p in params]
    cands = [VALID.get(_key(fname, p.name), [p.default]) for p in params]
    errors = []
    for combo in itertools.islice(itertools.product(*cands), 256):
        kwargs = dict(zip(keys, combo))
        if fname == "vehicle_mass" or fname == "closest_approach":
            kwargs["burns"] = [_burn()]
        try:
            _call(fn, kwargs)
            return kwargs
        except (TypeError, ValueError) as exc:
            errors.append(f"{exc}")
    raise AssertionError(f"{fname}: no valid call from VALID: {errors[:3]}")


def test_every_entry_point_is_covered():
    missing = {f"{f}({p.name})" for f, fn in ENTRY_POINTS for p in _params(fn)
               if _key(f, p.name) not in VALID}
    assert not missing, f"add values for these parameters to VALID: {sorted(missing)}"
    assert len(ENTRY_POINTS) >= 50


BASELINES = {f: _baseline(f, fn) for f, fn in ENTRY_POINTS}


def _numeric(v) -> bool:
    return isinstance(v, (float, int, np.ndarray, tuple, list)) and not isinstance(v, bool) and \
        np.asarray(v).dtype.kind in "fiu"


def _cases(kind: Callable[[str, Any], bool]):
    for f, fn in ENTRY_POINTS:
        for p, v in BASELINES[f].items():
            if v is not None and kind(p, v):
                yield pytest.param(fn, f, p, id=f"{f}-{p}")


NUMERIC_CASES = list(_cases(lambda p, v: p not in INTEGER and p not in ENUM and _numeric(v)))


def _names(msg: str, param: str) -> bool:
    """The message starts with the parameter (alone or in a list such as "t0, t1: ")."""
    head = msg.split(":", 1)[0]
    return param in [s.strip() for s in head.split(",")] or head.startswith(param)


def _complex(v):
    return np.asarray(v) + 1j


def _all_masked(v):
    a = np.asarray(v, dtype=float)
    return np.ma.masked if a.ndim == 0 else np.ma.array(a, mask=True)


def _one_masked(v):
    a = np.asarray(v, dtype=float)
    if a.ndim == 0:
        return np.ma.masked
    m = np.zeros(a.shape, bool)
    m.flat[0] = True
    return np.ma.array(a, mask=m)


@pytest.mark.parametrize("fn,fname,param", NUMERIC_CASES)
@pytest.mark.parametrize("bad", [_complex, lambda v: "1.5", lambda v: b"1.5",
                                 lambda v: [str(x) for x in np.ravel(v)]],
                         ids=["complex", "str", "bytes", "str-list"])
def test_complex_and_strings_are_type_errors(fn, fname, param, bad):
    kwargs = dict(BASELINES[fname], **{param: bad(BASELINES[fname][param])})
    with pytest.raises(TypeError) as info:
        _call(fn, kwargs)
    assert _names(str(info.value), param), str(info.value)


@pytest.mark.parametrize("fn,fname,param", NUMERIC_CASES)
@pytest.mark.parametrize("bad", [_all_masked, _one_masked], ids=["all", "one"])
def test_masked_elements_are_rejected(fn, fname, param, bad):
    kwargs = dict(BASELINES[fname], **{param: bad(BASELINES[fname][param])})
    with pytest.raises(ValueError) as info:
        _call(fn, kwargs)
    assert _names(str(info.value), param), str(info.value)


def _same(a, b) -> bool:
    if is_dataclass(a):
        return all(_same(getattr(a, f.name), getattr(b, f.name)) for f in fields(a) if f.compare)
    if isinstance(a, (tuple, list)) and not isinstance(a, str):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, (float, int, np.ndarray, np.generic)) and not isinstance(a, bool):
        return np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True)
    return type(a) is type(b)


#: The plain-array result of each entry point at its baseline, computed once for all its
#: parameters (the entry points are deterministic; the 3D Pc ones take seconds a call).
_PLAIN_RESULTS: dict = {}


@pytest.mark.parametrize("fn,fname,param", NUMERIC_CASES)
def test_unmasked_masked_arrays_equal_plain_arrays(fn, fname, param):
    base = BASELINES[fname]
    v = base[param]
    kwargs = dict(base, **{param: np.ma.array(np.asarray(v, dtype=float), mask=False)})
    if fname not in _PLAIN_RESULTS:
        _PLAIN_RESULTS[fname] = _call(fn, base)
    assert _same(_call(fn, kwargs), _PLAIN_RESULTS[fname])


def _finite(r) -> bool:
    """Every float of a result is finite (None and strings aside); a CollisionMap's invalid cases
    are NaN by design and flagged by its status."""
    if isinstance(r, cwpy.CollisionMap):
        ok = r.status == 0
        return math.isfinite(r.r0) and math.isfinite(r.R) and bool(np.isfinite(r.v0[ok]).all())
    if is_dataclass(r):
        return all(_finite(getattr(r, f.name)) for f in fields(r))
    if isinstance(r, (tuple, list)):
        return all(_finite(x) for x in r)
    if isinstance(r, (float, np.floating, np.ndarray)):
        return bool(np.isfinite(r).all())
    return True


#: NaN in, NaN out by design (total functions: docs/contract.md).
TOTAL = {"sici", "convert_frame", "eccentric_from_mean", "mean_from_eccentric", "true_from_eccentric",
         "eccentric_from_true", "true_from_mean", "mean_from_true"}


@pytest.mark.parametrize("fn,fname,param", [c for c in NUMERIC_CASES if c.values[1] not in TOTAL])
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf], ids=["nan", "inf", "-inf"])
def test_checked_functions_never_return_non_finite(fn, fname, param, bad):
    v = BASELINES[fname][param]
    a = np.array(v, dtype=float)
    a.flat[0] = bad
    kwargs = dict(BASELINES[fname], **{param: a if a.ndim else float(a)})
    try:
        r = _call(fn, kwargs)
    except ValueError as exc:
        assert ":" in str(exc), str(exc)
        return
    assert _finite(r), f"{fname}({param}={bad}) returned non-finite values"


INTEGER_CASES = list(_cases(lambda p, v: p in INTEGER))


@pytest.mark.parametrize("fn,fname,param", INTEGER_CASES)
@pytest.mark.parametrize("bad,exc", [(2.9, TypeError), (math.inf, TypeError), (math.nan, TypeError),
                                     ("8", TypeError), (True, TypeError), (8 + 0j, TypeError),
                                     (10 ** 30, ValueError), (-(10 ** 30), ValueError),
                                     (2 ** 31, ValueError)],
                         ids=["2.9", "inf", "nan", "str", "bool", "complex", "1e30", "-1e30", "2^31"])
def test_integer_arguments_get_named_errors(fn, fname, param, bad, exc):
    kwargs = dict(BASELINES[fname], **{param: bad})
    with pytest.raises(exc) as info:
        _call(fn, kwargs)
    assert _names(str(info.value), param), str(info.value)


@pytest.mark.parametrize("fn,fname,param", INTEGER_CASES)
def test_integral_floats_and_numpy_integers_are_integers(fn, fname, param):
    base = BASELINES[fname]
    for v in (np.int64(base[param]), float(base[param])):
        assert _same(_call(fn, dict(base, **{param: v})), _call(fn, base))


ENUM_CASES = list(_cases(lambda p, v: p in ENUM and isinstance(v, str)))


@pytest.mark.parametrize("fn,fname,param", ENUM_CASES)
@pytest.mark.parametrize("bad,exc", [(b"x", TypeError), (1.5, (TypeError, ValueError)), ("no-such-name", ValueError)],
                         ids=["bytes", "float", "unknown"])
def test_enumerations_get_named_errors(fn, fname, param, bad, exc):
    kwargs = dict(BASELINES[fname], **{param: bad if bad != b"x" else BASELINES[fname][param].encode()})
    with pytest.raises(exc) as info:
        _call(fn, kwargs)
    assert _names(str(info.value), param), str(info.value)


# ---- sequences and pairs (class 7) -------------------------------------------------------------

@pytest.mark.parametrize("kwargs,exc,prefix", [
    ({"hbr": (1,)}, TypeError, "hbr: "), ({"hbr": (1, 2, 3)}, TypeError, "hbr: "),
    ({"mdot_range": (0.02,)}, TypeError, "mdot_range: "),
    ({"mdot_range": (0.02, 0.03, 0.04)}, TypeError, "mdot_range: "),
    ({"window": (1.0,)}, TypeError, "window: "), ({"window": 5.0}, TypeError, "window: "),
])
def test_pairs_get_named_errors(kwargs, exc, prefix):
    base = dict(BASELINES["min_propellant_burn"], **kwargs)
    with pytest.raises(exc, match=f"^{prefix}"):
        _call(cwpy.min_propellant_burn, base)


@pytest.mark.parametrize("misses", [5.0, "1", [[1.0, 2.0]], [1 + 1j]])
def test_pareto_misses_is_a_sequence_of_distances(misses):
    base = dict(BASELINES["pareto_front"], misses=misses)
    with pytest.raises(TypeError, match="^misses: "):
        _call(cwpy.pareto_front, base)


# ---- class 5: results beyond the box computed, not overflowed ----------------------------------

@pytest.mark.parametrize("n,t", [(1e300, 100.0), (N, 1e12), (N, 3.3e17), (1.0, 1e300), (N, -7.7e15)])
def test_the_stm_at_huge_phases_is_that_of_the_exact_phase(n, t):
    """Phi(t) at phases n t from 1e9 to 1e302 rad against mpmath with the product n t exact and
    1200-bit trigonometry (the rounding error of fl(n t) is up to 1e286 rad there: a first-order
    correction in it gave entries of 1e285 and inf). Measured: 1.2e-15 relative."""
    mp = pytest.importorskip("mpmath")
    with mp.workprec(1200):
        x = mp.mpf(n) * mp.mpf(t)
        s, c, nn = mp.sin(x), mp.cos(x), mp.mpf(n)
        exact = {(0, 0): 4 - 3 * c, (3, 0): 3 * nn * s, (0, 3): s / nn, (3, 3): c,
                 (1, 0): 6 * (s - x), (2, 2): c, (5, 2): -nn * s, (1, 4): (4 * s - 3 * x) / nn,
                 (1, 3): -2 * (1 - c) / nn, (4, 3): -2 * s}
        exact = {k: float(v) for k, v in exact.items()}
    phi = cwpy.stm(t, n=n)
    column = cwpy.propagate(np.eye(6)[3], np.array([t, t]), n)[0]  # the batch path: Phi e_vx
    for (i, j), v in exact.items():
        assert phi[i, j] == pytest.approx(v, rel=4e-15, abs=1e-300), (i, j)
        if j == 3:
            assert column[i] == pytest.approx(v, rel=4e-15, abs=1e-300), i


def _stm_mp(mp, n, t):
    """Phi(t) in mpmath at the exact phase n t (the CW matrix written out)."""
    x, nn = mp.mpf(n) * mp.mpf(t), mp.mpf(n)
    s, c = mp.sin(x), mp.cos(x)
    phi = mp.zeros(6, 6)
    phi[0, 0], phi[0, 3], phi[0, 4] = 4 - 3 * c, s / nn, 2 * (1 - c) / nn
    phi[1, 0], phi[1, 1], phi[1, 3], phi[1, 4] = 6 * (s - x), 1, -2 * (1 - c) / nn, (4 * s - 3 * x) / nn
    phi[2, 2], phi[2, 5] = c, s / nn
    phi[3, 0], phi[3, 3], phi[3, 4] = 3 * nn * s, c, 2 * s
    phi[4, 0], phi[4, 3], phi[4, 4] = -6 * nn * (1 - c), -2 * s, 4 * c - 3
    phi[5, 2], phi[5, 5] = -nn * s, c
    return phi


@pytest.mark.parametrize("phase", [1e9, 1e12, 1e15])
def test_a_burn_seen_at_a_huge_phase_is_that_of_the_exact_phase(phase):
    """The response of a burn over [0, D] at a time T of phase n T up to 1e15 rad against mpmath:
    the state at the burn's end (an ordinary phase) coasted by the exact Phi(T - D), 2000-bit
    trigonometry (T a multiple of 4096 s, so T - D is exact). Measured: 5.6e-16 componentwise
    (1e9), 4.3e-16 (1e12), 2.2e-16 (1e15); the first-order phase correction the burn kernels keep
    (|n t| > ~1e8 rad) does not show."""
    mp = pytest.importorskip("mpmath")
    duration = 2048.0
    burn = cwpy.LinearMassBurn(start=0.0, duration=duration, m0=1000.0, mdot=0.1,
                               ve=[0.3, 3.0, -0.2], on="chief")
    t = float(np.round(phase / N / 4096.0) * 4096.0)
    at_end = cwpy.propagate(np.zeros(6), duration, N, burns=[burn])
    with mp.workprec(2000):
        exact = _stm_mp(mp, N, mp.mpf(t) - mp.mpf(duration)) * mp.matrix(at_end.tolist())
        exact = np.array([float(v) for v in exact])
    got = cwpy.propagate(np.zeros(6), t, N, burns=[burn])
    np.testing.assert_allclose(got, exact, rtol=4e-15, atol=0.0)


@pytest.mark.parametrize("call,prefix", [
    (lambda: cwpy.time_to_depletion(1.7e308, 0.0, 0.5), "m0: too large"),
    (lambda: cwpy.time_to_depletion(780.0, 700.0, 5e-324), "mdot: too small"),
    (lambda: cwpy.exhaust_velocity_from_isp(300.0, 1.7e308), "g0: too large"),
    (lambda: cwpy.exhaust_velocity_from_isp(1.7e308, 2.0), "isp: too large"),
    (lambda: cwpy.isp_from_exhaust_velocity(1.7e308), "ve: too large"),
    (lambda: cwpy.isp_from_exhaust_velocity(3.0, 5e-324), "g0: too small"),
], ids=["ttd-m0", "ttd-mdot", "ve-g0", "ve-isp", "isp-ve", "isp-g0"])
def test_a_rocket_relation_beyond_float64_names_the_input_out_of_range(call, prefix):
    with pytest.raises(ValueError, match=f"^{prefix}: "):
        call()


def test_a_rocket_relation_at_huge_masses_is_computed_when_representable():
    # exact: division and multiplication by powers of two
    assert cwpy.time_to_depletion(1.7e308, 0.0, 2.0) == 1.7e308 / 2.0
    assert cwpy.exhaust_velocity_from_isp(1.7e308, 0.5) == 1.7e308 / 2.0
    assert cwpy.isp_from_exhaust_velocity(1.7e308, 4.0) == 1.7e308 / 4.0
