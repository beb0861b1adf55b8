/*
 * fuzz_params: libFuzzer harness for the core's parameter validation:
 * ssi_inputs_validate, ssi_input_range and ssi_constants (which takes
 * the constants, the foundation of eq. (28) among them, from the model
 * files) on inputs with NaN, inf, denormals and extremes.  Success
 * must mean in-range inputs and finite outputs.
 */
#include "fuzz_common.h"
#include "ssi_core.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r = {data, size};
    ssi_inputs in, def;
    ssi_real p[SSI_NP];
    double *v[SSI_IN_COUNT];
    double lo, hi;
    int lo_c, hi_c, id, bad = -1, rc, k, mi;
    const ssi_model *m;

    ssi_inputs_default(&def);
    in = def;
    for (id = 0; id < SSI_IN_COUNT; id++)
        v[id] = ssi_inputs_at(&in, id);
    /* A mask byte pair chooses which inputs the fuzzer replaces. */
    k = (int)(fz_byte(&r) | (fz_byte(&r) << 8));
    for (id = 0; id < SSI_IN_COUNT; id++)
        if (k & (1 << id))
            *v[id] = fz_double(&r, *v[id]);

    rc = ssi_inputs_validate(&in, &bad);
    CHECK(rc == SSI_SUCCESS || rc == SSI_EBADPARAM, "validate status");
    if (rc == SSI_SUCCESS) {
        for (id = 0; id < SSI_IN_COUNT; id++) {
            const char *name = ssi_input_range(id, &lo, &lo_c, &hi, &hi_c);
            double x = *v[id];
            CHECK(name != NULL, "range name");
            CHECK(isfinite(x), "valid input is finite");
            CHECK(lo_c ? x >= lo : x > lo, "valid input above lo");
            CHECK(hi_c ? x <= hi : x < hi, "valid input below hi");
        }
        CHECK(in.ebar < in.omega_theta, "valid ebar < omega_theta");
    } else {
        CHECK(bad >= 0 && bad < SSI_IN_COUNT, "bad input id reported");
    }
    id = (int)(int8_t)fz_byte(&r);
    if (ssi_input_range(id, &lo, &lo_c, &hi, &hi_c) != NULL)
        CHECK(id >= 0 && id < SSI_IN_COUNT, "range only for valid ids");

    for (mi = 0; mi < ssi_model_count; mi++) {
        m = ssi_models[mi];
        if (m == NULL || m->nsigma == 0)
            continue;
        rc = ssi_constants(m, &in, p);
        if (rc == SSI_SUCCESS) {
            CHECK(ssi_inputs_validate(&in, NULL) == SSI_SUCCESS,
                  "constants only from valid inputs");
            for (k = 0; k < SSI_NP; k++)
                CHECK(isfinite(p[k]), "constants finite");
        }
    }
    CHECK(ssi_constants(NULL, &in, p) != SSI_SUCCESS, "NULL model refused");

    return 0;
}
