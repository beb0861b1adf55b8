#!/usr/bin/env bash
# docs_counts.sh SRC: the operation counts quoted in docs/ are the ones in
# the banners of generated/ (so they cannot drift): the built-in variants'
# table in docs/derivation.md and the ssi-bench line in docs/performance.md
# against generated/ssi_gen.h, and the declared models' table in
# docs/derivation.md against each generated/ssi_dm_<model>.c.
set -euo pipefail
src=$1
fail=0
banner=$src/generated/ssi_gen.h
doc=$src/docs/derivation.md
# " *   paper   6711 ->   1893" -> "paper|6711|1893"
while IFS='|' read -r name before after; do
    row="| $name | $before | $after |"
    if ! grep -qF -- "$row" "$doc"; then
        echo "FAIL docs/derivation.md lacks '$row' (banner of generated/ssi_gen.h)"; fail=1
    fi
done < <(sed -n '/Operation counts of the generated bodies/,/\*\//p' "$banner" |
         sed -n 's/^ \*   \(.*[^ ]\) \+\([0-9]\+\) -> \+\([0-9]\+\)$/\1|\2|\3/p')
read -r tb ta < <(sed -n 's/^ \*   total \+\([0-9]\+\) -> \+\([0-9]\+\)$/\1 \2/p' "$banner")
if ! grep -q "operations: $tb without CSE -> $ta with CSE" "$src/docs/performance.md"; then
    echo "FAIL docs/performance.md does not quote $tb -> $ta (generated/ssi_gen.h)"; fail=1
fi
for f in "$src"/generated/ssi_dm_*.c; do
    m=$(basename "$f" .c); m=${m#ssi_dm_}
    get() { sed -n "s/^ \*   $1 \+[0-9]\+ -> \+\([0-9]\+\)$/\1/p" "$f"; }
    row="| $m | $(get constants) | $(get 'coefficients (H, G, C)') | $(get 'residual, J, dF\/dOmega') | $(get kinematics) |"
    if ! grep -qF -- "$row" "$doc"; then
        echo "FAIL docs/derivation.md lacks '$row' ($f)"; fail=1
    fi
done
[[ $fail -eq 0 ]] && echo "ok: the operation counts in docs/ match generated/"
exit $fail
