#!/usr/bin/env bash
# End-to-end timing of `hexproof analyze --json FILE` (with lists) on the large shared-corpus
# meshes: wall and CPU seconds, peak memory (maximum RSS) and each stage's time (--progress).
# usage: bench/analyze_meshes.sh [HEXPROOF] [THREADS]   (targets: docs/performance.md)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/hexproof}
threads=${2:-0}
corpus=${HEXPROOF_SHARED_CORPUS:-../shared/corpus}
[ -d "$corpus" ] || corpus=/work/shared/corpus
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
thread_args=()
[ "$threads" -gt 0 ] && thread_args=(--threads "$threads")
for mesh in 2024_Tong_HybridOctreeHex/genus3.vtk 2024_Tong_HybridOctreeHex/dancer2.vtk; do
  [ -f "$corpus/$mesh" ] || { echo "skip $mesh (no shared corpus)"; continue; }
  echo "== $mesh (threads: ${threads/#0/all})"
  /usr/bin/time -f "total: %e s wall, %U s user, %S s system, peak %M KB" \
    "$bin" "${thread_args[@]}" analyze "$corpus/$mesh" --json "$out/report.json" --progress 2>&1 >/dev/null |
    sed 's/^hexproof: /  /'
  echo "  JSON: $(stat -c %s "$out/report.json") bytes"
done
