#!/usr/bin/env bash
# cross_build.sh SRC BIN: configure and build embedded/ (both Cortex-M
# targets) with arm-none-eabi-gcc into BIN.  Exit 77 (ctest SKIP) only when
# the cross toolchain is not installed.
set -euo pipefail
src=$1
bin=$2
if ! command -v arm-none-eabi-gcc >/dev/null 2>&1; then
    echo "SKIP: arm-none-eabi-gcc not found (apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi)"
    exit 77
fi
cmake -S "$src/embedded" -B "$bin" \
    -DCMAKE_TOOLCHAIN_FILE="$src/embedded/arm-none-eabi.cmake" \
    -DCMAKE_BUILD_TYPE=Release
cmake --build "$bin" -j2
for t in m4f m7; do
    for f in "$bin/ssi_sweep_$t.elf" "$bin/ssi_example_$t.elf" "$bin/libssi_core_$t.a"; do
        [[ -f $f ]] || { echo "FAIL: $f was not built"; exit 1; }
    done
done
echo "PASS: cross build of runtime/core + generated/ for m4f and m7"
