#!/usr/bin/env bash
# cli_hb.sh SSI: `ssi solve --model M --harmonics H` end to end: the columns
# issue 11 prescribes for paper, H = 1 against KB's own columns at a
# non-default point, the harmonic content file, the gauge report at
# alpha = 0, every declared model at a non-default point, and bad input
# (exit 2, one line naming the option, the value and the range, no output).
set -uo pipefail
ssi=$1
. "$(dirname "$0")/../cli_lib.sh"
pt=(--chi 5 --ebar 0.35 --omega-theta 1.3 --alpha 0.05 --h-ratio 2)

out=$("$ssi" solve --model paper --omega 1.1 "${pt[@]}" --harmonics 15) || fail "H=15 exit $?"
[ "$(echo "$out" | head -1)" = \
  "omega,A1,phi1,A2,phi2,A3,A4,mu1,mu2,mean1,mean2,top_harmonic,status,stable,floquet_rho,residual,neutral,history_dependent,top_peak,warning" ] \
    || fail "paper header: $(echo "$out" | head -1)"
echo "$out" | tail -1 | awk -F, '$13 != "ok" || $12 <= 0 || $12 > 1e-3 || $14 != "stable" || $15 >= 1 || $16 > 1e-9 { exit 1 }' \
    || fail "H=15 row: $(echo "$out" | tail -1)"

# the steady state is half-wave symmetric: both element means are 0 (to
# 1e-12 of the element's amplitude A3, A4)
echo "$out" | tail -1 | awk -F, '{ m1 = $10 < 0 ? -$10 : $10; m2 = $11 < 0 ? -$11 : $11
    if (m1 > 1e-12 * $6 || m2 > 1e-12 * $7) exit 1 }' || fail "H=15 means: $(echo "$out" | tail -1)"

# odd harmonics only, alpha 0.05 (both elements yield, none neutral): the
# same orbit as the full set's, so the same Floquet verdict and largest
# multiplier
full=$("$ssi" solve --model paper --omega 1.1 "${pt[@]}" --harmonics 7 | tail -1)
odd=$("$ssi" solve --model paper --omega 1.1 "${pt[@]}" --harmonics 7 --odd | tail -1)
paste -d, <(echo "$full") <(echo "$odd") | awk -F, '{ d = $15 - $35; if (d < 0) d = -d
    if ($14 != "stable" || $34 != "stable" || $17 != 0 || $37 != 0 || d > 1e-8) exit 1 }' \
    || fail "odd-only Floquet verdict against the full set's: $full / $odd"

# H = 1 is KB: the first seven columns of the KB solve to 1e-10
kb=$("$ssi" solve --model paper --omega 1.1 "${pt[@]}" | tail -1)
h1=$("$ssi" solve --model paper --omega 1.1 "${pt[@]}" --harmonics 2 --odd | tail -1)
paste -d, <(echo "$kb" | cut -d, -f1-7) <(echo "$h1" | cut -d, -f1-7) | awk -F, '{
    for (i = 1; i <= 7; i++) { d = $i - $(i + 7); if (d < 0) d = -d
        if (d > 1e-10 * (1 + ($i < 0 ? -$i : $i))) exit 1 } }' \
    || fail "H=1 (odd H=2) against KB: $kb / $h1"

# the harmonic content: one row per DOF and harmonic, amplitudes consistent
"$ssi" solve --model paper --omega 1.1 "${pt[@]}" --harmonics 7 --harmonics-out "$tmp/h.csv" >/dev/null \
    || fail "harmonics-out exit $?"
[ "$(head -1 "$tmp/h.csv")" = "dof,k,cos,sin,amplitude" ] || fail "harmonics header"
[ "$(wc -l <"$tmp/h.csv")" = 17 ] || fail "harmonics rows $(wc -l <"$tmp/h.csv") (expected 1 + 2 x 8)"
awk -F, 'NR > 1 && $2 > 0 { a = sqrt($3 * $3 + $4 * $4); d = a - $5; if (d < 0) d = -d; if (d > 1e-12 * (1 + a)) exit 1 }' \
    "$tmp/h.csv" || fail "harmonic amplitudes"

# alpha = 0: both means are neutral and pinned; peaks reported history-dependent
row=$("$ssi" solve --model paper --omega 0.9 --alpha 0 --harmonics 7 | tail -1)
echo "$row" | awk -F, '$17 != 2 || $18 != "R1;R2" || $14 != "stable" { exit 1 }' || fail "alpha=0 gauge: $row"

# the same with odd harmonics only: no mean to pin, but the time-domain
# family is the same, so the verdict is still stable (not undetermined)
row=$("$ssi" solve --model paper --omega 0.9 --alpha 0 --harmonics 7 --odd | tail -1)
echo "$row" | awk -F, '$14 != "stable" || $15 >= 1 { exit 1 }' || fail "alpha=0 odd Floquet: $row"

# every declared model solves at a non-default frequency
for m in $("$ssi" solve --model nonexistent --omega 1 2>&1 | sed 's/.*expected one of: //; s/,//g'); do
    r=$("$ssi" solve --model "$m" --omega 0.85 --harmonics 5 | tail -1)
    case "$r" in *,ok,stable,*) ;; *) fail "$m H=5: $r" ;; esac
done

# the built-in variant's path goes to its declared model: the same row
[ "$("$ssi" solve --variant paper --omega 1.1 "${pt[@]}" --harmonics 15)" = "$out" ] \
    || fail "ssi solve --variant paper --harmonics differs from --model paper"

# ssi study --harmonics: each case equals `ssi peak --harmonics` (and a
# spectrum case `ssi spectrum --harmonics`), whatever the thread count
st1=$("$ssi" study --vary chi=5,30 --harmonics 7 --threads 1)
st2=$("$ssi" study --vary chi=5,30 --harmonics 7 --threads 2)
[ "$st1" = "$st2" ] || fail "study --harmonics depends on the thread count"
pk=$("$ssi" peak --chi 30 --harmonics 7 | tail -1)
[ "$(echo "$st1" | awk -F, '$1 == 1' | cut -d, -f3-)" = "$pk" ] \
    || fail "study case chi=30 differs from ssi peak --harmonics: $(echo "$st1" | tail -1) / $pk"
sp=$("$ssi" spectrum --grid 0.5:1.5:3 --chi 30 --harmonics 7 | tail -n +2)
[ "$("$ssi" study --vary chi=5,30 --what spectrum --grid 0.5:1.5:3 --harmonics 7 | awk -F, '$1 == 1' | cut -d, -f3-)" = "$sp" ] \
    || fail "study spectrum case differs from ssi spectrum --harmonics"

# every command that takes --harmonics says so in its --help, with the range
for c in solve spectrum peak study verify findings; do
    h=$("$ssi" $c --help)
    # a here-string, not a pipe: under pipefail, grep -q leaving early
    # would fail the writer with SIGPIPE
    grep -q -- "^  --harmonics H" <<<"$h" || fail "$c --help: no --harmonics"
done
h=$("$ssi" solve --help)
grep -q "in \[1, 63\]" <<<"$h" || fail "solve --help: no --harmonics range"

expect_bad "invalid value '0': expected an integer in \[1, 63\]" solve --model paper --omega 1 --harmonics 0
expect_bad "invalid value '-3': expected an integer in \[1, 63\]" solve --model paper --omega 1 --harmonics -3
expect_bad "invalid value '2.5': expected an integer in \[1, 63\]" solve --model paper --omega 1 --harmonics 2.5
expect_bad "invalid value '64': expected an integer in \[1, 63\]" solve --model paper --omega 1 --harmonics 64
expect_bad "--odd: needs --harmonics" solve --model paper --omega 1 --odd
expect_bad "invalid value '0': expected an integer in \[1, 63\]" study --vary chi=5,30 --harmonics 0
expect_bad "--odd: needs --harmonics" study --vary chi=5,30 --odd
expect_bad "--variant: invalid value 'nosuch' with --harmonics" solve --variant nosuch --omega 1 --harmonics 7
expect_bad "--harmonics-out: needs --harmonics" solve --model paper --omega 1 --harmonics-out "$tmp/x"
[ -e "$tmp/x" ] && fail "a refused run wrote its --harmonics-out file"

# an unwritable --harmonics-out fails before any output: exit 1, one line
# naming the path as given, nothing on stdout
"$ssi" solve --model paper --omega 1 --harmonics 7 --harmonics-out "$tmp/no/h.csv" \
    >"$tmp/o" 2>"$tmp/e"; rc=$?
{ [ $rc -eq 1 ] && [ ! -s "$tmp/o" ] && [ "$(wc -l <"$tmp/e")" = 1 ] &&
  grep -qF -- "cannot write '$tmp/no/h.csv': " "$tmp/e"; } ||
    fail "unwritable --harmonics-out: exit $rc, stdout $(wc -c <"$tmp/o") B, $(cat "$tmp/e")"
# a point HB does not solve (G_a 1e160 overflows the KB start: exit 3)
# leaves an existing --harmonics-out untouched
echo keep >"$tmp/k.csv"
"$ssi" solve --model paper --omega 1 --harmonics 7 --harmonics-out "$tmp/k.csv" --ga 1e160 \
    >/dev/null 2>&1; rc=$?
{ [ $rc -eq 3 ] && [ "$(cat "$tmp/k.csv")" = keep ]; } ||
    fail "unsolved point: exit $rc, --harmonics-out now $(head -2 "$tmp/k.csv")"
ls "$tmp" | grep -q '\.tmp\.' && fail "a temporary left behind: $(ls "$tmp")"

[ $nfail -eq 0 ] && echo "PASS cli_hb" || echo "cli_hb: $nfail failure(s)"
exit $((nfail > 0))
