#!/usr/bin/env bash
# Size and speed of the explorer page on the octree meshes (#17's targets, figures in
# docs/performance.md): per mesh the page's bytes per hex, the time `explore` spends writing it
# against the analysis stages' time, the whole `explore` command against the whole `analyze`
# command, and the time to the first frame in headless Chromium.
# A benchmark, not a test: it asserts nothing.
# usage: bench/explorer_page.sh [HEXPROOF] [--large]   (--large adds a 510k-hex generated octree)
# What one page's payload is made of, array by array: node explorer/test/payload_sizes.mjs PAGE.html
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/hexproof}
corpus=${HEXPROOF_SHARED_CORPUS:-../shared/corpus}
[ -d "$corpus" ] || corpus=/work/shared/corpus
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
meshes=(corpus/2023_Zoccheddu_HexBox/Rocket.mesh)
[ -f "$corpus/2024_Tong_HybridOctreeHex/genus3.vtk" ] && meshes+=("$corpus/2024_Tong_HybridOctreeHex/genus3.vtk")
if [ "${2:-}" = "--large" ]; then
  "$bin" generate octree --shape torus --levels 3 --resolution 6 -o "$work/torus_octree.vtk" >/dev/null
  meshes+=("$work/torus_octree.vtk")
fi
node explorer/test/bench_explorer.mjs "$bin" "$work" "${meshes[@]}"
