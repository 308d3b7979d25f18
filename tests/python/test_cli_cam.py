"""`cwpy cam` (issue 12): the embedded sample message (real: read_cdm, conjunction_pc), the
command's flags, output (text, JSON, CSV, figures), warnings, --strict and exit codes.

STAND-IN: design_cam, cam_trade and verify_cam come from the branches `cam` and `truth`. Until they
are merged, the command runs here on `_StandIn` (the `backend` fixture), which has exactly the
attributes of the CAM interface (issue 12) and deterministic made-up numbers: the tests using that
fixture check the command's plumbing (what is passed in, what is printed and written), not the
CAM physics. `test_sample_run_on_the_real_library` runs the real functions; it is skipped until
cwpy.cam (and, with CVODE, cwpy.reference_encounter) exist.
"""

import dataclasses
import datetime as dt
import json
import math
import os
import pathlib
import subprocess
import sys
from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import pytest

import cwpy
from cwpy.cli import EXIT_STRICT, main
from cwpy.cli import cam as cli_cam

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data" / "cdm"
GENERATOR = ROOT / "tools" / "gen_sample_cdm.py"
SAMPLE_XML = DATA / "cwpy" / "sample_cdm.xml"
PNG = b"\x89PNG\r\n\x1a\n"
#: The sample's object 1: a = RE + 705 km (tools/gen_sample_cdm.py, WGS-84 RE 6378.137 km).
SAMPLE_A_KM = 6378.137 + 705.0


# --- the embedded sample (real) ---------------------------------------------------------------

@pytest.fixture(scope="module")
def sample():
    return cwpy.read_cdm(cli_cam.sample_text())


def test_sample_is_package_data():
    import importlib.resources
    res = importlib.resources.files("cwpy").joinpath(*cli_cam.SAMPLE_RESOURCE)
    assert res.is_file()
    assert res.read_text(encoding="ascii").startswith("CCSDS_CDM_VERS")


def test_sample_is_a_fast_leo_conjunction_with_a_maneuverable_object1(sample):
    assert sample.object1.maneuverable is True and sample.object2.maneuverable is False
    assert sample.object2.object_type == "DEBRIS"
    assert sample.hbr == pytest.approx(0.020, rel=1e-15)            # COMMENT HBR = 20 [m]
    assert sample.tca == dt.datetime(2026, 12, 18, 9, 41, 27, 318000, tzinfo=dt.timezone.utc)
    assert sample.relative_speed > 10.0                              # km/s: a fast encounter
    r = np.linalg.norm(sample.object1.state[:3])
    assert 6378.137 + 690.0 < r < 6378.137 + 720.0                   # LEO, ~705 km
    assert sample.derived == ()                                      # every relative field given
    # the printed miss and relative state agree with the states (to their printed mm, mm/s)
    rel = cwpy.conjunction.relative_state_rtn(sample.object1, sample.object2)
    np.testing.assert_allclose(sample.relative_state, rel, rtol=0.0, atol=5.1e-7)
    assert sample.miss_distance == pytest.approx(np.linalg.norm(rel[:3]), abs=5.1e-7)


def test_sample_pc_matches_its_independent_quadrature(sample):
    # COLLISION_PROBABILITY was computed by the generator with numpy alone (Gauss-Legendre over
    # the HBR disk), printed with 7 digits: agreement to its rounding (5e-7 relative).
    pc = cwpy.conjunction_pc(sample)
    assert pc.pc == pytest.approx(sample.collision_probability, rel=1e-6)
    assert pc.pc > 10 * 1e-4                                         # well above the red line
    assert pc.valid, str(pc.validity)                                # 2D is valid here


def test_sample_is_what_the_generator_writes(tmp_path):
    if not GENERATOR.is_file():
        pytest.skip("tools/ is not beside these tests (installed-wheel run)")
    out, xml = tmp_path / "sample.kvn", tmp_path / "sample.xml"
    run = subprocess.run([sys.executable, str(GENERATOR), "--out", str(out), "--xml", str(xml),
                          "--check"], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "MISMATCH" not in run.stdout
    assert out.read_text() == cli_cam.sample_text()
    assert xml.read_text() == SAMPLE_XML.read_text()


def test_sample_in_xml_reads_the_same(sample):
    x = cwpy.read_cdm(str(SAMPLE_XML))
    for name in ("tca", "miss_distance", "relative_speed", "hbr", "collision_probability",
                 "message_id", "originator", "creation_date"):
        assert getattr(x, name) == getattr(sample, name), name
    np.testing.assert_array_equal(x.relative_state, sample.relative_state)
    for a, b in ((x.object1, sample.object1), (x.object2, sample.object2)):
        assert (a.name, a.designator, a.maneuverable, a.object_type) == \
            (b.name, b.designator, b.maneuverable, b.object_type)
        np.testing.assert_array_equal(a.state, b.state)
        np.testing.assert_array_equal(a.covariance, b.covariance)


# --- the stand-in (replace by the real cwpy.cam / verify_cam at merge) --------------------------

@dataclasses.dataclass(frozen=True)
class Vehicle:  # STAND-IN for cwpy.cam.Vehicle (cam_api.md)
    m0: float
    dry_mass: float
    ve: float
    mdot_range: Tuple[float, float]
    name: str = ""


@dataclasses.dataclass(frozen=True)
class ImpulsiveCam:  # STAND-IN
    feasible: bool
    start_before_tca: float
    delta_v_vector: np.ndarray
    delta_v: float
    propellant: float
    pc_after: float
    miss_after: float


@dataclasses.dataclass(frozen=True)
class CamDesign:  # STAND-IN
    feasible: bool
    reason: str
    start_before_tca: float
    duration: float
    mdot: float
    propellant: float
    delta_v: float
    direction: np.ndarray
    pc_before: float
    pc_after: float
    pc_max: float
    hbr: float
    method: str
    best_pc: float
    miss_before: float
    miss_after: float
    miss_vector_before: np.ndarray
    miss_vector_after: np.ndarray
    tca_shift: float
    encounter_covariance: np.ndarray
    encounter_basis: np.ndarray
    model: str
    model_reason: str
    n: float
    impulsive: ImpulsiveCam
    vehicle: Vehicle


@dataclasses.dataclass(frozen=True)
class CamTrade:  # STAND-IN
    lead_time: np.ndarray
    propellant: np.ndarray
    delta_v: np.ndarray
    impulsive_delta_v: np.ndarray
    pc_after: np.ndarray
    feasible: np.ndarray


@dataclasses.dataclass(frozen=True)
class CamVerification:  # STAND-IN
    tca: dt.datetime
    tca_shift: float
    miss: float
    miss_vector: np.ndarray
    pc: float
    pc_max: float
    meets: bool
    linear_miss: float
    linearization_error: float
    miss_nominal_truth: float
    sgp4_miss: Optional[float]


class _StandIn:
    """Records the calls; returns made-up but self-consistent numbers (propellant and delta-v
    by the rocket equation, the encounter plane of the real relative velocity)."""

    def __init__(self, feasible=True, meets=True):
        self.feasible, self.meets = feasible, meets
        self.calls: Dict[str, List[Any]] = {"design": [], "trade": [], "verify": []}

    def design_cam(self, conj, vehicle, pc_max=1e-4, **kw):
        self.calls["design"].append((conj, vehicle, pc_max, kw))
        v = conj.relative_state[3:] / np.linalg.norm(conj.relative_state[3:])
        a = np.cross(v, [1.0, 0.0, 0.0])
        a /= np.linalg.norm(a)
        basis = np.array([a, np.cross(v, a)])
        pc = cwpy.conjunction_pc(conj, hbr=kw.get("hbr"))
        before = basis.T @ (basis @ conj.relative_state[:3])
        after = before + 0.9 * basis[1]
        prop = 0.15
        dv = vehicle.ve * math.log(vehicle.m0 / (vehicle.m0 - prop))
        imp = ImpulsiveCam(True, 3000.0, np.array([0.0, dv * 0.98, 0.0]), dv * 0.98,
                           vehicle.m0 * -math.expm1(-dv * 0.98 / vehicle.ve), 9e-5,
                           float(np.linalg.norm(after)))
        return CamDesign(
            feasible=self.feasible, reason="" if self.feasible else "too little propellant",
            start_before_tca=3000.0, duration=prop / vehicle.mdot_range[1],
            mdot=vehicle.mdot_range[1], propellant=prop if self.feasible else 0.0, delta_v=dv,
            direction=np.array([0.0, -1.0, 0.0]), pc_before=pc.pc, pc_after=9.5e-5,
            pc_max=pc_max, hbr=pc.hbr, method="foster", best_pc=9.5e-5 if self.feasible else 3e-4,
            miss_before=float(np.linalg.norm(before)), miss_after=float(np.linalg.norm(after)),
            miss_vector_before=before, miss_vector_after=after, tca_shift=-0.012,
            encounter_covariance=basis @ pc.covariance @ basis.T, encounter_basis=basis,
            model="CW", model_reason="e = 0.0012 < 0.01: circular CW about object 1", n=1.06e-3,
            impulsive=imp, vehicle=vehicle)

    def cam_trade(self, conj, vehicle, lead_times, pc_max=1e-4, **kw):
        self.calls["trade"].append((lead_times, pc_max, kw))
        lt = np.asarray(lead_times, dtype=float)
        dv = 0.3 / lt  # km/s: "earlier is cheaper"
        prop = vehicle.m0 * -np.expm1(-dv * 1.02 / vehicle.ve)
        feasible = lt > lt[0]
        return CamTrade(lt, np.where(feasible, prop, np.nan), np.where(feasible, dv * 1.02, np.nan),
                        dv, np.full(lt.shape, 9e-5), feasible)

    def verify_cam(self, conj, design, **kw):
        self.calls["verify"].append(design)
        return CamVerification(conj.tca + dt.timedelta(seconds=-0.013), -0.013, design.miss_after,
                               design.miss_vector_after, 9.6e-5 if self.meets else 2e-4,
                               design.pc_max, self.meets, design.miss_after, 0.0021,
                               design.miss_before + 1e-4, None)


@pytest.fixture
def backend(monkeypatch):
    """STAND-IN: `cwpy cam` on _StandIn instead of cwpy.cam / cwpy.reference_encounter."""
    fake = _StandIn()

    def load(verify=True):
        return cli_cam.Backend(Vehicle, fake.design_cam, fake.cam_trade,
                               fake.verify_cam if verify else None)

    monkeypatch.setattr(cli_cam, "load_backend", load)
    return fake


def _json(capsys, args):
    assert main(["cam", "--json", "-q"] + args) == 0
    return json.loads(capsys.readouterr().out)


# --- the command on the stand-in ---------------------------------------------------------------

def test_defaults_passed_to_the_design(backend, capsys, sample):
    d = _json(capsys, [])
    (conj, vehicle, pc_max, kw), = backend.calls["design"]
    assert conj.message_id == sample.message_id and pc_max == 1e-4
    # Marte 1M of the 220-km study: M0 = 1.2 x 650 kg, mdot 0.029 kg/s (Table 8), ve 0.5 km/s
    assert vehicle == Vehicle(780.0, 650.0, 0.5, (0.029, 0.029), "Marte 1M")
    period = 2 * math.pi * math.sqrt(SAMPLE_A_KM ** 3 / cwpy.MU_EARTH)
    assert kw["lead_time"][0] == 600.0 and kw["lead_time"][1] == pytest.approx(period, rel=1e-9)
    assert kw == dict(lead_time=kw["lead_time"], hbr=None, margin=60.0, direction="free",
                      method="foster")
    lead_times, _, tkw = backend.calls["trade"][0]
    assert len(lead_times) == 12 and lead_times[0] == 600.0 and "lead_time" not in tkw
    assert len(backend.calls["verify"]) == (1 if cwpy.HAS_CVODE else 0)
    assert d["settings"]["lead_time_s"][1] == pytest.approx(period, rel=1e-9)


def test_json_report_has_every_part_with_units(backend, capsys, sample):
    d = _json(capsys, [])
    c = d["conjunction"]
    assert c["tca_utc"] == "2026-12-18T09:41:27.318Z"
    assert c["miss_distance_km"] == pytest.approx(sample.miss_distance)
    assert c["object1"]["maneuverable"] is True and c["object2"]["name"] == "SAMPLE DEB"
    p = d["collision_probability"]
    assert p["pc"] == pytest.approx(sample.collision_probability, rel=1e-6)
    assert p["short_encounter"]["holds"] is True and p["hbr_km"] == pytest.approx(0.02)
    g = d["design"]
    assert g["feasible"] and g["propellant_kg"] == pytest.approx(0.15)
    assert g["start_utc"] == "2026-12-18T08:51:27.318Z"            # TCA - 3000 s
    assert g["thrust_N"] == pytest.approx(0.029 * 0.5 * 1e3)
    assert len(g["miss_vector_after_rsw_km"]) == 3 and len(g["encounter_basis_rsw"]) == 2
    assert d["impulsive"]["delta_v_km_s"] > 0.0
    assert d["vehicle"]["isp_s"] == pytest.approx(500.0 / 9.80665)
    if cwpy.HAS_CVODE:
        assert d["verification"]["meets"] is True and d["verification"]["sgp4_miss_km"] is None
    rows = d["trade"]
    assert len(rows) == 12 and rows[0]["propellant_kg"] is None     # nan -> null
    for r in rows:
        # impulsive propellant: the rocket equation inverted, dv = ve ln(m0 / (m0 - m_p))
        assert 0.5 * math.log(780.0 / (780.0 - r["impulsive_propellant_kg"])) == pytest.approx(
            r["impulsive_delta_v_km_s"], rel=1e-12)
    # units on every numeric key of the design (no bare "propellant", "miss_before", ...)
    bare = {"propellant", "delta_v", "duration", "miss_before", "miss_after", "start_before_tca",
            "mdot", "hbr", "tca_shift"}
    assert not bare & set(g) and not bare & set(d["impulsive"])


def test_text_output_has_every_section(backend, capsys):
    assert main(["cam", "-q"]) == 0
    out = capsys.readouterr().out
    for text in ("Conjunction: the embedded sample message", "CWSAT-1", "SAMPLE DEB",
                 "TCA 2026-12-18T09:41:27.318Z", "miss 335.4 m", "relative speed 12.6435 km/s",
                 "Collision probability (2D, foster, HBR 20 m): 2.4552e-03",
                 "short-encounter assumption holds", "Vehicle (object 1): Marte 1M",
                 "Designed maneuver: Pc <= 0.0001", "model CW about object 1",
                 "impulsive limit", "Trade: propellant against lead time", "infeasible"):
        assert text in out, text
    assert ("Verification in truth (CVODE" if cwpy.HAS_CVODE else "Verification in truth: skipped") in out


def test_vehicle_flags(backend, capsys):
    _json(capsys, ["--vehicle", "soho", "--isp", "300", "--mdot", "0.01", "0.05", "--m0", "2300"])
    v = backend.calls["design"][-1][1]
    assert v.name == "SOHO (modified)" and v.m0 == 2300.0 and v.dry_mass == 1850.0
    assert v.ve == pytest.approx(300.0 * 9.80665e-3, rel=1e-15) and v.mdot_range == (0.01, 0.05)


def test_design_flags(backend, capsys):
    _json(capsys, ["--pc-max", "1e-5", "--hbr", "0.03", "--lead-time", "900", "4000",
                   "--margin", "120", "--direction", "0,1,1", "--trade-points", "3",
                   "--no-verify"])
    _, _, pc_max, kw = backend.calls["design"][-1]
    assert pc_max == 1e-5 and kw["hbr"] == 0.03 and kw["lead_time"] == (900.0, 4000.0)
    np.testing.assert_allclose(kw["direction"], [0.0, 2 ** -0.5, 2 ** -0.5], rtol=0, atol=1e-15)
    np.testing.assert_allclose(backend.calls["trade"][-1][0], [900.0, 2450.0, 4000.0])
    assert backend.calls["verify"] == []


def test_csv_is_the_trade_table(backend, capsys):
    assert main(["cam", "--csv", "-q", "--trade-points", "4"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("lead_time_s,propellant_kg,delta_v_km_s,impulsive_delta_v_km_s")
    assert len(lines) == 5


def test_figures(backend, capsys, tmp_path):
    pytest.importorskip("matplotlib")
    d = _json(capsys, ["--out", str(tmp_path)])
    names = sorted(os.path.basename(f) for f in d["figures"])
    assert names == ["cam_99001_99002_encounter_plane.png", "cam_99001_99002_trade.png"]
    for f in d["figures"]:
        with open(f, "rb") as fh:
            assert fh.read(8) == PNG and os.path.getsize(f) > 10000


def test_figures_skipped_without_matplotlib(backend, capsys, tmp_path, monkeypatch):
    from cwpy.cli import output
    monkeypatch.setattr(output, "have_matplotlib", lambda: False)
    assert main(["cam", "-q", "--out", str(tmp_path / "figs")]) == 0
    err = capsys.readouterr().err
    assert err.count(output.NO_MATPLOTLIB) == 1 and not (tmp_path / "figs").exists()


def test_infeasible_design_is_reported_with_the_best_pc(backend, capsys):
    backend.feasible = False
    assert main(["cam", "-q"]) == 0
    out = capsys.readouterr().out
    assert "INFEASIBLE: too little propellant; best Pc reachable 3.000e-04" in out
    assert "Verification in truth: skipped (no feasible design)" in out or not cwpy.HAS_CVODE


@pytest.mark.skipif(not cwpy.HAS_CVODE, reason="verification needs CVODE")
def test_truth_miss_warns_and_strict_exits_3(backend, capsys):
    backend.meets = False
    assert main(["cam", "-q"]) == 0
    assert "cwpy: warning: LinearizationWarning: the designed burn flown in truth" in \
        capsys.readouterr().err
    assert main(["cam", "-q", "--strict"]) == EXIT_STRICT


def test_invalid_2d_pc_warns_and_strict_exits_3(backend, capsys):
    slow = str(DATA / "orekit" / "AlfanoTestCase01.cdm")  # 0.014 m/s: 2D Pc not valid
    assert main(["cam", slow, "-q", "--trade-points", "0", "--no-verify"]) == 0
    cap = capsys.readouterr()
    assert "short-encounter assumption FAILS" in cap.out
    assert "cwpy: warning: LinearizationWarning: 2D Pc: short-encounter assumption FAILS" in cap.err
    assert main(["cam", slow, "-q", "--strict", "--no-verify"]) == EXIT_STRICT


# --- errors (real: no stand-in needed before the design is called) ------------------------------

@pytest.mark.parametrize("args, code, needle", [
    (["missing.cdm"], 1, "cam: no such file 'missing.cdm'"),
    ([str(DATA / "orekit" / "CDM-missing-TCA.txt")], 2, "TCA"),
    ([str(DATA / "orekit" / "CDMExample1.xml")], 2, "positive semi-definite"),
    (["--lead-time", "50", "4000"], 2, "--lead-time: MIN 50 s must exceed --margin 60 s"),
    (["--lead-time", "4000", "900"], 2, "--lead-time: need 0 < MIN <= MAX"),
    (["--direction", "up"], 2, "--direction: expected one of free"),
    (["--vehicle", "Apollo"], 2, "unknown vehicle 'Apollo'"),
    (["--ve", "1", "--isp", "300"], 2, "not allowed with argument"),
    (["--trade-points", "-1"], 2, "--trade-points: must be >= 0"),
])
def test_errors_name_the_option(args, code, needle, capsys, backend):
    assert main(["cam", "-q"] + args) == code
    assert needle in capsys.readouterr().err


def test_message_without_hbr_needs_the_flag(capsys, backend, tmp_path):
    text = "".join(line for line in cli_cam.sample_text().splitlines(keepends=True)
                   if not line.startswith("COMMENT HBR"))
    path = tmp_path / "no_hbr.kvn"
    path.write_text(text)
    assert main(["cam", "-q", str(path)]) == 2
    assert "--hbr: the message gives no hard-body radius" in capsys.readouterr().err
    assert main(["cam", "-q", "--json", "--hbr", "0.02", str(path)]) == 0
    assert json.loads(capsys.readouterr().out)["collision_probability"]["pc"] == pytest.approx(
        cwpy.read_cdm(cli_cam.sample_text()).collision_probability, rel=1e-6)


def test_xml_message(capsys, backend):
    d = _json(capsys, [str(SAMPLE_XML)])
    assert d["conjunction"]["source"] == str(SAMPLE_XML)
    assert d["collision_probability"]["pc"] == pytest.approx(2.455228e-03, rel=1e-6)


def test_standard_input(capsys, backend, monkeypatch):
    import io
    monkeypatch.setattr(sys, "stdin", io.StringIO(cli_cam.sample_text()))
    d = _json(capsys, ["-"])
    assert d["conjunction"]["source"] == "<stdin>"
    assert d["conjunction"]["message_id"] == "CWPY_SAMPLE_99001_99002_20261218T094127"


@pytest.mark.parametrize("args, needle", [
    (["--dry-mass", "800"], "--dry-mass: must be < --m0 = 780 kg"),
    (["--mdot", "0.05", "0.01"], "--mdot: MIN 0.05 must be <= MAX 0.01 kg/s"),
])
def test_vehicle_errors_name_the_option(args, needle, capsys, backend):
    assert main(["cam", "-q"] + args) == 2
    assert needle in capsys.readouterr().err


def test_missing_cam_library_is_a_clear_error(capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "cwpy.cam", None)  # as on a build without the module
    assert main(["cam", "-q"]) == 1
    assert "cwpy: error: cam: this cwpy has no cwpy.cam (design_cam, cam_trade)" in \
        capsys.readouterr().err


def test_cam_is_in_the_help(capsys):
    assert main(["--help"]) == 0
    assert "cam" in capsys.readouterr().out


def test_sample_run_on_the_real_library(capsys):
    """The README's default example, `cwpy cam`, on the real design and verification."""
    pytest.importorskip("cwpy.cam")
    if cwpy.HAS_CVODE:
        pytest.importorskip("cwpy.reference_encounter")
    d = _json(capsys, [])
    g = d["design"]
    assert g["feasible"] and g["pc_before"] > 1e-4 >= g["pc_after"]
    # Pc, not the distance, is the requirement: the free direction may move the miss towards
    # the covariance's narrow axis, to a smaller distance (the sample: 335 m -> 282 m)
    assert g["miss_after_km"] >= g["hbr_km"]
    if cwpy.HAS_CVODE:
        assert d["verification"]["meets"] and d["verification"]["pc"] <= 1e-4
    feasible = [r for r in d["trade"] if r["feasible"]]
    assert feasible and all(r["propellant_kg"] > 0 for r in feasible)


# --- the figures' pieces (real) ----------------------------------------------------------------

def test_covariance_ellipse_is_the_k_sigma_contour():
    from cwpy import plotting_cam
    c = np.array([[4.0, 1.5], [1.5, 1.0]])
    e = plotting_cam.covariance_ellipse(c, k=3.0, points=73)
    # every point on x^T C^-1 x = 9 (the inverse by hand: det 1.75)
    inv = np.array([[1.0, -1.5], [-1.5, 4.0]]) / 1.75
    np.testing.assert_allclose(np.einsum("ni,ij,nj->n", e, inv, e), 9.0, rtol=1e-13)
    # its extent along x is k sqrt(C_xx), along y k sqrt(C_yy) (the contour's tangent box)
    assert e[:, 0].max() == pytest.approx(6.0, rel=2e-3) and e[:, 1].max() == pytest.approx(3.0, rel=2e-3)
    with pytest.raises(ValueError, match="cov: must be positive definite"):
        plotting_cam.covariance_ellipse([[1.0, 0.0], [0.0, 0.0]])


def test_cam_figure_titles_fit(tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    from cwpy import plotting_cam
    checked = []
    real_save = plotting_cam._save

    def save(fig, path):
        fig.canvas.draw()
        for ax in fig.axes:
            if ax.title.get_text():
                ext = ax.title.get_window_extent()
                assert ext.x0 >= fig.bbox.x0 - 1 and ext.x1 <= fig.bbox.x1 + 1, path
                assert ext.y1 <= fig.bbox.y1 + 1, path
                checked.append(path)
        return real_save(fig, path)

    monkeypatch.setattr(plotting_cam, "_save", save)
    long = "CWSAT-1 / SAMPLE DEB at TCA 2026-12-18T09:41:27.318Z: Pc <= 0.0001, Marte 1M " * 3
    c = np.array([[0.09, 0.01], [0.01, 0.002]])
    plotting_cam.encounter_plane(str(tmp_path / "a.png"), c, [0.3, -0.06], [0.3, 0.8], 0.02,
                                 pc_before=2e-3, pc_after=9e-5, title=long)
    plotting_cam.encounter_plane(str(tmp_path / "b.png"), c, [0.3, -0.06], None, 0.02, title=long)
    lt = np.array([600.0, 1200.0, 2400.0])
    plotting_cam.cam_trade(str(tmp_path / "c.png"), lt, [np.nan, 0.4, 0.2], [np.nan, 3e-4, 1.5e-4],
                           [0.8, 0.39, 0.19], [5e-4, 2.9e-4, 1.4e-4], design=(2400.0, 0.2, 1.5e-4),
                           title=long)
    assert len(checked) == 3
