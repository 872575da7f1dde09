#!/usr/bin/env python3
"""Mutation check of the test suite: plants each bug of tools/mutants/mutants.tsv, one at a time,
in a scratch copy of the source tree, rebuilds the test suites and runs them, and reports which
tests caught it. A mutant is *caught by a statement* when some property or hand-worked test
fails; the golden snapshot and peer-count tests are reported apart, each in a column of its own
(fails, passes, or not run when the labels and exclusions leave it out), since they only say
that something changed.

Run on demand, not in CI (each mutant rebuilds):
    tools/mutation_check.py [--only NAME,...] [--labels 'properties|reference'] [--exclude REGEX]
                            [--crosscheck-cases N] [--crosscheck-seed S] [--scratch DIR] [--jobs N]

With --crosscheck-cases N > 0 each mutant is also looked for by `hexproof crosscheck`: the
unmutated hexproof checks the mutated `hexproof analyze {mesh} --json {out}` on N cases, and the
case where it first disagrees and the hexes of its shrunk mesh are reported.

The unmutated tree is built and tested first; a test failing there is left out of every
mutant's list. RapidCheck runs with scripts/test.sh's fixed seed unless RC_PARAMS is set.
"""
import argparse
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

SNAPSHOT_TESTS = re.compile(r"^(golden|peer_counts)$")
JOBS = 2  # build and test jobs (--jobs): the machine is shared


def read_mutants(path):
    rows = []
    with open(path, newline="") as f:
        for row in csv.reader((line for line in f if not line.startswith("#")), delimiter="\t"):
            if row:
                name, file, find, replace, why = row
                rows.append(dict(name=name, file=file, find=find, replace=replace, why=why))
    return rows


def selected_names(build, labels, exclude):
    """The tests a run with these labels and exclusions holds (ctest -N)."""
    cmd = ["ctest", "--test-dir", build, "-N", "-L", labels] + (["-E", exclude] if exclude else [])
    r = subprocess.run(cmd, capture_output=True, text=True)
    return set(re.findall(r"^\s*Test\s+#\d+: (\S+)", r.stdout, re.M))


def snapshot_cell(name, failed, selected, baseline):
    """What the golden or peer_counts column says for one mutant."""
    if name not in selected:
        return "not run"
    if name in baseline:
        return "fails without a mutant"
    return "fails" if name in failed else "passes"


def failing_names(build, labels, exclude):
    cmd = ["ctest", "--test-dir", build, "-j", str(JOBS), "-L", labels, "--timeout", "600"]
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
    ap.add_argument("--crosscheck-cases", type=int, default=0,
                    help="also run hexproof crosscheck on this many cases per mutant (0: not at all)")
    ap.add_argument("--crosscheck-seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2, help="parallel build and test jobs (default 2)")
    ap.add_argument("--scratch", default="",
                    help="folder for the scratch copy and its build (default: a fresh temporary folder); "
                         "emptied first and removed at the end")
    args = ap.parse_args()
    os.environ.setdefault("RC_PARAMS", "seed=20261213 max_success=300")
    global JOBS
    JOBS = max(1, args.jobs)
    root = Path(__file__).resolve().parent.parent
    mutants = read_mutants(root / "tools/mutants/mutants.tsv")
    if args.only:
        wanted = args.only.split(",")  # run in the order given
        mutants = sorted((m for m in mutants if m["name"] in wanted), key=lambda m: wanted.index(m["name"]))
    if args.scratch:
        scratch = Path(args.scratch).resolve()
        shutil.rmtree(scratch, ignore_errors=True)
        scratch.mkdir(parents=True)
    else:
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
    targets = args.targets.split()
    if args.crosscheck_cases > 0 and "hexproof" not in targets:
        targets.append("hexproof")
    build_cmd = ["cmake", "--build", build, "-j", str(JOBS), "--target", *targets]
    if subprocess.run(build_cmd, capture_output=True).returncode != 0:
        sys.exit("the unmutated tree does not build")
    # crosscheck runs from an unmutated copy of the binary against each mutated one.
    reference_binary = scratch / "hexproof-unmutated"
    if args.crosscheck_cases > 0:
        shutil.copy2(build / "hexproof", reference_binary)
    baseline = set(failing_names(build, args.labels, args.exclude)) if args.labels else set()
    selected = selected_names(build, args.labels, args.exclude) if args.labels else set()
    if baseline:
        print("failing without any mutant (left out below): " + ", ".join(sorted(baseline)), flush=True)
    results = []
    for m in mutants:
        path = src / m["file"]
        original = path.read_text()
        if original.count(m["find"]) != 1:
            print(f"{m['name']}: the text to find occurs {original.count(m['find'])} times in {m['file']}", flush=True)
            results.append((m["name"], "does not apply", [], ["not run", "not run"], "not run"))
            continue
        path.write_text(original.replace(m["find"], m["replace"]))
        try:
            b = subprocess.run(build_cmd, capture_output=True, text=True)
            if b.returncode != 0:
                results.append((m["name"], "does not compile", [], ["not run", "not run"], "not run"))
                continue
            failed = []
            if args.labels:
                failed = [t for t in failing_names(build, args.labels, args.exclude) if t not in baseline]
            found = crosscheck(reference_binary, build / "hexproof", scratch / ("crosscheck-" + m["name"]), args)
        finally:
            path.write_text(original)
        statements = [t for t in failed if not SNAPSHOT_TESTS.match(t)]
        snapshots = [snapshot_cell(t, failed, selected, baseline) for t in ("golden", "peer_counts")]
        verdict = "caught" if statements else ("caught by snapshot only" if failed else "NOT CAUGHT")
        if not args.labels:
            verdict = "caught by crosscheck" if found.startswith("case") else "NOT CAUGHT by crosscheck"
        results.append((m["name"], verdict, statements, snapshots, found))
        print(f"{m['name']}: {verdict}: {', '.join(failed)}; crosscheck: {found}", flush=True)
    print()
    print("| mutant | verdict | failing tests (statements) | golden | peer_counts | crosscheck |")
    print("|---|---|---|---|---|---|")
    for name, verdict, statements, snapshots, found in results:
        shown = ", ".join(statements[:8]) + (" ..." if len(statements) > 8 else "")
        print(f"| {name} | {verdict} | {shown} | {snapshots[0]} | {snapshots[1]} | {found} |")
    return 0 if all(r[1] in ("caught", "caught by crosscheck") for r in results) else 1


def crosscheck(reference_binary, mutated_binary, out, args):
    """Where hexproof crosscheck first finds the mutant: 'case K of N (H hexes, shrunk to S)'."""
    if args.crosscheck_cases <= 0:
        return "not run"
    impl = f"{mutated_binary} analyze {{mesh}} --json {{out}}"
    r = subprocess.run([str(reference_binary), "crosscheck", "--impl", impl, "--cases", str(args.crosscheck_cases),
                        "--seed", str(args.crosscheck_seed), "--out", str(out), "--quiet"],
                       capture_output=True, text=True)
    if r.returncode == 0:
        return f"not found in {args.crosscheck_cases} cases (seed {args.crosscheck_seed})"
    summaries = sorted(out.glob("case-*/summary.json"))
    if r.returncode != 1 or not summaries:
        return f"crosscheck ended with {r.returncode}: {r.stderr.strip()[:200]}"
    s = json.loads(summaries[0].read_text())
    return (f"case {s['cases'][0]} of {args.crosscheck_cases} ({s['first_hexes']} hexes, shrunk to "
            f"{s['shrunk_hexes']}; {s['outcome']})")


if __name__ == "__main__":
    sys.exit(main())
