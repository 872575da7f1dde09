#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a first result: installs the packages, builds
# hexproof (Release) in build/, and analyses a real mesh shipped in corpus/.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DHEXPROOF_TESTS=OFF
cmake --build build --target hexproof
mesh=corpus/2023_Zoccheddu_HexBox/Rocket.mesh
echo
echo "\$ build/hexproof analyze $mesh"
build/hexproof analyze "$mesh"
