#!/usr/bin/env bash
# ctest output_messages: the real range of --chi and a truthful summary.
# --chi 1e300 lies in the documented range (0, inf) but overflows the
# model constants: one line, exit 2, naming a finite limit L that --help
# prints too; L itself is accepted and 10 L refused, so the stated limit is
# the real one.  A spectrum where no point converges must not report "last
# omega solved nan".
# Usage: messages.sh PATH/TO/ssi
set -u
ssi=${1:?usage: $0 ssi}
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
nfail=0
fail() { nfail=$((nfail + 1)); echo "FAIL: $*"; }
run() { timeout 60 "$ssi" "$@"; }
g=(--grid 0.1:1:3)

run spectrum "${g[@]}" --chi 1e300 >"$tmp/out" 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] || fail "--chi 1e300: exit $rc, expected 2"
[ "$(awk 'END { print NR }' "$tmp/err")" -eq 1 ] || fail "--chi 1e300: not one line"
lim=$(sed -n 's/.*not finite above chi = \([0-9.e+-]*\) .*/\1/p' "$tmp/err")
if [ -z "$lim" ]; then
    fail "--chi 1e300: no limit in: $(cat "$tmp/err")"
else
    run spectrum "${g[@]}" --chi "$lim" >/dev/null 2>"$tmp/err"; rc=$?
    [ "$rc" -ne 2 ] || fail "--chi $lim (the stated limit) refused: $(cat "$tmp/err")"
    big=$(awk -v l="$lim" 'BEGIN { printf "%.3g", 10 * l }')
    run spectrum "${g[@]}" --chi "$big" >/dev/null 2>"$tmp/err"; rc=$?
    [ "$rc" -eq 2 ] || fail "--chi $big (10x the limit): exit $rc, expected 2"
    run spectrum --help >"$tmp/help" 2>&1
    grep -A2 -e '--chi X' "$tmp/help" | grep -qF -- ", $lim]" ||
        fail "--help does not state the limit $lim of --chi"
fi

# the lower limit from --help: every point fails there
low=$(grep -A2 -e '--chi X' "$tmp/help" | sed -n 's/.*finite model constants.*\[\([^,]*\),.*/\1/p')
if [ -n "$low" ]; then
    run spectrum "${g[@]}" --chi "$low" >/dev/null 2>"$tmp/err"
    grep -q 'solved nan' "$tmp/err" && fail "summary says 'solved nan': $(cat "$tmp/err")"
    grep -q 'no point solved' "$tmp/err" || echo "note: some point converged at --chi $low"
else
    fail "--help states no lower limit of --chi"
fi

[ "$nfail" -eq 0 ] || exit 1
echo "ok: --chi limit $lim stated and real; no 'nan' in the summary"
