#!/usr/bin/env python3
"""Writes eopc04_14_2016_2017.txt beside this script: a file in the layout of the IERS
EOP 14 C04 series (eopc04_14_IAU2000.62-now, Paris Observatory), for the reader's tests, from the
VALUES of eopc04_2016_2017.txt (EOP 20 C04: the days 2016-12-01 to 2017-01-31, across the
2016-12-31 leap second). The values are EOP 20 C04's, not 14 C04's: only the layout is 14 C04's.
The layout is the FORMAT line the 14 C04 files carry in their header,
FORMAT(3(I4),I7,2(F11.6),2(F12.7),2(F11.6),2(F11.6),2(F11.7),2(F12.6)): year, month, day, MJD,
x, y ["], UT1-UTC, LOD [s], dX, dY ["], and the errors of x, y, UT1-UTC, LOD, dX, dY; the header
lines are those of the published file's old text form (no '#'). Every value of the 20 C04 file
has no more decimals than the 14 C04 field (x, y, dX, dY: 6; UT1-UTC, LOD: 7), so the numbers
are the same text. Run: python3 tests/data/gen_eopc04_14.py
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))

HEADER = [
    "               EARTH ORIENTATION PARAMETER (EOP) PRODUCT CENTER CENTER (PARIS OBSERVATORY)",
    "                      INTERNATIONAL EARTH ROTATION AND REFERENCE SYSTEMS SERVICE",
    "                                    EOP (IERS) 14 C04 TIME SERIES",
    "               FOR TESTS: the layout of eopc04_14_IAU2000.62-now, the values of eopc04.1962-now",
    "                          (tests/data/gen_eopc04_14.py)",
    "",
    "             FORMAT(3(I4),I7,2(F11.6),2(F12.7),2(F11.6),2(F11.6),2(F11.7),2(F12.6))",
    "",
    "      Date      MJD      x          y        UT1-UTC       LOD         dX        dY"
    "        x Err     y Err   UT1-UTC Err  LOD Err     dX Err       dY Err",
    "                         \"          \"           s           s          \"         \""
    "           \"          \"          s         s            \"           \"",
    "     (0h UTC)",
    "",
]


def main():
    out = list(HEADER)
    with open(os.path.join(HERE, "eopc04_2016_2017.txt")) as f:
        for line in f:
            if line.startswith("#"):
                continue
            v = line.split()
            mjd = int(float(v[4]))
            if not 57723 <= mjd <= 57784:  # 2016-12-01 .. 2017-01-31
                continue
            x, y, ut1, dx, dy, lod = (float(v[k]) for k in (5, 6, 7, 8, 9, 12))
            xe, ye, ue, dxe, dye, le = (float(v[k]) for k in (13, 14, 15, 16, 17, 20))
            out.append("%4d%4d%4d%7d%11.6f%11.6f%12.7f%12.7f%11.6f%11.6f%11.6f%11.6f%11.7f%11.7f"
                       "%12.6f%12.6f" % (int(v[0]), int(v[1]), int(v[2]), mjd, x, y, ut1, lod,
                                         dx, dy, xe, ye, ue, le, dxe, dye))
    with open(os.path.join(HERE, "eopc04_14_2016_2017.txt"), "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
