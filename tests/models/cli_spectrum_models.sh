#!/usr/bin/env bash
# cli_spectrum_models.sh SSI: `ssi spectrum --model NAME --grid a:b:n` for
# every declared model at a non-default point: each row equals `ssi solve
# --model` at that frequency (same KB branch on a grid below any fold),
# --harmonics rows equal `ssi solve --harmonics`, and bad input exits 2
# with one line and no output.
set -uo pipefail
ssi=$1
. "$(dirname "$0")/../cli_lib.sh"

models=$("$ssi" solve --model nonexistent --omega 1 2>&1 | sed 's/.*expected one of: //; s/,//g')
[ -n "$models" ] || fail "no model list"
for m in $models; do
    "$ssi" spectrum --model "$m" --grid 0.4:1.6:4 --ga 0.7 >"$tmp/s.csv" || fail "$m: exit $?"
    [ "$(wc -l <"$tmp/s.csv")" = 5 ] || fail "$m: $(wc -l <"$tmp/s.csv") lines (expected 1 + 4)"
    for w in 0.4 0.8 1.2 1.6; do
        row=$(awk -F, -v w="$w" 'NR > 1 && ($1 - w) * ($1 - w) < 1e-20' "$tmp/s.csv")
        ref=$("$ssi" solve --model "$m" --omega "$w" --ga 0.7 | tail -1)
        paste -d, <(echo "$row") <(echo "$ref") | awk -F, '{
            n = NF / 2; for (i = 2; i < n; i++) { d = $i - $(i + n); if (d < 0) d = -d
                s = $i < 0 ? -$i : $i; if (d > 1e-8 * (1 + s)) exit 1 }
            if ($n != "ok" || $(2 * n) != "ok") exit 1 }' \
            || fail "$m at $w: spectrum '$row' vs solve '$ref'"
    done
done
# harmonic balance rows
hb=$("$ssi" spectrum --model paper --grid 0.4:0.6:2 --chi 5 --harmonics 7 | tail -1)
ref=$("$ssi" solve --model paper --omega 0.6 --chi 5 --harmonics 7 2>/dev/null | tail -1)
# the same HB solution from a KB start reached along another path: 1e-8
paste -d, <(echo "$hb") <(echo "$ref") | awk -F, '{
    n = NF / 2; for (i = 1; i <= n; i++) {
        if ($i ~ /^[a-z;_R0-9-]+$/ && $i !~ /^-?[0-9]/) { if ($i != $(i + n)) exit 1; continue }
        d = $i - $(i + n); if (d < 0) d = -d; s = $i < 0 ? -$i : $i
        if (d > 1e-8 * (1 + s)) exit 1 } }' || fail "HB row: $hb vs $ref"

expect_bad "--omega-min: invalid value" spectrum --model paper --omega-min -1
expect_bad "--grid" spectrum --model paper --grid 1:0.5:3
expect_bad "expected an integer in \[1, 63\]" spectrum --model paper --grid 0.5:1:3 --harmonics 0
expect_bad "--chi" spectrum --model paper --grid 0.5:1:3 --chi -1
expect_bad "unknown model" spectrum --model nosuch --grid 0.5:1:3

[ $nfail -eq 0 ] && echo "PASS cli_spectrum_models" || echo "cli_spectrum_models: $nfail failure(s)"
exit $((nfail > 0))
