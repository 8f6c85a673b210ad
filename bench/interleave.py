#!/usr/bin/env python3
"""Runs whole-process commands interleaved (A B C A B C ...) and prints each one's median wall
and CPU time, and the ratios of the medians against the first command.

On a shared machine the load drifts during a measurement: running the commands one after the
other in rounds exposes every command to the same drift, so the ratio of their medians is
meaningful even when the absolute times are not. The load average is printed with the result.

usage: bench/interleave.py [--runs N] [--warmup W] [--json FILE] [--label NAME] -- CMD ...
  each CMD is one argument, split like a shell command line (no shell is run; stdout goes to
  /dev/null unless the command names its own output file).
"""
import argparse
import json
import os
import shlex
import statistics
import subprocess
import sys
import time


def run_once(argv):
    start = time.perf_counter()
    with open(os.devnull, "wb") as null:
        proc = subprocess.Popen(argv, stdout=null)
        _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        sys.exit(f"interleave.py: '{shlex.join(argv)}' exited with status {proc.returncode}")
    return wall, usage.ru_utime + usage.ru_stime


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=21)
    ap.add_argument("--warmup", type=int, default=2)
    ap.add_argument("--json")
    ap.add_argument("--label", action="append", default=[],
                    help="a short name per command, in order")
    ap.add_argument("commands", nargs="+")
    a = ap.parse_args()
    cmds = [shlex.split(c) for c in a.commands]
    labels = a.label + [c for c in a.commands[len(a.label):]]
    load_start = os.getloadavg()
    for _ in range(a.warmup):
        for c in cmds:
            run_once(c)
    walls = [[] for _ in cmds]
    cpus = [[] for _ in cmds]
    for _ in range(a.runs):
        for i, c in enumerate(cmds):
            w, u = run_once(c)
            walls[i].append(w)
            cpus[i].append(u)
    load_end = os.getloadavg()
    res = []
    for i, c in enumerate(a.commands):
        res.append({"label": labels[i], "command": c,
                    "wall_median_s": statistics.median(walls[i]),
                    "cpu_median_s": statistics.median(cpus[i]),
                    "wall_min_s": min(walls[i]), "walls_s": walls[i], "cpus_s": cpus[i]})
    base = res[0]
    print(f"load average {load_start[0]:.2f} at the start, {load_end[0]:.2f} at the end; "
          f"{a.runs} interleaved rounds, medians")
    print("| command | wall median | CPU (user+sys) median | wall ratio vs first | CPU ratio |")
    print("|---|---:|---:|---:|---:|")
    for r in res:
        print(f"| `{r['label']}` | {r['wall_median_s'] * 1e3:.1f} ms | "
              f"{r['cpu_median_s'] * 1e3:.1f} ms | "
              f"{base['wall_median_s'] / r['wall_median_s']:.2f}x | "
              f"{base['cpu_median_s'] / r['cpu_median_s']:.2f}x |")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"load_start": load_start, "load_end": load_end, "results": res}, f,
                      indent=1)


if __name__ == "__main__":
    main()
