#!/usr/bin/env python3
"""Mutation check of the test suite: plants each bug of tools/mutants/mutants.tsv, one at a time,
in a scratch copy of the source tree, rebuilds the test suites and runs them, and reports which
tests caught it. A mutant is *caught by a statement* when some property or hand-worked test
fails; the golden snapshot and peer-count tests are reported apart, since they only say that
something changed.

Run on demand, not in CI (each mutant rebuilds):
    tools/mutation_check.py [--only NAME,...] [--labels 'properties|reference'] [--exclude REGEX]

The unmutated tree is built and tested first; a test failing there is left out of every
mutant's list. RapidCheck runs with scripts/test.sh's fixed seed unless RC_PARAMS is set.
"""
import argparse
import csv
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

SNAPSHOT_TESTS = re.compile(r"^(golden|peer_counts)$")


def read_mutants(path):
    rows = []
    with open(path, newline="") as f:
        for row in csv.reader((line for line in f if not line.startswith("#")), delimiter="\t"):
            if row:
                name, file, find, replace, why = row
                rows.append(dict(name=name, file=file, find=find, replace=replace, why=why))
    return rows


def failing_names(build, labels, exclude):
    cmd = ["ctest", "--test-dir", build, "-j", str(os.cpu_count() or 2), "-L", labels, "--timeout", "600"]
    if exclude:
        cmd += ["-E", exclude]
    r = subprocess.run(cmd, capture_output=True, text=True)
    return sorted(set(m.group(1) for m in re.finditer(r"^\s*\d+ - (\S+) \(", r.stdout, re.M)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", default="", help="comma-separated mutant names")
    ap.add_argument("--labels", default="properties|reference|validators|constraints|interop",
                    help="ctest labels to run for each mutant (interop holds golden and peer_counts)")
    ap.add_argument("--exclude", default="", help="ctest -E regex of tests to leave out")
    ap.add_argument("--targets", default="hexproof reference_tests validator_tests property_tests constraint_tests",
                    help="what to rebuild for each mutant (the executables of the labels run)")
    args = ap.parse_args()
    os.environ.setdefault("RC_PARAMS", "seed=20261213 max_success=300")
    root = Path(__file__).resolve().parent.parent
    mutants = read_mutants(root / "tools/mutants/mutants.tsv")
    if args.only:
        wanted = set(args.only.split(","))
        mutants = [m for m in mutants if m["name"] in wanted]
    scratch = Path(tempfile.mkdtemp(prefix="hexproof-mutants-"))
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # so that the scratch copy is removed
    try:
        return run_all(root, scratch, mutants, args)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)  # the checkout itself is never touched


def run_all(root, scratch, mutants, args):
    src = scratch / "src"
    shutil.copytree(root, src, ignore=shutil.ignore_patterns(".git", "build*", "node_modules"))
    shared = root.parent / "shared"
    if shared.exists():
        os.symlink(shared, scratch / "shared")
    # The build folder sits inside the copy, as build/ does in a checkout, so with ccache's base
    # folder set the unchanged sources hit the cache of an ordinary scripts/test.sh build.
    build = src / "build"
    launcher = []
    if shutil.which("ccache"):
        os.environ["CCACHE_BASEDIR"] = str(scratch)
        launcher = ["-DCMAKE_C_COMPILER_LAUNCHER=ccache", "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"]
    subprocess.run(["cmake", "-S", src, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                    "-DHEXPROOF_WERROR=ON", "-DHEXPROOF_TESTS=ON", "-DHEXPROOF_EXPLORER=OFF", *launcher],
                   check=True, capture_output=True)
    build_cmd = ["cmake", "--build", build, "--target", *args.targets.split()]
    if subprocess.run(build_cmd, capture_output=True).returncode != 0:
        sys.exit("the unmutated tree does not build")
    baseline = set(failing_names(build, args.labels, args.exclude))
    if baseline:
        print("failing without any mutant (left out below): " + ", ".join(sorted(baseline)), flush=True)
    results = []
    for m in mutants:
        path = src / m["file"]
        original = path.read_text()
        if original.count(m["find"]) != 1:
            sys.exit(f"mutant {m['name']}: the text to find occurs {original.count(m['find'])} times in {m['file']}")
        path.write_text(original.replace(m["find"], m["replace"]))
        try:
            b = subprocess.run(build_cmd, capture_output=True, text=True)
            if b.returncode != 0:
                results.append((m["name"], "does not compile", []))
                continue
            failed = [t for t in failing_names(build, args.labels, args.exclude) if t not in baseline]
        finally:
            path.write_text(original)
        statements = [t for t in failed if not SNAPSHOT_TESTS.match(t)]
        verdict = "caught" if statements else ("caught by snapshot only" if failed else "NOT CAUGHT")
        results.append((m["name"], verdict, failed))
        print(f"{m['name']}: {verdict}: {', '.join(failed)}", flush=True)
    print()
    for name, verdict, failed in results:
        shown = ", ".join(failed[:8]) + (" ..." if len(failed) > 8 else "")
        print(f"| {name} | {verdict} | {shown} |")
    return 0 if all(v == "caught" for _, v, _ in results) else 1


if __name__ == "__main__":
    sys.exit(main())
