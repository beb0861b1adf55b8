/*
 * ssi host: the first-order reduction of a declared model's uneliminated
 * time-domain system (SVD of the possibly singular mass matrix, explicit
 * second-order equations on its range, first-order ones on its null space
 * through the damping); see dm_timedomain.h and docs/verification.md.
 */
#include "dm_timedomain.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#define NF SSI_TD_NF_MAX
#define NY SSI_TH_NY_MAX
#define NE SSI_TH_NE_MAX

int ssi_td_matrices_get(const ssi_dmodel *m, const ssi_real *p,
                        ssi_td_matrices *t, char *msg, size_t len)
{
    ssi_real M[NF * NF], C[NF * NF], K[NF * NF], G0[NF], G1[NF], G2[NF];
    ssi_real E[NF * NE], D[NE * NF], ky[NE], scale[NF], acc, a[NE];
    int nf, ne, ns, i, e;

    if (msg != 0 && len > 0)
        msg[0] = '\0';
    if (m == 0 || m->td_matrices == 0 || m->nf < 1 || m->nf > NF ||
        m->base.ne < 0 || m->base.ne > NE || m->ns < 0 ||
        m->ns > SSI_TH_NQ_MAX || 2 * m->nf > NY ||
        (m->base.ne > 0 && (m->law_names == 0 || m->law_args == 0))) {
        if (msg != 0)
            snprintf(msg, len, "model %s is larger than this build's time "
                     "domain (nf <= %d, ne <= %d, ns <= %d) or lacks its "
                     "element laws", m != 0 ? m->base.name : "(null)", NF,
                     NE, SSI_TH_NQ_MAX);
        return SSI_TH_EBADMODEL;
    }
    nf = m->nf;
    ne = m->base.ne;
    ns = m->ns;
    for (e = 0; e < ne; ++e)
        if (strcmp(m->law_names[e], "bilinear") != 0) {
            if (msg != 0)
                snprintf(msg, len, "element %s of model %s has law %s; the "
                         "time history implements bilinear only",
                         m->element_names[e], m->base.name, m->law_names[e]);
            return SSI_TH_EBADMODEL;
        }
    memset(t, 0, sizeof *t);
    m->td_matrices(p, M, C, K, G0, G1, G2, E, D, ky, scale, &acc);
    if (ne > 0)
        m->law_args(p, a);
    t->nf = nf;
    t->ne = ne;
    t->ns = ns;
    for (i = 0; i < nf * nf; ++i) {
        t->M[i] = (double)M[i];
        t->C[i] = (double)C[i];
        t->K[i] = (double)K[i];
    }
    for (i = 0; i < nf; ++i) {
        t->G0[i] = (double)G0[i];
        t->G1[i] = (double)G1[i];
        t->G2[i] = (double)G2[i];
        t->scale[i] = (double)scale[i];
        t->massless[i] = m->massless != 0 ? m->massless[i] : 0;
    }
    for (i = 0; i < nf * ne; ++i) {
        t->E[i] = (double)E[i];
        t->D[i] = (double)D[i];
    }
    for (e = 0; e < ne; ++e) {
        t->ky[e] = (double)ky[e];
        t->alpha[e] = (double)a[e];
    }
    for (i = 0; i < ns; ++i)
        t->structure[i] = m->structure[i];
    t->acc = (double)acc;
    t->dof_names = m->dof_names;
    return SSI_TH_OK;
}

/* SVD of the n x n row-major a: a = U diag(s) V^T, s descending; U, V
 * row-major n x n (nullable).  gsl_linalg_SV_decomp (Golub-Reinsch) gives
 * an orthogonal V for a square matrix; U is taken as the V of a^T, so both
 * are complete orthogonal bases whatever the rank. */
static int svd(int n, const double *a, double *s, double *U, double *V)
{
    gsl_matrix *A = gsl_matrix_alloc((size_t)n, (size_t)n);
    gsl_matrix *W = gsl_matrix_alloc((size_t)n, (size_t)n);
    gsl_vector *S = gsl_vector_alloc((size_t)n);
    gsl_vector *work = gsl_vector_alloc((size_t)n);
    int i, j, pass, rc = SSI_TH_OK;

    if (A == 0 || W == 0 || S == 0 || work == 0) {
        rc = SSI_TH_ENOMEM;
        goto done;
    }
    for (pass = 0; pass < 2 && rc == SSI_TH_OK; ++pass) {
        double *out = pass == 0 ? V : U;
        if (out == 0 && pass == 1)
            break;
        for (i = 0; i < n; ++i)
            for (j = 0; j < n; ++j)
                gsl_matrix_set(A, (size_t)i, (size_t)j,
                               pass == 0 ? a[i * n + j] : a[j * n + i]);
        if (gsl_linalg_SV_decomp(A, W, S, work) != GSL_SUCCESS) {
            rc = SSI_TH_ESINGULAR;
            break;
        }
        for (i = 0; i < n; ++i) {
            if (pass == 0)
                s[i] = gsl_vector_get(S, (size_t)i);
            if (out != 0)
                for (j = 0; j < n; ++j)
                    out[i * n + j] = gsl_matrix_get(W, (size_t)i, (size_t)j);
        }
    }
done:
    if (work != 0)
        gsl_vector_free(work);
    if (S != 0)
        gsl_vector_free(S);
    if (W != 0)
        gsl_matrix_free(W);
    if (A != 0)
        gsl_matrix_free(A);
    return rc;
}

/* Every a_i finite. */
static int all_finite(const double *a, int n)
{
    int i;

    for (i = 0; i < n; ++i)
        if (!isfinite(a[i]))
            return 0;
    return 1;
}

/* The DOFs that move in the undamped null-space motion n (nf): every one
 * within 10 % of the largest component, as "u_b 0.71, u_1 -0.71". */
static void name_motion(const ssi_td_matrices *t, const double *n, char *buf,
                        size_t len)
{
    double big = 0.0;
    size_t used = 0;
    int j;

    for (j = 0; j < t->nf; ++j)
        big = fmax(big, fabs(n[j]));
    buf[0] = '\0';
    for (j = 0; j < t->nf && used + 1 < len; ++j) {
        int w;
        if (!(fabs(n[j]) >= 0.1 * big))
            continue;
        w = snprintf(buf + used, len - used, "%s%s %.2g", used ? ", " : "",
                     t->dof_names != 0 ? t->dof_names[j] : "?", n[j] / big);
        if (w < 0)
            break;
        used += (size_t)w;
    }
}

int ssi_td_reduce(const ssi_td_matrices *t, ssi_dm_td *td)
{
    const int nf = t->nf, ne = t->ne;
    double U[NF * NF], V[NF * NF], s[NF], sc[NF];
    double Z[NF * NY], Lb[NF * NF], Hv[NF * NF], P[NF * NF], Ek[NF * NE];
    double smax, cmax;
    int r = 0, k, ny, i, j, l, nmassless = 0, rc;
    ssi_th_sys *S = &td->sys;

    memset(td, 0, sizeof *td);
    td->nf = nf;
    if (nf < 1 || nf > NF || ne < 0 || ne > NE || t->ns < 0 ||
        t->ns > SSI_TH_NQ_MAX) {
        snprintf(td->msg, sizeof td->msg, "sizes out of range (nf %d, ne %d, "
                 "ns %d)", nf, ne, t->ns);
        return SSI_TH_EBADMODEL;
    }
    if (!all_finite(t->M, nf * nf) || !all_finite(t->C, nf * nf) ||
        !all_finite(t->K, nf * nf)) {
        snprintf(td->msg, sizeof td->msg, "the matrices M, C, K are not finite");
        return SSI_TH_ENONFINITE;
    }
    rc = svd(nf, t->M, s, U, V);
    if (rc != SSI_TH_OK) {
        snprintf(td->msg, sizeof td->msg, "the SVD of M failed");
        return rc;
    }
    smax = s[0];
    for (i = 0; i < nf; ++i) {
        td->sv[i] = s[i];
        if (s[i] > SSI_TD_RANK_RTOL * smax)
            r = i + 1;
        nmassless += t->massless[i] != 0;
    }
    k = nf - r;
    ny = 2 * r + k;
    td->rank = r;
    td->nnull = k;
    if (r > nf - nmassless) {
        snprintf(td->msg, sizeof td->msg, "M has rank %d, above %d DOFs "
                 "less %d declared massless: the declarations are wrong",
                 r, nf, nmassless);
        return SSI_TH_EBADMODEL;
    }
    if (ny > NY) {
        snprintf(td->msg, sizeof td->msg, "the first-order state has %d "
                 "entries; this build holds %d", ny, NY);
        return SSI_TH_EBADMODEL;
    }
    /* V1 = V[:, 0..r), V0 = V[:, r..nf); U1 = M V1 S1^{-1} (the left
     * vectors paired with V1), U0 = the null space of M^T (U's columns
     * r..nf of the SVD of M^T). */
    {
        double U1[NF * NF];
        for (i = 0; i < nf; ++i)
            for (j = 0; j < r; ++j) {
                double v = 0.0;
                for (l = 0; l < nf; ++l)
                    v += t->M[i * nf + l] * V[l * nf + j];
                U1[i * nf + j] = v / s[j];
            }
        for (i = 0; i < nf; ++i)
            for (j = 0; j < r; ++j)
                U[i * nf + j] = U1[i * nf + j];
    }
    /* Z = [K V1, C V1, K V0]: W0 = C V1 a' + K q + (forcing) = Z y + F. */
    for (i = 0; i < nf; ++i)
        for (j = 0; j < ny; ++j) {
            const double *mat = j < r || j >= 2 * r ? t->K : t->C;
            const int col = j < r ? j : j - r; /* V1 col, V1 col, V0 col */
            double v = 0.0;
            for (l = 0; l < nf; ++l)
                v += mat[i * nf + l] * V[l * nf + col];
            Z[i * ny + j] = v;
        }
    /* Lb = -(U0^T C V0)^{-1} U0^T (k x nf), by the SVD of the block. */
    svd(nf, t->C, sc, 0, 0);
    cmax = sc[0];
    td->damp_rcond = 1.0;
    if (k > 0) {
        double C00[NF * NF], Uc[NF * NF], Vc[NF * NF], scc[NF];
        for (i = 0; i < k; ++i)
            for (j = 0; j < k; ++j) {
                double v = 0.0;
                int a, b;
                for (a = 0; a < nf; ++a)
                    for (b = 0; b < nf; ++b)
                        v += U[a * nf + r + i] * t->C[a * nf + b] * V[b * nf + r + j];
                C00[i * k + j] = v;
            }
        rc = svd(k, C00, scc, 0, Vc);
        if (rc != SSI_TH_OK) {
            snprintf(td->msg, sizeof td->msg, "the SVD of the damping block failed");
            return rc;
        }
        td->damp_rcond = cmax > 0.0 ? scc[k - 1] / cmax : 0.0;
        if (!(td->damp_rcond > SSI_TD_DAMP_RTOL)) {
            /* The undamped motion: V0 times the block's last right vector. */
            double n[NF];
            char who[128];
            for (i = 0; i < nf; ++i) {
                n[i] = 0.0;
                for (j = 0; j < k; ++j)
                    n[i] += V[i * nf + r + j] * Vc[j * k + k - 1];
            }
            name_motion(t, n, who, sizeof who);
            snprintf(td->msg, sizeof td->msg, "M has rank %d of %d and its "
                     "null-space motion (%s) has no damping (rcond %.1e): it "
                     "obeys no first-order equation; expected a dashpot on "
                     "every direction without inertia", r, nf, who,
                     td->damp_rcond);
            return SSI_TH_ESINGULAR;
        }
        /* C00^{-1} = Vc diag(1/scc) Uc^T with the left vectors paired to
         * Vc, Uc = C00 Vc diag(1/scc); Lb = -C00^{-1} U0^T. */
        for (i = 0; i < k; ++i)
            for (j = 0; j < k; ++j) {
                double v = 0.0;
                for (l = 0; l < k; ++l)
                    v += C00[i * k + l] * Vc[l * k + j];
                Uc[i * k + j] = v / scc[j];
            }
        for (i = 0; i < k; ++i)
            for (j = 0; j < nf; ++j) {
                double v = 0.0;
                int a, b;
                for (a = 0; a < k; ++a) {
                    double w = 0.0;
                    for (b = 0; b < k; ++b)
                        w += Uc[b * k + a] * U[j * nf + r + b];
                    v += Vc[i * k + a] * w / scc[a];
                }
                Lb[i * nf + j] = -v;
            }
    }
    /* P = I + C V0 Lb; Hv = -S1^{-1} U1^T P (r x nf). */
    for (i = 0; i < nf; ++i)
        for (j = 0; j < nf; ++j) {
            double v = i == j ? 1.0 : 0.0;
            int a, b;
            for (a = 0; a < k; ++a) {
                double cv = 0.0;
                for (b = 0; b < nf; ++b)
                    cv += t->C[i * nf + b] * V[b * nf + r + a];
                v += cv * Lb[a * nf + j];
            }
            P[i * nf + j] = v;
        }
    for (i = 0; i < r; ++i)
        for (j = 0; j < nf; ++j) {
            double v = 0.0;
            for (l = 0; l < nf; ++l)
                v += U[l * nf + i] * P[l * nf + j];
            Hv[i * nf + j] = -v / s[i];
        }
    /* E diag(ky): the element forces per unit f. */
    for (i = 0; i < nf; ++i)
        for (j = 0; j < ne; ++j)
            Ek[i * ne + j] = t->E[i * ne + j] * t->ky[j];

    S->ny = ny;
    S->ne = ne;
    S->nq = t->ns;
    S->acc = t->acc;
    for (j = 0; j < ne; ++j)
        S->alpha[j] = t->alpha[j];
    /* Rows: a' = v; v' = Hv (Z y + F); b' = Lb (Z y + F). */
    for (i = 0; i < ny; ++i) {
        const double *H = i < r ? 0 : i < 2 * r ? Hv + (i - r) * nf : Lb + (i - 2 * r) * nf;
        for (j = 0; j < ny; ++j) {
            double v = 0.0;
            if (H == 0)
                v = j == r + i ? 1.0 : 0.0;
            else
                for (l = 0; l < nf; ++l)
                    v += H[l] * Z[l * ny + j];
            S->A[i * ny + j] = v;
        }
        for (j = 0; j < ne; ++j) {
            double v = 0.0;
            if (H != 0)
                for (l = 0; l < nf; ++l)
                    v += H[l] * Ek[l * ne + j];
            S->B[i * ne + j] = v;
        }
        S->G0[i] = S->G1[i] = S->G2[i] = 0.0;
        if (H != 0)
            for (l = 0; l < nf; ++l) {
                S->G0[i] += H[l] * t->G0[l];
                S->G1[i] += H[l] * t->G1[l];
                S->G2[i] += H[l] * t->G2[l];
            }
    }
    /* q = Tq y = V1 a + V0 b; q' = V1 a' + V0 Lb (Z y + F). */
    for (i = 0; i < nf; ++i) {
        for (j = 0; j < ny; ++j) {
            double v = 0.0;
            td->Tq[i * ny + j] = j < r ? V[i * nf + j] : j < 2 * r ? 0.0 : V[i * nf + j - r];
            for (l = 0; l < k; ++l) {
                int c;
                double w = 0.0;
                for (c = 0; c < nf; ++c)
                    w += Lb[l * nf + c] * Z[c * ny + j];
                v += V[i * nf + r + l] * w;
            }
            td->Tv[i * ny + j] = v + (j >= r && j < 2 * r ? V[i * nf + j - r] : 0.0);
        }
        for (j = 0; j < ne + 3; ++j) {
            double v = 0.0;
            for (l = 0; l < k; ++l) {
                int c;
                double w = 0.0;
                for (c = 0; c < nf; ++c)
                    w += Lb[l * nf + c] * (j < ne ? Ek[c * ne + j]
                                           : j == ne ? t->G0[c]
                                           : j == ne + 1 ? t->G1[c] : t->G2[c]);
                v += V[i * nf + r + l] * w;
            }
            if (j < ne)
                td->Tvf[i * ne + j] = v;
            else
                td->Tvg[i * 3 + j - ne] = v;
        }
    }
    /* delta = D q = (D Tq) y; Gamma_j = q_structure[j] / scale. */
    for (i = 0; i < ne; ++i)
        for (j = 0; j < ny; ++j) {
            double v = 0.0;
            for (l = 0; l < nf; ++l)
                v += t->D[i * nf + l] * td->Tq[l * ny + j];
            S->D[i * ny + j] = v;
        }
    for (i = 0; i < t->ns; ++i) {
        const int d = t->structure[i];
        for (j = 0; j < ny; ++j)
            S->Qm[i * ny + j] = td->Tq[d * ny + j] / t->scale[d];
    }
    if (!all_finite(S->A, ny * ny) || !all_finite(S->B, ny * ne) ||
        !all_finite(S->D, ne * ny) || !all_finite(S->Qm, t->ns * ny) ||
        !all_finite(S->G0, ny) || !all_finite(S->G1, ny) ||
        !all_finite(S->G2, ny) || !isfinite(S->acc)) {
        snprintf(td->msg, sizeof td->msg, "the reduced system is not finite");
        return SSI_TH_ENONFINITE;
    }
    return SSI_TH_OK;
}

int ssi_dm_td_build(const ssi_dmodel *m, const ssi_real *p, ssi_dm_td *td)
{
    ssi_td_matrices t;
    int rc = ssi_td_matrices_get(m, p, &t, td->msg, sizeof td->msg);

    if (rc != SSI_TH_OK) {
        char why[sizeof td->msg];
        memcpy(why, td->msg, sizeof why);
        memset(td, 0, sizeof *td);
        memcpy(td->msg, why, sizeof why);
        return rc;
    }
    return ssi_td_reduce(&t, td);
}

void ssi_dm_td_dofs(const ssi_dm_td *td, const double *y, const double *f,
                    const double *g3, double *q, double *qd)
{
    const int ny = td->sys.ny, ne = td->sys.ne;
    int i, j;

    for (i = 0; i < td->nf; ++i) {
        double a = 0.0, b = 0.0;
        for (j = 0; j < ny; ++j) {
            a += td->Tq[i * ny + j] * y[j];
            b += td->Tv[i * ny + j] * y[j];
        }
        q[i] = a;
        if (qd != 0) {
            for (j = 0; j < ne; ++j)
                b += td->Tvf[i * ne + j] * f[j];
            for (j = 0; j < 3; ++j)
                b += td->Tvg[i * 3 + j] * g3[j];
            qd[i] = b;
        }
    }
}
