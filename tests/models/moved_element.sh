#!/usr/bin/env bash
# moved_element.sh SSI_DERIVE CC SRC LIBSSI_CORE [CFLAGS]: a model file whose
# elements stand elsewhere than +-p (and unsymmetrically) goes through
# ssi-derive into a solver and the generic test suite with no other edit,
# and its element amplitudes follow the new positions.
set -euo pipefail
derive=$1
cc=$2
src=$3
core=$4
extra=${5:-}   # the build's own C flags (sanitizers), so libssi_core links
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/models" "$work/gen"
cp "$src"/derive/models/*.inc "$work/models/"
cp "$src/derive/models/paper.model" "$work/models/"
sed -e 's/^model paper .*/model moved "paper with its elements at +0.5 p and -1.5 p"/' \
    -e 's/deformation u_1 + p\*theta /deformation u_1 + 0.5*p*theta /' \
    -e 's/deformation u_1 - p\*theta /deformation u_1 - 1.5*p*theta /' \
    "$src/derive/models/paper.model" > "$work/models/moved.model"
grep -q "0.5\*p\*theta" "$work/models/moved.model" && grep -q "1.5\*p\*theta" "$work/models/moved.model"
"$derive" --out "$work/gen" --model "$work/models/moved.model" --model "$work/models/paper.model" >/dev/null
flags="-std=c99 -O1 -Wall -Wextra -Werror $extra -I$work/gen -I$src/runtime/core -I$src/generated"
# The generic suite, compiled against this registry.
$cc $flags -o "$work/test_models" "$src/tests/test_models.c" "$work"/gen/*.c \
    "$src/runtime/core/declared.c" "$core" $(pkg-config --cflags --libs gsl) -lm
"$work/test_models"
# The element amplitudes at the same z: moved follows its file, paper does not move.
cat > "$work/amp.c" <<'C'
#include <math.h>
#include <stdio.h>
#include "ssi_declared.h"
int main(void)
{
    const ssi_dmodel *mv = ssi_dm_find("moved"), *pa = ssi_dm_find("paper");
    double in[SSI_DM_NIN_MAX];
    ssi_real p[SSI_DM_NP_MAX], q[SSI_DM_NP_MAX], z[4] = {0.7, -0.3, 0.4, 0.9}, a[SSI_DM_NOUT_MAX], b[SSI_DM_NOUT_MAX];
    int i, fail = 0;
    double want[2];
    ssi_dm_defaults(mv, in);
    in[ssi_dm_input_index(mv, "ebar")] = 0.35;          /* away from the defaults */
    in[ssi_dm_input_index(mv, "omega-theta")] = 1.3;
    if (ssi_dm_constants(mv, in, p, 0) || ssi_dm_constants(pa, in, q, 0))
        return 1;
    ssi_dm_outputs(mv, z, p, a);
    ssi_dm_outputs(pa, z, q, b);
    /* delta/delta_y = Gamma_x + c Gamma_theta, Gamma_theta = theta p/delta_y */
    want[0] = hypot(z[0] + 0.5 * z[2], z[1] + 0.5 * z[3]);
    want[1] = hypot(z[0] - 1.5 * z[2], z[1] - 1.5 * z[3]);
    for (i = 0; i < 2; i++) {
        printf("A%d moved %.15g (expected %.15g), paper %.15g\n", i + 3, a[4 + i], want[i], b[4 + i]);
        if (!(fabs(a[4 + i] - want[i]) <= 1e-14 * want[i]) || !(fabs(a[4 + i] - b[4 + i]) > 1e-3))
            fail = 1;
    }
    return fail;
}
C
$cc $flags -o "$work/amp" "$work/amp.c" "$work"/gen/*.c "$src/runtime/core/declared.c" "$core" -lm
"$work/amp"
