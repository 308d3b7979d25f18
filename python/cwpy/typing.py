"""Types of cwpy's public API, for annotating code that calls it (like :mod:`numpy.typing`).

Every enumeration-like string parameter of cwpy is one of the ``Literal`` types below
(``...Name``), so a type checker (mypy, pyright) rejects a misspelt name before the call raises
``ValueError``. The runtime tuples of names (``cwpy.FRAMES``, the keys of ``cwpy.DIRECTIONS``
...) are the same lists.

Examples
--------
>>> from cwpy.typing import FrameName
>>> def to_lvlh(x, frame: FrameName = "rsw"):
...     return cwpy.convert_frame(x, frame, "lvlh")
"""

from typing import TYPE_CHECKING, Any, Literal, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import _core

if TYPE_CHECKING:
    from .burns import ConstantAccelerationBurn, ExponentialMassBurn, LinearMassBurn

__all__ = ["FloatArray", "Scalar", "Vector", "FrameName", "ThrusterName", "CvodeMethodName",
           "ReferenceModelName", "EccentricModelName", "DirectionName", "MissMetricName",
           "PcMethodName", "Burn", "Burns", "ScenarioName", "VehicleName", "ThrusterArg",
           "DirectionArg", "MissMetricArg", "PcMethodArg", "CvodeMethodArg", "ReferenceModelArg",
           "EccentricModelArg"]

#: What every array-returning function of cwpy returns: a float64 ndarray.
FloatArray = npt.NDArray[np.float64]

#: A real number: a Python float or int, or a numpy scalar (``np.float32(1)``, ``np.mean(a)``).
#: Arrays, even of one element, are not scalars.
Scalar = Union[float, np.floating[Any], np.integer[Any]]

#: A 3-vector given as a sequence of numbers or an array (not a string, unlike ``ArrayLike``).
Vector = Union[Sequence[float], npt.NDArray[Any]]

#: Rotating frames: ``"rsw"`` (x radial, y along-track, z normal), ``"cw1960"`` (the
#: dissertation's), ``"lvlh"`` (CCSDS).
FrameName = Literal["rsw", "cw1960", "lvlh"]

#: Which object of the pair carries the thruster (the relative state is deputy minus chief).
ThrusterName = Literal["chief", "deputy"]

#: CVODE's linear multistep family.
CvodeMethodName = Literal["adams", "bdf"]

#: Dynamics of :func:`cwpy.integrate`: the linear CW equations or full two-body gravity.
ReferenceModelName = Literal["linear", "nonlinear"]

#: Dynamics of :func:`cwpy.integrate_eccentric`: linearized about the Keplerian chief, or two-body.
EccentricModelName = Literal["linear", "nonlinear"]

#: How the maneuver design chooses the thrust direction (:data:`cwpy.DIRECTIONS`).
DirectionName = Literal["free", "radial", "along-track", "normal", "best-axis", "equal"]

#: The miss a required miss constrains (:data:`cwpy.METRICS`): ``|r(t_c)|``, its part in the
#: encounter plane, or the certified closest approach over the window (the default).
MissMetricName = Literal["tc", "encounter-plane", "closest-approach"]

#: Short-term encounter collision-probability method.
PcMethodName = Literal["foster", "chan"]

#: One thrust arc.
Burn = Union["LinearMassBurn", "ExponentialMassBurn", "ConstantAccelerationBurn"]

#: What a ``burns`` parameter takes: one thrust arc or a sequence of them, sorted by start.
Burns = Union[Burn, Sequence[Burn]]

#: The dissertation's scenario presets (:data:`cwpy.scenarios.SCENARIOS`).
ScenarioName = Literal["leo220", "leo220-ve1.7", "leo700-r100", "leo700-r300", "leo700-r500"]

#: The dissertation's vehicles (:data:`cwpy.scenarios.VEHICLES`).
VehicleName = Literal["Marte 1M", "Sputnik 22", "Mariner 3", "Zond 3", "Mariner 6", "Voyager 1",
                      "SOHO", "MAVEN", "SCD-1", "CBERS 2B"]

# What the parameters take: the name, or the bound enumeration member (cwpy.Thruster.CHIEF, ...).
ThrusterArg = Union[ThrusterName, _core.Thruster]
DirectionArg = Union[DirectionName, _core.DirectionMode]
MissMetricArg = Union[MissMetricName, _core.MissMetric]
PcMethodArg = Union[PcMethodName, _core.PcMethod]
CvodeMethodArg = Union[CvodeMethodName, _core.CvodeMethod]
ReferenceModelArg = Union[ReferenceModelName, _core.Model]
EccentricModelArg = Union[EccentricModelName, _core.Model]
