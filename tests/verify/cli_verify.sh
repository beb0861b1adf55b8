#!/usr/bin/env bash
# verify_cli: `ssi verify` contract: bad input exits 2 with one stderr line
# naming the option and value; a small good run writes the documented CSV
# (header, one row per grid point, status ok, no NaN) through --output.
# With --model NAME (a declared model): bad input likewise, naming the
# option, value and range; a good run prints one column triple per named
# output (amplitude errors, phase differences), the true peaks and means
# per element and status ok; at alpha = 1 every error is <= 1e-4;
# massive-footing at m0 = 0 gives paper's rows.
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

# good CSV ROWS HEADER-REGEX ARGS...: the run succeeds and writes CSV
# with that header, ROWS rows and no NaN (returns 1 when it failed).
good() {
    local csv=$1 rows=$2 header=$3; shift 3
    if ! "$ssi" verify "$@" --output "$csv" 2>"$tmp/err"; then
        echo "FAIL: ssi verify $*: exited nonzero: $(cat "$tmp/err")"; nfail=$((nfail + 1))
        return 1
    fi
    head -1 "$csv" | grep -q -- "$header" || { echo "FAIL: header: $(head -1 "$csv")"; nfail=$((nfail + 1)); }
    [ "$(wc -l <"$csv")" -eq $((rows + 1)) ] || { echo "FAIL: expected $rows rows"; nfail=$((nfail + 1)); }
    grep -qi nan "$csv" && { echo "FAIL: NaN in output"; nfail=$((nfail + 1)); }
    return 0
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
if good "$tmp/v.csv" 3 '^omega,A1_kb,A1_th,err_A1,A2_kb,A2_th,err_A2,A3_kb,A3_th,err_A3,A4_kb,A4_th,err_A4,mu1_th,err_mu1,mu2_th,err_mu2,' \
        --grid 0.5:1.5:3 --alpha 1; then
    # alpha = 1: |err_A1..A4| <= 1e-4 and status ok on every row
    awk -F, 'NR > 1 { for (i = 4; i <= 13; i += 3) if ($i > 1e-4 || $i < -1e-4) bad = 1;
                      if ($NF != "ok") bad = 1 } END { exit bad }' "$tmp/v.csv" ||
        { echo "FAIL: linear errors or status:"; cat "$tmp/v.csv"; nfail=$((nfail + 1)); }
    ls "$tmp" | grep -q '\.tmp\.' && { echo "FAIL: temporary left behind"; nfail=$((nfail + 1)); }
fi

# ---- declared models: ssi verify --model NAME ----
bad "unknown model 'nosuch'; expected one of: " --model nosuch --omega 1
bad "expected exactly one of --omega" --model paper
bad "expected exactly one of --omega" --model paper --omega 1 --grid 0.5:1:3
bad "omega: invalid value '0'" --model paper --omega 0
bad "\-\-footing-mass-ratio: invalid value '-1': expected a number in \[0, inf)" \
    --model massive-footing --omega 1 --footing-mass-ratio -1
bad "\-\-alpha: invalid value '2': expected a number in \[0, 1\]" --model three-element --omega 1 --alpha 2
bad "\-\-ebar: invalid value '1.5'.*omega-theta" --model paper --omega 1 --ebar 1.5
bad "\-\-middle-share" --model paper --omega 1 --middle-share 0.1
bad "\-\-segments" --model rigid --omega 1 --segments 8
bad "\-\-stepper" --model rigid --omega 1 --stepper rk45
bad "\-\-grid" --model rigid --grid 1:0.5:3

# Help: the model's own options and the column description.
if ! "$ssi" verify --model massive-footing --help >"$tmp/help" 2>&1 ||
   ! grep -q -- "--footing-mass-ratio" "$tmp/help" || ! grep -q "X_peak_th" "$tmp/help"; then
    echo "FAIL: verify --model massive-footing --help"; nfail=$((nfail + 1))
fi

# Linear three-element: header, one row, every err within 1e-4, status ok.
if good "$tmp/t.csv" 1 '^omega,A1_kb,A1_th,err_A1,phi1_kb,phi1_th,diff_phi1,A2_kb,.*,A5_kb,A5_th,err_A5,A3_peak_th,err_A3_peak,.*,A5_peak_th,err_A5_peak,mean_R1_th,mean_R2_th,mean_R3_th,cycles,kb_jump,status$' \
        --model three-element --omega 0.9 --alpha 1; then
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /^(err|diff)_/) c[i] = 1 }
             NR > 1 { for (i in c) if ($i == "" || $i > 1e-4 || $i < -1e-4) bad = 1
                      if ($NF != "ok") bad = 1 } END { exit bad }' "$tmp/t.csv" ||
        { echo "FAIL: linear errors or status:"; cat "$tmp/t.csv"; nfail=$((nfail + 1)); }
fi

# massive-footing at m0 = 0 (a singular mass matrix) on a grid, default
# alpha: it runs, and its rows are paper's (the same equations).
if ! "$ssi" verify --model massive-footing --footing-mass-ratio 0 --grid 0.8:1.2:2 >"$tmp/m.csv" 2>"$tmp/err" ||
   ! "$ssi" verify --model paper --grid 0.8:1.2:2 >"$tmp/p.csv" 2>>"$tmp/err"; then
    echo "FAIL: massive-footing at m0 = 0 or paper: $(cat "$tmp/err")"; nfail=$((nfail + 1))
else
    [ "$(wc -l <"$tmp/m.csv")" -eq 3 ] || { echo "FAIL: expected 2 rows"; nfail=$((nfail + 1)); }
    awk -F, 'NR == FNR { a[FNR] = $0; next }
             { n = split(a[FNR], x, ","); if (n != NF) bad = 1
               for (i = 1; i <= NF; i++) {
                   if (FNR == 1 || $i !~ /^-?[0-9]/) { if ($i != x[i]) bad = 1; continue }
                   d = $i - x[i]; s = ($i < 0 ? -$i : $i) + 1e-3
                   if (d > 1e-6 * s || d < -1e-6 * s) bad = 1 } }
             END { exit bad }' "$tmp/p.csv" "$tmp/m.csv" ||
        { echo "FAIL: massive-footing at m0 = 0 differs from paper:"; cat "$tmp/m.csv" "$tmp/p.csv"; nfail=$((nfail + 1)); }
fi

if [ $nfail -eq 0 ]; then echo "verify_cli: PASS"; else echo "verify_cli: FAIL ($nfail)"; fi
[ $nfail -eq 0 ]
