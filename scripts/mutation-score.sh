#!/usr/bin/env bash
# mutation-score.sh [WORKDIR]: applies one-token mutations to runtime/core,
# generated/ and the model files, one at a time, in a copy of the source
# tree, rebuilds incrementally and runs the fast ctest suite; a mutation is
# killed when some test fails.  Prints one line per mutation and the score.
# docs/verification.md records the last run and what each survivor means.
# Takes about a minute per mutation on 2 cores (not part of CI).
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$(mktemp -d)}
copy=$work/src
build=$work/build
rm -rf "$copy"
mkdir -p "$copy"
(cd "$src" && git ls-files -z | xargs -0 cp --parents -t "$copy")
cmake -S "$copy" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j"$(nproc)" >/dev/null

# file | sed expression | what it breaks
mutations=(
  "runtime/core/foundation.c|s/dphi = 0.15 \//dphi = 0.30 \//|RHW rocking damping constant"
  "runtime/core/foundation.c|s/dtheta = 0.5 \/ (1.0 + 2.0 \* btheta)/dtheta = 0.5 \/ (1.0 + 3.0 * btheta)/|RHW torsional damping"
  "runtime/core/params.c|s/(2.0 \* in->ebar \//(3.0 * in->ebar \//|eta from ebar, eq. (27)"
  "runtime/core/newton.c|s/dz\[i\] = -s->F\[i\];/dz[i] = s->F[i];/|sign of the Newton step"
  "runtime/core/newton.c|s/#define SSI_ARMIJO SSI_C(1e-4)/#define SSI_ARMIJO SSI_C(1e-1)/|Armijo constant of the line search"
  "runtime/core/declared.c|s/out\[k\] = SSI_SQRT(Q\[o->index\]);/out[k] = SSI_SQRT(Q[0]);/|element index of a ductility output"
  "runtime/core/declared.c|s/(lc ? !(v >= lo) : !(v > lo))/(lc ? !(v > lo) : !(v > lo))/|closed lower end of an input range"
  "runtime/core/response.c|s/out\[2\] = ssi_hypot(z\[2\], z\[3\]);/out[2] = ssi_hypot(z[2], z[1]);/|A2 of the response"
  "generated/ssi_dm_paper.c|s/^    sigma\[0\] = s1 - er10/    sigma[0] = s1 + er10/|a sign in the declared paper's H"
  "generated/ssi_gen_df.c|s/t4 = SSI_C(1.0)\/(SSI_C(2.0)\*SSI_PI/t4 = SSI_C(1.0)\/(SSI_C(2.5)*SSI_PI/|a constant of the describing function"
  "derive/models/rhw.inc|s/0.288\/sqrt(Bv)/0.289\/sqrt(Bv)/|RHW horizontal damping in a model file"
  "derive/models/paper.model|s/deformation u_1 + p\*theta /deformation u_1 + 0.9*p*theta /|an element position in a model file"
)
killed=0
total=0
for m in "${mutations[@]}"; do
    IFS='|' read -r file expr what <<<"$m"
    cp "$copy/$file" "$work/orig"
    sed -i -e "$expr" "$copy/$file"
    if cmp -s "$copy/$file" "$work/orig"; then
        echo "NOT APPLIED  $file: $what"
        exit 1
    fi
    total=$((total + 1))
    verdict=survived
    if ! cmake --build "$build" -j"$(nproc)" >/dev/null 2>&1; then
        verdict="killed (build)"
    elif ! ctest --test-dir "$build" -j"$(nproc)" -LE 'cross|analysis' \
            -E '^(figures_output|output_interrupt|output_nodes|audit_mutated|fuzz_regress_audit)$' \
            --timeout 300 >"$work/ctest.log" 2>&1; then
        verdict="killed by $(grep -E '^\s+[0-9]+ - ' "$work/ctest.log" | head -3 | awk '{print $3}' | tr '\n' ' ')"
    fi
    [[ $verdict != survived ]] && killed=$((killed + 1))
    printf '%-12s %s: %s\n' "${verdict%% *}" "$file" "$what  [$verdict]"
    cp "$work/orig" "$copy/$file"
done
cmake --build "$build" -j"$(nproc)" >/dev/null
echo "mutation score: $killed of $total killed"
