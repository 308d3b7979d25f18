"""Warnings of cwpy: results that are computed but not to be trusted as they stand.

Every warning is a :class:`CwpyWarning` (a ``UserWarning``), so ``warnings.simplefilter("error",
cwpy.CwpyWarning)`` turns them all into exceptions (the CLI's ``--strict``). The bounds below are
stated in docs/contract.md ("Warnings") together with how they were measured.

:class:`LinearizationWarning`
    The trajectory leaves the region where the linear Clohessy-Wiltshire model is accurate:
    ``(r_max / R)^2 > RANGE_RATIO_MAX`` (the dissertation's check (110)) or
    ``2 y_max / R > RADIAL_RATIO_MAX`` (its expansion check, Tables 3-4; ``y_max`` the largest
    radial coordinate), ``R`` the chief's orbit radius. Measured against the nonlinear two-body
    truth (CVODE, ``cwpy.integrate(model="nonlinear")``) on 84 collision geometries at 220 km
    (r0 = 1 .. 300 km, t_c = 1200 .. 5200 s): the largest position error of the linear model
    over ``[0, t_c]`` is at most ``15 (r_max / R) r_max`` (median 4.6). At the bound
    ``(r_max / R)^2 = 1e-4`` (``r_max = R / 100``, 66 km at 220 km) that is 15 % of ``r_max``:
    past it the linear model may be off by more than 15 % of the distances it reports.
    ``y_max <= r_max``, so the radial bound ``2 y_max / R = 2e-2`` is the same distance
    ``R / 100`` in the radial direction alone.
:class:`IllConditionedWarning`
    The targeting solve (collision velocity, ``cw::targeting_solve``) is close to a singular
    time (whole periods; half periods out of plane): its reciprocal condition number, from the
    C++ core, is below ``RCOND_MIN`` = 1e-2. ``1 / rcond`` is the relative sensitivity of
    ``|v0|`` to the transfer time (measured: ``rcond |d ln V0 / d ln t|`` = 0.98 .. 1.00 near
    half a period), so a relative error of ``t_c`` is amplified more than a hundredfold.
"""

from __future__ import annotations

import warnings

from . import _core

__all__ = ["CwpyWarning", "LinearizationWarning", "IllConditionedWarning", "RANGE_RATIO_MAX",
           "RADIAL_RATIO_MAX", "RCOND_MIN", "LINEAR_ERROR_FACTOR", "check_linearization",
           "check_conditioning"]


class CwpyWarning(UserWarning):
    """Base class of the warnings cwpy raises (filter this one to catch them all)."""


class LinearizationWarning(CwpyWarning):
    """The linear CW model is outside its measured accuracy bound (see the module docstring)."""


class IllConditionedWarning(CwpyWarning):
    """A targeting solve is near a singular time (see the module docstring)."""


#: Bound on the dissertation's check (110), ``(r_max / R)^2``.
RANGE_RATIO_MAX = 1e-4
#: Bound on the expansion check of Tables 3-4, ``2 y_max / R``.
RADIAL_RATIO_MAX = 2e-2
#: Bound on the reciprocal condition number of the targeting solve (``cw::kIllConditionedRcond``).
RCOND_MIN = float(_core.ILL_CONDITIONED_RCOND)
#: Measured envelope of the linear model's error: ``max |r_CW - r_true| <= k (r_max / R) r_max``.
LINEAR_ERROR_FACTOR = 15.0


def check_linearization(r_max: float, y_max: float, R: float, where: str,
                        stacklevel: int = 3) -> bool:
    """Warn (:class:`LinearizationWarning`) when ``(r_max/R)^2`` or ``2 y_max/R`` cross their
    bounds; ``where`` names the trajectory in the message. Returns True when it warned."""
    range_ratio = (r_max / R) ** 2
    radial_ratio = 2.0 * y_max / R
    if not (range_ratio > RANGE_RATIO_MAX or radial_ratio > RADIAL_RATIO_MAX):
        return False
    error = LINEAR_ERROR_FACTOR * r_max / R * r_max
    if error < r_max:
        meaning = (f"the CW positions may be off by up to {error:.3g} km "
                   f"({100.0 * error / r_max:.2g} % of r_max)")
    else:
        meaning = (f"the measured error envelope {LINEAR_ERROR_FACTOR:g} (r_max/R) r_max exceeds "
                   "r_max: the CW trajectory is not a model of the true motion")
    warnings.warn(
        f"{where}: outside the linear model's accuracy bound: (r_max/R)^2 = {range_ratio:.3g} "
        f"(bound {RANGE_RATIO_MAX:g}), 2 y_max/R = {radial_ratio:.3g} (bound "
        f"{RADIAL_RATIO_MAX:g}); r_max = {r_max:.4g} km, R = {R:.6g} km: {meaning}",
        LinearizationWarning, stacklevel=stacklevel)
    return True


def check_conditioning(rcond: float, t: float, where: str, stacklevel: int = 3) -> bool:
    """Warn (:class:`IllConditionedWarning`) when the targeting solve's ``rcond`` (from the C++
    core) is below :data:`RCOND_MIN`. Returns True when it warned."""
    if not rcond < RCOND_MIN:
        return False
    warnings.warn(
        f"{where}: ill-conditioned targeting at t = {t:.6g} s (near a whole or half period): "
        f"rcond = {rcond:.3g} < {RCOND_MIN:g}, a relative error of t is amplified "
        f"{1.0 / rcond:.3g}x in the velocity; choose another time", IllConditionedWarning,
        stacklevel=stacklevel)
    return True
