/*
 * ssi host: `ssi sigma --model NAME --omega W` for any declared model
 * (issue 10): the per-frequency coefficients of its reduced equations at W.
 * Columns: omega, the model file's sigma lines (sigma1..sigma4 for the
 * single-storey buildings, eqs. (9)-(10), read off H), then the forcing
 * G_i of each structure DOF and the reduced dynamic stiffness H_ij, each
 * as (re, im).  The forcing gets its own columns because it follows from
 * sigma only on a massless footing (the paper's (9)).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "declared_cli.h"
#include "options.h"
#include "output.h"

enum { SG_OMEGA = SSI_DM_OPT_EXTRA };

typedef struct sg_args {
    int have_omega;
    double omega;
} sg_args;

static int sg_handle(int code, const char *arg, void *ctx)
{
    sg_args *a = (sg_args *)ctx;

    if (code != SG_OMEGA)
        return SSI_EXIT_USAGE;
    if (ssi_opt_number("omega", arg, 0.0, 0, INFINITY, 0, &a->omega) != 0)
        return SSI_EXIT_USAGE;
    a->have_omega = 1;
    return 0;
}

static void sg_usage(const ssi_dmodel *m, FILE *fp)
{
    int k;

    fprintf(fp, "Usage: ssi sigma --model %s --omega W [model options]\n"
                "The coefficients of the reduced equations of %s (%s) at W:\n"
                "omega", m->base.name, m->base.name, m->base.description);
    for (k = 0; k < m->nsigmas; ++k)
        fprintf(fp, ",%s", m->sigma_names[k]);
    fputs(",G_<dof>_re,G_<dof>_im (forcing), H_<dof>_<dof>_re,..._im (reduced\n"
          "dynamic stiffness), one row.\n", fp);
    for (k = 0; k < m->nsigmas; ++k)
        fprintf(fp, "  %-10s %s\n", m->sigma_names[k], m->sigma_docs[k]);
    fputs("\nOptions:\n"
          "  --omega W                   frequency ratio Omega, in (0, inf); required\n"
          "Exit status: 0 ok, 1 output error, 2 bad input, 3 a value is not finite.\n\n", fp);
}

/* ",x" through the CSV writer; 0 when x is not finite (the field is empty). */
static int put_value(double x)
{
    fputc(',', stdout);
    ssi_csv_num(stdout, x);
    return isfinite(x) != 0;
}

int ssi_dm_cmd_sigma(const char *name, int argc, char **argv)
{
    static const struct option opts[] = {{"omega", required_argument, NULL, SG_OMEGA},
                                         {NULL, 0, NULL, 0}};
    const ssi_dmodel *m = ssi_dm_cli_find(name);
    sg_args a = {0, 0.0};
    ssi_dm_extra x = {opts, sg_handle, &a, sg_usage};
    double in[SSI_DM_NIN_MAX];
    ssi_real p[SSI_DM_NP_MAX], c[SSI_DM_NSIGMA_MAX], s[SSI_DM_NSIGMA_MAX];
    int rc, bad = 0, i, j, ok = 1, ns;

    if (m == NULL)
        return SSI_EXIT_USAGE;
    rc = ssi_dm_cli_parse(m, "sigma", argc, argv, &x, in);
    if (rc >= 0)
        return rc;
    if (!a.have_omega) {
        ssi_opt_error("sigma: --omega W is required (Omega in (0, inf))");
        return SSI_EXIT_USAGE;
    }
    if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS) {
        ssi_opt_error("sigma: the inputs of model %s give a non-finite model constant "
                      "(an extreme combination of in-range inputs)", m->base.name);
        return SSI_EXIT_USAGE;
    }
    ns = m->ns;
    m->base.sigma((ssi_real)a.omega, p, c, NULL);
    if (m->nsigmas > 0)
        m->sigmas((ssi_real)a.omega, p, s);
    fputs("omega", stdout);
    for (i = 0; i < m->nsigmas; ++i)
        printf(",%s", m->sigma_names[i]);
    for (i = 0; i < ns; ++i)
        printf(",G_%s_re,G_%s_im", m->dof_names[m->structure[i]],
               m->dof_names[m->structure[i]]);
    for (i = 0; i < ns; ++i)
        for (j = 0; j < ns; ++j)
            printf(",H_%s_%s_re,H_%s_%s_im", m->dof_names[m->structure[i]],
                   m->dof_names[m->structure[j]], m->dof_names[m->structure[i]],
                   m->dof_names[m->structure[j]]);
    putchar('\n');
    ssi_csv_num(stdout, a.omega);
    for (i = 0; i < m->nsigmas; ++i)
        ok &= put_value((double)s[i]);
    for (i = 0; i < ns; ++i) {
        ok &= put_value((double)c[SSI_DM_G(m, i)]);
        ok &= put_value((double)c[SSI_DM_G(m, i) + 1]);
    }
    for (i = 0; i < ns; ++i)
        for (j = 0; j < ns; ++j) {
            ok &= put_value((double)c[SSI_DM_H(m, i, j)]);
            ok &= put_value((double)c[SSI_DM_H(m, i, j) + 1]);
        }
    putchar('\n');
    if (!ok) {
        ssi_opt_error("sigma: a coefficient of model %s is not finite at omega=%.10g",
                      m->base.name, a.omega);
        return SSI_EXIT_NOCONV;
    }
    return SSI_EXIT_OK;
}
