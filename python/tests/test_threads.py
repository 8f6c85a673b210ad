"""Calls from several threads: the same results, and the GIL released while the C++ runs."""
import sys
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import dipole

ISS = ("1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927",
       "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537")

rng = np.random.default_rng(4)
POINTS = (rng.uniform(1950, 2030, 2000), rng.uniform(6500, 9000, 2000),
          rng.uniform(0, 180, 2000), rng.uniform(-180, 180, 2000))
TIMES = np.linspace(-5000.0, 5000.0, 2000)
UTC = np.datetime64("2008-09-20T12:00", "ns") + np.arange(2000) * np.timedelta64(3, "s")

CALLS = {
    "field": lambda: dipole.field("igrf", *POINTS),
    "field_dipole_geodetic": lambda: dipole.field("dipole", *POINTS, geodetic=True),
    "gradient": lambda: dipole.gradient("igrf", *POINTS),
    "orbit_field": lambda: np.hstack(dipole.orbit_field(TIMES, frame="ecef", rate=True)),
    "tle_states": lambda: np.hstack(dipole.tle_states(*ISS, UTC)),
    "track": lambda: dipole.track(UTC, *dipole.tle_states(*ISS, UTC), frame_in="teme",
                                  frame="orbit", rate=True).view(np.uint8),
    "satellite_track": lambda: dipole.Satellite.from_tle(*ISS).track(
        UTC, frame="body", attitude="orbit", rate=True,
        magnetometer=dipole.Magnetometer(noise_density=1e-9, bias=[1e-7, 0, 0])).view(np.uint8),
}


@pytest.mark.parametrize("name", CALLS)
def test_four_threads_give_the_single_thread_result(name):
    call = CALLS[name]
    expected = call()
    with ThreadPoolExecutor(4) as pool:
        results = [f.result() for f in [pool.submit(call) for _ in range(8)]]
    for r in results:
        assert np.array_equal(r, expected)


# Inputs already float64 (datetime64[ns]) and contiguous: the wrappers pass them to the C++
# without a numpy copy (which could release the GIL itself), so only the C++ can release it.
rng_big = np.random.default_rng(5)
BIG_POINTS = (np.full(50_000, 2025.0), rng_big.uniform(6500, 9000, 50_000),
              rng_big.uniform(0, 180, 50_000), rng_big.uniform(-180, 180, 50_000))
BIG_TIMES = np.linspace(-5e5, 5e5, 500_000)
BIG_UTC = np.datetime64("2008-09-20T12:00", "ns") + np.arange(50_000) * np.timedelta64(1, "s")
BIG = {
    "field": lambda: dipole.field("igrf", *BIG_POINTS),
    "orbit_field": lambda: dipole.orbit_field(BIG_TIMES, frame="eci", rate=True),
    "tle_states": lambda: dipole.tle_states(*ISS, BIG_UTC),
}


@pytest.mark.parametrize("name", BIG)
def test_the_gil_is_released_during_the_computation(name):
    # With a switch interval far longer than the test, a thread that holds the GIL keeps it
    # until it blocks or releases it. The worker calls dipole right after it starts, without
    # blocking, so the main thread (waiting in start()) can run before the worker records the
    # end of its call only if the call releases the GIL. If the call held it, "finished" would
    # always be set when the main thread looks: no attempt could see the call unfinished. With
    # the GIL released the main thread normally runs while the C++ does; the attempts only
    # cover a scheduler that wakes it late, and are not a timing.
    call = BIG[name]
    call()  # first use (the IGRF series) outside the observed calls
    old = sys.getswitchinterval()
    seen_unfinished = False
    for _attempt in range(5):
        finished = []
        worker = threading.Thread(target=lambda: (call(), finished.append(True)))
        sys.setswitchinterval(1000.0)
        try:
            worker.start()  # returns once the worker has started and let go of the GIL
            seen_unfinished = not finished
        finally:
            sys.setswitchinterval(old)
            worker.join()
        assert finished == [True]
        if seen_unfinished:
            break
    assert seen_unfinished
