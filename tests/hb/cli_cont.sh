#!/usr/bin/env bash
# cli_cont.sh SSI: `ssi spectrum --model NAME` without --grid, the
# continuation spectrum, for every declared model at a non-default input
# (--ga 0.7): it runs from omega-min (kind start) to omega-max (kind end);
# every 50th row's named outputs equal `ssi solve --model` at that omega
# (no fold at these inputs, so one branch; 1e-8, the two KB solves'
# tolerance); with --harmonics 3 the same for every column of `ssi solve
# --harmonics 3` (1e-8, two HB solves from different starts); bad input
# exits 2 with one line naming option, value and range, and no output;
# and a continuation that once stopped short runs to the end.
set -uo pipefail
ssi=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
nfail=0
fail() { echo "FAIL: $*"; nfail=$((nfail + 1)); }

# the numeric columns of row $1 and reference $2 agree to 1e-8 relative,
# the words exactly; the row may carry extra trailing columns (branch,kind)
same_row() {
    paste -d, <(echo "$1") <(echo "$2") | awk -F, -v nr="$3" '{
        n = NF - nr; for (i = 1; i <= nr; i++) {
            a = $i; b = $(n + i)
            if (a !~ /^-?[0-9]/ || b !~ /^-?[0-9]/) { if (a != b) exit 1; continue }
            d = a - b; if (d < 0) d = -d; s = a < 0 ? -a : a
            if (d > 1e-8 * (1 + s)) exit 1 } }'
}

models=$("$ssi" solve --model nonexistent --omega 1 2>&1 | sed 's/.*expected one of: //; s/,//g')
[ -n "$models" ] || fail "no model list"
for m in $models; do
    "$ssi" spectrum --model "$m" --ga 0.7 >"$tmp/s.csv" || fail "$m: exit $?"
    head -1 "$tmp/s.csv" | grep -q ',stable,status,branch,kind$' || fail "$m: header $(head -1 "$tmp/s.csv")"
    sed -n 2p "$tmp/s.csv" | grep -q '^0.05,.*,start$' || fail "$m: first row $(sed -n 2p "$tmp/s.csv")"
    tail -1 "$tmp/s.csv" | grep -q '^3,.*,end$' || fail "$m: last row $(tail -1 "$tmp/s.csv")"
    [ "$(wc -l <"$tmp/s.csv")" -gt 100 ] || fail "$m: $(wc -l <"$tmp/s.csv") lines"
    nout=$(head -1 "$tmp/s.csv" | awk -F, '{ print NF - 4 }')
    awk -F, 'NR > 1 && NR % 50 == 0' "$tmp/s.csv" >"$tmp/rows"
    while IFS= read -r row; do
        w=${row%%,*}
        ref=$("$ssi" solve --model "$m" --omega "$w" --ga 0.7 | tail -1)
        # solve's columns: omega, outputs, status; the row's: ..., stable, status
        same_row "$(echo "$row" | cut -d, -f1-"$nout")" "$(echo "$ref" | cut -d, -f1-"$nout")" \
            "$nout" || fail "$m at $w: spectrum '$row' vs solve '$ref'"
    done <"$tmp/rows"
done

# harmonic balance continuation against point solves
for m in paper two-storey; do
    "$ssi" spectrum --model "$m" --ga 0.7 --omega-min 0.3 --omega-max 2 --harmonics 3 \
        >"$tmp/h.csv" 2>"$tmp/herr" || fail "$m HB: exit $?"
    hdr=$("$ssi" solve --model "$m" --omega 1 --ga 0.7 --harmonics 3 2>/dev/null | head -1)
    [ "$(head -1 "$tmp/h.csv")" = "$hdr,branch,kind" ] || fail "$m HB header $(head -1 "$tmp/h.csv")"
    nc=$(echo "$hdr" | awk -F, '{ print NF }')
    sed -n 2p "$tmp/h.csv" | grep -q '^0.3,.*,0,start$' || fail "$m HB first row"
    tail -1 "$tmp/h.csv" | grep -q '^2,.*,0,end$' || fail "$m HB last row"
    awk -F, 'NR > 1 && NR % 40 == 0' "$tmp/h.csv" >"$tmp/rows"
    [ -s "$tmp/rows" ] || fail "$m HB: no rows compared"
    while IFS= read -r row; do
        w=${row%%,*}
        ref=$("$ssi" solve --model "$m" --omega "$w" --ga 0.7 --harmonics 3 2>/dev/null | tail -1)
        # the residual column is the solver's own rounding: not compared
        r1=$(echo "$row" | cut -d, -f1-"$nc" | awk -F, -v OFS=, -v k=$((nc - 4)) '{ $k = 0; print }')
        r2=$(echo "$ref" | awk -F, -v OFS=, -v k=$((nc - 4)) '{ $k = 0; print }')
        same_row "$r1" "$r2" "$nc" || fail "$m HB at $w: '$row' vs solve '$ref'"
    done <"$tmp/rows"
done

expect_bad() {
    local needle=$1; shift
    "$ssi" "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    if [ $rc -ne 2 ] || [ -s "$tmp/out" ] || [ "$(wc -l <"$tmp/err")" -ne 1 ] ||
       ! grep -q -- "$needle" "$tmp/err"; then
        fail "$* -> rc=$rc, out=$(head -c 200 "$tmp/out"), err=$(cat "$tmp/err")"
    fi
}
# inputs where the HB(7) continuation of three-element once stopped at
# Omega = 0.0789 (step_underflow): three zeros of an element's d' fell in
# one sampling interval of the reversal search (docs/hb-element.md, "Event
# location and its resolution"); it must run through to omega-max
"$ssi" spectrum --model three-element --harmonics 7 --chi 27.61 --h-ratio 2.198 --alpha 0.2937 \
    --ebar 0.02673 --omega-theta 1.147 --ga 4.2 --zeta-x 0.03261 --zeta-theta 0.0712 \
    >"$tmp/s3.csv" 2>/dev/null || fail "three-element HB(7) at the former stop: exit $?"
tail -1 "$tmp/s3.csv" | grep -q '^3,.*,end$' || fail "three-element HB(7): last row $(tail -1 "$tmp/s3.csv" | cut -c1-80)"

expect_bad "--omega-min: invalid value '0': expected a number in (0, inf)" \
    spectrum --model rigid --omega-min 0
expect_bad "--omega-max: invalid value '0.01': expected a number in (omega-min=0.05, inf)" \
    spectrum --model rigid --omega-max 0.01
expect_bad "--omega-max: invalid value '1': expected a number in (omega-min=2, inf)" \
    spectrum --model paper --omega-min 2 --omega-max 1
expect_bad "--grid: invalid value '0.5:1:3': cannot be combined with --omega-min" \
    spectrum --model paper --grid 0.5:1:3 --omega-min 0.2
expect_bad "--harmonics: invalid value '64': expected an integer in \[1, 63\]" \
    spectrum --model paper --harmonics 64
expect_bad "--harmonics: invalid value '2.5': expected an integer in \[1, 63\]" \
    spectrum --model paper --harmonics 2.5
expect_bad "--odd: needs --harmonics H with H in \[2, 63\]" spectrum --model paper --odd
expect_bad "--ga" spectrum --model paper --ga -1 --harmonics 3

[ $nfail -eq 0 ] && echo "PASS cli_cont" || echo "cli_cont: $nfail failure(s)"
exit $((nfail > 0))
