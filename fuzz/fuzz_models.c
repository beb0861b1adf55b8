/*
 * fuzz_models: libFuzzer harness for the declared models (derive/models/),
 * driven by each model's own input table: any input values (in or out of
 * range, NaN, inf, extremes) through validation and constants, then the
 * model functions, the elastic guess and Newton.  Validation must reject
 * exactly the values outside the table's ranges; success must come with
 * finite results that meet ftol or the rounding level.
 */
#include "fuzz_checks.h"
#include "fuzz_common.h"
#include "ssi_declared.h"

/* In range by the table itself (the independent restatement of
 * ssi_dm_validate's rule). */
static int in_range(const ssi_dmodel *m, const double *in)
{
    int i;

    for (i = 0; i < m->n_in; i++) {
        const ssi_input_spec *s = &m->inputs[i];
        double lo = s->lo_ref >= 0 ? in[s->lo_ref] : s->lo;
        double hi = s->hi_ref >= 0 ? in[s->hi_ref] : s->hi;
        double v = in[i];
        if (!isfinite(v))
            return 0;
        if (s->lo_closed ? !(v >= lo) : !(v > lo))
            return 0;
        if (s->hi_closed ? !(v <= hi) : !(v < hi))
            return 0;
    }
    return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r = {data, size};
    const ssi_dmodel *m;
    double in[SSI_DM_NIN_MAX];
    ssi_real p[SSI_DM_NP_MAX], z[SSI_NZ_MAX], F[SSI_NZ_MAX], J[SSI_NZ_MAX * SSI_NZ_MAX];
    ssi_real out[SSI_DM_NOUT_MAX], omega;
    unsigned mask;
    int k, rc, bad = -2, iters = 0;

    if (ssi_dmodel_count < 1)
        return 0;
    m = ssi_dmodels[fz_byte(&r) % (unsigned)ssi_dmodel_count];
    CHECK(m->n_in <= SSI_DM_NIN_MAX && m->base.np <= SSI_DM_NP_MAX, "model sizes within maxima");
    ssi_dm_defaults(m, in);
    CHECK(in_range(m, in), "defaults inside their ranges");
    mask = fz_byte(&r) | (fz_byte(&r) << 8) | (fz_byte(&r) << 16);
    for (k = 0; k < m->n_in; k++)
        if (mask & (1u << k))
            in[k] = fz_double(&r, in[k]);
    rc = ssi_dm_validate(m, in, &bad);
    CHECK((rc == SSI_SUCCESS) == in_range(m, in), "validation matches the input table");
    if (rc != SSI_SUCCESS) {
        CHECK(bad >= 0 && bad < m->n_in, "a rejected input is named");
        return 0;
    }
    rc = ssi_dm_constants(m, in, p, &bad);
    if (rc != SSI_SUCCESS) {
        CHECK(bad == -1, "in-range inputs rejected only for non-finite constants");
        return 0;
    }
    CHECK(all_finite(m->base.np, p), "accepted constants are finite");
    omega = (ssi_real)fz_double(&r, 1.0);
    if (!(omega > 0) || !isfinite(omega) || m->base.nz > SSI_NZ_MAX)
        return 0;
    /* The model functions on any finite z. */
    for (k = 0; k < m->base.nz; k++)
        z[k] = (ssi_real)fz_double(&r, 0.5);
    if (all_finite(m->base.nz, z)) {
        m->base.residual(omega, z, p, F, J, 0);
        ssi_dm_outputs(m, z, p, out);
    }
    rc = ssi_dm_elastic_guess(m, p, omega, z);
    if (rc != SSI_SUCCESS)
        return 0;
    CHECK(all_finite(m->base.nz, z), "elastic guess success with non-finite z");
    rc = ssi_newton_solve(&m->base, p, omega, z, (ssi_real)1e-10, 30, &iters);
    if (rc == SSI_SUCCESS) {
        m->base.residual(omega, z, p, F, J, 0);
        CHECK(all_finite(m->base.nz, F), "newton success with non-finite F");
        CHECK(meets_ftol(&m->base, omega, z, p, (ssi_real)1e-10), "newton success above ftol");
        ssi_dm_outputs(m, z, p, out);
        CHECK(all_finite(m->nout, out), "outputs of a solution are finite");
    }
    return 0;
}
