"""The ``cwpy`` argument parser: option types whose errors name the option, the argument groups
shared by several commands, and the parser built from the commands' modules."""

from __future__ import annotations

import argparse
import math
from typing import Optional, Sequence, Tuple

import numpy as np

from .. import scenarios
from ..scenarios import Scenario, Vehicle, initial_state, orbit

__all__ = ["positive", "nonnegative", "initial_distance", "finite", "count", "vehicle_arg", "scenario_arg",
           "output_args", "encounter_args", "encounter", "radii_args", "scenario_vehicle_args", "build"]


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
    return v


def count(s: str) -> int:
    try:
        v = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer (got {s!r})") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1 (got {s})")
    return v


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


def encounter(args: argparse.Namespace) -> Tuple[float, float, float, np.ndarray]:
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


def build(description: str, version: str, commands: Sequence) -> argparse.ArgumentParser:
    """The ``cwpy`` parser: one subcommand per module of ``commands`` (each has
    ``add_parser(subparsers)``, which registers its options and its ``run`` function)."""
    p = argparse.ArgumentParser(prog="cwpy", description=description,
                                epilog=f"{MAIN_JOB}\nRun 'cwpy COMMAND --help' for a command's "
                                       "options; options without a command are the demo's.",
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"cwpy {version}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    for command in commands:
        command.add_parser(sub)
    return p
