#!/usr/bin/env bash
# Quick start, command 1: install dependencies, build, and run ssi's main
# job on the paper's defaults (the figures of the paper, or a solve where
# the figures command is not built).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$(nproc)"
if ./build/ssi figures --help >/dev/null 2>&1; then
  ./build/ssi figures --out figures
  echo "ssi: figures written to $(pwd)/figures/index.html"
else
  ./build/ssi solve --omega 1
fi
