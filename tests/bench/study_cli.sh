#!/usr/bin/env bash
# `ssi study` end to end: byte-identical output for 1 and 2 threads, the
# shards' merge equals the unsharded run, spectrum mode, and every bad input
# exits 2 with one stderr line naming the option.
# Usage: tests/bench/study_cli.sh PATH/TO/ssi
set -u
ssi=${1:?usage: $0 PATH/TO/ssi}
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
nfail=0
fail() { echo "FAIL: $*"; nfail=$((nfail + 1)); }

grid=(--vary chi=20:100:3 --vary ebar=0:0.3:2 --vary alpha=0.1,1)

# 1. thread count does not change a byte (peak and spectrum).
OMP_NUM_THREADS=1 "$ssi" study "${grid[@]}" >"$tmp/p1" 2>"$tmp/e1" || fail "peak 1 thread exit $?"
OMP_NUM_THREADS=2 "$ssi" study "${grid[@]}" >"$tmp/p2" 2>"$tmp/e2" || fail "peak 2 threads exit $?"
cmp -s "$tmp/p1" "$tmp/p2" || fail "peak output differs between 1 and 2 threads"
[ "$(wc -l <"$tmp/p1")" -eq 13 ] || fail "peak: expected header + 12 rows, got $(wc -l <"$tmp/p1")"
head -n1 "$tmp/p1" | grep -qx 'case,chi,ebar,alpha,mu1,omega_mu1,mu2,omega_mu2,status' \
    || fail "peak header: $(head -n1 "$tmp/p1")"
# Case numbers in order, values decoded last-vary-fastest, all converged.
awk -F, 'NR > 1 { if ($1 != NR - 2) bad = 1; if ($NF != "ok") bad = 1 }
         NR == 3 { if ($2 != 20 || $3 != 0 || $4 != 1) bad = 1 }
         NR == 13 { if ($2 != 100 || $3 != 0.3 || $4 != 1) bad = 1 }
         END { exit bad }' "$tmp/p1" || fail "peak rows: case order, values or status wrong"
# mu must be a real result: > 0 and finite for every row.
awk -F, 'NR > 1 && !($5 > 0 && $7 > 0) { bad = 1 } END { exit bad }' "$tmp/p1" \
    || fail "peak rows without positive ductilities"
[ -s "$tmp/e1" ] && fail "stderr not empty when it is not a terminal: $(head -c 200 "$tmp/e1")"

sgrid=(--what spectrum --grid 0.5:1.5:9 --vary chi=20,100 --vary alpha=0.1,1)
OMP_NUM_THREADS=1 "$ssi" study "${sgrid[@]}" >"$tmp/s1" 2>/dev/null || fail "spectrum 1 thread exit $?"
OMP_NUM_THREADS=2 "$ssi" study "${sgrid[@]}" --window 1 >"$tmp/s2" 2>/dev/null || fail "spectrum 2 threads exit $?"
cmp -s "$tmp/s1" "$tmp/s2" || fail "spectrum output differs between 1 and 2 threads"
[ "$(awk -F, 'NR > 1 { print $1 }' "$tmp/s1" | sort -u | wc -l)" -eq 4 ] \
    || fail "spectrum: expected rows of 4 cases"
[ "$(awk 'NR > 1' "$tmp/s1" | wc -l)" -ge 36 ] || fail "spectrum: fewer than 9 rows per case"
head -n1 "$tmp/s1" | grep -q '^case,chi,alpha,omega,A1,' || fail "spectrum header: $(head -n1 "$tmp/s1")"

# 2. shards: disjoint, and header + stable numeric sort of the rest merges.
for k in 1 2 3 4 5; do
    "$ssi" study "${grid[@]}" --shard "$k/5" >"$tmp/shard-$k.csv" 2>/dev/null || fail "shard $k/5 exit $?"
done
{ head -n1 "$tmp/shard-1.csv"; tail -q -n +2 "$tmp"/shard-*.csv | sort -s -t, -k1,1n; } >"$tmp/merged"
cmp -s "$tmp/merged" "$tmp/p1" || fail "merged shards differ from the unsharded output"
[ "$(tail -q -n +2 "$tmp"/shard-*.csv | wc -l)" -eq 12 ] || fail "shards overlap or miss cases"
"$ssi" study "${sgrid[@]}" --shard 2/3 >"$tmp/ss2" 2>/dev/null || fail "spectrum shard exit $?"
awk -F, 'NR > 1 && $1 % 3 != 1 { bad = 1 } END { exit bad }' "$tmp/ss2" || fail "spectrum shard 2/3 has foreign cases"

# 3. bad input: exit 2, nothing on stdout, one line naming the option.
expect_bad() {
    local needle=$1; shift
    "$ssi" study "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    if [ $rc -ne 2 ] || [ -s "$tmp/out" ] || [ "$(wc -l <"$tmp/err")" -ne 1 ] ||
       ! grep -q -- "$needle" "$tmp/err"; then
        fail "study $*: rc=$rc, stderr: $(cat "$tmp/err")"
    fi
}
expect_bad "--vary" --vary bogus=1:2:3
expect_bad "--vary" --vary chi=3:100:1
expect_bad "--vary" --vary chi=3:100:x
expect_bad "--vary" --vary chi=-1:100:3
expect_bad "--vary" --vary chi=100:3:4
expect_bad "--vary" --vary nu=0.1,0.9
expect_bad "--vary" --vary chi
expect_bad "--vary" --vary chi=3,4 --vary chi=5,6
expect_bad "--vary" --vary chi=3,4 --chi 5
expect_bad "--ebar" --vary ebar=0.1,0.9 --omega-theta 0.5
expect_bad "--shard" --vary chi=3,4 --shard 0/2
expect_bad "--shard" --vary chi=3,4 --shard 3/2
expect_bad "--shard" --vary chi=3,4 --shard 1/x
expect_bad "--shard" --vary chi=3,4 --shard 1
expect_bad "--what" --what both
expect_bad "--grid" --grid 0.1:2:10
expect_bad "--threads" --threads 0
expect_bad "--window" --window 1.5
expect_bad "--bogus" --bogus

if [ $nfail -ne 0 ]; then echo "study_cli: $nfail failure(s)"; exit 1; fi
echo "study_cli: all checks passed"
