#!/usr/bin/env python3
"""A stand-in for the authors' released code of [Xu18] on one documented difference
(corpus/PEER_DIFFERENCES.tsv): it splits every boundary singular curve of valence 4 at each of
its vertices, so a curve of k edges counts as k curves and its k - 1 inner vertices as nodes.

    split_boundary_curves.py HEXPROOF MESH OUT

Writes counts only (as an adapter around the released code would). No recipe below a tet
split has such a curve of two edges or more, so crosscheck must shrink the mesh itself.
"""
import json
import subprocess
import sys

hexproof, mesh, out = sys.argv[1:4]
run = subprocess.run([hexproof, "analyze", mesh, "--json", "-"], capture_output=True, text=True)
full = json.loads(run.stdout)
sing = full["singularities"]
curves, nodes = sing["curve_count"], sing["vertices"]
for c in sing["curves"]:
    if c["boundary"] and c["valence"] == 4 and len(c["edges"]) > 1:
        curves += len(c["edges"]) - 1
        nodes += len(c["edges"]) - (0 if c["closed"] else 1)
counts = {
    "mesh": {"hexes": full["mesh"]["hexes"]},
    "singularities": {"curve_count": curves, "vertices": nodes},
    "base_complex": {k: full["base_complex"][k] for k in ("components", "patches", "links")},
    "sheets": {"count": full["sheets"]["count"]},
}
with open(out, "w") as f:
    json.dump(counts, f, indent=1)
