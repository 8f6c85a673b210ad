"""The Markdown table of scripts/embedded --table: from the images in build/embedded-{Os,O2},
their linker output, GCC's call-graph files (-fcallgraph-info=su) and the QEMU runs of
scripts/embedded (painted-stack lines, instruction-trace marks in WORK)."""
import argparse
import os
import re
import subprocess

LEVELS = ["Os", "O2"]
PARTS = [("none", "start-up, output, stack paint (the baseline)"),
         ("dipole", "orbit-frame dipole + unit vector (float)"),
         ("igrf", "IGRF-14, full table (float model)"),
         ("igrf_flight", "IGRF-14, flight set: 2025 + SV (float model)"),
         ("sgp4", "TLE parsing + SGP4/SDP4 (double)"),
         ("magnetometer", "magnetometer with noise and drift (float; noise in double)"),
         ("wmm", "WMM2025: one epoch + SV (float model)"),
         ("gradient", "IGRF-14, full table, field and analytic gradient (float model)"),
         ("all", "all of the above")]
FLASH = {".vectors", ".text", ".ARM.extab", ".ARM.exidx", ".init_array", ".data"}
RAM = {".data", ".bss"}
TABLES = [("IGRF-14 full table", r"igrf14_values_nT"),
          ("IGRF flight set (2 columns)", r"flight_values_nT"),
          ("IGRF row index (kind, n, m)", r"igrf14_(kind|degree|order)"),
          ("WMM2025 table (2025.0 + SV)", r"wmm2025_values_nT"),
          ("WMM2025 row index (kind, n, m)", r"wmm2025_(kind|degree|order)"),
          ("IGRF folding factors", r"igrf_factors<.*>::(prototype|scatter_of)"),
          ("IGRF gradient layout factors", r"igrf_factors<.*>::grad_prototype")]
# The evaluations between consecutive count_mark() calls, in main.cpp's order (None: a gap
# between groups, not an evaluation).
INTERVALS = ["overhead", None, "dipole field_O (1 sample)", "unit_vector",
             None, "IGRF rebuild, degree 13", "IGRF field_E, degree 13",
             None, "IGRF rebuild, degree 6", "IGRF field_E, degree 6",
             None, "IGRF flight rebuild, degree 13", "IGRF flight field_E, degree 13",
             None, "IGRF flight rebuild, degree 6", "IGRF flight field_E, degree 6",
             None, "TLE parse + SGP4 init, ISS", "SGP4 propagate, ISS (1440 min)",
             None, "TLE parse + SDP4 init, Molniya", "SDP4 propagate, Molniya (1440 min)",
             None, "magnetometer measure_S + advance, noisy (float)",
             None, "WMM rebuild, degree 12", "WMM field_E, degree 12",
             None, "WMM rebuild, degree 6", "WMM field_E, degree 6",
             None, "IGRF field_E, degree 13 (gradient part)",
             "IGRF field_and_gradient_E, degree 13"]


def sections(img):
    out = subprocess.run(["arm-none-eabi-size", "-A", img], check=True, capture_output=True,
                         text=True).stdout
    sec = {}
    for line in out.splitlines():
        f = line.split()
        if len(f) >= 2 and f[0].startswith(".") and f[1].isdigit():
            sec[f[0]] = int(f[1])
    return (sum(v for k, v in sec.items() if k in FLASH),
            sum(v for k, v in sec.items() if k in RAM))


def table_bytes(img):
    out = subprocess.run(["arm-none-eabi-nm", "-S", "-C", img], check=True, capture_output=True,
                         text=True).stdout
    sizes = {name: 0 for name, _ in TABLES}
    for line in out.splitlines():
        f = line.split(maxsplit=3)
        if len(f) < 4:
            continue
        for name, pat in TABLES:
            if re.search(pat, f[3]):
                sizes[name] += int(f[1], 16)
    return sizes


def painted_stack(path):
    st = {}
    with open(path) as f:
        for line in f:
            w = line.split()
            if w[:1] == ["stack"]:
                st[w[1]] = int(w[2])
    return st


def static_stack(build, target):
    """Deepest chain of our own frames (GCC's -fcallgraph-info=su), from each run_* function.
    Library functions without call-graph information (libm, libgcc's soft double) count 0."""
    frames, edges = {}, {}
    d = os.path.join(build, "CMakeFiles", f"{target}.dir")
    for ci in ("main.cpp.ci", "startup.cpp.ci"):
        with open(os.path.join(d, ci)) as f:
            for line in f:
                m = re.match(r'node: \{ title: "([^"]+)" label: "(.*?)"', line)
                if m:
                    b = re.search(r"\\n(\d+) bytes \((static|dynamic[^)]*)\)", m.group(2))
                    frames[m.group(1)] = int(b.group(1)) if b else 0
                    continue
                m = re.match(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"', line)
                if m:
                    edges.setdefault(m.group(1), set()).add(m.group(2))
    memo = {}

    def depth(n, seen=()):
        if n in memo:
            return memo[n]
        if n in seen:
            raise SystemExit(f"embedded_table: recursion through {n}")
        best = max((depth(c, seen + (n,)) for c in edges.get(n, ())), default=0)
        memo[n] = frames.get(n, 0) + best
        return memo[n]

    roots = {}
    for n in frames:
        for part, fn in (("dipole", "run_dipole"), ("igrf", "run_sh_field"),
                         ("sgp4", "run_sgp4"), ("magnetometer", "run_magnetometer"),
                         ("gradient", "run_gradient")):
            if fn in n:
                roots[part] = max(roots.get(part, 0), depth(n))
    return roots


def counts(work, lv):
    with open(os.path.join(work, f"marks-{lv}.txt")) as f:
        marks = [int(x) for x in f.read().split()]
    if len(marks) != len(INTERVALS) + 1:
        raise SystemExit(f"embedded_table: {len(marks)} marks in the -{lv} trace, "
                         f"{len(INTERVALS) + 1} expected")
    raw = [b - a for a, b in zip(marks, marks[1:])]
    overhead = raw[0]
    return {name: n - overhead for name, n in zip(INTERVALS, raw) if name and name != "overhead"}


def main():
    ap = argparse.ArgumentParser()
    for a in ("work", "qemu", "gcc", "newlib", "plugin"):
        ap.add_argument("--" + a, required=True)
    args = ap.parse_args()
    size = {lv: {p: sections(f"build/embedded-{lv}/embedded_{p}") for p, _ in PARTS}
            for lv in LEVELS}
    stack = {lv: painted_stack(os.path.join(args.work, f"{lv}-all.txt")) for lv in LEVELS}
    static = {lv: static_stack(f"build/embedded-{lv}", "embedded_all") for lv in LEVELS}
    print(f"Generated by `scripts/embedded --table` ({args.gcc}; newlib {args.newlib}; "
          f"{args.qemu}, `-M mps2-an386 -cpu cortex-m4`). Flags: `-mcpu=cortex-m4 "
          f"-mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb -fno-exceptions -fno-rtti`, "
          f"newlib-nano, `--gc-sections`.")
    print()
    print("**Flash and RAM** (bytes; flash = code + constants + .data's initial values, RAM = "
          ".data + .bss; a part's row is its image less the baseline image `none`, so it "
          "includes the libm and soft-double routines it pulls in):")
    print()
    print("| part | flash -Os | RAM -Os | flash -O2 | RAM -O2 |")
    print("|---|---:|---:|---:|---:|")
    for p, what in PARTS:
        cells = []
        for lv in LEVELS:
            fl, ram = size[lv][p]
            if p != "none":
                fl -= size[lv]["none"][0]
                ram -= size[lv]["none"][1]
            cells += [f"{fl}", f"{ram}"]
        label = f"`{p}`: {what}" + (" (whole image)" if p == "none" else "")
        print(f"| {label} | " + " | ".join(cells) + " |")
    print()
    tb = table_bytes("build/embedded-Os/embedded_all")
    print("**Coefficient tables** in flash (from the symbol sizes; the same at -Os and -O2; "
          "`long double` is `double` on this target, 8 bytes):")
    print()
    print("| table | bytes |")
    print("|---|---:|")
    for name, _ in TABLES:
        print(f"| {name} | {tb[name]} |")
    print()
    print("**Stack** (bytes): measured = deepest use of each part, found by painting the "
          "stack before it and scanning after it (includes libm, the soft-double routines and "
          "the program's own frames: `none` is the baseline); static = the deepest chain of "
          "frames GCC's `-fcallgraph-info=su` reports from the part's entry function, where "
          "library routines without that information count 0:")
    print()
    print("| part | measured -Os | static -Os | measured -O2 | static -O2 |")
    print("|---|---:|---:|---:|---:|")
    for p in ("none", "dipole", "igrf", "igrf_flight", "sgp4", "magnetometer", "wmm", "gradient"):
        # One template, run_sh_field, serves IGRF, its flight set and WMM2025.
        key = "igrf" if p in ("igrf_flight", "wmm") else p
        cells = []
        for lv in LEVELS:
            cells += [str(stack[lv].get(p, "")), str(static[lv].get(key, "")) if p != "none" else ""]
        print(f"| `{p}` | " + " | ".join(cells) + " |")
    print()
    plugin = ("QEMU's TCG plugins (libinsn.so) are not shipped by Debian's qemu-system-arm; "
              "instructions are counted from QEMU's own trace instead"
              if args.plugin == "none" else f"plugin {args.plugin} present; counted from the trace")
    print(f"**Instructions per evaluation** ({plugin}: `-singlestep -d exec,nochain` logs one "
          "line per executed instruction; the count is the lines between two calls of a marker "
          "function, less the marker's own). Instructions, not cycles: QEMU models no timing "
          "(a Cortex-M4 takes 1 cycle for most instructions, more for loads, divides, branches "
          "and flash wait states, so at 180 MHz 1e6 instructions are at least 5.6 ms):")
    print()
    c = {lv: counts(args.work, lv) for lv in LEVELS}
    print("| evaluation | instructions -Os | instructions -O2 |")
    print("|---|---:|---:|")
    for name in INTERVALS:
        if name and name != "overhead":
            print(f"| {name} | {c['Os'][name]} | {c['O2'][name]} |")
    field, both = "IGRF field_E, degree 13 (gradient part)", "IGRF field_and_gradient_E, degree 13"
    print()
    print("Field and gradient against the field alone at degree 13 (same point, same model): "
          + ", ".join(f"{c[lv][both] / c[lv][field]:.2f}x at -{lv}" for lv in LEVELS) + ".")


if __name__ == "__main__":
    main()
