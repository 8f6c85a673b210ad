#!/usr/bin/env bash
# dipole-csv against numpy, as whole processes, in one interleaved run: the report's 54 000 rows
# to a file with --threads 1 and --threads 2, and numpy's vectorised closed form plus np.savetxt
# (bench/numpy_baseline.py, '%.17g'). Prints a Markdown table of medians and ratios.
#
# Usage: bench/csv_vs_numpy.sh [--runs N] [DIPOLE_CSV]   (default: build/release/apps/dipole-csv)
# Needs a python3 with numpy (Debian: python3-numpy; DIPOLE_NUMPY_PYTHON names another).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=21
if [[ ${1:-} == --runs ]]; then runs=${2:?--runs needs a number}; shift 2; fi
app=${1:-$root/build/release/apps/dipole-csv}
[[ -x $app ]] || { echo "csv_vs_numpy.sh: no dipole-csv at $app (build it first)" >&2; exit 1; }
py=${DIPOLE_NUMPY_PYTHON:-}
if [[ -z $py ]]; then
  for c in /usr/bin/python3 python3; do
    if "$c" -c 'import numpy' 2>/dev/null; then py=$c; break; fi
  done
fi
[[ -n $py ]] || { echo "csv_vs_numpy.sh: no python3 with numpy (apt-get install python3-numpy)" >&2; exit 1; }

work=$(mktemp -d "${TMPDIR:-/tmp}/dipole-csv-vs-numpy.XXXXXX")
trap 'rm -rf "$work"' EXIT
# The same table: numpy's values within rounding of dipole-csv's (or the script stops).
"$app" -o "$work/ref.csv"
"$py" "$root/bench/numpy_baseline.py" "$work/np.csv" --check "$work/ref.csv" >&2
: >"$work/np.log"

"$py" "$root/bench/interleave.py" --runs "$runs" --warmup 2 --json "$work/r.json" \
  --label "dipole-csv --threads 1 -o FILE" --label "dipole-csv --threads 2 -o FILE" \
  --label "python3 numpy_baseline.py FILE" \
  "$app --threads 1 -o $work/t1.csv" "$app --threads 2 -o $work/t2.csv" \
  "$py $root/bench/numpy_baseline.py $work/np.csv --log $work/np.log" >&2
cmp "$work/t1.csv" "$work/t2.csv" || { echo "csv_vs_numpy.sh: thread counts differ" >&2; exit 1; }

"$py" - "$work/r.json" "$work/np.log" "$runs" <<'PY'
import json, statistics, sys
r = json.load(open(sys.argv[1]))
log = [tuple(map(float, x.split())) for x in open(sys.argv[2]) if x.strip()]
t1, t2, npw = (x["wall_median_s"] for x in r["results"])
c1, c2, npc = (x["cpu_median_s"] for x in r["results"])
timed = log[-int(sys.argv[3]):]  # the timed rounds, not the warm-up
npi = statistics.median(x[0] for x in timed)
npi_cpu = statistics.median(x[1] for x in timed)
ms = lambda s: f"{s * 1e3:.1f} ms"
print(f"Load average {r['load_start'][0]:.2f} at the start, {r['load_end'][0]:.2f} at the end; "
      f"{sys.argv[3]} interleaved rounds, medians.")
print()
print("| figure | value | baseline | ratio |")
print("|---|---:|---|---:|")
print(f"| `dipole-csv --threads 2 -o FILE`, whole process | {ms(t2)} | numpy compute + "
      f"`np.savetxt` inside Python ({ms(npi)}) | {npi / t2:.1f}x |")
print(f"| `dipole-csv --threads 1 -o FILE`, whole process | {ms(t1)} | the same ({ms(npi)}) | "
      f"{npi / t1:.1f}x |")
print(f"| `dipole-csv --threads 2 -o FILE` | {ms(t2)} | the Python process "
      f"(start, import, compute, save: {ms(npw)}) | {npw / t2:.1f}x |")
print(f"| `--threads 2` against `--threads 1` (wall) | {ms(t2)} | {ms(t1)} | {t1 / t2:.2f}x |")
print(f"| CPU time (user + sys), `--threads 2` / `--threads 1` | {ms(c2)} | {ms(c1)} | "
      f"{c2 / c1:.2f} |")
print(f"| CPU time, `dipole-csv --threads 1` whole process | {ms(c1)} | numpy compute + "
      f"`np.savetxt`, CPU ({ms(npi_cpu)}) | {npi_cpu / c1:.1f}x |")
PY
