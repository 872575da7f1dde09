#!/usr/bin/env python3
"""A short fuzz of Debian's Gmsh as an all-hex mesher (tools/gmsh_hex_mesher.sh), as in
docs/fuzzing-a-mesher.md: it must find at least one invalid output and name its cause.

    gmsh_fuzz.py HEXPROOF SOURCE_DIR WORK_DIR
"""
import shutil
import subprocess
import sys

hexproof, source, work = sys.argv[1:4]
if shutil.which("gmsh") is None:
    print("gmsh is not installed (scripts/deps.sh installs it)", file=sys.stderr)
    sys.exit(1)
shutil.rmtree(work, ignore_errors=True)
run = subprocess.run([hexproof, "fuzz", "--mesher", source + "/tools/gmsh_hex_mesher.sh {in} {out}", "--input",
                      "surface", "--cases", "2", "--seed", "1", "--timeout", "20", "--max-shrink-runs", "3",
                      "--out", work], capture_output=True, text=True, timeout=120)
print(run.stdout)
failures = []
if run.returncode != 1:
    failures.append(f"exit {run.returncode}, expected 1 (findings)")
if "FINDING invalid mesh: " not in run.stdout or "inverted_hex (" not in run.stdout:
    failures.append("no invalid output with inverted hexes")
if "likely causes: coincident_vertices (" not in run.stdout:
    failures.append("the cause (coincident vertices) is not named")
for f in failures:
    print("FAILED: " + f)
sys.exit(1 if failures else 0)
