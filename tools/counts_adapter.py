#!/usr/bin/env python3
"""Adapter from a tool that reports counts only to the JSON hexproof compare reads.

    counts_adapter.py COUNTS.tsv MESH OUT.json

COUNTS.tsv has a header `file hexes components sheets bc_faces bc_edges singular_curves
singular_nodes` (tab-separated, the columns of the shared corpus's PEER_COUNTS.tsv, which holds
what the authors' released code of [Xu18] reports) and one row per mesh; the row whose `file`
ends with MESH's path is written to OUT.json in the report's keys. Keys the tool does not know
are left out, so hexproof compare does not compare them.
"""
import csv
import json
import sys

KEYS = {  # column -> (section, key) of docs/report.schema.json
    "hexes": ("mesh", "hexes"),
    "components": ("base_complex", "components"),
    "bc_faces": ("base_complex", "patches"),
    "bc_edges": ("base_complex", "links"),
    "singular_curves": ("singularities", "curve_count"),
    "singular_nodes": ("singularities", "vertices"),
    "sheets": ("sheets", "count"),
}

table, mesh, out = sys.argv[1:4]
with open(table, newline="") as f:
    rows = [r for r in csv.DictReader(f, delimiter="\t") if mesh.endswith(r["file"])]
if not rows:
    sys.exit(f"counts_adapter: no row of {table} for {mesh}")
report = {}
for column, (section, key) in KEYS.items():
    if rows[0].get(column, "") != "":
        report.setdefault(section, {})[key] = int(rows[0][column])
with open(out, "w") as f:
    json.dump(report, f, indent=1)
