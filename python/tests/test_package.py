"""The package's metadata: version, stubs, the public signatures the issue names."""
import importlib.metadata
import inspect
import pathlib
import re

import dipole
from conftest import REPO, run_app


def test_version_is_the_cpp_version():
    text = (REPO / "include/dipole/version.hpp").read_text()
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
    for name in ("orbit_field", "field", "tle_states", "gp_states", "read_gp"):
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
    assert list(sig.parameters) == ["model", "year", "radius_km", "colat_deg", "elon_deg",
                                    "geodetic", "max_degree"]
    assert sig.parameters["geodetic"].kind == inspect.Parameter.KEYWORD_ONLY
    assert list(inspect.signature(dipole.tle_states).parameters) == ["line1", "line2", "utc"]
    for f in (dipole.orbit_field, dipole.field, dipole.tle_states):
        assert "[" in f.__doc__  # units in brackets, e.g. [T], [nT], [km]
