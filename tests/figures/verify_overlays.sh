#!/usr/bin/env bash
# verify_overlays.sh SSI: `ssi figures --harmonics 15 --verify-points 4`
# draws the twelve verification cases of docs/verification.md, and their
# CSVs hold: HB(15) against the time history within 2e-3 relative on the
# first harmonics A1..A4 at Omega >= 0.5 (issue 11's target for H = 15;
# docs/verification.md measures at most 8.9e-4 there) and within 1e-6 at
# alpha = 1 (HB is exact for a linear system; the time history's own
# accuracy is 1e-9); HB closer to the time history than KB somewhere in
# every yielding case (else the overlay shows nothing); and the KB columns
# equal `ssi solve` at the same inputs (1e-8 relative: the same Newton
# solution by sweep and by continuation) up to the first fold jump.  Bad
# --harmonics/--verify-points exit 2.
set -uo pipefail
ssi=$1
. "$(dirname "$0")/../cli_lib.sh"

"$ssi" figures --out "$tmp/f" --harmonics 15 --verify-points 4 --quiet >"$tmp/stdout" 2>"$tmp/stderr" ||
    fail "figures --harmonics 15: exit $? $(head -3 "$tmp/stderr")"
n=0
for a in 1 0.1 0; do
    for h in "4 tall" "1 short"; do
        for c in "100 stiff" "5 soft"; do
            read -r hr hn <<<"$h"; read -r chi cn <<<"$c"
            id=verification-hb15-a$a-$hn-$cn
            csv=$tmp/f/$id.csv
            for ext in csv gp png svg; do [ -s "$tmp/f/$id.$ext" ] || fail "$id.$ext missing"; done
            [ -s "$csv" ] || continue
            n=$((n + 1))
            [ "$(wc -l <"$csv")" = 5 ] || fail "$id: $(wc -l <"$csv") lines (expected 1 + 4)"
            awk -F, -v a="$a" -v id="$id" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
                { if ($NF != "ok" || $(c["hb_status"]) != "ok") { print "FAIL: " id " omega " $3 ": status " $NF "/" $(c["hb_status"]); bad = 1; next }
                  for (j = 1; j <= 4; j++) {
                      e = $(c["err_A" j "_hb"]); e = e < 0 ? -e : e
                      k = $(c["err_A" j]); k = k < 0 ? -k : k
                      tol = a == 1 ? 1e-6 : 2e-3
                      if ($3 >= 0.5 && e > tol) { print "FAIL: " id " omega " $3 ": |err_A" j "_hb| = " e " > " tol; bad = 1 }
                      if (k > 10 * e && k > 1e-3) better = 1 } }
                END { if (a != 1 && !better) { print "FAIL: " id ": HB nowhere closer than KB"; bad = 1 }
                      exit bad }' "$csv" || nfail=$((nfail + 1))
            # KB columns = ssi solve, up to the first fold jump of the sweep
            awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
                     $(c["kb_jump"]) != 0 { exit }
                     { print $3, $(c["A1_kb"]), $(c["A2_kb"]), $(c["A3_kb"]), $(c["A4_kb"]) }' "$csv" |
            while read -r w k1 k2 k3 k4; do
                ref=$("$ssi" solve --alpha "$a" --h-ratio "$hr" --chi "$chi" --omega "$w" | tail -1)
                echo "$ref" | awk -F, -v k="$k1 $k2 $k3 $k4" '{ split(k, v, " ")
                    split($2 " " $4 " " $6 " " $7, r, " ")
                    for (j = 1; j <= 4; j++) { d = v[j] - r[j]; d = d < 0 ? -d : d
                        if (d > 1e-8 * (1 + r[j])) exit 1 } }' ||
                    { echo "FAIL: $id omega $w: KB '$k1 $k2 $k3 $k4' vs solve '$ref'"; exit 1; }
            done || nfail=$((nfail + 1))
            grep -q "id=\"$id\"" "$tmp/f/index.html" || fail "$id not in index.html"
        done
    done
done
[ "$n" = 12 ] || fail "$n of 12 overlay CSVs"

expect_bad "--harmonics: invalid value '1': expected an integer in \[2, 63\]" \
    figures --out "$tmp/bad" --harmonics 1
expect_bad "--verify-points: invalid value '46'" figures --out "$tmp/bad" --harmonics 15 --verify-points 46
expect_bad "--verify-points: invalid value '4': needs --harmonics" figures --out "$tmp/bad" --verify-points 4
expect_bad "unrecognized option\|unknown option\|--harmonics" figures --model paper --out "$tmp/bad" --harmonics 15
[ -e "$tmp/bad" ] && fail "a bad run left $tmp/bad"

[ $nfail -eq 0 ] && echo "PASS verify_overlays" || echo "verify_overlays: $nfail failure(s)"
exit $((nfail > 0))
