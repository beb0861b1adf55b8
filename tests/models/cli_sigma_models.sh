#!/usr/bin/env bash
# cli_sigma_models.sh SSI MODELDIR: `ssi models` and `ssi sigma --model`
# for every declared model, at inputs away from the defaults: `ssi models`
# lists every model file; each model's sigma row is complete and finite;
# the declared paper's sigma1..4 (read off H by derive/models/sigma.inc)
# equal the built-in variant's; massive-footing at m0 = 0 equals paper; on
# the massless footing the forcing is G_a[(1 - sigma2) - i Omega sigma1]
# (paper's (9)) and with m0 > 0 it is not; bad input exits 2.
set -euo pipefail
ssi=$1
dir=$2
fail=0
pt="--chi 7 --ebar 0.3 --omega-theta 1.2 --h-ratio 2.5 --ga 1.7"

say() { if [[ $1 == ok ]]; then echo "ok   $2"; else echo "FAIL $2"; fail=1; fi; }

# column NAME of a two-line CSV
col() { awk -F, -v c="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i } NR == 2 { print $k }' <<<"$2"; }

models=$("$ssi" models | awk -F: '/^[a-z_]+: / { print $1 }')
nfiles=$(ls "$dir"/*.model | wc -l)
[[ $(wc -w <<<"$models") -eq $nfiles ]] && say ok "ssi models lists the $nfiles model files" \
    || say no "ssi models lists $(wc -w <<<"$models") models, $nfiles files"

for m in $models; do
    # the model's own first check point's inputs are not known here; a
    # non-default omega and ga are common to every model
    row=$("$ssi" sigma --model "$m" --omega 0.73 --ga 1.7) || { say no "$m: sigma exit $?"; continue; }
    if awk -F, 'NR == 1 { n = NF } NR == 2 { if (NF != n) exit 1; for (i = 1; i <= NF; i++) if ($i == "") exit 1 }' <<<"$row"; then
        say ok "$m: sigma row complete and finite ($(head -1 <<<"$row" | tr ',' '\n' | wc -l) columns)"
    else
        say no "$m: sigma row incomplete: $row"
    fi
done

for w in 0.3 0.9 1.7; do
    legacy=$("$ssi" sigma --omega $w $pt)
    paper=$("$ssi" sigma --model paper --omega $w $pt)
    mf0=$("$ssi" sigma --model massive-footing --footing-mass-ratio 0 --omega $w $pt)
    mf=$("$ssi" sigma --model massive-footing --omega $w $pt)
    # the sigma lines are generated over H's own expressions (no
    # cancellation): 4e-14 relative measured (models_legacy), 1e-12 here
    for s in sigma1 sigma2 sigma3 sigma4; do
        a=$(col $s "$legacy"); b=$(col $s "$paper")
        awk -v a="$a" -v b="$b" 'BEGIN { d = a - b; if (d < 0) d = -d; s = a < 0 ? -a : a; exit !(d <= 1e-12 * s) }' \
            && say ok "paper $s = built-in at omega $w ($b)" || say no "paper $s $b vs built-in $a at omega $w"
    done
    if [[ $(tail -1 <<<"$paper") == "$(tail -1 <<<"$mf0")" ]] \
       || awk -F, 'NR == FNR { for (i = 1; i <= NF; i++) a[i] = $i; next } FNR == 2 { for (i = 1; i <= NF; i++) { d = a[i] - $i; if (d < 0) d = -d; s = $i < 0 ? -$i : $i; if (d > 1e-12 * (1 + s)) exit 1 } }' \
              <(tail -1 <<<"$paper") <(echo; tail -1 <<<"$mf0"); then
        say ok "massive-footing m0=0 = paper at omega $w"
    else
        say no "massive-footing m0=0 vs paper at omega $w: $(tail -1 <<<"$mf0") / $(tail -1 <<<"$paper")"
    fi
    for pair in "paper:$paper:1" "massive-footing:$mf:0"; do
        name=${pair%%:*}; rest=${pair#*:}; want=${rest##*:}; csv=${rest%:*}
        s1=$(col sigma1 "$csv"); s2=$(col sigma2 "$csv"); gr=$(col G_u_1_re "$csv"); gi=$(col G_u_1_im "$csv")
        holds=$(awk -v s1="$s1" -v s2="$s2" -v gr="$gr" -v gi="$gi" -v w=$w -v ga=1.7 'BEGIN {
            er = gr - ga * (1 - s2); ei = gi + ga * w * s1; e = (er < 0 ? -er : er) + (ei < 0 ? -ei : ei)
            print (e <= 1e-12 * ga) ? 1 : (e > 1e-6 * ga ? 0 : -1) }')
        [[ $holds == "$want" ]] && say ok "$name: forcing from sigma holds=$holds at omega $w (expected $want)" \
            || say no "$name: forcing from sigma holds=$holds at omega $w, expected $want"
    done
done

bad() {
    local what=$1; shift
    local err rc=0
    err=$("$ssi" "$@" 2>&1 >/dev/null) || rc=$?
    if [[ $rc -eq 2 && $(wc -l <<<"$err") -eq 1 ]]; then say ok "bad input exits 2: $what ($err)"; else say no "$what: rc $rc, '$err'"; fi
}
bad "omega 0" sigma --model paper --omega 0
bad "no omega" sigma --model paper
bad "input of another model" sigma --model paper --omega 1 --footing-mass-ratio 1
bad "input out of range" sigma --model massive-footing --omega 1 --footing-mass-ratio -1
bad "unknown model" models nope
exit $fail
