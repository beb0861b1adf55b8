/*
 * ssi host: the time-domain form of a declared model.  Its uneliminated
 * system (ssi_dmodel.td_matrices, all nf DOFs, the model file's version of
 * eqs. (1)-(5))
 *   M q'' + C q' + K q + G0 g + G1 g' + G2 g'' + E R = 0,  R_e = ky_e f_e,
 * has a singular M wherever a DOF carries no mass of its own (the paper's
 * massless footing, or a footing mass input set to 0).  It is reduced here,
 * numerically, to the explicit first-order system ssi_th_sys that the time
 * history integrates (see docs/verification.md, "Declared models"):
 *   M = U S V^T (GSL SVD); a singular value below SSI_TD_RANK_RTOL times
 *   the largest counts as zero, giving rank r;
 *   q = V1 a + V0 b, a in range(M^T) (r coordinates), b in null(M);
 *   y = (a, a', b): the range rows U1^T give a'' explicitly, the null rows
 *   U0^T give b' through the damping block U0^T C V0, which must be
 *   invertible (else SSI_TH_ESINGULAR, naming the undamped motion).
 */
#ifndef SSI_DM_TIMEDOMAIN_H
#define SSI_DM_TIMEDOMAIN_H

#include <stddef.h>

#include "ssi_declared.h"
#include "timehistory.h"

/* A singular value of M below this times the largest is a zero: dropping
 * it perturbs M by at most 1e-9 relative, four orders below the accuracy
 * of the time-history reference (1e-5), while any inertia kept is at
 * least 1e-9 of the largest (a stiffness ratio the implicit steppers take). */
#define SSI_TD_RANK_RTOL 1e-9
/* The null-space damping block is singular when its smallest singular
 * value is below this times the largest of C. */
#define SSI_TD_DAMP_RTOL 1e-12

#define SSI_TD_NF_MAX SSI_DM_NF_MAX

/* The uneliminated matrices of a declared model at p, in double, with what
 * the reduction needs besides (row-major; see ssi_dmodel.td_matrices). */
typedef struct ssi_td_matrices {
    int nf, ne, ns;
    double M[SSI_TD_NF_MAX * SSI_TD_NF_MAX], C[SSI_TD_NF_MAX * SSI_TD_NF_MAX],
        K[SSI_TD_NF_MAX * SSI_TD_NF_MAX];
    double G0[SSI_TD_NF_MAX], G1[SSI_TD_NF_MAX], G2[SSI_TD_NF_MAX];
    double E[SSI_TD_NF_MAX * SSI_TH_NE_MAX], D[SSI_TH_NE_MAX * SSI_TD_NF_MAX];
    double ky[SSI_TH_NE_MAX], scale[SSI_TD_NF_MAX], acc;
    double alpha[SSI_TH_NE_MAX];        /* each element's bilinear ratio   */
    int structure[SSI_TH_NQ_MAX];       /* ns indices of the structure DOFs */
    int massless[SSI_TD_NF_MAX];        /* the model file's declarations    */
    const char *const *dof_names;       /* nf                              */
} ssi_td_matrices;

/* The reduced system and the maps back to the DOFs. */
typedef struct ssi_dm_td {
    ssi_th_sys sys;                     /* y' = A y + B f + forcing        */
    int nf, rank, nnull;                /* ny = 2 rank + nnull             */
    double sv[SSI_TD_NF_MAX];           /* singular values of M, descending */
    double damp_rcond;                  /* smallest singular value of the
                                           null-space damping block over the
                                           largest of C (1 when nnull = 0)  */
    /* q = Tq y; q' = Tv y + Tvf f + Tvg (g, g', g''), nf rows each. */
    double Tq[SSI_TD_NF_MAX * SSI_TH_NY_MAX], Tv[SSI_TD_NF_MAX * SSI_TH_NY_MAX];
    double Tvf[SSI_TD_NF_MAX * SSI_TH_NE_MAX], Tvg[SSI_TD_NF_MAX * 3];
    char msg[400];                      /* why, when the status is not ok  */
} ssi_dm_td;

/* The matrices of m at p (p from ssi_dm_constants).  SSI_TH_OK, or
 * SSI_TH_EBADMODEL with td-style message in msg (len bytes, nullable) when
 * the model is larger than this build's maxima or an element's law is not
 * the bilinear one the time history implements. */
int ssi_td_matrices_get(const ssi_dmodel *m, const ssi_real *p,
                        ssi_td_matrices *t, char *msg, size_t len);

/* Reduce t to first order (the method above).  Returns SSI_TH_OK,
 * SSI_TH_EBADMODEL (sizes; or M's rank above nf minus the massless DOFs,
 * which contradicts the declarations), SSI_TH_ESINGULAR (the null-space
 * damping block), SSI_TH_ENONFINITE or SSI_TH_ENOMEM; td->msg says why.
 * Nothing non-finite is ever returned with SSI_TH_OK. */
int ssi_td_reduce(const ssi_td_matrices *t, ssi_dm_td *td);

/* ssi_td_matrices_get, then ssi_td_reduce. */
int ssi_dm_td_build(const ssi_dmodel *m, const ssi_real *p, ssi_dm_td *td);

/* q, qd (nf each, qd nullable) at the state y with element forces f and
 * ground motion g3 = (g, g', g'') (both read only for qd). */
void ssi_dm_td_dofs(const ssi_dm_td *td, const double *y, const double *f,
                    const double *g3, double *q, double *qd);

#endif
