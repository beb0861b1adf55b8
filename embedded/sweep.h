/*
 * ssi embedded: a response-spectrum sweep over Omega built only on the
 * freestanding core (warm-started Newton with interval halving), shared by
 * the Cortex-M firmware and the host reference program so both run one code.
 */
#ifndef SSI_EMB_SWEEP_H
#define SSI_EMB_SWEEP_H

#include "ssi_core.h"

/* One point of the spectrum. */
typedef struct ssi_emb_point {
    int index;              /* 0 .. npts-1                                  */
    ssi_real omega;         /* Omega = w/w_x                                */
    ssi_real resp[6];       /* A1, Phi1, A2, Phi2, A3, A4 (ssi_response)   */
    int status;             /* SSI_SUCCESS or the failing solve's status    */
    int iters;              /* Newton iterations, summed over sub-steps     */
} ssi_emb_point;

/* Called once per point, in order; ctx is passed through. */
typedef void (*ssi_emb_point_fn)(const ssi_emb_point *pt, void *ctx);

/* Sweep settings; see ssi_emb_sweep_default. */
typedef struct ssi_emb_sweep {
    ssi_real omega_min, omega_max;  /* closed interval, omega_min > 0       */
    int npts;                       /* evenly spaced points, >= 2           */
    ssi_real ftol;                  /* Newton: max |F_i| <= ftol            */
    int max_iter;                   /* Newton iterations per solve          */
    int max_halvings;               /* sub-step refinements after a failure */
    /* Optional explicit grid of npts increasing values; NULL = evenly
     * spaced in [omega_min, omega_max].  The host reference uses it to
     * solve at exactly the Omega a float target printed. */
    const double *omegas;
} ssi_emb_sweep;

/* Omega in [0.05, 3], 120 points, and the tolerance of the precision in
 * use (see docs/embedded.md, "Tolerances"). */
void ssi_emb_sweep_default(ssi_emb_sweep *sw);

/*
 * Run the sweep for model m with constants p.  The first point starts from
 * ssi_linear_guess; every later one from the previous converged point.  If a
 * solve fails, the interval from the last converged Omega is split into
 * 2, 4, ... 2^max_halvings warm-started sub-steps.  Returns the number of
 * points that did not converge (0 = all converged), or -1 for bad
 * arguments.  No allocation; stack use is bounded (docs/embedded.md).
 */
int ssi_emb_sweep_run(const ssi_model *m, const ssi_real *p,
                      const ssi_emb_sweep *sw, ssi_emb_point_fn fn, void *ctx);

/*
 * Trace the spectrum of (m, p) by the core's pseudo-arclength continuation
 * (ssi_continuation.h) with its default options except max_points, from
 * the linear solution at omega_min upwards.  Each emitted point goes to fn
 * as an ssi_emb_point (status SSI_SUCCESS, resp from ssi_response of the
 * point's z, iters = corrector iterations).  *npoints (nullable) gets the
 * number of points.  Returns the status of ssi_cont_run (SSI_SUCCESS when
 * the curve reached omega_max) or of the start.
 */
/* Point bound of the firmware's continuation run (and of the host's run it
 * is compared with): a few hundred points cover the default spectrum, and
 * the bound caps the output if a run stalls. */
#define SSI_EMB_CONT_MAX_POINTS 2000

int ssi_emb_cont_run(const ssi_model *m, const ssi_real *p, int max_points,
                     ssi_emb_point_fn fn, void *ctx, int *npoints);

#endif
