#!/usr/bin/env bash
# bad_models.sh SSI_DERIVE SRC: every kind of bad model file gets one
# message with file:line, exit status 2, and nothing written.  Each case is
# a one-line edit of derive/models/paper.model.
set -euo pipefail
derive=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
n=0

# case NAME SED-EXPRESSION EXPECTED-TEXT
case_() {
    local name=$1 expr=$2 want=$3
    local dir=$work/$name
    mkdir -p "$dir/models"
    cp "$src"/derive/models/*.inc "$dir/models/"
    sed -e "$expr" "$src/derive/models/paper.model" > "$dir/models/paper.model"
    if cmp -s "$dir/models/paper.model" "$src/derive/models/paper.model"; then
        echo "FAIL $name: the edit did not apply"; fail=1; return
    fi
    local rc=0 f0=$fail
    "$derive" --model "$dir/models/paper.model" --out "$dir/out" >"$dir/stdout" 2>"$dir/stderr" || rc=$?
    n=$((n + 1))
    if [[ $rc -ne 2 ]]; then echo "FAIL $name: exit $rc, expected 2"; fail=1; fi
    if [[ $(wc -l < "$dir/stderr") -ne 1 ]]; then
        echo "FAIL $name: expected one line on stderr, got:"; cat "$dir/stderr"; fail=1
    fi
    if ! grep -Eq "^$dir/models/[a-z.]+:[0-9]+: " "$dir/stderr"; then
        echo "FAIL $name: message does not start with file:line:"; cat "$dir/stderr"; fail=1
    fi
    if ! grep -q -- "$want" "$dir/stderr"; then
        echo "FAIL $name: message lacks '$want':"; cat "$dir/stderr"; fail=1
    fi
    if [[ -e $dir/out ]] && [[ -n $(ls -A "$dir/out") ]]; then
        echo "FAIL $name: files were written"; ls "$dir/out"; fail=1
    fi
    [[ $fail -eq $f0 ]] && echo "ok   $name: $(cat "$dir/stderr")"
    return 0
}

case_ syntax       's/+ Kv\*u_b = 0/+ Kv*u_b + = 0/'               "cannot parse"
case_ undefined    's/+ Kv\*u_b = 0/+ Kw*u_b = 0/'                 "undefined symbol 'Kw'"
case_ nonlinear    's/+ Kv\*u_b = 0/+ Kv*u_b*phi = 0/'             "not linear in u_b"
case_ inhomogen    's/+ Kv\*u_b = 0/+ Kv*u_b + Kv*delta_y = 0/'   "free of the DOFs"
case_ element      's/deformation u_1 + p\*theta /deformation u_1 + p*theta^2 /' "is not linear"
case_ element-elim 's/deformation u_1 + p\*theta /deformation u_1 + p*theta + u_b /' "eliminated DOF u_b"
case_ dimension    's/+ Cv\*Dt(u_b) +/+ Cv*u_b +/'                  "dimensional mismatch"
case_ default      's/^include soil.inc$/include soil.inc\ninput extra 2 [0, 1) "out of range"/' "outside its range"
case_ unknown-law  's/law bilinear(alpha)   # eq. (7)/law trilinear(alpha)/' "unknown law 'trilinear'"
case_ no-equation  '/^equation theta_0/d'                           "has no equation"
case_ bad-dim      's/^dof u_b     eliminate \[L\]/dof u_b eliminate [Q]/' "bad dimension"
case_ bad-check    's/^check soft-short   chi=5/check soft-short   chi=-5/' "outside its range"
case_ name         's/^model paper /model papers /'                  "file name"
case_ massless     's/scale delta_y\/p /scale delta_y\/p massless /'   "massless DOFs theta_0, theta carry inertia"
case_ sigma-elim   's/^include sigma.inc$/include sigma.inc\nsigma bad = re(H(u_b, u_b))/' "u_b is eliminated"
case_ sigma-dof    's/^include sigma.inc$/include sigma.inc\nsigma bad = u_1*Omega/' "uses DOF u_1"
case_ sigma-bare-H 's/^include sigma.inc$/include sigma.inc\nsigma bad = H(u_1, u_1)/' "only inside re(...) or im(...)"

echo "$n bad model files"
exit $fail
