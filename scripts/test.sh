#!/usr/bin/env bash
# Installs what is missing, builds hexproof with its tests (warnings are errors) and runs the
# whole suite with ctest.
#
#   scripts/test.sh               Release build in build/, every test
#   scripts/test.sh --sanitize    AddressSanitizer + UndefinedBehaviorSanitizer build in build-asan/
#   scripts/test.sh --fuzz [S]    clang libFuzzer build in build-fuzz/, each reader fuzzed S s (60)
#   scripts/test.sh --tidy        clang-tidy (.clang-tidy's checks, warnings as errors) over every
#                                 source but the tests, with build/'s compile commands
set -euo pipefail
cd "$(dirname "$0")/.."

mode=release
fuzz_seconds=60
while [ $# -gt 0 ]; do
  case "$1" in
    --sanitize) mode=sanitize ;;
    --fuzz) mode=fuzz; if [ $# -gt 1 ] && [[ "$2" =~ ^[0-9]+$ ]]; then fuzz_seconds=$2; shift; fi ;;
    --tidy) mode=tidy ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "scripts/test.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

bash scripts/deps.sh
jobs=$(nproc)
# ccache (installed by deps.sh) makes rebuilds of unchanged sources free; paths are taken relative
# to the folder above the checkout, so clones side by side share one cache.
launcher=()
if command -v ccache > /dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(cd .. && pwd)}"
  export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"  # debug builds too: the folder is not hashed
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# Property tests: a fixed seed and case count unless the caller sets RC_PARAMS.
export RC_PARAMS="${RC_PARAMS:-seed=20261213 max_success=300}"
case "$mode" in
  release)
    cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DHEXPROOF_WERROR=ON -DHEXPROOF_TESTS=ON "${launcher[@]}"
    cmake --build build -j "$jobs"
    ctest --test-dir build --output-on-failure --no-tests=error -j "$jobs" -LE fuzz
    ;;
  sanitize)
    # -O1 -g1 (line tables): the sanitizers' reports keep file and line, and the build takes half
    # the time of -O2 -g (the CGAL readers 80 s instead of 210 s each).
    cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHEXPROOF_WERROR=ON \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DHEXPROOF_SANITIZE=ON -DHEXPROOF_TESTS=ON "${launcher[@]}"
    cmake --build build-asan -j "$jobs"
    export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:strict_string_checks=1
    export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
    # Left out here, run by the Release suite: installed packages, the browser and the Python
    # module (built without the sanitizers), the Memory tests, which run hexproof under
    # `ulimit -v`, where ASan cannot map its shadow memory, the slow whole-corpus survey, and the
    # tests of the project's scripts (no C++ of ours runs in them).
    ctest --test-dir build-asan --output-on-failure --no-tests=error -j "$jobs" -LE 'fuzz|interop|install|browser|python|slow|tools' \
      -E '^Memory\.'
    ;;
  tidy)
    # The compile commands of the Release configuration (configured, not built, when missing).
    [ -f build/compile_commands.json ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DHEXPROOF_WERROR=ON -DHEXPROOF_TESTS=ON "${launcher[@]}"
    # -Wno-unknown-warning-option: the commands are gcc's, whose -Wno-restrict clang lacks.
    # scripts/tidy.py skips a file whose preprocessed text, flags and checks are those of an
    # earlier clean check (the cache is in ~/.cache/hexproof-tidy).
    python3 scripts/tidy.py build --jobs "$jobs" \
      "^$(pwd)/(reference|validators|generators|cli|properties|tour|python|examples|bench)/.*\.cpp$"
    ;;
  fuzz)
    # Line tables only: the crash reports keep file and line, without full debug information.
    CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
      -DHEXPROOF_WERROR=ON -DHEXPROOF_FUZZ=ON -DHEXPROOF_TESTS=OFF -DHEXPROOF_FUZZ_SECONDS="$fuzz_seconds" "${launcher[@]}"
    # Only the harnesses: the rest of the tree is built and tested by the other two modes.
    cmake --build build-fuzz -j "$jobs" --target hexproof_fuzzers
    # Each fuzzer is one process on one core: run as many at once as there are cores.
    # A finding is printed again at the very end (CI keeps only the tail of the output): the
    # fuzzer's report on a rerun of the input, and the input itself in base64 to turn into a test.
    rm -f build-fuzz/fuzz/artifacts/*
    if ! ctest --test-dir build-fuzz --output-on-failure --no-tests=error -j "$jobs" -L fuzz; then
      bash scripts/fuzz_findings.sh build-fuzz/fuzz
      exit 1
    fi
    ;;
esac
