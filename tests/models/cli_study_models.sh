#!/usr/bin/env bash
# cli_study_models.sh SSI: `ssi study --model NAME` for every declared model
# (the registry, as `ssi solve --model` lists it), with the model's last two
# inputs varied off their defaults and its first one fixed off its default:
# spectrum rows equal `ssi solve --model` at each frequency and case inputs
# (1e-8 relative: the same Newton solution reached by sweep and by
# continuation, grid below any fold at ga 0.7), peak rows equal `ssi peak
# --model` byte for byte, 1 and 2 threads give the same bytes, --variant is
# an alias of --model, and bad axes/values exit 2 with one line, no output.
set -uo pipefail
ssi=$1
. "$(dirname "$0")/../cli_lib.sh"

# "name default" of each input of model $1, from its help.
inputs() {
    "$ssi" solve --model "$1" --help | sed -n '/^Model options/,$p' | grep -- '^  --' |
        sed -E 's/^ *--([a-z0-9-]+) .*default ([^,]*), in .*$/\1 \2/'
}
models=$("$ssi" solve --model nonexistent --omega 1 2>&1 | sed 's/.*expected one of: //; s/,//g')
[ -n "$models" ] || fail "no model list"
for m in $models; do
    inputs "$m" >"$tmp/in"
    n=$(wc -l <"$tmp/in")
    [ "$n" -ge 3 ] || { fail "$m: $n inputs"; continue; }
    read -r n0 d0 < <(sed -n 1p "$tmp/in")
    read -r n1 d1 < <(sed -n "$((n - 1))p" "$tmp/in")
    read -r n2 d2 < <(sed -n "${n}p" "$tmp/in")
    off() { awk -v d="$1" -v f="$2" 'BEGIN { printf "%.6g", d == 0 ? f - 0.7 : d * f }'; }
    fixed=(--"$n0" "$(off "$d0" 1.1)")
    grep -q '^ga ' "$tmp/in" && [ "$n1" != ga ] && [ "$n2" != ga ] && fixed+=(--ga 0.7)
    v1="$(off "$d1" 0.8),$(off "$d1" 1.2)"
    v2="$(off "$d2" 0.9),$(off "$d2" 1.15)"
    grid=(--vary "$n1=$v1" --vary "$n2=$v2" "${fixed[@]}")

    OMP_NUM_THREADS=2 "$ssi" study --model "$m" --what spectrum --grid 0.4:1.6:4 "${grid[@]}" \
        >"$tmp/s.csv" 2>"$tmp/err" || fail "$m spectrum: exit $? $(cat "$tmp/err")"
    [ "$(wc -l <"$tmp/s.csv")" = 17 ] || fail "$m spectrum: $(wc -l <"$tmp/s.csv") lines (expected 1 + 4 cases x 4)"
    head -1 "$tmp/s.csv" | grep -q "^case,$n1,$n2,omega," || fail "$m spectrum header: $(head -1 "$tmp/s.csv")"
    tail -n +2 "$tmp/s.csv" | while IFS=, read -r c x1 x2 rest; do
        w=${rest%%,*}
        ref=$("$ssi" solve --model "$m" --omega "$w" --"$n1" "$x1" --"$n2" "$x2" "${fixed[@]}" | tail -1)
        rows_close "$rest" "$ref" 1e-8 || { echo "FAIL: $m case $c omega $w: study '$rest' vs solve '$ref'"; exit 1; }
    done || nfail=$((nfail + 1))

    OMP_NUM_THREADS=1 "$ssi" study --model "$m" "${grid[@]}" --omega-max 2 >"$tmp/p1.csv" ||
        fail "$m peak: exit $?"
    OMP_NUM_THREADS=2 "$ssi" study --model "$m" "${grid[@]}" --omega-max 2 --window 1 >"$tmp/p2.csv" ||
        fail "$m peak (2 threads): exit $?"
    cmp -s "$tmp/p1.csv" "$tmp/p2.csv" || fail "$m peak: 1 and 2 threads differ"
    # --variant NAME is --model NAME where NAME is no built-in variant
    case $m in paper | rotary | rigid) ;; *)
        "$ssi" study --variant "$m" "${grid[@]}" --omega-max 2 >"$tmp/p3.csv" &&
            cmp -s "$tmp/p1.csv" "$tmp/p3.csv" || fail "$m: --variant differs from --model" ;;
    esac
    [ "$(wc -l <"$tmp/p1.csv")" = 5 ] || fail "$m peak: $(wc -l <"$tmp/p1.csv") lines"
    for k in 1 2; do "$ssi" study --model "$m" "${grid[@]}" --omega-max 2 --shard $k/2 >"$tmp/sh$k.csv"; done
    { head -n1 "$tmp/sh1.csv"; tail -q -n +2 "$tmp"/sh1.csv "$tmp"/sh2.csv | sort -s -t, -k1,1n; } |
        cmp -s - "$tmp/p1.csv" || fail "$m peak: merged shards 1/2, 2/2 differ from the whole"
    tail -n +2 "$tmp/p1.csv" | while IFS=, read -r c x1 x2 rest; do
        ref=$("$ssi" peak --model "$m" --omega-max 2 --"$n1" "$x1" --"$n2" "$x2" "${fixed[@]}" | tail -1)
        [ "$rest" = "$ref" ] || { echo "FAIL: $m case $c: study peak '$rest' vs peak '$ref'"; exit 1; }
        case $rest in *,ok) ;; *) echo "FAIL: $m case $c: status of '$rest'"; exit 1 ;; esac
    done || nfail=$((nfail + 1))
done

# harmonic balance rows: as `ssi solve --harmonics`, from the same KB branch
"$ssi" study --model paper --what spectrum --grid 0.4:0.6:2 --vary chi=5,50 --harmonics 7 \
    >"$tmp/h.csv" 2>/dev/null || fail "HB study: exit $?"
[ "$(wc -l <"$tmp/h.csv")" = 5 ] || fail "HB study: $(wc -l <"$tmp/h.csv") lines"
tail -n +2 "$tmp/h.csv" | while IFS=, read -r c chi rest; do
    w=${rest%%,*}
    ref=$("$ssi" solve --model paper --omega "$w" --chi "$chi" --harmonics 7 2>/dev/null | tail -1)
    rows_close "$rest" "$ref" 1e-8 || { echo "FAIL: HB case $c at $w: '$rest' vs '$ref'"; exit 1; }
done || nfail=$((nfail + 1))

expect_bad "'nosuch=1,2'.*input of model three_element: .*middle-share" \
    study --model three-element --vary nosuch=1,2
expect_bad "'middle-share=0.5,1'.*middle-share=1 (case 1) is outside \[0, 1)" \
    study --model three-element --vary middle-share=0.5,1
expect_bad "'ebar=0:1.5:3'.*ebar=1.5 (case 2) is outside \[0, omega-theta) (here \[0, 1.2))" \
    study --model two-storey --vary ebar=0:1.5:3 --omega-theta 1.2
expect_bad "--ebar: invalid value '0.8'.*\[0, omega-theta) (here \[0, 0.5))" \
    study --model paper --vary omega-theta=0.5,1 --ebar 0.8
expect_bad "middle-share is also set by --middle-share" \
    study --model three-element --vary middle-share=0.1,0.2 --middle-share 0.3
expect_bad "needs --grid" study --model paper --what spectrum --vary chi=5,50
expect_bad "expected an integer in \[1, 63\]" study --model paper --vary chi=5,50 --harmonics 0
expect_bad "unknown model" study --model nosuch --vary chi=5,50
expect_bad "model paper is already selected" study --model paper --variant rotary --vary chi=5,50

[ $nfail -eq 0 ] && echo "PASS cli_study_models" || echo "cli_study_models: $nfail failure(s)"
exit $((nfail > 0))
