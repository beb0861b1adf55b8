/*
 * ssi core: pseudo-arclength continuation in Omega of any ssi_model's
 * steady-state residual F(z, Omega) = 0, with adaptive steps, fold location
 * and slow-flow stability (Routh-Hurwitz).  Caller-owned state, no allocation.
 */
#ifndef SSI_CONTINUATION_H
#define SSI_CONTINUATION_H

#include "ssi_core.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Unknowns of the augmented system: u = (z[0..nz-1], Omega). */
#define SSI_CONT_NU (SSI_NZ_MAX + 1)

/* What an emitted point is. */
enum ssi_cont_kind {
    SSI_CONT_START = 0,    /* the corrected starting point                   */
    SSI_CONT_REGULAR = 1,  /* an ordinary accepted step                      */
    SSI_CONT_FOLD = 2,     /* a located turning point (d Omega/ds = 0)       */
    SSI_CONT_END = 3       /* the curve reached omega_min or omega_max       */
};

/* Tuning; ssi_cont_opts_default fills values that suit the building and
 * Duffing models in the units M1 = w_x = R = 1. */
typedef struct ssi_cont_opts {
    ssi_real omega_min, omega_max; /* the curve ends where it leaves this  */
    ssi_real ds0;          /* first arclength step                          */
    ssi_real ds_min;       /* a step below this fails with SSI_ESTEP        */
    ssi_real ds_max;       /* largest arclength step, times max(1, max|z|)  */
    ssi_real domega_max;   /* largest |Omega| change per step (0: no limit) */
    ssi_real ftol;         /* max|F| of an accepted point                   */
    int max_iter;          /* corrector iterations per attempt              */
    int max_points;        /* emitted points (start, steps, folds, end)     */
    int max_retries;       /* step halvings allowed within one step         */
    int fast_iter;         /* grow the step if the corrector took <= this   */
    ssi_real cos_grow;     /* ... and the tangent turned less than acos()   */
    ssi_real cos_min;      /* reject a step whose tangent turned more ...   */
    ssi_real ds_corner;    /* ... unless the step is below this: the curve
                              has corners where |delta| crosses 1 (the
                              describing function's S/A has a slope jump
                              there, eq. (25)), which no step size smooths */
    ssi_real grow;         /* step growth factor (> 1)                      */
    ssi_real shrink;       /* step reduction factor (in (0, 1))             */
    ssi_real fold_tol;     /* |d Omega/ds| accepted at a located fold       */
    int max_locate;        /* iterations of the fold / zero locator         */
} ssi_cont_opts;

void ssi_cont_opts_default(ssi_cont_opts *o);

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

/* Continuation state; all fields are read-only for callers. */
typedef struct ssi_cont {
    const ssi_model *m;
    const ssi_real *p;
    ssi_cont_opts o;
    int n;                   /* nz                                           */
    ssi_cont_point last;     /* last emitted point                           */
    int omega_dir;           /* sign of dOmega/ds on the current branch      */
    ssi_real ds;             /* next step                                    */
    int npoints;             /* points emitted so far                        */
    int nfolds;              /* folds located so far                         */
    int nretries;            /* rejected attempts over the whole run         */
    int done;                /* an END point was emitted                     */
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
 * Thin loop: emits c->last (the START point) and then steps until the test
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
