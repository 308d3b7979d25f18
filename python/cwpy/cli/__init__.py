"""Command line of cwpy: ``cwpy <command>`` or ``python -m cwpy <command>``.

Commands
--------
demo        the main job: the 220-km evasive-maneuver study over the vehicle catalog (collision
            geometry, Strategy II scan, maneuvers, Table 12 recomputed), figures to --out;
            --scenario leo700: the 700-km study (r0 = 100, 300, 500 km; Tables 4, 9, 11, 13)
map         a Strategy II (or --strategy I) scan: counts, V0 histogram and theta-phi map
            (max over t_c, or at --tc-fixed T)
evade       one maneuver: r(t) with and without thrust, closest approach, propellant, checks
rendezvous  the homework (seed 001): transfer time from eq. (16), two-impulse rendezvous
design      the minimum-propellant evasive burn (burn, then coast) and the Pareto front
cam         a conjunction data message (or the embedded sample): Pc, the least-propellant
            avoidance burn, its check in the two-body truth, the lead-time trade

Frame RSW, units km, s, kg, km/s. Text tables go to stdout (``--json`` / ``--csv`` instead);
figures (PNG) to ``--out DIR``; progress on stderr when it is a terminal (``--quiet``: never).
"""

from __future__ import annotations

import sys
import warnings
from types import ModuleType
from typing import List, Optional, Tuple

from .. import _startup
from .._version import __version__
from . import cam, demo, design, evade, map as map_command, pc, rendezvous
from .output import Progress
from ..diagnostics import CwpyWarning
from .parser import EXIT_USAGE, build, typed_options
# kept importable from cwpy.cli for a release (they moved with their command)
from .demo import maneuver_row
from .design import design_maneuver
from .map import scan
from .rendezvous import homework_rendezvous
from ..scenarios import encounter_window, geometry, make_burn

__all__ = ["main", "COMMANDS", "EXIT_STRICT", "Progress", "homework_rendezvous", "design_maneuver", "scan",
           "maneuver_row", "make_burn", "encounter_window", "geometry"]

#: The subcommands, in the order of ``cwpy --help``.
COMMANDS: Tuple[ModuleType, ...] = (demo, map_command, evade, design, rendezvous, cam, pc)


#: Exit status of a run stopped by ``--strict`` on a cwpy warning.
EXIT_STRICT = 3

#: Exit status of a run stopped by Ctrl-C (128 + SIGINT, the shell's convention).
EXIT_INTERRUPTED = 130


def _error_line(exc: BaseException, options: str) -> str:
    """The one line of a failed command: the library's ``"<parameter>: <rule>"`` message, led by
    the options the user typed when it does not name an option itself (the library names its own
    parameters: ``rendezvous --period 1`` fails in ``plane_offset_deg``). Exceptions other than
    ValueError and MemoryError carry their type."""
    text = " ".join(str(exc).split()) or type(exc).__name__
    names_an_option = text.startswith("--")
    if not isinstance(exc, (ValueError, MemoryError)):
        text = f"{type(exc).__name__}: {text}"
    if options and not names_an_option:
        text = f"{options}: {text}"
    return f"cwpy: error: {text}"


class _WarningLines:
    """``warnings.showwarning`` for the CLI: the first cwpy warning of each category is one line
    on stderr (``cwpy: warning: <Category>: <message>``), later ones of that category are counted
    and summed up by :meth:`summary`; other warnings keep the default format."""

    def __init__(self):
        self.more = {}
        self.default = warnings.showwarning

    def __call__(self, message, category, filename, lineno, file=None, line=None):
        if not issubclass(category, CwpyWarning):
            return self.default(message, category, filename, lineno, file, line)
        name = category.__name__
        if name in self.more:
            self.more[name] += 1
        else:
            self.more[name] = 0
            print(f"cwpy: warning: {name}: {message}", file=sys.stderr)

    def summary(self) -> None:
        for name, k in self.more.items():
            if k:
                print(f"cwpy: warning: {name}: {k} more of the same kind (--strict stops at the "
                      "first)", file=sys.stderr)


def main(argv: Optional[List[str]] = None) -> int:
    """Entry point of the ``cwpy`` console script; returns the exit status (0 done, 1 I/O
    error, 2 bad arguments or any other failure, 3 a warning under ``--strict``, 130 Ctrl-C).
    Without a command it prints the help and the main job, and does nothing else; options without
    a command are the demo's. A failure is one line on stderr that names the option the user
    typed (never a traceback)."""
    try:
        _startup.restore()  # Python's KeyboardInterrupt from here on (caught below)
        return _run(argv)
    except KeyboardInterrupt:
        print("cwpy: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED


def _run(argv: Optional[List[str]]) -> int:
    """:func:`main` without the Ctrl-C handling."""
    parser = build(__doc__.split("\n")[0], __version__, COMMANDS)
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv:
        parser.print_help()
        return 0
    if argv[0].startswith("-") and argv[0] not in ("-h", "--help", "--version"):
        argv = ["demo"] + argv
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    if getattr(args, "func", None) is None:
        parser.print_help()
        return 2
    lines = _WarningLines()
    with warnings.catch_warnings():
        if args.strict:
            warnings.simplefilter("error", CwpyWarning)
        else:
            warnings.simplefilter("always", CwpyWarning)
            warnings.showwarning = lines
        try:
            status = args.func(args)
            lines.summary()
            return status
        except CwpyWarning as w:
            print(f"cwpy: error: --strict: {type(w).__name__}: {w}", file=sys.stderr)
            return EXIT_STRICT
        except OSError as exc:
            print(f"cwpy: error: {exc}", file=sys.stderr)
            return 1
        except Exception as exc:  # noqa: BLE001 (every failure is one line, never a traceback)
            print(_error_line(exc, typed_options(parser, argv)), file=sys.stderr)
            return EXIT_USAGE
