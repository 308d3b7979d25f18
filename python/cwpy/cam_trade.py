"""The CAM lead-time trade ("earlier is cheaper"): the least-propellant CAM of :mod:`cwpy.cam` for a
burn starting exactly at each of several lead times before TCA.

Units: s, kg, km/s. The loop over lead times is in C++ (``include/cw/cam_trade.hpp``,
``_core.cam_trade``: one call, the GIL released, Ctrl-C honoured); each entry is the design of
:func:`cwpy.design_cam` with ``lead_time=(t, t)``.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Dict, List, Sequence, Tuple

import numpy as np

from . import _core
from ._checks import sequence as _sequence
from .cam import (PC_MARGIN, CamDesign, Vehicle, _core_keywords, _core_options, _core_problem,
                  _design_from, _readonly, _request)
from .conjunction import Conjunction

__all__ = ["CamTrade", "cam_trade"]


@dataclasses.dataclass(frozen=True)
class CamTrade:
    """Propellant against burn lead time ("earlier is cheaper"), one design per lead time.

    Infeasible lead times (``feasible`` False) carry their design's values: no burn (propellant
    and delta-v 0, the coast Pc; ``designs[i].best_pc`` is the lowest Pc reachable) and the
    budget-limited impulse (docs/cam.md). Every number is finite.

    Attributes
    ----------
    lead_time : ndarray
        Burn start, s before TCA.
    propellant : ndarray
        kg.
    delta_v : ndarray
        km/s.
    impulsive_delta_v : ndarray
        km/s, the impulsive limit at the same start (budget-limited where infeasible).
    pc_after : ndarray
    feasible : ndarray of bool
    designs : tuple of CamDesign
        The designs themselves. (Added.)
    """

    lead_time: np.ndarray
    propellant: np.ndarray
    delta_v: np.ndarray
    impulsive_delta_v: np.ndarray
    pc_after: np.ndarray
    feasible: np.ndarray
    designs: Tuple[CamDesign, ...] = ()

    def rows(self) -> List[Dict[str, Any]]:
        """One dict per lead time, keys with units."""
        return [{"lead_time_s": float(t), "propellant_kg": float(p), "delta_v_km_s": float(dv),
                 "impulsive_delta_v_km_s": float(iv), "pc_after": float(pc),
                 "feasible": bool(f)}
                for t, p, dv, iv, pc, f in zip(self.lead_time, self.propellant, self.delta_v,
                                               self.impulsive_delta_v, self.pc_after,
                                               self.feasible)]

    def to_dict(self) -> Dict[str, Any]:
        """JSON-able (nan as None)."""
        return {"rows": [{k: (None if isinstance(v, float) and not math.isfinite(v) else v)
                          for k, v in row.items()} for row in self.rows()]}


def cam_trade(conj: Conjunction, vehicle: Vehicle, lead_times: Sequence[float],
              pc_max: float = 1e-4, *, hbr: Any = None, margin: float = 60.0,
              direction: Any = "free", method: str = "foster", pc_margin: float = PC_MARGIN,
              model: Any = "auto", **search: int) -> CamTrade:
    """The least-propellant CAM for burns starting exactly at each lead time.

    Parameters
    ----------
    conj : Conjunction
    vehicle : Vehicle
    lead_times : sequence of float
        Burn starts, s before TCA (each > margin).
    pc_max : float, optional
    hbr, margin, direction, method, pc_margin, model, **search
        As :func:`cwpy.design_cam` (``lead_time`` is set from ``lead_times``).

    Returns
    -------
    CamTrade

    Raises
    ------
    ValueError
        As :func:`cwpy.design_cam`; ``lead_times`` naming a start not more than ``margin`` s
        before TCA.
    KeyboardInterrupt
        On Ctrl-C (no partial result).
    """
    if "lead_time" in search:
        raise ValueError("lead_time: cam_trade sets it from lead_times")
    req = _request(conj, vehicle, pc_max, hbr, margin, direction, method, pc_margin, search,
                   model)
    leads = np.ascontiguousarray(_sequence(lead_times, "lead_times", "lead times, s before TCA"),
                                 dtype=float)
    plans = _core.cam_trade(*_core_problem(req), leads, *_core_options(req),
                            **_core_keywords(req), model=req.enc.get("ss"))
    designs = tuple(_design_from(d, req) for d in plans)
    return CamTrade(
        lead_time=_readonly(leads),
        propellant=_readonly([d.propellant for d in designs]),
        delta_v=_readonly([d.delta_v for d in designs]),
        impulsive_delta_v=_readonly([d.impulsive.delta_v for d in designs]),
        pc_after=_readonly([d.pc_after for d in designs]),
        feasible=np.array([d.feasible for d in designs], dtype=bool), designs=designs)
