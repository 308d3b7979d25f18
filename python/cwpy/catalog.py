"""The dissertation's vehicle catalog and evasive-maneuver scenarios, as printed.

Source: the UNESP 2018 dissertation (seed 000), Tables 5-13 and section 6.3. Masses in kg, mass
flows in kg/s (positive: the dissertation's mdot < 0 sign convention is flipped), exhaust speeds
in km/s, times in s, distances in km, thrust in N. ``PRINTED_*`` tables are the document's output,
kept verbatim for comparison; they are not used as truth (see ``cwpy.dissertation``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Tuple

#: chi = dry mass / propellant mass for every vehicle (sec. 6.2): M0 = m_prop (chi + 1) = 1.2 M_V.
CHI = 5.0


@dataclass(frozen=True)
class Vehicle:
    """A vehicle of Tables 5/6: ``dry_mass`` is the printed "Massa" (M_V)."""

    name: str
    dry_mass: float  # kg

    @property
    def propellant(self) -> float:
        """Propellant mass m_prop = M_V / chi (kg)."""
        return self.dry_mass / CHI

    @property
    def m0(self) -> float:
        """Initial total mass M0 = M_V + m_prop = M_V (1 + 1/chi) (kg), Tables 5/6."""
        return self.dry_mass + self.propellant


VEHICLES: Tuple[Vehicle, ...] = (
    Vehicle("Marte 1M", 650.0),
    Vehicle("Sputnik 22", 893.5),
    Vehicle("Mariner 3", 260.8),
    Vehicle("Zond 3", 960.0),
    Vehicle("Mariner 6", 411.8),
    Vehicle("Voyager 1", 721.9),
    Vehicle("SOHO", 1850.0),
    Vehicle("MAVEN", 809.0),
    Vehicle("SCD-1", 115.0),
    Vehicle("CBERS 2B", 1540.0),
)


@dataclass(frozen=True)
class Scenario:
    """An evasive-maneuver scenario of section 6.3 (thrust on over [0, t_c], result r(t_c))."""

    name: str
    altitude: float  # km
    r0: float  # km, initial relative distance
    theta_deg: float  # dissertation (109), CW1960 frame
    phi_deg: float
    tc: float  # s
    ve: float  # km/s, exhaust speed; components ve/sqrt(3) along each CW1960 axis
    mdot: Dict[str, float]  # kg/s per vehicle


_MDOT_220 = {  # Tables 7 and 8
    "Marte 1M": 0.029, "Sputnik 22": 0.04, "Mariner 3": 0.012, "Zond 3": 0.043,
    "Mariner 6": 0.019, "Voyager 1": 0.032, "SOHO": 0.092, "MAVEN": 0.036, "SCD-1": 0.0051,
    "CBERS 2B": 0.078,
}
_MDOT_700 = {  # Table 9
    "Marte 1M": 0.027, "Sputnik 22": 0.036, "Mariner 3": 0.011, "Zond 3": 0.04,
    "Mariner 6": 0.017, "Voyager 1": 0.029, "SOHO": 0.084, "MAVEN": 0.033, "SCD-1": 0.0048,
    "CBERS 2B": 0.071,
}

#: Named presets: the 220-km study (Tables 8, 10, 12; Figs 19-24) and the 700-km study with the
#: three initial distances of Table 4 (Tables 9, 11, 13; Figs 25-33).
SCENARIOS: Dict[str, Scenario] = {
    "leo220": Scenario("leo220", 220.0, 3.0, 27.0, 84.0, 2667.0, 0.5, _MDOT_220),
    "leo220-ve1.7": Scenario("leo220-ve1.7", 220.0, 3.0, 27.0, 84.0, 2667.0, 1.7, _MDOT_220),
    "leo700-r100": Scenario("leo700-r100", 700.0, 100.0, 50.0, 80.0, 2980.0, 0.5, _MDOT_700),
    "leo700-r300": Scenario("leo700-r300", 700.0, 300.0, 300.0, 96.0, 2980.0, 0.5, _MDOT_700),
    "leo700-r500": Scenario("leo700-r500", 700.0, 500.0, 108.0, 86.0, 2980.0, 0.5, _MDOT_700),
}

# --- the printed tables, verbatim (per vehicle, in VEHICLES order) -----------------------------
#: Table 5 (220 km) and 6 (700 km): M0 (kg) and -M0/t_c (kg/s).
PRINTED_M0 = (780, 1072.2, 312.96, 1152, 494.16, 866.28, 2220, 970.8, 138, 1848)
PRINTED_M0_OVER_TC_220 = (-0.29246344, -0.40202475, -0.11734533, -0.43194601, -0.18528684,
                          -0.3248144, -0.83239595, -0.3640045, -0.05174353, -0.69291339)
PRINTED_M0_OVER_TC_700 = (-0.261744966, -0.359798658, -0.105020134, -0.386577181, -0.165825503,
                          -0.29033557, -0.744966443, -0.325771812, -0.046308725, -0.620134228)
#: Tables 7 (ve = 1.7, 220 km), 8 (ve = 0.5, 220 km), 9 (ve = 0.5, 700 km): (dv_x, v_xf, M(t_c)).
PRINTED_TABLE7 = ((0.10, 7.87, 702.66), (0.10, 7.87, 965.52), (0.10, 7.87, 280.96),
                  (0.10, 7.87, 1037.32), (0.10, 7.88, 443.49), (0.10, 7.87, 780.94),
                  (0.11, 7.88, 1974), (0.10, 7.87, 874.79), (0.10, 7.87, 124.39),
                  (0.11, 7.88, 1639))
PRINTED_TABLE8 = ((0.03, 7.80, 702.66), (0.03, 7.80, 965.52), (0.03, 7.80, 280.96),
                  (0.03, 7.80, 1037.32), (0.03, 7.80, 443.49), (0.02, 7.79, 780.94),
                  (0.03, 7.80, 1974.64), (0.03, 7.80, 874.79), (0.03, 7.80, 124.39),
                  (0.03, 7.80, 1639.97))
PRINTED_TABLE9 = ((0.03, 7.53, 699.54), (0.03, 7.53, 964.92), (0.03, 7.53, 280.18),
                  (0.03, 7.53, 1032.8), (0.03, 7.53, 443.5), (0.03, 7.53, 779.86),
                  (0.03, 7.53, 1969.68), (0.03, 7.53, 872.46), (0.03, 7.53, 123.7),
                  (0.035, 7.535, 1636.42))
#: Table 10 (220 km) and 11 (700 km, r0 = 300): y_max (km, the radial coordinate).
PRINTED_YMAX_220 = (1.37168, 1.36848, 1.35451, 1.3687, 2.82997, 1.3567, 4.82812, 1.35519,
                    1.35451, 1.40947)
PRINTED_YMAX_700_R300 = (43.4477, 26.80092, 37.27296, 43.40379, 41.9156, 26.13494, -50.84875,
                         34.67084, 43.13995, -6.85459)
#: Table 12 (220 km) and 13 (700 km): r(t_c) (km) and thrust T (N).
PRINTED_TABLE12 = ((33.91, 14.5), (34.33, 20), (66.31, 6), (34.46, 21.5), (73.55, 9.5),
                   (33.84, 16), (105.92, 46), (33.72, 18), (33.78, 2.55), (59.44, 39))
PRINTED_TABLE13 = ((84.38, 13.5), (38.86, 18), (138.61, 5.5), (94.49, 20), (66.98, 8.5),
                   (38.56, 14.5), (73.61, 42), (46.18, 16.5), (100.49, 2.4), (56.38, 35.5))
#: Table 3 (220 km) and 4 (700 km), homogeneous y_max (km) per scenario.
PRINTED_YMAX_HOMOGENEOUS = {"leo220": 1.35451, "leo700-r100": 75.44065,
                            "leo700-r300": 44.50896, "leo700-r500": 474.36989}


def vehicle(name: str) -> Vehicle:
    """The catalog entry called ``name`` (ValueError if unknown)."""
    for v in VEHICLES:
        if v.name == name:
            return v
    raise ValueError(f"name: unknown vehicle '{name}' (known: {', '.join(v.name for v in VEHICLES)})")


def scenario(name: str) -> Scenario:
    """The preset called ``name`` (ValueError if unknown)."""
    try:
        return SCENARIOS[name]
    except KeyError:
        raise ValueError(f"name: unknown scenario '{name}' (known: {', '.join(SCENARIOS)})") from None
