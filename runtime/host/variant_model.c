/*
 * ssi host: the declared model behind a built-in variant (variant_model.h).
 */
#include "variant_model.h"

int ssi_variant_declared(const ssi_cli_model *mo, const ssi_dmodel **dm, double *din,
                         ssi_real *p)
{
    const ssi_dmodel *m = ssi_dm_find(mo->model->name);
    int id, k, bad;

    if (m == NULL)
        return -1;
    ssi_dm_defaults(m, din);
    for (id = 0; id < SSI_IN_COUNT; ++id) {
        k = ssi_dm_input_index(m, ssi_opt_input_name(id));
        if (k >= 0)
            din[k] = ssi_opt_input_value(&mo->in, id);
    }
    if (ssi_dm_constants(m, din, p, &bad) != SSI_SUCCESS)
        return -1;
    *dm = m;
    return 0;
}
