#!/usr/bin/env python3
"""A deliberately broken "other implementation" for testing hexproof crosscheck.

    merge_crossing_faces.py HEXPROOF MESH OUT

Runs `HEXPROOF analyze MESH --json OUT` and then draws each self-crossing visit of a sheet as
one dual face instead of one per direction: every dual surface loses one face per crossing.
Only meshes with a self-intersecting sheet (a revolved square with a quarter turn, some
tet-splits) show it; no count outside the dual surfaces changes.
"""
import json
import subprocess
import sys

hexproof, mesh, out = sys.argv[1:4]
subprocess.run([hexproof, "analyze", mesh, "--json", out], stdout=subprocess.DEVNULL, check=False)
with open(out) as f:
    report = json.load(f)
for surface in report.get("dual_surfaces", {}).get("list", []):
    surface["faces"] -= surface.get("crossings", 0)
with open(out, "w") as f:
    json.dump(report, f)
