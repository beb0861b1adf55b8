/*
 * ssi host: the exact rate-independent bilinear element of eq. (6) / Figure 3
 * (unit yield displacement, initial slope 1, post-yield slope alpha) as an
 * elastic-plastic element with kinematic hardening, by return mapping.
 */
#ifndef SSI_HYSTERESIS_H
#define SSI_HYSTERESIS_H

/*
 * f(d) = alpha d + (1 - alpha) g,  g = d - xp,  |g| <= 1:
 * an elastic-perfectly-plastic element (unit yield force and displacement)
 * in parallel with a linear spring of slope alpha.  The state is the
 * plastic offset xp of the perfectly plastic part; the back stress of the
 * equivalent kinematic-hardening description is alpha (xp +/- 1).  alpha = 1
 * is linear, alpha = 0 elasto-plastic.  No smoothing anywhere.
 */
typedef struct ssi_hyst {
    double alpha;   /* post-yield slope, 0 <= alpha <= 1                 */
    double xp;      /* committed plastic offset (0 for a virgin element) */
} ssi_hyst;

/* Virgin element (xp = 0). */
void ssi_hyst_init(ssi_hyst *h, double alpha);

/*
 * Force at displacement d reached from the committed state by a monotone
 * increment (return mapping: elastic predictor g = d - xp, projected on
 * |g| <= 1).  Does not change h.  kt (nullable) gets the tangent slope,
 * 1 elastic or alpha plastic; xp_new (nullable) the offset that committing
 * d would store.  Exact for any d when the path from the committed
 * displacement to d is monotone.
 */
double ssi_hyst_force(const ssi_hyst *h, double d, double *kt, double *xp_new);

/*
 * Commit a monotone increment to d and return the force there.  work
 * (nullable) gets the exact work integral of f dd over the increment from
 * d_old to d (f is piecewise linear along it; the yield point inside the
 * increment, if any, is located exactly), so summing it over a closed
 * displacement cycle gives the dissipated energy, the loop area.
 */
double ssi_hyst_commit(ssi_hyst *h, double d_old, double d, double *work);

/* Closed-form loop area of a symmetric cycle of amplitude a (unit yield):
 * 4 (1 - alpha) (a - 1) for a > 1, else 0 (the parallelogram of the
 * perfectly plastic part, Figure 3). */
double ssi_hyst_loop_area(double alpha, double a);

#endif
