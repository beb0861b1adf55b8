#!/usr/bin/env bash
# CLI contract of `ssi spectrum` and `ssi peak`: bad input exits 2 with one
# stderr line naming the option and value; good runs write CSV without NaN;
# a failed run never leaves a half-written --output file.
# Usage: tests/spectrum/cli_spectrum.sh PATH/TO/ssi
set -u
ssi=${1:-}
if [ -z "$ssi" ] || [ ! -x "$ssi" ]; then
    echo "usage: $0 PATH/TO/ssi" >&2
    exit 2
fi
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
nfail=0
npass=0
fail() { nfail=$((nfail + 1)); echo "FAIL: $1"; sed 's/^/    stderr: /' "$tmp/err" 2>/dev/null | head -3; }
pass() { npass=$((npass + 1)); }

# expect_bad NEEDLE -- ARGS: exit 2, empty stdout, one stderr line with NEEDLE
expect_bad() {
    local needle=$1; shift; shift
    "$ssi" "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$? n
    n=$(awk 'END { print NR }' "$tmp/err")
    if [ $rc -ne 2 ]; then fail "ssi $* : exit $rc, expected 2"; return; fi
    if [ -s "$tmp/out" ]; then fail "ssi $* : wrote stdout"; return; fi
    if [ "$n" -ne 1 ]; then fail "ssi $* : $n stderr lines"; return; fi
    if ! grep -qF -- "$needle" "$tmp/err"; then fail "ssi $* : stderr lacks '$needle'"; return; fi
    pass
}

for cmd in spectrum peak; do
    expect_bad "--omega-min" -- $cmd --omega-min abc
    expect_bad "'nan'" -- $cmd --omega-min nan
    expect_bad "'inf'" -- $cmd --omega-max inf
    expect_bad "--omega-min" -- $cmd --omega-min -1
    expect_bad "--omega-min" -- $cmd --omega-min 0
    expect_bad "omega-min=2" -- $cmd --omega-min 2 --omega-max 1
    expect_bad "--chi" -- $cmd --chi 0
    expect_bad "--alpha" -- $cmd --alpha 1.5
    expect_bad "--nu" -- $cmd --nu 0.5
    expect_bad "--ebar" -- $cmd --ebar 1.2 --omega-theta 1
    expect_bad "--zeta-x" -- $cmd --zeta-x -0.1
    expect_bad "--bogus" -- $cmd --bogus 1
    expect_bad "unexpected" -- $cmd extra
    expect_bad "--output" -- $cmd --output ''
done
expect_bad "--grid" -- spectrum --grid 0.1:2
expect_bad "--grid" -- spectrum --grid 0.1:2:1
expect_bad "--grid" -- spectrum --grid 2:0.1:10
expect_bad "--grid" -- spectrum --grid 0:1:10
expect_bad "--grid" -- spectrum --grid 0.1:nan:10
expect_bad "--grid" -- spectrum --grid 0.1:1:2.5
expect_bad "--grid" -- spectrum --grid 0.1:1:x
expect_bad "--grid" -- spectrum --grid 0.1:1:10 --omega-min 0.2
expect_bad "--vary" -- peak --vary chi
expect_bad "--vary" -- peak --vary foo=1:2:3
expect_bad "chi=-1" -- peak --vary chi=-1:5:3
expect_bad "--vary" -- peak --vary chi=5:1:3
expect_bad "--vary" -- peak --vary chi=1:5:1
expect_bad "--vary" -- peak --vary chi=1,abc
expect_bad "--vary" -- peak --vary alpha=0.5,1.5
expect_bad "--ebar" -- peak --vary omega-theta=0.1,1

# --help: exit 0, usage on stdout.
for cmd in spectrum peak; do
    if "$ssi" $cmd --help >"$tmp/out" 2>"$tmp/err" && grep -q "Usage: ssi $cmd" "$tmp/out"; then
        pass; else fail "$cmd --help"; fi
done

# A good spectrum: header, rows, no NaN, all ok, stable column 0/1, END at 3.
if "$ssi" spectrum --output "$tmp/s.csv" 2>"$tmp/err"; then
    if head -1 "$tmp/s.csv" | grep -q '^omega,A1,phi1,A2,phi2,A3,A4,sigma1,sigma2,sigma3,sigma4,stable,status,branch,kind$' &&
       ! grep -qi 'nan\|inf' "$tmp/s.csv" &&
       [ "$(awk -F, 'NR>1 && $13!="ok"' "$tmp/s.csv" | wc -l)" -eq 0 ] &&
       [ "$(awk -F, 'NR>1 && $12!="0" && $12!="1"' "$tmp/s.csv" | wc -l)" -eq 0 ] &&
       tail -1 "$tmp/s.csv" | grep -q '^3,.*,end$' &&
       [ "$(wc -l <"$tmp/s.csv")" -gt 50 ]; then pass; else fail "spectrum CSV content"; fi
else fail "spectrum default run"; fi

# --grid: exactly n rows without folds, omega column as requested.
if "$ssi" spectrum --grid 0.1:2:20 >"$tmp/g.csv" 2>"$tmp/err"; then
    if [ "$(($(wc -l <"$tmp/g.csv") - 1))" -eq 20 ] &&
       head -1 "$tmp/g.csv" | grep -q ',stable,status,branch$' &&
       sed -n 2p "$tmp/g.csv" | grep -q '^0.1,' && tail -1 "$tmp/g.csv" | grep -q '^2,'; then
        pass; else fail "grid CSV rows"; fi
else fail "spectrum --grid run"; fi

# peak with --vary: one row per value, 5 columns + NAME.
if "$ssi" peak --vary chi=5,50 >"$tmp/p.csv" 2>"$tmp/err"; then
    if head -1 "$tmp/p.csv" | grep -q '^chi,mu1,omega_mu1,mu2,omega_mu2,status$' &&
       [ "$(awk -F, 'NR>1 && $6=="ok" && $2>0 && $4>0' "$tmp/p.csv" | wc -l)" -eq 2 ]; then
        pass; else fail "peak --vary CSV"; fi
else fail "peak --vary run"; fi

# No half-written file: an existing --output is untouched by a run that
# fails on input, and an unwritable directory leaves nothing behind.
echo "previous" >"$tmp/keep.csv"
"$ssi" spectrum --chi -3 --output "$tmp/keep.csv" >/dev/null 2>&1
if [ "$(cat "$tmp/keep.csv")" = "previous" ]; then pass; else fail "output clobbered on bad input"; fi
"$ssi" spectrum --output "$tmp/nodir/x.csv" >/dev/null 2>"$tmp/err"
rc=$?
if [ $rc -ne 0 ] && [ ! -e "$tmp/nodir/x.csv" ]; then pass; else fail "unwritable output: exit $rc"; fi
if [ -z "$(ls "$tmp" | grep -v '^\(s\|g\|p\|keep\)\.csv$\|^out$\|^err$')" ]; then pass; else fail "temporary files left: $(ls "$tmp")"; fi

echo "cli_spectrum: $npass passed, $nfail failed"
[ $nfail -eq 0 ]
