#!/usr/bin/env bash
# Quick start, command 2: build and run the whole test suite (ctest), then
# the hardening pass (sanitizer build, bounded fuzzing) where it exists.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"
if [ -f .ci/hardening.sh ]; then
  bash .ci/hardening.sh
fi
