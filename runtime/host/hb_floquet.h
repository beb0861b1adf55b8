/*
 * ssi host: the stability verdict of a harmonic-balance solution from the
 * Floquet multipliers of the time-domain equations (issue 11).
 *
 * Along the periodic orbit every element is, piece by piece, elastic or
 * yielding; between the events the variational equations of
 *   y' = A y + B f + g(tau),  delta = D y,  f_e = alpha_e delta_e +
 *   (1 - alpha_e)(delta_e - xp_e)   (eq. (6), ssi_th_sys)
 * in the perturbation (xi, eta) of (y, xp) are linear with constant
 * coefficients:
 *   elastic e:  df_e = D_e xi - (1 - alpha_e) eta_e,  eta_e' = 0;
 *   yielding e: df_e = alpha_e D_e xi,                eta_e' = D_e xi'.
 * The force is continuous at every event; at a reversal the vector field
 * is too (delta' = 0 there) and the saltation matrix is the identity; at
 * the onset of yield it sets eta_e = D_e xi (xp follows delta from then
 * on).  The monodromy is the product of those saltations and the matrix
 * exponentials of the pieces (GSL, scaling and squaring) over one period;
 * its eigenvalues are the multipliers (GSL nonsymmetric eigensolver).
 *
 * Neutral multipliers: an element that stays elastic keeps any plastic
 * offset (eta_e' = 0), and with alpha = 0 a yielding element's mean is
 * free (the HB gauge); each gives a multiplier 1 that is not a verdict.
 * They are set aside (the nneutral closest to 1) and reported.
 */
#ifndef SSI_HB_FLOQUET_H
#define SSI_HB_FLOQUET_H

#include "ssi_hb.h"
#include "timehistory.h"

#define SSI_FLQ_N_MAX (SSI_TH_NY_MAX + SSI_TH_NE_MAX)

typedef struct ssi_floquet {
    int n;                        /* ny + ne                              */
    double mr[SSI_FLQ_N_MAX], mi[SSI_FLQ_N_MAX]; /* multipliers, |mu| descending */
    int nneutral;                 /* multipliers at 1 set aside           */
    double neutral_dev;           /* max |mu - 1| of those                */
    double rho;                   /* largest |mu| of the others           */
    int npieces;                  /* constant-coefficient pieces          */
    int stable;                   /* 1 stable, 0 unstable, -1 undetermined */
} ssi_floquet;

/* |mu| within this of 1 decides nothing (a multiplier on the unit circle
 * to rounding of the monodromy product). */
#define SSI_FLQ_TOL 1e-7

/*
 * The verdict at the solved HB point X (full layout of s, after
 * ssi_hb_solve at omega) for the time-domain system sys of the same model
 * (ssi_th_sys_variant or ssi_dm_td_build; its D must give delta_e/yield_e
 * like the model's kinematics).  Returns SSI_SUCCESS or an ssi_status
 * (SSI_EBADMODEL on a size mismatch, SSI_ENONFINITE, SSI_ESINGULAR when
 * GSL fails).
 */
int ssi_hb_floquet(const ssi_th_sys *sys, ssi_hb *s, double omega, const ssi_real *X,
                   ssi_floquet *fl);

#endif
