"""The maneuvering vehicle of a collision-avoidance maneuver (object 1): a linear-mass engine.

Units: kg, km/s, kg/s; Isp in s (g0 = 9.80665 m/s^2). The C++ side is cw::ManeuverVehicle
(include/cw/maneuver.hpp), filled by :func:`cwpy.design_cam` with the chief thrusting.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Dict, Optional, Tuple

from ._checks import pair as _pair, scalar as _num
from ._core import G0
from .scenarios import vehicle as _catalog_vehicle

__all__ = ["Vehicle"]


@dataclasses.dataclass(frozen=True)
class Vehicle:
    """The maneuvering vehicle (object 1): a linear-mass engine.

    Attributes
    ----------
    m0 : float
        Total mass now, kg.
    dry_mass : float
        Mass with no propellant, kg (0 < dry_mass < m0).
    ve : float
        Exhaust speed, km/s.
    mdot_range : tuple of float
        (lo, hi) mass flow, kg/s; lo == hi for a fixed flow.
    name : str
    """

    m0: float
    dry_mass: float
    ve: float
    mdot_range: Tuple[float, float]
    name: str = ""

    def __post_init__(self) -> None:
        for name in ("m0", "dry_mass", "ve"):
            object.__setattr__(self, name, _num(getattr(self, name), name))
        lo, hi = _pair(self.mdot_range, "mdot_range", "a pair (lo, hi) of mass flows, kg/s")
        lo, hi = _num(lo, "mdot_range"), _num(hi, "mdot_range")
        object.__setattr__(self, "mdot_range", (lo, hi))
        if not (math.isfinite(self.m0) and self.m0 > 0.0):
            raise ValueError("m0: vehicle mass must be finite and > 0 (kg)")
        if not (math.isfinite(self.dry_mass) and 0.0 < self.dry_mass < self.m0):
            raise ValueError("dry_mass: must be finite with 0 < dry_mass < m0 (kg)")
        if not (math.isfinite(self.ve) and self.ve > 0.0):
            raise ValueError("ve: exhaust speed must be finite and > 0 (km/s)")
        if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 < lo <= hi):
            raise ValueError("mdot_range: need finite 0 < lo <= hi (kg/s)")

    @classmethod
    def from_isp(cls, m0: float, dry_mass: float, isp: float, mdot_range: Tuple[float, float],
                 name: str = "") -> "Vehicle":
        """From the specific impulse ``isp`` (s): ve = isp g0, g0 = 9.80665 m/s^2 (km/s out)."""
        return cls(_num(m0, "m0"), _num(dry_mass, "dry_mass"), _num(isp, "isp") * G0, mdot_range,
                   name)

    @classmethod
    def from_catalog(cls, name: str, ve: float = 0.5, mdot: Optional[float] = None) -> "Vehicle":
        """A vehicle of the dissertation's catalog (:data:`cwpy.scenarios.VEHICLES`).

        Parameters
        ----------
        name : str
            E.g. ``"SCD-1"``.
        ve : float, optional
            Exhaust speed, km/s (the dissertation's 0.5).
        mdot : float, optional
            Fixed mass flow, kg/s; default Table 9's flow for the vehicle (700 km study).
        """
        v = _catalog_vehicle(name)  # type: ignore[arg-type]
        if mdot is None:
            from .scenarios import SCENARIOS
            mdot = SCENARIOS["leo700-r300"].mdot[v.name]
        return cls(v.m0, v.dry_mass, float(ve), (float(mdot), float(mdot)), v.name)

    def to_dict(self) -> Dict[str, Any]:
        """JSON-able, keys with units."""
        return {"name": self.name, "m0_kg": self.m0, "dry_mass_kg": self.dry_mass,
                "ve_km_s": self.ve, "mdot_range_kg_s": list(self.mdot_range)}
