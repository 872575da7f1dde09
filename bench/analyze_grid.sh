#!/usr/bin/env bash
# The large-grid targets of issue 15: `hexproof analyze --no-lists --json` on an NX x NY x NZ
# grid (binary .vtk from `hexproof generate grid`), with wall and CPU seconds, peak memory
# (maximum RSS) in bytes per hex and each stage's time (--progress).
# usage: bench/analyze_grid.sh [HEXPROOF] [THREADS] [NX NY NZ]   (default: 100 100 100, 1M hexes;
# 215 215 216 gives 9,984,600). Results: docs/performance.md (grid rows).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${1:-build/hexproof}")
threads=${2:-0}
nx=${3:-100} ny=${4:-100} nz=${5:-100}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin" generate grid "$nx" "$ny" "$nz" -o "$out/grid.vtk" >/dev/null
hexes=$((nx * ny * nz))
thread_args=()
[ "$threads" -gt 0 ] && thread_args=(--threads "$threads")
echo "== ${nx}x${ny}x${nz} grid ($hexes hexes, threads: ${threads/#0/all})"
# Run inside the folder, so that the report's `file` key (and so its checksum) is the same every run.
(cd "$out" && /usr/bin/time -f "%e %U %S %M" -o time \
  "$bin" "${thread_args[@]}" analyze grid.vtk --no-lists --json report.json --progress 2>&1 >/dev/null) |
  grep -v '\.\.\.' | sed 's/^hexproof: /  /'
read -r wall user sys peak_kb <"$out/time"
echo "  total: $wall s wall, $user s user, $sys s system, peak $peak_kb KB = $((peak_kb * 1024 / hexes)) bytes per hex"
echo "  report sha256 $(sha256sum "$out/report.json" | cut -c1-16)"
