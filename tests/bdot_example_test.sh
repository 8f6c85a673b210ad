#!/usr/bin/env bash
# The B-dot example tested as a tool (run by ctest). Usage: bdot_example_test.sh BINARY CHECK
#   header        a short run writes the header and the initial state
#   detumble      three orbits take |w| from 0.141 rad/s below 1/20 of it (B-dot's floor is near
#                 2 w0 = 2.2e-3 rad/s, a factor 64 below the start)
#   magnetometer  the same with the field read through the magnetometer (noise, bias, LSB) and
#                 the rate from differenced readings
#   torque_free   with --gain 0 the angular momentum |J w| and the energy w.J w/2 stay constant:
#                 RK4 at dt = 0.5 s (|w| dt = 0.07 rad) drifts by 1.8e-7 over three orbits; 1e-6
#   bad_args      a bad value exits with status 2 and a one-line message naming the flag
set -uo pipefail
bin=$1 check=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "bdot_example_test $check: $*" >&2; exit 1; }

# First and last |w| of a CSV: prints "first last".
ends() { awk -F, 'NR == 2 {a = $5} NR > 1 {b = $5} END {print a, b}' "$1"; }

case $check in
  header)
    "$bin" --orbits 0.01 -o "$tmp/b.csv" 2>/dev/null || fail "exit status $?"
    [[ $(head -n 1 "$tmp/b.csv") == "t_s,wx_rad_s,wy_rad_s,wz_rad_s,w_norm_rad_s,Bx_T,By_T,Bz_T" ]] ||
      fail "wrong header: $(head -n 1 "$tmp/b.csv")"
    [[ $(sed -n 2p "$tmp/b.csv") == 0,0.1,-0.08,0.06,* ]] || fail "wrong first row"
    # 0.01 orbit = 57.3 s at dt 0.5: 115 steps, rows at steps 0, 10, ..., 110 and the last.
    [[ $(wc -l <"$tmp/b.csv") -eq 14 ]] || fail "expected 13 rows, got $(($(wc -l <"$tmp/b.csv") - 1))"
    ;;
  detumble | magnetometer)
    extra=()
    [[ $check == magnetometer ]] && extra=(--magnetometer)
    "$bin" "${extra[@]}" -o "$tmp/b.csv" 2>/dev/null || fail "exit status $?"
    read -r first last < <(ends "$tmp/b.csv")
    awk -v a="$first" -v b="$last" 'BEGIN {exit !(a > 0.14 && b < a / 20)}' ||
      fail "|w| went from $first to $last rad/s"
    ;;
  torque_free)
    "$bin" --gain 0 -o "$tmp/b.csv" 2>/dev/null || fail "exit status $?"
    awk -F, 'NR > 1 {
        L = sqrt((0.030 * $2)^2 + (0.032 * $3)^2 + (0.008 * $4)^2)
        E = 0.5 * (0.030 * $2^2 + 0.032 * $3^2 + 0.008 * $4^2)
        if (NR == 2) { L0 = L; E0 = E }
        dl = (L - L0) / L0; de = (E - E0) / E0
        if (dl < 0) dl = -dl; if (de < 0) de = -de
        if (dl > ml) ml = dl; if (de > me) me = de
      }
      END { printf "max relative drift: |L| %.3g, E %.3g\n", ml, me; exit !(ml < 1e-6 && me < 1e-6) }' \
      "$tmp/b.csv" || fail "angular momentum or energy not conserved"
    ;;
  bad_args)
    for args in "--dt 0" "--orbits abc" "--every 0" "--m-max -1" "--bogus" "--mag-noise 1e-9" \
      "--magnetometer --mag-noise -1" "--magnetometer --mag-lsb -1e-9" "--magnetometer --seed x"; do
      # shellcheck disable=SC2086
      msg=$("$bin" $args 2>&1 >/dev/null)
      status=$?
      [[ $status -eq 2 ]] || fail "'$args' exited with $status, not 2"
      [[ $msg == "bdot_example: "* && $(printf '%s\n' "$msg" | wc -l) -eq 1 ]] ||
        fail "'$args' gave the message '$msg'"
    done
    ;;
  *) fail "unknown check" ;;
esac
