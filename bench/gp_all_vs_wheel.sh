#!/usr/bin/env bash
# dipole-track --gp FILE --all --states-only --format npy for a catalogue of made-up sets over a
# day at 60 s, against the `sgp4` wheel's SatrecArray on the same sets and times, in the same
# run (bench/gp_all_vs_wheel.py: the states must agree first), as a Markdown table. Uses the venv
# of bench/sgp4_vs_wheel.sh (build/sgp4-wheel-venv, pip install sgp4 numpy the first time), or
# DIPOLE_SGP4_VENV.
#
# Usage: bench/gp_all_vs_wheel.sh [--quick] [--runs N] [--objects N] [BUILD_DIR]
#   BUILD_DIR  the build tree holding apps/dipole-track [build/bench]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
runs=5
objects=1000
build=build/bench
while (($#)); do
  case $1 in
    --quick) runs=1 objects=50 ;;
    --runs) runs=${2:?--runs needs a number}; shift ;;
    --objects) objects=${2:?--objects needs a number}; shift ;;
    -h | --help) sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "bench/gp_all_vs_wheel.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    *) build=$1 ;;
  esac
  shift
done
track=$build/apps/dipole-track
[[ -x $track ]] || { echo "bench/gp_all_vs_wheel.sh: $track missing: build it first" >&2; exit 1; }
venv=${DIPOLE_SGP4_VENV:-build/sgp4-wheel-venv}
if ! "$venv/bin/python" -c 'import sgp4.api, numpy' 2>/dev/null; then
  echo "== gp_all_vs_wheel: creating $venv (pip install sgp4 numpy)" >&2
  rm -rf "$venv"
  python3 -m venv "$venv" && "$venv/bin/pip" install -q sgp4 numpy >&2 || {
    echo "bench/gp_all_vs_wheel.sh: pip could not install sgp4 numpy (no network to PyPI?)" >&2
    rm -rf "$venv"
    exit 1
  }
fi
"$venv/bin/python" bench/gp_all_vs_wheel.py --track "$track" --objects "$objects" --runs "$runs"
