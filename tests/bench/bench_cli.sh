#!/usr/bin/env bash
# ssi-bench end to end on a short sweep: the JSON has exactly the documented
# shape, ssi-derive's output and the ssi_gen.h banner are parsed (with a
# stand-in derive and header, so the numbers are known), and bad options
# exit 2 with one stderr line.  Times are printed, never asserted.
# Usage: tests/bench/bench_cli.sh PATH/TO/ssi-bench
set -u
bench=${1:?usage: $0 PATH/TO/ssi-bench}
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
nfail=0
fail() { echo "FAIL: $*"; nfail=$((nfail + 1)); }

# Stand-in ssi-derive: checks its arguments, writes into --out, records it.
cat >"$tmp/derive" <<EOS
#!/usr/bin/env bash
[ "\$1" = --out ] && [ -d "\$2" ] && [ "\$3" = --variants ] && [ \$# = 3 ] || exit 9
echo "\$2" >>"$tmp/outdirs"
echo x >"\$2/ssi_gen.h"
echo "ssi-derive: derivation 0.25 s, CSE + emission 0.0625 s; operations 12345 -> 678 after CSE"
echo "ssi-derive: audit 0.125 s"
EOS
chmod +x "$tmp/derive"
printf '/* Operation counts of the generated bodies\n *   paper  1 -> 1\n *   total                   12345 ->    678\n */\n' >"$tmp/gen.h"
printf '#!/bin/sh\nexit 1\n' >"$tmp/bad-derive"
chmod +x "$tmp/bad-derive"

common=(--points 300 --repeats 2 --derive-repeats 2 --gen-header "$tmp/gen.h"
        --hb-points 20 --th-points 2)
"$bench" "${common[@]}" --json --derive "$tmp/derive" >"$tmp/json" 2>"$tmp/err" \
    || fail "--json exit $? ($(cat "$tmp/err"))"
cat "$tmp/json"
[ "$(wc -l <"$tmp/outdirs" 2>/dev/null)" = 2 ] || fail "derive not run twice"
while read -r d; do [ -e "$d" ] && fail "derive output dir $d left behind"; done <"$tmp/outdirs"

if command -v python3 >/dev/null; then
    python3 - "$tmp/json" <<'EOP' || fail "JSON shape"
import json, sys
d = json.load(open(sys.argv[1]))
assert set(d) == {"points", "setup", "machine", "contenders",
                  "derive_seconds", "ops", "harmonic_balance"}, d.keys()
# Harmonic balance (issue 11): its contenders, timed from the KB solutions,
# agree with the time history and beat it; the analytic Jacobian beats
# forward differences.
hb = d["harmonic_balance"]
assert [c["name"] for c in hb["contenders"]] == ["ssi-hb-7", "ssi-hb-15", "ssi-hb-31",
                                                 "ssi-hb-15-odd", "ssi-hb-31-odd",
                                                 "ssi-hb-47", "ssi-hb-15-tail",
                                                 "ssi-hb-31-tail", "ssi-hb-15-auto",
                                                 "time-history"], hb
for c in hb["contenders"]:
    assert set(c) == {"name", "points", "us_per_point", "us_per_point_min", "us_per_point_max",
                      "iterations_per_point", "max_deviation_from_time_history",
                      "time_history_ratio", "time_history_ratio_min",
                      "time_history_ratio_max"}, c
    assert c["us_per_point_min"] <= c["us_per_point"] <= c["us_per_point_max"], c
th = hb["contenders"][-1]
assert th["points"] == 2 and th["max_deviation_from_time_history"] is None, th
assert th["time_history_ratio"] is None, th
for c in hb["contenders"][:-1]:
    assert c["points"] == 20 and c["us_per_point"] < th["us_per_point"], c
    # the paired ratio (median over the rounds of TH time / HB time in the
    # same round) lies within its spread and says HB is the faster
    assert (1 < c["time_history_ratio_min"] <= c["time_history_ratio"]
            <= c["time_history_ratio_max"]), c
    # H = 7 still errs by several per cent in the superharmonic region
    assert c["max_deviation_from_time_history"] < (0.3 if c["name"] == "ssi-hb-7" else 0.01), c
assert hb["jacobian"]["H"] == 15, hb
assert hb["jacobian"]["analytic_us"] < hb["jacobian"]["forward_differences_us"], hb
assert d["points"] == 300
# The conditions are stated: every contender gets sigma once per point.
assert d["setup"]["sigma_once_per_point"] is True, d["setup"]
assert d["setup"]["starts"] == "quartic", d["setup"]
assert d["setup"]["tolerance"] == 1e-10 and d["setup"]["repeats"] == 2
assert set(d["machine"]) == {"cpu", "cores", "load_average"}, d["machine"]
assert d["machine"]["cores"] >= 1 and len(d["machine"]["load_average"]) == 3
names = [c["name"] for c in d["contenders"]]
assert names == ["ssi-newton", "ssi-continuation", "gsl-hybrids",
                 "gsl-hybrid", "gsl-hybridsj", "gsl-newton"], names
for c in d["contenders"]:
    assert set(c) == {"name", "us_per_point", "us_per_point_min",
                      "us_per_point_max", "iterations_per_point",
                      "evaluations_per_point", "failures"}, c
    if c["name"] == "ssi-continuation" and c["us_per_point"] is None:
        continue          # reported missing, never invented
    assert c["us_per_point"] > 0, c
    # The median lies within the spread over the repeats.
    assert c["us_per_point_min"] <= c["us_per_point"] <= c["us_per_point_max"], c
    assert 0 < c["iterations_per_point"] < 50, c
    assert c["failures"] == 0, c
# Newton from predicted starts: few iterations per point.
assert d["contenders"][0]["iterations_per_point"] < 4
assert d["ops"] == {"with_cse": 678, "without_cse": 12345}, d["ops"]
assert d["derive_seconds"] > 0 and d["derive_seconds"] < 60
EOP
else
    for n in ssi-newton ssi-continuation gsl-hybrids gsl-hybrid gsl-hybridsj gsl-newton; do
        grep -q "\"name\": \"$n\"" "$tmp/json" || fail "JSON lacks $n"
    done
    grep -q '"ops": {"with_cse": 678, "without_cse": 12345}' "$tmp/json" || fail "JSON ops"
fi

# Table: ssi-newton is the baseline (ratio 1.00), derive components parsed.
"$bench" "${common[@]}" --derive "$tmp/derive" >"$tmp/table" 2>"$tmp/err" || fail "table exit $?"
cat "$tmp/table"
grep -Eq '^ssi-newton +300 +[0-9.]+ +1\.00 ' "$tmp/table" || fail "table baseline row"
grep -Eq '^gsl-hybrids +300 +[0-9.]+ +[0-9.]+ ' "$tmp/table" || fail "table gsl-hybrids row"
grep -q 'derivation 0.250 s, CSE + emission 0.062 s, audit 0.125 s' "$tmp/table" || fail "derive breakdown"
grep -q '12345 without CSE -> 678 with CSE' "$tmp/table" || fail "op counts"
grep -Eq '^ssi-hb-15 +20 +[0-9.]+ ' "$tmp/table" || fail "table ssi-hb-15 row"
grep -Eq '^time-history +2 +[0-9.]+ ' "$tmp/table" || fail "table time-history row"
grep -q 'HB Jacobian at H = 15: analytic' "$tmp/table" || fail "table HB Jacobian line"

# A failing derive is reported, not fatal; JSON gets null.
"$bench" "${common[@]}" --only gsl-newton --json --derive "$tmp/bad-derive" >"$tmp/j2" 2>/dev/null \
    || fail "bad derive exit $?"
grep -q '"derive_seconds": null' "$tmp/j2" || fail "bad derive: derive_seconds not null"

expect_bad() {
    local needle=$1; shift
    "$bench" "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    if [ $rc -ne 2 ] || [ -s "$tmp/out" ] || [ "$(wc -l <"$tmp/err")" -ne 1 ] ||
       ! grep -q -- "$needle" "$tmp/err"; then
        fail "ssi-bench $*: rc=$rc, stderr: $(cat "$tmp/err")"
    fi
}
expect_bad --points --points 1
expect_bad --points --points 2.5
expect_bad --repeats --repeats 0
expect_bad --omega-max --omega-min 1 --omega-max 0.5
expect_bad --only --only gsl-bogus
expect_bad --clock --clock sometimes
expect_bad --start --start middle
expect_bad --chi --chi -3
expect_bad --bogus --bogus

if [ $nfail -ne 0 ]; then echo "bench_cli: $nfail failure(s)"; exit 1; fi
echo "bench_cli: all checks passed"
