/*
 * ssi core: multi-harmonic balance (issue 11) of any declared model.  The
 * unknowns are the harmonics 0..H of every structure DOF; the linear part
 * at harmonic k is the model's generated reduced dynamic stiffness H(k
 * Omega), forcing G and element coupling C(k Omega) (ssi_dmodel.h), so the
 * foundation's elimination is reused per harmonic; the element forces are
 * the exact periodic ones of their law (ssi_hb_law.h).  H = 1 is the
 * Kryloff-Bogoliuboff approximation of eqs. (21)-(24).
 *
 * Layout.  Each structure DOF j is a trig polynomial of order H in
 * theta = Omega tau (ssi_hb_law.h): Gamma_j(theta) = X[j nc] +
 * sum_k X[j nc + 2k-1] cos k theta + X[j nc + 2k] sin k theta, nc = 2H + 1,
 * so the complex amplitude of harmonic k is X[.. 2k-1] - i X[.. 2k] and the
 * KB unknowns z = (Re Gamma_1, Im Gamma_1) are (X[2k-1], -X[2k]) at k = 1.
 * With odd set only the odd harmonics are unknowns (half-wave symmetric
 * response); the others stay 0.  The residual and Jacobian are over the
 * active unknowns, in the order of the full layout.
 *
 * Freestanding: caller-owned workspace (ssi_hb_buf_len reals), no heap,
 * bounded loops.
 */
#ifndef SSI_HB_H
#define SSI_HB_H

#include "ssi_core.h"
#include "ssi_dmodel.h"
#include "ssi_hb_law.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ssi_lu_solve_w (ssi_core.h) in two halves (runtime/core/hb_lu.c), so that one factorisation serves several
 * right-hand sides: ssi_lu_factor_w factors a in place (L below the
 * diagonal, U on and above it, the row interchanges in piv[n], 1/U_kk in
 * rdiag[n]); ssi_lu_apply_w then solves for one b in place.  Together they
 * do ssi_lu_solve_w's operations in its order (the same bits) and return
 * its statuses. */
int ssi_lu_factor_w(int n, ssi_real *a, int *piv, ssi_real *rdiag);
int ssi_lu_apply_w(int n, const ssi_real *a, const int *piv, const ssi_real *rdiag, ssi_real *b);

/* Structure DOFs and elements a harmonic-balance solve supports. */
#ifndef SSI_HB_NS_MAX
#define SSI_HB_NS_MAX 4
#endif
#ifndef SSI_HB_NE_MAX
#define SSI_HB_NE_MAX 4
#endif

/* Reals of workspace for a model with ns DOFs, ne elements, nsigma
 * coefficients at order H (a compile-time bound for static buffers). */
#define SSI_HB_BUF_LEN(ns, ne, nsigma, H)                                     \
    (2 * ((H) + 1) * (nsigma) + (ne) * (ns) + 7 * (ns) * SSI_HB_NC(H) +      \
     (ns) * SSI_HB_NC(H) * (ns) * SSI_HB_NC(H) + 2 * (ne) * SSI_HB_NC(H) +   \
     (ne) * SSI_HB_NC(H) * SSI_HB_NC(H) + (ne) + SSI_HB_NC(H) * SSI_HB_NC(H) + \
     SSI_HB_NODD(ns, H) * SSI_HB_NODD(ns, H))
/* Unknowns of the odd harmonics (1, 3, ... <= H) of ns DOFs. */
#define SSI_HB_NODD(ns, H) ((ns) * 2 * (((H) + 1) / 2))

typedef struct ssi_hb {
    const ssi_dmodel *m;
    const ssi_real *p;
    int H, odd;
    int nc;                /* 2H + 1 coefficients per DOF                   */
    int na;                /* active coefficients per DOF                   */
    int n;                 /* active unknowns, ns na                        */
    ssi_real omega;        /* where the coefficients were last evaluated    */
    int have_dsg;          /* they include d/dOmega                         */
    /* views into the caller's buffer */
    ssi_real *sg, *dsg;    /* (H+1) x nsigma, at k Omega                    */
    ssi_real *kappa;       /* ne x ns: delta_e/yield_e = sum_j kappa Gamma_j */
    ssi_real *X, *R, *dx, *Xt;  /* full layout ns nc (R, dx over n)         */
    ssi_real *Rr;          /* n: R without the gauge term, at Xt          */
    ssi_real *bs;          /* n: right-hand side by parity                */
    ssi_real *Jo;          /* the odd-harmonic block of J (parity split)  */
    ssi_real *rdiag;       /* n, LU scratch                                 */
    ssi_real *J;           /* n x n                                         */
    ssi_real *ce, *Fe;     /* ne x nc: element deformation and force        */
    ssi_real *dFe;         /* ne x nc x nc                                  */
    ssi_real *lawp;        /* ne law parameters                             */
    ssi_real *T;           /* nc x nc scratch                               */
    ssi_hb_elem_ws ews;
    ssi_hb_elem_kept kept[SSI_HB_NE_MAX]; /* each element's last call, for its dF */
    ssi_hb_elem_info info[SSI_HB_NE_MAX];
    int ngauge;            /* neutral mean directions pinned (gauge)        */
    ssi_real gv[SSI_HB_NS_MAX * SSI_HB_NS_MAX]; /* their unit vectors (ns each) */
    ssi_real gmu;          /* weight of the gauge rows                      */
    int iters;             /* Newton iterations of the last solve           */
    int iters_coarse;      /* ssi_hb_solve_kb: those at the coarse order    */
    ssi_real *buf;         /* the caller's buffer and its length (reals)    */
    long buf_len;
    int nsplit;            /* of its steps, those solved by parity blocks   */
    int nreuse;            /* of its steps, those on the last factors       */
    int lu_split, lu_ne;   /* the factors in J (and Jo): by parity, even size */
    int lu_ok;             /* J (and Jo) hold the factors of a Newton step  */
    int piv[SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX)]; /* their interchanges */
    ssi_real rnorm;        /* max |R| at the last solve's end               */
    ssi_real tail_ratio;   /* ssi_hb_tail (on its t): the tail's last step
                              against its first, max |dX| each            */
    int tail_newton;       /* ssi_hb_tail_solve (on its t): Y is Newton's   */
} ssi_hb;

/* Reals the buffer of ssi_hb_init needs. */
long ssi_hb_buf_len(const ssi_dmodel *m, int H);

/* Bind the model, its constants p (ssi_dm_constants), the order H
 * (1..SSI_HB_H_MAX), odd-only and the caller's buffer of buf_len reals.
 * SSI_EBADPARAM for H out of range or a short buffer; SSI_EBADMODEL for a
 * model with more DOFs or elements than compiled in, or without laws. */
int ssi_hb_init(ssi_hb *s, const ssi_dmodel *m, const ssi_real *p, int H,
                int odd, ssi_real *buf, long buf_len);

/* Residual R[n] at X (full layout) and omega; J[n x n] = dR/dX over the
 * active unknowns and dRdw[n] = dR/dOmega, each nullable.  Element states
 * land in s->info.  The coefficients are evaluated once per omega.
 * SSI_EBADPARAM for a NULL s, X or R or an omega negative or not finite;
 * SSI_ENONFINITE for a non-finite X, or where X near the end of the range
 * overflows an element's deformation, R, J or dRdw. */
int ssi_hb_residual(ssi_hb *s, ssi_real omega, const ssi_real *X,
                    ssi_real *R, ssi_real *J, ssi_real *dRdw);

/* The equations ssi_hb_solve solves: the residual with the gauge of
 * neutral means (mu (v . Gamma_0) v on the k = 0 rows for each direction v
 * along which the k = 0 columns of J vanish), which pins one member of a
 * family of steady states and leaves every solution of that member exact.
 * With J the directions are read off it (into s->ngauge, s->gv); without,
 * the last ones are used.  The term does not depend on Omega: dRdw is
 * ssi_hb_residual's.  SSI_ENONFINITE where the term overflows (means near
 * the end of the range), else ssi_hb_residual's status. */
int ssi_hb_residual_pinned(ssi_hb *s, ssi_real omega, const ssi_real *X,
                           ssi_real *R, ssi_real *J, ssi_real *dRdw);

/* The active unknowns x[s->n] of X (full layout), and back (inactive
 * coefficients 0). */
void ssi_hb_unknowns(const ssi_hb *s, const ssi_real *X, ssi_real *x);
void ssi_hb_set_unknowns(const ssi_hb *s, const ssi_real *x, ssi_real *X);

/* The harmonic-balance start of a KB solution z[2 ns]: harmonic 1 only. */
void ssi_hb_from_kb(const ssi_hb *s, const ssi_real *z, ssi_real *X);

/* The KB-comparable unknowns z[2 ns] of X: its first harmonics. */
void ssi_hb_first(const ssi_hb *s, const ssi_real *X, ssi_real *z);

/* Damped Newton on the harmonic equations at omega from X (in/out, full
 * layout) until max|R| <= ftol or the step stalls at the rounding level
 * of R (as ssi_newton_test).  s->iters and s->rnorm report the solve and
 * s->info the element states at X.  J is assembled from the elements'
 * kept pieces, its factors are reused while a full step cuts max|R|
 * 100-fold, and at a half-wave-symmetric state of the full set only the
 * odd block is factored (s->nsplit, s->nreuse count those steps;
 * docs/harmonic-balance.md, "The Newton solve"). */
int ssi_hb_solve(ssi_hb *s, ssi_real omega, ssi_real *X, ssi_real ftol,
                 int max_iter);

/* ssi_hb_solve from the KB solution z[2 ns] (ssi_hb_from_kb), for H above
 * SSI_HB_COARSE_H through a coarse start: the same equations at order
 * SSI_HB_COARSE_H solved to max|R| <= SSI_HB_COARSE_TOL, their harmonics
 * the start at H (the rows k <= 7 are then near their solution, the higher
 * ones carry the coarse solution's element harmonics), whose residual
 * comes from the element pieces the coarse solve kept (no event search).
 * Where the coarse solve fails, from KB's harmonics directly.  s is re-bound to the coarse
 * order on its own buffer and back; s->iters counts the steps at H,
 * s->iters_coarse those at the coarse order. */
#define SSI_HB_COARSE_H 7
#define SSI_HB_COARSE_TOL SSI_C(1e-3)
int ssi_hb_solve_kb(ssi_hb *s, ssi_real omega, const ssi_real *z, ssi_real *X,
                    ssi_real ftol, int max_iter);

/* The slaved tail (docs/hb-tail.md, hb_tail.c): from X solved by
 * ssi_hb_solve on s at omega (order H), the state Y of order K = t->H > H
 * whose harmonics H+1..K are slaved to X (one small linear solve per
 * harmonic with the elements' mean tangents) and whose harmonics 0..H take
 * chord steps on the solve's last factors for that tail's feedback through
 * the elements.  Not a solution of the order-K equations but an
 * approximation of theirs, where the order-H solution errs by about the
 * tail's sum; it costs about one element evaluation at K plus the
 * piecewise integrals of another (round 0 reuses the pieces s kept at X).
 * t: bound by ssi_hb_init to s's model, constants and odd at K, on a
 * buffer of its own; SSI_HB_TAIL_K(H) is the K the host uses.  Y
 * (ns (2K + 1) reals) may not alias X.  SSI_EBADPARAM for a t not so
 * bound or a bad omega; else the statuses of ssi_hb_residual and the LU.
 * Where s has no factors (the solve's start met ftol) and the tail is not
 * 0, J is factored at X. */
#define SSI_HB_TAIL_K(H) (2 * (H) + 1 < SSI_HB_H_MAX ? 2 * (H) + 1 : SSI_HB_H_MAX)
/* Rounds of the two steps: at most SSI_HB_TAIL_ROUNDS, until the tail's
 * step is SSI_HB_TAIL_DROP of round 0's or less (round 0 and one more at
 * most tailed points of the documented cases; where a tail harmonic
 * k Omega lies near a natural frequency they may not settle); else, and
 * as soon as a step exceeds round 0's (diverging), SSI_EMAXITER, and Y is
 * not to be used.  t->iters gets the rounds, t->tail_ratio the last
 * drop. */
#define SSI_HB_TAIL_ROUNDS 8
#define SSI_HB_TAIL_DROP SSI_C(0.01)
int ssi_hb_tail(ssi_hb *s, ssi_hb *t, ssi_real omega, const ssi_real *X, ssi_real *Y);

/* The tail as the host takes it: ssi_hb_tail, and where its rounds do not
 * settle (or fail), the order-K equations solved on t by ssi_hb_solve
 * (ftol, max_iter) from X with its tail at 0, so that Y is the order-K
 * solution either way; t->tail_newton says which (1: Newton, t->iters its
 * steps).  SSI_EBADPARAM as ssi_hb_tail; else SSI_SUCCESS or the Newton
 * solve's status. */
int ssi_hb_tail_solve(ssi_hb *s, ssi_hb *t, ssi_real omega, const ssi_real *X, ssi_real *Y,
                      ssi_real ftol, int max_iter);

/* Relative size of the top harmonic: max_j |X_j,top| / max_j |X_j,1|,
 * top = the highest active harmonic (0 for H = 1). */
ssi_real ssi_hb_top_harmonic(const ssi_hb *s, const ssi_real *X);

/* Relative size of element e's top harmonics: the largest |delta_e,k|
 * over the top quarter of the active harmonics, k >= H - H/4, against
 * the element's half range (dmax - dmin)/2 (0 for H = 1 or an element at
 * rest).  A band, not harmonic H alone: near a mode the content is not
 * monotonic in k, and a dip at H would hide the harmonics above it.
 * Reads s->info[e], so call it after ssi_hb_residual at X; 0 for a NULL
 * argument or an e out of range. */
ssi_real ssi_hb_element_top(const ssi_hb *s, const ssi_real *X, int e);

/* Element e's deformation coefficients (nc) at X. */
void ssi_hb_element_coefs(const ssi_hb *s, const ssi_real *X, int e,
                          ssi_real *c);

#ifdef __cplusplus
}
#endif
#endif
