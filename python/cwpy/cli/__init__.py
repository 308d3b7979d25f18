"""Command line of cwpy: ``cwpy <command>`` or ``python -m cwpy <command>``.

Commands
--------
demo        the main job: the 220-km evasive-maneuver study over the vehicle catalog (collision
            geometry, Strategy II scan, maneuvers, Table 12 recomputed), figures to --out
map         a Strategy II scan: counts, V0 histogram and theta-phi map
evade       one maneuver: r(t) with and without thrust, closest approach, propellant, checks
rendezvous  the homework's two-impulse rendezvous (seed 001)
design      the minimum-propellant evasive burn (burn, then coast) and the Pareto front

Frame RSW, units km, s, kg, km/s. Text tables go to stdout (``--json`` / ``--csv`` instead);
figures (PNG) to ``--out DIR``; progress on stderr when it is a terminal (``--quiet``: never).
"""

from __future__ import annotations

import sys
from typing import List, Optional

from .._version import __version__
from . import demo, design, evade, map as map_command, rendezvous
from .output import Progress
from .parser import build
# kept importable from cwpy.cli for a release (they moved with their command)
from .demo import maneuver_row
from .design import design_maneuver
from .map import scan
from .rendezvous import homework_rendezvous
from ..scenarios import encounter_window, geometry, make_burn

__all__ = ["main", "COMMANDS", "Progress", "homework_rendezvous", "design_maneuver", "scan",
           "maneuver_row", "make_burn", "encounter_window", "geometry"]

#: The subcommands, in the order of ``cwpy --help``.
COMMANDS = (demo, map_command, evade, design, rendezvous)


def main(argv: Optional[List[str]] = None) -> int:
    """Entry point of the ``cwpy`` console script; returns the exit status (2: bad arguments)."""
    parser = build(__doc__.split("\n")[0], __version__, COMMANDS)
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0].startswith("-") and argv[0] not in ("-h", "--help", "--version"):
        argv = ["demo"] + argv
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    try:
        return args.func(args)
    except ValueError as exc:
        print(f"cwpy: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"cwpy: error: {exc}", file=sys.stderr)
        return 1
