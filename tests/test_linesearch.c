/*
 * test_linesearch: the sufficient-decrease rule of the Newton line search
 * (runtime/core/newton.c: backtrack on |F|^2 until it falls by the Armijo
 * fraction 1e-4 of the step length) on one-unknown models whose Newton step
 * has a known effect.  F(z) = sign(z) |z|^a has the Newton step
 * dz = -z/a, which lands on z (1 - 1/a) and multiplies |F|^2 by
 * r = |1 - 1/a|^(2a):
 *   a = 0.52: r = 0.920, a real but modest decrease.  The full step must
 *             be taken: it meets 1 - 1e-4 (a rule demanding 1 - 0.1 would
 *             halve it and make no faster progress).
 *   a = 0.4:  r = 1.38, an increase.  The step must be halved once
 *             (z (1 - 1.25): r = 0.25^0.8 = 0.33, accepted).
 * The step taken is s.dz after one ssi_newton_iterate; it must be the
 * full or half Newton step to rounding (1e-12 relative).
 */
#include <math.h>
#include <stdio.h>

#include "ssi_core.h"

static double power_a;

static void power_residual(ssi_real omega, const ssi_real *z,
                           const ssi_real *p, ssi_real *F, ssi_real *J,
                           ssi_real *dF)
{
    const double x = z[0], ax = fabs(x);

    (void)omega;
    (void)p;
    F[0] = (x < 0.0 ? -1.0 : 1.0) * pow(ax, power_a);
    if (J != NULL)
        J[0] = power_a * pow(ax, power_a - 1.0);
    if (dF != NULL)
        dF[0] = 0.0;
}

static const char *const z_names[] = {"z"};

static const ssi_model power_model = {
    "power", "test model: F = sign(z) |z|^a", 1, 0, 0, z_names, NULL,
    NULL, power_residual, NULL, 0, NULL, NULL, NULL, NULL, NULL, 0, NULL, NULL};

static int failures;

/* One iteration from z0 = 2 with exponent a; the step taken must be
 * lambda times the Newton step -z0/a. */
static void step(double a, double lambda)
{
    const double z0v = 2.0, want = -lambda * z0v / a;
    ssi_real z0[1] = {z0v}, p[1] = {0.0};
    ssi_newton s;
    int rc;

    power_a = a;
    rc = ssi_newton_init(&s, &power_model, p, 1.0, z0);
    if (rc == SSI_SUCCESS)
        rc = ssi_newton_iterate(&s);
    printf("a = %.2f: |F|^2 ratio of the full step %.3f; step %.15g, "
           "expected %.15g (lambda %g)\n",
           a, pow(fabs(1.0 - 1.0 / a), 2.0 * a), (double)s.dz[0], want,
           lambda);
    if (rc != SSI_SUCCESS || !(fabs(s.dz[0] - want) <= 1e-12 * fabs(want))) {
        printf("FAIL: a = %.2f: %s, step %.15g instead of %.15g\n", a,
               ssi_strerror(rc), (double)s.dz[0], want);
        failures++;
    }
}

int main(void)
{
    step(0.52, 1.0);
    step(0.4, 0.5);
    printf("test_linesearch: %s (%d failed)\n", failures ? "FAIL" : "PASS",
           failures);
    return failures ? 1 : 0;
}
