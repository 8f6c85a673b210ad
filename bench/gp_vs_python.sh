#!/usr/bin/env bash
# dipole-track --gp against python-sgp4's OMM reader on a catalogue of CelesTrak's size, as whole
# processes in one interleaved run: a made-up catalogue of 12 000 sets (bench/make_gp_catalogue.py)
# as CelesTrak's JSON and as OMM XML; dipole-track reads the file, selects one set by --norad and
# writes its state at the epoch (--states-only, one sample); python-sgp4 (bench/gp_python.py)
# does json.load + sgp4.omm.initialize for that record, or for every record, or
# sgp4.omm.parse_xml + initialize for every record. The states are checked to agree first.
# Prints a Markdown table of medians (wall and CPU of each process, and the time inside Python
# after its imports).
#
# Usage: bench/gp_vs_python.sh [--runs N] [--count N] [BUILD_DIR]   (default build/release)
# Needs Debian's python3-sgp4 (/usr/bin/python3, or DIPOLE_SGP4_PYTHON names another).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=11
count=12000
while (($#)); do
  case $1 in
    --runs) runs=${2:?--runs needs a number}; shift ;;
    --count) count=${2:?--count needs a number}; shift ;;
    *) break ;;
  esac
  shift
done
build=${1:-$root/build/release}
app=$build/apps/dipole-track
[[ -x $app ]] || { echo "gp_vs_python.sh: no dipole-track at $app (build it first)" >&2; exit 1; }
py=${DIPOLE_SGP4_PYTHON:-/usr/bin/python3}
"$py" -c 'import sgp4.omm' 2>/dev/null ||
  { echo "gp_vs_python.sh: $py has no sgp4.omm (apt-get install python3-sgp4)" >&2; exit 1; }

work=$(mktemp -d "${TMPDIR:-/tmp}/dipole-gp-vs-python.XXXXXX")
trap 'rm -rf "$work"' EXIT
read -r norad epoch < <("$py" "$root/bench/make_gp_catalogue.py" --count "$count" \
  "$work/cat.json" "$work/cat.xml")
sample=(--norad "$norad" --states-only --start "${epoch}Z" --stop "${epoch}Z")

# The same state from both (or the script stops): python-sgp4 within 1e-9 km and 1e-12 km/s.
"$app" --gp "$work/cat.json" "${sample[@]}" -o "$work/json.csv"
"$app" --gp "$work/cat.xml" "${sample[@]}" -o "$work/xml.csv"
cmp "$work/json.csv" "$work/xml.csv" || { echo "gp_vs_python.sh: JSON and XML differ" >&2; exit 1; }
"$py" "$root/bench/gp_python.py" json-one "$work/cat.json" "$norad" >"$work/py.csv"
"$py" - "$work/json.csv" "$work/py.csv" <<'PY'
import sys
ours = [float(x) for x in open(sys.argv[1]).read().split("\n")[1].split(",")[2:]]
theirs = [float(x) for x in open(sys.argv[2]).read().split(",")]
worst_r = max(abs(a - b) for a, b in zip(ours[:3], theirs[:3]))
worst_v = max(abs(a - b) for a, b in zip(ours[3:], theirs[3:]))
if worst_r > 1e-9 or worst_v > 1e-12:
    sys.exit(f"gp_vs_python.sh: states differ by {worst_r} km, {worst_v} km/s")
PY

for m in one all xml; do : >"$work/$m.log"; done
"$py" "$root/bench/interleave.py" --runs "$runs" --warmup 1 --json "$work/r.json" \
  --label "dipole-track --gp cat.json --norad N --states-only (one sample)" \
  --label "dipole-track --gp cat.xml --norad N --states-only (one sample)" \
  --label "python-sgp4: json.load + omm.initialize of the one record" \
  --label "python-sgp4: json.load + omm.initialize of every record" \
  --label "python-sgp4: omm.parse_xml + omm.initialize of every record" \
  "$app --gp $work/cat.json ${sample[*]} -o $work/a.csv" \
  "$app --gp $work/cat.xml ${sample[*]} -o $work/b.csv" \
  "$py $root/bench/gp_python.py json-one $work/cat.json $norad --log $work/one.log" \
  "$py $root/bench/gp_python.py json-all $work/cat.json $norad --log $work/all.log" \
  "$py $root/bench/gp_python.py xml-all $work/cat.xml $norad --log $work/xml.log" >&2

"$py" - "$work" "$runs" "$count" "$(stat -c %s "$work/cat.json")" \
  "$(stat -c %s "$work/cat.xml")" <<'PY'
import json, statistics, sys
work, runs, count, json_size, xml_size = sys.argv[1], int(sys.argv[2]), *sys.argv[3:]
r = json.load(open(f"{work}/r.json"))
inside = {}
for m in ("one", "all", "xml"):
    timed = [tuple(map(float, x.split())) for x in open(f"{work}/{m}.log") if x.strip()][-runs:]
    inside[m] = (statistics.median(x[0] for x in timed), statistics.median(x[1] for x in timed))
ms = lambda s: f"{s * 1e3:.0f} ms"
res = r["results"]
print(f"{count} sets; JSON {int(json_size) / 1e6:.1f} MB, XML {int(xml_size) / 1e6:.1f} MB. Load "
      f"average {r['load_start'][0]:.2f} at the start, {r['load_end'][0]:.2f} at the end; "
      f"{runs} interleaved rounds, medians.")
print()
print("| command | wall | CPU | inside Python (wall, CPU) | CPU against dipole-track's JSON |")
print("|---|---:|---:|---:|---:|")
base = res[0]["cpu_median_s"]
for k, x in enumerate(res):
    py = ["", "", "one", "all", "xml"][k]
    extra = f"{ms(inside[py][0])}, {ms(inside[py][1])}" if py else ""
    print(f"| {x['label']} | {ms(x['wall_median_s'])} | {ms(x['cpu_median_s'])} | {extra} | "
          f"{x['cpu_median_s'] / base:.1f}x |")
PY
