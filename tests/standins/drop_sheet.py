#!/usr/bin/env python3
"""A deliberately broken "other implementation": drops the last base-complex sheet whenever
there are more than 3.

    drop_sheet.py HEXPROOF MESH OUT
"""
import json
import subprocess
import sys

hexproof, mesh, out = sys.argv[1:4]
subprocess.run([hexproof, "analyze", mesh, "--json", out], stdout=subprocess.DEVNULL, check=False)
with open(out) as f:
    report = json.load(f)
sheets = report.get("sheets", {})
if sheets.get("count", 0) > 3:
    sheets["count"] -= 1
    sheets["list"] = sheets["list"][:-1]
with open(out, "w") as f:
    json.dump(report, f)
