"""Figures of a collision-avoidance maneuver (`cwpy cam`), as PNG files (matplotlib, Agg backend):
the encounter plane (B-plane) with the combined covariance ellipse, the miss before and after the
burn and the hard-body circle; and the trade of propellant and delta-v against the lead time,
finite burn beside the impulsive limit.

matplotlib is imported only when a function here is called (the ``plot`` extra). Every function
writes one PNG and returns its path. Inputs in km, s, kg, km/s; the figures in m, min, m/s.
"""

from __future__ import annotations

from typing import Optional, Sequence, Tuple

import numpy as np
from numpy.typing import ArrayLike

from .plotting import _plt, _save, _set_title

__all__ = ["encounter_plane", "cam_trade", "covariance_ellipse"]


def covariance_ellipse(cov: ArrayLike, k: float = 1.0, points: int = 241) -> np.ndarray:
    """Points (points, 2) of the k-sigma ellipse x^T C^-1 x = k^2 of a 2x2 covariance C, about 0.

    The ellipse is the image of the circle of radius k under the symmetric square root of C
    (eigenvectors V, eigenvalues w: C^1/2 = V diag(sqrt w) V^T).
    """
    c = np.asarray(cov, dtype=float)
    if c.shape != (2, 2):
        raise ValueError(f"cov: expected shape (2, 2), got {c.shape}")
    w, v = np.linalg.eigh(0.5 * (c + c.T))
    if not w[0] > 0.0:
        raise ValueError("cov: must be positive definite")
    a = np.linspace(0.0, 2.0 * np.pi, points)
    circle = k * np.stack([np.cos(a), np.sin(a)])
    out: np.ndarray = (v @ np.diag(np.sqrt(w)) @ v.T @ circle).T
    return out


def encounter_plane(path: str, covariance: ArrayLike, miss_before: ArrayLike,
                    miss_after: Optional[ArrayLike], hbr: float, *,
                    pc_before: Optional[float] = None, pc_after: Optional[float] = None,
                    sigmas: Sequence[float] = (1.0, 2.0, 3.0), title: str = "") -> str:
    """The encounter plane at TCA, centred on object 1, in metres.

    Object 2's position relative to object 1 before (and after) the burn is a point; about each,
    the combined covariance's 1, 2, 3-sigma ellipses (the same covariance: a deterministic burn
    does not change it); the hard-body circle of radius ``hbr`` at the origin. The Pc is the
    density of the ellipse's Gaussian integrated over that circle.

    Parameters
    ----------
    path : str
        PNG to write.
    covariance : array_like, shape (2, 2)
        Combined position covariance in the encounter plane, km^2.
    miss_before, miss_after : array_like, shape (2,)
        The miss vectors in the plane's axes, km (``miss_after`` None: no burn).
    hbr : float
        Combined hard-body radius, km.
    pc_before, pc_after : float, optional
        For the legend.
    sigmas : sequence of float
        The ellipses drawn.
    title : str
    """
    plt = _plt()
    c = np.asarray(covariance, dtype=float) * 1e6
    fig, ax = plt.subplots(figsize=(7.5, 8.0))
    cases = [("before", np.asarray(miss_before, dtype=float) * 1e3, pc_before, "tab:red")]
    if miss_after is not None:
        cases.append(("after", np.asarray(miss_after, dtype=float) * 1e3, pc_after, "tab:blue"))
    for name, m, pc, color in cases:
        label = f"miss {name} the burn: {np.linalg.norm(m):.1f} m" + (
            "" if pc is None else f", Pc {pc:.2e}")
        ax.plot(*m, "o", color=color, ms=6, label=label, zorder=3)
        for k, ls in zip(sigmas, ("-", "--", ":", "-.")):
            e = covariance_ellipse(c, k) + m
            ax.plot(e[:, 0], e[:, 1], ls, color=color, lw=1.1,
                    label=f"{k:g}-sigma combined covariance" if name == "before" else None)
    if miss_after is not None:
        a, b = cases[0][1], cases[1][1]
        ax.annotate("", xy=b, xytext=a, arrowprops=dict(arrowstyle="->", color="gray"))
    r = hbr * 1e3
    t = np.linspace(0.0, 2.0 * np.pi, 181)
    ax.fill(r * np.cos(t), r * np.sin(t), color="black", alpha=0.35,
            label=f"hard-body radius {r:g} m (object 1 at the origin)")
    ax.plot(0.0, 0.0, "k+", ms=8)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("encounter-plane axis 1 (m)")
    ax.set_ylabel("encounter-plane axis 2 (m)")
    ax.grid(True, alpha=0.3)
    # below the axes: the ellipses fill the plot, a legend inside would hide them
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2)
    _set_title(ax, "Encounter plane" + (f": {title}" if title else ""))
    fig.tight_layout()
    return _save(fig, path)


def cam_trade(path: str, lead_time: ArrayLike, propellant: ArrayLike, delta_v: ArrayLike,
              impulsive_propellant: ArrayLike, impulsive_delta_v: ArrayLike, *,
              design: Optional[Tuple[float, float, float]] = None, title: str = "") -> str:
    """Propellant (top) and delta-v (bottom) against the burn's lead time, finite burn beside the
    impulsive limit ("earlier is cheaper").

    Parameters
    ----------
    path : str
        PNG to write.
    lead_time : array_like
        Burn start, s before TCA.
    propellant, delta_v : array_like
        The finite burn's, kg and km/s (nan where infeasible: a gap).
    impulsive_propellant, impulsive_delta_v : array_like
        The same problem with one impulse, kg and km/s.
    design : (lead time s, propellant kg, delta-v km/s), optional
        The designed burn, marked.
    title : str
    """
    plt = _plt()
    t = np.asarray(lead_time, dtype=float) / 60.0
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8.0, 7.5), sharex=True)
    series = ((top, propellant, impulsive_propellant, 1.0, "propellant (kg)"),
              (bottom, delta_v, impulsive_delta_v, 1e3, "delta v (m/s)"))
    for k, (ax, finite_burn, impulse, scale, ylabel) in enumerate(series):
        f = np.asarray(finite_burn, dtype=float) * scale
        i = np.asarray(impulse, dtype=float) * scale
        ax.plot(t, f, "o-", color="tab:blue", label="finite burn (variable mass)")
        ax.plot(t, i, "s--", color="tab:orange", mfc="none", label="impulsive limit")
        if design is not None:
            ax.plot(design[0] / 60.0, design[1 + k] * scale, "*", color="tab:red", ms=13,
                    label="designed burn")
        positive = np.concatenate([f[np.isfinite(f) & (f > 0)], i[np.isfinite(i) & (i > 0)]])
        if positive.size and positive.max() > 10.0 * positive.min():
            ax.set_yscale("log")
        ax.set_ylabel(ylabel)
        ax.grid(True, which="both", alpha=0.3)
    top.legend(fontsize=8)
    bottom.set_xlabel("lead time: burn start before TCA (min)")
    _set_title(top, "Propellant against lead time" + (f"\n{title}" if title else ""))
    fig.tight_layout()
    return _save(fig, path)
