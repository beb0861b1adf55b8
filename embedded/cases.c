/*
 * ssi embedded: the sweep cases.  They cover the building model on stiff
 * soil (the paper's defaults), on soft soil with strong yielding, a nearly
 * elastic building, and the rotary and rigid-base variants.
 */
#include "cases.h"

/* ISO C99 freestanding: no <string.h> in the core, so compare here. */
static int same(const char *a, const char *b)
{
    while (*a != '\0' && *a == *b) {
        a++;
        b++;
    }
    return *a == *b;
}

struct ssi_emb_case_def {
    const char *label;
    const char *model;
    double chi, h_ratio, alpha, ebar, ga;   /* < 0: keep the default */
};

static const struct ssi_emb_case_def cases[] = {
    { "paper-defaults",  "paper",  -1.0, -1.0, -1.0, -1.0, -1.0 },
    { "paper-soft-soil", "paper",   3.0,  4.0,  0.1,  0.4, -1.0 },
    { "paper-elastic",   "paper",  -1.0,  2.0,  0.9, -1.0,  0.2 },
    { "rotary-defaults", "rotary", -1.0, -1.0, -1.0, -1.0, -1.0 },
    { "rigid-defaults",  "rigid",  -1.0, -1.0, -1.0, -1.0, -1.0 },
};

int ssi_emb_case_count(void)
{
    return (int)(sizeof cases / sizeof cases[0]);
}

const char *ssi_emb_case(int i, const ssi_model **m, ssi_inputs *in)
{
    const struct ssi_emb_case_def *c;
    int k;

    if (i < 0 || i >= ssi_emb_case_count() || m == 0 || in == 0)
        return 0;
    c = &cases[i];
    *m = 0;
    for (k = 0; k < ssi_model_count; k++)
        if (ssi_models[k] != 0 && same(ssi_models[k]->name, c->model))
            *m = ssi_models[k];
    if (*m == 0)
        return 0;
    ssi_inputs_default(in);
    if (c->chi >= 0.0)
        in->chi = c->chi;
    if (c->h_ratio >= 0.0)
        in->h_ratio = c->h_ratio;
    if (c->alpha >= 0.0)
        in->alpha = c->alpha;
    if (c->ebar >= 0.0)
        in->ebar = c->ebar;
    if (c->ga >= 0.0)
        in->ga = c->ga;
    return c->label;
}
