/*
 * ssi core: the model-generic runtime of declared models.  Nothing here
 * knows a model: every quantity comes from the generated ssi_dmodel.
 */
#include "ssi_declared.h"

/* Equal names, with '-' and '_' read alike. */
static int ssi_dm_same(const char *a, const char *b)
{
    int i;

    for (i = 0; i < 256; i++) {
        char x = a[i] == '-' ? '_' : a[i], y = b[i] == '-' ? '_' : b[i];

        if (x != y)
            return 0;
        if (x == '\0')
            return 1;
    }
    return 0;
}

const ssi_dmodel *ssi_dm_find(const char *name)
{
    int k;

    if (name == 0)
        return 0;
    for (k = 0; k < ssi_dmodel_count; k++)
        if (ssi_dm_same(ssi_dmodels[k]->base.name, name))
            return ssi_dmodels[k];
    return 0;
}

int ssi_dm_input_index(const ssi_dmodel *m, const char *name)
{
    int i;

    if (m == 0 || name == 0)
        return -1;
    for (i = 0; i < m->n_in; i++)
        if (ssi_dm_same(m->inputs[i].name, name))
            return i;
    return -1;
}

void ssi_dm_defaults(const ssi_dmodel *m, double *in)
{
    int i;

    for (i = 0; i < m->n_in; i++)
        in[i] = m->inputs[i].def;
}

void ssi_dm_range(const ssi_dmodel *m, const double *in, int i, double *lo,
                  int *lo_closed, double *hi, int *hi_closed)
{
    const ssi_input_spec *s = &m->inputs[i];

    if (lo != 0)
        *lo = s->lo_ref >= 0 ? in[s->lo_ref] : s->lo;
    if (hi != 0)
        *hi = s->hi_ref >= 0 ? in[s->hi_ref] : s->hi;
    if (lo_closed != 0)
        *lo_closed = s->lo_closed;
    if (hi_closed != 0)
        *hi_closed = s->hi_closed;
}

int ssi_dm_validate(const ssi_dmodel *m, const double *in, int *bad)
{
    int i;

    for (i = 0; i < m->n_in; i++) {
        double lo, hi, v = in[i];
        int lc, hc;

        ssi_dm_range(m, in, i, &lo, &lc, &hi, &hc);
        /* negated comparisons so that NaN fails */
        if (!isfinite(v) || (lc ? !(v >= lo) : !(v > lo)) ||
            (hc ? !(v <= hi) : !(v < hi))) {
            if (bad != 0)
                *bad = i;
            return SSI_EBADPARAM;
        }
    }
    return SSI_SUCCESS;
}

int ssi_dm_constants(const ssi_dmodel *m, const double *in, ssi_real *p,
                     int *bad)
{
    int i, rc = ssi_dm_validate(m, in, bad);

    if (rc != SSI_SUCCESS)
        return rc;
    m->constants(in, p);
    for (i = 0; i < m->base.np; i++)
        if (!isfinite(p[i])) {
            if (bad != 0)
                *bad = -1;
            return SSI_EBADPARAM;
        }
    return SSI_SUCCESS;
}

void ssi_dm_outputs(const ssi_dmodel *m, const ssi_real *z, const ssi_real *p,
                    ssi_real *out)
{
    ssi_real w[2 * SSI_DM_NFORMS_MAX], Q[SSI_DM_NE_MAX];
    int k;

    m->forms(z, p, w);
    m->base.kinematics(z, p, 0, Q, 0);
    for (k = 0; k < m->nout; k++) {
        const ssi_output_spec *o = &m->outputs[k];

        if (o->kind == SSI_OUT_DUCTILITY) {
            out[k] = SSI_SQRT(Q[o->index]);
        } else {
            const int j = 2 * o->index;
            ssi_real re = w[j], im = w[j + 1];
            out[k] = o->kind == SSI_OUT_AMP ? SSI_SQRT(re * re + im * im)
                                            : SSI_ATAN2(im, re);
        }
    }
}

int ssi_dm_elastic_guess(const ssi_dmodel *m, const ssi_real *p,
                         ssi_real omega, ssi_real *z)
{
    return ssi_elastic_guess(&m->base, p, omega, z);
}
