/*
 * ssi host: the verification overlays of `ssi figures --harmonics H`
 * (issue 11): in each of the twelve documented cases of
 * docs/verification.md, KB, harmonic balance HB(H) and the converged time
 * history against Omega, one panel per case (fig_verify.c).
 */
#ifndef SSI_FIG_VERIFY_H
#define SSI_FIG_VERIFY_H

#include "fig_plot.h"
#include "findings.h"

/* The Omega range of the overlays (docs/verification.md's grid) and the
 * points per case: the time history costs about 30 ms a point. */
#define SSI_FIG_VERIFY_OMEGA_MIN 0.2
#define SSI_FIG_VERIFY_OMEGA_MAX 2.4
#define SSI_FIG_VERIFY_POINTS 12
#define SSI_FIG_VERIFY_POINTS_MAX 45

/* A group of twelve panels verification-hb<H>-a<alpha>-<tall|short>-
 * <stiff|soft> for variant m at base inputs (each case sets alpha, h-ratio
 * and chi), o->verify_points frequencies, H = o->harmonics; counts into
 * st.  Returns 0, or -1 when the set failed. */
int ssi_fig_verify(ssi_plot *pl, const ssi_model *m, const ssi_inputs *base,
                   const ssi_figures_opts *o, ssi_figures_stats *st);

#endif
