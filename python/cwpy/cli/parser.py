"""The ``cwpy`` argument parser: option types whose errors name the option, the argument groups
shared by several commands, and the parser built from the commands' modules.

Every numeric option goes through one of the types below. They refuse what no command can use
before anything runs: non-numbers, non-finite values, magnitudes above :data:`MAX_MAGNITUDE`
(beyond the package's physical box, docs/contract.md: ``--ve 1e300`` would overflow the state) and
counts outside ``[0 or 1, MAX_COUNT]``. A refused option is one line on stderr naming it, exit 2."""

from __future__ import annotations

import argparse
import math
from types import ModuleType
from typing import Optional, Sequence, Tuple


from .. import scenarios
from ..scenarios import Scenario, Vehicle, initial_state, orbit
from ..typing import FloatArray

__all__ = ["positive", "nonnegative", "initial_distance", "finite", "count", "count0", "vehicle_arg",
           "scenario_arg", "output_args", "encounter_args", "encounter", "radii_args",
           "scenario_vehicle_args", "build", "Parser", "MAX_MAGNITUDE", "MAX_COUNT", "EXIT_USAGE"]

#: Largest magnitude of a numeric option (km, s, kg, km/s, deg): beyond the physical box of every
#: command (positions <= 1e6 km, |n t| <= 1e9, velocities <= 1e2 km/s; docs/contract.md).
MAX_MAGNITUDE = 1e9

#: Largest integer option (samples, Pareto points, threads): each costs work and memory.
MAX_COUNT = 1_000_000

#: Exit status of a bad argument or of any other failure of a command (1: I/O, 3: --strict).
EXIT_USAGE = 2


class Parser(argparse.ArgumentParser):
    """The parser of ``cwpy`` and its subcommands: a bad argument is one line on stderr,
    ``<prog>: error: argument --opt: <rule>``, and exit status 2 (argparse's default adds the
    usage text; ``--help`` still shows it)."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def positive(s: str) -> float:
    v = finite(s)
    if not v > 0.0:
        raise argparse.ArgumentTypeError(f"must be > 0 (got {s})")
    return v


def nonnegative(s: str) -> float:
    v = finite(s)
    if v < 0.0:
        raise argparse.ArgumentTypeError(f"must be >= 0 (got {s})")
    return v


def initial_distance(s: str) -> float:
    """``--r0``: the debris' initial distance, > 0 km (at 0 it starts on the vehicle: every
    collision condition is the trivial r(t) = 0)."""
    v = finite(s)
    if not v > 0.0:
        raise argparse.ArgumentTypeError(
            f"must be > 0 km (got {s}): at r0 = 0 the debris starts on the vehicle and every "
            "case is the trivial r(t) = 0")
    return v


def finite(s: str) -> float:
    try:
        v = float(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number (got {s!r})") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be finite (got {s})")
    if abs(v) > MAX_MAGNITUDE:
        raise argparse.ArgumentTypeError(
            f"|value| must be <= {MAX_MAGNITUDE:g}, the package's physical box (got {s})")
    return v


def _integer(s: str, low: int) -> int:
    try:
        v = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer (got {s!r})") from None
    if v < low:
        raise argparse.ArgumentTypeError(f"must be >= {low} (got {s})")
    if v > MAX_COUNT:
        raise argparse.ArgumentTypeError(f"must be <= {MAX_COUNT} (got {s})")
    return v


def count(s: str) -> int:
    """An integer option in [1, MAX_COUNT] (threads, samples)."""
    return _integer(s, 1)


def count0(s: str) -> int:
    """An integer option in [0, MAX_COUNT] (0: none, e.g. ``--pareto 0``)."""
    return _integer(s, 0)


def vehicle_arg(s: str) -> Vehicle:
    key = s.replace(" ", "").replace("-", "").lower()
    for v in scenarios.VEHICLES:
        if v.name.replace(" ", "").replace("-", "").lower() == key:
            return v
    raise argparse.ArgumentTypeError(
        f"unknown vehicle {s!r} (known: {', '.join(v.name for v in scenarios.VEHICLES)})")


def scenario_arg(s: str) -> Scenario:
    if s not in scenarios.SCENARIOS:
        raise argparse.ArgumentTypeError(f"unknown scenario {s!r} (known: {', '.join(scenarios.SCENARIOS)})")
    return scenarios.SCENARIOS[s]


def output_args(s: argparse.ArgumentParser, out_default: Optional[str], out_help: str) -> None:
    g = s.add_mutually_exclusive_group()
    g.add_argument("--json", action="store_true", help="print JSON instead of tables")
    g.add_argument("--csv", action="store_true", help="print CSV instead of tables")
    s.add_argument("--out", metavar="DIR", default=out_default, help=out_help)
    s.add_argument("--quiet", "-q", action="store_true", help="no progress bar")
    s.add_argument("--strict", action="store_true",
                   help="treat cwpy's warnings (linearization or conditioning bounds crossed, "
                        "docs/contract.md) as errors: exit status 3")


def encounter_args(s: argparse.ArgumentParser, window_help: str) -> None:
    """The collision geometry overrides shared by `evade` and `design`."""
    s.add_argument("--tc", type=positive, default=None, metavar="S",
                   help="collision time, s (default: the scenario's)")
    s.add_argument("--r0", type=initial_distance, default=None, metavar="KM",
                   help="override r0 (km, > 0)")
    s.add_argument("--theta", type=finite, default=None, metavar="DEG", help="override theta")
    s.add_argument("--phi", type=finite, default=None, metavar="DEG", help="override phi")
    s.add_argument("--window", type=finite, nargs=2, default=None, metavar=("T0", "T1"),
                   help=f"{window_help} (default t_c -+ a quarter period)")


def encounter(args: argparse.Namespace) -> Tuple[float, float, float, FloatArray]:
    """The collision geometry of ``args.scenario`` with the overrides of :func:`encounter_args`.

    Returns
    -------
    (tc, R, n, x0) : tuple
        Collision time (s), orbit radius (km), mean motion (rad/s), initial RSW state (km, km/s).
    """
    sc = args.scenario
    tc = sc.tc if args.tc is None else args.tc
    R, n = orbit(sc)
    return tc, R, n, initial_state(sc, r0=args.r0, theta=args.theta, phi=args.phi, tc=tc)


def radii_args(s: argparse.ArgumentParser) -> None:
    s.add_argument("--vehicle-radius", type=nonnegative, default=0.005, metavar="KM",
                   help="hard-body radius of the vehicle, km (default 0.005 = 5 m; Fig 34)")
    s.add_argument("--debris-radius", type=nonnegative, default=0.0005, metavar="KM",
                   help="hard-body radius of the debris, km (default 0.0005 = 0.5 m)")



def scenario_vehicle_args(s: argparse.ArgumentParser, vehicle_help: str) -> None:
    """``--scenario`` and ``--vehicle``, shared by `evade` and `design`."""
    s.add_argument("--scenario", type=scenario_arg, default=scenarios.SCENARIOS["leo220"],
                   metavar="NAME", help=f"one of {', '.join(scenarios.SCENARIOS)} (default leo220)")
    s.add_argument("--vehicle", type=vehicle_arg, default=scenarios.vehicle("Marte 1M"),
                   metavar="NAME", help=vehicle_help)


#: The one line that says what to run first (printed with the help when no command is given).
MAIN_JOB = ("The main job: 'cwpy demo' (the 220-km evasive-maneuver study; figures in "
            "./cwpy-demo).")


def build(description: str, version: str,
          commands: Sequence[ModuleType]) -> argparse.ArgumentParser:
    """The ``cwpy`` parser: one subcommand per module of ``commands`` (each has
    ``add_parser(subparsers)``, which registers its options and its ``run`` function)."""
    p = Parser(prog="cwpy", description=description,
               epilog=f"{MAIN_JOB}\nRun 'cwpy COMMAND --help' for a command's "
                      "options; options without a command are the demo's.",
               formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"cwpy {version}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    for command in commands:
        command.add_parser(sub)
    return p


def typed_options(parser: argparse.ArgumentParser, argv: Sequence[str]) -> str:
    """The options of ``argv`` that take a value, as the user typed them (``"--ve 1e300"``), for
    an error message whose cause the library names by its own parameter (``x0: ...``); flags
    (``--json``, ``-q``) and ``--out`` are left out. ``argv[0]`` is the command."""
    sub = _subparser(parser, argv[0]) if argv else None
    if sub is None:
        return ""
    actions = sub._option_string_actions  # noqa: SLF001 (argparse has no public lookup)
    words: list = []
    i = 1
    while i < len(argv):
        token = argv[i]
        name, eq, value = token.partition("=")
        action = actions.get(name)
        i += 1
        if action is None or action.nargs == 0 or name == "--out":
            continue
        if eq:
            words.append(token)
            continue
        k = action.nargs if isinstance(action.nargs, int) else 1
        words.append(" ".join([name, *argv[i:i + k]]))
        i += k
    return ", ".join(words)


def _subparser(parser: argparse.ArgumentParser, command: str) -> Optional[argparse.ArgumentParser]:
    for action in parser._actions:  # noqa: SLF001
        if isinstance(action, argparse._SubParsersAction):  # noqa: SLF001
            return action.choices.get(command)
    return None
