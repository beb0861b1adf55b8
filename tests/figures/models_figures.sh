#!/usr/bin/env bash
# models_figures.sh SSI: `ssi figures --model NAME` on declared models at
# non-default inputs.  three-element and two-storey draw every panel; the
# spectra CSVs' named outputs equal `ssi solve --model` at sampled points
# of the first rising stretch of each curve (1e-7 relative: a continuation
# point is corrected to the continuation's tolerance, solve's point to
# Newton's), the soil and eccentricity CSVs' likewise at each chi and ebar
# (Figs 4 and 6-7), and the peak-ductility
# CSV's rows equal `ssi peak --model` at that input byte for byte (the same
# computation).  rigid (no chi) gets the chi panels skipped with the reason
# in index.html and on stderr, the rest drawn.  Bad input exits 2.
set -uo pipefail
ssi=$1
. "$(dirname "$0")/../cli_lib.sh"

# check_spectrum CSV MODEL ARGS...: 3 sampled rows per curve (before its
# first fold) against ssi solve, matched by column name.
check_spectrum() {
    local csv=$1 m=$2; shift 2
    local hdr; hdr=$(head -1 "$csv")
    local keycol; keycol=$(echo "$hdr" | tr , '\n' | grep -n '^omega$' | cut -d: -f1)
    awk -F, -v k="$keycol" 'NR > 1 { c = $1
        if (!(c in last) || $k > last[c]) { last[c] = $k; n[c]++; if (n[c] % 40 == 5 && ++s[c] <= 3) print }
        else last[c] = 1e300 }' "$csv" >"$tmp/sample"
    [ -s "$tmp/sample" ] || { fail "$csv: no rows to sample"; return; }
    while IFS= read -r row; do
        local w extra=()
        w=$(echo "$row" | cut -d, -f"$keycol")
        local base=("$@")
        if [ "$keycol" -gt 3 ]; then
            local in; in=$(echo "$hdr" | cut -d, -f3)
            extra=(--"$in" "$(echo "$row" | cut -d, -f3)")
            mapfile -t base < <(without "$in" "$@")
        fi
        "$ssi" solve --model "$m" --omega "$w" "${base[@]}" "${extra[@]}" >"$tmp/ref" ||
            { fail "$m solve at $w ${extra[*]}: exit $?"; continue; }
        awk -F, -v tol=1e-7 -v row="$row" -v hdr="$hdr" '
            NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
            { nh = split(hdr, h, ","); split(row, v, ","); bad = 0; seen = 0
              for (i = 1; i <= nh; i++) if (h[i] in col && h[i] != "omega") {
                  seen++; d = v[i] - $(col[h[i]]); if (d < 0) d = -d
                  s = v[i] < 0 ? -v[i] : v[i]; if (d > tol * (1 + s)) bad = 1 }
              exit (bad || seen == 0) }' "$tmp/ref" ||
            fail "$m: $csv row '$row' vs solve '$(tail -1 "$tmp/ref")'"
    done <"$tmp/sample"
}

without() { # OPTION ARGS...: ARGS without "--OPTION VALUE", one per line
    local o=$1; shift
    while [ $# -gt 0 ]; do
        if [ "$1" = "--$o" ]; then shift 2; else echo "$1"; shift; fi
    done
}

run_model() { # NAME ARGS...
    local m=$1; shift
    rm -rf "$tmp/out-$m"
    "$ssi" figures --model "$m" --out "$tmp/out-$m" --ot-points 3 "$@" >"$tmp/stdout" 2>"$tmp/stderr" ||
        { fail "$m: exit $? $(head -3 "$tmp/stderr")"; return 1; }
    [ -s "$tmp/out-$m/index.html" ] || { fail "$m: no index.html"; return 1; }
}

for spec in "three-element --ga 0.7 --middle-share 0.3 --ebar 0.3" \
            "two-storey --ga 0.7 --stiffness-ratio-2 1.4 --ebar 0.1"; do
    read -r -a argv <<<"$spec"
    m=${argv[0]}; args=("${argv[@]:1}")
    run_model "$m" "${args[@]}" || continue
    d=$tmp/out-$m
    for id in spectra-amplitude spectra-ductility ductility-omega-theta ductility-ga \
              ductility-alpha ductility-chi; do
        for ext in csv gp png svg; do [ -s "$d/$id.$ext" ] || fail "$m: $id.$ext missing"; done
    done
    [ -s "$d/soil.csv" ] || fail "$m: soil.csv missing"
    [ -s "$d/eccentricity.csv" ] || fail "$m: eccentricity.csv missing"
    grep -q "not drawn" "$d/index.html" && fail "$m: a panel skipped: $(grep -o 'Panel [^<]*' "$d/index.html")"
    check_spectrum "$d/spectra-amplitude.csv" "$m" "${args[@]}"
    check_spectrum "$d/spectra-ductility.csv" "$m" "${args[@]}"
    check_spectrum "$d/soil.csv" "$m" "${args[@]}"
    check_spectrum "$d/eccentricity.csv" "$m" "${args[@]}"
    # peak ductility rows: byte-equal to ssi peak --model at that input
    for f in "$d"/ductility-*.csv; do
        input=$(head -1 "$f" | cut -d, -f3)
        tail -n +2 "$f" | while IFS=, read -r c label v rest; do
            mapfile -t rest_args < <(without "$input" "${args[@]}")
            ref=$("$ssi" peak --model "$m" "${rest_args[@]}" --"$input" "$v" 2>/dev/null | tail -1)
            [ "$rest" = "$ref" ] || { echo "FAIL: $m $f at $input=$v: '$rest' vs peak '$ref'"; exit 1; }
        done || nfail=$((nfail + 1))
    done
done

# rigid has no chi: those panels are skipped with the reason, the rest drawn.
if run_model rigid --ga 0.8; then
    d=$tmp/out-rigid
    for id in soil ductility-chi; do
        grep -q "Panel $id not drawn: model rigid has no input chi" "$d/index.html" ||
            fail "rigid: $id not marked skipped in index.html"
        grep -q "panel $id skipped: model rigid has no input chi" "$tmp/stderr" ||
            fail "rigid: $id skip not on stderr"
        [ -e "$d/$id.png" ] && fail "rigid: $id.png drawn"
    done
    [ -s "$d/spectra-amplitude.png" ] && [ -s "$d/ductility-ga.png" ] || fail "rigid: drawable panels missing"
    check_spectrum "$d/spectra-amplitude.csv" rigid --ga 0.8
fi

expect_bad "unknown model" figures --model nosuch --out "$tmp/bad"
expect_bad "missing required option --out" figures --model paper
expect_bad "--ot-points: invalid value '1'" figures --model paper --out "$tmp/bad" --ot-points 1
expect_bad "--middle-share: invalid value '1'" figures --model three-element --out "$tmp/bad" --middle-share 1
[ -e "$tmp/bad" ] && fail "a bad run left $tmp/bad"

[ $nfail -eq 0 ] && echo "PASS models_figures" || echo "models_figures: $nfail failure(s)"
exit $((nfail > 0))
