#!/usr/bin/env python3
"""A deliberately broken "other implementation" for testing hexproof crosscheck.

    all_edges_regular.py HEXPROOF MESH OUT

Runs `HEXPROOF analyze MESH --json OUT` and then counts every edge of every sheet as regular
in the constraints' sheet list (as a wrong ideal valence would): only meshes with an edge
whose valence is not the ideal one show it, so a box agrees and an extruded 3-fan does not.
"""
import json
import subprocess
import sys

hexproof, mesh, out = sys.argv[1:4]
subprocess.run([hexproof, "analyze", mesh, "--json", out], stdout=subprocess.DEVNULL, check=False)
with open(out) as f:
    report = json.load(f)
for sheet in report.get("constraints", {}).get("sheets", []):
    sheet["regular_edges"] = sheet["edges"]
with open(out, "w") as f:
    json.dump(report, f)
