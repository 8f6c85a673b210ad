#!/usr/bin/env bash
# Times dipole-field against GeographicLib's MagneticField tool (Debian geographiclib-tools) on
# the same random points, as whole tools (start-up, parsing, model, formatting, output), with
# hyperfine; prints each median and the median ratio. Both read the IGRF-14 table: dipole-field
# from its compiled-in header, MagneticField from tests/data/geographiclib/.
#
# usage: bench/dipole_field_vs_magneticfield.sh [--runs N] [--markdown] [build-dir] [points]
#        (defaults: 7 timed runs after one warm-up, build/release, 200000 points; needs
#        hyperfine, MagneticField, python3, awk)
#   --markdown  print only a Markdown table on stdout (the progress goes to stderr), for bench/run
#
# Two inputs: "random years" (a new decimal year, 1900.0-2034.9, on every line, as the official
# test files have) and "one year" (2025.0 everywhere, a snapshot). Points: geodetic latitude and
# longitude uniform, height 0-1000 km (MagneticField reads geodetic input only, so dipole-field
# runs with --geodetic). The outputs are checked to agree within 0.1 nT first.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=vs_magneticfield.sh
source "$root/bench/vs_magneticfield.sh"
runs=7
markdown=0
while (($#)); do
  case $1 in
    --runs) runs=${2:?--runs needs a number}; shift 2 ;;
    --markdown) markdown=1; shift ;;
    *) break ;;
  esac
done
vs_magneticfield_check_runs dipole_field_vs_magneticfield.sh "$runs"
build=${1:-$root/build/release}
n=${2:-200000}
tool="$build/apps/dipole-field"
data="$root/tests/data/geographiclib"
vs_magneticfield_setup  # $tmp, $tmp/rows.md; in Markdown mode the progress to stderr

# The same points for both tools, written in each tool's input format.
make_inputs() {  # $1 = fixed year or "random"
  awk -v n="$n" -v year="$1" -v mf="$tmp/mf.txt" -v df="$tmp/df.txt" 'BEGIN {
    srand(20260101)
    for (i = 0; i < n; i++) {
      t = year == "random" ? sprintf("%.1f", 1900 + 134.9 * rand()) : year
      lat = sprintf("%.6f", 90 - 180 * rand()); lon = sprintf("%.6f", -180 + 360 * rand())
      h_dm = int(10000000 * rand())            # height in decimetres: exact in both formats
      printf "%s %s %s %d.%d\n", t, lat, lon, h_dm / 10, h_dm % 10 > mf          # metres
      printf "%s,%.4f,%.6f,%s\n", t, h_dm / 10000, 90 - lat, lon > df            # km
    }
  }'
}

check_agree() {
  head -n 2000 "$tmp/mf.txt" >"$tmp/mf.head"
  head -n 2000 "$tmp/df.txt" >"$tmp/df.head"
  MagneticField -n igrf14 -d "$data" <"$tmp/mf.head" >"$tmp/mf.out"
  "$tool" --geodetic <"$tmp/df.head" 2>/dev/null | tail -n +2 >"$tmp/df.out"
  python3 - "$tmp/mf.out" "$tmp/df.out" "$tmp/worst.txt" <<'EOF'
import sys
worst = 0.0
with open(sys.argv[1]) as mf, open(sys.argv[2]) as df:
    for a, b in zip(mf, df):
        n, e, d = (float(x) for x in a.split()[3:6])   # MagneticField: north, east, down [nT]
        x, y, z = (float(v) for v in b.split(",")[:3])
        worst = max(worst, abs(n - x), abs(e - y), abs(d - z))
print(f"  outputs agree: worst component difference {worst:.3f} nT (MagneticField prints 0.1 nT)")
with open(sys.argv[3], "w") as f:
    f.write(f"{worst:.3f}")
if worst > 0.15:
    sys.exit("  the two tools disagree")
EOF
}

for kind in random 2025.0; do
  make_inputs "$kind"
  echo "== $n points, year: $kind"
  check_agree
  load=$(cut -d' ' -f1 /proc/loadavg)
  hyperfine --style basic --warmup 1 --runs "$runs" --export-json "$tmp/h.json" \
    -n MagneticField "MagneticField -n igrf14 -d '$data' < '$tmp/mf.txt' > /dev/null" \
    -n dipole-field "'$tool' --geodetic < '$tmp/df.txt' > /dev/null 2>&1" >/dev/null \
    2>"$tmp/h.err" || { cat "$tmp/h.err" >&2; exit 1; }
  grep -q outliers "$tmp/h.err" && echo "  (hyperfine saw statistical outliers: a busy machine)"
  python3 - "$tmp/h.json" "$n" "$kind" "$load" "$(cut -d' ' -f1 /proc/loadavg)" \
    "$(cat "$tmp/worst.txt")" "$tmp/rows.md" <<'EOF'
import json, sys
runs = {r["command"]: r for r in json.load(open(sys.argv[1]))["results"]}
n, kind, load0, load1, worst = int(sys.argv[2]), *sys.argv[3:7]
mf, df = runs["MagneticField"]["median"], runs["dipole-field"]["median"]
if not (mf > 0 and df > 0):
    # hyperfine subtracts the shell's start-up time: a run shorter than its noise reads 0 s.
    sys.exit(f"  a median of 0 s (MagneticField {mf}, dipole-field {df}): too few points to "
             f"time on this machine; allowed: more points (here {n})")
print(f"  median MagneticField {mf:.3f} s ({mf / n * 1e6:.2f} us/point), "
      f"dipole-field {df:.3f} s ({df / n * 1e6:.2f} us/point): ratio {mf / df:.1f}")
years = "a new year on every line (1900.0-2034.9)" if kind == "random" else f"one year ({kind})"
with open(sys.argv[7], "a") as f:
    f.write(f"| {years} | {df * 1e3:.1f} ms ({df / n * 1e6:.2f} us/point) | {mf * 1e3:.1f} ms "
            f"({mf / n * 1e6:.2f} us/point) | {mf / df:.1f}x | {worst} nT | {load0} / {load1} |\n")
EOF
done

if ((markdown)); then
  exec 1>&3
  echo "$n geodetic points (latitude and longitude uniform, height 0-1000 km), whole processes"
  echo "reading a file, writing to /dev/null; hyperfine, $runs runs after one warm-up, medians."
  echo
  echo "| years | \`dipole-field --geodetic\` | \`MagneticField -n igrf14\` | speed-up | worst difference (first 2000 points) | load average at start / end |"
  echo "|---|---:|---:|---:|---:|---:|"
  cat "$tmp/rows.md"
fi
