/*
 * ssi core: what the harmonic-balance equations (hb.c) share with their
 * Newton solve (hb_newton.c).  Not part of the public API.
 */
#ifndef SSI_HB_INTERNAL_H
#define SSI_HB_INTERNAL_H

#include "ssi_hb.h"

/* Harmonic of coefficient index mm (0, 1, 1, 2, 2, ...). */
static inline int ssi_hb_k(int mm)
{
    return (mm + 1) / 2;
}

/* Whether coefficient mm is an unknown (every one, or odd harmonics only). */
static inline int ssi_hb_active(const ssi_hb *s, int mm)
{
    return !s->odd || (ssi_hb_k(mm) % 2) == 1;
}

/* ssi_all_finite and ssi_maxabs (ssi_internal.h) over four independent
 * accumulators, for the Jacobian-sized vectors of harmonic balance: one
 * chain of adds or compares is bound by its latency there, and the short
 * loops stay the cheaper ones for the KB solve's few entries (hb_lu.c).
 * Equal results. */
int ssi_all_finite_long(int n, const ssi_real *v);
ssi_real ssi_maxabs_long(int n, const ssi_real *v);

/* Gather the active unknowns of X into a[n]. */
void ssi_hb_gather(const ssi_hb *s, const ssi_real *X, ssi_real *a);
/* X += t dx[n] over the active unknowns, into Y. */
void ssi_hb_axpy(const ssi_hb *s, const ssi_real *X, ssi_real t, const ssi_real *dx,
                 ssi_real *Y);
/* J at the X of the last ssi_hb_residual call, from the elements' kept
 * pieces; sym: the odd block alone, into s->Jo. */
int ssi_hb_jacobian_last(ssi_hb *s, ssi_real *J, int sym);
/* The neutral mean directions (the gauge, hb.c): from the mean columns of
 * M (column a at M[r ld + a cs]), from J, or at a symmetric X from the
 * mean rows alone; ssi_hb_gauge_apply adds the pinning term to R (and J). */
void ssi_hb_gauge_find_cols(ssi_hb *s, const ssi_real *M, int ld, int cs, ssi_real jmax);
void ssi_hb_gauge_find(ssi_hb *s, const ssi_real *J);
void ssi_hb_gauge_means(ssi_hb *s);
void ssi_hb_gauge_apply(const ssi_hb *s, const ssi_real *X, ssi_real *R, ssi_real *J);

/* ssi_hb_residual of t (order K) at Y, whose harmonics above s->H are 0 and
 * the others X solved by s (s's last residual at X): each element's force
 * from the pieces s kept (ssi_hb_bilinear_raise, no event search), or
 * located afresh where none were kept.  t->info[e] then holds yielding and
 * yield_frac only, the slaved tail's first round (hb_tail.c). */
int ssi_hb_residual_raised(ssi_hb *t, const ssi_hb *s, ssi_real omega, const ssi_real *Y,
                           ssi_real *R);
/* ssi_hb_residual of s at X whose harmonics above an element's kept order
 * are 0 and whose others are the kept ones (s re-bound from that order,
 * s->kept[e] and s->info[e] left from its last residual at the same
 * deformation): the force from the kept pieces (ssi_hb_bilinear_raise, no
 * event search), the pieces then kept at s's own order for the Jacobian,
 * and info[e] as it was (its yield fraction refreshed); an element without
 * such pieces is evaluated afresh.  The coarse start's first residual at H
 * (hb_newton.c). */
int ssi_hb_residual_lifted(ssi_hb *s, ssi_real omega, const ssi_real *X, ssi_real *R);
/* Factors of J for ssi_hb_step_on_factors: those of the last Newton solve
 * (s->lu_ok), or else J's at X and omega factored afresh (which
 * overwrites s->R, s->dx and the element states). */
int ssi_hb_factors_at(ssi_hb *s, ssi_real omega, const ssi_real *X);
/* dx = -J^-1 s->R into s->dx on those factors (SSI_EBADPARAM without). */
int ssi_hb_step_on_factors(ssi_hb *s);

#endif
