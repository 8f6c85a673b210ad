#!/usr/bin/env python3
"""Mutation testing: applies each mutant of tests/mutants.txt to a scratch copy of the tree,
rebuilds, runs the tests, and reports whether some test fails (the mutant is killed).

Run through scripts/mutate, which installs what is needed. A mutant is a small textual change:
an exact text that must occur exactly once in its file, and its replacement. Each mutant names
the ctest entries most likely to kill it (a regex); those are built and run first, and only if
they all pass is the whole suite built and run, so the verdict is the whole suite's either way.

The unmutated tree is checked first on the same tests (the hint tests of the mutants
selected), and on the whole suite only before the first mutant that needs the whole suite.
Compiles go through ccache when it is installed (its base directory the scratch copy, so that
runs share their compiles).

--uncovered lists every header and source with logic (under include/, io/include/dipole/io,
apps/ and python/src) that no mutant touches; a file without logic (a generated table of
coefficients, a version number) is named on an 'exempt: PATH: why' line of the list instead.

Exit status: 0 when every mutant selected is killed (or, with --uncovered, no file is left
uncovered); 1 when one survives, is stale (its text is no longer in the file, or occurs twice)
or does not compile (or a file is uncovered); 2 for bad usage.
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time


class Mutant:
    def __init__(self, name, line):
        self.name = name
        self.line = line  # where it starts in the list, for messages
        self.file = None
        self.hint = None
        self.old = []
        self.new = []

    @property
    def old_text(self):
        return "\n".join(self.old)

    @property
    def new_text(self):
        return "\n".join(self.new)


# Where the files with logic live, and which of their files count (--uncovered).
COVERED_TREES = ["include", "io/include/dipole/io", "io/src", "apps", "python/src"]
COVERED_SUFFIXES = (".hpp", ".cpp", ".h", ".cc")


def parse_mutants(path, exempt=None):
    """The list format: '== name', then 'file: PATH', 'hint: REGEX', then the original lines
    each prefixed '- ' and the replacement lines each prefixed '+ ' (a lone '-' or '+' is an
    empty line). '#' starts a comment line outside a mutant's text. 'exempt: PATH: why' (outside
    a mutant) names a file without logic, which --uncovered then leaves out."""
    mutants = []
    current = None
    with open(path, encoding="utf-8") as f:
        for number, raw in enumerate(f, 1):
            line = raw.rstrip("\n")
            where = f"{path}:{number}"
            if line.startswith("exempt: "):
                file, _, why = line[8:].partition(":")
                if not why.strip():
                    sys.exit(f"mutate: {where}: 'exempt: PATH: why' needs its reason")
                if exempt is not None:
                    exempt[file.strip()] = why.strip()
                current = None
                continue
            if line.startswith("== "):
                current = Mutant(line[3:].strip(), where)
                if any(m.name == current.name for m in mutants):
                    sys.exit(f"mutate: {where}: the name '{current.name}' is used twice")
                mutants.append(current)
            elif line.startswith("#") or not line.strip():
                continue
            elif current is None:
                sys.exit(f"mutate: {where}: text before the first '== name' line")
            elif line.startswith("file: "):
                current.file = line[6:].strip()
            elif line.startswith("hint: "):
                current.hint = line[6:].strip()
            elif line == "-" or line.startswith("- "):
                current.old.append(line[2:])
            elif line == "+" or line.startswith("+ "):
                current.new.append(line[2:])
            else:
                sys.exit(f"mutate: {where}: expected 'file:', 'hint:', '- ' or '+ ', got {line!r}")
    for m in mutants:
        if not m.file or not m.old or m.hint is None:
            sys.exit(f"mutate: {m.line}: mutant '{m.name}' needs file:, hint: and '- ' lines")
        if m.old_text == m.new_text:
            sys.exit(f"mutate: {m.line}: mutant '{m.name}' changes nothing")
    return mutants


def run(cmd, cwd, log, env=None):
    """Runs cmd, appending its output to log; returns the exit status."""
    with open(log, "a", encoding="utf-8") as out:
        out.write(f"\n$ {' '.join(cmd)}\n")
        out.flush()
        return subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, env=env).returncode


def tests_and_targets(build, regex):
    """The ctest entries matching regex and the build targets (executables) they run."""
    show = subprocess.run(["ctest", "--test-dir", build, "-R", regex, "--show-only=json-v1"],
                          capture_output=True, text=True, check=True)
    # ctest may print its notes on unbuilt executables before the JSON.
    text = show.stdout[show.stdout.find("{"):] if "{" in show.stdout else "{}"
    tests = json.loads(text).get("tests", [])
    targets = set()
    for t in tests:
        # A Catch2 executable not built yet stands as one placeholder test named after it.
        placeholder = re.match(r"(.+)_NOT_BUILT(?:-[0-9a-f]+)?$", t["name"])
        if placeholder:
            targets.add(placeholder.group(1))
        # The test's program, and any program of the build it is handed (a script's tool).
        for arg in t.get("command") or []:
            if arg.startswith(build + os.sep) and os.path.isfile(arg) and os.access(arg, os.X_OK):
                targets.add(os.path.relpath(arg, build))
    return [t["name"] for t in tests], sorted(targets)


def uncovered_files(root, mutants, exempt):
    """The files with logic that no mutant touches and no exempt line names."""
    touched = {m.file for m in mutants}
    left = []
    for tree in COVERED_TREES:
        for base, dirs, files in os.walk(os.path.join(root, tree)):
            dirs.sort()
            for name in sorted(files):
                rel = os.path.relpath(os.path.join(base, name), root)
                if name.endswith(COVERED_SUFFIXES) and rel not in touched and rel not in exempt:
                    left.append(rel)
    return left


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--list", default="tests/mutants.txt", help="the mutant list")
    parser.add_argument("--only", action="append", default=[],
                        help="run only mutants whose name matches this regex (repeatable)")
    parser.add_argument("--jobs", type=int, default=2, help="build and ctest jobs [2]")
    parser.add_argument("--keep", action="store_true", help="keep the scratch copy")
    parser.add_argument("--check", action="store_true",
                        help="only check that every mutant applies to the tree (no builds)")
    parser.add_argument("--uncovered", action="store_true",
                        help="list the files with logic that no mutant touches (no builds)")
    args = parser.parse_args()

    root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
    exempt = {}
    mutants = parse_mutants(os.path.join(root, args.list), exempt)
    if args.uncovered:
        gone = [f for f in exempt if not os.path.isfile(os.path.join(root, f))]
        for f in gone:
            print(f"mutate: exempt file {f} does not exist", file=sys.stderr)
        left = uncovered_files(root, mutants, exempt)
        for f in left:
            print(f)
        return 1 if left or gone else 0
    if args.only:
        mutants = [m for m in mutants if any(re.search(p, m.name) for p in args.only)]
        if not mutants:
            print(f"mutate: no mutant matches {args.only}", file=sys.stderr)
            return 2

    # Every mutant must apply to the tree as it is: a stale one would otherwise look killed.
    stale = []
    for m in mutants:
        try:
            with open(os.path.join(root, m.file), encoding="utf-8") as f:
                count = f.read().count(m.old_text)
        except OSError as e:
            count = -1
            print(f"mutate: {m.name}: {e}", file=sys.stderr)
        if count != 1:
            stale.append(m.name)
            print(f"mutate: {m.name}: its text occurs {max(count, 0)} times in {m.file} "
                  "(it must occur exactly once)", file=sys.stderr)
    if stale:
        return 1
    if args.check:
        print(f"mutate: all {len(mutants)} mutants apply")
        return 0

    scratch = tempfile.mkdtemp(prefix="dipole-mutate-")
    src = os.path.join(scratch, "src")
    # The build inside the copy, at the depth of build/<preset> in a checkout: with ccache's base
    # directory above both, the copy's compiles and a checkout's share their cache entries.
    build = os.path.join(src, "build", "mutate")
    log = os.path.join(scratch, "mutate.log")
    ignore = shutil.ignore_patterns("build", ".git", "__pycache__", "field.csv")
    shutil.copytree(root, src, ignore=ignore, symlinks=True)
    # The tests find ../shared beside the tree's root: give the copy the same neighbour.
    shared = os.path.join(os.path.dirname(root), "shared")
    if os.path.isdir(shared):
        os.symlink(shared, os.path.join(scratch, "shared"))
    # The checkout's Python venv (scripts/test makes it), copied: without one the copy's
    # python_tests is skipped, and a mutant only Python's tests can see would survive. A copy,
    # not a link: the tests reinstall the package, from the mutated sources, into their venv.
    venv = os.path.join(root, "build", "python-venv")
    if os.path.isdir(venv):
        shutil.copytree(venv, os.path.join(src, "build", "python-venv"), symlinks=True)
    else:
        print("mutate: no build/python-venv (scripts/test makes it): python_tests is skipped, "
              "and the Python mutants survive", file=sys.stderr)
    env = dict(os.environ, CTEST_OUTPUT_ON_FAILURE="0")
    print(f"mutate: {len(mutants)} mutants; scratch copy {scratch}, log {log}", file=sys.stderr)

    configure = ["cmake", "-S", src, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release"]
    if shutil.which("ccache"):
        configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        env.setdefault("CCACHE_NOHASHDIR", "true")
        if not scratch.startswith(env.get("CCACHE_BASEDIR", "//").rstrip("/") + os.sep):
            env["CCACHE_BASEDIR"] = scratch
    if run(configure, scratch, log, env):
        print(f"mutate: the unmutated tree does not configure; see {log}", file=sys.stderr)
        return 1
    # The unmutated tree built whole first: until an area's program is built, ctest lists it as
    # one placeholder named after the area (test_core_NOT_BUILT-...), which a hint naming a
    # file's cases (test_frames) cannot match.
    if run(["cmake", "--build", build, "-j", str(args.jobs)], scratch, log, env):
        print(f"mutate: the unmutated tree does not build; see {log}", file=sys.stderr)
        return 1
    # The unmutated tree on the selected mutants' hint tests (the whole suite: lazily, below).
    # (ctest's regular expressions have no (?:...); '|' binds loosest, so plain joining is one
    # alternation of every hint.)
    hints = "|".join(dict.fromkeys(m.hint for m in mutants if m.hint))
    if hints:
        names, targets = tests_and_targets(build, hints)
        if not names:
            print(f"mutate: no test matches the hints {hints}", file=sys.stderr)
            return 1
        if (targets and run(["cmake", "--build", build, "-j", str(args.jobs), "--target", *targets],
                            scratch, log, env)) or run(
                ["ctest", "--test-dir", build, "-j", str(args.jobs), "-R", hints], scratch, log, env):
            print(f"mutate: the unmutated tree fails its hint tests; see {log}", file=sys.stderr)
            return 1
    suite_checked = False

    def check_suite():
        if run(["cmake", "--build", build, "-j", str(args.jobs)], scratch, log, env):
            print(f"mutate: the unmutated tree does not build; see {log}", file=sys.stderr)
            return False
        if run(["ctest", "--test-dir", build, "-j", str(args.jobs)], scratch, log, env):
            print(f"mutate: the unmutated tree fails its tests; see {log}", file=sys.stderr)
            return False
        return True

    rows = []
    for m in mutants:
        path = os.path.join(src, m.file)
        with open(path, encoding="utf-8") as f:
            original = f.read()
        with open(path, "w", encoding="utf-8") as f:
            f.write(original.replace(m.old_text, m.new_text, 1))
        start = time.monotonic()
        verdict, by = "survived", ""
        try:
            names, targets = tests_and_targets(build, m.hint) if m.hint else ([], [])
            stages = []
            if names:
                stages.append((["cmake", "--build", build, "-j", str(args.jobs), "--target",
                                *targets] if targets else None, m.hint))
            stages.append((["cmake", "--build", build, "-j", str(args.jobs)], None))
            for build_cmd, regex in stages:
                if regex is None and not suite_checked:  # the whole suite, unmutated, first
                    with open(path, "w", encoding="utf-8") as f:
                        f.write(original)
                    if not check_suite():
                        return 1
                    suite_checked = True
                    with open(path, "w", encoding="utf-8") as f:
                        f.write(original.replace(m.old_text, m.new_text, 1))
                if build_cmd and run(build_cmd, scratch, log, env):
                    verdict, by = "no-compile", ""
                    break
                ctest = ["ctest", "--test-dir", build, "-j", str(args.jobs), "--no-tests=error"]
                if regex:
                    ctest += ["-R", regex]
                if run(ctest, scratch, log, env):
                    failed = os.path.join(build, "Testing", "Temporary", "LastTestsFailed.log")
                    with open(failed, encoding="utf-8") as f:
                        first = [ln.split(":", 1)[1].strip() for ln in f if ":" in ln]
                    verdict = "killed"
                    by = first[0] if first else "?"
                    if len(first) > 1:
                        by += f" (+{len(first) - 1})"
                    break
        finally:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original)
        seconds = time.monotonic() - start
        rows.append((m.name, m.file, verdict, by, seconds))
        print(f"mutate: {m.name}: {verdict} {by} ({seconds:.0f} s)", file=sys.stderr)

    print("| mutant | file | verdict | first failing test | s |")
    print("|---|---|---|---|---|")
    for name, file, verdict, by, seconds in rows:
        print(f"| {name} | {file} | {verdict} | {by} | {seconds:.0f} |")
    killed = sum(1 for r in rows if r[2] == "killed")
    print(f"\n{killed} of {len(rows)} mutants killed")
    if not args.keep:
        shutil.rmtree(scratch, ignore_errors=True)
    else:
        print(f"mutate: kept {scratch}", file=sys.stderr)
    return 0 if killed == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
