#!/usr/bin/env bash
# model-turnaround.sh [BUILD]: the time from saving a new model file to a
# working `ssi solve` for it: a copy of paper.model with an element moved is
# saved as derive/models/turnaround-probe.model, then the incremental build
# (re-glob, ssi-derive, compile, link) and one solve are timed.  The probe
# file is removed afterwards and the build brought back.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
probe=derive/models/turnaround-probe.model
trap 'rm -f "$probe"; cmake --build "$build" --target ssi >/dev/null 2>&1 || true' EXIT
cmake --build "$build" --target ssi >/dev/null
t0=$(date +%s.%N)
sed -e 's/^model paper .*/model turnaround_probe "paper with element 1 at 0.6 p"/' \
    -e 's/deformation u_1 + p\*theta /deformation u_1 + 0.6*p*theta /' \
    derive/models/paper.model > "$probe"
cmake --build "$build" --target ssi >/dev/null
t1=$(date +%s.%N)
"$build/ssi" solve --model turnaround-probe --omega 0.8 --chi 5
t2=$(date +%s.%N)
awk -v a="$t0" -v b="$t1" -v c="$t2" -v l="$(cut -d' ' -f1-3 /proc/loadavg)" \
    'BEGIN { printf "build %.1f s, solve %.2f s, total %.1f s (load %s)\n", b - a, c - b, c - a, l }' 
