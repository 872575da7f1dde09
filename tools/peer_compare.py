#!/usr/bin/env python3
"""Compare hexproof's structure counts with what the authors' released code reports.

usage: peer_compare.py HEXPROOF CORPUS_DIR [--explained FILE] [--markdown]

Runs `HEXPROOF analyze FILE --json -` on every file listed in CORPUS_DIR/PEER_COUNTS.tsv and
compares components, sheets, base-complex faces and edges, singular curves and singular
nodes. Differences listed in --explained (file, column, peer, ours, reason) are expected;
a row with column "refused" expects hexproof to refuse the file; a file refused for an
unstitched seam (the reason suggests --unglue) is analysed again with --unglue and compared
so; any other difference fails
(exit 1). Prints one row per file and a closing
'N passed, M failed' line.
"""
import csv
import json
import os
import subprocess
import sys

COLUMNS = ["components", "sheets", "bc_faces", "bc_edges", "singular_curves", "singular_nodes"]


def ours(report):
    return {
        "components": report["base_complex"]["components"],
        "sheets": report["sheets"]["count"],
        "bc_faces": report["base_complex"]["patches"],
        "bc_edges": report["base_complex"]["links"],
        "singular_curves": report["singularities"]["curve_count"],
        "singular_nodes": report["singularities"]["vertices"],
    }


def analyze(binary, path, extra=()):
    run = subprocess.run([binary, "analyze", path, "--json", "-", "--no-lists", *extra], capture_output=True, text=True)
    try:
        return json.loads(run.stdout), run
    except ValueError:
        return {}, run


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    binary, corpus = argv[1], argv[2]
    explained = {}
    markdown = "--markdown" in argv
    if "--explained" in argv:
        with open(argv[argv.index("--explained") + 1], newline="") as f:
            for row in csv.DictReader((line for line in f if not line.startswith("#")), delimiter="\t"):
                explained[(row["file"], row["column"])] = row
    if not os.path.exists(os.path.join(corpus, "PEER_COUNTS.tsv")):
        print(f"skipped: no PEER_COUNTS.tsv in {corpus} (the shared corpus is absent)")
        return 77
    with open(os.path.join(corpus, "PEER_COUNTS.tsv"), newline="") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    passed = failed = 0
    if markdown:
        print("| file | hexes | " + " | ".join(COLUMNS) + " |")
        print("|---|---|" + "---|" * len(COLUMNS))
    for row in rows:
        path = os.path.join(corpus, row["file"])
        if not os.path.exists(path):
            continue
        report, run = analyze(binary, path)
        if "--unglue" in report.get("analysis", {}).get("reason", ""):
            report, run = analyze(binary, path, ["--unglue"])  # an unstitched seam: compared once split
        if not report.get("analysis", {}).get("done", False):
            cells = ["refused: " + (run.stderr.strip().splitlines() or ["?"])[-1]]
            ok = (row["file"], "refused") in explained
            print(("| " if markdown else "") + row["file"] + (" | " if markdown else "  ") + cells[0])
            passed, failed = (passed + 1, failed) if ok else (passed, failed + 1)
            continue
        mine = ours(report)
        cells, ok = [], True
        for c in COLUMNS:
            peer = int(row[c])
            if mine[c] == peer:
                cells.append(str(peer))
                continue
            note = explained.get((row["file"], c))
            if note is None or int(note["peer"]) != peer or int(note["ours"]) != mine[c]:
                ok = False
                cells.append(f"{peer} vs {mine[c]} (unexplained)")
            else:
                cells.append(f"{peer} vs {mine[c]}")
        if markdown:
            print(f"| {row['file']} | {row['hexes']} | " + " | ".join(cells) + " |")
        else:
            print(f"{row['file']:48} " + "  ".join(f"{c}={v}" for c, v in zip(COLUMNS, cells)))
        passed, failed = (passed + 1, failed) if ok else (passed, failed + 1)
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
