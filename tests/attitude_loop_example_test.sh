#!/usr/bin/env bash
# examples/attitude_loop_example as a tool: exit 0, the CSV's header and three orbits of rows, and
# the MEKF's stated convergence from 30 deg: below 1 deg from 10 min on, below 0.1 deg at the
# end (the filter's 3-sigma in the eclipses reaches about 1 deg; lit, 0.1 deg). A bad argument
# is exit 2 with a usage line.
set -euo pipefail
bin=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
"$bin" "$d/a.csv" 2>"$d/err.txt"
head -1 "$d/a.csv" | grep -qx 't_s,err_deg,sigma3_deg,bias_err_deg_h,lit'
rows=$(($(wc -l <"$d/a.csv") - 1))
((rows > 1600)) || { echo "only $rows rows" >&2; exit 1; }
awk -F, 'NR > 1 && $1 >= 600 && $2 >= 1.0 { bad = 1; print "error " $2 " deg at " $1 " s" > "/dev/stderr" }
         END { exit bad }' "$d/a.csv"
tail -1 "$d/a.csv" | awk -F, '{ exit !($2 < 0.1) }'
grep -q 'from 30 deg' "$d/err.txt"
if "$bin" --bad 2>"$d/usage.txt"; then exit 1; else test $? -eq 2; fi
grep -q '^usage: attitude_loop_example' "$d/usage.txt"
