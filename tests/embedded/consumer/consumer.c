/*
 * consumer: an out-of-tree program built against the installed ssi
 * package (find_package(ssi) or pkg-config ssi).  Solves the paper model
 * at three Omega and checks each solution against the model's residual.
 */
#include <math.h>
#include <stdio.h>

#include "ssi_core.h"

int main(void)
{
    static const double omegas[3] = { 0.3, 1.0, 2.0 };
    ssi_inputs in;
    ssi_real p[SSI_NP], z[4], F[4], r[6];
    int k, i, rc;

    ssi_inputs_default(&in);
    rc = ssi_constants(&ssi_model_paper, &in, p);
    if (rc != SSI_SUCCESS) {
        printf("ssi_constants: %s\n", ssi_strerror(rc));
        return 1;
    }
    for (k = 0; k < 3; k++) {
        double fmax = 0.0;

        rc = ssi_linear_guess(&ssi_model_paper, p, omegas[k], z);
        if (rc == SSI_SUCCESS)
            rc = ssi_newton_solve(&ssi_model_paper, p, omegas[k], z, 1e-12,
                                  50, NULL);
        if (rc != SSI_SUCCESS) {
            printf("Omega=%g: %s\n", omegas[k], ssi_strerror(rc));
            return 1;
        }
        /* Converged means max|F| <= 1e-12: check it independently. */
        ssi_model_paper.residual(omegas[k], z, p, F, NULL, NULL);
        for (i = 0; i < 4; i++)
            if (!(fabs(F[i]) <= fmax))
                fmax = fabs(F[i]);
        if (!(fmax <= 1e-12)) {
            printf("Omega=%g: residual %g above 1e-12\n", omegas[k], fmax);
            return 1;
        }
        ssi_response(&ssi_model_paper, p, z, r);
        printf("Omega=%.2f A1=%.12g A2=%.12g A3=%.12g A4=%.12g\n", omegas[k],
               r[0], r[2], r[4], r[5]);
    }
    return 0;
}
