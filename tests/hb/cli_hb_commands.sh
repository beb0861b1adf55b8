#!/usr/bin/env bash
# cli_hb_commands.sh SSI: `--harmonics H [--odd]` on spectrum, verify, peak
# and findings (issue 11, "Interface"): the columns, odd-only H = 2 (which
# is H = 1) against KB's own columns, HB errors against the time history
# below KB's, a history-dependent peak left uncompared, the HB peak as the maximum of the true peak (variant and
# --model agree, a fine HB grid does not exceed it), the findings columns
# and a finding HB overturns, and bad input (exit 2, one line, no output).
set -uo pipefail
ssi=$1
. "$(dirname "$0")/../cli_lib.sh"
hbcols="omega,A1,phi1,A2,phi2,A3,A4,mu1,mu2,mean1,mean2,top_harmonic,status,stable,floquet_rho,residual,neutral,history_dependent,top_peak,warning"

# ---- spectrum ----------------------------------------------------------------
"$ssi" spectrum --grid 0.3:2:5 --chi 5 --ebar 0.2 --harmonics 15 >"$tmp/s15.csv" || fail "spectrum H=15 exit $?"
[ "$(head -1 "$tmp/s15.csv")" = "$hbcols,branch" ] || fail "spectrum header: $(head -1 "$tmp/s15.csv")"
[ "$(wc -l <"$tmp/s15.csv")" = 6 ] || fail "spectrum rows: $(wc -l <"$tmp/s15.csv")"
awk -F, 'NR > 1 && ($13 != "ok" || $12 > 1e-2 || $16 > 1e-9 || $21 != 0) { exit 1 }' "$tmp/s15.csv" ||
    fail "spectrum H=15 rows: $(cat "$tmp/s15.csv")"
# odd-only H = 2 is H = 1: KB's first seven columns to 1e-10
"$ssi" spectrum --grid 0.3:2:5 --chi 5 --ebar 0.2 >"$tmp/kb.csv"
"$ssi" spectrum --grid 0.3:2:5 --chi 5 --ebar 0.2 --harmonics 2 --odd >"$tmp/h1.csv" || fail "spectrum odd H=2 exit $?"
paste -d, <(tail -n +2 "$tmp/kb.csv" | cut -d, -f1-7) <(tail -n +2 "$tmp/h1.csv" | cut -d, -f1-7) | awk -F, '{
    for (i = 1; i <= 7; i++) { d = $i - $(i + 7); if (d < 0) d = -d
        if (d > 1e-10 * (1 + ($i < 0 ? -$i : $i))) exit 1 } } END { if (NR != 5) exit 1 }' ||
    fail "spectrum odd H=2 against KB: $(paste -d'|' "$tmp/kb.csv" "$tmp/h1.csv")"
# ... and H = 15 is not KB where the elements yield (omega 0.725: A2 differs)
paste -d, <(sed -n 3p "$tmp/kb.csv" | cut -d, -f4) <(sed -n 3p "$tmp/s15.csv" | cut -d, -f4) |
    awk -F, '{ d = ($1 - $2) / $2; if (d < 0) d = -d; if (d < 1e-3) exit 1 }' || fail "H=15 equals KB at 0.725"
# continuation: one HB row per KB continuation point, with branch and kind
"$ssi" spectrum --chi 5 --harmonics 5 >"$tmp/c.csv" 2>"$tmp/c.err" || fail "continuation H=5 exit $?"
[ "$(head -1 "$tmp/c.csv")" = "$hbcols,branch,kind" ] || fail "continuation header: $(head -1 "$tmp/c.csv")"
[ "$(wc -l <"$tmp/c.csv")" = "$("$ssi" spectrum --chi 5 | wc -l)" ] || fail "continuation rows differ from KB's"
[ "$(tail -1 "$tmp/c.csv" | awk -F, '{ print $13 "," $NF }')" = "ok,end" ] || fail "continuation last row: $(tail -1 "$tmp/c.csv")"

# ---- verify: HB against the time history, beside KB ---------------------------
"$ssi" verify --grid 0.5:1.5:3 --chi 5 --harmonics 15 >"$tmp/v.csv" || fail "verify H=15 exit $?"
head -1 "$tmp/v.csv" | grep -q '^omega,A1_kb,A1_hb,A1_th,err_A1,err_A1_hb,A2_kb,' || fail "verify header: $(head -1 "$tmp/v.csv")"
# at omega 0.5 and 1 (yielding): every HB error (amplitudes, true peaks) below
# 5e-3, KB's largest above 1e-2
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    NR <= 3 { hb = 0; kb = 0
        split("A1 A2 A3 A4 mu1 mu2", q, " ")
        for (k = 1; k <= 6; k++) { e = $c["err_" q[k] "_hb"]; if (e < 0) e = -e; if (e > hb) hb = e
                                   e = $c["err_" q[k]]; if (e < 0) e = -e; if (e > kb) kb = e }
        if (hb >= 5e-3 || kb <= 1e-2 || $c["hb_status"] != "ok" || $c["status"] != "ok") exit 1 }' "$tmp/v.csv" ||
    fail "verify HB errors: $(cat "$tmp/v.csv")"
"$ssi" verify --model paper --omega 0.5 --chi 5 --harmonics 15 >"$tmp/vd.csv" || fail "verify --model H=15 exit $?"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { e = $c["err_A4_peak_hb"]; k = $c["err_A4_peak"]; if (e < 0) e = -e; if (k < 0) k = -k
      if (e >= 5e-3 || k <= 1e-2 || $c["hb_status"] != "ok") exit 1 }' "$tmp/vd.csv" ||
    fail "verify --model HB peak error: $(cat "$tmp/vd.csv")"
# a history-dependent peak is never compared: two-storey at omega 0.05, where
# R4 stays elastic (ssi solve lists it), leaves err_mu4_peak_hb empty and
# fills err_mu1_peak_hb (R1 yields)
"$ssi" solve --model two-storey --omega 0.05 --harmonics 15 2>/dev/null | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { if ($c["history_dependent"] != "R4") exit 1 }' || fail "two-storey 0.05: R4 not the history-dependent element"
"$ssi" verify --model two-storey --omega 0.05 --harmonics 15 >"$tmp/v2.csv" || fail "verify two-storey exit $?"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { if ($c["err_mu4_peak_hb"] != "" || $c["err_mu1_peak_hb"] == "" || $c["mu4_peak_hb"] == "") exit 1 }' "$tmp/v2.csv" ||
    fail "verify two-storey: history-dependent peak compared: $(cat "$tmp/v2.csv")"

# the elements' truncation indicator top_peak: two-storey at omega 0.05,
# H = 31, where the second mode (about 1.6) lies just above 31 omega.  The
# DOFs' top harmonic is below 1e-3 of the first, but R4's top harmonics are
# above 1e-3 of its half range: the row warns, and rightly, since R4's
# half range misses the time history's by more than 5e-3 (its mean is 0,
# so the time history's true peak is its half range).  Where H suffices
# (paper, chi 100, omega 1, H 31) neither indicator warns.
"$ssi" solve --model two-storey --omega 0.05 --harmonics 31 2>"$tmp/t.err" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { if (!($c["top_harmonic"] < 1e-3) || !($c["top_peak"] > 1e-3) || $c["warning"] != "truncation") exit 1 }' ||
    fail "two-storey 0.05 H=31: top_peak does not flag R4"
grep -q "top_peak" "$tmp/t.err" || fail "two-storey 0.05 H=31: no top_peak warning: $(cat "$tmp/t.err")"
"$ssi" verify --model two-storey --omega 0.05 --harmonics 31 | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { d = ($c["mu4_peak_hb"] - $c["mu4_peak_th"]) / $c["mu4_peak_th"]; if (d < 0) d = -d
      m = $c["mean_R4_th"]; if (m < 0) m = -m
      if (!(d > 5e-3) || !(m < 1e-6)) exit 1 }' || fail "two-storey 0.05 H=31: R4 half range not truncated"
# ... and at H = 63, past the mode, R4 is within 5e-4 of the time history
# and the row no longer warns
"$ssi" verify --model two-storey --omega 0.05 --harmonics 63 | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { d = ($c["mu4_peak_hb"] - $c["mu4_peak_th"]) / $c["mu4_peak_th"]; if (d < 0) d = -d
      if (!(d < 5e-4)) exit 1 }' || fail "two-storey 0.05 H=63: R4 half range not converged"
"$ssi" solve --model two-storey --omega 0.05 --harmonics 63 2>/dev/null | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { if (!($c["top_peak"] < 1e-3) || $c["warning"] != "-") exit 1 }' ||
    fail "two-storey 0.05 H=63: still warns"
"$ssi" solve --omega 1 --harmonics 31 | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { if (!($c["top_peak"] < 1e-3) || !($c["top_peak"] > 0) || $c["warning"] != "-") exit 1 }' ||
    fail "paper omega 1 H=31: a truncation warning where H suffices"

# verify reports both indicators beside the errors it measures, equal (to the
# rounding of the KB start) to ssi solve's at the same point, on both paths
ind() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } { print $c["top_harmonic"], $c["top_peak"] }'; }
read -r st sp < <("$ssi" solve --omega 0.4 --chi 5 --harmonics 15 2>/dev/null | ind)
for v in "verify --grid 0.4:0.4:1" "verify --model paper --omega 0.4"; do
    # shellcheck disable=SC2086
    read -r vt vp < <("$ssi" $v --chi 5 --harmonics 15 2>/dev/null | ind)
    awk -v a="$st" -v b="$sp" -v x="$vt" -v y="$vp" 'function r(u, v) { d = (u - v) / v; return d < 0 ? -d : d }
        BEGIN { exit !(b > 1e-3 && r(x, a) < 1e-9 && r(y, b) < 1e-9) }' ||
        fail "$v: top_harmonic, top_peak $vt $vp against solve's $st $sp"
done

# ---- peak: the true peak maximised over Omega ----------------------------------
pv=$("$ssi" peak --chi 5 --ebar 0.2 --harmonics 15 | tail -1) || fail "peak H=15 exit $?"
pm=$("$ssi" peak --model paper --chi 5 --ebar 0.2 --harmonics 15 | tail -1) || fail "peak --model H=15 exit $?"
pk=$("$ssi" peak --chi 5 --ebar 0.2 | tail -1)
[ "$(echo "$pv" | cut -d, -f8)" = "ok" ] || fail "peak row: $pv"
# a truncation indicator above 1e-3 at the maxima warns (top_peak 1.5e-3
# there), for the variant and --model; where H suffices, no warning
# (stderr captured first: a pipe into grep -q could end ssi by SIGPIPE)
w=$("$ssi" peak --chi 5 --ebar 0.2 --harmonics 15 2>&1 >/dev/null)
grep -q "^ssi: peak: warning: .*top_peak" <<<"$w" || fail "peak chi 5 H=15: no truncation warning"
w=$("$ssi" peak --model paper --chi 5 --ebar 0.2 --harmonics 15 2>&1 >/dev/null)
grep -q "^ssi: peak: warning: .*top_peak" <<<"$w" || fail "peak --model chi 5 H=15: no truncation warning"
[ -z "$("$ssi" peak --harmonics 31 2>&1 >/dev/null)" ] || fail "peak chi 100 H=31: a warning where H suffices"
# top_peak: each element's own indicator at its maximum, the larger of the
# two; ssi solve at omega_mu1 and omega_mu2 reports the larger over both
# elements there, so the peak's is positive and no more than theirs
read -r om1 om2 tpk < <(echo "$pv" | awk -F, '{ print $2, $4, $6 }')
for om in "$om1" "$om2"; do "$ssi" solve --chi 5 --ebar 0.2 --omega "$om" --harmonics 15 2>/dev/null; done |
    awk -F, -v t="$tpk" '$1 == "omega" { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { if ($c["top_peak"] > m) m = $c["top_peak"] } END { if (!(t > 0) || !(t <= m * (1 + 1e-6))) exit 1 }' ||
    fail "peak top_peak $tpk against solve at $om1, $om2"
paste -d, <(echo "$pv" | cut -d, -f1,3) <(echo "$pm" | cut -d, -f1,3) | awk -F, '{
    for (i = 1; i <= 2; i++) { d = ($i - $(i + 2)) / $i; if (d < 0) d = -d; if (d > 1e-9) exit 1 } }' ||
    fail "peak variant $pv against --model $pm"
# the true peak differs from KB's first-harmonic amplitude by more than 1%
paste -d, <(echo "$pv" | cut -d, -f1) <(echo "$pk" | cut -d, -f1) | awk -F, '{ d = ($1 - $2) / $2; if (d < 0) d = -d; if (d < 1e-2) exit 1 }' ||
    fail "peak HB $pv equals KB $pk"
# no point of a fine HB grid around omega_mu1 (40 points, omega_mu1 not among
# them) exceeds mu1, and the best is within 1e-6
read -r mu1 om1 < <(echo "$pv" | awk -F, '{ print $1, $2 }')
"$ssi" spectrum --chi 5 --ebar 0.2 --harmonics 15 \
    --grid "$(awk -v o="$om1" 'BEGIN { printf "%.10g:%.10g:40", o - 0.002, o + 0.002 }')" >"$tmp/g.csv"
awk -F, -v mu="$mu1" 'NR > 1 && $13 == "ok" && $8 > m { m = $8 } END { if (m > mu * (1 + 1e-12) || m < mu * (1 - 1e-6)) exit 1 }' "$tmp/g.csv" ||
    fail "peak mu1 $mu1 against the fine grid max $(awk -F, 'NR > 1 && $8 > m { m = $8 } END { print m }' "$tmp/g.csv")"
out=$("$ssi" peak --vary chi=5,100 --harmonics 7) || fail "peak --vary H=7 exit $?"
[ "$(echo "$out" | head -1)" = "chi,mu1,omega_mu1,mu2,omega_mu2,top_harmonic,top_peak,hb_failed,status" ] || fail "peak --vary header: $out"
[ "$(echo "$out" | tail -n +2 | cut -d, -f9 | sort -u)" = "ok" ] || fail "peak --vary rows: $out"

# ---- findings: the HB columns, and a finding HB overturns ----------------------
out=$("$ssi" findings --harmonics 15 --check alpha_lowers_peak_frequency_and_amplitude) || fail "findings H=15 exit $?"
[ "$(echo "$out" | head -1)" = "name,verdict,numbers,hb_verdict,hb_numbers,hb_top,hb_top_peak,hb_dropped" ] || fail "findings header: $out"
echo "$out" | tail -1 | grep -q '^alpha_lowers_peak_frequency_and_amplitude,holds,.*,does not hold,' ||
    fail "findings alpha under HB: $out"
# both truncation indicators are reported, each the largest met by the check:
# yielding elements at H = 15 leave both above 0 and below 0.1
echo "$out" | tail -1 | awk -F, '{ t = $(NF - 2); p = $(NF - 1); exit !(t > 0 && t < 0.1 && p > 0 && p < 0.1) }' ||
    fail "findings alpha truncation indicators: $out"
out=$("$ssi" findings --harmonics 15 --check short_elastic_less_on_soft_soil | tail -1)
case "$out" in *,holds,*,holds,*,0,0,0) ;; *) fail "findings elastic under HB: $out" ;; esac

# ---- study and --model grids: one truncation warning line that counts the rows
# the output itself flags (warning column, or an indicator column above 1e-3);
# silent where H is enough; the same for any thread count -----------------------
wline() { echo "ssi: $1: warning: at $2 of $3 $4 a truncation indicator (top_harmonic, or an element's top_peak) is above 0.001: raise --harmonics"; }
flagged() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "warning") w = i }
                     NR > 1 && $w == "truncation" { n++ } END { print n + 0 }' "$1"; }
for m in "" "--model paper"; do
    for th in 1 2; do
        # shellcheck disable=SC2086
        "$ssi" study $m --vary chi=5,100 --what spectrum --grid 0.3:1.5:5 --harmonics 15 \
            --threads $th >"$tmp/st.csv" 2>"$tmp/st.err" || fail "study $m spectrum exit $?"
        n=$(flagged "$tmp/st.csv")
        [ "$n" -gt 0 ] && [ "$(cat "$tmp/st.err")" = "$(wline study "$n" 10 points)" ] ||
            fail "study $m spectrum warning ($n flagged rows): $(cat "$tmp/st.err")"
        # shellcheck disable=SC2086
        "$ssi" study $m --vary chi=5,100 --harmonics 15 --threads $th >"$tmp/sp.csv" 2>"$tmp/sp.err" ||
            fail "study $m peak exit $?"
        n=$(awk -F, 'NR > 1 && ($7 > 1e-3 || $8 > 1e-3) { n++ } END { print n + 0 }' "$tmp/sp.csv")
        [ "$n" -gt 0 ] && [ "$(cat "$tmp/sp.err")" = "$(wline study "$n" 2 "cases' maxima")" ] ||
            fail "study $m peak warning ($n flagged rows): $(cat "$tmp/sp.err")"
    done
    # shellcheck disable=SC2086
    "$ssi" study $m --vary chi=5,100 --harmonics 63 >"$tmp/sp.csv" 2>"$tmp/sp.err" || fail "study $m H=63 exit $?"
    [ -s "$tmp/sp.err" ] && fail "study $m H=63 warns: $(cat "$tmp/sp.err")"
    awk -F, 'NR > 1 && ($7 > 1e-3 || $8 > 1e-3) { exit 1 }' "$tmp/sp.csv" || fail "study $m H=63 indicators"
done
"$ssi" spectrum --model paper --grid 0.3:1.5:5 --harmonics 15 --chi 5 >"$tmp/sg.csv" 2>"$tmp/sg.err" ||
    fail "spectrum --model --grid exit $?"
n=$(flagged "$tmp/sg.csv")
[ "$n" -gt 0 ] && [ "$(cat "$tmp/sg.err")" = "$(wline spectrum "$n" 5 points)" ] ||
    fail "spectrum --model --grid warning ($n flagged rows): $(cat "$tmp/sg.err")"

# ---- bad input -----------------------------------------------------------------
range="expected an integer in \[1, 63\]"
expect_bad "--harmonics: invalid value '0': $range" spectrum --grid 1:2:3 --harmonics 0
expect_bad "--harmonics: invalid value '-2': $range" spectrum --harmonics -2
expect_bad "--harmonics: invalid value '2.5': $range" peak --harmonics 2.5
expect_bad "--harmonics: invalid value '64': $range" peak --model paper --harmonics 64
expect_bad "--harmonics: invalid value 'x': $range" verify --grid 1:2:2 --harmonics x
expect_bad "--harmonics: invalid value '0': $range" verify --model paper --omega 1 --harmonics 0
expect_bad "--harmonics: invalid value '99': $range" findings --harmonics 99
expect_bad "--odd: needs --harmonics" spectrum --grid 1:2:3 --odd
expect_bad "--odd: needs --harmonics" spectrum --grid 1:2:3 --harmonics 1 --odd
expect_bad "--odd: needs --harmonics" peak --odd
expect_bad "--odd: needs --harmonics" peak --model paper --odd
expect_bad "--odd: needs --harmonics" verify --grid 1:2:2 --odd
expect_bad "--odd: needs --harmonics" verify --model paper --omega 1 --odd
"$ssi" spectrum --grid 1:2:3 --harmonics 0 --output "$tmp/x.csv" 2>/dev/null
[ -e "$tmp/x.csv" ] && fail "a refused spectrum wrote its --output file"

[ $nfail -eq 0 ] && echo "PASS cli_hb_commands" || echo "cli_hb_commands: $nfail failure(s)"
exit $((nfail > 0))
