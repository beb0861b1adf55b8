#!/usr/bin/env bash
# verify_cli: `ssi verify` contract: bad input exits 2 with one stderr line
# naming the option and value; a small good run writes the documented CSV
# (header, one row per grid point, status ok, no NaN) through --output.
set -u
ssi=${1:?usage: cli_verify.sh PATH/TO/ssi}
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
nfail=0

bad() { # bad NEEDLE ARGS...
    local needle=$1; shift
    "$ssi" verify "$@" >"$tmp/out" 2>"$tmp/err"; local rc=$?
    if [ $rc -ne 2 ] || [ -s "$tmp/out" ] || [ "$(wc -l <"$tmp/err")" -ne 1 ] ||
       ! grep -q -- "$needle" "$tmp/err"; then
        echo "FAIL: ssi verify $*: rc=$rc, stderr: $(cat "$tmp/err")"
        nfail=$((nfail + 1))
    fi
}

bad "missing required option --grid"
bad "--grid" --grid 1:0.5:3
bad "--grid" --grid 0.5:1:1
bad "--grid" --grid 0:1:3
bad "--grid" --grid 0.5:1
bad "'nan'" --grid nan:1:3
bad "--segments" --grid 0.5:1:3 --segments 8
bad "--segments" --grid 0.5:1:3 --segments 12x
bad "--tol" --grid 0.5:1:3 --tol 0
bad "--max-cycles" --grid 0.5:1:3 --max-cycles 2
bad "--start" --grid 0.5:1:3 --start warm
bad "--stepper" --grid 0.5:1:3 --stepper rk45
bad "--rtol" --grid 0.5:1:3 --rtol 1
bad "--alpha" --grid 0.5:1:3 --alpha 2
bad "--output" --grid 0.5:1:3 --output ''

# Good run: 3 points of the linear paper model; KB and time history agree.
if ! "$ssi" verify --grid 0.5:1.5:3 --alpha 1 --output "$tmp/v.csv" 2>"$tmp/err"; then
    echo "FAIL: good run exited nonzero: $(cat "$tmp/err")"; nfail=$((nfail + 1))
else
    head -1 "$tmp/v.csv" | grep -q '^omega,A1_kb,A1_th,err_A1,A2_kb,A2_th,err_A2,A3_kb,A3_th,err_A3,A4_kb,A4_th,err_A4,mu1_th,err_mu1,mu2_th,err_mu2,' ||
        { echo "FAIL: header: $(head -1 "$tmp/v.csv")"; nfail=$((nfail + 1)); }
    [ "$(wc -l <"$tmp/v.csv")" -eq 4 ] || { echo "FAIL: expected 3 rows"; nfail=$((nfail + 1)); }
    grep -qi nan "$tmp/v.csv" && { echo "FAIL: NaN in output"; nfail=$((nfail + 1)); }
    # alpha = 1: |err_A1..A4| <= 1e-4 and status ok on every row
    awk -F, 'NR > 1 { for (i = 4; i <= 13; i += 3) if ($i > 1e-4 || $i < -1e-4) bad = 1;
                      if ($NF != "ok") bad = 1 } END { exit bad }' "$tmp/v.csv" ||
        { echo "FAIL: linear errors or status:"; cat "$tmp/v.csv"; nfail=$((nfail + 1)); }
    ls "$tmp" | grep -q '\.tmp\.' && { echo "FAIL: temporary left behind"; nfail=$((nfail + 1)); }
fi

if [ $nfail -eq 0 ]; then echo "verify_cli: PASS"; else echo "verify_cli: FAIL ($nfail)"; fi
[ $nfail -eq 0 ]
