# Sourced by scripts/run and scripts/test: installs the Debian/Ubuntu packages that are missing.
# usage: ensure_packages pkg...   (a name ending in '?' is installed only where the
# distribution has it: e.g. libclang-rt-dev, which older releases fold into clang's own packages)

ensure_packages() {
  local missing=() pkg
  if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
    echo "This machine has no apt. Install these with your package manager, then run again:" >&2
    echo "  $*" >&2
    echo "(CMake >= 3.21, Ninja, a C++17 compiler, Eigen >= 3.4, Catch2 v2 or v3; see README.md)" >&2
    exit 1
  fi
  for pkg in "$@"; do
    dpkg-query -W -f='${Status}' "${pkg%\?}" 2>/dev/null | grep -q "install ok installed" &&
      continue
    # An optional name this release's package lists do not know is not missing (without lists,
    # apt-get update below finds out).
    if [[ $pkg == *\? ]] && compgen -G '/var/lib/apt/lists/*_Packages*' >/dev/null &&
      ! apt-cache show "${pkg%\?}" >/dev/null 2>&1; then
      continue
    fi
    missing+=("$pkg")
  done
  ((${#missing[@]})) || return 0
  local sudo=()
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null 2>&1 || {
      echo "Missing packages: ${missing[*]}; run as root or install sudo." >&2
      exit 1
    }
    sudo=(sudo)
  fi
  echo "Installing missing packages: ${missing[*]}" >&2
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq >&2 || {
    echo "apt-get update failed" >&2
    exit 1
  }
  local wanted=()
  for pkg in "${missing[@]}"; do
    if [[ $pkg == *\? ]]; then
      apt-cache show "${pkg%\?}" >/dev/null 2>&1 && wanted+=("${pkg%\?}")
    else
      wanted+=("$pkg")
    fi
  done
  ((${#wanted[@]})) || return 0
  missing=("${wanted[@]}")
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      "${missing[@]}" >&2 || {
    echo "apt-get could not install: ${missing[*]}" >&2
    exit 1
  }
}

# What building the library, its apps and its tests needs.
# (pugixml and nlohmann/json: dipole::io's OMM XML and JSON readers; the core needs neither).
DIPOLE_BUILD_PACKAGES=(cmake ninja-build g++ libeigen3-dev catch2 libpugixml-dev
                       nlohmann-json3-dev)
# What the whole test suite needs beyond that: gnuplot (the plot-script tests), GeographicLib
# (the IGRF cross-checks), ERFA (the time and Earth-orientation cross-checks), script(1) from
# bsdutils (the progress-on-a-terminal test), numpy (the .npy read-back test), python3-sgp4
# (the SGP4 oracle scripts tests/data/gen_*.py), Octave's octave-cli and mkoctfile (octave,
# octave-dev: the MEX files of matlab/ and their tests; 149 packages, 24 s of apt here) and
# the font Octave's text renderer needs for figures (fonts-freefont-otf, Recommended only). A
# missing library fails the configure of scripts/test (DIPOLE_REQUIRE_ALL_TESTS); without
# Octave, its tests report themselves skipped.
DIPOLE_TEST_PACKAGES=(gnuplot-nox libgeographiclib-dev liberfa-dev bsdutils python3-numpy
                      python3-sgp4 octave octave-dev fonts-freefont-otf)
# What the sanitize preset (clang's ASan + UBSan) and scripts/fuzz (libFuzzer) need: clang only
# Recommends its sanitizer runtimes, so they are named here (docs/test-time.md says why clang);
# releases before Debian 12 ship them in clang's own libclang-common-*-dev.
DIPOLE_CLANG_PACKAGES=(clang 'libclang-rt-dev?')
# What scripts/lint needs.
DIPOLE_LINT_PACKAGES=(clang-format clang-tidy)
# What the Python package's build and tests need (scripts/test-python; the rest from PyPI).
DIPOLE_PYTHON_PACKAGES=(python3-venv python3-dev)
