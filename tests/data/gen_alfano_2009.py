#!/usr/bin/env python3
"""Alfano (2009) test cases 1-12 at TCA, with the published Pc values, as one text table.

  python3 gen_alfano_2009.py CARA_CHECKOUT     writes tests/data/alfano_2009_cases.txt

CARA_CHECKOUT is a work tree (or `git archive` export) of https://github.com/nasa/CARA_Analysis_Tools
at commit a80d01639ad80b55ae4dddd9429fcc0d471e1c26. Needs xlrd (the at-TCA files are Excel 97) and
openpyxl. Read from DistributedMatlab/ProbabilityOfCollision/Pc3D_Hall_Utils/:

- Input_AlfanoTestCases_Pc3D/Case<k> data at TCA.xls: ECI position (m), velocity (m/s) and 6x6
  covariance (m, s) of both objects at TCA, at the cells the CARA reader uses (rows 5, 9, 13-18
  for object 1; 23, 27, 31-36 for object 2; columns A-F);
- Input_AlfanoTestCases_Pc3D/Alfano09_CARA_Supplementary_Data.xlsx: A09_FinalTime_s (the
  encounter segment is +- that from TCA), Alfano's 1e8-sample two-body Monte Carlo A09_PcMC1e8,
  CARA's two-body Monte Carlo CARA_PcMC with its 95 % interval;
- Output_AlfanoTestCases_Pc3D/A09TestCases_01_12_Distributed.csv: HBR (m), CARA_Pc2D (Foster),
  CARA_Pc3D (Hall 2021 3D-Nc).

Every number is printed with repr() so it reads back bit-exactly. One line per case:
  case hbr_m final_time_s a09_pc_mc cara_pc_2d cara_pc_3d cara_pc_mc cara_lo95 cara_hi95
       cara_hits cara_trials  r1(3) v1(3) C1(36, row-major)  r2(3) v2(3) C2(36)
"""

import csv
import sys
from pathlib import Path

import openpyxl
import xlrd

COMMIT = "a80d01639ad80b55ae4dddd9429fcc0d471e1c26"
BASE = Path("DistributedMatlab/ProbabilityOfCollision/Pc3D_Hall_Utils")


def object_at_tca(sheet, first_row):
    """Position, velocity and covariance whose position row is ``first_row`` (1-based)."""
    def row(r, k):
        return [float(sheet.cell_value(r - 1, c)) for c in range(k)]
    r, v = row(first_row, 3), row(first_row + 4, 3)
    cov = [x for i in range(6) for x in row(first_row + 8 + i, 6)]
    return r + v + cov


def main(root):
    root = Path(root)
    sup = openpyxl.load_workbook(root / BASE / "Input_AlfanoTestCases_Pc3D" /
                                 "Alfano09_CARA_Supplementary_Data.xlsx").active
    rows = list(sup.iter_rows(values_only=True))
    head, sup_rows = rows[0], {int(r[0]): dict(zip(rows[0], r)) for r in rows[1:]}
    del head
    with open(root / BASE / "Output_AlfanoTestCases_Pc3D" /
              "A09TestCases_01_12_Distributed.csv", newline="") as f:
        out_rows = {int(r["Case"]): r for r in csv.DictReader(f)}
    lines = [
        "# Alfano (2009) 'Satellite Conjunction Monte Carlo Analysis' (AAS 09-233) test cases 1-12",
        f"# Source: https://github.com/nasa/CARA_Analysis_Tools commit {COMMIT} (NASA Open Source",
        "# Agreement 1.3), " + str(BASE) + "/:",
        "#   Input_AlfanoTestCases_Pc3D/Case<k> data at TCA.xls (states, covariances: ECI, m, s),",
        "#   Input_AlfanoTestCases_Pc3D/Alfano09_CARA_Supplementary_Data.xlsx (final time, MC values),",
        "#   Output_AlfanoTestCases_Pc3D/A09TestCases_01_12_Distributed.csv (HBR, CARA 2D and 3D-Nc Pc).",
        "# Written by tests/data/gen_alfano_2009.py. Columns (one case a line):",
        "# case hbr_m final_time_s a09_pc_mc cara_pc_2d cara_pc_3d cara_pc_mc cara_lo95 cara_hi95",
        "#   cara_hits cara_trials r1_m(3) v1_m_s(3) C1(36 row-major, m s) r2_m(3) v2_m_s(3) C2(36)",
    ]
    for k in range(1, 13):
        book = xlrd.open_workbook(str(root / BASE / "Input_AlfanoTestCases_Pc3D" /
                                      f"Case{k} data at TCA.xls"))
        sheet = book.sheet_by_index(0)
        s, o = sup_rows[k], out_rows[k]
        values = [k, float(o["HBR"]), float(s["A09_FinalTime_s"]), float(s["A09_PcMC1e8"]),
                  float(o["CARA_Pc2D"]), float(o["CARA_Pc3D"]), float(s["CARA_PcMC"]),
                  float(s["CARA_PcMCLo95"]), float(s["CARA_PcMCHi95"]), int(s["CARA_MCHits"]),
                  int(s["CARA_MCTrials"])]
        values += object_at_tca(sheet, 5) + object_at_tca(sheet, 23)
        lines.append(" ".join(repr(v) for v in values))
    out = Path(__file__).with_name("alfano_2009_cases.txt")
    out.write_text("\n".join(lines) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1])
