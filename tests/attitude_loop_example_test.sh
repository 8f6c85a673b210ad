#!/usr/bin/env bash
# examples/attitude_loop_example as a tool: exit 0, the CSV's header and three orbits of rows, the
# calibration it prints against the errors it put in, and the MEKF's convergence from 30 deg on
# the readings corrected with the ESTIMATED calibration. A bad argument is exit 2 with a usage
# line. The bounds, from the sensor grades (magnetometer 10 nT/sqrt(Hz) at 1 Hz: sigma 7.07 nT;
# gyro ARW sigma_v 5e-5 rad/s^(1/2); Sun sensor 2 mrad; the filter's magnetometer sigma 100 nT):
#  - each of the nine calibration parameters within 4 of its standard deviations of the truth
#    (two-sided 6e-5 each for a Gaussian estimate), and the bias's sd below 1 nT (so that the
#    check is at the nT level: the noise's 7.07 nT over ~5500 readings);
#  - the rms of |m| - |B| after calibration within 5 % of 7.07 nT (the noise along B scaled by
#    I + D, 1.2 %, plus three sds of an rms of 5500 draws, 3 %); before it, above 100 nT;
#  - from 10 min on, the error angle below 1.345 times the filter's 3-sigma of its largest axis
#    (|e|^2 <= lambda_max chi2_3(0.999) = 16.27 lambda_max: 4.03 sigma), below 1 deg, and the
#    same filter on the raw readings above 1 deg (the 0.4 uT bias across 20-50 uT alone);
#  - at the end, lit for 10 min, below 0.1 deg: the steady state of a random walk (q = sigma_v^2
#    per s) measured at 1 Hz with sigma s has P = sqrt(q) s per axis: 0.018 deg for the Sun
#    sensor's two axes, 0.023 deg about the Sun line (100 nT of 25 uT), 0.034 deg rms in all; 3x.
set -euo pipefail
bin=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
"$bin" "$d/a.csv" 2>"$d/err.txt"
head -1 "$d/a.csv" | grep -qx 't_s,err_deg,sigma3_deg,bias_err_deg_h,lit,err_uncalibrated_deg'
rows=$(($(wc -l <"$d/a.csv") - 1))
((rows > 1600)) || { echo "only $rows rows" >&2; exit 1; }

# The calibration: 'calibration: NAME ESTIMATE SD TRUE' (bias in nT, D dimensionless).
n=$(grep -cE '^calibration: (b_[xyz]|D[123][123]) ' "$d/err.txt")
((n == 9)) || { echo "$n calibration parameters printed, 9 expected" >&2; exit 1; }
awk '$1 == "calibration:" && $2 ~ /^(b_[xyz]|D[123][123])$/ {
       z = ($3 - $5) / $4; if (z < 0) z = -z
       if (!($4 > 0) || z >= 4) { bad = 1; print $2 ": " z " sd off" > "/dev/stderr" }
       if ($2 ~ /^b_/ && $4 >= 1) { bad = 1; print $2 ": sd " $4 " nT" > "/dev/stderr" } }
     END { exit bad }' "$d/err.txt"
awk '/^calibration: rms of/ { raw = $8 + 0; cal = $11 + 0; found = 1 }
     END { r = cal / 7.0710678
           if (!found || r < 0.95 || r > 1.05 || !(raw > 100)) {
             print "rms raw " raw " nT, corrected " cal " nT" > "/dev/stderr"; exit 1 } }' "$d/err.txt"

# The attitude.
awk -F, 'NR > 1 && $1 >= 600 {
           if ($2 >= 1.0 || $2 >= 1.345 * $3) { bad = 1; print "error " $2 " deg (3 sigma " $3 ") at " $1 " s" > "/dev/stderr" }
           if ($6 > raw) raw = $6 }
         END { if (!(raw > 1.0)) { bad = 1; print "uncalibrated worst " raw " deg" > "/dev/stderr" }
               exit bad }' "$d/a.csv"
tail -60 "$d/a.csv" | awk -F, '$5 != 1 { exit 1 }'  # the last 10 min lit
tail -1 "$d/a.csv" | awk -F, '{ exit !($2 < 0.1) }'
grep -q 'calibrated on orbit 1, from 30 deg' "$d/err.txt"
if "$bin" --bad 2>"$d/usage.txt"; then exit 1; else test $? -eq 2; fi
grep -q '^usage: attitude_loop_example' "$d/usage.txt"
