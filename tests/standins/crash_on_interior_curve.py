#!/usr/bin/env python3
"""A stand-in "other implementation" that crashes: a segmentation fault (it kills itself with
SIGSEGV) whenever the mesh has a singular curve inside, and hexproof's own report otherwise.

    crash_on_interior_curve.py HEXPROOF MESH OUT

crosscheck must report the crash as a failure and shrink it like a disagreement.
"""
import json
import os
import signal
import subprocess
import sys

hexproof, mesh, out = sys.argv[1:4]
subprocess.run([hexproof, "analyze", mesh, "--json", out], stdout=subprocess.DEVNULL, check=False)
with open(out) as f:
    report = json.load(f)
if any(not c.get("boundary", True) for c in report.get("singularities", {}).get("curves", [])):
    os.kill(os.getpid(), signal.SIGSEGV)
