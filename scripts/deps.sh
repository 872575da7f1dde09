#!/usr/bin/env bash
# Installs the Debian packages hexproof builds and tests with, skipping those already present.
# Sourced or run by scripts/quickstart.sh and scripts/test.sh; needs root (or sudo) on Debian 12.
set -euo pipefail

HEXPROOF_PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache
  clang libclang-rt-14-dev            # libFuzzer harnesses
  clang-tidy                          # scripts/test.sh --tidy
  libcgal-dev libgmp-dev libmpfr-dev  # exact predicates
  libtet1.5-dev                       # TetGen (tet-split generator)
  librapidcheck-dev libgtest-dev libgmock-dev
  nlohmann-json3-dev libcli11-dev libtbb-dev zlib1g-dev libeigen3-dev
  libdeflate-dev                       # the explorer page's gzip (fast, deterministic)
  python3 python3-meshio python3-vtk9 python3-jsonschema  # independent readers and checkers
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest  # the Python module and its tests
  librsvg2-bin                         # PNG copies of the SVG pictures
  procps                               # pgrep: tests check that timed-out tools leave no process
  parallel                             # GNU parallel: the survey test runs the --emit parallel commands with it
  gmsh                                 # a real mesher for the fuzz example and its test
  chromium                             # the explorer's browser test (headless)
  firefox-esr                          # the explorer's Firefox test (puppeteer-core, WebDriver BiDi)
  xvfb xauth                           # its virtual X display (headless Firefox has no software WebGL)
)
# The explorer is built with node and npm: Debian's, unless the machine already has its own
# (installing Debian's npm beside another Node would conflict with it).
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  HEXPROOF_PACKAGES+=(nodejs npm)
fi

missing=()
for p in "${HEXPROOF_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "hexproof: installing ${missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
