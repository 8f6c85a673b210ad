"""examples/constellation.py's throughput with 1 and 2 Dask workers (a LocalCluster each), in
one run, interleaved: samples per second and the ratio. Not a test: numbers depend on the
machine (2 shared cores here).

Usage: python bench/constellation_workers.py [--rounds N] [constellation flags...]
in a venv with the package (pip install ./python), dask[distributed] and pyarrow. Extra
flags go to the example (default: its own constellation, 12 x 20 satellites over a day at
60 s). The time includes the cluster's start and the Parquet write.
"""
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "constellation.py"


def main(argv):
    rounds = 3
    if argv[:1] == ["--rounds"]:
        rounds, argv = int(argv[1]), argv[2:]
    times = {1: [], 2: []}
    samples = None
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(rounds):
            for workers in (1, 2):
                out = pathlib.Path(tmp) / f"w{workers}.parquet"
                began = time.perf_counter()
                r = subprocess.run([sys.executable, str(EXAMPLE), *argv, "--workers",
                                    str(workers), "--out", str(out)], capture_output=True,
                                   text=True)
                times[workers].append(time.perf_counter() - began)
                if r.returncode != 0:
                    sys.exit(r.stderr)
                samples = int(r.stderr.split(" samples")[0].split()[-1])
    m1, m2 = statistics.median(times[1]), statistics.median(times[2])
    print(f"| workers | wall (median of {rounds}) | samples/s |")
    print("|---:|---:|---:|")
    for w, m in ((1, m1), (2, m2)):
        print(f"| {w} | {m:.2f} s | {samples / m:.0f} |")
    print(f"\n2 workers against 1: {m1 / m2:.2f}x ({samples} samples, process start included)")


if __name__ == "__main__":
    main(sys.argv[1:])
