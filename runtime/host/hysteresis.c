/*
 * ssi host: return mapping of the bilinear kinematic-hardening element of
 * eq. (6) (Figure 3) and the exact work of an increment; see hysteresis.h.
 */
#include "hysteresis.h"

#include <math.h>

void ssi_hyst_init(ssi_hyst *h, double alpha)
{
    h->alpha = alpha;
    h->xp = 0.0;
}

double ssi_hyst_force(const ssi_hyst *h, double d, double *kt, double *xp_new)
{
    double g = d - h->xp, xp = h->xp, k = 1.0;

    /* Elastic predictor, then projection on the yield surface |g| = 1. */
    if (g > 1.0) {
        xp = d - 1.0;
        g = 1.0;
        k = h->alpha;
    } else if (g < -1.0) {
        xp = d + 1.0;
        g = -1.0;
        k = h->alpha;
    }
    if (kt != 0)
        *kt = k;
    if (xp_new != 0)
        *xp_new = xp;
    return h->alpha * d + (1.0 - h->alpha) * g;
}

/* Integral of (alpha x + (1 - alpha)(x - xp)) dx from x0 to x1 (elastic). */
static double work_elastic(double alpha, double xp, double x0, double x1)
{
    (void)alpha;
    return 0.5 * (x1 * x1 - x0 * x0) - (1.0 - alpha) * xp * (x1 - x0);
}

/* Integral of (alpha x + (1 - alpha) s) dx from x0 to x1 (plastic, g = s). */
static double work_plastic(double alpha, double s, double x0, double x1)
{
    return 0.5 * alpha * (x1 * x1 - x0 * x0) + (1.0 - alpha) * s * (x1 - x0);
}

double ssi_hyst_commit(ssi_hyst *h, double d_old, double d, double *work)
{
    double xp_new, f, w, dy;

    f = ssi_hyst_force(h, d, 0, &xp_new);
    if (work != 0) {
        if (xp_new == h->xp) {
            w = work_elastic(h->alpha, h->xp, d_old, d);
        } else {
            /* Yield where g = d - xp reaches +-1 in the direction of travel;
             * d_old may already be on the yield surface (dy == d_old). */
            double s = d > d_old ? 1.0 : -1.0;
            dy = h->xp + s;
            if ((d - d_old) * (dy - d_old) < 0.0)
                dy = d_old; /* started beyond: only possible from rounding */
            w = work_elastic(h->alpha, h->xp, d_old, dy) +
                work_plastic(h->alpha, s, dy, d);
        }
        *work = w;
    }
    h->xp = xp_new;
    return f;
}

double ssi_hyst_loop_area(double alpha, double a)
{
    return a > 1.0 ? 4.0 * (1.0 - alpha) * (a - 1.0) : 0.0;
}
