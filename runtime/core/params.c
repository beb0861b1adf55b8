/*
 * ssi core: Table 1's nondimensional inputs of the built-in variants, their
 * valid ranges, and their hand-over to the variant's model file, which
 * computes the model constants p[SSI_NP] (units M1 = w_x = R = 1).
 */
#include "ssi_core.h"
#include "ssi_models.h" /* SSI_DM_NIN_MAX, SSI_DM_NP_MAX */
#include <stddef.h>

struct ssi_range {
    const char *name;
    size_t offset;       /* of the field in ssi_inputs */
    double def;          /* as in derive/models/building.inc, soil.inc, rotary.model */
    double lo, hi;
    int lo_closed, hi_closed;
};

/* Indexed by enum ssi_input_id.  ebar's true upper bound is omega_theta,
 * which is not a constant: hi = HUGE_VAL (+inf) here, and
 * ssi_inputs_validate adds the ebar < omega_theta check (eq. (27) needs it
 * for eta to be finite and non-negative). */
static const struct ssi_range ssi_ranges[SSI_IN_COUNT] = {
    { "h-ratio", offsetof(ssi_inputs, h_ratio), 4.0,
      0.0, HUGE_VAL, 0, 0 },
    { "chi", offsetof(ssi_inputs, chi), 100.0,
      0.0, HUGE_VAL, 0, 0 },
    { "nu", offsetof(ssi_inputs, nu), 0.33,
      0.0, 0.5,      1, 0 },
    { "density-ratio", offsetof(ssi_inputs, density_ratio), 0.15,
      0.0, HUGE_VAL, 0, 0 },
    { "ebar", offsetof(ssi_inputs, ebar), 0.2,
      0.0, HUGE_VAL, 1, 0 },
    { "omega-theta", offsetof(ssi_inputs, omega_theta), 1.0,
      0.0, HUGE_VAL, 0, 0 },
    { "zeta-x", offsetof(ssi_inputs, zeta_x), 0.05,
      0.0, HUGE_VAL, 1, 0 },
    { "zeta-theta", offsetof(ssi_inputs, zeta_theta), 0.05,
      0.0, HUGE_VAL, 1, 0 },
    { "alpha", offsetof(ssi_inputs, alpha), 0.1,
      0.0, 1.0,      1, 1 },
    { "ga", offsetof(ssi_inputs, ga), 1.0,
      0.0, HUGE_VAL, 0, 0 },
    { "gyration-ratio", offsetof(ssi_inputs, gyration_ratio), 0.70710678118654752440,
      0.0, HUGE_VAL, 0, 0 },
    { "floor-gyration-ratio", offsetof(ssi_inputs, floor_gyration_ratio), 0.5,
      0.0, HUGE_VAL, 1, 0 },
};

void ssi_inputs_default(ssi_inputs *in)
{
    int id;

    for (id = 0; id < SSI_IN_COUNT; id++) {
        double *v = ssi_inputs_at(in, id);

        if (v != 0)
            *v = ssi_ranges[id].def;
    }
}

const char *ssi_input_range(int id, double *lo, int *lo_closed, double *hi,
                            int *hi_closed)
{
    const struct ssi_range *r;

    if (id < 0 || id >= SSI_IN_COUNT)
        return 0;
    r = &ssi_ranges[id];
    if (lo != 0)
        *lo = r->lo;
    if (lo_closed != 0)
        *lo_closed = r->lo_closed;
    if (hi != 0)
        *hi = r->hi;
    if (hi_closed != 0)
        *hi_closed = r->hi_closed;
    return r->name;
}

double *ssi_inputs_at(ssi_inputs *in, int id)
{
    if (in == 0 || id < 0 || id >= SSI_IN_COUNT)
        return 0;
    return (double *)(void *)((char *)in + ssi_ranges[id].offset);
}

static double ssi_input_value(const ssi_inputs *in, int id)
{
    if (id < 0 || id >= SSI_IN_COUNT)
        return HUGE_VAL; /* fails isfinite */
    return *(const double *)(const void *)((const char *)in + ssi_ranges[id].offset);
}

/* Finite and inside the constant range; written so that NaN fails. */
static int ssi_in_range(int id, double v)
{
    const struct ssi_range *r = &ssi_ranges[id];

    if (!isfinite(v))
        return 0;
    if (r->lo_closed ? !(v >= r->lo) : !(v > r->lo))
        return 0;
    if (r->hi_closed ? !(v <= r->hi) : !(v < r->hi))
        return 0;
    return 1;
}

int ssi_inputs_validate(const ssi_inputs *in, int *bad)
{
    int id;

    if (in == 0) {
        if (bad != 0)
            *bad = 0;
        return SSI_EBADPARAM;
    }
    for (id = 0; id < SSI_IN_COUNT; id++) {
        double v = ssi_input_value(in, id);
        int ok = ssi_in_range(id, v);

        /* Only blame ebar against omega_theta when omega_theta is itself
         * valid; otherwise omega_theta is the input to report. */
        if (ok && id == SSI_IN_EBAR &&
            ssi_in_range(SSI_IN_OMEGA_THETA, in->omega_theta) &&
            !(v < in->omega_theta))
            ok = 0;
        if (!ok) {
            if (bad != 0)
                *bad = id;
            return SSI_EBADPARAM;
        }
    }
    return SSI_SUCCESS;
}

/* Equal names; with fold, ASCII case is ignored.  Names are short: the
 * loop stops at SSI_NAME_MAX characters. */
#define SSI_NAME_MAX 64
static int ssi_name_eq(const char *a, const char *b, int fold)
{
    int k;

    for (k = 0; k < SSI_NAME_MAX; k++) {
        char x = a[k], y = b[k];

        if (fold) {
            if (x >= 'A' && x <= 'Z')
                x = (char)(x - 'A' + 'a');
            if (y >= 'A' && y <= 'Z')
                y = (char)(y - 'A' + 'a');
        }
        if (x != y)
            return 0;
        if (x == '\0')
            return 1;
    }
    return 0;
}

/* Index of name in names[n] (exact match first, then ignoring case, so the
 * variants' "Omega_theta" finds the model file's omega_theta), or -1. */
static int ssi_name_find(const char *name, const char *const *names, int n)
{
    int fold, j;

    for (fold = 0; fold < 2; fold++)
        for (j = 0; j < n; j++)
            if (ssi_name_eq(name, names[j], fold))
                return j;
    return -1;
}

/*
 * The constants are not computed here: they come from the model file of
 * the variant (m->source, e.g. derive/models/paper.model, with eq. (27)'s
 * eta, eq. (28)'s foundation and the rocking inertia of eq. (2)).  This
 * maps the Table 1 struct onto that file's inputs by option name and its
 * named constants onto the variant's p[] by name.  A constant of p[] that
 * the model file does not have (I1 in paper, the foundation in rigid) is
 * one the variant does not read (tests/test_models_legacy.c checks); it is 0.
 */
int ssi_constants(const ssi_model *m, const ssi_inputs *in, ssi_real *p)
{
    const ssi_model_source *src;
    const char *names[SSI_IN_COUNT];
    double din[SSI_DM_NIN_MAX];
    ssi_real q[SSI_DM_NP_MAX];
    int rc, i, id;

    rc = ssi_inputs_validate(in, 0);
    if (rc != SSI_SUCCESS)
        return rc;
    if (m == 0 || p == 0 || m->np != SSI_NP || m->param_names == 0)
        return SSI_EBADMODEL;
    src = m->source;
    if (src == 0 || src->constants == 0 || src->inputs == 0 ||
        src->param_names == 0 || src->n_in < 0 || src->n_in > SSI_DM_NIN_MAX ||
        src->np < src->n_in || src->np > SSI_DM_NP_MAX)
        return SSI_EBADMODEL;
    for (id = 0; id < SSI_IN_COUNT; id++)
        names[id] = ssi_ranges[id].name;
    for (i = 0; i < src->n_in; i++) {
        id = ssi_name_find(src->inputs[i].name, names, SSI_IN_COUNT);
        if (id < 0)
            return SSI_EBADMODEL;
        din[i] = ssi_input_value(in, id);
    }
    src->constants(din, q);
    for (i = 0; i < SSI_NP; i++) {
        int j = ssi_name_find(m->param_names[i], src->param_names, src->np);

        p[i] = j >= 0 ? q[j] : SSI_C(0.0);
        if (!isfinite(p[i]))
            return SSI_EBADPARAM;
    }
    return SSI_SUCCESS;
}
