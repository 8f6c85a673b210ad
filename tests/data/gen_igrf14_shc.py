#!/usr/bin/env python3
"""Writes tests/data/igrf14.shc: IGRF-14 in IAGA's SHC format, from data/igrf14coeffs.txt.

The SHC layout (as IAGA publishes IGRF's SHC files): '#' comments, the header
`N_min N_max N_times spline_order N_step`, the line of times, then `n m` rows with one value
per time (m < 0: h_n^|m|). The times are the table's epochs 1900 ... 2025 and, as IAGA's files
carry it, the predicted 2030 = 2025 + 5 x SV, computed here in decimal arithmetic (exact: the
table's numbers are decimals with at most two places). Every other value is the table's own
text. Independent of the C++ readers: plain text in, plain text out.

Usage: tests/data/gen_igrf14_shc.py [data/igrf14coeffs.txt] > tests/data/igrf14.shc
"""
import sys
from decimal import Decimal
from pathlib import Path

root = Path(__file__).resolve().parents[2]
src = Path(sys.argv[1]) if len(sys.argv) > 1 else root / "data" / "igrf14coeffs.txt"
lines = src.read_text().splitlines()
head = next(l for l in lines if l.startswith("g/h")).split()
epochs = head[3:-1]
assert head[-1] == "2025-30" and epochs[0] == "1900.0" and epochs[-1] == "2025.0"
rows = []
for l in lines:
    f = l.split()
    if not f or f[0] not in ("g", "h"):
        continue
    kind, n, m, values = f[0], int(f[1]), int(f[2]), f[3:]
    assert len(values) == len(epochs) + 1
    last, sv = Decimal(values[-2]), Decimal(values[-1])
    predicted = last + 5 * sv
    rows.append((n, m if kind == "g" else -m, values[:-1] + [str(predicted)]))
times = epochs + ["2030.0"]
out = [
    "# 14th Generation International Geomagnetic Reference Field, in IAGA's SHC format",
    "# rendered by tests/data/gen_igrf14_shc.py from data/igrf14coeffs.txt (IAGA V-MOD,",
    "# doi:10.5281/zenodo.14012302); 2030.0 = 2025.0 + 5 x SV. Units nT.",
    f"  1 {max(r[0] for r in rows)} {len(times)} 2 1",
    "      " + " ".join(times),
]
for n, m, values in rows:
    out.append(f"{n:3d} {m:3d} " + " ".join(values))
sys.stdout.write("\n".join(out) + "\n")
