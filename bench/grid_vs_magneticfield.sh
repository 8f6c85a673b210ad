#!/usr/bin/env bash
# Times a global grid of WMMHR2025 at degree 133 through dipole-field --model-file against
# GeographicLib's MagneticField tool (Debian geographiclib-tools) on the same points, as whole
# processes (start-up and the model file's read, parsing, model, formatting, output), with
# hyperfine; prints each median and the median ratio. dipole-field reads data/WMMHR2025.COF,
# MagneticField its conversion of the same file (tests/data/geographiclib/wmmhr2025.wmm).
#
# usage: bench/grid_vs_magneticfield.sh [--runs N] [--step DEG] [--markdown] [build-dir]
#        (defaults: 2 timed runs after one warm-up, a 0.25-degree grid (1440 x 721 points),
#        build/release; needs hyperfine, MagneticField, python3, awk)
#   --markdown  print only a Markdown table on stdout (the progress goes to stderr), for bench/run
#
# The grid: geodetic latitude 90 to -90 and longitude 0 to 360 - STEP, STEP apart, height 0
# (the surface), at 2026.5, in row order (one latitude's longitudes on consecutive lines, as a
# grid is written: dipole-field runs each row through its circle-of-latitude synthesis). Two
# jobs: the field, and the field with its rate (dipole-field --sv, MagneticField -r). The
# outputs are checked to agree within MagneticField's printed 0.1 nT (and 0.1 nT/yr) first, on
# every point of the first and last rows and on 2000 points spread over the grid.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=vs_magneticfield.sh
source "$root/bench/vs_magneticfield.sh"
runs=2
step=0.25
markdown=0
while (($#)); do
  case $1 in
    --runs) runs=${2:?--runs needs a number}; shift 2 ;;
    --step) step=${2:?--step needs a number of degrees}; shift 2 ;;
    --markdown) markdown=1; shift ;;
    *) break ;;
  esac
done
vs_magneticfield_check_runs grid_vs_magneticfield.sh "$runs"
if ! [[ $step =~ ^(0\.[0-9]+|[1-9][0-9]*(\.[0-9]+)?)$ ]]; then
  echo "grid_vs_magneticfield.sh: --step must be a positive number of degrees, not '$step'" >&2
  exit 2
fi
build=${1:-$root/build/release}
tool="$build/apps/dipole-field"
cof="$root/data/WMMHR2025.COF"
data="$root/tests/data/geographiclib"
vs_magneticfield_setup  # $tmp, $tmp/rows.md; in Markdown mode the progress to stderr

# The grid in each tool's input format (the same decimal text for both).
awk -v step="$step" -v mf="$tmp/mf.txt" -v df="$tmp/df.txt" 'BEGIN {
  nlat = int(180 / step + 0.5) + 1; nlon = int(360 / step + 0.5)
  for (i = 0; i < nlat; i++) {
    lat = 90 - i * step
    for (j = 0; j < nlon; j++) {
      lon = j * step
      printf "%.10g %.10g 0\n", lat, lon > mf
      printf "2026.5,0,%.10g,%.10g\n", 90 - lat, lon > df
    }
  }
  print nlat * nlon > "/dev/stderr"
}' 2>"$tmp/n.txt"
n=$(cat "$tmp/n.txt")
nlon=$(awk -v step="$step" 'BEGIN { print int(360 / step + 0.5) }')
echo "== a $step-degree grid: $n points ($nlon a row)"

check_agree() {  # $1: dipole-field's extra flag ("" or --sv), $2: MagneticField's ("" or -r)
  { head -n "$nlon" "$tmp/df.txt"; awk -v k=$((n / 2000 + 1)) 'NR % k == 0' "$tmp/df.txt";
    tail -n "$nlon" "$tmp/df.txt"; } >"$tmp/df.head"
  { head -n "$nlon" "$tmp/mf.txt"; awk -v k=$((n / 2000 + 1)) 'NR % k == 0' "$tmp/mf.txt";
    tail -n "$nlon" "$tmp/mf.txt"; } >"$tmp/mf.head"
  # shellcheck disable=SC2086  # the flags are one word or none
  MagneticField -n wmmhr2025 -d "$data" -t 2026.5 $2 <"$tmp/mf.head" >"$tmp/mf.out"
  # shellcheck disable=SC2086
  "$tool" --model-file "$cof" --geodetic $1 <"$tmp/df.head" 2>/dev/null | tail -n +2 >"$tmp/df.out"
  python3 - "$tmp/mf.out" "$tmp/df.out" "$tmp/worst.txt" "$2" <<'EOF'
import sys
rate = sys.argv[4] == "-r"
mf = open(sys.argv[1]).read().split("\n")
df = [l for l in open(sys.argv[2]).read().split("\n") if l]
step = 2 if rate else 1   # MagneticField -r prints the rates on a second line
worst = 0.0
for k, line in enumerate(df):
    b = [float(v) for v in line.split(",")]
    a = [float(v) for v in mf[step * k].split()]          # D I H X Y Z F
    worst = max(worst, *(abs(a[3 + i] - b[i]) for i in range(3)))
    if rate:
        r = [float(v) for v in mf[step * k + 1].split()]  # their rates
        worst = max(worst, *(abs(r[3 + i] - b[4 + i]) for i in range(3)))
if len(df) * step > len([l for l in mf if l]):
    sys.exit("  MagneticField printed fewer lines than dipole-field")
print(f"  outputs agree on {len(df)} points: worst component difference {worst:.3f} "
      "(MagneticField prints 0.1 nT)")
with open(sys.argv[3], "w") as f:
    f.write(f"{worst:.3f}")
if worst > 0.05 + 1e-6:   # half MagneticField's printed unit, and our rounding
    sys.exit("  the two tools disagree")
EOF
}

for job in field rate; do
  if [[ $job == rate ]]; then dflag=--sv mflag=-r; else dflag= mflag=; fi
  echo "== $job"
  check_agree "$dflag" "$mflag"
  load=$(cut -d' ' -f1 /proc/loadavg)
  hyperfine --style basic --warmup 1 --runs "$runs" --export-json "$tmp/h.json" \
    -n MagneticField "MagneticField -n wmmhr2025 -d '$data' -t 2026.5 $mflag < '$tmp/mf.txt' > /dev/null" \
    -n dipole-field "'$tool' --model-file '$cof' --geodetic $dflag < '$tmp/df.txt' > /dev/null 2>&1" \
    >/dev/null 2>"$tmp/h.err" || { cat "$tmp/h.err" >&2; exit 1; }
  python3 - "$tmp/h.json" "$n" "$job" "$load" "$(cut -d' ' -f1 /proc/loadavg)" \
    "$(cat "$tmp/worst.txt")" "$tmp/rows.md" <<'EOF'
import json, sys
runs = {r["command"]: r for r in json.load(open(sys.argv[1]))["results"]}
n, job, load0, load1, worst = int(sys.argv[2]), *sys.argv[3:7]
mf, df = runs["MagneticField"]["median"], runs["dipole-field"]["median"]
if not (mf > 0 and df > 0):
    sys.exit(f"  a median of 0 s (MagneticField {mf}, dipole-field {df}): too few points")
mfu, dfu = runs["MagneticField"]["user"], runs["dipole-field"]["user"]  # means over the runs
print(f"  median MagneticField {mf:.2f} s ({mf / n * 1e6:.2f} us/point), "
      f"dipole-field {df:.3f} s ({df / n * 1e6:.3f} us/point): ratio {mf / df:.1f}")
what = "field" if job == "field" else "field and rate (`--sv`, `-r`)"
with open(sys.argv[7], "a") as f:
    f.write(f"| {what} | {df:.2f} s ({df / n * 1e6:.2f} us/point; user {dfu:.2f} s) | "
            f"{mf:.1f} s ({mf / n * 1e6:.1f} us/point; user {mfu:.1f} s) | {mf / df:.0f}x | "
            f"{worst} | {load0} / {load1} |\n")
EOF
done

if ((markdown)); then
  exec 1>&3
  echo "A $step-degree global grid of WMMHR2025 (degree 133) at the surface: $n geodetic points,"
  echo "2026.5, whole processes reading a file and writing to /dev/null; hyperfine, $runs runs"
  echo "after one warm-up, medians (wall; user CPU beside it)."
  echo
  echo "| job | \`dipole-field --model-file WMMHR2025.COF --geodetic\` | \`MagneticField -n wmmhr2025\` | speed-up | worst difference (nT, nT/yr; rows 1 and last, 2000 points) | load average at start / end |"
  echo "|---|---:|---:|---:|---:|---:|"
  cat "$tmp/rows.md"
fi
