"""The package's metadata: version, stubs, the public signatures the issue names."""
import importlib.metadata
import inspect
import pathlib
import re

import pytest

import dipole
from conftest import REPO, need, run_app


def test_version_is_the_cpp_version():
    text = need(REPO / "include/dipole/version.hpp").read_text()
    parts = [re.search(rf"#define DIPOLE_VERSION_{p} (\d+)", text).group(1)
             for p in ("MAJOR", "MINOR", "PATCH")]
    assert dipole.__version__ == ".".join(parts)
    assert importlib.metadata.version("dipole") == dipole.__version__
    status, out, _ = run_app("dipole-field", ["--version"])
    assert status == 0 and out.split()[1] == dipole.__version__


def test_stubs_are_installed_and_name_the_core():
    folder = pathlib.Path(dipole.__file__).parent
    assert (folder / "py.typed").is_file()
    stub = (folder / "_core.pyi").read_text()
    for name in ("orbit_field", "field", "gradient", "gp_states", "read_gp", "decimal_year",
                 "track_gp", "track_ephemeris", "load_model", "load_eop", "load_leap_seconds",
                 "gp_of_tle"):
        assert re.search(rf"^def {name}\(", stub, re.M), name
    assert re.search(r"^class GPElements:", stub, re.M)
    assert re.search(r"def epoch\(self, /\) -> numpy.datetime64", stub)


def test_public_signatures():
    sig = inspect.signature(dipole.orbit_field)
    assert list(sig.parameters) == [
        "t_s", "n", "inclination_deg", "r0_km", "altitude_km", "tilt_deg", "moment", "mu",
        "earth_rate", "raan_deg", "arg_lat_deg", "gmst_deg", "pole_lon_deg", "frame", "rate"]
    defaults = {k: p.default for k, p in sig.parameters.items() if k != "t_s"}
    assert defaults == {"n": 20, "inclination_deg": None, "r0_km": None, "altitude_km": None,
                        "tilt_deg": None, "moment": None, "mu": None, "earth_rate": None,
                        "raan_deg": 0.0, "arg_lat_deg": 0.0, "gmst_deg": 0.0,
                        "pole_lon_deg": -90.0, "frame": "orbit", "rate": False}
    assert all(p.kind == p.KEYWORD_ONLY for k, p in sig.parameters.items() if k != "t_s")
    sig = inspect.signature(dipole.field)
    assert list(sig.parameters) == ["model", "time", "radius_km", "colat_deg", "elon_deg",
                                    "geodetic", "max_degree"]
    assert sig.parameters["geodetic"].kind == inspect.Parameter.KEYWORD_ONLY
    assert list(inspect.signature(dipole.tle_states).parameters) == ["line1", "line2", "utc"]
    for f in (dipole.orbit_field, dipole.field, dipole.gradient, dipole.tle_states,
              dipole.Satellite.track, dipole.Satellite.states, dipole.Ephemeris, dipole.Magnetometer):
        assert "[" in f.__doc__  # units in brackets, e.g. [T], [km]
        assert "nT" not in f.__doc__.replace("nT/km", "").replace("in nT", "")  # tesla only
    assert "frame" in inspect.signature(dipole.Ephemeris).parameters
    assert inspect.signature(dipole.Ephemeris).parameters["frame"].default is inspect.Parameter.empty
    sig = inspect.signature(dipole.Satellite.track)
    assert [k for k in sig.parameters][:2] == ["self", "times"]
    assert {k: sig.parameters[k].default for k in ("model", "frame", "rate", "eop", "attitude",
                                                   "magnetometer")} == {
        "model": "igrf", "frame": "ned", "rate": False, "eop": None, "attitude": None,
        "magnetometer": None}
    for f in (dipole.Satellite.track, dipole.Ephemeris.track, dipole.track, dipole.decimal_year):
        assert inspect.signature(f).parameters["leap_seconds"].default is None, f
    assert list(inspect.signature(dipole.Magnetometer).parameters) == [
        "noise_density", "bias", "drift", "matrix", "mount", "lsb", "range", "seed"]


def test_the_installed_package_is_tested_not_the_source_tree():
    # Run from python/ (or with it on sys.path), python/dipole would shadow the installed
    # package, which has no _core there: conftest.py takes the source tree off sys.path.
    installed = pathlib.Path(dipole.__file__).resolve().parent
    assert installed != (REPO / "python" / "dipole").resolve()
    assert (installed / "_core.pyi").is_file()


def test_the_sdist_is_self_contained(tmp_path):
    """python -m build --sdist python: the tarball carries the headers and CMake files the
    build needs (../include, ../io, ../cmake, the generated model headers' sources)."""
    import subprocess
    import sys
    import tarfile

    if not (REPO / "python" / "pyproject.toml").is_file():
        pytest.skip("no source tree next to the tests (an installed copy of them)")
    # From tmp_path: in the repository's root, its CMake build/ directory would be imported as a
    # namespace package in place of the PyPA `build` package.
    probe = subprocess.run([sys.executable, "-c", "import build.__main__"], cwd=tmp_path,
                           capture_output=True)
    if probe.returncode != 0:
        pytest.skip("the PyPA 'build' package is not installed (scripts/test-python installs it)")
    r = subprocess.run([sys.executable, "-m", "build", "--sdist", "--no-isolation", "--outdir",
                        str(tmp_path), str(REPO / "python")], capture_output=True, text=True,
                       cwd=tmp_path)
    assert r.returncode == 0, r.stderr[-2000:]
    (sdist,) = tmp_path.glob("dipole-*.tar.gz")
    with tarfile.open(sdist) as t:
        names = {n.split("/", 1)[1] for n in t.getnames() if "/" in n}
    for needed in ("cpp/include/dipole/version.hpp", "cpp/include/dipole/igrf.hpp",
                   "cpp/io/include/dipole/io/track_cli.hpp", "cpp/io/CMakeLists.txt",
                   "cpp/CMakeLists.txt", "cpp/cmake/dipoleWarnings.cmake", "src/module.cpp",
                   "CMakeLists.txt", "pyproject.toml", "dipole/__init__.py"):
        assert needed in names, needed
    with tarfile.open(sdist) as t:  # the files themselves, not links out of the tarball
        assert not [m.name for m in t.getmembers() if m.issym() or m.islnk()]
