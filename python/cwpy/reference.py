"""The numerical reference (binding ``wrap_reference.cpp``, headers ``cw/reference_integrator.hpp``, ``cw/reference_burn_plan.hpp``):
SUNDIALS CVODE integration of the relative motion, linear or nonlinear, with thrust arcs.
Frame RSW; km, s, kg, km/s, rad/s."""

from __future__ import annotations

from typing import Optional

from numpy.typing import ArrayLike

from . import _core
from ._deprecation import old_spellings, warn as _warn
from ._checks import enum as _enum, f64 as _f64, scalar as _scalar
from ._core import HAS_CVODE, MU_EARTH
from .typing import Burns, CvodeMethodArg, FloatArray, ReferenceModelArg, Scalar

#: CVODE multistep family (``cw::reference::Method``); also "adams" / "bdf".
CvodeMethod = _core.CvodeMethod
#: Dynamics of the CVODE reference (``cw::reference::Model``); also "linear" / "nonlinear" (and
#: "linear" / "nonlinear" for :func:`cwpy.integrate_eccentric`).
Model = _core.Model

__all__ = ["CvodeMethod", "Model", "integrate", "integrate_j2"]


@old_spellings(renamed={"times": "t", "R": "a"})
def integrate(x0: ArrayLike, t: ArrayLike, n: Scalar, t0: Scalar = 0.0, rtol: Scalar = 1e-13,
              atol_position: Scalar = 1e-15, atol_velocity: Scalar = 1e-18,
              method: CvodeMethodArg = "adams", burns: Optional[Burns] = None,
              model: ReferenceModelArg = "linear", a: Optional[Scalar] = None,
              mu: Scalar = MU_EARTH, atol_mass: Scalar = 1e-12) -> FloatArray:
    """Numerical reference: integrate the relative motion with SUNDIALS CVODE.

    Parameters
    ----------
    x0 : array_like, shape (6,)
        State at ``t0`` (deputy minus chief), km and km/s.
    t : array_like, shape (N,)
        Output times (formerly ``times``), s, sorted in the direction of integration (all >= t0 or all <= t0). The
        result at each time is the integrator's own solution there (dense output at exactly
        these times, not an interpolant).
    n : float
        Mean motion, rad/s.
    t0 : float, optional
        Initial time, s, on the burns' time axis.
    rtol, atol_position, atol_velocity : float, optional
        CVODE tolerances (relative; absolute in km and km/s).
    method : {"adams", "bdf"} or CvodeMethod, optional
        Linear multistep family.
    burns : burn or sequence of burns, optional
        Thrust arcs, as for :func:`propagate`. The integrator carries the mass as a state and
        applies ``sgn ve mdot / m`` with the *integrated* mass (burnout when it reaches the dry
        mass), so it checks the closed forms independently.
    model : {"linear", "nonlinear"} or Model, optional
        ``"linear"``: the linear Clohessy-Wiltshire equations (formerly ``"cw"``, still accepted
        with a DeprecationWarning). ``"nonlinear"``: both objects move under full two-body
        gravity ``mu`` (each with its own thrust), described in the frame rotating uniformly with
        the unperturbed circular reference orbit of radius ``a``; the chief starts on that orbit
        at ``t0``; the result is deputy minus chief in that frame (the "truth" the CW model
        linearizes; differences scale like ``|r|^2 / a``).
    a : float, optional
        Reference-orbit radius, km (``"nonlinear"`` only; formerly ``R``). Default
        ``(mu / n^2)^(1/3)``; if given it must satisfy ``n^2 a^3 = mu`` to 1e-9.
    mu : float, optional
        Gravitational parameter, km^3/s^2 (``"nonlinear"`` only).
    atol_mass : float, optional
        Absolute tolerance on the integrated mass, kg.

    Returns
    -------
    ndarray, shape (N, 6)

    Raises
    ------
    RuntimeError
        When the extension was built without SUNDIALS (``cwpy.HAS_CVODE`` is False).
    """
    if not HAS_CVODE:
        raise RuntimeError("integrate: cwpy was built without SUNDIALS CVODE (cwpy.HAS_CVODE is False)")
    tt = _f64(t, "t")
    if tt.ndim == 0:
        tt = tt.reshape(1)
    # every argument is converted, also those the chosen path does not read
    x, nn, t0f = _f64(x0, "x0"), _scalar(n, "n"), _scalar(t0, "t0")
    tol = (_scalar(rtol, "rtol"), _scalar(atol_position, "atol_position"),
           _scalar(atol_velocity, "atol_velocity"))
    mass_tol, mu_f = _scalar(atol_mass, "atol_mass"), _scalar(mu, "mu")
    a_f = 0.0 if a is None else _scalar(a, "a")
    _enum(method, "method", CvodeMethod, parse=False)
    _enum(model, "model", Model, parse=False)
    if isinstance(model, str) and model == "cw":
        _warn('integrate(model="cw") is deprecated: use model="linear"')
        model = "linear"
    # the core's name of the linear model is "cw"
    core_model = "cw" if isinstance(model, str) and model == "linear" else model
    coast_cw = core_model is _core.Model.CLOHESSY_WILTSHIRE or core_model == "cw"
    if burns is not None or not coast_cw:
        states, _ = _core.integrate_burns(x, tt, nn, t0f, burns, *tol, mass_tol, method,
                                          core_model, a_f, mu_f)
        return states
    return _core.integrate(x, tt, nn, t0f, *tol, method)


def integrate_j2(x0: ArrayLike, t: ArrayLike, n: Scalar, inclination: Scalar, t0: Scalar = 0.0,
                 burns: Optional[Burns] = None, mass0: Scalar = 1.0, raan: Scalar = 0.0,
                 argument_of_latitude: Scalar = 0.0, j2: Scalar = _core.J2_EARTH,
                 j3: Scalar = 0.0, j4: Scalar = 0.0, body_radius: Scalar = _core.R_EARTH,
                 a: Optional[Scalar] = None, mu: Scalar = MU_EARTH, rtol: Scalar = 1e-13,
                 atol_position: Scalar = 1e-15, atol_velocity: Scalar = 1e-18,
                 atol_mass: Scalar = 1e-12, method: CvodeMethodArg = "adams",
                 chief_speed: Scalar = 0.0) -> FloatArray:
    """J2 truth: both objects under point mass + zonal J2 (J3, J4 optional), integrated by CVODE.

    Both objects are propagated in the body-centred inertial frame (z along the pole); the chief
    starts on the circular Keplerian orbit of radius ``a`` with the given inclination, node and
    argument of latitude, and the result is deputy minus chief in the chief's own RSW frame
    (velocities relative to that rotating frame), the state the CW and Schweighart-Sedwick models
    approximate (``cw::reference::Model::kZonal``).

    Parameters
    ----------
    x0 : array_like, shape (6,)
        Relative state at ``t0`` (deputy minus chief, chief RSW), km and km/s.
    t : array_like, shape (N,)
        Output times, s, sorted in the direction of integration.
    n : float
        Mean motion ``sqrt(mu / a^3)`` of the chief's initial orbit, rad/s (gives ``a``).
    inclination : float
        Chief inclination at ``t0``, rad.
    t0 : float, optional
        Initial time, s, on the burns' time axis.
    burns : burn or sequence of burns, optional
        Thrust arcs, as for :func:`integrate` (mass as a state, thrust in the chief's RSW axes).
    mass0 : float, optional
        Vehicle mass for a coast, kg (with burns the burns' own mass is used).
    raan, argument_of_latitude : float, optional
        Chief node and argument of latitude at ``t0``, rad.
    j2, j3, j4 : float, optional
        Zonal coefficients (Earth: ``J2_EARTH``, -2.53265649e-6, -1.61962159e-6); 0 leaves one out.
    body_radius : float, optional
        Equatorial radius of the body, km.
    a, mu : float, optional
        Chief orbit radius (km; default ``(mu / n^2)^(1/3)``) and gravitational parameter.
    rtol, atol_position, atol_velocity, atol_mass : float, optional
        CVODE tolerances.
    method : {"adams", "bdf"} or CvodeMethod, optional
        Linear multistep family.
    chief_speed : float, optional
        Chief speed at ``t0``, km/s (along-track); 0: the Keplerian ``sqrt(mu / a)``. The
        Schweighart-Sedwick reference orbit is ``a * model.n * model.c``.

    Returns
    -------
    ndarray, shape (N, 6)

    Raises
    ------
    RuntimeError
        When the extension was built without SUNDIALS.
    ValueError
        On an invalid parameter (the message names it).
    """
    if not HAS_CVODE:
        raise RuntimeError("integrate_j2: cwpy was built without SUNDIALS CVODE (cwpy.HAS_CVODE is False)")
    tt = _f64(t, "t")
    if tt.ndim == 0:
        tt = tt.reshape(1)
    _enum(method, "method", CvodeMethod, parse=False)
    states, _ = _core.integrate_zonal(
        _f64(x0, "x0"), tt, _scalar(n, "n"), _scalar(t0, "t0"), burns, _scalar(mass0, "mass0"),
        _scalar(rtol, "rtol"), _scalar(atol_position, "atol_position"),
        _scalar(atol_velocity, "atol_velocity"), _scalar(atol_mass, "atol_mass"), method,
        0.0 if a is None else _scalar(a, "a"), _scalar(mu, "mu"), _scalar(j2, "j2"),
        _scalar(j3, "j3"), _scalar(j4, "j4"), _scalar(body_radius, "body_radius"),
        _scalar(inclination, "inclination"), _scalar(raan, "raan"),
        _scalar(argument_of_latitude, "argument_of_latitude"), _scalar(chief_speed, "chief_speed"))
    return states
