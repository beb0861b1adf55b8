#!/usr/bin/env bash
# ctest output_nodes: --output never destroys what it should not touch.
# For every command with --output (spectrum, study, peak, verify,
# findings) and nodes made in a scratch directory: a FIFO stays a FIFO and
# its reader gets the CSV; a character device (mknod, root only) stays a
# device, and a full one gives one line and exit 1; a symlink stays a link
# and its target gets the data; a regular file is replaced with its mode
# kept; /dev/stdout and /dev/fd/N write to the inherited descriptor; a
# directory is refused.  Then stdout on /dev/full: one line on stderr and
# a non-zero exit for each command and for `ssi-bench --help`.
# Usage: output_nodes.sh PATH/TO/ssi [PATH/TO/ssi-bench]
set -u
ssi=${1:?usage: $0 ssi [ssi-bench]}
bench=${2:-}
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
nfail=0 ncase=0
fail() { nfail=$((nfail + 1)); echo "FAIL: $*"; }
# Every probe is bounded: a regression that blocks (a FIFO opened without
# a reader, say) fails instead of hanging ctest.
run() { timeout 60 "$ssi" "$@"; }

# Small, fast instances of each command; each prints a CSV header whose
# first field is given (to recognise the data at the far end).
cmds=(
    "spectrum|omega|spectrum --grid 0.1:3:20"
    "study|case|study --vary chi=3:5:2 --what spectrum --grid 0.5:1:3"
    "peak|mu1|peak"
    "verify|omega|verify --grid 0.5:0.6:2"
    "findings|name|findings --check soil_lowers_peak_frequency_tall"
)

is_root=0
[ "$(id -u)" -eq 0 ] && is_root=1

one_line_naming() { # FILE WORD: exactly one line on stderr, containing WORD
    [ "$(awk 'END { print NR }' "$1")" -eq 1 ] && grep -qF -- "$2" "$1"
}

for entry in "${cmds[@]}"; do
    name=${entry%%|*}; rest=${entry#*|}; head=${rest%%|*}; args=${rest#*|}
    d="$tmp/$name"; mkdir "$d"
    # shellcheck disable=SC2086  # args is a word list on purpose
    set -- $args

    # reference: a plain new file
    ncase=$((ncase + 1))
    run "$@" --output "$d/ref.csv" 2>"$d/err" || fail "$name: new file: exit $?"
    first=$(head -c 80 "$d/ref.csv" | head -n 1 | cut -d, -f1)
    [ "$first" = "$head" ] || fail "$name: new file: header '$first', expected '$head'"

    # FIFO: still a FIFO, and the reader got the same bytes
    ncase=$((ncase + 1))
    mkfifo "$d/fifo"
    timeout 60 cat "$d/fifo" >"$d/fifo.got" &
    reader=$!
    run "$@" --output "$d/fifo" 2>"$d/err" || fail "$name: fifo: exit $?"
    wait "$reader"
    [ -p "$d/fifo" ] || fail "$name: fifo is no longer a FIFO"
    cmp -s "$d/ref.csv" "$d/fifo.got" ||
        fail "$name: fifo reader got $(wc -c <"$d/fifo.got") bytes, expected $(wc -c <"$d/ref.csv")"

    # character devices, made here so /dev itself is never at stake
    if [ "$is_root" -eq 1 ] && mknod "$d/null" c 1 3 2>/dev/null &&
       mknod "$d/full" c 1 7 2>/dev/null; then
        ncase=$((ncase + 2))
        run "$@" --output "$d/null" 2>"$d/err" || fail "$name: null device: exit $?"
        [ -c "$d/null" ] || fail "$name: null device is no longer a character device"
        run "$@" --output "$d/full" 2>"$d/err"; rc=$?
        [ "$rc" -eq 1 ] || fail "$name: full device: exit $rc, expected 1"
        one_line_naming "$d/err" "$d/full" ||
            { fail "$name: full device: not one line naming the path:"; cat "$d/err"; }
        [ -c "$d/full" ] || fail "$name: full device is no longer a character device"
    fi

    # symlink: stays a link; its target is replaced with the data
    ncase=$((ncase + 1))
    echo old >"$d/target"
    ln -s target "$d/link"
    run "$@" --output "$d/link" 2>"$d/err" || fail "$name: symlink: exit $?"
    [ -L "$d/link" ] || fail "$name: symlink was replaced by a regular file"
    cmp -s "$d/ref.csv" "$d/target" || fail "$name: symlink target does not hold the data"
    # dangling symlink: creates the file it names
    ncase=$((ncase + 1))
    ln -s made "$d/dangling"
    run "$@" --output "$d/dangling" 2>"$d/err" || fail "$name: dangling symlink: exit $?"
    { [ -L "$d/dangling" ] && cmp -s "$d/ref.csv" "$d/made"; } ||
        fail "$name: dangling symlink: link replaced or target not created"

    # regular file: replaced, permissions kept
    ncase=$((ncase + 1))
    echo old >"$d/file"; chmod 640 "$d/file"
    run "$@" --output "$d/file" 2>"$d/err" || fail "$name: regular file: exit $?"
    cmp -s "$d/ref.csv" "$d/file" || fail "$name: regular file not replaced with the data"
    [ "$(stat -c %a "$d/file")" = 640 ] ||
        fail "$name: regular file mode $(stat -c %a "$d/file"), expected 640 kept"

    # inherited descriptors: /dev/stdout into a pipe, /dev/fd/3 into a file
    ncase=$((ncase + 2))
    run "$@" --output /dev/stdout 2>"$d/err" | cat >"$d/stdout.got"
    cmp -s "$d/ref.csv" "$d/stdout.got" || fail "$name: --output /dev/stdout into a pipe lost the data"
    run "$@" --output /dev/fd/3 3>"$d/fd3.got" 2>"$d/err" || fail "$name: /dev/fd/3: exit $?"
    cmp -s "$d/ref.csv" "$d/fd3.got" || fail "$name: --output /dev/fd/3 lost the data"

    # a directory is refused, and stays
    ncase=$((ncase + 1))
    mkdir "$d/dir"
    run "$@" --output "$d/dir" 2>"$d/err"; rc=$?
    { [ "$rc" -eq 1 ] && one_line_naming "$d/err" "$d/dir" && [ -d "$d/dir" ]; } ||
        { fail "$name: --output DIR: exit $rc (expected 1, one line naming it)"; cat "$d/err"; }

    # stdout on a full device
    ncase=$((ncase + 1))
    run "$@" >/dev/full 2>"$d/err"; rc=$?
    { [ "$rc" -ne 0 ] && one_line_naming "$d/err" "standard output"; } ||
        { fail "$name >/dev/full: exit $rc (expected non-zero and one line)"; cat "$d/err"; }

    left=$(find "$d" -name '*.tmp.*' | wc -l)
    [ "$left" -eq 0 ] || fail "$name: $left temporaries left behind"
done

if [ -n "$bench" ]; then
    ncase=$((ncase + 1))
    timeout 60 "$bench" --help >/dev/full 2>"$tmp/err"; rc=$?
    { [ "$rc" -ne 0 ] && one_line_naming "$tmp/err" "standard output"; } ||
        { fail "ssi-bench --help >/dev/full: exit $rc (expected non-zero, one line)"; cat "$tmp/err"; }
fi

if [ "$nfail" -gt 0 ]; then echo "$nfail failures in $ncase cases"; exit 1; fi
echo "ok: $ncase output cases (character devices: $([ "$is_root" -eq 1 ] && echo yes || echo "no, not root"))"
