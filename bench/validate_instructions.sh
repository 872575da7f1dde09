#!/usr/bin/env bash
# Instructions executed (callgrind, one thread) by `hexproof validate` on an N^3 grid (binary .vtk
# from `hexproof generate grid`), in total, inside `validate()` and its families and inside
# Topology::build (built in the same run) and its fan ordering, for one or more binaries. A count
# of instructions does not depend on the machine's load, unlike CPU or wall seconds, so binaries
# can be compared on a busy machine (results: docs/performance.md).
# About 50x slower than a plain run: 35 s per binary at N = 50, 5 minutes at N = 100.
# usage: bench/validate_instructions.sh N BINARY...
set -euo pipefail
n=$1
shift
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$1" generate grid "$n" "$n" "$n" -o "$out/grid.vtk" >/dev/null 2>&1
families='validate|add_combinatorial_checks|add_geometric_checks|add_boundary_checks|add_mitchell_checks|add_cause_checks'
for bin in "$@"; do
  valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$bin" --threads 1 validate "$out/grid.vtk" \
    >"$out/text" 2>/dev/null || true
  echo "== $bin on the ${n}^3 grid: validate text sha256 $(sha256sum "$out/text" | cut -c1-16)"
  callgrind_annotate --inclusive=yes "$out/cg" 2>/dev/null |
    grep -E "PROGRAM TOTALS|:hexproof::validators::($families)\(|:hexproof::Topology::build\(|:hexproof::detail::FanOrderer::order\(" |
    sed -E 's/^ *([0-9,]+) +\(([0-9. %]+)\) +(\?\?\?:)?(hexproof::(validators::|detail::)?)?([A-Za-z_:]+).*/  \1 instructions (\2) \6/'
done
