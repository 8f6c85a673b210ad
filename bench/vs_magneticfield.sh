# Shared by the benchmarks of dipole-field against GeographicLib's MagneticField tool
# (dipole_field_vs_magneticfield.sh, grid_vs_magneticfield.sh): source'd by them, not run on its
# own (they set $root first). Both time whole processes with hyperfine and collect a Markdown
# table's rows.
# shellcheck source=../scripts/deps.sh
source "$root/scripts/deps.sh"

# vs_magneticfield_check_runs NAME RUNS: exit 2, naming the script NAME, unless RUNS is an
# integer >= 2 (hyperfine's minimum).
vs_magneticfield_check_runs() {
  if ! [[ $2 =~ ^[0-9]+$ ]] || (($2 < 2)); then
    echo "$1: --runs must be an integer >= 2 (hyperfine's minimum), not '$2'" >&2
    exit 2
  fi
}

# vs_magneticfield_setup: installs and checks the tools, checks that $tool (dipole-field) is
# built, makes the scratch folder $tmp (removed at exit) with an empty $tmp/rows.md for the
# table's rows, and with $markdown = 1 sends the progress lines to stderr, the real stdout kept
# as descriptor 3 for the table (`exec 1>&3` before printing it). Needs $root and $tool.
vs_magneticfield_setup() {
  ensure_packages geographiclib-tools hyperfine python3 gawk
  local need
  for need in hyperfine MagneticField python3 awk; do
    command -v "$need" >/dev/null || { echo "needs $need" >&2; exit 1; }
  done
  [[ -x $tool ]] || { echo "no $tool: build the release preset first" >&2; exit 1; }
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  if ((markdown)); then exec 3>&1 1>&2; fi
  : >"$tmp/rows.md"
}
