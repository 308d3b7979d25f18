"""cwpy.read_cdm on public CDMs (tests/data/cdm/README.md names their sources and licences).

Every expected value below was read by hand from the message file and typed here in the file's
own units; the test converts them (m -> km, m/s -> km/s, m**2 -> km**2, ...) itself. The
malformed messages each get the ValueError that names their fault.
"""

import datetime as dt
import pathlib

import numpy as np
import pytest

import cwpy
from cwpy.conjunction import relative_state_rtn

DATA = pathlib.Path(__file__).resolve().parents[1] / "data" / "cdm"
OREKIT, CARA = DATA / "orekit", DATA / "cara"
CARA_TERRA = CARA / "000025994_conj_000026132_20220224_100307_20220221_225515.cdm"
UTC = dt.timezone.utc


def lower_triangle(rows):
    """The symmetric 6x6 from the CDM's row-by-row lower triangle (CR_R, CT_R, CT_T, ...)."""
    c = np.zeros((6, 6))
    k = 0
    for i in range(6):
        for j in range(i + 1):
            c[i, j] = c[j, i] = rows[k]
            k += 1
    return c


# CCSDS 508.0-B-1 example (Orekit CDMExample1.txt / .xml), covariances in m**2, m**2/s, m**2/s**2.
EXAMPLE_COV1 = lower_triangle([
    4.142E+01, -8.579E+00, 2.533E+03, -2.313E+01, 1.336E+01, 7.098E+01,
    2.520E-03, -5.476E+00, 8.626E-04, 5.744E-03,
    -1.006E-02, 4.041E-03, -1.359E-03, -1.502E-05, 1.049E-05,
    1.053E-03, -3.412E-03, 1.213E-02, -3.004E-06, -1.091E-06, 5.529E-05])
EXAMPLE_COV2 = lower_triangle([
    1.337E+03, -4.806E+04, 2.492E+06, -3.298E+01, -7.5888E+02, 7.105E+01,
    2.591E-03, -4.152E-02, -1.784E-06, 6.886E-05,
    -1.016E-02, -1.506E-04, 1.637E-03, -2.987E-06, 1.059E-05,
    4.400E-03, 8.482E-03, 8.633E-05, -1.903E-06, -4.594E-06, 5.178E-05])
EXAMPLE_STATE1 = [2570.097065, 2244.654904, 6281.497978, 4.418769571, 4.833547743, -3.526774282]
EXAMPLE_STATE2 = [2569.540800, 2245.093614, 6281.599946, -2.888612500, -6.007247516, 3.328770172]


def assert_example_objects(c, intl1):
    o1, o2 = c.object1, c.object2
    assert (o1.name, o1.designator, o1.catalog_name, o1.international_designator) == (
        "SATELLITE A", "12345", "SATCAT", intl1)
    assert (o1.ephemeris_name, o1.covariance_method, o1.maneuverable, o1.frame) == (
        "EPHEMERIS SATELLITE A", "CALCULATED", True, "EME2000")
    assert (o2.name, o2.designator, o2.international_designator, o2.ephemeris_name) == (
        "FENGYUN 1C DEB", "30337", "1999-025AA", "NONE")
    assert (o2.covariance_method, o2.maneuverable, o2.frame) == ("CALCULATED", False, "EME2000")
    np.testing.assert_array_equal(o1.state, EXAMPLE_STATE1)
    np.testing.assert_array_equal(o2.state, EXAMPLE_STATE2)
    np.testing.assert_allclose(o1.covariance, EXAMPLE_COV1 * 1e-6, rtol=1e-15, atol=0)
    np.testing.assert_allclose(o2.covariance, EXAMPLE_COV2 * 1e-6, rtol=1e-15, atol=0)


def test_standard_example_kvn_every_field():
    # The standard's example has a covariance that no distribution can have (see below):
    # it is read as printed only on request.
    c = cwpy.read_cdm(OREKIT / "CDMExample1.txt", check_covariance=False)
    assert c.message_id == "201113719185" and c.originator == "JSPOC"
    assert c.keywords["CCSDS_CDM_VERS"] == "1.0"
    assert c.creation_date == dt.datetime(2010, 3, 12, 22, 31, 12, tzinfo=UTC)
    assert c.tca == dt.datetime(2010, 3, 13, 22, 37, 52, 618000, tzinfo=UTC)
    assert c.miss_distance == pytest.approx(715e-3, rel=1e-15)
    assert c.hbr is None and c.collision_probability is None
    assert c.collision_probability_method is None
    # CDM 1.0 makes the relative state optional; this message has none: derived, and said so.
    assert set(c.derived) == {"relative_state", "relative_speed"}
    np.testing.assert_allclose(c.relative_state, relative_state_rtn(c.object1, c.object2))
    assert_example_objects(c, "1997\u2212030E")  # the file's designator has a Unicode minus


def test_standard_example_covariance_is_rejected_by_default():
    # OBJECT1: CRDOT_T / sqrt(CT_T * CRDOT_RDOT) = -5.476 / sqrt(2533 * 5.744e-3) = -1.44.
    assert -5.476 / np.sqrt(2533 * 5.744e-3) < -1.0
    with pytest.raises(ValueError, match="OBJECT1 covariance: not positive semi-definite"):
        cwpy.read_cdm(OREKIT / "CDMExample1.txt")


def test_standard_example_xml_every_field():
    c = cwpy.read_cdm(OREKIT / "CDMExample1.xml", check_covariance=False)
    assert c.message_id == "20111371985" and c.keywords["MESSAGE_FOR"] == "SATELLITE A"
    assert c.tca == dt.datetime(2010, 3, 13, 22, 37, 52, 618000, tzinfo=UTC)
    assert c.miss_distance == pytest.approx(0.715, rel=1e-15)
    assert c.relative_speed == pytest.approx(14.762, rel=1e-15)
    np.testing.assert_allclose(c.relative_state, np.array(
        [27.4, -70.2, 711.8, -7.2, -14692.0, -1437.2]) * 1e-3, rtol=1e-15)
    assert c.derived == ()
    assert c.collision_probability == 4.835e-05
    assert c.collision_probability_method == "FOSTER-1992"
    assert c.keywords["START_SCREEN_PERIOD"] == dt.datetime(2010, 3, 12, 18, 29, 32, 212000, UTC)
    assert c.keywords["SCREEN_VOLUME_SHAPE"] == "ELLIPSOID" and c.keywords["SCREEN_VOLUME_X"] == 200
    assert_example_objects(c, "1997-030E")
    o1, o2 = c.object1, c.object2
    assert (o1.object_type, o2.object_type) == ("PAYLOAD", "DEBRIS")
    assert o1.keywords["OPERATOR_ORGANIZATION"] == "EUMETSAT"
    assert o1.keywords["GRAVITY_MODEL"] == "EGM-96: 36D 36O"
    assert o1.keywords["TIME_LASTOB_START"] == dt.datetime(2010, 3, 12, 2, 14, 12, 746000, UTC)
    assert (o1.keywords["RECOMMENDED_OD_SPAN"], o1.keywords["OBS_USED"]) == (7.88, 59)
    assert (o1.keywords["AREA_PC"], o1.keywords["MASS"], o1.keywords["SEDR"]) == (5.2, 2516, 4.5457e-05)
    assert (o2.keywords["AREA_PC"], o2.keywords["CR_AREA_OVER_MASS"]) == (0.9, 0.075204)


def test_kvn_and_xml_of_the_same_message_agree():
    kvn = cwpy.read_cdm(OREKIT / "CDMExample2.txt", check_covariance=False)
    xml = cwpy.read_cdm((OREKIT / "CDMExample1.xml").read_text(), check_covariance=False)
    for name in ("tca", "miss_distance", "relative_speed", "collision_probability"):
        assert getattr(kvn, name) == getattr(xml, name), name
    np.testing.assert_array_equal(kvn.relative_state, xml.relative_state)
    for a, b in ((kvn.object1, xml.object1), (kvn.object2, xml.object2)):
        np.testing.assert_array_equal(a.state, b.state)
        np.testing.assert_array_equal(a.covariance, b.covariance)


def test_optional_covariance_rows_are_kept_in_their_units():
    o1 = cwpy.read_cdm(OREKIT / "CDMExample2.txt", check_covariance=False).object1
    assert o1.keywords["CDRG_R"] == -1.862 and o1.keywords["CDRG_DRG"] == 3.483e-06
    assert o1.keywords["CSRP_SRP"] == 1.593e-02


def test_cara_message_every_field():
    c = cwpy.read_cdm(CARA_TERRA)
    assert (c.originator, c.keywords["MESSAGE_FOR"]) == ("CARA", "TERRA")
    assert c.message_id == "000025994_conj_000026132_20220224_100307_20220221_225515"
    assert c.creation_date == dt.datetime(2022, 2, 21, 22, 55, 15, tzinfo=UTC)
    assert c.tca == dt.datetime(2022, 2, 24, 10, 3, 7, 749000, tzinfo=UTC)
    assert c.miss_distance == pytest.approx(25e-3, rel=1e-15)
    assert c.relative_speed == pytest.approx(4.489, rel=1e-15)
    np.testing.assert_allclose(c.relative_state, np.array(
        [24.4, -2.5, -1.4, -69.7, -1306.8, 4294.3]) * 1e-3, rtol=1e-15)
    assert c.collision_probability == 1.213e-03 and c.collision_probability_method == "FOSTER-1992"
    assert c.hbr == pytest.approx(15e-3, rel=1e-15)  # COMMENT HBR = 15 [m]
    o1, o2 = c.object1, c.object2
    assert (o1.name, o1.designator, o1.international_designator) == ("TERRA", "000025994", "1999-068A")
    assert (o2.name, o2.designator, o2.international_designator) == ("CZ-4 DEB", "000026132", "1999-057U")
    assert o1.maneuverable is None and o2.maneuverable is None  # MANEUVERABLE = N/A
    assert o1.frame == o2.frame == "EME2000" and o1.covariance_method == "CALCULATED"
    assert o1.keywords["ATMOSPHERIC_MODEL"] == "JBH09" and o1.keywords["RESIDUALS_ACCEPTED"] == 98.4
    np.testing.assert_array_equal(o1.state, [
        -1.077572980813942422e+03, -2.896468958017089221e+02, -7.000345608597121100e+03,
        -4.709108856611668337e+00, 5.801621114886313713e+00, 4.850970668075643699e-01])
    np.testing.assert_array_equal(o2.state, [
        -1.077576144675559590e+03, -2.896507088529563703e+02, -7.000369636176681524e+03,
        -6.023397081281629539e-01, 7.501223438588191073e+00, -1.467580887560357705e-01])
    np.testing.assert_allclose(o1.covariance, 1e-6 * lower_triangle([
        2.949810804923603058e+01, -2.349893914394691024e+02, 3.722927204092875763e+04,
        4.458554132977785578e+00, 3.259926101287607292e+00, 3.087337909745845987e+00,
        2.479525966042193941e-01, -3.934276587903850952e+01, -3.300040946885815160e-03,
        4.158405502189073399e-02,
        -3.050192053279918852e-02, 1.388105491202757114e-01, -4.724890863897084764e-03,
        -1.462056427520999982e-04, 3.185138348749999890e-05,
        5.142825946943999733e-04, -3.164804668399726767e-02, 1.618668482622255067e-03,
        3.257900741399999758e-05, -4.648116373999999804e-07, 9.406440966599999181e-06]),
        rtol=1e-15, atol=0)
    np.testing.assert_allclose(o2.covariance[:3, :3], 1e-6 * lower_triangle([
        3.475351987554263928e+02, -1.993985821731559918e+04, 1.450503849423979875e+06,
        3.244157189388932050e+00, 1.537179343096950106e+02, 3.044403278816833236e+01,
        0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0])[:3, :3], rtol=1e-15, atol=0)
    assert o2.covariance[5, 5] == pytest.approx(6.738441462340000285e-05 * 1e-6, rel=1e-15)


def test_message_relative_state_is_the_inertial_difference_in_object1_rtn():
    # The producer's RELATIVE_POSITION/VELOCITY against ours from the two state vectors: equal
    # to the printed 0.1 m and 0.1 m/s on CARA's real messages (the rotating-frame derivative
    # would differ by w x rho: 1.4 m/s on the HST case, 7 m/s on the 7 km one).
    for path in sorted(CARA.glob("0*_conj_*.cdm")):
        c = cwpy.read_cdm(path)
        ours = relative_state_rtn(c.object1, c.object2)
        np.testing.assert_allclose(ours, c.relative_state, rtol=0, atol=0.5e-4, err_msg=path.name)


def test_day_of_year_epoch_and_unitless_hbr():
    c = cwpy.read_cdm(CARA / "OmitronTestCase_Test07_NonPDCovariance.cdm", check_covariance=False)
    assert c.tca == dt.datetime(2017, 2, 2, 23, 14, 54, 330000, tzinfo=UTC)  # 2017-033T23:14:54.330
    assert c.hbr == pytest.approx(52.8e-3, rel=1e-15)  # COMMENT HBR = 52.8 (CARA: metres)


# --- malformed messages -----------------------------------------------------------------------

@pytest.mark.parametrize("path, match", [
    (OREKIT / "CDM-missing-TCA.txt", r"relative metadata/data: mandatory keyword TCA is missing"),
    (OREKIT / "CDM-wrong-key-word.txt", r"line 6: unknown keyword 'WRONG_KEYWORD'"),
    (OREKIT / "CDM-covariance-wrong-entry-format.txt",
     r"line 65: CRDOT_T: '-4.152E-02 this-is-not-a-number' is not a number"),
    (OREKIT / "CDM-missing-object2-state-vector.txt",
     r"OBJECT2 state vector: mandatory keyword X is missing"),
    (OREKIT / "CDM-missing-object1-covariance-block.xml",
     r"OBJECT1: covariance block \(CR_R ... CNDOT_NDOT\) is missing"),
    (CARA / "AlfanoTestCase01.cdm",
     r"line 11: RELATIVE_VELOCITY_R: unit \[m\] disagrees with the standard's \[m/s\]"),
    (CARA / "OmitronTestCase_Test07_NonPDCovariance.cdm",
     r"OBJECT2 covariance: not positive semi-definite"),
])
def test_public_malformed_messages(path, match):
    with pytest.raises(ValueError, match=match):
        cwpy.read_cdm(path, check_covariance=path.name.startswith("Omitron"))


def _edit(old, new, count=1):
    text = CARA_TERRA.read_text()
    assert text.count(old) >= count, old
    return text.replace(old, new, count)


@pytest.mark.parametrize("text, match", [
    (_edit("CCSDS_CDM_VERS                              = 1.0",
           "CCSDS_CDM_VERS                              = 2.0"), r"version '2.0' is not read"),
    (_edit("TCA                                         = 2022-02-24T10:03:07.749",
           "TCA                                         = 2022-02-30T10:03:07.749"),
     r"TCA: '2022-02-30T10:03:07.749' is not a valid date"),
    (_edit("MISS_DISTANCE                               = 25 [m]",
           "MISS_DISTANCE                               = 25 [km]"),
     r"MISS_DISTANCE: unit \[km\] disagrees with the standard's \[m\]"),
    (_edit("X                                           = -1.077572980813942422e+03 [km]",
           "X                                           = -1.077572980813942422e+06 [m]"),
     r"X: unit \[m\] disagrees with the standard's \[km\]"),
    (_edit("CN_N                                        = 3.087337909745845987e+00 [m**2]",
           "CN_N                                        = NaN [m**2]"), r"CN_N: 'NaN' is not a number"),
    (_edit("CR_R                                        = 2.949810804923603058e+01 [m**2]",
           "CR_R                                        = -2.949810804923603058e+01 [m**2]"),
     r"line 60: OBJECT1 covariance: CR_R = -2.949810804923603058e\+01 is a negative variance"),
    (_edit("COLLISION_PROBABILITY                       = 1.213e-03",
           "COLLISION_PROBABILITY                       = 1.213e+03"), r"COLLISION_PROBABILITY: .* not in \[0, 1\]"),
    (_edit("MANEUVERABLE                                = N/A", "MANEUVERABLE                                = MAYBE"),
     r"MANEUVERABLE: 'MAYBE' is not one of YES, NO, N/A"),
    (_edit("REF_FRAME                                   = EME2000", "REF_FRAME                                   = TOD"),
     r"REF_FRAME: 'TOD' is not one of EME2000, GCRF, ITRF"),
    (_edit("OBJECT                                      = OBJECT2", "OBJECT                                      = OBJECT1"),
     r"OBJECT: expected OBJECT2, got OBJECT1"),
    (_edit("RELATIVE_POSITION_T                         = -2.5 [m]\n", ""),
     r"relative state vector: RELATIVE_POSITION_T is missing"),
    (_edit("ORIGINATOR                                  = CARA\n", ""),
     r"header: mandatory keyword ORIGINATOR is missing"),
    (_edit("OBJECT_NAME                                 = TERRA\n", ""),
     r"OBJECT1 metadata: mandatory keyword OBJECT_NAME is missing"),
    (_edit("MISS_DISTANCE                               = 25 [m]",
           "MISS_DISTANCE                               = 25 [m]\nMISS_DISTANCE = 26 [m]"),
     r"keyword MISS_DISTANCE repeated in the relative metadata/data"),
    (_edit("COMMENT HBR = 15 [m]", "COMMENT HBR = 15 [ft]"), r"COMMENT HBR: unit \[ft\] is not m or km"),
    (_edit("COMMENT SCREENING_OPTION = Covariance", "COMMENT HBR = 20 [m]"),
     r"COMMENT HBR: the message gives different values"),
    (_edit("OBJECT_DESIGNATOR                           = 000025994",
           "OBJECT_DESIGNATOR                           = 000025994\nMESSAGE_FOR = TERRA"),
     r"header keyword MESSAGE_FOR after the header"),
    (_edit("COLLISION_PROBABILITY_METHOD                = FOSTER-1992",
           "COLLISION_PROBABILITY_METHOD                = FOSTER-1992\nthis line is not kvn"),
     r"not a 'KEYWORD = value \[unit\]' line"),
    (CARA_TERRA.read_text().split("OBJECT                                      = OBJECT2")[0],
     r"expected the OBJECT1 and OBJECT2 segments, found 1"),
    ("", r"mandatory keyword CCSDS_CDM_VERS is missing"),
    (_edit("MISS_DISTANCE                               = 25 [m]",
           "MISS_DISTANCE                               = \u0662\u0665 [m]"),
     r"MISS_DISTANCE: '\u0662\u0665' is not a number"),  # Arabic-Indic digits: not CCSDS
])
def test_malformed_kvn(text, match):
    with pytest.raises(ValueError, match=match):
        cwpy.read_cdm(text + "\n")


def _edit_xml(old, new):
    text = (OREKIT / "CDMExample1.xml").read_text()
    assert old in text, old
    return text.replace(old, new, 1)


@pytest.mark.parametrize("text, match", [
    (_edit_xml("<TCA>2010-03-13T22:37:52.618</TCA>", ""), r"mandatory keyword TCA is missing"),
    (_edit_xml("<OBS_USED>59</OBS_USED>", "<OBS_USED>59</OBS_USED><COLOUR>red</COLOUR>"),
     r"unknown element 'COLOUR' in the OD parameters"),
    (_edit_xml('<MISS_DISTANCE units="m">715</MISS_DISTANCE>',
               '<MISS_DISTANCE units="km">715</MISS_DISTANCE>'),
     r"<relativeMetadataData/MISS_DISTANCE>: MISS_DISTANCE: unit \[km\] disagrees"),
    (_edit_xml('<CT_T units="m**2">2.533E+03</CT_T>', '<CT_T units="m**2">2.533E+03x</CT_T>'),
     r"CT_T: '2.533E\+03x' is not a number"),
    (_edit_xml('id="CCSDS_CDM_VERS" version="1.0"', 'id="CCSDS_CDM_VERS" version="2.0"'), r"version '2.0' is not read"),
    (_edit_xml("</cdm>", ""), r"XML: not well-formed"),
])
def test_malformed_xml(text, match):
    with pytest.raises(ValueError, match=match):
        cwpy.read_cdm(text, check_covariance=False)


def test_missing_file_and_wrong_type():
    with pytest.raises(ValueError, match="no such file"):
        cwpy.read_cdm(str(DATA / "absent.cdm"))
    with pytest.raises(TypeError, match="path_or_text"):
        cwpy.read_cdm(42)


# --- never a crash: random edits of valid messages give a Conjunction or a ValueError ----------

hypothesis = pytest.importorskip("hypothesis")
st = hypothesis.strategies

_KVN_LINES = CARA_TERRA.read_text().splitlines()
_XML_TEXT = (OREKIT / "CDMExample1.xml").read_text()


@hypothesis.settings(max_examples=150, deadline=None)
@hypothesis.given(st.lists(st.tuples(st.sampled_from(["drop", "dup", "swap", "char"]),
                                     st.integers(0, len(_KVN_LINES) - 1),
                                     st.integers(0, 80), st.characters()), min_size=1, max_size=4))
def test_edited_kvn_never_crashes(edits):
    lines = list(_KVN_LINES)
    for op, i, j, ch in edits:
        i %= len(lines)
        if op == "drop":
            del lines[i]
        elif op == "dup":
            lines.insert(i, lines[i])
        elif op == "swap":
            k = (i + j) % len(lines)
            lines[i], lines[k] = lines[k], lines[i]
        else:
            line = lines[i]
            j %= max(len(line), 1)
            lines[i] = line[:j] + ch + line[j + 1:]
        if not lines:
            lines = [""]
    try:
        c = cwpy.read_cdm("\n".join(lines) + "\n")
    except ValueError:
        return
    assert c.object1.covariance.shape == (6, 6) and c.tca.tzinfo is not None


@hypothesis.settings(max_examples=100, deadline=None)
@hypothesis.given(st.integers(0, len(_XML_TEXT) - 1), st.integers(0, 40), st.text(max_size=5))
def test_edited_xml_never_crashes(start, length, insert):
    text = _XML_TEXT[:start] + insert + _XML_TEXT[start + length:]
    try:
        cwpy.read_cdm(text, check_covariance=False)
    except ValueError:
        pass
