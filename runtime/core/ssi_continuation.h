/*
 * ssi core: pseudo-arclength continuation in Omega of any ssi_model's
 * steady-state (KB) residual F(z, Omega) = 0 through the core of ssi_pac.h,
 * with slow-flow stability (Routh-Hurwitz) per point.  Caller-owned state,
 * no allocation.
 */
#ifndef SSI_CONTINUATION_H
#define SSI_CONTINUATION_H

#include "ssi_core.h"
#include "ssi_pac.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Unknowns of the augmented system: u = (z[0..nz-1], Omega). */
#define SSI_CONT_NU (SSI_NZ_MAX + 1)

/* One point of the solution curve. */
typedef struct ssi_cont_point {
    ssi_real omega;
    ssi_real z[SSI_NZ_MAX];
    ssi_real t[SSI_CONT_NU]; /* unit tangent (dz/ds, dOmega/ds); t[nz] is
                                dOmega/ds, oriented along the traversal    */
    ssi_real s;              /* arclength from the start (approximate: sum
                                of the accepted steps)                     */
    ssi_real fnorm;          /* max|F| at the point                         */
    int stable;              /* 1 stable, 0 unstable, -1 undetermined       */
    int kind;                /* enum ssi_cont_kind                          */
    int iters;               /* corrector iterations of the accepted try    */
    int branch;              /* folds passed before this point (a fold
                                point carries the number of the branch it
                                ends)                                      */
} ssi_cont_point;

/* Continuation state; all fields are read-only for callers.  pac holds
 * the core's state (pac.o, pac.n, pac.npoints, pac.nfolds, pac.nretries,
 * pac.omega_dir, pac.ds, pac.done) and points into buf: do not copy a
 * bound ssi_cont. */
typedef struct ssi_cont_kb {
    const ssi_model *m;
    const ssi_real *p;
} ssi_cont_kb;

typedef struct ssi_cont {
    ssi_cont_kb kb;          /* the model and its constants                 */
    ssi_pac pac;
    ssi_real buf[SSI_PAC_BUF_LEN(SSI_NZ_MAX)];
} ssi_cont;

/*
 * Correct (omega0, z0) at fixed omega0 with Newton, compute its tangent
 * oriented so that dOmega/ds has the sign of direction (+1 up, -1 down) and
 * write it to *first (kind START).  omega0 must lie in [omega_min,
 * omega_max].  Returns SSI_SUCCESS or the failure.
 */
int ssi_cont_init(ssi_cont *c, const ssi_model *m, const ssi_real *p,
                  const ssi_cont_opts *o, ssi_real omega0, const ssi_real *z0,
                  int direction, ssi_cont_point *first);

/*
 * Advance by one emitted point: predictor along the tangent, corrector on
 * the hyperplane orthogonal to it, step halving on failure (SSI_ESTEP when
 * the step falls below ds_min or max_retries is used up), fold location
 * when dOmega/ds changes sign against the current branch (the located
 * fold is emitted and the next step starts from it), and an END point,
 * solved at the boundary itself, once the curve leaves [omega_min,
 * omega_max].
 * Returns SSI_SUCCESS with *out written, or an error (state unchanged).
 */
int ssi_cont_step(ssi_cont *c, ssi_cont_point *out);

/* SSI_CONTINUE while more points are to come, SSI_SUCCESS after the END
 * point, SSI_EMAXITER when max_points have been emitted without it. */
int ssi_cont_test(const ssi_cont *c);

/* Per-point callback: return 0 to go on, nonzero to stop the run. */
typedef int (*ssi_cont_callback)(const ssi_cont_point *pt, void *user);

/*
 * Thin loop: emits c->pac.last (the START point) and then steps until the test
 * says stop.  Each point goes to buf[*count] while *count < cap (buf
 * nullable) and to cb (nullable).  Returns SSI_SUCCESS when the END was
 * reached, SSI_EMAXITER at max_points, SSI_CONTINUE if cb stopped the run,
 * else the step's error.  count nullable.
 */
int ssi_cont_run(ssi_cont *c, ssi_cont_point *buf, int cap, int *count,
                 ssi_cont_callback cb, void *user);

/*
 * The curve point at arclength offset s from a, along a's tangent: the
 * corrector from a + s t(a) on the hyperplane t(a).(u - a - s t(a)) = 0,
 * with tangent (oriented like a's) and stability.  For locating zeros of a
 * function of the curve between two emitted points (folds, peaks).
 * Does not change c.  Returns SSI_SUCCESS or the corrector's failure.
 */
int ssi_cont_point_at(const ssi_cont *c, const ssi_cont_point *a, ssi_real s,
                      ssi_cont_point *out);

/*
 * Solve at fixed omega starting from z (in/out) with the model's residual,
 * then fill *out (tangent oriented by direction, stability).  Used for END
 * points and grid polishing.
 */
int ssi_cont_point_fixed(const ssi_model *m, const ssi_real *p,
                         const ssi_cont_opts *o, ssi_real omega,
                         const ssi_real *z, int direction,
                         ssi_cont_point *out);

/* ---- slow-flow stability ------------------------------------------------ */
/*
 * Characteristic polynomial det(lambda I - A) = lambda^n + c[0] lambda^(n-1)
 * + ... + c[n-1] of an n x n row-major A (n <= SSI_NZ_MAX) by the
 * Faddeev-LeVerrier recursion.  Returns SSI_SUCCESS or SSI_EBADPARAM.
 */
int ssi_charpoly(int n, const ssi_real *A, ssi_real *c);

/*
 * Routh-Hurwitz: 1 if every root of lambda^n + c[0] lambda^(n-1) + ... +
 * c[n-1] has negative real part (all Hurwitz leading minors > 0), else 0.
 */
int ssi_hurwitz_stable(int n, const ssi_real *c);

/*
 * Stability of the steady state from the slow flow X' = i E/(2 Omega) per
 * complex pair E = F[2k] + i F[2k+1]: S = (1/(2 Omega)) R J with
 * R = blockdiag([[0,-1],[1,0]], ...).  J is the nz x nz residual Jacobian
 * (nz even).  Returns 1 stable, 0 unstable, -1 undetermined (odd nz, bad
 * input, non-finite).
 */
int ssi_slow_flow_stable(int nz, ssi_real omega, const ssi_real *J);

/*
 * The matrix S of the slow flow that ssi_slow_flow_stable tests, into
 * S[nz*nz] (row-major), for diagnostics and the tests' comparison of its
 * eigenvalues with an independent linearisation.  Returns SSI_SUCCESS, or
 * SSI_EBADPARAM for the inputs ssi_slow_flow_stable calls undetermined.
 */
int ssi_slow_flow_matrix(int nz, ssi_real omega, const ssi_real *J,
                         ssi_real *S);

#ifdef __cplusplus
}
#endif
#endif
