#!/usr/bin/env bash
# .ci/hardening.sh: the hardening stage of CI (issue 6), run after the main
# tests.  Installs nothing.  (1) a second build of the whole project with
# AddressSanitizer + UndefinedBehaviorSanitizer and its ctest suite;
# (2) bounded libFuzzer runs (~15 s per harness) with Debian clang;
# (3) the mutation check of the test suite (scripts/mutation-score.sh --ci)
# on the main stage's build tree, ~1 min.
# Exits non-zero on any build failure, test failure, sanitizer report,
# fuzzer crash or surviving mutation.  Build trees: build-asan/, build-fuzz/
# and the main build/ (override with SSI_ASAN_DIR / SSI_FUZZ_DIR /
# SSI_MAIN_DIR); SSI_FUZZ_SECONDS sets the time per harness.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
asan_dir=${SSI_ASAN_DIR:-$root/build-asan}
fuzz_dir=${SSI_FUZZ_DIR:-$root/build-fuzz}
main_dir=${SSI_MAIN_DIR:-$root/build}
seconds=${SSI_FUZZ_SECONDS:-15}
jobs=${SSI_JOBS:-2}

# Set before the build: ssi-derive runs under the sanitizers at build time.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$root/.ci/lsan.supp:print_suppressions=0

echo "== hardening 1/3: ASan + UBSan build and ctest ($asan_dir)"
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
status=0
# -O1, as the sanitizers' own documentation advises: at -O0 the numeric
# tests (time histories, sweeps) took 252 s of the stage's ctest on 2 cores.
cmake -S "$root" -B "$asan_dir" -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_C_FLAGS_DEBUG="-O1 -g" -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
    -DCMAKE_C_FLAGS="$san" -DCMAKE_CXX_FLAGS="$san" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
# A failure in one stage is reported and the next stage still runs, so one
# CI run shows every finding; the exit status is non-zero if any failed.
if cmake --build "$asan_dir" -j"$jobs"; then
    # Excluded here, all checked by the main build:
    # - the cross/QEMU tests and the static analysis (no host code);
    # - core_symbols, which forbids exactly the __asan/__ubsan references
    #   that instrumentation adds;
    # - the byte comparisons of generated/ and docs/audit.md: libasan is
    #   loaded first and moves libginac, whose type-info addresses seed
    #   GiNaC's term order (docs/derivation.md), so the instrumented
    #   ssi-derive orders terms differently (same values).
    ctest --test-dir "$asan_dir" -j"$jobs" --output-on-failure \
          -LE 'cross|analysis' -E '^(core_symbols|generated_up_to_date|audit_doc_up_to_date)$' \
          --timeout 900 || { echo "FAIL: sanitizer ctest"; status=1; }
else
    echo "FAIL: sanitizer build (a sanitizer report while ssi-derive ran fails it too)"
    status=1
fi

echo "== hardening 2/3: libFuzzer, ${seconds} s per harness ($fuzz_dir)"
command -v clang >/dev/null || { echo "FAIL: clang not installed"; exit 1; }
cmake -S "$root/fuzz" -B "$fuzz_dir" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build "$fuzz_dir" -j"$jobs"
for h in options params solver models hb hb_f7 audit; do
    work=$fuzz_dir/corpus-$h
    mkdir -p "$work" "$fuzz_dir/artifacts"
    # New inputs go to the build tree; the committed corpus only seeds.
    # The audit harness bounds each formula at 4 s (docs/audit.md); 30 s per
    # input is the budget its 10-minute run was measured with.
    tmo=10
    [ "$h" = audit ] && tmo=30
    [ -x "$fuzz_dir/fuzz_$h" ] || { echo "FAIL: fuzz_$h not built"; status=1; continue; }
    if ! "$fuzz_dir/fuzz_$h" -max_total_time="$seconds" -timeout="$tmo" \
            -rss_limit_mb=2048 -print_final_stats=1 -close_fd_mask=2 \
            -artifact_prefix="$fuzz_dir/artifacts/$h-" \
            "$work" "$root/fuzz/corpus/${h%_f7}" >"$fuzz_dir/fuzz_$h.log" 2>&1; then
        echo "FAIL: fuzz_$h found a crash; reproducer in $fuzz_dir/artifacts/"
        echo "      (add it to fuzz/regressions/$h/ so ctest keeps checking it)"
        grep -E 'CHECK failed|ERROR|runtime error' "$fuzz_dir/fuzz_$h.log" | head -5
        status=1
    fi
    echo "fuzz_$h: $(grep -E '^stat::number_of_executed_units' "$fuzz_dir/fuzz_$h.log" | awk '{print $2}') executions in ${seconds} s"
done

echo "== hardening 3/3: mutation check of the test suite ($main_dir)"
# Sanitizer variables off: this is the plain RelWithDebInfo tree.
unset ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS
if [ ! -f "$main_dir/CMakeCache.txt" ]; then
    # Run on its own (not after scripts/test.sh): build the main tree first.
    cmake -S "$root" -B "$main_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
    cmake --build "$main_dir" -j"$jobs" >/dev/null
fi
# Each of the mutations must still be killed; the script restores every
# file it mutates, also when interrupted.
SSI_JOBS=$jobs bash "$root/scripts/mutation-score.sh" --ci "$main_dir" ||
    { echo "FAIL: a mutation survived the test suite (docs/verification.md)"; status=1; }
exit $status
