/*
 * The Jacobian of the exact periodic bilinear element
 * (runtime/core/hb_bilinear.c, issue 11) against independent paths:
 * central and one-sided finite differences of F around every kind of
 * event, and the dF of ssi_hb_bilinear_jac from the kept pieces against
 * that of the call, bit for bit (whole, and the odd block of a symmetric
 * state).  The element's F: tests/test_hb_bilinear.c.
 */
#include <string.h>

#include "test_hb_law.h"

/* ---- 3. the Jacobian against finite differences ---------------------------- */
/* max_ij |dF_ij - central difference|, step hs relative to 1 + |c|_inf */
static double fd_error(int H, const double *c, double al, double hs)
{
    const int n = SSI_HB_NC(H);
    double dF[NMAX * NMAX], F[NMAX], cp[NMAX], Fp[NMAX], Fm[NMAX], e = 0.0;
    int i, j;

    call(H, c, al, F, dF, NULL);
    for (j = 0; j < n; j++) {
        memcpy(cp, c, sizeof(double) * (size_t)n);
        cp[j] = c[j] + hs;
        call(H, cp, al, Fp, NULL, NULL);
        cp[j] = c[j] - hs;
        call(H, cp, al, Fm, NULL, NULL);
        for (i = 0; i < n; i++) {
            double fd = (Fp[i] - Fm[i]) / (2.0 * hs);
            if (fabs(fd - dF[i * n + j]) > e)
                e = fabs(fd - dF[i * n + j]);
        }
    }
    return e;
}

static void test_jacobian(tu_rng *r)
{
    const int Hs[] = {1, 2, 3, 7, 15};
    const double alphas[] = {0.0, 0.3, 1.0};
    double worst = 0.0, worst_ev = 0.0, worst_kink = 0.0, kink_jump = 0.0;
    int ih, ia, cls, sgn, k;

    /* Random points.  Step 1e-6 (1 + |c|_inf): truncation h^2 |F'''|/6 ~
     * 1e-12 |F'''| and rounding ~1e-14 |F|/h ~ 1e-8 |F|, both far below
     * 1e-6 (1 + |c|_1), while a missing Jacobian term is O(1 - alpha). */
    for (ih = 0; ih < (int)(sizeof Hs / sizeof *Hs); ih++)
        for (ia = 0; ia < 3; ia++)
            for (cls = 0; cls < 3; cls++) {
                const int H = Hs[ih], n = SSI_HB_NC(H);
                double c[NMAX], e, s, tol;
                if (cls == 0)
                    rand_poly(r, H, tu_uniform(r, -1.0, 1.0), tu_uniform(r, 0.3, 0.8), 2.0, 0, 0.0, c);
                else if (cls == 1)
                    rand_poly(r, H, tu_uniform(r, -2.0, 2.0), tu_uniform(r, 1.5, 5.0), 2.0, 0, 0.0, c);
                else
                    rand_poly(r, H, 0.2, 3.0, 2.5, H >= 3 ? 3 : (H == 2 ? 2 : 0), 1.2, c);
                s = norm1(n, c);
                tol = 1e-6 * (1.0 + s);
                e = fd_error(H, c, alphas[ia], 1e-6 * (1.0 + tu_maxabs(n, c)));
                check(e <= tol, "dF vs central differences (random point)", e, tol);
                if (e / (1.0 + s) > worst)
                    worst = e / (1.0 + s);
            }

    /* Just above and below dmax - dmin = 2 (relative 1e-3), each gauge
     * branch (mean +1.5: xp = dmax - 1; 0: xp = 0; -1.5: xp = dmin + 1).
     * The yield pieces there are ~sqrt(1e-3) long and F''' ~ 1e-3^(-3/2):
     * step 1e-7 keeps the stencil on one side (distance ~1e-3) and the
     * truncation ~1e-14 x 3e4. */
    for (k = 0; k < 3; k++)
        for (sgn = -1; sgn <= 1; sgn += 2) {
            double chat[7], c[7], e;
            rand_poly(r, 3, 1.5 * (k - 1), 1.0, 1.5, 0, 0.0, chat);
            scale_to_range(3, chat, sgn * 1e-3, c);
            e = fd_error(3, c, 0.25, 1e-7);
            check(e <= 1e-6 * (1.0 + norm1(7, c)), "dF vs central differences (yield threshold)", e, 1e-6);
            if (e > worst_ev)
                worst_ev = e;
        }

    /* At the threshold itself F has a kink (the offset switches from the
     * gauge to the pair xp = dmax - 1, dmin + 1): one-sided differences
     * along the scaling direction u = (0, c_1..c_n) (t > 0 yields), each
     * against the analytic dF evaluated 1e-12 inside that side.  The
     * yielding side deviates from linear by O(t^{3/2}) (yield pieces of
     * length sqrt t, depth t), so step t = 1e-8 gives O(1e-4) there;
     * tolerance 1e-3, rounding 1e-14/t = 1e-6. */
    for (k = 0; k < 3; k++) {
        double chat[7], c[7], cs[7], F0[7], Fs[7], dFs[49], fd, an[2][7], e;
        int side, i, j;
        rand_poly(r, 3, 1.5 * (k - 1), 1.0, 1.5, 0, 0.0, chat);
        scale_to_range(3, chat, 0.0, c);
        call(3, c, 0.25, F0, NULL, NULL);
        for (side = 0; side < 2; side++) {
            const double t = side ? 1e-8 : -1e-8;
            for (j = 0; j < 7; j++)
                cs[j] = j == 0 ? c[0] : c[j] * (1.0 + t * 1e-4);
            call(3, cs, 0.25, Fs, dFs, NULL);
            for (j = 0; j < 7; j++)
                cs[j] = j == 0 ? c[0] : c[j] * (1.0 + t);
            call(3, cs, 0.25, Fs, NULL, NULL);
            for (i = 0; i < 7; i++) {
                fd = (Fs[i] - F0[i]) / t;
                an[side][i] = 0.0;
                for (j = 1; j < 7; j++)
                    an[side][i] += dFs[i * 7 + j] * c[j];
                e = fabs(fd - an[side][i]);
                check(e <= 1e-3 * (1.0 + norm1(7, c)), "one-sided difference at the yield threshold", e, 1e-3);
                worst_kink = fmax(worst_kink, e);
            }
        }
        for (i = 0; i < 7; i++)
            kink_jump = fmax(kink_jump, fabs(an[1][i] - an[0][i]));
    }

    /* An inner loop's reversal pair about to appear (B = B* (1 -+ 1e-3))
     * in a yielding stretch: step 1e-7, the stencil stays on one side. */
    {
        double c3[7], c[7], bstar, al, e;
        if (!inner_loop_case(3.0, c3, &bstar, &al)) {
            check(0, "no pair-birth configuration found", 0.0, 0.0);
        } else {
            for (sgn = -1; sgn <= 1; sgn += 2) {
                memcpy(c, c3, sizeof c);
                c[5] *= 1.0 + sgn * 1e-3;
                c[6] *= 1.0 + sgn * 1e-3;
                e = fd_error(3, c, al, 1e-7);
                check(e <= 1e-6 * (1.0 + norm1(7, c)), "dF vs central differences (pair birth)", e, 1e-6);
                if (e > worst_ev)
                    worst_ev = e;
            }
        }
    }
    printf("3. Jacobian: random points max |dF - FD|/(1 + |c|_1) = %.3g (tol 1e-6); near events "
           "%.3g (tol 1e-6); one-sided at the yield kink %.3g (tol 1e-3; the slopes on the two sides "
           "differ by %.3g)\n",
           worst, worst_ev, worst_kink, kink_jump);
}

/* ---- 7. the Jacobian from the stored pieces -------------------------------- */
/* ssi_hb_bilinear_jac from what ssi_hb_bilinear_keep kept of an F-only
 * call, with the workspace used by another call in between, equals the dF
 * of a call that asks for it, bit for bit, on yielding and elastic
 * elements of every order and slope; with odd = 1, column 0 and the odd
 * block bit for bit and, on a yielding element, 0 elsewhere; a changed c,
 * H or alpha, nothing kept, and a period of more than SSI_HB_KEEP_MAX
 * pieces are refused. */
static void test_jac_pieces(tu_rng *r)
{
    static double dF1[NMAX * NMAX], dF2[NMAX * NMAX], dF3[NMAX * NMAX];
    static ssi_hb_elem_kept kp;
    double c[NMAX], F1[NMAX], F2[NMAX], bad[3] = {0.0, 1.0, 0.0};
    int k, i, j, same = 1, same_odd = 1, ok = 1, nyield = 0;
    double slope_err = 0.0;

    for (k = 0; k < 60; k++) {
        const int H = 1 + k % SSI_HB_H_MAX, n = SSI_HB_NC(H);
        const double al = k % 7 == 0 ? 0.0 : tu_uniform(r, 0.0, 1.0);
        ssi_hb_elem_info info;

        /* every other one small enough to stay elastic */
        rand_poly(r, H, tu_uniform(r, -1.0, 1.0),
                  k % 2 ? tu_uniform(r, 0.05, 0.5) : tu_uniform(r, 1.2, 4.0), 1.5, 3,
                  tu_uniform(r, 0.0, k % 2 ? 0.2 : 1.0), c);
        call(H, c, al, F1, dF1, &info);
        nyield += info.yielding;
        call(H, c, al, F2, NULL, NULL);
        for (i = 0; i < n * n; i++)
            dF2[i] = -1.0;
        ok &= ssi_hb_bilinear_keep(&ws, &kp) == 1;
        /* the workspace may serve another element in between */
        call(H, c, 1.0 - 0.5 * al, F2, NULL, NULL);
        ok &= ssi_hb_bilinear_jac(H, c, al, &kp, 0, dF2, &ws) == SSI_SUCCESS;
        for (i = 0; i < n * n; i++)
            dF3[i] = -1.0;
        ok &= ssi_hb_bilinear_jac(H, c, al, &kp, 1, dF3, &ws) == SSI_SUCCESS;
        for (i = 0; i < n; i++)
            for (j = 0; j < n; j++) {
                /* coefficient i is of harmonic (i + 1)/2 */
                const int kept = j == 0 || (((i + 1) / 2) % 2 == 1 && ((j + 1) / 2) % 2 == 1);
                const double want = kept || !info.yielding ? dF1[i * n + j] : 0.0;

                same_odd &= memcmp(&dF3[i * n + j], &want, sizeof want) == 0;
            }
        call(H, c, al, F2, NULL, NULL);
        /* column 0 of dF is the mean slope times e_0 */
        for (i = 0; i < n; i++)
            slope_err = fmax(slope_err, fabs(dF1[i * n] - (i == 0 ? ssi_hb_bilinear_mean_slope(&kp) : 0.0)));
        same &= memcmp(F1, F2, sizeof(double) * (size_t)n) == 0;
        same &= memcmp(dF1, dF2, sizeof(double) * (size_t)(n * n)) == 0;
        c[n - 1] += 1e-9;
        ok &= ssi_hb_bilinear_jac(H, c, al, &kp, 0, dF2, &ws) == SSI_EBADPARAM;
        c[n - 1] -= 1e-9;
        ok &= ssi_hb_bilinear_jac(H, c, al * 0.5 + 0.25, &kp, 0, dF2, &ws) == SSI_EBADPARAM;
        if (H > 1)
            ok &= ssi_hb_bilinear_jac(H - 1, c, al, &kp, 0, dF2, &ws) == SSI_EBADPARAM;
    }
    /* many yield loops: 5 cos theta + 2.5 cos 13 theta, H = 13 */
    for (i = 0; i < NMAX; i++)
        c[i] = 0.0;
    c[1] = 5.0;
    c[25] = 2.5;
    call(13, c, 0.1, F1, NULL, NULL);
    ok &= ws.nseg > SSI_HB_KEEP_MAX && ssi_hb_bilinear_keep(&ws, &kp) == 0 && kp.H == 0;
    /* a failed call leaves no pieces to differentiate */
    ok &= ssi_hb_bilinear(1, bad, 2.0, F1, NULL, NULL, &ws) == SSI_EBADPARAM;
    ok &= ssi_hb_bilinear_keep(&ws, &kp) == 0 && kp.H == 0;
    ok &= ssi_hb_bilinear_jac(1, bad, 2.0, &kp, 0, dF2, &ws) == SSI_EBADPARAM;
    ok &= ssi_hb_bilinear_jac(1, bad, 0.5, NULL, 0, dF2, &ws) == SSI_EBADPARAM;
    check(same, "ssi_hb_bilinear_jac equals the dF of the call, bit for bit", 0.0, 0.0);
    check(same_odd, "ssi_hb_bilinear_jac, odd block: column 0 and the odd block bit for bit, "
                    "0 elsewhere when yielding", 0.0, 0.0);
    check(ok, "ssi_hb_bilinear_jac works after a call and refuses other c, H, alpha or no call", 0.0, 0.0);
    check(slope_err <= 1e-13, "dF[:, 0] = mean slope e_0", slope_err, 1e-13);
    ok &= ssi_hb_bilinear_mean_slope(NULL) == -1.0;
    check(nyield >= 20 && nyield <= 40, "yielding and elastic elements both covered", (double)nyield, 0.0);
    printf("7. dF from the stored pieces equals the call's, bit for bit, at 60 points (%d yielding); "
           "other c, H, alpha refused; max |dF[:, 0] - slope e_0| = %.3g (tol 1e-13)\n", nyield,
           slope_err);
}
int main(void)
{
    tu_rng r;

    tu_seed(&r, 20240611u);
    test_jacobian(&r);
    test_jac_pieces(&r);
    return tu_finish("test_hb_bilinear_jac", failures);
}
