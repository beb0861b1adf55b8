#!/usr/bin/env bash
# cli_auto_tail.sh SSI: `--auto-tail` (the slaved tail only where the order-H
# state is truncated, docs/hb-tail.md "Where truncated only") end to end on
# `ssi spectrum` (grid and continuation; every model file at an input off
# its defaults), `ssi solve`, `ssi peak`, `ssi study` and `ssi verify`.
# Its rule is checked against the plain rows' warning column, which
# ssi_hb_point_finish computes after a fresh residual: a row takes the tail
# exactly where the plain row warns "truncation", and is then the `--tail`
# row; elsewhere it is the plain row.  Bad input: exit 2, one line naming
# the option and the range.
set -uo pipefail
ssi=$1
. "$(dirname "$0")/../cli_lib.sh"
# soft soil, alpha = 0.1, at H = 15: truncated yielding rows, untruncated
# yielding rows (Omega 0.9 and 1.1) and elastic ones
pt=(--model paper --chi 5 --alpha 0.1)

# rule_counts PLAIN AUTO TAILED K H: row by row, AUTO is TAILED where
# PLAIN's warning says truncation (and its tail column K), else PLAIN with
# tail H; prints the counts of tailed and plain rows, exit 1 on a mismatch
rule_counts() {
    paste -d'|' "$1" "$2" "$3" | awk -F'|' -v K="$4" -v H="$5" '
        NR == 1 { nh = split($1, h, ","); for (i = 1; i <= nh; i++) c[h[i]] = i
                  if ($2 != $1 ",tail" && $2 != $3) exit 1; next }
        { np = split($1, p, ","); na = split($2, a, ",")
          if ($1 ~ /^omega/) next
          w = p[c["warning"]]
          if (w ~ /truncation/) { if ($2 != $3 || a[na] != K) exit 1; nt++ }
          else if ($2 != $1 "," H) exit 1
          else nu++ }
        END { print nt + 0, nu + 0 }'
}
# same_rule PLAIN AUTO TAILED K H: rule_counts, with a row of each kind
same_rule() {
    local n
    n=$(rule_counts "$@") || return 1
    set -- $n
    [ "$1" -gt 0 ] && [ "$2" -gt 0 ]
}

"$ssi" spectrum "${pt[@]}" --grid 0.3:1.4:12 --harmonics 15 >"$tmp/p.csv" 2>/dev/null
"$ssi" spectrum "${pt[@]}" --grid 0.3:1.4:12 --harmonics 15 --auto-tail >"$tmp/a.csv" 2>/dev/null ||
    fail "spectrum --auto-tail exit $?"
"$ssi" spectrum "${pt[@]}" --grid 0.3:1.4:12 --harmonics 15 --tail >"$tmp/t.csv" 2>/dev/null
same_rule "$tmp/p.csv" "$tmp/a.csv" "$tmp/t.csv" 31 15 ||
    fail "spectrum --grid --auto-tail against plain and --tail (rule $?): $(cat "$tmp/a.csv")"
# the tailed rows clear their truncation warning (order 31 resolves them)
awk -F, 'NR > 1 && $NF == 31 && $(NF - 1) ~ /truncation/ { exit 1 }' "$tmp/a.csv" ||
    fail "a tailed row still truncated: $(cat "$tmp/a.csv")"

# the continuation: the curve is of the order-15 equations either way, so
# row i is plain row i, or --tail's row i where that one is truncated (the
# tail column moved last, after branch and kind)
"$ssi" spectrum "${pt[@]}" --omega-min 0.8 --omega-max 1.3 --harmonics 15 >"$tmp/cp.csv" 2>/dev/null
for m in a t; do
    f=$([ $m = a ] && echo --auto-tail || echo --tail)
    "$ssi" spectrum "${pt[@]}" --omega-min 0.8 --omega-max 1.3 --harmonics 15 $f 2>/dev/null |
        awk -F, -v OFS=, '{ t = $(NF - 2); $(NF - 2) = $(NF - 1); $(NF - 1) = $NF; $NF = t; print }' \
            >"$tmp/c$m.csv"
done
same_rule "$tmp/cp.csv" "$tmp/ca.csv" "$tmp/ct.csv" 31 15 ||
    fail "continuation --auto-tail (rule $?): $(head -5 "$tmp/ca.csv")"

# every model file, at an input off its defaults, H = 7 (where more rows
# are truncated): the rule row by row, and over all models both kinds of
# row (adding a model file adds its case)
models=$("$ssi" solve --model nonexistent --omega 1 2>&1 | sed 's/.*expected one of: //; s/,//g')
all_t=0; all_u=0; nm=0
for m in $models; do
    opts=(--alpha 0.15 --ebar 0.35 --omega-theta 1.25 --ga 1.7)
    "$ssi" solve --model "$m" --help 2>&1 | grep -qE -- '^ *--chi( |$)' && opts+=(--chi 7 --h-ratio 2.5)
    for f in "" --auto-tail --tail; do
        # shellcheck disable=SC2086
        "$ssi" spectrum --model "$m" --grid 0.1:2.4:12 --harmonics 7 "${opts[@]}" $f \
            >"$tmp/m$f.csv" 2>/dev/null
    done
    n=$(rule_counts "$tmp/m.csv" "$tmp/m--auto-tail.csv" "$tmp/m--tail.csv" 15 7) ||
        { fail "model $m: --auto-tail against plain and --tail: $(cat "$tmp/m--auto-tail.csv")"; continue; }
    set -- $n
    all_t=$((all_t + $1)); all_u=$((all_u + $2)); nm=$((nm + 1))
done
echo "every model at H = 7: $nm models, $all_t tailed rows, $all_u plain rows"
[ "$nm" -ge 6 ] && [ "$all_t" -gt 0 ] && [ "$all_u" -gt 0 ] ||
    fail "models: $nm checked, $all_t tailed and $all_u plain rows"

# solve: one flagged point and one not
for w in 0.5 0.9; do
    p=$("$ssi" solve "${pt[@]}" --omega $w --harmonics 15 2>/dev/null)
    a=$("$ssi" solve "${pt[@]}" --omega $w --harmonics 15 --auto-tail 2>/dev/null)
    t=$("$ssi" solve "${pt[@]}" --omega $w --harmonics 15 --tail 2>/dev/null)
    if echo "$p" | tail -1 | grep -q truncation; then
        [ "$a" = "$t" ] || fail "solve --auto-tail at $w (truncated): $a / $t"
    else
        [ "$(echo "$a" | tail -1)" = "$(echo "$p" | tail -1),15" ] || fail "solve --auto-tail at $w: $a / $p"
    fi
done

# peak over a range whose peak rows are truncated at H = 7: every HB solve
# near the peak takes the tail, so the row is --tail's
pa=$("$ssi" peak "${pt[@]}" --omega-min 0.3 --omega-max 1.2 --harmonics 7 --auto-tail 2>/dev/null)
pt7=$("$ssi" peak "${pt[@]}" --omega-min 0.3 --omega-max 1.2 --harmonics 7 --tail 2>/dev/null)
pp=$("$ssi" peak "${pt[@]}" --omega-min 0.3 --omega-max 1.2 --harmonics 7 2>/dev/null | tail -1)
[ "$pa" = "$pt7" ] || fail "peak --auto-tail against --tail: $pa / $pt7"
[ "$(echo "$pa" | tail -1 | cut -d, -f1)" != "$(echo "$pp" | cut -d, -f1)" ] ||
    fail "peak --auto-tail equals the plain peak: $pa / $pp"

# study: a case's row is `ssi peak --auto-tail`'s at its inputs
st=$("$ssi" study --model paper --alpha 0.1 --vary chi=5,30 --harmonics 7 --auto-tail 2>/dev/null)
ps=$("$ssi" peak --model paper --alpha 0.1 --chi 5 --harmonics 7 --auto-tail 2>/dev/null | tail -1)
[ "$(echo "$st" | sed -n 2p | cut -d, -f3-)" = "$ps" ] || fail "study --auto-tail case 0: $st / $ps"

# verify: hb_tail is 31 exactly where the plain row's top_harmonic or
# top_peak is above 1e-3 (its warning), 15 elsewhere
v=$("$ssi" verify "${pt[@]}" --grid 0.5:1.1:4 --harmonics 15 --auto-tail 2>/dev/null) ||
    fail "verify --auto-tail exit $?"
w=$("$ssi" verify "${pt[@]}" --grid 0.5:1.1:4 --harmonics 15 2>/dev/null)
paste -d'|' <(echo "$w") <(echo "$v") | awk -F'|' '
    NR == 1 { n = split($1, h, ","); for (i = 1; i <= n; i++) c[h[i]] = i; next }
    { split($1, p, ","); na = split($2, a, ",")
      tr = p[c["top_harmonic"]] > 1e-3 || p[c["top_peak"]] > 1e-3
      if (a[na] != (tr ? 31 : 15)) exit 1; if (tr) nt++; else nu++ }
    END { exit !(nt > 0 && nu > 0) }' || fail "verify --auto-tail hb_tail: $v / $w"

expect_bad "--auto-tail: not with --tail" solve --model paper --omega 1 --harmonics 7 --tail --auto-tail
expect_bad "--tail: not with --auto-tail" spectrum --model paper --grid 0.5:1:3 --harmonics 7 --auto-tail --tail
expect_bad "--auto-tail: not with --tail" verify --grid 0.5:1:2 --harmonics 7 --tail --auto-tail
expect_bad "--auto-tail: not with --tail" study --vary chi=5,30 --harmonics 7 --tail --auto-tail
expect_bad "--auto-tail: needs --harmonics H with H in \[2, 62\]" solve --model paper --omega 1 --auto-tail
expect_bad "--auto-tail: needs --harmonics H with H in \[2, 62\]" peak --model paper --harmonics 63 --auto-tail
expect_bad "--auto-tail: needs --harmonics H with H in \[2, 62\]" spectrum --model paper --grid 0.5:1:3 --auto-tail
expect_bad "--auto-tail: needs --harmonics H with H in \[2, 62\]" verify --model paper --omega 1 --auto-tail
expect_bad "--auto-tail: needs --harmonics H with H in \[2, 62\]" study --model paper --vary chi=5,30 --auto-tail

[ $nfail -eq 0 ] && echo "PASS cli_auto_tail" || echo "cli_auto_tail: $nfail failure(s)"
exit $((nfail > 0))
