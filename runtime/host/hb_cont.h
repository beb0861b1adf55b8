/*
 * ssi host: continuation over Omega of the harmonic-balance equations of a
 * declared model (issue 11) through the core's pseudo-arclength
 * continuation (ssi_pac.h): the unknowns are the active harmonics of
 * ssi_hb.h, the residual is the gauged one ssi_hb_solve solves, its
 * Jacobian and dR/dOmega analytic; folds of the HB curve are located as
 * for KB.  Each point becomes an hb_point.h row.
 */
#ifndef SSI_HB_CONT_H
#define SSI_HB_CONT_H

#include "hb_point.h"
#include "spectrum.h"
#include "ssi_pac.h"

typedef struct ssi_hb_cont {
    ssi_hb_host *w;          /* its ssi_hb is bound to m, p, H, odd        */
    const ssi_dmodel *m;
    const ssi_real *p;
    int H, odd;
    ssi_pac pac;
    ssi_real *buf;           /* ssi_pac_buf_len(unknowns) reals (heap)     */
    ssi_real X[SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX)]; /* residual scratch */
    ssi_hb saved;            /* w->s at order H while a row takes the tail */
} ssi_hb_cont;

/* Per-point callback: the core point pt (kind, branch, tangent, active
 * unknowns pt->z) and its row r.  Return 0 to go on, nonzero to stop. */
typedef int (*ssi_hb_cont_cb)(const ssi_hb_cont *c, const ssi_pac_pt *pt,
                              const ssi_hb_point *r, void *user);

/*
 * Continue HB(H) of m (constants p, workspace w) upwards over
 * [o->omega_min, o->omega_max] (o->cont's tuning) from the HB solution at
 * omega_min solved from the KB start there (ssi_spec_start on m->base,
 * then ssi_hb_point_solve).  Every point (start, steps, folds, end) goes
 * to cb with its row (with the Floquet verdict when floquet; with
 * w->tail each row takes the slaved tail, ssi_hb_point_tail, while the
 * curve stays that of the order-H equations).  On a
 * failure one last row with that status at the last omega reached is
 * delivered (pt NULL).  sum as ssi_spectrum_cont's.  Returns SSI_SUCCESS,
 * SSI_CONTINUE (cb stopped) or the failure.
 */
int ssi_hb_cont_run(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p,
                    int H, int odd, const ssi_spec_opts *o, int floquet,
                    ssi_hb_cont_cb cb, void *user, ssi_spec_summary *sum);

#endif
