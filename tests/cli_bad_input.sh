#!/usr/bin/env bash
# CLI contract of `ssi`: every bad invocation exits 2 with exactly one
# stderr line naming the offending option, and good ones print clean CSV.
# Usage: tests/cli_bad_input.sh PATH/TO/ssi
set -u

ssi=${1:-}
if [ -z "$ssi" ] || [ ! -x "$ssi" ]; then
    echo "usage: $0 PATH/TO/ssi (got '${ssi}')" >&2
    exit 2
fi

tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT

npass=0
nfail=0
failed=()

pass() { npass=$((npass + 1)); }
fail() {
    nfail=$((nfail + 1))
    failed+=("$1")
    echo "FAIL: $1: $2"
    if [ -s "$tmp/err" ]; then sed 's/^/    stderr: /' "$tmp/err"; fi
}

run() {
    "$ssi" "$@" >"$tmp/out" 2>"$tmp/err"
    rc=$?
}

# Lines in a file, counting an unterminated last line too: "a\nb" is two.
nlines() { awk 'END { print NR }' "$1"; }

# expect_bad NAME NEEDLE... -- ARGS...  (NAME "" means "ssi ARGS")
# Exit status 2, nothing on stdout, exactly one "ssi: " line on stderr that
# contains every NEEDLE (the option name, and for value errors the value as
# given and the word "expected").
expect_bad() {
    local name=$1 needle
    local -a needles=()
    shift
    while [ $# -gt 0 ] && [ "$1" != "--" ]; do needles+=("$1"); shift; done
    shift
    [ -n "$name" ] || name="ssi $*"
    run "$@"
    if [ "$rc" -ne 2 ]; then fail "$name" "exit status $rc, expected 2"; return; fi
    if [ -s "$tmp/out" ]; then fail "$name" "wrote to stdout"; return; fi
    if [ "$(nlines "$tmp/err")" -ne 1 ] || [ "$(wc -l <"$tmp/err")" -ne 1 ]; then
        fail "$name" "stderr has $(nlines "$tmp/err") lines, expected exactly 1"
        return
    fi
    if ! grep -q '^ssi: ' "$tmp/err"; then
        fail "$name" "stderr line does not start with 'ssi: '"; return
    fi
    for needle in "${needles[@]}"; do
        if ! grep -qF -- "$needle" "$tmp/err"; then
            fail "$name" "stderr line does not mention \"$needle\""; return
        fi
    done
    pass
}

# expect_bad_value OPTION VALUE [EXTRA-NEEDLE] -- ARGS...: a rejected value.
expect_bad_value() {
    local opt=$1 val=$2
    shift 2
    expect_bad "" "--$opt" "'$val'" "expected" "$@"
}

number='-?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?'

# expect_csv NAME HEADER ROW-REGEX -- ARGS...: exit 0, empty stderr, exactly
# the header line and one row matching the regex, and no nan/inf anywhere.
expect_csv() {
    local name=$1 header=$2 row=$3
    shift 4
    run "$@"
    if [ "$rc" -ne 0 ]; then fail "$name" "exit status $rc, expected 0"; return; fi
    if [ -s "$tmp/err" ]; then fail "$name" "wrote to stderr"; return; fi
    if [ "$(nlines "$tmp/out")" -ne 2 ]; then
        fail "$name" "stdout has $(nlines "$tmp/out") lines, expected 2"; return
    fi
    if [ "$(sed -n 1p "$tmp/out")" != "$header" ]; then
        fail "$name" "header is '$(sed -n 1p "$tmp/out")', expected '$header'"
        return
    fi
    if grep -qi -e nan -e inf "$tmp/out"; then
        fail "$name" "output contains nan/inf: $(sed -n 2p "$tmp/out")"; return
    fi
    if ! sed -n 2p "$tmp/out" | grep -Eq "^${row}\$"; then
        fail "$name" "row '$(sed -n 2p "$tmp/out")' is not $row"; return
    fi
    pass
}

# ---- bad input: both point commands share the model-option parser --------
for cmd in sigma solve; do
    w=(--omega 0.8)
    expect_bad_value chi abc        -- "$cmd" "${w[@]}" --chi abc
    expect_bad_value chi ''         -- "$cmd" "${w[@]}" --chi ''
    expect_bad_value chi ' 5'       -- "$cmd" "${w[@]}" --chi ' 5'
    expect_bad_value chi 5x         -- "$cmd" "${w[@]}" --chi 5x
    expect_bad_value chi nan        -- "$cmd" "${w[@]}" --chi nan
    expect_bad_value chi NaN        -- "$cmd" "${w[@]}" --chi NaN
    expect_bad_value h-ratio inf    -- "$cmd" "${w[@]}" --h-ratio inf
    expect_bad_value ga -infinity   -- "$cmd" "${w[@]}" --ga -infinity
    expect_bad_value chi 1e999      -- "$cmd" "${w[@]}" --chi 1e999
    expect_bad_value nu 0.5 '[0, 0.5)' -- "$cmd" "${w[@]}" --nu 0.5
    expect_bad_value alpha 1.5 '[0, 1]' -- "$cmd" "${w[@]}" --alpha 1.5
    expect_bad_value ebar 1 'omega-theta=1)' -- "$cmd" "${w[@]}" --ebar 1
    expect_bad_value ebar 1.2 'omega-theta=1)' -- "$cmd" "${w[@]}" --ebar 1.2
    expect_bad_value ebar 0.6 'omega-theta=0.5)' \
        -- "$cmd" "${w[@]}" --ebar 0.6 --omega-theta 0.5
    # the order of the two options must not matter
    expect_bad_value ebar 0.6 'omega-theta=0.5)' \
        -- "$cmd" "${w[@]}" --omega-theta 0.5 --ebar 0.6
    # a default made invalid by another option is still reported as ebar
    expect_bad "$cmd ebar default vs omega-theta" --ebar "omega-theta=0.1)" \
        -- "$cmd" "${w[@]}" --omega-theta 0.1
    expect_bad_value zeta-x -0.01   -- "$cmd" "${w[@]}" --zeta-x -0.01
    expect_bad_value chi 0 '(0, inf)' -- "$cmd" "${w[@]}" --chi 0
    expect_bad_value chi -1 '(0, inf)' -- "$cmd" "${w[@]}" --chi -1
    expect_bad_value chi -1 '(0, inf)' -- "$cmd" "${w[@]}" --chi=-1
    expect_bad "$cmd unknown variant" --variant "'bogus'" paper \
        -- "$cmd" "${w[@]}" --variant bogus
    expect_bad "$cmd unknown option" --bogus -- "$cmd" "${w[@]}" --bogus 1
    expect_bad "$cmd unknown short option" -x -- "$cmd" "${w[@]}" -x
    expect_bad "$cmd missing argument" --chi -- "$cmd" "${w[@]}" --chi
    expect_bad "$cmd missing --omega" --omega -- "$cmd"
    expect_bad "$cmd missing --omega with options" --omega -- "$cmd" --chi 5
    expect_bad "$cmd stray argument" "'extra'" -- "$cmd" "${w[@]}" extra
    expect_bad "$cmd ambiguous abbreviation" --ze -- "$cmd" "${w[@]}" --ze 1
    expect_bad_value omega abc      -- "$cmd" --omega abc
    expect_bad_value omega ''       -- "$cmd" --omega ''
    expect_bad_value omega 0 '(0, inf)' -- "$cmd" --omega 0
    expect_bad_value omega -1 '(0, inf)' -- "$cmd" --omega -1
    expect_bad_value omega nan      -- "$cmd" --omega nan
    expect_bad_value omega inf      -- "$cmd" --omega inf
    expect_bad_value omega 0.8.1    -- "$cmd" --omega=0.8.1
done
expect_bad "no command" command --
expect_bad "unknown command" "'frobnicate'" -- frobnicate --omega 0.8
expect_bad "unknown top-level option" --bogus -- --bogus

# ---- good input --------------------------------------------------------------
run --version
if [ "$rc" -eq 0 ] && [ "$(cat "$tmp/out")" = "ssi 0.1.0" ] && [ ! -s "$tmp/err" ]; then
    pass
else
    fail "--version" "exit $rc, stdout '$(cat "$tmp/out")'"
fi
for args in "--help" "sigma --help" "solve --help" "solve --chi abc --help"; do
    # shellcheck disable=SC2086 # word splitting of args is intended
    run $args
    if [ "$rc" -eq 0 ] && grep -q '^Usage: ssi' "$tmp/out" && [ ! -s "$tmp/err" ]; then
        pass
    else
        fail "$args" "exit $rc or no usage on stdout"
    fi
done
if grep -qF -- "--floor-gyration-ratio" "$tmp/out"; then pass; else
    fail "solve --help" "does not list the model options"; fi

sigma_header='omega,sigma1,sigma2,sigma3,sigma4'
sigma_row="0\.8(,$number){4}"
solve_header='omega,A1,phi1,A2,phi2,A3,A4,status'
solve_row="0\.8(,$number){6},ok"

expect_csv "sigma defaults" "$sigma_header" "$sigma_row" -- sigma --omega 0.8
cp "$tmp/out" "$tmp/sigma_default"
expect_csv "solve defaults" "$solve_header" "$solve_row" -- solve --omega 0.8
cp "$tmp/out" "$tmp/solve_default"

# Options must reach the model: restating the defaults changes nothing and
# a different chi changes sigma.
run sigma --variant paper --chi 100 --nu 0.33 --omega 0.8
if [ "$rc" -eq 0 ] && cmp -s "$tmp/out" "$tmp/sigma_default"; then pass; else
    fail "sigma explicit defaults" "output differs from the defaults"; fi
run sigma --omega 0.8 --chi 5
if [ "$rc" -eq 0 ] && ! cmp -s "$tmp/out" "$tmp/sigma_default"; then pass; else
    fail "sigma --chi 5" "exit $rc or output identical to chi=100"; fi
run solve --omega=0.8 --ebar 0.2 --alpha 0.1
if [ "$rc" -eq 0 ] && cmp -s "$tmp/out" "$tmp/solve_default"; then pass; else
    fail "solve explicit defaults" "output differs from the defaults"; fi

echo "cli_bad_input: $npass passed, $nfail failed"
if [ "$nfail" -ne 0 ]; then
    printf '  failed: %s\n' "${failed[@]}"
    exit 1
fi
exit 0
