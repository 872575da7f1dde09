#!/usr/bin/env bash
# CPU time (user), wall time, peak memory and per-stage times of `hexproof analyze --json FILE`
# (with lists) for two binaries on the same meshes, one thread each, so that a loaded machine
# still gives comparable CPU seconds.
# usage: bench/compare_binaries.sh BEFORE AFTER MESH...   (results: docs/performance.md)
set -euo pipefail
before=$1 after=$2
shift 2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for mesh in "$@"; do
  for bin in "$before" "$after"; do
    echo "== $mesh: $bin"
    /usr/bin/time -f "total: %e s wall, %U s user, %S s system, peak %M KB" \
      "$bin" --threads 1 analyze "$mesh" --json "$out/report.json" --progress 2>&1 >/dev/null | sed 's/^hexproof: /  /'
    echo "  JSON: $(stat -c %s "$out/report.json") bytes, sha256 $(sha256sum "$out/report.json" | cut -c1-16)"
  done
done
