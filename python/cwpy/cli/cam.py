"""`cwpy cam [FILE]`: from a conjunction data message to the least-propellant finite burn that
brings the collision probability under the threshold (issue 12).

It reads a CCSDS CDM (KVN or XML, :func:`cwpy.read_cdm`; ``-`` reads standard input; no FILE: the
embedded sample message ``cwpy/data/sample_cdm.kvn``, made by ``tools/gen_sample_cdm.py``) and
prints the conjunction, its 2D Pc and whether the short-encounter assumption holds
(:func:`cwpy.conjunction_pc`), the designed maneuver of object 1 and its impulsive limit
(``cwpy.cam.design_cam``; ``--model``: its deviation model, e.g. Schweighart-Sedwick J2), the
design flown in the nonlinear truth (``cwpy.reference_encounter.verify_cam``; ``--truth``:
two-body, or with the zonal J2 / J2-J4) and the trade of propellant against lead time
(``cwpy.cam.cam_trade``). ``--json``: the same as one report; ``--csv``: the trade table;
``--out DIR``: the encounter-plane and trade figures.

Object 1 is the maneuvering vehicle; vectors are in its RTN (= RSW) frame at TCA; km, s, kg,
km/s inside, m and m/s where the text says so.
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib
import importlib.resources
import math
import os
import sys
import warnings
from typing import Any, Callable, Dict, List, Optional, Tuple, Union

import numpy as np

from .. import scenarios
from .._core import G0, HAS_CVODE, MU_EARTH
from ..cdm import read_cdm
from ..conjunction import Conjunction, PcResult, conjunction_pc
from ..diagnostics import LinearizationWarning
from ..typing import VehicleName
from .cam_report import print_report, report
from .output import Progress, dump_json, outdir, write_csv
from .parser import nonnegative, output_args, positive, vehicle_arg

__all__ = ["SAMPLE_RESOURCE", "DEFAULT_VEHICLE", "CAM_DIRECTIONS", "CAM_MODELS", "TRUTH_GRAVITY",
           "Backend", "load_backend", "sample_text", "read_conjunction", "resolve_vehicle",
           "report", "run", "add_parser"]

#: The embedded sample message, inside the package (shipped by the wheel).
SAMPLE_RESOURCE: Tuple[str, ...] = ("data", "sample_cdm.kvn")
#: The vehicle when none is named: the dissertation's first (m0 780 kg, 650 kg dry).
DEFAULT_VEHICLE: VehicleName = "Marte 1M"
#: The catalog vehicles' exhaust speed (km/s) and mass flows: the 220-km study's (Tables 5, 8).
CATALOG_SCENARIO = "leo220"
CAM_DIRECTIONS = ("free", "radial", "along-track", "normal", "best-axis")
#: ``--model``: design_cam's deviation models by name (cwpy.cam.CAM_MODELS).
CAM_MODELS = ("auto", "cw", "yamanaka-ankersen", "schweighart-sedwick")
#: ``--truth``: verify_cam's gravity fields (cwpy.reference_encounter.GRAVITY_MODELS).
TRUTH_GRAVITY = ("two-body", "j2", "j2-j4")
#: Earliest default burn start, s before TCA (the contract's default); latest: one orbit period.
DEFAULT_EARLIEST = 600.0


# --- the CAM library (branches `cam` and `truth`), imported when the command runs ---------------

@dataclasses.dataclass(frozen=True)
class Backend:
    """What `cwpy cam` calls: ``cwpy.cam`` (Vehicle, design_cam, cam_trade) and
    ``cwpy.reference_encounter.verify_cam`` (None when not wanted). Tests inject a stand-in."""

    Vehicle: Any
    design_cam: Callable[..., Any]
    cam_trade: Callable[..., Any]
    verify_cam: Optional[Callable[..., Any]]


def _module(name: str, what: str) -> Any:
    try:
        return importlib.import_module(f"cwpy.{name}")
    except ModuleNotFoundError as exc:
        if exc.name != f"cwpy.{name}":
            raise
        raise ModuleNotFoundError(f"cam: this cwpy has no cwpy.{name} ({what}); `cwpy cam` "
                                  "needs it", name=exc.name) from None


def load_backend(verify: bool = True) -> Backend:
    """The CAM functions, imported now (``import cwpy`` stays light and this module imports
    without them)."""
    cam = _module("cam", "design_cam, cam_trade")
    truth = _module("reference_encounter", "verify_cam") if verify else None
    return Backend(cam.Vehicle, cam.design_cam, cam.cam_trade,
                   None if truth is None else truth.verify_cam)


# --- input -------------------------------------------------------------------------------------

def sample_text() -> str:
    """The embedded sample message (KVN)."""
    res = importlib.resources.files("cwpy")
    for part in SAMPLE_RESOURCE:
        res = res / part
    return res.read_text(encoding="utf-8")


def read_conjunction(path: Optional[str]) -> Tuple[Conjunction, str]:
    """The conjunction of ``path`` (``-``: standard input; None: the sample) and its label."""
    if path is None:
        return read_cdm(sample_text()), "the embedded sample message (cwpy/data/sample_cdm.kvn)"
    if path == "-":
        return read_cdm(sys.stdin.read()), "<stdin>"
    if not os.path.isfile(path):
        raise FileNotFoundError(f"cam: no such file {path!r}")
    return read_cdm(path), path


def _catalog(v: scenarios.Vehicle) -> Tuple[float, float, float, float]:
    """(m0, dry mass, ve, mdot) of a catalog vehicle in the 220-km study."""
    sc = scenarios.SCENARIOS[CATALOG_SCENARIO]
    return v.m0, v.dry_mass, sc.ve, sc.mdot[v.name]


def resolve_vehicle(args: argparse.Namespace, vehicle_class: Any) -> Any:
    """The ``cwpy.cam.Vehicle`` of the flags: the catalog vehicle, then each given flag."""
    m0, dry, ve, mdot = _catalog(args.vehicle)
    name = args.vehicle.name
    custom = any(x is not None for x in (args.m0, args.dry_mass, args.ve, args.isp, args.mdot))
    m0 = m0 if args.m0 is None else args.m0
    dry = dry if args.dry_mass is None else args.dry_mass
    if args.isp is not None:
        ve = args.isp * G0  # G0 in km/s^2
    elif args.ve is not None:
        ve = args.ve
    lo, hi = (mdot, mdot) if args.mdot is None else tuple(args.mdot)
    if not dry < m0:
        raise ValueError(f"--dry-mass: must be < --m0 = {m0:g} kg (got {dry:g} kg)")
    if not lo <= hi:
        raise ValueError(f"--mdot: MIN {lo:g} must be <= MAX {hi:g} kg/s")
    return vehicle_class(m0=m0, dry_mass=dry, ve=ve, mdot_range=(lo, hi),
                         name=name + (" (modified)" if custom else ""))


def _points(s: str) -> int:
    try:
        k = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer (got {s!r})") from None
    if k < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0 (got {s})")
    return k


def _direction(s: str) -> Union[str, np.ndarray]:
    if s in CAM_DIRECTIONS:
        return s
    try:
        v = np.array([float(x) for x in s.split(",")])
    except ValueError:
        v = np.zeros(0)
    if v.shape != (3,) or not np.all(np.isfinite(v)) or not np.linalg.norm(v) > 0.0:
        raise argparse.ArgumentTypeError(
            f"expected one of {', '.join(CAM_DIRECTIONS)} or a non-zero RSW vector X,Y,Z "
            f"(got {s!r})")
    return v / np.linalg.norm(v)


def _period(conj: Conjunction) -> float:
    """Object 1's orbit period (vis-viva), s."""
    x = conj.object1.inertial_state()
    inv_a = 2.0 / float(np.linalg.norm(x[:3])) - float(x[3:] @ x[3:]) / MU_EARTH
    if not inv_a > 0.0:
        raise ValueError("cam: object 1 is not on a closed orbit (vis-viva a <= 0)")
    return 2.0 * math.pi * math.sqrt(inv_a ** -3 / MU_EARTH)


def _lead_window(args: argparse.Namespace, conj: Conjunction) -> Tuple[float, float]:
    lo, hi = (DEFAULT_EARLIEST, _period(conj)) if args.lead_time is None else args.lead_time
    if not (0.0 < lo <= hi):
        raise ValueError(f"--lead-time: need 0 < MIN <= MAX (got {lo:g}, {hi:g} s)")
    if not lo > args.margin:
        raise ValueError(f"--lead-time: MIN {lo:g} s must exceed --margin {args.margin:g} s "
                         "(the burn must end a margin before TCA)")
    return lo, hi


# --- the report --------------------------------------------------------------------------------

def _figures(out: str, r: Dict[str, Any], design: Any, trade: Any) -> List[str]:
    from .. import plotting_cam
    c = r["conjunction"]
    tag = f"{c['object1']['designator']}_{c['object2']['designator']}".replace(" ", "_")
    title = f"{c['object1']['name']} / {c['object2']['name']} at TCA {c['tca_utc']}"
    figs = [plotting_cam.encounter_plane(
        os.path.join(out, f"cam_{tag}_encounter_plane.png"), design.encounter_covariance,
        design.encounter_basis @ design.miss_vector_before,
        design.encounter_basis @ design.miss_vector_after if design.feasible else None,
        design.hbr, pc_before=design.pc_before,
        pc_after=design.pc_after if design.feasible else None, title=title)]
    if trade is not None and len(trade.lead_time):
        rows = r["trade"]
        ok = np.asarray(trade.feasible, dtype=bool)  # infeasible leads: gaps in the finite burn's
        figs.append(plotting_cam.cam_trade(
            os.path.join(out, f"cam_{tag}_trade.png"), np.asarray(trade.lead_time, dtype=float),
            np.where(ok, np.asarray(trade.propellant, dtype=float), np.nan),
            np.where(ok, np.asarray(trade.delta_v, dtype=float), np.nan),
            np.array([x["impulsive_propellant_kg"] for x in rows]),
            np.asarray(trade.impulsive_delta_v, dtype=float),
            design=(design.start_before_tca, design.propellant, design.delta_v)
            if design.feasible else None,
            title=f"{title}: Pc <= {design.pc_max:g}, {r['vehicle']['name']}"))
    return figs


# --- the command ---------------------------------------------------------------------------------

def _warn_untrusted_pc(pc: PcResult) -> None:
    """A 2D Pc outside the short-encounter assumption must not look trusted: cwpy's warning
    (``--strict``: exit 3 before any design)."""
    if not pc.valid:
        warnings.warn(f"2D Pc: {pc.validity}", LinearizationWarning, stacklevel=2)


def _warn_truth_miss(verification: Any) -> None:
    """The linear design that fails in the truth model: the linearization failed."""
    if verification is not None and not verification.meets:
        warnings.warn(f"the designed burn flown in truth gives Pc {verification.pc:.3e} "
                      f"(> {verification.pc_max:g}) or a miss under the HBR; linearization "
                      f"error {verification.linearization_error * 1e3:.3g} m",
                      LinearizationWarning, stacklevel=2)


def run(args: argparse.Namespace) -> int:
    """`cwpy cam`: read, assess, design, verify, trade; returns the exit status."""
    conj, source = read_conjunction(args.file)
    if args.hbr is None and conj.hbr is None:
        raise ValueError("--hbr: the message gives no hard-body radius (no COMMENT HBR line); "
                         "pass --hbr KM")
    lead = _lead_window(args, conj)
    out = outdir(args.out)
    try:
        backend = load_backend(verify=not args.no_verify and HAS_CVODE)
    except ModuleNotFoundError as exc:
        print(f"cwpy: error: {exc}", file=sys.stderr)
        return 1
    vehicle = resolve_vehicle(args, backend.Vehicle)
    pc = conjunction_pc(conj, hbr=args.hbr, method=args.method)
    _warn_untrusted_pc(pc)
    common: Dict[str, Any] = dict(hbr=args.hbr, margin=args.margin, direction=args.direction,
                                  method=args.method)
    if args.model != "auto":  # the library's defaults are not repeated
        common["model"] = args.model
    truth: Dict[str, Any] = {} if args.truth == "two-body" else {"gravity": args.truth}
    with Progress("cam: design, truth, trade", 3, args.quiet) as bar:
        design = backend.design_cam(conj, vehicle, args.pc_max, lead_time=lead, **common)
        bar.step()
        skipped = ("--no-verify" if args.no_verify else "cwpy built without CVODE"
                   if not HAS_CVODE else "no feasible design" if not design.feasible else None)
        verification = (backend.verify_cam(conj, design, **truth)
                        if skipped is None and backend.verify_cam is not None else None)
        _warn_truth_miss(verification)
        bar.step()
        trade = None
        if args.trade_points > 0:
            trade = backend.cam_trade(conj, vehicle,
                                      np.linspace(lead[0], lead[1], args.trade_points),
                                      args.pc_max, **common)
        bar.step()
    direction = args.direction if isinstance(args.direction, str) else list(args.direction)
    settings = {"pc_max": args.pc_max, "lead_time_s": list(lead), "margin_s": args.margin,
                "direction": direction, "method": args.method, "hbr_km": pc.hbr,
                "model": args.model, "truth": args.truth, "verification_skipped": skipped}
    r = report(conj, source, pc, vehicle, design, verification, trade, settings)
    r["figures"] = _figures(out, r, design, trade) if out is not None else []
    if args.json:
        dump_json(r)
    elif args.csv:
        if not r["trade"]:
            raise ValueError("--csv: writes the trade table; needs --trade-points >= 1")
        write_csv(r["trade"])
    else:
        print_report(r, skipped)
        for f in r["figures"]:
            print(f"  wrote {f}")
    return 0


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Register `cam` and its options."""
    s = sub.add_parser(
        "cam", help="a conjunction message: Pc, the least-propellant avoidance burn, its check "
                    "in truth, the lead-time trade",
        description="Read a CCSDS conjunction data message (KVN or XML; no FILE: the embedded "
                    "sample, a fast LEO conjunction with Pc ~ 2.5e-3), assess its 2D Pc and "
                    "whether the short-encounter assumption holds, design the least-propellant "
                    "finite burn of object 1 (the maneuverable one) that brings the Pc under "
                    "--pc-max, fly it in the nonlinear truth (two-body, or with J2: --truth), "
                    "and tabulate propellant against lead time.")
    s.add_argument("file", nargs="?", default=None, metavar="FILE",
                   help="the CDM (KVN or XML; '-': standard input; default: the embedded sample)")
    output_args(s, None, "write the encounter-plane and trade figures (PNG) to DIR")
    g = s.add_argument_group("vehicle (object 1)")
    g.add_argument("--vehicle", type=vehicle_arg, default=scenarios.vehicle(DEFAULT_VEHICLE),
                   metavar="NAME",
                   help=f"the dissertation's catalog vehicle (default {DEFAULT_VEHICLE!r}: m0 "
                        "780 kg, 650 kg dry, mdot 0.029 kg/s, ve 0.5 km/s; case and spaces "
                        "ignored); the flags below override its values")
    g.add_argument("--m0", type=positive, default=None, metavar="KG", help="mass now, kg")
    g.add_argument("--dry-mass", type=positive, default=None, metavar="KG", help="dry mass, kg")
    ve = g.add_mutually_exclusive_group()
    ve.add_argument("--ve", type=positive, default=None, metavar="KM_S", help="exhaust speed, km/s")
    ve.add_argument("--isp", type=positive, default=None, metavar="S",
                    help="specific impulse, s (ve = Isp g0)")
    g.add_argument("--mdot", type=positive, nargs=2, default=None, metavar=("MIN", "MAX"),
                   help="mass-flow range, kg/s (equal: a fixed flow; default the vehicle's)")
    d = s.add_argument_group("design")
    d.add_argument("--pc-max", type=positive, default=1e-4, metavar="PC",
                   help="largest acceptable Pc after the burn (default 1e-4)")
    d.add_argument("--hbr", type=positive, default=None, metavar="KM",
                   help="combined hard-body radius, km (default: the message's COMMENT HBR)")
    d.add_argument("--lead-time", type=positive, nargs=2, default=None, metavar=("MIN", "MAX"),
                   help=f"burn start window, s before TCA (default {DEFAULT_EARLIEST:g} s to one "
                        "orbit period of object 1); also the trade's range")
    d.add_argument("--margin", type=nonnegative, default=60.0, metavar="S",
                   help="the burn ends at least this long before TCA, s (default 60)")
    d.add_argument("--direction", type=_direction, default="free", metavar="DIR",
                   help=f"exhaust direction: {', '.join(CAM_DIRECTIONS)} or an RSW vector "
                        "X,Y,Z (default free)")
    d.add_argument("--method", choices=("foster", "chan"), default="foster",
                   help="2D Pc method (default foster)")
    d.add_argument("--trade-points", type=_points, default=12, metavar="N",
                   help="lead times in the trade table (0: no trade; default 12)")
    d.add_argument("--model", choices=CAM_MODELS, default="auto",
                   help="the linear model of object 1's deviation (default auto: CW, or "
                        "Yamanaka-Ankersen from e = 0.01 on; schweighart-sedwick: the J2 model "
                        "of object 1's orbit, for e < 0.01)")
    d.add_argument("--truth", choices=TRUTH_GRAVITY, default="two-body",
                   help="the gravity of the CVODE truth both objects fly in (default two-body; "
                        "j2: with Earth's zonal J2; j2-j4: J2, J3, J4)")
    d.add_argument("--no-verify", action="store_true",
                   help="skip the verification in the CVODE truth")
    s.set_defaults(func=run)

