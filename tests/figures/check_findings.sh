#!/usr/bin/env bash
# ctest findings_verdicts: `ssi findings` (default model options) must give
# exactly the verdicts pinned in expected_verdicts.csv -- same check names,
# same order, same verdict -- every numbers field must be filled and free
# of nan/inf, and the run must exit 0 (every check computed).  A change of
# verdict means a finding of docs/findings.md changed: update both together.
# Usage: check_findings.sh PATH/TO/ssi PATH/TO/expected_verdicts.csv
set -u
ssi=${1:?usage: $0 ssi expected_verdicts.csv}
expected=${2:?usage: $0 ssi expected_verdicts.csv}
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
nfail=0

"$ssi" findings --output "$tmp/findings.csv" 2>"$tmp/err"
rc=$?
if [ "$rc" -ne 0 ]; then
    echo "FAIL: ssi findings exited $rc"; sed 's/^/    /' "$tmp/err"; nfail=$((nfail + 1))
fi
[ -s "$tmp/findings.csv" ] || { echo "FAIL: no findings CSV"; exit 1; }
[ "$(head -n 1 "$tmp/findings.csv")" = "name,verdict,numbers" ] ||
    { echo "FAIL: bad header: $(head -n 1 "$tmp/findings.csv")"; nfail=$((nfail + 1)); }

# name,verdict of each row (names and verdicts hold no commas or quotes)
tail -n +2 "$tmp/findings.csv" | cut -d, -f1,2 >"$tmp/got"
grep -v '^#' "$expected" | tail -n +2 >"$tmp/want"
if ! diff -u "$tmp/want" "$tmp/got" >"$tmp/diff"; then
    echo "FAIL: verdicts differ from $expected (- pinned, + now):"
    sed 's/^/    /' "$tmp/diff"; nfail=$((nfail + 1))
fi
while IFS= read -r line; do
    name=${line%%,*}
    rest=${line#*,}; rest=${rest#*,}
    if [ -z "$rest" ] || [ "$rest" = '""' ]; then
        echo "FAIL: $name: empty numbers"; nfail=$((nfail + 1))
    fi
    if printf '%s' "$rest" | grep -qiE '(^|[^a-z])(nan|inf)([^a-z]|$)'; then
        echo "FAIL: $name: numbers contain nan/inf: $rest"; nfail=$((nfail + 1))
    fi
done < <(tail -n +2 "$tmp/findings.csv")

if [ "$nfail" -gt 0 ]; then echo "$nfail failures"; exit 1; fi
echo "ok: $(wc -l <"$tmp/got") verdicts as pinned"
