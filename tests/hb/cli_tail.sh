#!/usr/bin/env bash
# cli_tail.sh SSI: `--tail` (the slaved tail, ssi_hb_tail) end to end on
# `ssi solve`, `ssi spectrum` (grid and continuation), `ssi peak`, `ssi
# study` and `ssi verify`: the tail column, the state it
# reports against the order-(2H + 1) solve it approximates, the harmonic
# content up to 2H + 1, an elastic point (the tail is exactly 0), and bad
# input (exit 2, one line naming the option and the range, no output).
set -uo pipefail
ssi=$1
. "$(dirname "$0")/../cli_lib.sh"
# a soft tall building that yields (the documented worst case), off the defaults
pt=(--chi 5 --alpha 0.1 --ebar 0.3 --omega-theta 1.2)

h=$("$ssi" solve --model paper --omega 0.5 "${pt[@]}" --harmonics 15 2>/dev/null | tail -1)
t=$("$ssi" solve --model paper --omega 0.5 "${pt[@]}" --harmonics 15 --tail 2>/dev/null) ||
    fail "--tail exit $?"
k=$("$ssi" solve --model paper --omega 0.5 "${pt[@]}" --harmonics 31 2>/dev/null | tail -1)
[ "$(echo "$t" | head -1 | awk -F, '{ print $NF }')" = tail ] || fail "tail header: $(echo "$t" | head -1)"
t=$(echo "$t" | tail -1)
[ "$(echo "$t" | awk -F, '{ print $NF }')" = 31 ] || fail "tail column: $t"
# A1..A4 (columns 2, 4, 6, 7) and the true peaks mu1, mu2 (8, 9): the tail
# brings H = 15 at least five times closer to H = 31 (measured 9.8 times
# on A1, 25 to 540 on the others)
paste -d, <(echo "$h") <(echo "$t") <(echo "$k") | awk -F, '{
    n = 20; split("2 4 6 7 8 9", c, " ")  # h: 1..20, t: 21..41 (tail), k: 42..61
    for (i in c) { j = c[i]; dh = $j - $(j + 2 * n + 1); dt = $(j + n) - $(j + 2 * n + 1)
        if (dh < 0) dh = -dh; if (dt < 0) dt = -dt
        if (!(dh > 1e-6) || dt > 0.2 * dh) exit 1 } }' ||
    fail "H = 15 with the tail against H = 31: $h / $t / $k"

# the harmonic content of the tailed state runs to k = 31
"$ssi" solve --model paper --omega 0.5 "${pt[@]}" --harmonics 15 --tail \
    --harmonics-out "$tmp/h.csv" >/dev/null 2>&1 || fail "--harmonics-out exit $?"
[ "$(wc -l <"$tmp/h.csv")" = $((1 + 2 * 32)) ] || fail "harmonic rows: $(wc -l <"$tmp/h.csv")"
awk -F, 'NR > 1 && $2 > 15 && $5 > 0 { n++ } END { exit !(n > 0) }' "$tmp/h.csv" ||
    fail "no harmonic above 15 in the tailed content"

# an elastic point (alpha = 1): no tail, the row is the plain one
e1=$("$ssi" solve --model paper --omega 0.7 --alpha 1 --harmonics 7 | tail -1)
e2=$("$ssi" solve --model paper --omega 0.7 --alpha 1 --harmonics 7 --tail | tail -1)
[ "$e2" = "$e1,15" ] || fail "elastic tail: $e1 / $e2"

# spectrum --grid: every row carries the column
"$ssi" spectrum --model paper "${pt[@]}" --grid 0.4:1.6:4 --harmonics 7 --tail >"$tmp/s.csv" 2>/dev/null ||
    fail "spectrum --tail exit $?"
awk -F, 'NR == 1 && $NF != "tail" { exit 1 } NR > 1 && $NF != 15 { exit 1 }
         END { exit NR != 5 }' "$tmp/s.csv" || fail "spectrum tail column: $(cat "$tmp/s.csv")"

# the continuation (spectrum without --grid): every row carries the tail,
# and its first row (Omega = 0.5) is `ssi solve --tail` there: A1..A4,
# mu1, mu2 to 1e-7 (the same order-7 solution to 1e-8, but the tail's
# chord step runs on J at the point there and on the Newton solve's last
# factors in solve: measured 1.1e-8 apart, 8e-7 with the rounds stopped
# at a drop of 0.05, where the tail itself is 3e-5 to 2e-4 from the
# order-15 solution)
"$ssi" spectrum --model paper "${pt[@]}" --omega-min 0.5 --omega-max 1.2 --harmonics 7 --tail \
    >"$tmp/c.csv" 2>/dev/null || fail "continuation --tail exit $?"
awk -F, 'NR == 1 && $(NF - 2) != "tail" { exit 1 } NR > 1 && $(NF - 2) != 15 { exit 1 }
         END { exit NR < 10 }' "$tmp/c.csv" || fail "continuation tail column: $(head -3 "$tmp/c.csv")"
c1=$(sed -n 2p "$tmp/c.csv")
s1=$("$ssi" solve --model paper --omega 0.5 "${pt[@]}" --harmonics 7 --tail 2>/dev/null | tail -1)
paste -d, <(echo "$c1") <(echo "$s1") | awk -F, '{ split("2 4 6 7 8 9", c, " ")
    for (i in c) { j = c[i]; d = $j - $(j + 23); if (d < 0) d = -d
        if (d > 1e-7 * (1 + ($j < 0 ? -$j : $j))) exit 1 } }' ||
    fail "continuation's first tailed row against solve --tail: $c1 / $s1"

# ssi peak: the true peaks of the tailed orbits (H = 7 to 15) against
# H = 15's (mu1 at Omega 0.4 off by 6.3e-3 plain, 3.2e-6 with the tail), and
# the count of unsettled points, 0 here
pk=$("$ssi" peak --model paper "${pt[@]}" --omega-min 0.4 --omega-max 1.2 --harmonics 7 --tail 2>/dev/null)
p7=$("$ssi" peak --model paper "${pt[@]}" --omega-min 0.4 --omega-max 1.2 --harmonics 7 2>/dev/null | tail -1)
p15=$("$ssi" peak --model paper "${pt[@]}" --omega-min 0.4 --omega-max 1.2 --harmonics 15 2>/dev/null | tail -1)
[ "$(echo "$pk" | head -1)" = "mu1,omega_mu1,mu2,omega_mu2,top_harmonic,top_peak,hb_failed,tail_unsettled,status" ] ||
    fail "peak --tail header: $(echo "$pk" | head -1)"
paste -d, <(echo "$pk" | tail -1) <(echo "$p7") <(echo "$p15") | awk -F, '{
    dt = $1 - $18; dp = $10 - $18; if (dt < 0) dt = -dt; if (dp < 0) dp = -dp
    if ($8 != 0 || $9 != "ok" || !(dp > 1e-4) || dt > 0.2 * dp) exit 1 }' ||
    fail "peak --tail against H = 7 and 15: $(echo "$pk" | tail -1) / $p7 / $p15"

# ssi study (declared and variant): a case's peak row is `ssi peak --tail`'s
# at its inputs, and every spectrum row carries the tail column
st=$("$ssi" study --model paper --vary chi=5,30 --harmonics 7 --tail --threads 2 2>/dev/null)
ps=$("$ssi" peak --model paper --chi 5 --harmonics 7 --tail 2>/dev/null | tail -1)
[ "$(echo "$st" | sed -n 2p | cut -d, -f3-)" = "$ps" ] || fail "study --tail case 0 against peak --tail: $st / $ps"
sv=$("$ssi" study --vary chi=5,30 --harmonics 7 --tail 2>/dev/null | head -1)
[ "$sv" = "case,chi,mu1,omega_mu1,mu2,omega_mu2,top_harmonic,top_peak,hb_failed,tail_unsettled,status" ] ||
    fail "variant study --tail header: $sv"
"$ssi" study --model paper --vary chi=5,30 --what spectrum --grid 0.4:1.2:3 --harmonics 7 --tail \
    2>/dev/null | awk -F, 'NR == 1 && $NF != "tail" { exit 1 } NR > 1 && $NF != 15 { exit 1 }
                          END { exit NR != 7 }' || fail "study spectrum --tail rows"

# ssi verify (variant and declared paths): the hb_tail column, and the HB
# error against the time history smaller with the tail (err_A2_hb at
# Omega 0.5, chi 5: 4.9e-4 plain, 1.5e-4 with the tail)
for sel in "--grid 0.5:0.5:1" "--model paper --omega 0.5"; do
    v=$("$ssi" verify $sel --chi 5 --harmonics 15 --tail 2>/dev/null)
    w=$("$ssi" verify $sel --chi 5 --harmonics 15 2>/dev/null)
    paste -d, <(echo "$v" | tail -1) <(echo "$w" | tail -1) | awk -F, -v hv="$(echo "$v" | head -1)" '{
        n = split(hv, h, ","); for (i = 1; i <= n; i++) c[h[i]] = i
        t = $(c["err_A2_hb"]); p = $(n + c["err_A2_hb"]); if (t < 0) t = -t; if (p < 0) p = -p
        if ($n != 31 || h[n] != "hb_tail" || !(t < 0.5 * p)) exit 1 }' ||
        fail "verify $sel --tail: $(echo "$v" | tail -1) / $(echo "$w" | tail -1)"
done

# near a mode (k Omega on the first, 1, for a tail harmonic k): the rounds
# do not settle and the order-31 equations are solved by Newton instead;
# the row is `--harmonics 31`'s (to 1e-9 on A1.., mu1..), tail 31, no
# warning
u=$("$ssi" solve --model paper --omega 0.05 --harmonics 15 --tail 2>"$tmp/e" | tail -1)
p=$("$ssi" solve --model paper --omega 0.05 --harmonics 31 2>/dev/null | tail -1)
paste -d'|' <(echo "$u") <(echo "$p") | awk -F'|' '{ nu = split($1, a, ","); split($2, b, ",")
    if (a[nu] != 31 || a[nu - 1] != "-" || a[13] != "ok") exit 1
    for (i = 2; i <= 9; i++) { d = a[i] - b[i]; if (d < 0) d = -d; s = b[i] < 0 ? -b[i] : b[i]
        if (d > 1e-9 * (s > 1 ? s : 1)) exit 1 } }' || fail "tail by Newton: $u / $p"
[ ! -s "$tmp/e" ] || fail "tail by Newton printed: $(cat "$tmp/e")"
# the residual column of a tailed row is the order-K equations' max|R| at
# its state: at the solver's tolerance where Newton solved them, and
# between the solve's 1e-10 and 1e-4 where the rounds settled (soft soil,
# Omega = 0.5: 1.4e-6; the order-15 solve's own is 1.7e-13)
r=$(echo "$u" | cut -d, -f16)
awk -v r="$r" 'BEGIN { exit !(r <= 1e-10) }' || fail "tail by Newton: residual $r"
r=$("$ssi" solve --model paper --chi 5 --omega 0.5 --harmonics 15 --tail 2>/dev/null | tail -1 | cut -d, -f16)
awk -v r="$r" 'BEGIN { exit !(r > 1e-10 && r < 1e-4) }' || fail "tailed row's residual $r"

expect_bad "--tail: needs --harmonics H with H in \[2, 62\]" solve --model paper --omega 1 --tail
expect_bad "--tail: needs --harmonics H with H in \[2, 62\]" solve --model paper --omega 1 --harmonics 63 --tail
expect_bad "--tail: needs --harmonics H with H in \[2, 62\]" spectrum --model paper --grid 0.5:1:3 --tail
expect_bad "--tail: needs --harmonics H with H in \[2, 62\]" verify --grid 0.5:1:2 --tail
expect_bad "--tail: needs --harmonics H with H in \[2, 62\]" peak --model paper --tail
expect_bad "--tail: needs --harmonics H with H in \[2, 62\]" study --vary chi=5,30 --tail
expect_bad "--tail: needs --harmonics H with H in \[2, 62\]" study --model paper --vary chi=5,30 --tail
expect_bad "--tail: needs --harmonics H with H in \[2, 62\]" verify --model paper --omega 1 --harmonics 63 --tail

[ $nfail -eq 0 ] && echo "PASS cli_tail" || echo "cli_tail: $nfail failure(s)"
exit $((nfail > 0))
