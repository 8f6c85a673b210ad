#!/usr/bin/env bash
# SGP4 against the `sgp4` wheel from PyPI (its compiled C++ core, which wraps Vallado's C++):
# the states agree, then ns per state of both in the same run, printed as a Markdown table.
# Creates a venv under build/ (pip install sgp4 numpy) the first time; fails loudly if pip
# cannot install them (no network) or the wheel has no compiled core.
#
# Usage: bench/sgp4_vs_wheel.sh [--quick] [--repetitions N]
#   Needs the `bench` preset built (bench/run does it): build/bench/bench/{dipole_bench,sgp4_states}.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
quick=0
reps=9
while (($#)); do
  case $1 in
    --quick) quick=1 ;;
    --repetitions) reps=${2:?--repetitions needs a number}; shift ;;
    -h | --help) sed -n '2,8p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "bench/sgp4_vs_wheel.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
((quick)) && reps=1

bench_exe=build/bench/bench/dipole_bench
states_exe=build/bench/bench/sgp4_states
for exe in "$bench_exe" "$states_exe"; do
  [[ -x $exe ]] || { echo "bench/sgp4_vs_wheel.sh: $exe missing: build the bench preset" >&2; exit 1; }
done

venv=build/sgp4-wheel-venv
if ! "$venv/bin/python" -c 'import sgp4.api, numpy' 2>/dev/null; then
  echo "== sgp4_vs_wheel: creating $venv (pip install sgp4 numpy)" >&2
  rm -rf "$venv"
  python3 -m venv "$venv" || {
    echo "bench/sgp4_vs_wheel.sh: python3 -m venv failed (Debian: apt-get install python3-venv)" >&2
    exit 1
  }
  "$venv/bin/pip" install -q sgp4 numpy >&2 || {
    echo "bench/sgp4_vs_wheel.sh: pip could not install sgp4 numpy (no network to PyPI?)" >&2
    rm -rf "$venv"
    exit 1
  }
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$states_exe" >"$work/states.txt"
if ((quick)); then
  bench_args=(--benchmark_min_time=0.01 --benchmark_repetitions=1)
else
  bench_args=(--benchmark_min_time=0.2 "--benchmark_repetitions=$reps"
    --benchmark_report_aggregates_only=true)
fi
echo "== sgp4_vs_wheel: our propagation benchmarks" >&2
"$bench_exe" '--benchmark_filter=^sgp4/(near_earth|deep_space)' "${bench_args[@]}" \
  --benchmark_out_format=json "--benchmark_out=$work/ours.json" >&2
echo "== sgp4_vs_wheel: the wheel" >&2
"$venv/bin/python" bench/sgp4_vs_wheel.py --states "$work/states.txt" --ours "$work/ours.json" \
  --repetitions "$reps"
