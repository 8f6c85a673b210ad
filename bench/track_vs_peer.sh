#!/usr/bin/env bash
# dipole-track --model igrf against its peer, as whole processes, in one interleaved run: a
# GCRF ephemeris of a circular LEO orbit at 1 Hz (a day: 86 400 states) to the IGRF-14 field in
# local NED, by dipole-track (--threads 1, and its default thread count) and by
# dipole-track-peer (bench/track_peer.cpp: ERFA's GCRS -> ITRS matrix and GeographicLib's
# MagneticModel, as a user would assemble them), with eraC2t06a (IAU 2000A nutation, ERFA's
# full model) and with eraC2t00b (IAU 2000B, the nutation model dipole-track uses). All read the
# same CSV and write the same columns to a file; the outputs are checked to agree first. Prints a
# Markdown table of medians and ratios.
#
# Usage: bench/track_vs_peer.sh [--runs N] [--samples N] [BUILD_DIR]
#   --runs N     interleaved timed rounds [5] (after one warm-up round)
#   --samples N  states in the ephemeris, 1 s apart from 2025-03-01T00:00:00Z, 2 to 86400 [86400]
#   BUILD_DIR    a build of the bench preset [build/bench]: apps/dipole-track, bench/dipole-track-peer
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=5
samples=86400
while (($#)); do
  case $1 in
    --runs) runs=${2:?--runs needs a number}; shift 2 ;;
    --samples) samples=${2:?--samples needs a number}; shift 2 ;;
    *) break ;;
  esac
done
build=${1:-$root/build/bench}
track=$build/apps/dipole-track
peer=$build/bench/dipole-track-peer
if ! [[ $samples =~ ^[0-9]+$ ]] || ((samples < 2 || samples > 86400)); then
  echo "track_vs_peer.sh: --samples must be an integer from 2 to 86400 (one day at 1 Hz), not '$samples'" >&2
  exit 2
fi
[[ -x $track ]] || { echo "track_vs_peer.sh: no dipole-track at $track (build the bench preset)" >&2; exit 1; }
[[ -x $peer ]] || {
  echo "track_vs_peer.sh: no dipole-track-peer at $peer (the bench preset builds it when ERFA and GeographicLib are found: liberfa-dev, libgeographiclib-dev)" >&2
  exit 1
}

work=$(mktemp -d "${TMPDIR:-/tmp}/dipole-track-vs-peer.XXXXXX")
trap 'rm -rf "$work"' EXIT

# The ephemeris: a circular orbit, a = 6878 km (500 km up), i = 51.6 deg, RAAN 30 deg, in GCRF,
# r = a (cos u P + sin u Q), v = sqrt(mu / a) (-sin u P + cos u Q), u = n t.
awk -v n="$samples" 'BEGIN {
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

track_args=(--ephemeris "$work/eph.csv" --model igrf --frame ned)
"$track" "${track_args[@]}" -o "$work/track.csv"
"$peer" --nutation 2000a "$work/eph.csv" "$work/peer_a.csv"
"$peer" --nutation 2000b "$work/eph.csv" "$work/peer_b.csv"

# The same rows: utc identical, positions and field within what the frames' models allow.
# dipole-track's GCRF -> ITRF (IAU 2006/2000B) is within 1.01 mas of eraC2t06a (IAU 2000A) over
# 1980-2050 (docs/time-and-frames.md); eraC2t00b (IAU 2000/2000B) is within 1.38 mas of
# eraC2t06a over 1980-2050 (the angle of C2T06a C2T00b^T, ERFA 2.0, daily; 0.75 mas in 2025), so
# within 1.01 + 1.38 mas of dipole-track. With delta that angle in radians, the position moves by
# |r| delta; the field by |grad B| |r| delta <= 3 |B| delta (dipole-dominated) plus the NED
# axes' turn |B| delta: 4 |B| delta in all. The two IGRF-14 syntheses agree to 1e-10 nT and the
# printed numbers round-trip, so nothing else enters (1e-9 of slack for the shortest prints).
python3 - "$work/track.csv" "$work/peer_a.csv" 1.01 "$work/peer_b.csv" 2.39 <<'PY' >&2
import csv, math, sys
def rows(path):
    with open(path) as f:
        return list(csv.reader(f))
ta = rows(sys.argv[1])
col = {name: i for i, name in enumerate(ta[0])}
xyz = [col[c] for c in ("x_itrf_km", "y_itrf_km", "z_itrf_km")]
bned = [col[c] for c in ("BN_T", "BE_T", "BD_T")]
for path, mas in zip(sys.argv[2::2], sys.argv[3::2]):
    tb, delta = rows(path), float(mas) * math.pi / 648e6
    if ta[0] != tb[0] or len(ta) != len(tb):
        sys.exit(f"track_vs_peer.sh: {path} differs in header or length ({len(ta)}, {len(tb)} lines)")
    worst_r = worst_b = 0.0
    for k, (ra, rb) in enumerate(zip(ta[1:], tb[1:]), 2):
        if ra[0] != rb[0]:
            sys.exit(f"track_vs_peer.sh: {path} line {k}: utc {ra[0]} against {rb[0]}")
        pa, pb = [float(ra[i]) for i in xyz], [float(rb[i]) for i in xyz]
        worst_r = max(worst_r, math.dist(pa, pb) / (math.hypot(*pa) * delta + 1e-9))
        big_b = float(ra[col["B_T"]]) * 1e9
        for i in bned:
            diff_nT = abs(float(ra[i]) - float(rb[i])) * 1e9
            worst_b = max(worst_b, diff_nT / (4 * big_b * delta + 1e-9))
    print(f"track_vs_peer.sh: {len(ta) - 1} rows of {path.split('/')[-1]} agree: worst position "
          f"difference {worst_r:.2f} of |r| delta, worst field component {worst_b:.2f} of "
          f"4 |B| delta (delta = {mas} mas)")
    if worst_r > 1 or worst_b > 1:
        sys.exit("track_vs_peer.sh: dipole-track and its peer disagree beyond the bound")
PY

python3 "$root/bench/interleave.py" --runs "$runs" --warmup 1 --json "$work/r.json" \
  --label "dipole-track-peer --nutation 2000a" --label "dipole-track-peer --nutation 2000b" \
  --label "dipole-track --threads 1" --label "dipole-track (default threads)" \
  "$peer --nutation 2000a $work/eph.csv $work/peer_a_t.csv" \
  "$peer --nutation 2000b $work/eph.csv $work/peer_b_t.csv" \
  "$track ${track_args[*]} --threads 1 -o $work/track_t1.csv" \
  "$track ${track_args[*]} -o $work/track_t.csv" >&2
for t in peer_a peer_b track track; do
  case $t in track) timed=(track_t1 track_t) ;; *) timed=("${t}_t") ;; esac
  for u in "${timed[@]}"; do
    cmp -s "$work/$t.csv" "$work/$u.csv" || {
      echo "track_vs_peer.sh: $u.csv differs from $t.csv (the same command's output)" >&2
      exit 1
    }
  done
done

python3 - "$work/r.json" "$runs" "$samples" "$(nproc)" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
runs, n, cpus = sys.argv[2], int(sys.argv[3]), sys.argv[4]
wall = [x["wall_median_s"] for x in r["results"]]
cpu = [x["cpu_median_s"] for x in r["results"]]
ms = lambda s: f"{s * 1e3:.1f} ms"
us = lambda s: f"{s / n * 1e6:.2f} us"
print(f"{n} GCRF states at 1 Hz from 2025-03-01T00:00:00Z (circular LEO, 500 km, 51.6 deg) to "
      f"`--frame ned` CSV files, whole processes. Load average {r['load_start'][0]:.2f} at the "
      f"start, {r['load_end'][0]:.2f} at the end; {runs} interleaved rounds, medians; {cpus} CPUs.")
print()
print("| command | wall median | per sample | CPU (user + sys) | 2000A peer / it (wall, CPU) | "
      "2000B peer / it (wall, CPU) |")
print("|---|---:|---:|---:|---:|---:|")
names = ["`dipole-track-peer --nutation 2000a` (ERFA `eraC2t06a` + GeographicLib `MagneticModel`)",
         "`dipole-track-peer --nutation 2000b` (ERFA `eraC2t00b` + GeographicLib `MagneticModel`)",
         "`dipole-track --frame ned --threads 1`", "`dipole-track --frame ned` (default threads)"]
for name, w, c in zip(names, wall, cpu):
    print(f"| {name} | {ms(w)} | {us(w)} | {ms(c)} | {wall[0] / w:.1f}x, {cpu[0] / c:.1f}x | "
          f"{wall[1] / w:.1f}x, {cpu[1] / c:.1f}x |")
PY
