#!/usr/bin/env python3
"""A deliberately broken "other implementation" for testing hexproof crosscheck.

    miscount_curves.py HEXPROOF MESH OUT

Runs `HEXPROOF analyze MESH --json OUT` and then miscounts one thing: when the mesh has at
least one singular curve inside (not on the boundary), it reports one curve more than there
are. Grids, polycubes without padding and revolved squares have boundary curves only and come
out right, so crosscheck must find a mesh with an interior singular curve (an extruded fan with
k != 4, a tet-split, a pillowed mesh) and shrink it.
"""
import json
import subprocess
import sys

hexproof, mesh, out = sys.argv[1:4]
subprocess.run([hexproof, "analyze", mesh, "--json", out], stdout=subprocess.DEVNULL, check=False)
with open(out) as f:
    report = json.load(f)
sing = report.get("singularities", {})
if any(not c.get("boundary", True) for c in sing.get("curves", [])):
    sing["curve_count"] += 1
with open(out, "w") as f:
    json.dump(report, f)
