/*
 * fuzz_solver: libFuzzer harness for the solver entry points with random
 * parameter sets (NaN, inf, denormals, extremes): the model residuals,
 * ssi_lu_solve, ssi_linear_guess, ssi_newton_solve and continuation
 * start/steps.  Success must come with finite results that meet ftol.
 */
#include "fuzz_checks.h"
#include "fuzz_common.h"
#include "ssi_continuation.h"
#include "ssi_core.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r = {data, size};
    const ssi_model *m;
    ssi_inputs in;
    ssi_real p[SSI_NP], z[SSI_NZ_MAX], z0[SSI_NZ_MAX], F[SSI_NZ_MAX];
    ssi_real J[SSI_NZ_MAX * SSI_NZ_MAX], dF[SSI_NZ_MAX], resp[6];
    ssi_real a[SSI_NZ_MAX * SSI_NZ_MAX], b[SSI_NZ_MAX];
    ssi_real omega, ftol;
    unsigned mode, mask;
    int k, rc, iters = -1, max_iter, n;

    if (ssi_model_count < 1)
        return 0;
    m = ssi_models[fz_byte(&r) % (unsigned)ssi_model_count];
    n = m->nz;
    CHECK(n >= 1 && n <= SSI_NZ_MAX, "model size");

    /* Parameters: valid constants with some entries replaced (mode even),
     * or every entry from the fuzzer (mode odd). */
    ssi_inputs_default(&in);
    for (k = 0; k < SSI_NP; k++)
        p[k] = (ssi_real)1;
    if (m->nsigma > 0)
        (void)ssi_constants(m, &in, p);
    mode = fz_byte(&r);
    mask = fz_byte(&r) | (fz_byte(&r) << 8);
    for (k = 0; k < SSI_NP && k < m->np; k++)
        if ((mode & 1u) || (mask & (1u << k)))
            p[k] = (ssi_real)fz_double(&r, (double)p[k]);
    omega = (ssi_real)fz_double(&r, 1.0);
    for (k = 0; k < n; k++)
        z0[k] = (ssi_real)fz_double(&r, 1.0);
    ftol = (fz_byte(&r) & 1u) ? (ssi_real)fz_double(&r, 1e-10)
                              : (ssi_real)1e-10;
    max_iter = (int)(fz_byte(&r) % 40u) - 2;

    /* Model functions must tolerate anything (results may be NaN). */
    m->residual(omega, z0, p, F, J, dF);
    m->residual(omega, z0, p, F, NULL, NULL);
    if (m->nz == 4)
        ssi_response(m, p, z0, resp);

    /* LU on the Jacobian at the start point. */
    for (k = 0; k < n * n; k++)
        a[k] = J[k];
    for (k = 0; k < n; k++)
        b[k] = F[k];
    rc = ssi_lu_solve(n, a, b);
    if (rc == SSI_SUCCESS)
        CHECK(all_finite(n, b), "lu_solve success with non-finite x");

    /* Linear guess (building models). */
    if (m->nsigma == 4) {
        rc = ssi_linear_guess(m, p, omega, z);
        if (rc == SSI_SUCCESS)
            CHECK(all_finite(4, z), "linear_guess success non-finite");
    }

    /* Newton from z0. */
    for (k = 0; k < n; k++)
        z[k] = z0[k];
    rc = ssi_newton_solve(m, p, omega, z, ftol, max_iter, &iters);
    CHECK(iters >= 0 && iters <= (max_iter > 0 ? max_iter : 0),
          "iteration count within limit");
    if (rc == SSI_SUCCESS) {
        CHECK(isfinite(omega), "success at non-finite omega");
        CHECK(all_finite(n, z), "newton success with non-finite z");
        m->residual(omega, z, p, F, NULL, NULL);
        CHECK(all_finite(n, F), "newton success with non-finite F");
        CHECK(meets_ftol(m, omega, z, p, ftol), "newton success above ftol");
    }

    /* Continuation: start at omega, a few steps (bounded work). */
    if (fz_byte(&r) & 1u) {
        ssi_cont c;
        ssi_cont_opts o;
        ssi_cont_point pt;

        ssi_cont_opts_default(&o);
        o.max_points = 6;
        o.max_retries = 6;
        if (fz_byte(&r) & 1u)
            o.ds0 = (ssi_real)fz_double(&r, 0.01);
        rc = ssi_cont_init(&c, m, p, &o, omega, z0, (fz_byte(&r) & 1u) ? 1 : -1,
                           &pt);
        for (k = 0; k < 6 && rc == SSI_SUCCESS; k++) {
            CHECK(isfinite(pt.omega) && all_finite(n, pt.z) &&
                      all_finite(n + 1, pt.t) && isfinite(pt.fnorm),
                  "continuation success with non-finite point");
            CHECK(meets_ftol(m, pt.omega, pt.z, p, o.ftol),
                  "continuation point above ftol");
            if (ssi_cont_test(&c) != SSI_CONTINUE)
                break;
            rc = ssi_cont_step(&c, &pt);
        }
    }
    return 0;
}
