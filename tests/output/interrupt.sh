#!/usr/bin/env bash
# ctest output_interrupt: SIGINT or SIGTERM midway leaves nothing but the
# old target.  (1) `ssi verify --output FILE` is signalled once its
# temporary exists: exit 128 + signal, FILE still the old one, no
# temporary.  (2) `ssi figures --out DIR` with a stand-in gnuplot that
# hangs (so the run is midway, with gnuplot children alive and files
# staged): exit 128 + signal, the children ended, DIR byte-identical to
# the previous complete set, no temporary directory or file anywhere.
# Usage: interrupt.sh PATH/TO/ssi
set -u
ssi=${1:?usage: $0 ssi}
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
nfail=0 ncase=0
fail() { nfail=$((nfail + 1)); echo "FAIL: $*"; }
# Job control: without it bash starts background jobs with SIGINT
# ignored, and ssi rightly keeps an ignored signal ignored.
set -m

# wait_for COND...: poll until the command succeeds; bounded (30 s) so a
# run that never reaches the midway point fails instead of hanging.
wait_for() {
    local i
    for ((i = 0; i < 600; i++)); do
        "$@" && return 0
        sleep 0.05
    done
    return 1
}

# interrupt WHAT SIG PID COND...: once COND holds (the run is midway),
# send SIG to PID and check its exit status is 128 + SIG.  Returns 1 if
# the midway point never came (PID is then killed).
interrupt() {
    local what=$1 sig=$2 pid=$3 rc want
    shift 3
    if ! wait_for "$@"; then
        fail "$what SIG$sig: never got midway ($*)"
        kill -KILL "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
        return 1
    fi
    kill -"$sig" "$pid"
    wait "$pid"; rc=$?
    want=$((128 + $(kill -l "$sig")))
    [ "$rc" -eq "$want" ] || fail "$what SIG$sig: exit $rc, expected $want"
    return 0
}

# ---- (1) a single output file -------------------------------------------
for sig in INT TERM; do
    ncase=$((ncase + 1))
    d="$tmp/file-$sig"; mkdir "$d"
    echo old >"$d/out.csv"
    # 2000 time-history points take minutes: the signal comes long before.
    "$ssi" verify --grid 0.5:1.5:2000 --output "$d/out.csv" 2>"$d/err" &
    pid=$!
    interrupt "verify" "$sig" "$pid" test -e "$d/out.csv.tmp.$pid" || continue
    [ "$(cat "$d/out.csv")" = old ] || fail "verify SIG$sig: the old target was changed"
    left=$(cd "$d" && ls -A | grep -v -x -e out.csv -e err | tr '\n' ' ')
    [ -z "$left" ] || fail "verify SIG$sig: left behind: $left"
done

# ---- (2) the figure set -------------------------------------------------
if ! "$ssi" figures --help >/dev/null 2>&1; then
    echo "ok: $ncase interrupt cases (ssi figures not built: set not tested)"
    [ "$nfail" -eq 0 ] || exit 1
    exit 0
fi

# Stand-in gnuplot: `-e exit` succeeds (the probe); otherwise mode ok
# writes small images, mode hang starts an image, records its pid and
# sleeps like a gnuplot stuck on a big plot.
fake="$tmp/fakegp"
cat >"$fake" <<'EOF'
#!/bin/sh
[ "$1" = -e ] && [ "$2" = exit ] && exit 0
png=$(printf '%s' "$2" | sed "s/^png_out='\([^']*\)'.*/\1/")
svg=$(printf '%s' "$2" | sed "s/.*svg_out='\([^']*\)'.*/\1/")
if [ "$FAKEGP_MODE" = ok ]; then
    echo "fake image $3" >"$png"; echo "fake image $3" >"$svg"; exit 0
fi
echo "partial" >"$png"
echo $$ >>"$FAKEGP_PIDS"
exec sleep 120
EOF
chmod +x "$fake"
# (an array, not a function: $! must be ssi itself, not a subshell)
fig=("$ssi" figures --gnuplot "$fake" --ot-points 2 --omega-max 1 --quiet)

sets="$tmp/sets"; mkdir "$sets"
ncase=$((ncase + 1))
if ! FAKEGP_MODE=ok "${fig[@]}" --out "$sets/figs" >/dev/null 2>"$tmp/err"; then
    fail "figures: the first complete run failed:"; cat "$tmp/err"
fi
sums() { (cd "$1" && find . -type f | LC_ALL=C sort | xargs md5sum); }
sums "$sets/figs" >"$tmp/old.sum"
[ -s "$tmp/old.sum" ] && grep -q index.html "$tmp/old.sum" || fail "figures: no first set"

four_running() { [ "$(wc -l <"$1")" -ge 4 ]; }
for sig in INT TERM; do
    ncase=$((ncase + 1))
    pids="$tmp/pids-$sig"; : >"$pids"
    # other parameters, so a mixed set would differ from the old one
    FAKEGP_MODE=hang FAKEGP_PIDS="$pids" "${fig[@]}" --out "$sets/figs" --chi 50 \
        >/dev/null 2>"$tmp/err-$sig" &
    pid=$!
    # midway: four gnuplots (MAX_JOBS) running, their CSVs staged
    interrupt "figures" "$sig" "$pid" four_running "$pids" || continue
    while read -r child; do
        ! kill -0 "$child" 2>/dev/null || {
            fail "figures SIG$sig: gnuplot child $child still running"
            kill -KILL "$child"
        }
    done <"$pids"
    sums "$sets/figs" >"$tmp/now.sum"
    cmp -s "$tmp/old.sum" "$tmp/now.sum" ||
        fail "figures SIG$sig: DIR differs from the old set ($(diff "$tmp/old.sum" "$tmp/now.sum" | grep -c '^[<>]') lines)"
    left=$(cd "$sets" && ls -A | grep -v -x figs | tr '\n' ' ')
    [ -z "$left" ] || fail "figures SIG$sig: left beside DIR: $left"
    n=$(find "$sets" -name '*.tmp*' | wc -l)
    [ "$n" -eq 0 ] || fail "figures SIG$sig: $n temporaries left"
done

if [ "$nfail" -gt 0 ]; then echo "$nfail failures in $ncase cases"; exit 1; fi
echo "ok: $ncase interrupt cases"
