#!/usr/bin/env bash
# Two builds of the bench preset, "before" and "after" a change, measured in one run so that
# the load of a shared machine drifts over both alike; prints a Markdown report.
#
# - The Google Benchmark programs (bench/dipole_bench*) of both builds, run in turn for --rounds
#   rounds (the order flips every round), each run --benchmark_min_time=0.2
#   --benchmark_repetitions=3. Per benchmark: the median time per item (CPU time) of each build
#   over all its repetitions, the median over the rounds of the round's ratio after/before
#   (each side the median of its repetitions), and that ratio's interquartile range across the
#   rounds. Benchmarks that only one build has are listed apart.
# - Whole processes: dipole-csv, dipole-field and dipole-track command lines, the same
#   arguments for both builds, through bench/interleave.py (all commands in turn, --runs
#   rounds): medians of wall and CPU time, the median and the interquartile range of the
#   per-round ratio after/before. Each command's output of the two builds is compared with cmp
#   first (the table says where they differ; the run goes on).
# Verdict per row: "within noise" when 1 lies inside the ratio's interquartile range across
# the rounds; otherwise "slower" or "faster" (three quarters of the rounds agree), marked
# "< 2 %" when the median ratio is within 2 % of 1 (the size of code-placement effects between
# two builds, which rounds cannot average out: docs/benchmarks/2026-12-24-redesign.md).
#
# Usage: bench/before_after.sh [--quick] [--rounds N] [--runs N] BEFORE_BUILD AFTER_BUILD
#   --quick      one round of short runs (proves the script works; the numbers mean nothing)
#   --rounds N   rounds of the benchmark programs [5]
#   --runs N     interleaved rounds of the whole processes [15] (after one warm-up round)
#   --keep DIR   keep the raw results (Google Benchmark JSON, interleave.py JSON) in DIR
#   BEFORE_BUILD, AFTER_BUILD: build directories of the bench preset, each with apps/dipole-csv,
#   apps/dipole-field, apps/dipole-track and bench/dipole_bench*
# Inputs (a day of 1 Hz states, 100 000 field points) are generated as bench/track_vs_peer.sh
# and bench/dipole_field_vs_magneticfield.sh do; the TLE is tests/data/tle_track_sets.tle.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
rounds=5
runs=15
keep=
gb_args=(--benchmark_min_time=0.2 --benchmark_repetitions=3)
while (($#)); do
  case $1 in
    --quick) rounds=1 runs=1 gb_args=(--benchmark_min_time=0.01 --benchmark_repetitions=1); shift ;;
    --rounds) rounds=${2:?--rounds needs a number}; shift 2 ;;
    --runs) runs=${2:?--runs needs a number}; shift 2 ;;
    --keep) keep=${2:?--keep needs a directory}; shift 2 ;;
    -h | --help) sed -n '2,29p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) break ;;
  esac
done
(($# == 2)) || { echo "before_after.sh: needs BEFORE_BUILD and AFTER_BUILD (see --help)" >&2; exit 2; }
before=$(cd "$1" && pwd)
after=$(cd "$2" && pwd)
for b in "$before" "$after"; do
  for t in dipole-csv dipole-field dipole-track; do
    [[ -x $b/apps/$t ]] || { echo "before_after.sh: no $b/apps/$t (build the bench preset)" >&2; exit 1; }
  done
done
work=$(mktemp -d "${TMPDIR:-/tmp}/dipole-before-after.XXXXXX")
trap 'if [[ -n $keep ]]; then mkdir -p "$keep" && cp "$work"/*.json "$keep"/; fi; rm -rf "$work"' EXIT
load_start=$(cut -d' ' -f1-3 /proc/loadavg)

# ---- Google Benchmark programs, alternately, in rounds.
progs=()
for exe in "$before"/bench/dipole_bench*; do
  name=$(basename "$exe")
  [[ -x $exe && -f $exe ]] || continue
  if [[ -x $after/bench/$name ]]; then progs+=("$name"); fi
done
for ((r = 0; r < rounds; r++)); do
  order=(before after)
  if ((r % 2)); then order=(after before); fi
  for name in "${progs[@]}"; do
    for side in "${order[@]}"; do
      dir=$before
      if [[ $side == after ]]; then dir=$after; fi
      echo "== before_after.sh: round $((r + 1))/$rounds, $side, $name" >&2
      "$dir/bench/$name" "${gb_args[@]}" --benchmark_format=json --benchmark_out_format=json \
        "--benchmark_out=$work/gb.$side.$name.$r.json" >/dev/null
    done
  done
done

# ---- Whole processes. The inputs: a day of GCRF states at 1 Hz (bench/track_vs_peer.sh's
# circular LEO orbit) and 100 000 geodetic points (bench/dipole_field_vs_magneticfield.sh's).
awk -v n=86400 'BEGIN {
  pi = atan2(0, -1); mu = 398600.4418; a = 6878.0
  inc = 51.6 * pi / 180; raan = 30 * pi / 180
  px = cos(raan); py = sin(raan); pz = 0
  qx = -sin(raan) * cos(inc); qy = cos(raan) * cos(inc); qz = sin(inc)
  mm = sqrt(mu / (a * a * a)); v = sqrt(mu / a)
  print "utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s"
  for (k = 0; k < n; k++) {
    u = mm * k; c = cos(u); s = sin(u)
    printf "2025-03-01T%02d:%02d:%02dZ,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
      int(k / 3600), int(k % 3600 / 60), k % 60,
      a * (c * px + s * qx), a * (c * py + s * qy), a * (c * pz + s * qz),
      v * (-s * px + c * qx), v * (-s * py + c * qy), v * (-s * pz + c * qz)
  }
}' >"$work/eph.csv"
for year in random 2025.0; do
  awk -v n=100000 -v year="$year" 'BEGIN {
    srand(20260101)
    for (i = 0; i < n; i++) {
      t = year == "random" ? sprintf("%.1f", 1900 + 134.9 * rand()) : year
      lat = sprintf("%.6f", 90 - 180 * rand()); lon = sprintf("%.6f", -180 + 360 * rand())
      h_dm = int(10000000 * rand())
      printf "%s,%.4f,%.6f,%s\n", t, h_dm / 10000, 90 - lat, lon
    }
  }' >"$work/points_$year.txt"
done
tle=$root/tests/data/tle_track_sets.tle

# label | arguments after the program ({out}: the output file, {in}: standard input).
cases=(
  "dipole-csv -o FILE|dipole-csv -o {out}"
  "dipole-csv > /dev/null|dipole-csv"
  "dipole-csv --threads 1 -o FILE|dipole-csv --threads 1 -o {out}"
  "dipole-csv --frame eci --rate -o FILE|dipole-csv --frame eci --rate -o {out}"
  "dipole-csv --model igrf -o FILE|dipole-csv --model igrf -o {out}"
  "dipole-csv --format npy -o FILE|dipole-csv --format npy -o {out}"
  "dipole-field --geodetic < 1e5 points, random years|dipole-field --geodetic {in}$work/points_random.txt"
  "dipole-field --geodetic < 1e5 points, 2025.0|dipole-field --geodetic {in}$work/points_2025.0.txt"
  "dipole-field --geodetic --elements --sv --gradient < 1e5 points|dipole-field --geodetic --elements --sv --gradient {in}$work/points_random.txt"
  "dipole-track --ephemeris (86400 states) --model igrf --frame ned -o FILE|dipole-track --ephemeris $work/eph.csv --model igrf --frame ned -o {out}"
  "dipole-track --ephemeris --model igrf --frame ned --threads 1 -o FILE|dipole-track --ephemeris $work/eph.csv --model igrf --frame ned --threads 1 -o {out}"
  "dipole-track --ephemeris --frame gcrf --rate -o FILE|dipole-track --ephemeris $work/eph.csv --frame gcrf --rate -o {out}"
  "dipole-track --ephemeris --model igrf --format npy -o FILE|dipole-track --ephemeris $work/eph.csv --model igrf --format npy -o {out}"
  "dipole-track --tle --step 1 (86401 samples) -o FILE|dipole-track --tle $tle --step 1 -o {out}"
  "dipole-track --tle --step 1 --frame ned --format npy -o FILE|dipole-track --tle $tle --step 1 --frame ned --format npy -o {out}"
  "dipole-track --tle --step 1 --states-only -o FILE|dipole-track --tle $tle --step 1 --states-only -o {out}"
)
# One command line per build and case: "sh -c 'exec ... < FILE'" for standard input (the same
# shell start for both builds), otherwise the program itself; stdout to /dev/null.
cmdline() {  # $1 = build dir, $2 = case index, $3 = output file
  local args=${cases[$2]#*|}
  args=${args//\{out\}/$3}
  if [[ $args == *"{in}"* ]]; then
    local input=${args#*\{in\}}
    args=${args%\{in\}*}
    printf "sh -c 'exec %s/apps/%s< %s'" "$1" "$args" "$input"
  else
    printf '%s/apps/%s' "$1" "$args"
  fi
}
labels=() cmds=()
for i in "${!cases[@]}"; do
  for side in before after; do
    dir=$before
    if [[ $side == after ]]; then dir=$after; fi
    out=$work/out.$side.$i
    cmd=$(cmdline "$dir" "$i" "$out")
    # Once for the bytes: commands writing to stdout are run through a shell into the file.
    if [[ ${cases[$i]#*|} == *"{out}"* ]]; then
      eval "$cmd" >/dev/null
    else
      eval "$cmd" >"$out"
    fi
    labels+=(--label "$side|${cases[$i]%%|*}")
    cmds+=("$cmd")
  done
  if cmp -s "$work/out.before.$i" "$work/out.after.$i"; then
    echo "$(wc -c <"$work/out.after.$i"), identical" >"$work/bytes.$i"
  else
    echo "before_after.sh: the outputs of '${cases[$i]%%|*}' differ" >&2
    echo "**differ**: $(cmp "$work/out.before.$i" "$work/out.after.$i" | sed 's/.* differ: //')" \
      >"$work/bytes.$i"
  fi
done
echo "== before_after.sh: ${#cases[@]} command lines x 2 builds, $runs interleaved rounds" >&2
python3 "$root/bench/interleave.py" --runs "$runs" --warmup 1 --json "$work/proc.json" \
  "${labels[@]}" "${cmds[@]}" >&2
load_end=$(cut -d' ' -f1-3 /proc/loadavg)

python3 - "$work" "$rounds" "$load_start" "$load_end" "${progs[@]}" <<'PY'
import json, os, statistics, sys

work, rounds, load_start, load_end, progs = (sys.argv[1], int(sys.argv[2]), sys.argv[3],
                                             sys.argv[4], sys.argv[5:])

def quartiles(xs):
    if len(xs) < 2:
        return xs[0], xs[0]
    q = statistics.quantiles(xs, n=4, method="inclusive")
    return q[0], q[2]

def verdict(q1, q3, median):
    if q1 <= 1.0 <= q3:
        return "within noise"
    word = "slower" if q1 > 1.0 else "faster"
    return f"{word}, < 2 %" if abs(median - 1.0) < 0.02 else f"**{word}**"

def per_item_ns(b):
    ips = b.get("items_per_second")
    return 1e9 / ips if ips else b["cpu_time"]  # cpu_time is in the benchmark's time unit

print(f"Load average (1, 5, 15 min): {load_start} at the start, {load_end} at the end.")
print()
for prog in progs:
    names = {}
    for side in ("before", "after"):
        names[side] = []  # in the order of the program's results
        for r in range(rounds):
            with open(f"{work}/gb.{side}.{prog}.{r}.json") as f:
                for b in json.load(f)["benchmarks"]:
                    n = b.get("run_name", b["name"])
                    if b.get("run_type") == "iteration" and n not in names[side]:
                        names[side].append(n)
    common = [n for n in names["after"] if n in set(names["before"])]
    # times[side][name][round] = the repetitions' times per item
    times = {s: {n: [[] for _ in range(rounds)] for n in common} for s in ("before", "after")}
    unit = {}
    for side in times:
        for r in range(rounds):
            with open(f"{work}/gb.{side}.{prog}.{r}.json") as f:
                data = json.load(f)
            for b in data["benchmarks"]:
                if b.get("run_type") != "iteration" or b.get("error_occurred"):
                    continue
                n = b.get("run_name", b["name"])
                if n in times[side]:
                    times[side][n][r].append(per_item_ns(b))
                    unit[n] = "ns/item" if b.get("items_per_second") else b["time_unit"]
    print(f"#### {prog}")
    print()
    print("| benchmark | before | after | after/before | IQR of the ratio | verdict |")
    print("|---|---:|---:|---:|---:|---|")
    for n in common:
        b, a = times["before"][n], times["after"][n]
        if not all(b) or not all(a):
            print(f"| `{n}` | | | | | no result |")
            continue
        ratios = [statistics.median(a[r]) / statistics.median(b[r]) for r in range(rounds)]
        q1, q3 = quartiles(ratios)
        m = statistics.median(ratios)
        bm = statistics.median([x for rr in b for x in rr])
        am = statistics.median([x for rr in a for x in rr])
        u = unit.get(n, "")
        print(f"| `{n}` | {bm:.4g} {u} | {am:.4g} {u} | {m:.3f} | "
              f"{q1:.3f} ... {q3:.3f} | {verdict(q1, q3, m)} |")
    for side, other in (("before", "after"), ("after", "before")):
        only = [n for n in names[side] if n not in set(names[other])]
        if only:
            print()
            print(f"Only {side}: " + ", ".join(f"`{n}`" for n in only))
    print()

with open(f"{work}/proc.json") as f:
    proc = json.load(f)["results"]
print("#### Whole processes (bench/interleave.py)")
print()
print("| command line | output bytes (cmp) | before wall | after wall | wall after/before (IQR) "
      "| before CPU | after CPU | CPU after/before (IQR) | verdict (wall; CPU) |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---|")
for i in range(0, len(proc), 2):
    b, a = proc[i], proc[i + 1]
    label = b["label"].split("|", 1)[1]
    size = open(f"{work}/bytes.{i // 2}").read().strip()
    cells = []
    verdicts = []
    for key in ("walls_s", "cpus_s"):
        ratios = [y / x for x, y in zip(b[key], a[key])]
        q1, q3 = quartiles(ratios)
        m = statistics.median(ratios)
        cells += [f"{statistics.median(b[key]) * 1e3:.1f} ms",
                  f"{statistics.median(a[key]) * 1e3:.1f} ms",
                  f"{m:.3f} ({q1:.3f} ... {q3:.3f})"]
        verdicts.append(verdict(q1, q3, m))
    print(f"| `{label}` | {size} | " + " | ".join(cells) + f" | {'; '.join(verdicts)} |")
PY
