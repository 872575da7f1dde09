#!/usr/bin/env bash
# Instructions executed (callgrind, one thread) by `hexproof analyze --json FILE` with lists, in
# total and inside the octree stages' outermost functions, for one or more binaries on one mesh.
# A count of instructions does not depend on the machine's load, unlike CPU or wall seconds, so
# two binaries can be compared on a busy machine (results: docs/performance.md). About 60x
# slower than a plain run: a few minutes per binary on genus3.vtk.
# usage: bench/octree_instructions.sh MESH BINARY...
set -euo pipefail
mesh=$1
shift
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
stages='BaseComplex::build|SheetDecomposition::SheetDecomposition|candidate_covers|select_main|analyse_dual_surfaces|write_json_stream'
for bin in "$@"; do
  valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$bin" --threads 1 analyze "$mesh" \
    --json "$out/report.json" >/dev/null 2>"$out/log"
  echo "== $bin on $mesh: report sha256 $(sha256sum "$out/report.json" | cut -c1-16)"
  callgrind_annotate --inclusive=yes "$out/cg" 2>/dev/null | grep -E "PROGRAM TOTALS|:hexproof::($stages)\(" | grep -v lambda |
    sed -E 's/^ *([0-9,]+) +\(([0-9. %]+)\) +(\?\?\?:)?(hexproof::)?([A-Za-z_:]+).*/  \1 instructions (\2) \5/'
done
