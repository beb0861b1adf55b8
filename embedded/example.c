/*
 * ssi embedded: the minimal firmware of docs/embedded.md.  Solves the paper
 * model's steady state on a frequency grid with the core alone (no heap, no
 * stdio) and reports the peak ductility demand of both elements.
 */
#include "semihost.h"
#include "report.h"      /* ssi_emb_put_* number formatting only */
#include "ssi_core.h"

#define NPTS 200

static void say(const char *key, double v)
{
    char buf[64];

    (void)ssi_emb_put_str(ssi_emb_put_dec(ssi_emb_put_str(buf, key), v),
                          "\n");
    ssi_semihost_puts(buf);
}

int main(void)
{
    const ssi_model *m = &ssi_model_paper;   /* links this variant only */
    ssi_inputs in;
    ssi_real p[SSI_NP], z[4], r[6];
    ssi_real mu1 = SSI_C(0.0), mu2 = SSI_C(0.0), w1 = SSI_C(0.0),
             w2 = SSI_C(0.0);
    int k, rc;

    ssi_inputs_default(&in);          /* Table 1 defaults ...           */
    in.chi = 20.0;                    /* ... on softer soil             */
    rc = ssi_constants(m, &in, p);    /* validates, then p[SSI_NP]      */
    if (rc != SSI_SUCCESS) {
        ssi_semihost_puts(ssi_strerror(rc));
        return 1;
    }
    rc = ssi_linear_guess(m, p, SSI_C(0.05), z);
    for (k = 0; k < NPTS && rc == SSI_SUCCESS; k++) {
        ssi_real w = SSI_C(0.05) + SSI_C(2.95) * (ssi_real)k /
                                       (ssi_real)(NPTS - 1);

        /* Warm start from the previous point; z is in/out. */
        rc = ssi_newton_solve(m, p, w, z, SSI_C(2e-6), 50, 0);
        if (rc != SSI_SUCCESS)
            break;
        ssi_response(m, p, z, r);           /* A1 Phi1 A2 Phi2 A3 A4          */
        if (r[4] > mu1) {
            mu1 = r[4];
            w1 = w;
        }
        if (r[5] > mu2) {
            mu2 = r[5];
            w2 = w;
        }
    }
    if (rc != SSI_SUCCESS) {
        ssi_semihost_puts("solve failed: ");
        ssi_semihost_puts(ssi_strerror(rc));
        ssi_semihost_puts("\n");
        return 1;
    }
    say("mu1 (element 1 ductility) = ", (double)mu1);
    say("  at Omega = ", (double)w1);
    say("mu2 (element 2 ductility) = ", (double)mu2);
    say("  at Omega = ", (double)w2);
    return 0;
}
