#!/usr/bin/env bash
# What dipole's magnetometer and Basilisk's magnetometer module (the `bsk` wheel from PyPI, a
# test-only peer) produce for the same noise settings: prints the table of docs/magnetometer.md
# ("Against Basilisk"). Builds bench/mag_samples.cpp (the bench preset) and a venv under build/.
#
# usage: bench/mag_vs_basilisk.sh [samples]   (default 200000 per axis; about 20 s on 2 cores)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
n=${1:-200000}
venv="$root/build/bsk-venv"

cmake --preset bench >/dev/null
cmake --build --preset bench --target dipole_mag_samples -j2 >/dev/null
tool="$root/build/bench/bench/dipole-mag-samples"

if [[ ! -x $venv/bin/python ]]; then
  python3 -m venv "$venv"
fi
if ! "$venv/bin/python" -c 'import numpy, Basilisk.simulation.magnetometer' 2>/dev/null; then
  "$venv/bin/pip" install --quiet bsk numpy || {
    echo "pip install bsk numpy failed in $venv (see its output above)" >&2
    exit 1
  }
fi
"$venv/bin/python" -c 'import importlib.metadata as m; print("# bsk", m.version("bsk"), "numpy", m.version("numpy"))'
"$venv/bin/python" "$root/bench/mag_vs_basilisk.py" "$tool" "$n"
