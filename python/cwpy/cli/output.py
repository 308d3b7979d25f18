"""Shared output of the ``cwpy`` commands: text tables, JSON and CSV on stdout, the progress bar
on stderr, the figures directory."""

from __future__ import annotations

import csv
import io
import json
import math
import os
import sys
import time
from typing import Optional, Sequence

import numpy as np

__all__ = ["Progress", "dump_json", "write_csv", "table", "fmt", "outdir", "have_matplotlib",
           "with_units", "csv_cells", "NO_MATPLOTLIB"]


class Progress:
    """A one-line progress bar on stderr with the rate and the remaining time (ETA); silent when
    stderr is not a terminal or ``quiet``. ``clock`` (seconds, monotonic) is for tests."""

    def __init__(self, label: str, total: int, quiet: bool = False, stream=None,
                 clock=time.monotonic):
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = (not quiet) and hasattr(self.stream, "isatty") and self.stream.isatty()
        self.label, self.total, self.done = label, max(int(total), 1), 0
        self._clock = clock
        self._t0 = clock()
        self._width = 0
        self._draw()

    def line(self) -> str:
        """The bar as drawn: ``label [####....] done/total  rate/s  ETA m:ss`` (elapsed time
        instead of the ETA once done)."""
        w = 30
        k = int(w * self.done / self.total)
        elapsed = max(self._clock() - self._t0, 0.0)
        text = f"{self.label:<28} [{'#' * k}{'.' * (w - k)}] {self.done}/{self.total}"
        if self.done > 0 and elapsed > 0.0:
            rate = self.done / elapsed
            text += f"  {rate:.3g}/s"
            text += (f"  ETA {_clock_text((self.total - self.done) / rate)}" if self.done < self.total
                     else f"  in {_clock_text(elapsed)}")
        return text

    def _draw(self) -> None:
        if not self.enabled:
            return
        text = self.line()
        self._width = max(self._width, len(text))
        self.stream.write("\r" + text.ljust(self._width))
        self.stream.flush()

    def step(self, k: int = 1) -> None:
        self.done = min(self.done + k, self.total)
        self._draw()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\r" + " " * max(self._width, 72) + "\r")
            self.stream.flush()

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _clock_text(seconds: float) -> str:
    """m:ss (h:mm:ss from an hour)."""
    s = int(round(seconds))
    h, rest = divmod(s, 3600)
    m, sec = divmod(rest, 60)
    return f"{h}:{m:02d}:{sec:02d}" if h else f"{m}:{sec:02d}"


# ---- units in the keys of JSON and CSV output --------------------------------------------------
# Every key of a quantity with a unit ends in it (_km, _s, _kg, _kg_s, _km_s, _deg, _N, ...);
# dimensionless values (counts, ratios, flags, unit vectors, eccentricity) have no suffix. The
# library's dictionaries (Evasion.to_dict, Design.to_dict) keep their attribute names; the CLI
# renames them here, in one place, for every command.

#: Renames of the library's unit-less keys (Evasion, Design, orbital elements) to unit-carrying ones.
KEY_UNITS = {
    "tc": "tc_s", "t0": "t0_s", "t1": "t1_s", "start": "start_s", "duration": "duration_s",
    "end": "end_s", "window": "window_s", "t_closest": "t_closest_s",
    "t_closest_coast": "t_closest_coast_s", "t_r_max": "t_r_max_s", "t_y_max": "t_y_max_s",
    "miss_tc": "miss_tc_km", "miss_tc_coast": "miss_tc_coast_km", "d_closest": "d_closest_km",
    "d_closest_coast": "d_closest_coast_km", "radii": "radii_km", "margin": "margin_km",
    "r_max": "r_max_km", "y_max": "y_max_km", "R": "R_km", "required_miss": "required_miss_km",
    "miss_metric": "miss_metric_km", "coast_miss_metric": "coast_miss_metric_km", "a": "a_km",
    "propellant_used": "propellant_used_kg", "propellant_left": "propellant_left_kg",
    "mass_end": "mass_end_kg", "propellant": "propellant_kg", "m0": "m0_kg",
    "dry_mass": "dry_mass_kg", "mdot": "mdot_kg_s", "ve": "ve_km_s", "delta_v": "delta_v_km_s",
    "dmiss_dstart": "dmiss_dstart_km_s", "dmiss_dduration": "dmiss_dduration_km_s",
    "dmiss_dmdot": "dmiss_dmdot_km_s_per_kg", "i": "i_deg", "raan": "raan_deg",
    "argp": "argp_deg", "nu": "nu_deg", "hist_edges": "hist_edges_km_s",
}
#: Unit suffixes, longest first (to put a vector's component names before them in CSV).
_SUFFIXES = ("_km_s_per_kg", "_rad_s", "_km_s", "_kg_s", "_km", "_kg", "_deg", "_s", "_N")


def with_units(obj):
    """``obj`` with every dictionary key renamed by :data:`KEY_UNITS`, and the mixed-unit state
    ``x0_rsw`` (km and km/s) split into ``r0_rsw_km`` and ``v0_rsw_km_s``."""
    if isinstance(obj, dict):
        out = {}
        for k, v in obj.items():
            if k == "x0_rsw" and isinstance(v, (list, tuple, np.ndarray)) and len(v) == 6:
                out["r0_rsw_km"], out["v0_rsw_km_s"] = list(v[:3]), list(v[3:])
                continue
            out[KEY_UNITS.get(k, k)] = with_units(v)
        return out
    if isinstance(obj, (list, tuple)):
        return [with_units(v) for v in obj]
    return obj


def _component_key(key: str, component: str) -> str:
    for suffix in _SUFFIXES:
        if key.endswith(suffix):
            return f"{key[:-len(suffix)]}_{component}{suffix}"
    return f"{key}_{component}"


def csv_cells(row: dict) -> dict:
    """A CSV row with one number per cell: a vector value becomes one column per component
    (``dv_depart_km_s`` -> ``dv_depart_x_km_s``, ..., ``window_s`` -> ``window_0_s``, ...)."""
    out = {}
    for k, v in row.items():
        if isinstance(v, (list, tuple, np.ndarray)):
            names = "xyz" if len(v) == 3 else [str(i) for i in range(len(v))]
            for name, x in zip(names, v):
                out[_component_key(k, name)] = x
        elif isinstance(v, dict):
            raise TypeError(f"csv: {k} is a table, not a cell")
        else:
            out[k] = v
    return out


def dump_json(obj) -> None:
    def default(o):
        if isinstance(o, np.generic):
            return o.item()
        if isinstance(o, np.ndarray):
            return o.tolist()
        raise TypeError(type(o).__name__)

    def clean(o):  # JSON has no NaN/inf: write null
        if isinstance(o, float) and not math.isfinite(o):
            return None
        if isinstance(o, dict):
            return {k: clean(v) for k, v in o.items()}
        if isinstance(o, (list, tuple)):
            return [clean(v) for v in o]
        return o

    json.dump(clean(json.loads(json.dumps(with_units(obj), default=default))), sys.stdout, indent=2,
              allow_nan=False)
    print()


def write_csv(rows: Sequence[dict]) -> None:
    buf = io.StringIO()
    if rows:
        cells = [csv_cells(with_units(r)) for r in rows]
        w = csv.DictWriter(buf, fieldnames=list(cells[0].keys()), lineterminator="\n")
        w.writeheader()
        for r in cells:
            w.writerow({k: ("" if v is None else v) for k, v in r.items()})
    sys.stdout.write(buf.getvalue())


def table(headers: Sequence[str], rows: Sequence[Sequence[str]], indent: str = "  ",
           left: bool = False) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h)
              for i, h in enumerate(headers)]
    line = lambda cells: indent + "  ".join(  # noqa: E731
        c.ljust(w) if i == 0 or left else c.rjust(w) for i, (c, w) in enumerate(zip(cells, widths)))
    out = [line(headers).rstrip(), indent + "  ".join("-" * w for w in widths)]
    out += [line(r).rstrip() for r in rows]
    return "\n".join(out)


def fmt(x: Optional[float], spec: str) -> str:
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, spec)


#: The line printed (once per run) when figures were asked for but matplotlib is missing.
NO_MATPLOTLIB = "cwpy: figures skipped: matplotlib is not installed (pip install 'cwpy[plot]')"


def have_matplotlib() -> bool:
    """True when matplotlib can be imported (the ``plot`` extra)."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


def outdir(path: Optional[str]) -> Optional[str]:
    """The figures directory, created; None when no figures are wanted, or when matplotlib is
    missing (then one line on stderr says how to get them; everything else still runs)."""
    if path is None:
        return None
    if os.path.exists(path) and not os.path.isdir(path):
        raise ValueError(f"--out: {path!r} exists and is not a directory")
    if not have_matplotlib():
        print(NO_MATPLOTLIB, file=sys.stderr)
        return None
    os.makedirs(path, exist_ok=True)
    return path
