/*
 * ssi core: pseudo-arclength continuation in Omega of any residual
 * F(z, Omega) = 0 of n unknowns, given by a callback with its Jacobian J and
 * dF/dOmega: tangent predictor, corrector on the hyperplane normal to the
 * tangent (Keller), adaptive steps, fold (turning point) location and END
 * points at the range's ends.  The KB equations of an ssi_model
 * (ssi_continuation.h) and the harmonic equations of a declared model
 * (ssi_hb.h) both continue through this one core.
 *
 * Freestanding: caller-owned workspace of ssi_pac_buf_len(n) reals, no
 * allocation, bounded loops, status codes.  A bound ssi_pac holds pointers
 * into its buffer: do not copy it.
 */
#ifndef SSI_PAC_H
#define SSI_PAC_H

#include "ssi_core.h"

#ifdef __cplusplus
extern "C" {
#endif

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

/* F[n], J[n x n] row-major and dF[n] = dF/dOmega at (z, omega); J and dF
 * may be NULL.  Returns an ssi_status. */
typedef int (*ssi_pac_fn)(void *ctx, ssi_real omega, const ssi_real *z,
                          ssi_real *F, ssi_real *J, ssi_real *dF);
/* Stability of the solution (z, omega) with Jacobian J: 1 stable, 0
 * unstable, -1 undetermined. */
typedef int (*ssi_pac_stab_fn)(void *ctx, ssi_real omega, const ssi_real *z,
                               const ssi_real *J);

/* One point of the curve; z (n) and t (n + 1) are views into storage the
 * point's owner provides. */
typedef struct ssi_pac_pt {
    ssi_real omega;
    ssi_real *z;
    ssi_real *t;             /* unit tangent (dz/ds, dOmega/ds); t[n] is
                                dOmega/ds, oriented along the traversal    */
    ssi_real s;              /* arclength from the start (sum of the
                                accepted steps)                            */
    ssi_real fnorm;          /* max|F| at the point                         */
    int stable;              /* from the stability callback, else -1        */
    int kind;                /* enum ssi_cont_kind                          */
    int iters;               /* corrector iterations of the accepted try    */
    int branch;              /* folds passed before this point (a fold
                                point carries the number of the branch it
                                ends)                                      */
} ssi_pac_pt;

/* Reals of an ssi_pac buffer for n unknowns (a compile-time bound for
 * static buffers): scratch for the bordered (n+1) systems, J, and seven
 * point slots. */
#define SSI_PAC_BUF_LEN(n)                                                    \
    ((n) * (n) + ((n) + 1) * ((n) + 1) + 7 * ((n) + 1) + 3 * (n) +          \
     7 * (2 * (n) + 1))

/* The same as a function (0 for n < 1). */
long ssi_pac_buf_len(int n);

/* Continuation state; all fields are read-only for callers. */
typedef struct ssi_pac {
    ssi_pac_fn fn;
    ssi_pac_stab_fn stab;    /* nullable                                    */
    void *ctx;
    ssi_cont_opts o;
    int n;
    ssi_pac_pt last;         /* where the next step starts                  */
    ssi_pac_pt out;          /* the point the last step emitted             */
    int omega_dir;           /* sign of dOmega/ds on the current branch      */
    ssi_real ds;             /* next step                                    */
    int npoints;             /* points emitted so far                        */
    int nfolds;              /* folds located so far                         */
    int nretries;            /* rejected attempts over the whole run         */
    int done;                /* an END point was emitted                     */
    /* scratch views into the buffer */
    ssi_real *F, *J, *dF, *a, *b, *d, *up, *u, *ua, *nv, *rd, *zp;
    ssi_pac_pt pb, pf, lo, hi, trial;
} ssi_pac;

/* Bind the residual of n unknowns, its stability test (nullable), the
 * options (ftol > 0 and max_iter >= 1 here, the rest by ssi_pac_init) and
 * the buffer of buf_len reals. */
int ssi_pac_bind(ssi_pac *c, int n, ssi_pac_fn fn, ssi_pac_stab_fn stab,
                 void *ctx, const ssi_cont_opts *o, ssi_real *buf,
                 long buf_len);

/*
 * Correct (omega0, z0) at fixed omega0, compute its tangent oriented so
 * that dOmega/ds has the sign of direction (+1 up, -1 down), into c->last
 * and c->out (kind START).  omega0 must lie in [omega_min, omega_max].
 */
int ssi_pac_init(ssi_pac *c, ssi_real omega0, const ssi_real *z0,
                 int direction);

/*
 * Advance by one emitted point (into c->out): predictor along the tangent,
 * corrector on the hyperplane orthogonal to it, step halving on failure
 * (SSI_ESTEP when the step falls below ds_min or max_retries is used up),
 * fold location when dOmega/ds changes sign against the current branch
 * (the located fold is emitted and the next step starts from it), and an
 * END point, solved at the boundary itself, once the curve leaves
 * [omega_min, omega_max].  Returns SSI_SUCCESS or an error.
 */
int ssi_pac_step(ssi_pac *c);

/* SSI_CONTINUE while more points are to come, SSI_SUCCESS after the END
 * point, SSI_EMAXITER when max_points have been emitted without it. */
int ssi_pac_test(const ssi_pac *c);

/*
 * The curve point at arclength offset s from a, along a's tangent: the
 * corrector from a + s t(a) on the hyperplane t(a).(u - a - s t(a)) = 0,
 * with tangent (oriented like a's) and stability, into out (its own
 * storage, not one of c's slots).  Changes only c's scratch.
 */
int ssi_pac_point_at(const ssi_pac *c, const ssi_pac_pt *a, ssi_real s,
                     ssi_pac_pt *out);

/* Solve at fixed omega from z (not one of c's scratch arrays), then fill
 * out (tangent oriented by direction, stability).  Changes only c's
 * scratch. */
int ssi_pac_point_fixed(const ssi_pac *c, ssi_real omega, const ssi_real *z,
                        int direction, ssi_pac_pt *out);

/* dst = src (values; dst keeps its storage). */
void ssi_pac_pt_copy(int n, ssi_pac_pt *dst, const ssi_pac_pt *src);

#ifdef __cplusplus
}
#endif
#endif
