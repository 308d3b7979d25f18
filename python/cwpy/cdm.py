"""A strict reader of CCSDS conjunction data messages (CDM 1.0, CCSDS 508.0-B-1), KVN and XML.

:func:`read_cdm` returns a :class:`cwpy.conjunction.Conjunction` in the package's units (km, s):
the CDM's m, m/s and m**2 are converted, its km and km/s kept. Every keyword the standard defines
for version 1.0 is recognised and checked (type, unit, allowed values); anything else is an
error, never skipped. Each error is a ``ValueError`` whose message names the keyword or block at
fault and where it is (KVN line, XML element), e.g. ``"CDM OBJECT2 state vector: X is missing"``
or ``"CDM line 7: unknown keyword 'WRONG_KEYWORD'"``.

Why not a PyPI parser: ``ccsds-ndm`` 3.1.1 (the one maintained NDM package) reads both encodings
but accepts an unknown keyword silently and a message without TCA (``tca = None``), and it is
GPL-3.0; the issue asks for errors on both. Hence this reader (stdlib only: ``re``,
``xml.etree``).

Conventions beyond the standard:

* The hard-body radius is not a CDM 1.0 keyword; CARA-style producers write ``COMMENT HBR = 15
  [m]`` (or ``EFFECTIVE_HBR``) in any block. A value without a unit is in metres, as those
  producers write it. Two different HBR comments are an error.
* ``RELATIVE_SPEED`` and the ``RELATIVE_POSITION/VELOCITY`` keywords are optional in CDM 1.0.
  When absent they are computed from the two state vectors (see
  :func:`cwpy.conjunction.relative_state_rtn`) and named in ``Conjunction.derived``.
* A covariance must be positive semi-definite up to the rounding of its printed digits: with D
  the diagonal scaling to unit variances and E the half-units of the last printed digit of each
  entry, the least eigenvalue of D C D must be >= -||D E D||_F (Weyl's bound on the eigenvalue
  change a perturbation of that size can cause).
"""

from __future__ import annotations

import datetime as _dt
import os
import re
import xml.etree.ElementTree as _et
from typing import Any, Callable, Dict, Iterable, List, NoReturn, Optional, Tuple, Union

import numpy as np

from .conjunction import Conjunction, ConjunctionObject, relative_state_rtn
from ._cdm_keywords import (
    CDM_COVARIANCE_KEYWORDS, _BLOCK_OF, _COVARIANCE, _HEADER, _HEADER_REQUIRED, _METADATA,
    _METADATA_REQUIRED, _OBJECT_BLOCKS, _RELATIVE, _RELATIVE_REQUIRED, _RELATIVE_STATE, _STATE,
    _STATE_ORDER, _XML_OBJECT_BLOCKS, _cov_name)

__all__ = ["read_cdm", "CDM_COVARIANCE_KEYWORDS"]

# Numbers as the standard writes them (ASCII digits only).
_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", re.ASCII)
_INTEGER = re.compile(r"[+-]?\d+", re.ASCII)


_HBR_COMMENT = re.compile(r"\s*(?:EFFECTIVE_)?HBR\s*=\s*(\S+)\s*(?:\[([^\]]*)\])?\s*$")


class _Item:
    """One keyword as read: its text, its unit (None when not given) and where it was."""

    __slots__ = ("text", "unit", "where")

    def __init__(self, text: str, unit: Optional[str], where: str):
        self.text, self.unit, self.where = text, unit, where


class _Block(Dict[str, "_Item"]):
    """Keyword -> _Item of one block, with the block's comments; rejects duplicates."""

    def __init__(self, name: str):
        super().__init__()
        self.name = name
        self.comments: List[str] = []

    def put(self, key: str, item: _Item) -> None:
        if key in self:
            raise ValueError(f"CDM {item.where}: keyword {key} repeated in the {self.name} "
                             f"(first at {self[key].where})")
        self[key] = item


def _fail(where: str, what: str) -> NoReturn:
    raise ValueError(f"CDM {where}: {what}")


# --- values ---------------------------------------------------------------------------------

_EPOCH = re.compile(r"(\d{4})-(?:(\d{2})-(\d{2})|(\d{3}))T(\d{2}):(\d{2}):(\d{2})(\.\d+)?Z?",
                    re.ASCII)


def _epoch(key: str, item: _Item) -> _dt.datetime:
    m = _EPOCH.fullmatch(item.text)
    if m is None:
        _fail(item.where, f"{key}: {item.text!r} is not a CCSDS epoch (YYYY-MM-DDThh:mm:ss[.d])")
    year, month, day, doy, hh, mm, ss, frac = m.groups()
    try:
        if doy is not None:
            date = _dt.date(int(year), 1, 1) + _dt.timedelta(days=int(doy) - 1)
            if date.year != int(year) or int(doy) < 1:
                raise ValueError
        else:
            date = _dt.date(int(year), int(month), int(day))
        if int(hh) > 23 or int(mm) > 59 or int(ss) > 60:
            raise ValueError
    except ValueError:
        _fail(item.where, f"{key}: {item.text!r} is not a valid date and time")
    micro = round(float(frac) * 1e6) if frac else 0
    return (_dt.datetime(date.year, date.month, date.day, tzinfo=_dt.timezone.utc)
            + _dt.timedelta(hours=int(hh), minutes=int(mm), seconds=int(ss), microseconds=micro))


def _value(key: str, spec: Tuple[Any, Optional[str]], item: _Item) -> Any:
    kind, unit = spec
    if item.unit is not None:
        if unit is None:
            _fail(item.where, f"{key}: takes no unit, got [{item.unit}]")
        if item.unit.strip().lower() != unit.lower():
            _fail(item.where, f"{key}: unit [{item.unit}] disagrees with the standard's [{unit}]")
    text = item.text
    if kind == "epoch":
        return _epoch(key, item)
    if kind in ("float", "int"):
        if not _NUMBER.fullmatch(text) or (kind == "int" and not _INTEGER.fullmatch(text)):
            _fail(item.where, f"{key}: {text!r} is not {'an integer' if kind == 'int' else 'a number'}")
        return int(text) if kind == "int" else float(text)
    if isinstance(kind, tuple) and text not in kind:
        _fail(item.where, f"{key}: {text!r} is not one of {', '.join(kind)}")
    if not text:
        _fail(item.where, f"{key}: empty value")
    return text


def _values(block: _Block, table: Dict[str, Any]) -> Dict[str, Any]:
    return {k: _value(k, table[k], item) for k, item in block.items()}


# --- KVN ------------------------------------------------------------------------------------

_KVN_LINE = re.compile(r"([A-Z0-9_]+)\s*=\s*(.*?)\s*(?:\[([^\]]*)\])?\s*$")


def _parse_kvn(text: str) -> Tuple[_Block, _Block, List[Dict[str, _Block]]]:
    header, relative = _Block("header"), _Block("relative metadata/data")
    objects: List[Dict[str, _Block]] = []
    section = "header"  # header -> relative -> object
    first = True
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        where = f"line {number}"
        if not line:
            continue
        if line.startswith("COMMENT"):
            comment = line[len("COMMENT"):].strip()
            target = header if section == "header" else relative if section == "relative" \
                else objects[-1]["metadata"]
            target.comments.append(comment)
            continue
        m = _KVN_LINE.fullmatch(line)
        if m is None:
            _fail(where, f"not a 'KEYWORD = value [unit]' line: {line[:60]!r}")
        key, value, unit = m.group(1), m.group(2), m.group(3)
        item = _Item(value, unit, where)
        if first and key != "CCSDS_CDM_VERS":
            _fail(where, f"the message must start with CCSDS_CDM_VERS, not {key}")
        first = False
        if key in _HEADER:
            if section != "header":
                _fail(where, f"header keyword {key} after the header")
            header.put(key, item)
        elif key in _RELATIVE:
            if section == "object":
                _fail(where, f"relative metadata/data keyword {key} inside the "
                             f"{objects[-1]['metadata']['OBJECT'].text} segment")
            section = "relative"
            relative.put(key, item)
        elif key == "OBJECT":
            section = "object"
            objects.append({name: _Block(name) for name, _ in _OBJECT_BLOCKS})
            objects[-1]["metadata"].put(key, item)
        elif key in _BLOCK_OF:
            if section != "object":
                _fail(where, f"object keyword {key} before the first OBJECT line")
            objects[-1][_BLOCK_OF[key]].put(key, item)
        else:
            _fail(where, f"unknown keyword {key!r}")
    return header, relative, objects


# --- XML ------------------------------------------------------------------------------------

def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _xml_leaves(element: _et.Element, block: _Block, table: Dict[str, Any], path: str,
                nested: Optional[Dict[str, Callable[[_et.Element], None]]] = None) -> None:
    """Puts the leaf children of element into block; nested maps child blocks to handlers."""
    for child in element:
        name = _local(child.tag)
        where = f"<{path}/{name}>"
        if nested and name in nested:
            nested[name](child)
            continue
        if name == "COMMENT":
            block.comments.append((child.text or "").strip())
            continue
        if name not in table:
            _fail(where, f"unknown element {name!r} in the {block.name}")
        if len(child):
            _fail(where, f"{name}: element must hold a value, not child elements")
        unit = child.attrib.get("units")
        block.put(name, _Item((child.text or "").strip(), unit, where))


def _parse_xml(text: str) -> Tuple[_Block, _Block, List[Dict[str, _Block]]]:
    try:
        root = _et.fromstring(text)
    except _et.ParseError as e:
        raise ValueError(f"CDM XML: not well-formed ({e})") from None
    if _local(root.tag) != "cdm":
        _fail(f"<{_local(root.tag)}>", "the root element must be <cdm>")
    header, relative = _Block("header"), _Block("relative metadata/data")
    header.put("CCSDS_CDM_VERS", _Item(root.attrib.get("version", ""), None, "<cdm version>"))
    objects: List[Dict[str, _Block]] = []
    seen = set()
    for child in root:
        name = _local(child.tag)
        if name in seen:
            _fail(f"<cdm/{name}>", f"block <{name}> repeated")
        seen.add(name)
        if name == "header":
            _xml_leaves(child, header, _HEADER, "header")
        elif name == "body":
            for part in child:
                pname = _local(part.tag)
                if pname == "relativeMetadataData":
                    _xml_leaves(part, relative, _RELATIVE, "relativeMetadataData", {
                        "relativeStateVector": lambda e: _xml_leaves(
                            e, relative, {k: _RELATIVE[k] for k in _RELATIVE_STATE},
                            "relativeMetadataData/relativeStateVector")})
                elif pname == "segment":
                    objects.append(_xml_segment(part, len(objects) + 1))
                else:
                    _fail(f"<body/{pname}>", f"unknown element {pname!r} in the body")
        else:
            _fail(f"<cdm/{name}>", f"unknown element {name!r}")
    for required in ("header", "body"):
        if required not in seen:
            _fail("<cdm>", f"block <{required}> is missing")
    return header, relative, objects


def _xml_segment(segment: _et.Element, index: int) -> Dict[str, _Block]:
    blocks = {name: _Block(name) for name, _ in _OBJECT_BLOCKS}
    present = set()
    path = f"segment[{index}]"
    for part in segment:
        name = _local(part.tag)
        if name == "metadata":
            present.add("metadata")
            _xml_leaves(part, blocks["metadata"], _METADATA, f"{path}/metadata")
        elif name == "data":
            present.add("data")

            def handler(block_name: str, table: Dict[str, Any],
                        xml_name: str) -> Callable[[_et.Element], None]:
                def run(e: _et.Element) -> None:
                    if block_name in present:
                        _fail(f"<{path}/data/{xml_name}>", f"block <{xml_name}> repeated")
                    present.add(block_name)
                    _xml_leaves(e, blocks[block_name], table, f"{path}/data/{xml_name}")
                return run
            nested = {xml: handler(block, dict(_OBJECT_BLOCKS)[block], xml)
                      for xml, block in _XML_OBJECT_BLOCKS.items()}
            _xml_leaves(part, blocks["metadata"], {}, f"{path}/data", nested)
        else:
            _fail(f"<{path}/{name}>", f"unknown element {name!r} in a segment")
    if "metadata" not in present:
        _fail(f"<{path}>", "block <metadata> is missing")
    return blocks


# --- checks and assembly --------------------------------------------------------------------

def _require(block: _Block, keys: Iterable[str], label: str) -> None:
    for k in keys:
        if k not in block:
            raise ValueError(f"CDM {label}: mandatory keyword {k} is missing")


def _half_unit(text: str) -> float:
    """Half a unit in the last printed digit of a decimal number (the rounding bound)."""
    mantissa, _, exponent = text.lower().partition("e")
    decimals = len(mantissa.split(".", 1)[1]) if "." in mantissa else 0
    return 0.5 * 10.0 ** (int(exponent or 0) - decimals)


def _covariance(block: _Block, label: str) -> Tuple[np.ndarray, Dict[str, Any]]:
    """The 6x6 RTN covariance in km-based units, and the optional rows (standard units)."""
    if not any(k in block for k in CDM_COVARIANCE_KEYWORDS):
        raise ValueError(f"CDM {label}: covariance block (CR_R ... CNDOT_NDOT) is missing")
    _require(block, CDM_COVARIANCE_KEYWORDS, f"{label} covariance")
    values = _values(block, _COVARIANCE)
    cov = np.zeros((6, 6))
    for i in range(6):
        for j in range(i + 1):
            cov[i, j] = cov[j, i] = values[_cov_name(i, j)]
        if cov[i, i] < 0.0:
            _fail(block[_cov_name(i, i)].where,
                  f"{label} covariance: {_cov_name(i, i)} = {block[_cov_name(i, i)].text} is a "
                  "negative variance")
    extra = {k: v for k, v in values.items() if k not in CDM_COVARIANCE_KEYWORDS}
    # m-based to km-based: position rows and columns carry m, velocity m/s.
    return cov * 1e-6, extra


def _check_semidefinite(block: _Block, label: str) -> None:
    """Raises unless the covariance is PSD up to the rounding of its printed digits."""
    cov, err = np.zeros((6, 6)), np.zeros((6, 6))
    for i in range(6):
        for j in range(i + 1):
            key = _cov_name(i, j)
            cov[i, j] = cov[j, i] = float(block[key].text)
            err[i, j] = err[j, i] = _half_unit(block[key].text)
    diag = np.diag(cov)
    scale = 1.0 / np.sqrt(np.where(diag > 0.0, diag, 1.0))
    outer = np.outer(scale, scale)
    bound = float(np.linalg.norm(err * outer))
    least = float(np.linalg.eigvalsh(cov * outer)[0])
    if least < -bound:
        raise ValueError(f"CDM {label} covariance: not positive semi-definite (least eigenvalue "
                         f"of the correlation matrix {least:.3g}, below the -{bound:.1g} its "
                         "printed digits allow)")


def _state(block: _Block, label: str) -> np.ndarray:
    if not any(k in block for k in _STATE_ORDER):
        raise ValueError(f"CDM {label}: state vector block (X ... Z_DOT) is missing")
    _require(block, _STATE_ORDER, f"{label} state vector")
    values = _values(block, _STATE)
    return np.array([values[k] for k in _STATE_ORDER])


def _hbr(blocks: List[_Block]) -> Optional[float]:
    found = set()
    for block in blocks:
        for comment in block.comments:
            m = _HBR_COMMENT.fullmatch(comment)
            if m is None:
                continue
            value, unit = m.group(1), (m.group(2) or "m").strip().lower()
            if not _NUMBER.fullmatch(value) or float(value) <= 0.0:
                raise ValueError(f"CDM {block.name} COMMENT HBR: {value!r} is not a positive "
                                 "number")
            if unit not in ("m", "km"):
                raise ValueError(f"CDM {block.name} COMMENT HBR: unit [{unit}] is not m or km")
            found.add(float(value) * (1e-3 if unit == "m" else 1.0))
    if len(found) > 1:
        raise ValueError(f"CDM COMMENT HBR: the message gives different values {sorted(found)} km")
    return found.pop() if found else None


def _object(blocks: Dict[str, _Block], expected: str) -> ConjunctionObject:
    meta_block = blocks["metadata"]
    label = f"{expected}"
    _require(meta_block, _METADATA_REQUIRED, f"{label} metadata")
    meta = _values(meta_block, _METADATA)
    if meta["OBJECT"] != expected:
        _fail(meta_block["OBJECT"].where, f"OBJECT: expected {expected}, got {meta['OBJECT']}")
    center = meta.get("ORBIT_CENTER", "EARTH")
    if center.upper() != "EARTH":
        _fail(meta_block["ORBIT_CENTER"].where,
              f"ORBIT_CENTER: {center!r} is not supported (the package's orbits are about EARTH)")
    state = _state(blocks["state vector"], label)
    covariance, extra = _covariance(blocks["covariance"], label)
    keywords = {}
    for name, table in _OBJECT_BLOCKS[:3]:
        keywords.update(_values(blocks[name], table))
    keywords.update(extra)
    man = meta["MANEUVERABLE"]
    return ConjunctionObject(
        name=meta["OBJECT_NAME"], designator=meta["OBJECT_DESIGNATOR"], frame=meta["REF_FRAME"],
        state=state, covariance=covariance, covariance_method=meta["COVARIANCE_METHOD"],
        maneuverable=None if man == "N/A" else man == "YES",
        international_designator=meta["INTERNATIONAL_DESIGNATOR"],
        catalog_name=meta["CATALOG_NAME"], object_type=meta.get("OBJECT_TYPE"),
        ephemeris_name=meta["EPHEMERIS_NAME"], keywords=keywords)


def _build(header: _Block, relative: _Block, objects: List[Dict[str, _Block]], source: str,
           check_covariance: bool) -> Conjunction:
    _require(header, ("CCSDS_CDM_VERS",), "header")
    version = header["CCSDS_CDM_VERS"].text
    if version != "1.0":
        _fail(header["CCSDS_CDM_VERS"].where,
              f"CCSDS_CDM_VERS: version {version!r} is not read (only 1.0, CCSDS 508.0-B-1)")
    _require(header, _HEADER_REQUIRED, "header")
    head = _values(header, _HEADER)
    if not relative:
        raise ValueError("CDM: relative metadata/data block is missing")
    _require(relative, _RELATIVE_REQUIRED, "relative metadata/data")
    rel = _values(relative, _RELATIVE)
    if len(objects) != 2:
        raise ValueError(f"CDM: expected the OBJECT1 and OBJECT2 segments, found {len(objects)}")
    obj1, obj2 = _object(objects[0], "OBJECT1"), _object(objects[1], "OBJECT2")
    if check_covariance:
        for blocks, label in zip(objects, ("OBJECT1", "OBJECT2")):
            _check_semidefinite(blocks["covariance"], label)
    pc = rel.get("COLLISION_PROBABILITY")
    if pc is not None and not 0.0 <= pc <= 1.0:
        _fail(relative["COLLISION_PROBABILITY"].where,
              f"COLLISION_PROBABILITY: {pc!r} is not in [0, 1]")
    present = [k for k in _RELATIVE_STATE if k in rel]
    derived = []
    if present and len(present) != 6:
        missing = [k for k in _RELATIVE_STATE if k not in rel]
        raise ValueError(f"CDM relative state vector: {missing[0]} is missing")
    if present:
        relative_state = np.array([rel[k] for k in _RELATIVE_STATE]) * 1e-3
    else:
        relative_state = relative_state_rtn(obj1, obj2)
        derived.append("relative_state")
    if "RELATIVE_SPEED" in rel:
        speed = rel["RELATIVE_SPEED"] * 1e-3
    else:
        speed = float(np.linalg.norm(relative_state_rtn(obj1, obj2)[3:]))
        derived.append("relative_speed")
    keywords = {**head, **rel}
    return Conjunction(
        tca=rel["TCA"], miss_distance=rel["MISS_DISTANCE"] * 1e-3, relative_speed=speed,
        relative_state=relative_state, hbr=_hbr([header, relative] + [o["metadata"] for o in objects]),
        collision_probability=pc, collision_probability_method=rel.get("COLLISION_PROBABILITY_METHOD"),
        object1=obj1, object2=obj2, message_id=head["MESSAGE_ID"],
        originator=head["ORIGINATOR"], creation_date=head["CREATION_DATE"],
        derived=tuple(derived), source=source, keywords=keywords)


def read_cdm(path_or_text: Union[str, "os.PathLike[str]"], *,
             check_covariance: bool = True) -> Conjunction:
    """Reads a CCSDS conjunction data message (CDM 1.0, KVN or XML) into a Conjunction.

    Parameters
    ----------
    path_or_text : str or os.PathLike
        A file path, or the message itself (a string holding a newline, or starting with ``<``).
        The encoding is told from the content: XML starts with ``<``, KVN with
        ``CCSDS_CDM_VERS``.
    check_covariance : bool, keyword-only
        Reject a covariance that is not positive semi-definite (up to its printed digits; see the
        module notes). Default True. False reads it as printed, e.g. the standard's own example
        (CCSDS 508.0-B-1 annex; Orekit's CDMExample1), whose OBJECT1 covariance has a
        CRDOT_T / sqrt(CT_T CRDOT_RDOT) correlation of -1.44.

    Returns
    -------
    Conjunction
        In km, km/s, km^2; ``tca`` a UTC ``datetime``; see :class:`cwpy.conjunction.Conjunction`.

    Raises
    ------
    ValueError
        For any departure from the standard: a missing mandatory keyword or block, an unknown
        keyword, a malformed value, a unit other than the standard's, a covariance that is not
        positive semi-definite. The message names the keyword or block and where it is.
    """
    if isinstance(path_or_text, os.PathLike) or (
            isinstance(path_or_text, str) and "\n" not in path_or_text
            and not path_or_text.lstrip().startswith("<")):
        path = os.fspath(path_or_text)
        if not os.path.isfile(path):
            raise ValueError(f"CDM: no such file {path!r}")
        with open(path, encoding="utf-8-sig") as f:
            text, source = f.read(), path
    elif isinstance(path_or_text, str):
        text, source = path_or_text, "<text>"
    else:
        raise TypeError("path_or_text: expected a path or the message text (str)")
    stripped = text.lstrip("\ufeff \t\r\n")
    if stripped.startswith("<"):
        header, relative, objects = _parse_xml(stripped)
    else:
        header, relative, objects = _parse_kvn(stripped)
    return _build(header, relative, objects, source, check_covariance)
