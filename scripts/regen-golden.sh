#!/usr/bin/env bash
# Regenerates corpus/golden/*.expected.json from the current build, on purpose: review the diff
# (git diff corpus/golden) before committing it. The test `golden` fails until you do.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/hexproof ] || { echo "build/hexproof is missing: run scripts/quickstart.sh first" >&2; exit 2; }
/usr/bin/python3 tools/golden.py regen build/hexproof .
git --no-pager diff --stat -- corpus/golden || true
