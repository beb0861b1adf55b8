#!/usr/bin/env bash
# ctest figures_bad_input: every bad invocation of `ssi figures` and
# `ssi findings` exits 2 with exactly one "ssi: " line on stderr naming the
# option (and the value where there is one), and writes nothing to stdout.
# These fail before any computation, so the test takes well under a second.
# Usage: bad_input.sh PATH/TO/ssi
set -u
ssi=${1:?usage: $0 PATH/TO/ssi}
tmp=$(mktemp -d) || exit 2
trap 'chmod -R u+w "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT
nfail=0
ncase=0

# expect_bad NAME "NEEDLE1|NEEDLE2..." ARGS...
expect_bad() {
    local name=$1 needles=$2 rc n
    shift 2
    ncase=$((ncase + 1))
    "$ssi" "$@" >"$tmp/out" 2>"$tmp/err"
    rc=$?
    n=$(awk 'END { print NR }' "$tmp/err")
    if [ "$rc" -ne 2 ]; then
        echo "FAIL: $name: exit $rc, expected 2"; nfail=$((nfail + 1)); return
    fi
    if [ "$n" -ne 1 ] || ! grep -q '^ssi: ' "$tmp/err"; then
        echo "FAIL: $name: expected one 'ssi: ' stderr line, got $n:"
        sed 's/^/    /' "$tmp/err"; nfail=$((nfail + 1)); return
    fi
    if [ -s "$tmp/out" ]; then
        echo "FAIL: $name: wrote to stdout"; nfail=$((nfail + 1)); return
    fi
    local IFS='|' w
    for w in $needles; do
        if ! grep -qF -- "$w" "$tmp/err"; then
            echo "FAIL: $name: stderr lacks '$w':"; sed 's/^/    /' "$tmp/err"
            nfail=$((nfail + 1)); return
        fi
    done
}

: >"$tmp/regular-file"
mkdir -p "$tmp/ro"

expect_bad "figures without --out" "--out" figures
expect_bad "figures --out empty" "--out|''" figures --out ""
expect_bad "figures --out is a regular file" "--out|$tmp/regular-file|directory" \
    figures --out "$tmp/regular-file"
expect_bad "figures --out below a regular file" "--out|$tmp/regular-file/sub|directory" \
    figures --out "$tmp/regular-file/sub"
# /proc accepts no new directories, even from root
expect_bad "figures --out not creatable" "--out|/proc/ssi-no-such/figs|directory" \
    figures --out /proc/ssi-no-such/figs
if [ "$(id -u)" -ne 0 ]; then
    # permission bits do not stop root, so only an unprivileged run can test them
    chmod 555 "$tmp/ro"
    expect_bad "figures --out read-only directory" "--out|$tmp/ro|directory" \
        figures --out "$tmp/ro"
fi
expect_bad "figures --ot-points 1" "--ot-points|'1'" figures --out "$tmp/o" --ot-points 1
expect_bad "figures --ot-points 2.5" "--ot-points|'2.5'" figures --out "$tmp/o" --ot-points 2.5
expect_bad "figures --ot-points junk" "--ot-points|'x'" figures --out "$tmp/o" --ot-points x
expect_bad "figures --omega-max nan" "--omega-max|'nan'" figures --out "$tmp/o" --omega-max nan
expect_bad "figures --omega-min inf" "--omega-min|'inf'" figures --out "$tmp/o" --omega-min inf
expect_bad "figures inverted omega range" "--omega-min|'2'" \
    figures --out "$tmp/o" --omega-min 2 --omega-max 1
expect_bad "figures bad model option" "--alpha|'2'" figures --out "$tmp/o" --alpha 2
expect_bad "figures unknown option" "--bogus" figures --out "$tmp/o" --bogus
expect_bad "figures stray argument" "extra" figures --out "$tmp/o" extra
expect_bad "findings --check unknown" "--check|'no_such_check'" findings --check no_such_check
expect_bad "findings --output empty" "--output|''" findings --output ""
expect_bad "findings bad model option" "--chi|'-1'" findings --chi -1

# A missing gnuplot is not bad input but a failed run: exit 1, one line,
# and no index.html (nothing half-done is presented as a result).  Limited
# to --ot-points 2 so the computation before it stays short.
ncase=$((ncase + 1))
"$ssi" figures --out "$tmp/nognuplot" --gnuplot "$tmp/no-such-gnuplot" --ot-points 2 \
    --quiet >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ "$rc" -ne 1 ] || [ "$(awk 'END { print NR }' "$tmp/err")" -ne 1 ] ||
   ! grep -qF -- "--gnuplot" "$tmp/err" || [ -e "$tmp/nognuplot/index.html" ]; then
    echo "FAIL: missing gnuplot: exit $rc (expected 1, one line naming --gnuplot, no index.html)"
    sed 's/^/    /' "$tmp/err"; nfail=$((nfail + 1))
fi
left=$(find "$tmp" -name '*.tmp.*' | wc -l)
if [ "$left" -ne 0 ]; then echo "FAIL: $left temporaries left behind"; nfail=$((nfail + 1)); fi

if [ "$nfail" -gt 0 ]; then echo "$nfail of $ncase cases failed"; exit 1; fi
echo "ok: $ncase bad-input cases"
