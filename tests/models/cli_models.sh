#!/usr/bin/env bash
# cli_models.sh SSI: `ssi solve --model` and `ssi peak --model` at inputs
# away from the defaults: the declared paper against the built-in variant,
# massive-footing at m0 = 0 and three-element at s = 0 against paper, and
# bad input (exit 2, one line).
set -euo pipefail
ssi=$1
fail=0
pt="--chi 5 --ebar 0.35 --omega-theta 1.3 --alpha 0.05 --h-ratio 2"

# same NAME TOL A B: every numeric field of the data lines agrees to TOL (relative)
same() {
    local name=$1 tol=$2
    if ! awk -F, -v tol="$tol" -v name="$name" '
        NR == FNR { a[FNR] = $0; next }
        {
            n = split(a[FNR], x, ","); m = split($0, y, ",")
            if (FNR == 1) next
            for (i = 1; i <= (n < m ? n : m); i++) {
                if (x[i] ~ /^[a-z_]+$/ || y[i] ~ /^[a-z_]+$/) { if (x[i] != y[i]) bad = 1; continue }
                d = x[i] - y[i]; if (d < 0) d = -d
                s = x[i] < 0 ? -x[i] : x[i]
                if (d > tol * (1 + s)) { printf "FAIL %s: field %d %s vs %s\n", name, i, x[i], y[i]; bad = 1 }
            }
        }
        END { exit bad }' <(echo "$3") <(echo "$4"); then
        fail=1
    else
        echo "ok   $name"
    fi
}

for w in 0.4 0.8 1.3 2.1; do
    same "solve paper = built-in at omega $w" 1e-12 \
        "$("$ssi" solve --omega $w $pt)" "$("$ssi" solve --model paper --omega $w $pt)"
    same "solve massive-footing m0=0 = paper at omega $w" 1e-12 \
        "$("$ssi" solve --model paper --omega $w $pt)" \
        "$("$ssi" solve --model massive-footing --footing-mass-ratio 0 --omega $w $pt)"
    same "solve three-element s=0 = paper at omega $w" 1e-12 \
        "$("$ssi" solve --model paper --omega $w $pt)" \
        "$("$ssi" solve --model three-element --middle-share 0 --omega $w $pt | cut -d, -f1-7,9)"
done
# --variant is an alias of --model for the declared models
same "solve --variant three-element = --model" 0 \
    "$("$ssi" solve --model three-element --middle-share 0.35 --omega 0.9 $pt)" \
    "$("$ssi" solve --variant three-element --middle-share 0.35 --omega 0.9 $pt)"
same "peak --variant two-storey = --model" 0 \
    "$("$ssi" peak --model two-storey --omega-max 1.5 --ga 0.8)" \
    "$("$ssi" peak --variant two-storey --omega-max 1.5 --ga 0.8)"
same "peak paper = built-in" 1e-10 "$("$ssi" peak $pt)" "$("$ssi" peak --model paper $pt)"
same "peak massive-footing m0=0 = paper" 1e-10 "$("$ssi" peak --model paper $pt)" \
    "$("$ssi" peak --model massive-footing --footing-mass-ratio 0 $pt)"
same "peak three-element s=0 = paper (mu1, mu2)" 1e-10 "$("$ssi" peak --model paper $pt)" \
    "$("$ssi" peak --model three-element --middle-share 0 $pt | cut -d, -f1-4,7)"
# a heavy footing changes the answer (the model file's inertia terms act)
if [[ "$("$ssi" solve --model massive-footing --footing-mass-ratio 1.5 --omega 0.8 $pt | tail -1)" == \
      "$("$ssi" solve --model paper --omega 0.8 $pt | tail -1)" ]]; then
    echo "FAIL massive-footing: m0 = 1.5 gives the same response as paper"; fail=1
fi

# bad input: exit 2, one line naming the option and the range
bad() {
    local name=$1 want=$2; shift 2
    local rc=0 err
    err=$("$ssi" "$@" 2>&1 >/dev/null) || rc=$?
    if [[ $rc -ne 2 || $(echo "$err" | wc -l) -ne 1 || "$err" != *"$want"* ]]; then
        echo "FAIL bad input $name: exit $rc, message: $err"; fail=1
    else
        echo "ok   bad input $name: $err"
    fi
}
bad chi "--chi: invalid value '-1': expected a number in (0, inf)" solve --model paper --omega 1 --chi -1
bad ebar "--ebar: invalid value '1.5'" solve --model paper --omega 1 --ebar 1.5
bad share "--middle-share: invalid value '1'" solve --model three-element --omega 1 --middle-share 1
bad model "unknown model 'nope'" solve --model nope --omega 1
bad omega "--omega is required" solve --model rigid
bad option "footing-mass-ratio" solve --model paper --omega 1 --footing-mass-ratio 1
bad range "--omega-max" peak --model paper --omega-min 2 --omega-max 1
exit $fail
