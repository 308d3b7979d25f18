"""Alfano (2009) test cases 1-12 as cwpy.Conjunction objects, with their published Pc values.

The data (tests/data/alfano_2009_cases.txt, written by tests/data/gen_alfano_2009.py from NASA's
CARA Analysis Tools) give both objects' ECI states and 6x6 ECI covariances at TCA in m and s; the
conjunction carries them in km and each object's RTN covariance (the CDM convention), so
``cwpy.conjunction_pc`` rotates them back exactly as it does a CDM's.
"""

from __future__ import annotations

import dataclasses
import datetime as dt
from pathlib import Path
from typing import Dict

import numpy as np

import cwpy
from cwpy.conjunction import ConjunctionObject, rtn_basis

DATA = Path(__file__).resolve().parent.parent / "data" / "alfano_2009_cases.txt"


@dataclasses.dataclass(frozen=True)
class AlfanoCase:
    """One test case: the conjunction, the +- time bound of its encounter segment and the
    published values (CARA csv / supplementary data columns of the same names)."""

    case: int
    conjunction: cwpy.Conjunction
    final_time: float      # s: the encounter segment is (-final_time, final_time) about TCA
    a09_pc_mc: float       # Alfano's 1e8-sample two-body Monte Carlo
    cara_pc_2d: float      # CARA Pc2D_Foster (nan for case 12: zero relative velocity)
    cara_pc_3d: float      # CARA Pc3D_Hall (Hall 2021 3D-Nc)
    cara_pc_mc: float      # CARA 1e8-sample two-body Monte Carlo
    cara_interval_95: tuple
    cara_hits: int
    cara_trials: int

    @property
    def window(self) -> tuple:
        return (-self.final_time, self.final_time)


def remediated(cov: np.ndarray) -> np.ndarray:
    """The symmetric part of ``cov`` with the negative eigenvalues of its correlation matrix set to
    zero. Case 6's published ECI covariances are asymmetric (|C - C^T| up to 1.2e-3 m^2) and their
    their symmetric part is indefinite (correlation eigenvalue -1.8e-5); CARA clips eigenvalues
    the same way before its Pc (its covariance remediation). Other cases: a no-op to rounding."""
    c = 0.5 * (cov + cov.T)
    d = np.sqrt(np.diag(c))
    w, v = np.linalg.eigh(c / np.outer(d, d))
    return np.outer(d, d) * ((v * np.maximum(w, 0.0)) @ v.T)


def _object(name: str, values: np.ndarray) -> ConjunctionObject:
    state = values[:6] / 1e3
    cov_eci = remediated(values[6:].reshape(6, 6)) / 1e6
    q = rtn_basis(state[:3], state[3:])
    g = np.zeros((6, 6))
    g[:3, :3] = g[3:, 3:] = q
    cov = g.T @ cov_eci @ g
    return ConjunctionObject(name=name, designator=name, frame="EME2000", state=state,
                             covariance=0.5 * (cov + cov.T), covariance_method="CALCULATED")


def load() -> Dict[int, AlfanoCase]:
    """Every case, by number."""
    cases = {}
    for line in DATA.read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        k = int(f[0])
        nums = np.array([float(x) for x in f[11:]])
        o1, o2 = _object(f"A09-{k}-1", nums[:42]), _object(f"A09-{k}-2", nums[42:])
        d = o2.state - o1.state
        q = rtn_basis(o1.state[:3], o1.state[3:])
        rel = np.concatenate([q.T @ d[:3], q.T @ d[3:]])
        conj = cwpy.Conjunction(tca=dt.datetime(2000, 1, 1, tzinfo=dt.timezone.utc),
                                miss_distance=float(np.linalg.norm(d[:3])),
                                relative_speed=float(np.linalg.norm(d[3:])), relative_state=rel,
                                object1=o1, object2=o2, hbr=float(f[1]) / 1e3,
                                message_id=f"A09_case_{k:02d}", source=str(DATA))
        cases[k] = AlfanoCase(case=k, conjunction=conj, final_time=float(f[2]),
                              a09_pc_mc=float(f[3]), cara_pc_2d=float(f[4]),
                              cara_pc_3d=float(f[5]), cara_pc_mc=float(f[6]),
                              cara_interval_95=(float(f[7]), float(f[8])), cara_hits=int(f[9]),
                              cara_trials=int(f[10]))
    return cases
