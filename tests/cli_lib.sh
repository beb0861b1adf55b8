# tests/cli_lib.sh: sourced by the CLI test scripts after they set ssi (the
# binary): a scratch directory tmp (removed on exit), the failure count
# nfail and the helpers below.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
nfail=0

fail() { echo "FAIL: $*"; nfail=$((nfail + 1)); }

# expect_bad NEEDLE ARGS...: `ssi ARGS` exits 2 with one stderr line that
# contains NEEDLE (grep pattern) and writes nothing to stdout.
expect_bad() {
    local needle=$1; shift
    "$ssi" "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    if [ $rc -ne 2 ] || [ -s "$tmp/out" ] || [ "$(wc -l <"$tmp/err")" -ne 1 ] ||
       ! grep -q -- "$needle" "$tmp/err"; then
        fail "$* -> rc=$rc, out=$(head -c 200 "$tmp/out"), err=$(cat "$tmp/err")"
    fi
}

# rows_close ROW REF TOL: two CSV rows with the same fields, numbers equal
# to TOL relative (|d| <= TOL (1 + |x|)), words (and empty fields) equal.
rows_close() {
    paste -d, <(echo "$1") <(echo "$2") | awk -F, -v tol="$3" '{
        n = NF / 2; if (NF % 2) exit 1
        for (i = 1; i <= n; i++) {
            if ($i !~ /^-?[0-9.]/) { if ($i != $(i + n)) exit 1; continue }
            d = $i - $(i + n); if (d < 0) d = -d; s = $i < 0 ? -$i : $i
            if (d > tol * (1 + s)) exit 1 } }'
}
