#!/usr/bin/env bash
# ssi-bench --model NAME on declared models (three-element, two-storey) at
# non-default inputs: the JSON has the legacy shape plus the model and its
# inputs, every contender solves every point, the harmonic-balance block
# covers all of the model's DOFs and elements, and ssi-newton's solutions
# (--solutions) equal `ssi solve --model NAME --omega W` at a few points.
# The op counts are the sum of the rows of generated/ssi_dm_NAME.c's
# banner, and ssi-derive (when built next to ssi-bench) is timed on the
# model file.  --variant NAME is the alias for a declared name; a bad model
# input exits 2 with one line.  Counts and values only, never times.
# Usage: tests/bench/bench_model_cli.sh PATH/TO/ssi-bench PATH/TO/ssi SOURCE_DIR
set -u
usage="usage: $0 PATH/TO/ssi-bench PATH/TO/ssi SOURCE_DIR"
bench=${1:?$usage}
ssi=${2:?$usage}
src=${3:?$usage}
command -v python3 >/dev/null || { echo "FAIL: bench_model_cli needs python3"; exit 1; }
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
nfail=0
fail() { echo "FAIL: $*"; nfail=$((nfail + 1)); }

common=(--points 200 --repeats 1 --hb-points 2 --th-points 1)
derive=$(dirname "$bench")/ssi-derive
[ -x "$derive" ] && have_derive=1 || have_derive=0

# model, derive (--no-derive or --derive-repeats 1), its non-default inputs
check_model() {
    local model=$1 drv=$2; shift 2
    local inputs=("$@")
    local dargs=(--no-derive)
    [ "$drv" = derive ] && dargs=(--derive-repeats 1)
    "$bench" --model "$model" "${common[@]}" "${dargs[@]}" "${inputs[@]}" --json \
        --solutions "$tmp/$model.csv" >"$tmp/$model.json" 2>"$tmp/err" \
        || { fail "$model: exit $? ($(cat "$tmp/err"))"; return; }
    # a warning here would say ssi-derive's counts differ from the banner
    [ -s "$tmp/err" ] && fail "$model: stderr: $(cat "$tmp/err")"
    python3 - "$tmp/$model.json" "$model" "$drv" "$have_derive" \
        "$src/generated/ssi_dm_${model//-/_}.c" "${inputs[@]}" <<'EOP' || fail "$model: JSON"
import json, re, sys
d = json.load(open(sys.argv[1]))
model, drv, have_derive, gen, given = sys.argv[2], sys.argv[3], sys.argv[4] == "1", sys.argv[5], sys.argv[6:]
banner = open(gen).read().split("Operation counts", 1)[1].split("*/", 1)[0]
rows = [tuple(map(int, r)) for r in re.findall(r"(\d+) +-> +(\d+)", banner)]
assert rows and d["ops"] == {"without_cse": sum(r[0] for r in rows),
                             "with_cse": sum(r[1] for r in rows)}, (d["ops"], rows)
if drv == "derive" and have_derive:
    assert 0 < d["derive_seconds"] < 60, d["derive_seconds"]
else:
    assert d["derive_seconds"] is None, d["derive_seconds"]
assert set(d) == {"points", "setup", "machine", "contenders",
                  "derive_seconds", "ops", "harmonic_balance"}, d.keys()
assert d["points"] == 200
s = d["setup"]
assert s["model"] == model.replace("-", "_"), s
for k, v in zip(given[0::2], given[1::2]):
    assert s["inputs"][k[2:]] == float(v), (k, v, s["inputs"])
assert [c["name"] for c in d["contenders"]] == ["ssi-newton", "ssi-continuation",
    "gsl-hybrids", "gsl-hybrid", "gsl-hybridsj", "gsl-newton"]
for c in d["contenders"]:
    if c["name"] == "ssi-continuation" and c["us_per_point"] is None:
        continue
    assert c["failures"] == 0 and 0 < c["iterations_per_point"] < 50, c
assert d["contenders"][0]["iterations_per_point"] < 4, d["contenders"][0]
hb = d["harmonic_balance"]
names = [c["name"] for c in hb["contenders"]]
assert names == ["ssi-hb-7", "ssi-hb-15", "ssi-hb-31", "ssi-hb-15-odd",
                 "ssi-hb-31-odd", "ssi-hb-47", "ssi-hb-15-tail", "ssi-hb-31-tail",
                 "ssi-hb-15-auto", "time-history"], names
th = hb["contenders"][-1]
assert th["points"] == 1 and th["iterations_per_point"] >= 4, th
for c in hb["contenders"][:-1]:
    assert c["points"] == 2 and c["iterations_per_point"] is not None, c
    # every DOF's and element's first harmonic and every element's peak
    # against the time history: close, and measured (not null)
    assert 0 <= c["max_deviation_from_time_history"] < 0.1, c
assert hb["jacobian"]["H"] == 15, hb
EOP
    # ssi-newton's solutions against ssi solve at the same inputs
    local rows header
    rows=$(($(wc -l <"$tmp/$model.csv") - 1))
    [ "$rows" = 200 ] || fail "$model: --solutions has $rows rows, expected 200"
    header=$("$ssi" solve --model "$model" --omega 1 "${inputs[@]}" | head -1)
    [ "$(head -1 "$tmp/$model.csv")" = "$header" ] || fail "$model: --solutions header"
    [ "$(tail -n +2 "$tmp/$model.csv" | grep -c ",ok$")" = 200 ] \
        || fail "$model: not every --solutions row is ok"
    for row in 2 67 134 201; do
        local line w
        line=$(sed -n "${row}p" "$tmp/$model.csv")
        w=${line%%,*}
        "$ssi" solve --model "$model" --omega "$w" "${inputs[@]}" >"$tmp/solve" 2>"$tmp/err" \
            || { fail "$model: ssi solve --omega $w: $(cat "$tmp/err")"; continue; }
        python3 - "$line" "$(sed -n 2p "$tmp/solve")" "$header" <<'EOP' || fail "$model: omega $w"
import math, sys
a, b, cols = (x.split(",") for x in sys.argv[1:4])
assert len(a) == len(b) == len(cols) and a[-1] == b[-1] == "ok", (a, b)
for name, x, y in zip(cols[1:-1], a[1:-1], b[1:-1]):
    x, y = float(x), float(y)
    d = abs(x - y) if name.startswith("phi") else abs(x - y) / max(abs(y), 1e-300)
    if name.startswith("phi"):
        d = min(d, abs(d - 2 * math.pi))
    assert d < 1e-7, (name, x, y)
EOP
    done
}

check_model three-element derive --middle-share 0.3 --ga 0.8 --ebar 0.1
check_model two-storey --no-derive --stiffness-ratio-2 0.8 --mass-ratio-2 0.7 --ga 1.2

# --variant NAME: the alias, for a declared name that is no built-in variant
"$bench" --variant three-element --points 20 --repeats 1 --no-derive --only ssi-newton \
    --middle-share 0.3 --json >"$tmp/alias.json" 2>"$tmp/err" || fail "--variant alias: $(cat "$tmp/err")"
grep -q '"model": "three_element"' "$tmp/alias.json" || fail "--variant alias: model"
grep -q '"middle-share": 0.3' "$tmp/alias.json" || fail "--variant alias: inputs"

expect_bad() {
    local needle=$1; shift
    "$bench" "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    if [ $rc -ne 2 ] || [ -s "$tmp/out" ] || [ "$(wc -l <"$tmp/err")" -ne 1 ] ||
       ! grep -q -- "$needle" "$tmp/err"; then
        fail "ssi-bench $*: rc=$rc, stderr: $(cat "$tmp/err")"
    fi
}
expect_bad "--middle-share: invalid value '1': expected a number in \[0, 1)" \
    --model three-element --middle-share 1
expect_bad "--points" --model two-storey --points 1
expect_bad "--chi" --model two-storey --chi -3
expect_bad "unknown model 'nope'" --model nope

if [ $nfail -ne 0 ]; then echo "bench_model_cli: $nfail failure(s)"; exit 1; fi
echo "bench_model_cli: all checks passed"
