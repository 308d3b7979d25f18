#!/usr/bin/env python3
"""Writes python/cwpy/data/sample_cdm.kvn, the conjunction `cwpy cam` uses when given no file.

The message is made up here (no real object, MIT like the project): a fast LEO conjunction at
about 705 km altitude between a maneuverable sun-synchronous payload (object 1, i = 98.2 deg) and
a piece of debris whose orbit plane crosses it at 115 degrees (relative speed 12.6 km/s), two
days after the message. Its combined covariance and its hard-body radius (``COMMENT HBR``, as CARA writes it) give
a 2D Pc of a few 1e-3, well above the usual 1e-4 red threshold, so that a maneuver is needed.

Everything is computed with numpy alone, independently of cwpy: the two-body states from orbital
elements, object 1's RTN frame, the relative state, and the 2D Pc (printed as
``COLLISION_PROBABILITY``) by a polar Gauss-Legendre quadrature of the encounter-plane density
over the HBR disk. ``--check`` then reads the written file back with ``cwpy.read_cdm`` and
compares every quantity with the values here (needs an importable cwpy).

    python tools/gen_sample_cdm.py [--out FILE] [--xml FILE] [--check]

It also writes the same message in XML (tests/data/cdm/cwpy/sample_cdm.xml) for the tests of the
XML path.
"""

from __future__ import annotations

import argparse
import math
import pathlib
import sys

import numpy as np

MU = 398600.4418  # km^3/s^2
RE = 6378.137  # km
ROOT = pathlib.Path(__file__).resolve().parents[1]
OUT = ROOT / "python" / "cwpy" / "data" / "sample_cdm.kvn"
#: The same message in XML (CCSDS 505.0-B NDM/XML), for the tests of the XML path.
OUT_XML = ROOT / "tests" / "data" / "cdm" / "cwpy" / "sample_cdm.xml"

TCA = "2026-12-18T09:41:27.318"
CREATION = "2026-12-16T06:00:00.000"
HBR_M = 20.0
#: The miss in the encounter plane, m: along object 1's radial (projected) and the other axis.
MISS_M = (60.0, 330.0)
CROSSING_DEG = 115.0


def state_from_elements(a, e, i, raan, argp, nu):
    """Inertial position (km) and velocity (km/s) of a two-body orbit (angles in degrees)."""
    i, raan, argp, nu = np.radians([i, raan, argp, nu])
    p = a * (1.0 - e * e)
    r_pf = p / (1.0 + e * math.cos(nu)) * np.array([math.cos(nu), math.sin(nu), 0.0])
    v_pf = math.sqrt(MU / p) * np.array([-math.sin(nu), e + math.cos(nu), 0.0])
    rot = rotation_z(raan) @ rotation_x(i) @ rotation_z(argp)
    return rot @ r_pf, rot @ v_pf


def rotation_z(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rotation_x(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rotation_about(axis, t):
    """Rodrigues' rotation by t (rad) about the unit vector axis."""
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(t) * k + (1.0 - math.cos(t)) * k @ k


def rtn(r, v):
    """Columns R, T, N of the RTN frame of (r, v)."""
    radial = r / np.linalg.norm(r)
    normal = np.cross(r, v)
    normal /= np.linalg.norm(normal)
    return np.column_stack([radial, np.cross(normal, radial), normal])


def covariance(sigma, correlations):
    """6x6 RTN covariance (m, m/s) from the sigmas (R, T, N, Rdot, Tdot, Ndot) and the
    correlation coefficients {(i, j): rho}; checked positive definite."""
    corr = np.eye(6)
    for (i, j), rho in correlations.items():
        corr[i, j] = corr[j, i] = rho
    s = np.diag(sigma)
    c = s @ corr @ s
    assert np.linalg.eigvalsh(corr)[0] > 0.01, "correlations not positive definite"
    return c


def geometry():
    """The two states (km, km/s, EME2000) at TCA, built so that the relative position is
    perpendicular to the relative velocity (the rectilinear closest approach)."""
    r1, v1 = state_from_elements(RE + 705.0, 0.0012, 98.2, 40.0, 90.0, 151.3)
    # object 2 crosses object 1's position on a plane turned by CROSSING_DEG about the radial
    radial = r1 / np.linalg.norm(r1)
    v1_horizontal = v1 - radial * (radial @ v1)
    speed2 = math.sqrt(MU * (2.0 / np.linalg.norm(r1) - 1.0 / (RE + 712.0)))  # a = RE + 712 km
    v2 = rotation_about(radial, math.radians(CROSSING_DEG)) @ (
        v1_horizontal / np.linalg.norm(v1_horizontal)) * speed2
    v2 += radial * 0.0021  # a slight climb (km/s): e2 ~ 3e-4
    e_v = (v2 - v1) / np.linalg.norm(v2 - v1)
    a1 = radial - e_v * (e_v @ radial)
    a1 /= np.linalg.norm(a1)
    a2 = np.cross(e_v, a1)
    r2 = r1 + 1e-3 * (MISS_M[0] * a1 + MISS_M[1] * a2)
    return r1, v1, r2, v2


COV1 = covariance((14.0, 120.0, 9.0, 0.125, 0.016, 0.011),  # maneuverable payload (GNSS-less OD)
                  {(0, 1): -0.15, (0, 3): 0.14, (1, 4): 0.14, (0, 4): -0.93, (1, 3): -0.96, (2, 5): 0.35, (3, 4): -0.12})
COV2 = covariance((42.0, 610.0, 27.0, 0.64, 0.045, 0.03),  # debris, 2-day propagation
                  {(0, 1): -0.22, (0, 3): 0.2, (1, 4): 0.2, (0, 4): -0.95, (1, 3): -0.97, (2, 5): 0.4, (3, 4): -0.18})


def pc_2d(r, v, cov3, hbr, nodes=96):
    """2D Pc: the encounter-plane normal density of the miss, integrated over the disk of
    radius hbr by Gauss-Legendre in radius and in angle (independent of cwpy's Foster
    integrator). r, v: relative position and velocity; cov3: combined position covariance."""
    e_v = v / np.linalg.norm(v)
    k = int(np.argmin(np.abs(e_v)))
    x = np.cross(e_v, np.eye(3)[k])
    x /= np.linalg.norm(x)
    basis = np.column_stack([x, np.cross(e_v, x)])
    c = basis.T @ cov3 @ basis
    m = basis.T @ r
    ci = np.linalg.inv(c)
    g, w = np.polynomial.legendre.leggauss(nodes)
    rho = 0.5 * hbr * (g + 1.0)
    wr = 0.5 * hbr * w
    phi = math.pi * (g + 1.0)
    wp = math.pi * w
    total = 0.0
    for rr, wrr in zip(rho, wr):
        pts = np.stack([rr * np.cos(phi), rr * np.sin(phi)], axis=1) - m
        q = np.einsum("ni,ij,nj->n", pts, ci, pts)
        total += wrr * rr * float(np.sum(wp * np.exp(-0.5 * q)))
    return total / (2.0 * math.pi * math.sqrt(np.linalg.det(c)))


def combined_position_covariance(r1, v1, r2, v2):
    """The two RTN covariances rotated into the inertial frame and summed (position block, km^2)."""
    q1, q2 = rtn(r1, v1), rtn(r2, v2)
    return 1e-6 * (q1 @ COV1[:3, :3] @ q1.T + q2 @ COV2[:3, :3] @ q2.T)


def orbit_comments(r, v):
    """CARA-style comment lines: apogee and perigee altitudes (km over RE) and inclination."""
    h = np.cross(r, v)
    e_vec = np.cross(v, h) / MU - r / np.linalg.norm(r)
    a = 1.0 / (2.0 / np.linalg.norm(r) - v @ v / MU)
    e = float(np.linalg.norm(e_vec))
    inc = math.degrees(math.acos(h[2] / np.linalg.norm(h)))
    return [f"Apogee Altitude = {a * (1 + e) - RE:.0f} [km]",
            f"Perigee Altitude = {a * (1 - e) - RE:.0f} [km]", f"Inclination = {inc:.1f} [deg]"]


def _kv(key, value, unit=None):
    return f"{key:<36}= {value}" + (f" [{unit}]" if unit else "")


def _covariance_lines(c):
    axes = ("R", "T", "N", "RDOT", "TDOT", "NDOT")
    unit = lambda i, j: ("m**2" if i < 3 else "m**2/s" if j < 3 else "m**2/s**2")  # noqa: E731
    return [_kv(f"C{axes[i]}_{axes[j]}", f"{c[i, j]:.9e}", unit(i, j))
            for i in range(6) for j in range(i + 1)]


def _object_lines(which, designator, name, intl, kind, maneuverable, method, od_span, state, cov,
                  comments):
    lines = [_kv("OBJECT", which), _kv("OBJECT_DESIGNATOR", designator),
             _kv("CATALOG_NAME", "SATCAT"), _kv("OBJECT_NAME", name),
             _kv("INTERNATIONAL_DESIGNATOR", intl), _kv("OBJECT_TYPE", kind),
             _kv("OPERATOR_ORGANIZATION", "CW SAMPLE OPERATOR" if maneuverable == "YES" else "NONE"),
             _kv("EPHEMERIS_NAME", "NONE"), _kv("COVARIANCE_METHOD", method),
             _kv("MANEUVERABLE", maneuverable), _kv("REF_FRAME", "EME2000"),
             _kv("GRAVITY_MODEL", "EGM-96: 36D 36O"), _kv("ATMOSPHERIC_MODEL", "JBH09"),
             _kv("N_BODY_PERTURBATIONS", "MOON,SUN"), _kv("SOLAR_RAD_PRESSURE", "YES"),
             _kv("EARTH_TIDES", "YES"), _kv("INTRACK_THRUST", "NO")]
    lines += [f"COMMENT {c}" for c in comments]
    lines += [_kv("ACTUAL_OD_SPAN", f"{od_span:.2f}", "d")]
    lines += [_kv(k, f"{x:.9f}", "km") for k, x in zip(("X", "Y", "Z"), state[:3])]
    lines += [_kv(k, f"{x:.12f}", "km/s") for k, x in zip(("X_DOT", "Y_DOT", "Z_DOT"), state[3:])]
    return lines + _covariance_lines(cov)


def message():
    """The KVN text and the numbers it was made from."""
    r1, v1, r2, v2 = geometry()
    q1 = rtn(r1, v1)
    rel = np.concatenate([q1.T @ (r2 - r1), q1.T @ (v2 - v1)])
    miss = float(np.linalg.norm(r2 - r1))
    speed = float(np.linalg.norm(v2 - v1))
    pc = pc_2d(r2 - r1, v2 - v1, combined_position_covariance(r1, v1, r2, v2), HBR_M * 1e-3)
    lines = [
        _kv("CCSDS_CDM_VERS", "1.0"), _kv("CREATION_DATE", CREATION),
        _kv("ORIGINATOR", "CWPY SAMPLE"), _kv("MESSAGE_FOR", "CWSAT-1"),
        _kv("MESSAGE_ID", "CWPY_SAMPLE_99001_99002_20261218T094127"),
        "COMMENT A made-up conjunction for `cwpy cam` (tools/gen_sample_cdm.py); no real objects.",
        _kv("TCA", TCA), _kv("MISS_DISTANCE", f"{miss * 1e3:.3f}", "m"),
        _kv("RELATIVE_SPEED", f"{speed * 1e3:.3f}", "m/s")]
    lines += [_kv(f"RELATIVE_POSITION_{a}", f"{x * 1e3:.3f}", "m") for a, x in zip("RTN", rel[:3])]
    lines += [_kv(f"RELATIVE_VELOCITY_{a}", f"{x * 1e3:.3f}", "m/s") for a, x in zip("RTN", rel[3:])]
    lines += [_kv("COLLISION_PROBABILITY", f"{pc:.6e}"),
              _kv("COLLISION_PROBABILITY_METHOD", "FOSTER-1992"),
              f"COMMENT HBR = {HBR_M:g} [m]"]
    lines += _object_lines("OBJECT1", "99001", "CWSAT-1", "2026-901A", "PAYLOAD", "YES",
                           "CALCULATED", 3.5, np.r_[r1, v1], COV1, orbit_comments(r1, v1))
    lines += _object_lines("OBJECT2", "99002", "SAMPLE DEB", "2009-902XY", "DEBRIS", "NO",
                           "CALCULATED", 8.0, np.r_[r2, v2], COV2, orbit_comments(r2, v2))
    values = dict(r1=r1, v1=v1, r2=r2, v2=v2, relative_state=rel, miss=miss, speed=speed, pc=pc)
    return "\n".join(lines) + "\n", values


_HEADER_KEYS = ("CREATION_DATE", "ORIGINATOR", "MESSAGE_FOR", "MESSAGE_ID")
_OD_KEYS = ("ACTUAL_OD_SPAN",)
_STATE_KEYS = ("X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT")


def _xml_escape(text):
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def to_xml(kvn):
    """The KVN text written by :func:`message` as NDM/XML: the same keywords, values and units,
    in the <header>, <relativeMetadataData> (<relativeStateVector>), and per object <segment>
    (<metadata>, <data> with <odParameters>, <stateVector>, <covarianceMatrix>) elements."""
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<cdm xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
           'xsi:noNamespaceSchemaLocation="http://sanaregistry.org/r/ndmxml/ndmxml-1.0-master.xsd" '
           'id="CCSDS_CDM_VERS" version="1.0">', "<header>"]
    section, group = "header", None

    def close_group():
        nonlocal group
        if group is not None:
            out.append(f"</{group}>")
            group = None

    def open_group(name):
        nonlocal group
        if group != name:
            close_group()
            out.append(f"<{name}>")
            group = name

    for line in kvn.splitlines():
        if line.startswith("COMMENT "):
            key, value, unit = "COMMENT", line[len("COMMENT "):], None
        else:
            key, rest = (x.strip() for x in line.split("=", 1))
            value, _, unit = rest.partition(" [")
            unit = unit[:-1] if unit else None
        if key == "CCSDS_CDM_VERS":
            continue
        if section == "header" and key not in _HEADER_KEYS and key != "COMMENT":
            out += ["</header>", "<body>", "<relativeMetadataData>"]
            section = "relative"
        if key == "OBJECT":
            close_group()
            out.append("</relativeMetadataData>" if section == "relative" else "</data>\n</segment>")
            out += ["<segment>", "<metadata>"]
            section = "metadata"
        elif section == "metadata" and key in _OD_KEYS:
            out += ["</metadata>", "<data>"]
            section = "data"
        if section == "relative":
            if key.startswith("RELATIVE_POSITION") or key.startswith("RELATIVE_VELOCITY"):
                open_group("relativeStateVector")
            else:
                close_group()
        if section == "data":
            open_group("odParameters" if key in _OD_KEYS else "stateVector" if key in _STATE_KEYS
                       else "covarianceMatrix" if key.startswith("C") and key != "COMMENT"
                       else group)
        units = f' units="{unit}"' if unit else ""
        out.append(f"<{key}{units}>{_xml_escape(value)}</{key}>")
    close_group()
    out += ["</data>", "</segment>", "</body>", "</cdm>"]
    return "\n".join(out) + "\n"


def check(path, values):
    """Read the file back with cwpy and compare (km, km/s, km^2 units after the reader)."""
    import cwpy

    conj = cwpy.read_cdm(str(path))
    ok = [
        ("state 1", np.allclose(conj.object1.state, np.r_[values["r1"], values["v1"]], rtol=0,
                                atol=1e-9)),
        ("state 2", np.allclose(conj.object2.state, np.r_[values["r2"], values["v2"]], rtol=0,
                                atol=1e-9)),
        ("covariance 1", np.allclose(conj.object1.covariance * 1e6, COV1, rtol=1e-9, atol=0)),
        ("covariance 2", np.allclose(conj.object2.covariance * 1e6, COV2, rtol=1e-9, atol=0)),
        ("relative state", np.allclose(conj.relative_state, values["relative_state"], rtol=0,
                                       atol=1e-6)),
        ("miss", abs(conj.miss_distance - values["miss"]) < 1e-6),
        ("hbr", abs(conj.hbr - HBR_M * 1e-3) < 1e-15),
        ("maneuverable", conj.object1.maneuverable is True and conj.object2.maneuverable is False),
        ("pc", abs(cwpy.conjunction_pc(conj).pc / values["pc"] - 1.0) < 1e-6),
    ]
    for name, good in ok:
        print(f"  {name:<16} {'ok' if good else 'MISMATCH'}")
    return all(good for _, good in ok)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=pathlib.Path, default=OUT)
    p.add_argument("--xml", type=pathlib.Path, default=OUT_XML, help="the XML copy")
    p.add_argument("--check", action="store_true", help="read it back with cwpy and compare")
    args = p.parse_args(argv)
    text, values = message()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text, encoding="ascii")
    args.xml.parent.mkdir(parents=True, exist_ok=True)
    args.xml.write_text(to_xml(text), encoding="ascii")
    print(f"wrote {args.out} and {args.xml}: miss {values['miss'] * 1e3:.1f} m, relative speed "
          f"{values['speed']:.3f} km/s, 2D Pc {values['pc']:.4e} (HBR {HBR_M:g} m)")
    if args.check and not (check(args.out, values) and check(args.xml, values)):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
