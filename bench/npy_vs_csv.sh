#!/usr/bin/env bash
# dipole-csv --format npy against --format csv for a long run (10^7 rows by default), in one
# interleaved run, beside what bounds it: dd writing the same number of bytes to the same
# directory (replacing its file, as the runs after the first replace theirs), dd of them to a
# new file (the page cache alone: the memory bound) and with conv=fdatasync (the disk bound),
# and npy to /dev/null (the compute alone). Prints a Markdown table of medians and ratios.
#
# Usage: bench/npy_vs_csv.sh [--runs N] [--rows N] [--dir DIR] [DIPOLE_CSV]
#   --dir DIR  where the files go [$TMPDIR or /tmp]; needs ~2 GB free for 10^7 rows
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=3 rows=10000000 dir=${TMPDIR:-/tmp}
while (($#)); do
  case $1 in
    --runs) runs=${2:?}; shift ;;
    --rows) rows=${2:?}; shift ;;
    --dir) dir=${2:?}; shift ;;
    *) break ;;
  esac
  shift
done
app=${1:-$root/build/release/apps/dipole-csv}
[[ -x $app ]] || { echo "npy_vs_csv.sh: no dipole-csv at $app (build it first)" >&2; exit 1; }
work=$(mktemp -d "$dir/dipole-npy-vs-csv.XXXXXX")
trap 'rm -rf "$work"' EXIT

# The npy file's size, for dd: the same bytes in 1 MiB writes (the last one partial).
"$app" --samples "$rows" --format npy -o "$work/f.npy"
bytes=$(stat -c %s "$work/f.npy")
rm -f "$work/f.npy"
mib=$(((bytes + 1048575) / 1048576))

python3 "$root/bench/interleave.py" --runs "$runs" --warmup 1 --json "$work/r.json" \
  --label "csv -o FILE" --label "npy -o FILE" --label "dd ${mib} MiB to FILE" \
  --label "npy -o /dev/null" --label "dd to a new file" --label "dd to a new file, fdatasync" \
  "$app --samples $rows --format csv -o $work/f.csv" \
  "$app --samples $rows --format npy -o $work/f.npy" \
  "dd if=/dev/zero of=$work/dd.bin bs=1M count=$mib status=none" \
  "$app --samples $rows --format npy -o /dev/null" \
  "sh -c 'rm -f $work/new.bin && exec dd if=/dev/zero of=$work/new.bin bs=1M count=$mib status=none'" \
  "sh -c 'rm -f $work/sync.bin && exec dd if=/dev/zero of=$work/sync.bin bs=1M count=$mib conv=fdatasync status=none'" >&2

python3 - "$work/r.json" "$rows" "$bytes" "$(stat -c %s "$work/f.csv")" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
rows, nbytes, cbytes = int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
csv, npy, dd, null, dd_new, dd_sync = r["results"]
w = lambda x: x["wall_median_s"]
c = lambda x: x["cpu_median_s"]
print(f"Load average {r['load_start'][0]:.2f} at the start, {r['load_end'][0]:.2f} at the end; "
      f"{len(csv['walls_s'])} interleaved rounds, medians; {rows} rows: npy {nbytes / 1e6:.0f} MB, "
      f"csv {cbytes / 1e6:.0f} MB.")
print()
print("| figure | wall | CPU (user+sys) | baseline | ratio (wall) |")
print("|---|---:|---:|---|---:|")
print(f"| `--format npy -o FILE` | {w(npy):.2f} s | {c(npy):.2f} s | `--format csv -o FILE` "
      f"({w(csv):.2f} s, CPU {c(csv):.2f} s) | {w(csv) / w(npy):.1f}x faster |")
print(f"| `--format npy -o FILE` | {w(npy):.2f} s | | `dd` of the same bytes to the same "
      f"directory ({w(dd):.2f} s, {nbytes / w(dd) / 1e9:.2f} GB/s) | {w(npy) / w(dd):.2f}x dd's time |")
print(f"| `--format npy -o /dev/null` (compute only) | {w(null):.2f} s | {c(null):.2f} s | "
      f"`--format npy -o FILE` ({w(npy):.2f} s) | {w(null) / w(npy):.2f} of it |")
print(f"| `dd` to a new file (page cache only: memory) | {w(dd_new):.2f} s | {c(dd_new):.2f} s | "
      f"{nbytes / w(dd_new) / 1e9:.2f} GB/s | |")
print(f"| `dd conv=fdatasync` to a new file (the disk) | {w(dd_sync):.2f} s | {c(dd_sync):.2f} s | "
      f"{nbytes / w(dd_sync) / 1e9:.2f} GB/s | |")
print(f"| npy write rate | {nbytes / w(npy) / 1e9:.2f} GB/s | | | |")
PY
