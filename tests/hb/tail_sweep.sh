#!/usr/bin/env bash
# tail_sweep.sh SSI [N]: the slaved tail (`--tail`, docs/hb-tail.md) of
# every declared model at N random inputs (default 20) of the documented
# box (as sweep_random.sh draws them) per order H = 7, 15, on the grid
# Omega = 0.05:2.4:48: each tailed row is compared with the plain order-H
# row and the order-(2H + 1) solve (A1.., mu1.. columns, relative to the
# order-K value).  Every row must be ok and tailed (tail = K: where the
# rounds do not settle, ssi_hb_tail_solve's Newton solve at K); a tailed
# row farther from the order-K solution than the order-H row is counted
# and printed.  Fails on any row not tailed or farther (measured: none of
# 11,520; with the rounds stopped at a drop of 0.05 and no Newton solve,
# 359 not tailed and 5 farther).  Opt-in (ctest -L long): about 30 s.
set -uo pipefail
ssi=${1:?usage: $0 SSI [N]}; n=${2:-20}
draw() { awk -v a="$1" -v b="$2" -v s="$3" 'BEGIN { h = 0; for (i = 1; i <= length(s); i++) h = (h * 31 + index("0123456789abcdefghijklmnopqrstuvwxyz-=", substr(s, i, 1))) % 2147483647
        srand(h); printf "%.4g", a + (b - a) * rand() }'; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
models=$("$ssi" solve --model nonexistent --omega 1 2>&1 | sed 's/.*expected one of: //; s/,//g')
tot=0; worse=0; unset_=0; bad=0
for m in $models; do
  help=$("$ssi" solve --model "$m" --help 2>&1)
  for H in 7 15; do K=$((2*H+1))
    for i in $(seq $n); do key="t$m-$H-$i"; opts=()
      if grep -qE -- '^ *--chi( |$)' <<<"$help"; then opts+=(--chi "$(draw 3 100 "$key-chi")" --h-ratio "$(draw 0.5 5 "$key-h")"); fi
      opts+=(--alpha "$(draw 0 0.4 "$key-a")" --ebar "$(draw 0 0.5 "$key-e")" --omega-theta "$(draw 0.7 1.6 "$key-ot")" --ga "$(draw 0.3 8 "$key-g")" --zeta-x "$(draw 0.005 0.1 "$key-zx")" --zeta-theta "$(draw 0.005 0.1 "$key-zt")")
      g=0.05:2.4:48
      "$ssi" spectrum --model $m --grid $g --harmonics $H "${opts[@]}" >"$tmp/h.csv" 2>/dev/null
      "$ssi" spectrum --model $m --grid $g --harmonics $H --tail "${opts[@]}" >"$tmp/t.csv" 2>/dev/null; rc=$?
      "$ssi" spectrum --model $m --grid $g --harmonics $K "${opts[@]}" >"$tmp/k.csv" 2>/dev/null
      r=$(paste -d'|' "$tmp/h.csv" "$tmp/t.csv" "$tmp/k.csv" | awk -F'|' -v no="$(head -1 "$tmp/h.csv" | awk -F, '{print NF}')" '
        NR == 1 { n = split($1, hh, ","); for (i = 1; i <= n; i++) if (hh[i] == "status") sc = i; na = 0; for (i = 2; i <= n; i++) if (hh[i] ~ /^(A[0-9]|mu[0-9])/) col[++na] = i; next }
        { split($1, a, ","); split($2, b, ","); split($3, c, ",")
          if (a[sc] != "ok" || b[sc] != "ok" || c[sc] != "ok") { bad++; next }
          tail = b[no + 1]; if (tail != "'$K'") { uns++; next }
          eh = 0; et = 0
          for (j = 1; j <= na; j++) { i = col[j]; s = c[i] < 0 ? -c[i] : c[i]; if (s == 0) continue
            d = (a[i] - c[i]) / s; if (d < 0) d = -d; if (d > eh) eh = d
            d = (b[i] - c[i]) / s; if (d < 0) d = -d; if (d > et) et = d }
          tot++; if (et > eh && et > 1e-9) { worse++; printf "WORSE w=%s eh=%.2e et=%.2e\n", a[1], eh, et > "/dev/stderr" } }
        END { printf "%d %d %d %d\n", tot, worse, uns, bad }')
      set -- $r
      tot=$((tot+$1)); worse=$((worse+$2)); unset_=$((unset_+$3)); bad=$((bad+$4))
      [ "$2" -gt 0 ] && echo "  ^ $m H=$H ${opts[*]}"
    done
  done
done
echo "tailed rows $tot, farther from order 2H+1 than order H: $worse, not tailed: $unset_, not ok: $bad"
[ "$bad" -eq 0 ] && [ "$tot" -gt 0 ] && [ "$worse" -eq 0 ] && [ "$unset_" -eq 0 ]
