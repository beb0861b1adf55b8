#!/usr/bin/env bash
# sweep_random.sh SSI [N]: the harmonic-balance continuation (`ssi spectrum
# --model M --harmonics H`, no --grid) of every declared model at N random
# inputs (default 20) per order H = 3, 7, 15: each must exit 0 and run from
# omega-min to omega-max with every row's status ok.  The building inputs
# shared by the models are drawn from the documented box (docs/folds.md):
# chi 3..100 and h1/R 0.5..5 (models with soil), alpha 0..0.4, ebar
# 0..0.5, Omega_theta 0.7..1.6, G_a 0.3..8, zeta 0.005..0.1; the others keep
# their defaults.  The draws are fixed by the model, H and case number, so
# a failure reproduces from the printed command.  Opt-in (ctest -L long,
# -DSSI_LONG_TESTS=ON): about 3 min on 2 cores.  A sweep like this one
# found the events the element's reversal search missed between samples
# (docs/hb-element.md, "Event location and its resolution").
set -uo pipefail
ssi=${1:?usage: $0 SSI [N]}
n=${2:-20}
nfail=0
ncase=0

# a number in [a, b] from the seed string $3 (awk's rand, deterministic)
draw() {
    awk -v a="$1" -v b="$2" -v s="$3" 'BEGIN {
        h = 0; for (i = 1; i <= length(s); i++) h = (h * 31 + index("0123456789abcdefghijklmnopqrstuvwxyz-=", substr(s, i, 1))) % 2147483647
        srand(h); printf "%.4g", a + (b - a) * rand() }'
}

models=$("$ssi" solve --model nonexistent --omega 1 2>&1 | sed 's/.*expected one of: //; s/,//g')
[ -n "$models" ] || { echo "FAIL: no model list"; exit 1; }
for m in $models; do
    help=$("$ssi" solve --model "$m" --help 2>&1)
    for H in 3 7 15; do
        for i in $(seq "$n"); do
            key="$m-$H-$i"
            opts=()
            if grep -qE -- '^ *--chi( |$)' <<<"$help"; then
                opts+=(--chi "$(draw 3 100 "$key-chi")" --h-ratio "$(draw 0.5 5 "$key-h")")
            fi
            opts+=(--alpha "$(draw 0 0.4 "$key-a")" --ebar "$(draw 0 0.5 "$key-e")"
                   --omega-theta "$(draw 0.7 1.6 "$key-ot")" --ga "$(draw 0.3 8 "$key-g")"
                   --zeta-x "$(draw 0.005 0.1 "$key-zx")" --zeta-theta "$(draw 0.005 0.1 "$key-zt")")
            ncase=$((ncase + 1))
            out=$("$ssi" spectrum --model "$m" --harmonics "$H" "${opts[@]}" 2>/dev/null)
            rc=$?
            bad=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "status") c = i; next }
                           $c != "ok" { n++ } END { print n + 0 }' <<<"$out")
            last=$(tail -1 <<<"$out")
            if [ $rc -ne 0 ] || [ "$bad" -ne 0 ] || [[ $last != 3,*,end ]]; then
                nfail=$((nfail + 1))
                echo "FAIL: ssi spectrum --model $m --harmonics $H ${opts[*]}: exit $rc, $bad rows not ok, last ${last:0:60}"
            fi
        done
    done
done
echo "$ncase continuations, $nfail failed"
[ "$nfail" -eq 0 ]
