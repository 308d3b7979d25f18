"""Shared output of the ``cwpy`` commands: text tables, JSON and CSV on stdout, the progress bar
on stderr, the figures directory."""

from __future__ import annotations

import csv
import io
import json
import math
import os
import sys
from typing import Optional, Sequence

import numpy as np

__all__ = ["Progress", "dump_json", "write_csv", "table", "fmt", "outdir"]


class Progress:
    """A one-line progress bar on stderr; silent when stderr is not a terminal or ``quiet``."""

    def __init__(self, label: str, total: int, quiet: bool = False, stream=None):
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = (not quiet) and hasattr(self.stream, "isatty") and self.stream.isatty()
        self.label, self.total, self.done = label, max(int(total), 1), 0
        self._draw()

    def _draw(self) -> None:
        if not self.enabled:
            return
        w = 30
        k = int(w * self.done / self.total)
        self.stream.write(f"\r{self.label:<28} [{'#' * k}{'.' * (w - k)}] {self.done}/{self.total}")
        self.stream.flush()

    def step(self, k: int = 1) -> None:
        self.done = min(self.done + k, self.total)
        self._draw()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\r" + " " * 72 + "\r")
            self.stream.flush()

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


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

    json.dump(clean(json.loads(json.dumps(obj, default=default))), sys.stdout, indent=2,
              allow_nan=False)
    print()


def write_csv(rows: Sequence[dict]) -> None:
    buf = io.StringIO()
    if rows:
        w = csv.DictWriter(buf, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        for r in rows:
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


def outdir(path: Optional[str]) -> Optional[str]:
    if path is None:
        return None
    if os.path.exists(path) and not os.path.isdir(path):
        raise ValueError(f"--out: {path!r} exists and is not a directory")
    os.makedirs(path, exist_ok=True)
    return path
