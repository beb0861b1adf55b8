#!/usr/bin/env bash
# ctest figures_output: `ssi figures` writes, for every panel listed in
# expected_panels.txt, a valid PNG (8-byte signature, then an IHDR chunk of
# length 13 with non-zero width and height), a well-formed SVG (starts with
# <?xml or <svg, ends its root with </svg>; xmllint --noout when present),
# the CSV behind it (header + data rows, no nan/inf) and its .gp script;
# index.html references every panel's PNG and SVG; no temporaries remain.
# Usage: check_figures.sh PATH/TO/ssi PATH/TO/expected_panels.txt
set -u
ssi=${1:?usage: $0 ssi expected_panels.txt}
panels=${2:?usage: $0 ssi expected_panels.txt}
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
out="$tmp/figs"
nfail=0
fail() { nfail=$((nfail + 1)); echo "FAIL: $*"; }

# 4 Omega_theta points instead of 16 keep the test fast; the panel set and
# file formats do not depend on it.
if ! "$ssi" figures --out "$out" --ot-points 4 --quiet >"$tmp/stdout" 2>"$tmp/stderr"; then
    echo "FAIL: ssi figures exited $?"; cat "$tmp/stderr"; exit 1
fi

# bytes as hex, no spaces: hex FILE OFFSET COUNT
hex() { od -An -tx1 -j "$2" -N "$3" "$1" | tr -d ' \n'; }

n=0
while read -r id; do
    [ -z "$id" ] && continue
    case "$id" in \#*) continue ;; esac
    n=$((n + 1))
    png="$out/$id.png"; svg="$out/$id.svg"; csv="$out/$id.csv"; gp="$out/$id.gp"
    for f in "$png" "$svg" "$csv" "$gp"; do
        [ -s "$f" ] || fail "$id: missing or empty $(basename "$f")"
    done
    [ -s "$png" ] || continue
    [ "$(hex "$png" 0 8)" = "89504e470d0a1a0a" ] || fail "$id.png: bad PNG signature"
    [ "$(hex "$png" 8 8)" = "0000000d49484452" ] || fail "$id.png: no IHDR chunk of length 13"
    w=$(hex "$png" 16 4); h=$(hex "$png" 20 4)
    { [ "$w" != "00000000" ] && [ "$h" != "00000000" ]; } || fail "$id.png: zero width or height"
    if [ -s "$svg" ]; then
        first=$(sed -n '/[^[:space:]]/{p;q}' "$svg")
        case "$first" in '<?xml'*|'<svg'*) ;; *) fail "$id.svg: does not start with <?xml or <svg" ;; esac
        grep -q '</svg>' "$svg" || fail "$id.svg: no </svg>"
        if command -v xmllint >/dev/null 2>&1; then
            xmllint --noout "$svg" 2>/dev/null || fail "$id.svg: not well-formed XML"
        fi
    fi
    if [ -s "$csv" ]; then
        head -n 1 "$csv" | grep -q '^curve,label,' || fail "$id.csv: bad header"
        [ "$(wc -l <"$csv")" -ge 3 ] || fail "$id.csv: fewer than 2 data rows"
        grep -qiE '(^|,)[+-]?(nan|inf)' "$csv" && fail "$id.csv: contains nan or inf"
    fi
    grep -q "src=\"$id.png\"" "$out/index.html" || fail "index.html: no <img> of $id.png"
    grep -q "href=\"$id.svg\"" "$out/index.html" || fail "index.html: no link to $id.svg"
done <"$panels"

[ "$n" -gt 0 ] || fail "no panels in $panels"
# exactly the expected panels: one PNG per listed panel, nothing more
npng=$(find "$out" -maxdepth 1 -name '*.png' | wc -l)
[ "$npng" -eq "$n" ] || fail "$npng PNG files for $n expected panels"
nsvg=$(find "$out" -maxdepth 1 -name '*.svg' | wc -l)
[ "$nsvg" -eq "$n" ] || fail "$nsvg SVG files for $n expected panels"
nimg=$(grep -o '<img src="[^"]*"' "$out/index.html" | wc -l)
[ "$nimg" -eq "$n" ] || fail "index.html shows $nimg images for $n panels"
left=$(find "$out" -name '*.tmp.*' | wc -l)
[ "$left" -eq 0 ] || fail "$left temporary files left behind"
grep -q '</html>' "$out/index.html" || fail "index.html incomplete"

if [ "$nfail" -gt 0 ]; then echo "$nfail failures"; exit 1; fi
echo "ok: $n panels, each PNG + SVG + CSV + gp, all in index.html"
