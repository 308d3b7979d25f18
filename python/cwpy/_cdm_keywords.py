"""The keywords of CCSDS 508.0-B-1 (CDM 1.0) for :mod:`cwpy.cdm`: for each block, keyword ->
(type, unit), with type str, float, int, epoch or a tuple of allowed values, and the unit the
standard prescribes (None: unitless)."""

from __future__ import annotations

from typing import Any, Dict, Tuple

_HEADER = {
    "CCSDS_CDM_VERS": ("str", None), "CREATION_DATE": ("epoch", None),
    "ORIGINATOR": ("str", None), "MESSAGE_FOR": ("str", None), "MESSAGE_ID": ("str", None),
}
_HEADER_REQUIRED = ("CCSDS_CDM_VERS", "CREATION_DATE", "ORIGINATOR", "MESSAGE_ID")

_RELATIVE = {
    "TCA": ("epoch", None), "MISS_DISTANCE": ("float", "m"), "RELATIVE_SPEED": ("float", "m/s"),
    "RELATIVE_POSITION_R": ("float", "m"), "RELATIVE_POSITION_T": ("float", "m"),
    "RELATIVE_POSITION_N": ("float", "m"), "RELATIVE_VELOCITY_R": ("float", "m/s"),
    "RELATIVE_VELOCITY_T": ("float", "m/s"), "RELATIVE_VELOCITY_N": ("float", "m/s"),
    "START_SCREEN_PERIOD": ("epoch", None), "STOP_SCREEN_PERIOD": ("epoch", None),
    "SCREEN_VOLUME_FRAME": (("RTN", "TVN"), None),
    "SCREEN_VOLUME_SHAPE": (("ELLIPSOID", "BOX"), None),
    "SCREEN_VOLUME_X": ("float", "m"), "SCREEN_VOLUME_Y": ("float", "m"),
    "SCREEN_VOLUME_Z": ("float", "m"), "SCREEN_ENTRY_TIME": ("epoch", None),
    "SCREEN_EXIT_TIME": ("epoch", None), "COLLISION_PROBABILITY": ("float", None),
    "COLLISION_PROBABILITY_METHOD": ("str", None),
}
_RELATIVE_REQUIRED = ("TCA", "MISS_DISTANCE")
_RELATIVE_STATE = ("RELATIVE_POSITION_R", "RELATIVE_POSITION_T", "RELATIVE_POSITION_N",
                   "RELATIVE_VELOCITY_R", "RELATIVE_VELOCITY_T", "RELATIVE_VELOCITY_N")

_YES_NO = ("YES", "NO")
_METADATA = {
    "OBJECT": (("OBJECT1", "OBJECT2"), None), "OBJECT_DESIGNATOR": ("str", None),
    "CATALOG_NAME": ("str", None), "OBJECT_NAME": ("str", None),
    "INTERNATIONAL_DESIGNATOR": ("str", None),
    "OBJECT_TYPE": (("PAYLOAD", "ROCKET BODY", "DEBRIS", "UNKNOWN", "OTHER"), None),
    "OPERATOR_CONTACT_POSITION": ("str", None), "OPERATOR_ORGANIZATION": ("str", None),
    "OPERATOR_PHONE": ("str", None), "OPERATOR_EMAIL": ("str", None),
    "EPHEMERIS_NAME": ("str", None), "COVARIANCE_METHOD": (("CALCULATED", "DEFAULT"), None),
    "MANEUVERABLE": (("YES", "NO", "N/A"), None), "ORBIT_CENTER": ("str", None),
    "REF_FRAME": (("EME2000", "GCRF", "ITRF"), None), "GRAVITY_MODEL": ("str", None),
    "ATMOSPHERIC_MODEL": ("str", None), "N_BODY_PERTURBATIONS": ("str", None),
    "SOLAR_RAD_PRESSURE": (_YES_NO, None), "EARTH_TIDES": (_YES_NO, None),
    "INTRACK_THRUST": (_YES_NO, None),
}
_METADATA_REQUIRED = ("OBJECT", "OBJECT_DESIGNATOR", "CATALOG_NAME", "OBJECT_NAME",
                      "INTERNATIONAL_DESIGNATOR", "EPHEMERIS_NAME", "COVARIANCE_METHOD",
                      "MANEUVERABLE", "REF_FRAME")
_OD = {
    "TIME_LASTOB_START": ("epoch", None), "TIME_LASTOB_END": ("epoch", None),
    "RECOMMENDED_OD_SPAN": ("float", "d"), "ACTUAL_OD_SPAN": ("float", "d"),
    "OBS_AVAILABLE": ("int", None), "OBS_USED": ("int", None),
    "TRACKS_AVAILABLE": ("int", None), "TRACKS_USED": ("int", None),
    "RESIDUALS_ACCEPTED": ("float", "%"), "WEIGHTED_RMS": ("float", None),
}
_ADDITIONAL = {
    "AREA_PC": ("float", "m**2"), "AREA_DRG": ("float", "m**2"), "AREA_SRP": ("float", "m**2"),
    "MASS": ("float", "kg"), "CD_AREA_OVER_MASS": ("float", "m**2/kg"),
    "CR_AREA_OVER_MASS": ("float", "m**2/kg"), "THRUST_ACCELERATION": ("float", "m/s**2"),
    "SEDR": ("float", "W/kg"),
}
_STATE = {k: ("float", "km") for k in ("X", "Y", "Z")}
_STATE.update({k: ("float", "km/s") for k in ("X_DOT", "Y_DOT", "Z_DOT")})
_STATE_ORDER = ("X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT")

# The covariance: rows R, T, N, RDOT, TDOT, NDOT (mandatory lower triangle), then the optional
# DRG, SRP, THR rows. Units follow from the row and column quantities.
_COV_AXES = ("R", "T", "N", "RDOT", "TDOT", "NDOT", "DRG", "SRP", "THR")
_AXIS_UNIT = {"R": "m", "T": "m", "N": "m", "RDOT": "m/s", "TDOT": "m/s", "NDOT": "m/s",
              "DRG": "m**2/kg", "SRP": "m**2/kg", "THR": "m/s**2"}
_COV_UNITS = {
    ("m", "m"): "m**2", ("m/s", "m"): "m**2/s", ("m/s", "m/s"): "m**2/s**2",
    ("m**2/kg", "m"): "m**3/kg", ("m**2/kg", "m/s"): "m**3/(kg*s)",
    ("m**2/kg", "m**2/kg"): "m**4/kg**2", ("m/s**2", "m"): "m**2/s**2",
    ("m/s**2", "m/s"): "m**2/s**3", ("m/s**2", "m**2/kg"): "m**3/(kg*s**2)",
    ("m/s**2", "m/s**2"): "m**2/s**4",
}


def _cov_name(i: int, j: int) -> str:
    return "C" + _COV_AXES[i] + "_" + _COV_AXES[j]


def _cov_keywords() -> Dict[str, Tuple[str, str]]:
    out = {}
    for i, row in enumerate(_COV_AXES):
        for j in range(i + 1):
            unit = _COV_UNITS[(_AXIS_UNIT[row], _AXIS_UNIT[_COV_AXES[j]])]
            out[_cov_name(i, j)] = ("float", unit)
    return out


_COVARIANCE = _cov_keywords()
#: The 21 mandatory covariance keywords, row by row (lower triangle of the 6x6 RTN matrix).
CDM_COVARIANCE_KEYWORDS = tuple(_cov_name(i, j) for i in range(6) for j in range(i + 1))

_OBJECT_BLOCKS: Tuple[Tuple[str, Dict[str, Any]], ...] = (
    ("metadata", _METADATA), ("OD parameters", _OD), ("additional parameters", _ADDITIONAL),
    ("state vector", _STATE), ("covariance", _COVARIANCE))
_BLOCK_OF = {k: name for name, table in _OBJECT_BLOCKS for k in table}

# XML element names of the blocks (CCSDS 505.0-B NDM/XML, CDM schema).
_XML_OBJECT_BLOCKS = {"odParameters": "OD parameters", "additionalParameters":
                      "additional parameters", "stateVector": "state vector",
                      "covarianceMatrix": "covariance"}
