#!/usr/bin/env bash
# verify_cli_model: `ssi verify --model NAME`, the declared models' time
# histories beside KB.  Bad input exits 2 with one stderr line naming the
# option, the value and the valid range; a good run prints one column
# triple per named output (amplitude errors, phase differences), the true
# peaks and means per element, and status ok; at alpha = 1 every error is
# <= 1e-4; massive-footing at m0 = 0 gives paper's rows.
set -u
ssi=${1:?usage: cli_verify_model.sh PATH/TO/ssi}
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
if ! "$ssi" verify --model three-element --omega 0.9 --alpha 1 --output "$tmp/t.csv" 2>"$tmp/err"; then
    echo "FAIL: linear three-element run exited nonzero: $(cat "$tmp/err")"; nfail=$((nfail + 1))
else
    head -1 "$tmp/t.csv" | grep -q '^omega,A1_kb,A1_th,err_A1,phi1_kb,phi1_th,diff_phi1,A2_kb,.*,A5_kb,A5_th,err_A5,A3_peak_th,err_A3_peak,.*,A5_peak_th,err_A5_peak,mean_R1_th,mean_R2_th,mean_R3_th,cycles,kb_jump,status$' ||
        { echo "FAIL: header: $(head -1 "$tmp/t.csv")"; nfail=$((nfail + 1)); }
    [ "$(wc -l <"$tmp/t.csv")" -eq 2 ] || { echo "FAIL: expected 1 row"; nfail=$((nfail + 1)); }
    grep -qi nan "$tmp/t.csv" && { echo "FAIL: NaN in output"; nfail=$((nfail + 1)); }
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

if [ $nfail -eq 0 ]; then echo "verify_cli_model: PASS"; else echo "verify_cli_model: FAIL ($nfail)"; fi
[ $nfail -eq 0 ]
