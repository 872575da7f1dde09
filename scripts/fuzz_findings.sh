#!/usr/bin/env bash
# Prints each input a fuzz test saved (build-fuzz/fuzz/artifacts/<reader>-crash-..., -leak-,
# -timeout-, -oom-, -slow-unit-): the harness's report when run on it once more, and the input in
# base64 (up to 48 KiB), so a finding seen only in CI's log can be reproduced and made a test.
#   scripts/fuzz_findings.sh build-fuzz/fuzz
set -uo pipefail
dir=${1:?usage: scripts/fuzz_findings.sh FUZZ_BUILD_DIR}
shopt -s nullglob
found=0
for input in "$dir"/artifacts/*; do
  found=1
  name=$(basename "$input")
  reader=${name%%-*}
  echo "=== fuzz finding: $name ($(stat -c %s "$input") bytes, reader $reader)"
  if [ -x "$dir/fuzz_$reader" ]; then
    echo "--- the harness run on it again (last 60 lines):"
    timeout 60 "$dir/fuzz_$reader" -timeout=30 -rss_limit_mb=2048 "$input" 2>&1 | tail -n 60
  fi
  if [ "$(stat -c %s "$input")" -le 49152 ]; then
    echo "--- the input, base64 (decode with: base64 -d > $name):"
    base64 -w 100 "$input"
  fi
done
[ "$found" = 1 ] || echo "=== fuzz: a test failed but saved no input (see its output above)"
