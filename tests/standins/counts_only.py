#!/usr/bin/env python3
"""A counts-only "other implementation", as an adapter around a tool that reports numbers only.

    counts_only.py HEXPROOF MESH OUT [--off-by KEY]

Runs `HEXPROOF analyze MESH --json - --no-lists` and writes to OUT only what such an adapter
can know: hexes, singular curves and nodes, base-complex components, patches and links, and
sheets. No list, so hexproof compare matches nothing by sets and compares these counts only.
With --off-by KEY (e.g. singularities.curve_count) it adds one to that count: a planted bug.
"""
import json
import subprocess
import sys

hexproof, mesh, out = sys.argv[1:4]
run = subprocess.run([hexproof, "analyze", mesh, "--json", "-", "--no-lists"], capture_output=True, text=True)
full = json.loads(run.stdout)
counts = {
    "mesh": {"hexes": full["mesh"]["hexes"]},
    "singularities": {k: full["singularities"][k] for k in ("curve_count", "vertices")},
    "base_complex": {k: full["base_complex"][k] for k in ("components", "patches", "links")},
    "sheets": {"count": full["sheets"]["count"]},
}
if "--off-by" in sys.argv:
    section, key = sys.argv[sys.argv.index("--off-by") + 1].split(".")
    counts[section][key] += 1
with open(out, "w") as f:
    json.dump(counts, f, indent=1)
