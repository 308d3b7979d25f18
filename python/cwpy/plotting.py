"""Figures of the evasive-maneuver study and the homework, as PNG files (matplotlib, Agg backend).

matplotlib is imported only when a function here is called (``import cwpy`` stays light); install
it with the ``plot`` extra (``pip install cwpy[plot]``). Every function writes one PNG and returns
its path. Units: km, s, km/s; angles in degrees.
"""

from __future__ import annotations

import os
import textwrap
from typing import Any, Mapping, Optional, Sequence, Tuple

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["relative_distance", "speed_histogram", "theta_phi_map", "inertial_trajectories",
           "miss_vs_propellant"]

_DPI = 120


def _plt() -> Any:
    try:
        import matplotlib
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise RuntimeError("plotting needs matplotlib: pip install 'cwpy[plot]'") from exc
    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt
    return plt


def _wrapped(title: str, width_in: float, fontsize: float) -> str:
    """``title`` with every line wrapped to fit ``width_in`` inches at ``fontsize`` points (a
    glyph of DejaVu Sans averages about 0.6 em over digits, capitals and symbols), so that no
    title runs past the figure's edges."""
    chars = max(20, int(width_in * 72.0 / (0.6 * fontsize)))
    return "\n".join(textwrap.fill(line, chars) for line in title.split("\n"))


def _set_title(ax: Any, title: str, fontsize: Optional[float] = None) -> None:
    import matplotlib as mpl
    from matplotlib.font_manager import FontProperties
    size = fontsize if fontsize is not None else FontProperties(
        size=mpl.rcParams["axes.titlesize"]).get_size_in_points()
    # centred over the axes: wrap to the axes' width (narrower than the figure with a colour bar)
    width = ax.get_position().width * ax.figure.get_figwidth()
    ax.set_title(_wrapped(title, width * 1.1, size), fontsize=size)


def _save(fig: Any, path: str) -> str:
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    fig.savefig(path, dpi=_DPI)
    import matplotlib.pyplot as plt
    plt.close(fig)
    return path


#: Default floor of logarithmic distance axes (km): an exact collision reaches |r| = 0, whose
#: rounding (1e-15 km) would otherwise stretch the axis over fifteen decades.
LOG_FLOOR_KM = 1e-3


def _distance_lines(ax, t, curves, reference, tc, lw=1.2, label=True):
    for name, r in curves.items():
        kw = dict(color="red", lw=lw + 0.4, ls="--") if name == reference else dict(lw=lw)
        ax.plot(t, r, label=name if label else None, **kw)
    if tc is not None:
        ax.axvline(tc, color="gray", ls=":", lw=1.0, label=f"t_c = {tc:g} s" if label else None)


def _log_floor(curves, floor: float) -> float:
    """The axis bottom: ``floor``, or half the smallest distance drawn when that is above it."""
    smallest = min((float(np.min(r[r > 0])) for r in curves.values() if np.any(r > 0)),
                   default=floor)
    return max(floor, 0.5 * smallest)


def relative_distance(path: str, t: ArrayLike, curves: Mapping[str, ArrayLike],
                      tc: Optional[float] = None, log: bool = False,
                      title: str = "Relative distance", reference: Optional[str] = None,
                      inset: Optional[Tuple[float, float]] = None,
                      floor: float = LOG_FLOOR_KM) -> str:
    """Relative distance ``|r(t)|`` against time (dissertation Figs 20-24).

    The legend is drawn below the axes (it never covers ``t_c`` or a curve), and the zoom, when
    asked for, is a panel of its own beside the main one (it never hides the curve).

    Parameters
    ----------
    path : str
        Output PNG file.
    t : ndarray, shape (N,)
        Times, s.
    curves : mapping of str to ndarray, shape (N,)
        Label -> distance (km), one line each.
    tc : float, optional
        Collision time, s, drawn as a vertical dotted line.
    log : bool, optional
        Logarithmic distance axis, from ``floor`` up.
    title : str, optional
        Figure title.
    reference : str, optional
        Label of the coasting (no-thrust) curve, drawn in red like the dissertation's.
    inset : (t0, t1), optional
        Time range of the zoom panel (linear axes), e.g. the minutes around ``tc``.
    floor : float, optional
        Bottom of a logarithmic axis, km (default 1e-3 = 1 m; raised to half the smallest
        distance drawn when that is larger). Distances below it, e.g. the exact zero of a
        collision, leave the axis downward.

    Returns
    -------
    str
        ``path``.
    """
    plt = _plt()
    if inset is None:
        fig, ax = plt.subplots(figsize=(8.0, 5.6))
        zoom = None
    else:
        fig, (ax, zoom) = plt.subplots(1, 2, figsize=(11.5, 5.6),
                                       gridspec_kw={"width_ratios": [2.3, 1.0]})
    _distance_lines(ax, t, curves, reference, tc)
    if log:
        ax.set_yscale("log")
        ax.set_ylim(bottom=_log_floor(curves, floor))
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("relative distance |r| (km)")
    _set_title(ax, title, 10.0)
    ax.grid(True, which="both", alpha=0.3)
    ax.set_xlim(t[0], t[-1])
    if zoom is not None:
        sel = (t >= inset[0]) & (t <= inset[1])
        _distance_lines(zoom, t[sel], {k: r[sel] for k, r in curves.items()}, reference, tc,
                        lw=1.0, label=False)
        zoom.set_xlim(*inset)
        zoom.set_ylim(bottom=0.0)
        zoom.set_xlabel("time t (s)")
        zoom.set_ylabel("|r| (km)")
        zoom.set_title(f"zoom: {inset[0]:g} .. {inset[1]:g} s (linear)", fontsize=9)
        zoom.grid(True, alpha=0.3)
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", fontsize=8,
               ncol=min(4, len(curves) + (tc is not None)), frameon=False)
    fig.tight_layout(rect=(0.0, 0.05, 1.0, 1.0))
    return _save(fig, path)


def speed_histogram(path: str, edges: ArrayLike, counts: ArrayLike,
                    title: str = "Collision speeds", note: str = "", log: bool = True,
                    threshold: Optional[float] = None) -> str:
    """Histogram of the collision speed ``V0`` (dissertation Figs 9-12).

    Parameters
    ----------
    path : str
        Output PNG file.
    edges : ndarray, shape (B + 1,)
        Bin edges, km/s.
    counts : ndarray, shape (B,)
        Number of initial conditions per bin.
    title : str, optional
        Figure title.
    note : str, optional
        Text drawn in the upper right corner (e.g. the totals).
    log : bool, optional
        Logarithmic count axis (default; empty bins are not drawn): the counts span several
        decades (a few fast cases against ~1e5 slow ones). ``False``: linear.
    threshold : float, optional
        Speed (km/s) marked by a vertical dashed line (e.g. the 1 km/s of the text).

    Returns
    -------
    str
        ``path``.
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8.0, 5.0))
    edges = np.asarray(edges, dtype=float)
    ax.bar(edges[:-1], counts, width=np.diff(edges), align="edge", color="tab:blue",
           edgecolor="black", lw=0.4)
    ax.set_xlabel("collision speed V0 (km/s)")
    ax.set_ylabel("number of initial conditions")
    _set_title(ax, title)
    ax.set_xlim(edges[0], edges[-1])
    if log:
        ax.set_yscale("log")
    if threshold is not None:
        ax.axvline(threshold, color="red", ls="--", lw=1.0, label=f"V0 = {threshold:g} km/s")
        if note:  # one box: a legend beside the note would overlap it
            note = f"{note}\nred dashed line: V0 = {threshold:g} km/s"
        else:
            ax.legend(loc="upper center", fontsize=8)
    ax.grid(True, axis="y", which="both", alpha=0.3)
    if note:
        ax.text(0.98, 0.96, note, transform=ax.transAxes, ha="right", va="top", fontsize=9,
                bbox=dict(boxstyle="round", fc="white", alpha=0.8))
    fig.tight_layout()
    return _save(fig, path)


def theta_phi_map(path: str, theta: ArrayLike, phi: ArrayLike, values: ArrayLike,
                  title: str = "Initial conditions on the sphere (109)",
                  label: str = "max V0 over t_c (km/s)") -> str:
    """Colour map over the sphere angles ``theta`` x ``phi`` (dissertation Figs 13-16).

    Parameters
    ----------
    path : str
        Output PNG file.
    theta, phi : ndarray, shapes (A,), (B,)
        Grid angles of (109), degrees.
    values : ndarray, shape (A, B)
        Value per direction (NaN: no admissible case, drawn blank).
    title, label : str, optional
        Figure title and colour-bar label.

    Returns
    -------
    str
        ``path``.
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(8.5, 4.8))
    v = np.ma.masked_invalid(np.asarray(values, dtype=float).T)
    m = ax.pcolormesh(theta, phi, v, shading="nearest", cmap="viridis")
    fig.colorbar(m, ax=ax, label=label)
    ax.set_xlabel("theta (deg)")
    ax.set_ylabel("phi (deg)")
    _set_title(ax, title)
    ax.set_xlim(theta[0] - 2.5, theta[-1] + 2.5)
    ax.set_ylim(phi[-1] + 2.5, phi[0] - 2.5)  # phi = 0 at the top (the +z pole)
    fig.tight_layout()
    return _save(fig, path)


def inertial_trajectories(path: str, trajectories: Mapping[str, ArrayLike],
                          earth_radius: float = 6378.0, title: str = "Inertial trajectories",
                          points: Optional[Mapping[str, Sequence[float]]] = None,
                          zoom: Optional[Tuple[Sequence[float], float]] = None,
                          note: str = "") -> str:
    """3D geocentric inertial trajectories with the Earth drawn to scale (Fig 19, homework Fig 1).

    Parameters
    ----------
    path : str
        Output PNG file.
    trajectories : mapping of str to ndarray, shape (N, 3)
        Label -> positions (km), one line each.
    earth_radius : float, optional
        Radius of the sphere drawn at the origin, km.
    title : str, optional
        Figure title.
    points : mapping of str to (3,), optional
        Labelled markers (e.g. the collision point).
    zoom : (centre, half_width), optional
        Adds a second panel: the same trajectories in a cube of ``half_width`` km around
        ``centre`` (km), where separations of a few km are visible.
    note : str, optional
        Text under the panels (e.g. the orbital elements), monospace.

    Returns
    -------
    str
        ``path``.
    """
    plt = _plt()
    panels = 2 if zoom is not None else 1
    note_lines = note.count("\n") + 1 if note else 0
    fig = plt.figure(figsize=(6.5 * panels, 6.2 + 0.16 * note_lines))
    u, w = np.mgrid[0.0:2.0 * np.pi:48j, 0.0:np.pi:24j]
    for k in range(panels):
        ax = fig.add_subplot(1, panels, k + 1, projection="3d")
        if k == 0:
            ax.plot_surface(earth_radius * np.cos(u) * np.sin(w), earth_radius * np.sin(u) * np.sin(w),
                            earth_radius * np.cos(w), color="tab:blue", alpha=0.18, lw=0,
                            rstride=1, cstride=1, shade=False)
            ax.plot_wireframe(earth_radius * np.cos(u) * np.sin(w),
                              earth_radius * np.sin(u) * np.sin(w), earth_radius * np.cos(w),
                              color="tab:blue", lw=0.2, alpha=0.4, rstride=4, cstride=4)
        for (label, r), style in zip(trajectories.items(), ("-", "--", "-.", ":")):
            r = np.array(r, dtype=float)
            if k == 1:  # matplotlib does not clip 3D lines: blank what lies outside the cube
                out = np.any(np.abs(r - np.asarray(zoom[0], dtype=float)) > float(zoom[1]), axis=1)
                r[out] = np.nan
            ax.plot(r[:, 0], r[:, 1], r[:, 2], style, lw=1.5, label=label)
        for label, p in (points or {}).items():
            ax.scatter([p[0]], [p[1]], [p[2]], color="black", s=25, depthshade=False)
            ax.text(p[0], p[1], p[2], "  " + label, fontsize=8)
        if k == 0:
            lim = max(earth_radius, max(float(np.abs(np.asarray(r)).max())
                                        for r in trajectories.values())) * 1.05
            ax.set_xlim(-lim, lim), ax.set_ylim(-lim, lim), ax.set_zlim(-lim, lim)
            ax.legend(loc="upper left", fontsize=8)
        else:
            c, h = np.asarray(zoom[0], dtype=float), float(zoom[1])
            ax.set_xlim(c[0] - h, c[0] + h), ax.set_ylim(c[1] - h, c[1] + h)
            ax.set_zlim(c[2] - h, c[2] + h)
            ax.set_title(f"zoom: cube of {2 * h:g} km around the marked point", fontsize=10)
        ax.set_box_aspect((1.0, 1.0, 1.0))
        ax.set_xlabel("X (km)"), ax.set_ylabel("Y (km)"), ax.set_zlabel("Z (km)")
        ax.tick_params(labelsize=7)
    # The title spans the figure (3D axes titles are not seen by tight_layout): reserve its lines.
    height = fig.get_figheight()
    head = _wrapped(title, fig.get_figwidth() * 0.95, 10.0)
    fig.suptitle(head, fontsize=10, y=1.0 - 0.05 / height, va="top")
    top = 1.0 - ((head.count("\n") + 1) * 10.0 * 1.35 / 72.0 + 0.1) / height
    bottom = 0.0
    if note:
        bottom = (0.16 * note_lines + 0.1) / height
        fig.text(0.01, 0.05 / height, note, fontsize=7.5, family="monospace", va="bottom")
    fig.tight_layout(rect=(0.0, bottom, 1.0, top))
    return _save(fig, path)


# ---- maneuver design (cwpy.maneuver, `cwpy design`) ---------------------------------------------

def miss_vs_propellant(path: str, fronts: Mapping[str, Tuple[ArrayLike, ArrayLike]],
                       points: Optional[Mapping[str, Tuple[float, float]]] = None,
                       required: Optional[float] = None,
                       title: str = "Minimum propellant against required miss",
                       ylabel: str = "miss distance at t_c (km)") -> str:
    """Pareto fronts: the least propellant that reaches each miss distance at ``t_c``.

    Parameters
    ----------
    path : str
        Output PNG file.
    fronts : mapping of str to (misses, propellant)
        Label -> required miss (km) and minimum propellant (kg; NaN where unreachable), one line
        each (e.g. free direction, best single axis, equal components).
    points : mapping of str to (propellant, miss), optional
        Labelled markers (e.g. the dissertation's always-on burn, the designed burn).
    required : float, optional
        Required miss (km), drawn as a horizontal dotted line.
    title, ylabel : str, optional
        Figure title and label of the miss axis.

    Returns
    -------
    str
        ``path``.
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7.5, 5.0))
    for (label, (miss, prop)), style in zip(fronts.items(), ("-", "--", "-.", ":")):
        ax.plot(np.asarray(prop, dtype=float), np.asarray(miss, dtype=float), style, lw=1.6,
                marker=".", label=label)
    for (label, (p, m)), mk in zip((points or {}).items(), ("o", "s", "^", "D", "v")):
        ax.plot([p], [m], mk, ms=7, label=label)
    if required is not None:
        ax.axhline(required, color="grey", ls=":", lw=1.0, label=f"required miss {required:g} km")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("propellant (kg)")
    ax.set_ylabel(ylabel)
    _set_title(ax, title, 10.0)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return _save(fig, path)
