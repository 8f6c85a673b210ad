#!/usr/bin/env python3
"""Writes leap-seconds_fictitious_2027.list beside this script: an IETF/NIST leap-seconds.list
with every real TAI - UTC step (1972-2017, as in leap-seconds_2016.list plus the 2017-01-01 step
of IERS Bulletin C 52) and a FICTITIOUS leap second at the end of 2027-06-30 (TAI - UTC = 38 s
from 2027-07-01), last update 2026-12-24, expiry 2028-06-28, and its #h line computed here with
Python's hashlib (SHA-1 of the #$ and #@ values and each data line's two numbers, whitespace and
comments removed, as the NIST file's own note defines it). For tests of a table with a leap
second the built-in one does not have. Run: python3 tests/data/gen_leap_seconds_list.py
"""
import datetime
import hashlib
import os

STEPS = [(1972, 1, 10), (1972, 7, 11), (1973, 1, 12), (1974, 1, 13), (1975, 1, 14),
         (1976, 1, 15), (1977, 1, 16), (1978, 1, 17), (1979, 1, 18), (1980, 1, 19),
         (1981, 7, 20), (1982, 7, 21), (1983, 7, 22), (1985, 7, 23), (1988, 1, 24),
         (1990, 1, 25), (1991, 1, 26), (1992, 7, 27), (1993, 7, 28), (1994, 7, 29),
         (1996, 1, 30), (1997, 7, 31), (1999, 1, 32), (2006, 1, 33), (2009, 1, 34),
         (2012, 7, 35), (2015, 7, 36), (2017, 1, 37), (2027, 7, 38)]


def ntp(y, m, d):
    return (datetime.date(y, m, d) - datetime.date(1900, 1, 1)).days * 86400


def main():
    update, expiry = ntp(2026, 12, 24), ntp(2028, 6, 28)
    lines = ["%d\t%d\t# 1 %s %d" % (ntp(y, m, 1), dat, datetime.date(y, m, 1).strftime("%b"), y)
             for y, m, dat in STEPS]
    hashed = "%d%d" % (update, expiry) + "".join(
        "%d%d" % (ntp(y, m, 1), dat) for y, m, dat in STEPS)
    h = hashlib.sha1(hashed.encode()).hexdigest()
    words = " ".join(h[k:k + 8] for k in range(0, 40, 8))
    text = ("#\tA FICTITIOUS leap-second table for tests (tests/data/gen_leap_seconds_list.py):\n"
            "#\tthe real steps, then an invented leap second at the end of 2027-06-30.\n"
            "#\n#$\t %d\n#\n#\tFile expires on:  28 June 2028\n#\n#@\t%d\n#\n" % (update, expiry)
            + "\n".join(lines) + "\n#\n#h\t" + words + "\n")
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                           "leap-seconds_fictitious_2027.list"), "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
