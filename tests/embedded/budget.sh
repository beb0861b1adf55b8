#!/usr/bin/env bash
# budget.sh SRC ARMBIN TARGET TEXT_MAX STACK_MAX: the embedded budgets of
# docs/embedded.md for one target (m4f or m7): flash of the core +
# generated code, zero .data/.bss and no heap, and the static worst-case
# stack of one Newton solve (tests/embedded/stack_usage.awk).  Exit 77
# (ctest SKIP) only when the cross toolchain is not installed.
set -euo pipefail
src=$1
bin=$2
t=$3
text_max=$4
stack_max=$5
here=$src/tests/embedded
if ! command -v arm-none-eabi-gcc >/dev/null 2>&1; then
    echo "SKIP: arm-none-eabi-gcc not found (apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi)"
    exit 77
fi
lib=$bin/libssi_core_$t.a
[[ -f $lib ]] || { echo "FAIL: $lib missing (did embedded_cross_build fail?)"; exit 1; }
fail=0

echo "== sizes (arm-none-eabi-size, bytes; text includes .rodata)"
arm-none-eabi-size -t "$lib" | sed "s|($lib)||; s|ex $lib||"
read -r lt ld lb < <(arm-none-eabi-size -t "$lib" | awk '/TOTALS/ { print $1, $2, $3 }')
# The deployable solver: the core objects a firmware needs, the describing
# function and the largest single model it would link.  The harmonic-balance
# objects (hb.c and hb_*.c, issue 11) are an optional module a KB firmware does not
# link; they are listed apart and not counted in the budget.  Two configurations:
# a built-in variant (with the Table 1 inputs of params.c; its constants are
# computed by the model file's source object in ssi_dm_<m>.o, not counted here)
# or a declared model (with declared.c; its constants come with the model).
# Declared models a firmware built with SSI_NZ_MAX=4 can solve: nz <= 4
# (the third field of the model struct in generated/ssi_dm_<m>.c).
solvable=$(for f in "$src"/generated/ssi_dm_*.c; do
    nz=$(awk '/^const ssi_dmodel/ { getline; getline; gsub(/[ ,]+/, " "); split($0, a, " "); print a[1]; exit }' "$f")
    if [[ -n $nz && $nz -le 4 ]]; then basename "$f" .c; fi
done | tr '\n' ' ')
read -r st std < <(arm-none-eabi-size "$lib" | awk -v solvable="$solvable" '
    BEGIN { n = split(solvable, s, " "); for (i = 1; i <= n; i++) solvable_[s[i]] = 1 }
    NR > 1 { n = $6; sub(/\.c\.obj.*/, "", n); sz[n] = $1 }
    END {
        core = 0
        for (k in sz)
            if (k !~ /^ssi_gen_/ && k !~ /^ssi_dm_/ && k !~ /^hb(_|$)/ && k != "ssi_models_registry") core += sz[k]
        best = 0
        split("paper rotary rigid", v, " ")
        for (i in v) if (sz["ssi_gen_" v[i]] > best) best = sz["ssi_gen_" v[i]]
        bestd = 0
        for (k in sz) if (k ~ /^ssi_dm_/ && (k in solvable_) && sz[k] > bestd) bestd = sz[k]
        print core - sz["declared"] + sz["ssi_gen_df"] + best,
              core - sz["params"] + sz["ssi_gen_df"] + bestd
    }')
read -r _ et _ ed _ eb < <(awk -v archive="libssi_core_$t.a" -f "$here/map_sizes.awk" "$bin/ssi_example_$t.map")
echo "SIZE $t library(all variants) text=$lt data=$ld bss=$lb"
echo "SIZE $t core+df+one-model text=$st (budget $text_max)"
echo "SIZE $t core+df+one-declared-model text=$std (budget $text_max)"
echo "SIZE $t linked-in-example text=$et data=$ed bss=$eb"
hbt=$(arm-none-eabi-size "$lib" | awk '$6 ~ /^hb[_.]/ { s += $1 } END { print s + 0 }')
echo "SIZE $t harmonic-balance module (hb.c, hb_*.c, not in the budget) text=$hbt"
if (( st > text_max )); then
    echo "FAIL: core + one model .text $st > $text_max"
    fail=1
fi
if (( std > text_max )); then
    echo "FAIL: core + one declared model .text $std > $text_max"
    fail=1
fi
if (( ld != 0 || lb != 0 )); then
    echo "FAIL: core has .data=$ld .bss=$lb (expected none: no mutable state)"
    fail=1
fi
for elf in "$bin/ssi_sweep_$t.elf" "$bin/ssi_example_$t.elf"; do
    if arm-none-eabi-nm "$elf" | grep -Eq ' (malloc|_malloc_r|free|_free_r|_sbrk|_sbrk_r|calloc|realloc)$'; then
        echo "FAIL: $elf links an allocator"
        fail=1
    fi
done
echo "HEAP $t: no allocator linked into the firmware images"

echo "== static stack (-fstack-usage call graph + library frames from the ELF)"
libs=$(mktemp)
trap 'rm -f "$libs"' EXIT
arm-none-eabi-objdump -d --no-show-raw-insn "$bin/ssi_sweep_$t.elf" |
    awk -v roots='sin cos atan2 sinf cosf atan2f sqrt sqrtf memcpy memset __aeabi_dadd __aeabi_dsub __aeabi_dmul __aeabi_ddiv __aeabi_d2f __aeabi_dcmplt __aeabi_dcmple __aeabi_dcmpgt __aeabi_dcmpge __aeabi_dcmpun' \
        -f "$here/elf_stack.awk" >"$libs"
cat "$libs"
# A declared model with more unknowns than the firmware's SSI_NZ_MAX is
# refused by ssi_newton_init/ssi_cont_init before any call through it, so
# its functions are not among the indirect-call targets.
cis=$(find "$bin/CMakeFiles/ssi_core_$t.dir" -name '*.ci' | sort | while read -r f; do
    b=$(basename "$f" .c.ci)
    if [[ $b == ssi_dm_* && " $solvable " != *" $b "* ]]; then continue; fi
    echo "$f"
done)
out=$(awk -v lib="$libs" -v roots='ssi_newton_solve ssi_cont_step ssi_cont_init ssi_constants ssi_linear_guess ssi_hb_bilinear ssi_hb_solve ssi_hb_tail ssi_hb_tail_solve' \
    -v indirect='^ssi_(gen|dm)_[a-z0-9_]+_(residual|residual_sg|sigma|coef|kinematics|law_args)$' \
    -f "$here/stack_usage.awk" $cis) || fail=1
echo "$out"
newton=$(echo "$out" | awk '$1 == "STACK" && $2 == "ssi_newton_solve" { print $3 }')
if [[ -z $newton ]] || (( newton > stack_max )); then
    echo "FAIL: Newton solve stack ${newton:-unknown} > $stack_max"
    fail=1
fi
(( fail == 0 )) && echo "PASS: $t within budget (text $st <= $text_max, Newton stack $newton <= $stack_max, no heap)"
exit $fail
