"""Work and memory bounds of the long calls (docs/contract.md, "Work and memory bounds").

A call whose outputs would need more than ``max_output_bytes`` raises :class:`MemoryError` before
anything is allocated, naming the parameters that set the size and the size; a design search over
more than ``max_design_evaluations`` grid points, or a reference integration over a phase
``n |t - t0|`` above ``max_integration_phase`` rad, raises :class:`ValueError` before it starts.
The bounds are process-wide (the compiled core reads them on every call):

>>> import cwpy
>>> cwpy.limits.get()["max_output_bytes"]
4294967296.0
>>> with cwpy.limits.override(max_output_bytes=16 * 2**30):   # doctest: +SKIP
...     m = cwpy.collision_map(...)                           # a 10 GB map

``math.inf`` removes a bound. Every long call also stops on Ctrl-C within 0.5 s
(``KeyboardInterrupt``, no partial output).
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from typing import Dict, Iterator

from . import _core

__all__ = ["NAMES", "get", "set", "override", "check_output"]

#: The bounds, as keywords of :func:`set`.
NAMES = ("max_output_bytes", "max_design_evaluations", "max_integration_phase",
         "max_monte_carlo_samples")


def get() -> Dict[str, float]:
    """The current bounds: ``max_output_bytes`` (bytes), ``max_design_evaluations`` (start x
    mdot x duration samples of one design search), ``max_integration_phase`` (rad),
    ``max_monte_carlo_samples`` (samples of one :func:`cwpy.monte_carlo_pc` call)."""
    return dict(_core.get_limits())


def set(**bounds: float) -> None:  # noqa: A001 (cwpy.limits.set reads as intended)
    """Sets the bounds given by keyword (each > 0; ``math.inf``: no bound).

    Raises
    ------
    ValueError
        ``"<name>: unknown limit ..."`` or ``"<name>: a bound must be > 0 ..."``.
    """
    for name, value in bounds.items():
        v = float(value)
        if math.isnan(v):
            raise ValueError(f"{name}: a bound must be > 0 (inf: no bound)")
        _core.set_limit(name, v)


@contextmanager
def override(**bounds: float) -> Iterator[None]:
    """The bounds of :func:`set` inside a ``with`` block, restored after it."""
    previous = get()
    try:
        set(**bounds)
        yield
    finally:
        set(**previous)


def _bytes(b: float) -> str:
    for unit in ("B", "kB", "MB", "GB", "TB", "PB"):
        if b < 1000.0:
            return f"{b:.3g} {unit}"
        b /= 1000.0
    return f"{b:.3g} EB"


def check_output(what: str, items: float, bytes_per_item: float) -> None:
    """Raises :class:`MemoryError` when ``items`` outputs of ``bytes_per_item`` bytes exceed
    ``max_output_bytes``; ``what`` names the parameters that set the size. For the arrays built
    in Python (the compiled core checks its own with the same rule and message)."""
    need = float(items) * float(bytes_per_item)
    bound = get()["max_output_bytes"]
    if not need <= bound:
        raise MemoryError(f"{what}: {items:.3g} items need {_bytes(need)} of output, above "
                          f"max_output_bytes = {_bytes(bound)} (raise it with "
                          "cwpy.limits.set(max_output_bytes=...))")
