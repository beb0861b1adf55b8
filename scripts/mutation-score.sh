#!/usr/bin/env bash
# mutation-score.sh: applies the 24 one-token mutations listed below to
# runtime/core, generated/, the model files and one host output, one at a
# time, and
# checks that the test suite kills each one (some test fails, or the build
# does).  Prints one line per mutation and the score; exits 1 when a
# mutation survives (every one is expected to be killed:
# docs/verification.md, "Mutation score").
#
#   mutation-score.sh [WORKDIR]   full run, for the score in the docs: a
#                                 copy of the tracked tree, its own build,
#                                 and the whole fast ctest suite per
#                                 mutation (~40 s each on 2 cores).
#   mutation-score.sh --ci BUILD  CI's hardening stage: mutates this
#                                 checkout in place (every file is restored
#                                 on exit, also on SIGINT/SIGTERM), reuses
#                                 its configured build tree BUILD, rebuilds
#                                 only the targets of the tests listed for
#                                 the mutation and runs those with
#                                 --stop-on-failure; only if they all pass
#                                 does it fall back to a full build and the
#                                 whole fast suite.  The touched targets are
#                                 rebuilt from the restored sources at the
#                                 end, so BUILD matches the checkout again.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
jobs=${SSI_JOBS:-$(nproc)}
mode=full
if [[ ${1:-} == --ci ]]; then
    mode=ci
    [[ -n ${2:-} && -f $2/CMakeCache.txt ]] || {
        echo "usage: $0 --ci BUILD (a configured and built tree of this checkout)" >&2
        exit 2
    }
    build=$(cd "$2" && pwd)
    home=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt")
    [[ $home == "$src" ]] || {
        echo "mutation-score: $build was configured for $home, not $src" >&2
        exit 2
    }
    copy=$src
    work=$(mktemp -d)
else
    work=${1:-$(mktemp -d)}
    copy=$work/src
    build=$work/build
    rm -rf "$copy"
    mkdir -p "$copy"
    (cd "$src" && git ls-files -z | xargs -0 cp --parents -t "$copy")
    cmake -S "$copy" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
    cmake --build "$build" -j"$jobs" >/dev/null
fi

# The fast suite: everything but the cross and analysis labels and the
# slowest output tests (none of which reads runtime/core numerics).
fast_suite() {
    ctest --test-dir "$build" -j"$jobs" -LE 'cross|analysis' \
        -E '^(figures_output|output_interrupt|output_nodes|audit_mutated|fuzz_regress_audit)$' \
        --timeout 300
}

# file | sed expression | what it breaks | tests that kill it (ctest names,
# CI mode runs these first) | the build targets those tests need
mutations=(
  "generated/ssi_dm_paper.c|s/SSI_C(0.29999999999999999)\*SSI_SQRT(k_Iphi\*k_Kphi)/SSI_C(0.59999999999999998)*SSI_SQRT(k_Iphi*k_Kphi)/|RHW rocking damping constant (from rhw.inc)|foundation_pinned|test_foundation"
  "generated/ssi_dm_paper.c|s/\/(SSI_C(1.0) + SSI_C(2.0)\*k_Btheta)/\/(SSI_C(1.0) + SSI_C(3.0)*k_Btheta)/|RHW torsional damping (from rhw.inc)|foundation_pinned|test_foundation"
  "generated/ssi_dm_paper.c|s/k_eta = -SSI_C(2.0)\*in_ebar/k_eta = -SSI_C(3.0)*in_ebar/|eta from ebar, eq. (27) (from building.inc)|core|test_core"
  "runtime/core/newton.c|s/dz\[i\] = -s->F\[i\];/dz[i] = s->F[i];/|sign of the Newton step|linesearch core|test_linesearch test_core"
  "runtime/core/newton.c|s/#define SSI_ARMIJO SSI_C(1e-4)/#define SSI_ARMIJO SSI_C(1e-1)/|Armijo constant of the line search|linesearch|test_linesearch"
  "runtime/core/declared.c|s/out\[k\] = SSI_SQRT(Q\[o->index\]);/out[k] = SSI_SQRT(Q[0]);/|element index of a ductility output|models_legacy|test_models_legacy"
  "runtime/core/declared.c|s/(lc ? !(v >= lo) : !(v > lo))/(lc ? !(v > lo) : !(v > lo))/|closed lower end of an input range|models|test_models"
  "runtime/core/response.c|s/out\[2\] = ssi_hypot(z\[2\], z\[3\]);/out[2] = ssi_hypot(z[2], z[1]);/|A2 of the response|polar|test_polar"
  "generated/ssi_dm_paper.c|s/^    sigma\[0\] = s1 - er10/    sigma[0] = s1 + er10/|a sign in the declared paper's H|generated_up_to_date|ssi-generate"
  "generated/ssi_gen_df.c|s/t4 = SSI_C(1.0)\/(SSI_C(2.0)\*SSI_PI/t4 = SSI_C(1.0)\/(SSI_C(2.5)*SSI_PI/|a constant of the describing function|generated_up_to_date|ssi-generate"
  "derive/models/rhw.inc|s/0.288\/sqrt(Bv)/0.289\/sqrt(Bv)/|RHW horizontal damping in a model file|generated_up_to_date|ssi-generate"
  "derive/models/paper.model|s/deformation u_1 + p\*theta /deformation u_1 + 0.9*p*theta /|an element position in a model file|generated_up_to_date|ssi-generate"
  "runtime/core/hb_bilinear.c|s/            xp = ws->rev_d\[nxt\] - s;/            xp = ws->rev_d[nxt] + s;/|the play operator's offset after a yield (harmonic balance)|hb_bilinear|test_hb_bilinear"
  "runtime/core/hb_bilinear.c|s/#define HB_ODD_INDEX(i) ((((i) + 1) \/ 2) % 2 == 1)/#define HB_ODD_INDEX(i) ((((i) + 1) \/ 2) % 2 == 0)/|the odd block of an element's Jacobian at a symmetric state (harmonic balance)|hb_bilinear_jac|test_hb_bilinear_jac"
  "runtime/core/hb_lu.c|s/                    t -= m2 \* v2;/                    t -= m2 * v1;/|the blocked LU's trailing update, second row (harmonic balance)|hb_models|test_hb"
  "runtime/core/hb.c|s/J\[(a \* na) \* n + b \* na\] += s->gmu \* v\[a\] \* v\[b\];/J[(a * na) * n + b * na] += s->gmu * v[a] * v[a];/|the gauge term of the pinned Jacobian (harmonic balance)|hb_models|test_hb"
  "runtime/core/hb.c|s/dRdw\[r\] = (ssi_real)k \* dv;/dRdw[r] = dv;/|the factor k of dR/dOmega at harmonic k (harmonic balance)|hb_models|test_hb"
  "runtime/core/hb_bilinear.c|s/        F\[0\] -= (SSI_C(1.0) - alpha) \* kp->seg_val\[0\];/        F[0] += (SSI_C(1.0) - alpha) * kp->seg_val[0];/|an elastic element's offset in the force raised from kept pieces (harmonic balance)|hb_bilinear|test_hb_bilinear"
  "runtime/core/hb_tail.c|s/            ssi_hb_axpy(s, s->Xt, SSI_C(1.0), s->dx, s->Xt);/            ssi_hb_axpy(s, s->Xt, SSI_C(0.0), s->dx, s->Xt);/|the slaved tail's correction of the solved harmonics (harmonic balance)|hb_models|test_hb"
  "runtime/core/hb_tail.c|s/    st = ssi_hb_solve(t, omega, Y, ftol, max_iter);/    st = ssi_hb_solve(t, omega, Y, ftol, max_iter \/ 64);/|the order-K Newton solve where the slaved tail's rounds do not settle (harmonic balance)|hb_models|test_hb"
  "runtime/core/ssi_hb.h|s/#define SSI_HB_TAIL_DROP SSI_C(0.01)/#define SSI_HB_TAIL_DROP SSI_C(0.05)/|the slaved tail's stopping drop (harmonic balance)|hb_models|test_hb"
  "runtime/host/hb_point.c|s/        r->mean\[e\] = c\[0\];/        r->mean[e] = c[1];/|an element's mean read from its first harmonic (ssi solve --harmonics)|hb_cli|ssi"
  "runtime/core/hb.c|s/                kp->c\[i\] = ce\[i\];/                kp->c[i] = SSI_C(0.0);/|the lifted pieces' coefficients at the fine order (harmonic balance's coarse start)|hb_lift|test_hb_lift"
  "runtime/host/hb_point.c|s/    return ssi_hb_state_truncated(s, X);/    return !ssi_hb_state_truncated(s, X);/|the rule of --auto-tail (ssi solve, spectrum, peak, study, verify)|hb_auto_tail_cli|ssi"
)

current=
restore() {
    if [[ -n $current ]]; then
        cp "$work/orig" "$copy/$current"
        current=
    fi
}
trap 'restore; [[ $mode == ci ]] && rm -rf "$work"' EXIT
trap 'restore; exit 130' INT
trap 'restore; exit 143' TERM

failed_tests() {
    grep -E '^\s+[0-9]+ - ' "$1" | head -3 | awk '{print $3}' | tr '\n' ' '
}

killed=0
total=0
survivors=()
touched=()
start=$SECONDS
for m in "${mutations[@]}"; do
    IFS='|' read -r file expr what tests targets <<<"$m"
    t0=$SECONDS
    cp "$copy/$file" "$work/orig"
    current=$file
    sed -i -e "$expr" "$copy/$file"
    if cmp -s "$copy/$file" "$work/orig"; then
        echo "NOT APPLIED  $file: $what"
        exit 1
    fi
    total=$((total + 1))
    verdict=survived
    if [[ $mode == ci ]]; then
        # shellcheck disable=SC2206
        tg=($targets)
        touched+=("${tg[@]}")
        regex="^($(tr ' ' '|' <<<"$tests"))\$"
        if ! cmake --build "$build" -j"$jobs" --target "${tg[@]}" >"$work/build.log" 2>&1; then
            verdict="killed (build)"
        elif ! ctest --test-dir "$build" -j"$jobs" -R "$regex" --stop-on-failure \
                --timeout 300 >"$work/ctest.log" 2>&1; then
            verdict="killed by $(failed_tests "$work/ctest.log")"
        else
            # The listed tests no longer kill it: try the whole suite.
            echo "  (listed tests '$tests' pass: full build and suite)"
            touched+=(all)
            if ! cmake --build "$build" -j"$jobs" >"$work/build.log" 2>&1; then
                verdict="killed (build)"
            elif ! fast_suite >"$work/ctest.log" 2>&1; then
                verdict="killed by $(failed_tests "$work/ctest.log")(not by the listed tests: update the table)"
            fi
        fi
    else
        if ! cmake --build "$build" -j"$jobs" >/dev/null 2>&1; then
            verdict="killed (build)"
        elif ! fast_suite >"$work/ctest.log" 2>&1; then
            verdict="killed by $(failed_tests "$work/ctest.log")"
        fi
    fi
    if [[ $verdict != survived ]]; then
        killed=$((killed + 1))
    else
        survivors+=("$file: $what")
    fi
    printf '%-8s %3ds  %s: %s  [%s]\n' "${verdict%% *}" $((SECONDS - t0)) \
        "$file" "$what" "$verdict"
    restore
done
# Leave the build matching the restored sources.
if [[ $mode == ci ]]; then
    if [[ " ${touched[*]} " == *" all "* ]]; then
        cmake --build "$build" -j"$jobs" >/dev/null
    else
        mapfile -t uniq < <(printf '%s\n' "${touched[@]}" | sort -u)
        cmake --build "$build" -j"$jobs" --target "${uniq[@]}" >/dev/null
    fi
    rm -rf "$work"
else
    cmake --build "$build" -j"$jobs" >/dev/null
fi
echo "mutation score: $killed of $total killed ($((SECONDS - start)) s, $mode mode)"
if (( ${#survivors[@]} > 0 )); then
    printf 'FAIL: survived (every mutation is expected to be killed): %s\n' "${survivors[@]}"
    exit 1
fi
