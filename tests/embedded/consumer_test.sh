#!/usr/bin/env bash
# consumer_test.sh BUILD SRC WORK: `cmake --install` BUILD into WORK/prefix,
# then build tests/embedded/consumer against it twice, with find_package
# and with pkg-config, run both and require identical, passing output.
set -euo pipefail
build=$1
src=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
for f in include/ssi/ssi_core.h include/ssi/ssi_gen.h; do
    [[ -f $work/prefix/$f ]] || { echo "FAIL: $f not installed"; exit 1; }
done
ls "$work"/prefix/share/ssi/generated/*.c >/dev/null ||
    { echo "FAIL: generated sources not installed"; exit 1; }

cmake -S "$src/tests/embedded/consumer" -B "$work/cmake" \
    -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/cmake.log"
cmake --build "$work/cmake" >>"$work/cmake.log"
"$work/cmake/consumer" >"$work/out-cmake.txt"

pc=$(dirname "$(find "$work/prefix" -name ssi.pc | head -1)")
[[ -n $pc ]] || { echo "FAIL: ssi.pc not installed"; exit 1; }
cflags=$(PKG_CONFIG_PATH=$pc pkg-config --cflags ssi)
libs=$(PKG_CONFIG_PATH=$pc pkg-config --libs ssi)
echo "pkg-config: $cflags $libs"
cc -std=c99 $cflags "$src/tests/embedded/consumer/consumer.c" $libs \
    -o "$work/consumer-pc"
"$work/consumer-pc" >"$work/out-pc.txt"
cat "$work/out-cmake.txt"
cmp "$work/out-cmake.txt" "$work/out-pc.txt" ||
    { echo "FAIL: find_package and pkg-config builds differ"; exit 1; }
echo "PASS: installed package works with find_package and pkg-config"
