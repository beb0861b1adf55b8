/*
 * ssi core: the bilinear element of eq. (6) in its periodic steady state,
 * for multi-harmonic balance (issue 11, "Element forces, exactly").  From
 * the harmonics of a periodic deformation, ssi_hb_bilinear returns the
 * harmonics of the force and their exact Jacobian, integrated in closed form
 * between the located reversal and yield events; the event list stays in
 * the workspace.  Method: docs/hb-element.md.
 */
#ifndef SSI_HB_LAW_H
#define SSI_HB_LAW_H

#include "ssi_core.h" /* status codes; ssi_gen.h: ssi_real, SSI_C, SSI_PI */

#ifdef __cplusplus
extern "C" {
#endif

/* SSI_HB_H_MAX sizes the workspace: compile the library and its callers
 * with the same value (the embedded build uses 7). */
#ifndef SSI_HB_H_MAX
#define SSI_HB_H_MAX 63          /* largest harmonic order compiled in */
#endif
#define SSI_HB_NC(H) (2 * (H) + 1)  /* coefficients of a trig polynomial of order H */
/* A real trig polynomial of order H in theta = Omega tau, n = 2H+1 coefficients:
 *   d(theta) = c[0] + sum_{k=1..H} ( c[2k-1] cos k theta + c[2k] sin k theta ).
 * (So the complex amplitude of harmonic k is c[2k-1] - i c[2k], d = Re sum X_k e^{ik theta}.) */

/* The reversal search samples d' and d'' at SSI_HB_NSAMP(H) equally spaced
 * angles: the power of two from 4H + 4 up (spacing at most pi/(2H+2), half
 * the closest spacing of the zeros of cos((H+1) theta)), so that one FFT of
 * that size gives them all.  Each sampling interval yields at most two
 * reversals, so the event arrays below cannot overflow. */
#if SSI_HB_H_MAX > 127
#error "SSI_HB_H_MAX above 127: extend SSI_HB_POW2UP"
#endif
#define SSI_HB_POW2UP(x)                                                       \
    ((x) <= 8 ? 8 : (x) <= 16 ? 16 : (x) <= 32 ? 32 : (x) <= 64 ? 64 : (x) <= 128 ? 128 : \
     (x) <= 256 ? 256 : 512)
#define SSI_HB_NSAMP(H) SSI_HB_POW2UP(4 * (H) + 4)
#define SSI_HB_REV_MAX (2 * SSI_HB_NSAMP(SSI_HB_H_MAX))
#define SSI_HB_SEG_MAX (2 * SSI_HB_REV_MAX + 1)

typedef struct ssi_hb_elem_info {
    ssi_real dmax, dmin;   /* max and min of d over the period               */
    ssi_real peak;         /* max |d(theta)|: the true peak deformation (ductility demand, unit yield) */
    ssi_real offset_mean;  /* mean over the period of the plastic offset xp(theta) */
    int yielding;          /* 1: the element yields in the periodic state (dmax - dmin > 2);
                              0: it stays elastic and xp is the gauge value below */
    int nevents;           /* reversals + yield points located in the period */
    ssi_real yield_frac;   /* fraction of the period on yielding pieces: the mean
                              tangent slope is 1 - (1 - alpha) yield_frac */
} ssi_hb_elem_info;

/* Caller-owned workspace; one may serve any number of elements in turn.
 * After a successful call the event fields describe that call's period
 * (for a Floquet computation along the orbit, or plotting the loop):
 *  - rev_theta[nrev]: the reversals (sign changes of d'), ascending, in
 *    one period window [t, t + 2 pi) with t in (0, pi/(2H+2)); rev_d the
 *    value of d there; rev_max 1 at a maximum of d, 0 at a minimum.
 *  - seg_theta[0..nseg]: the period cut into nseg pieces, from seg_theta[0]
 *    (the global maximum; 0 if d is constant) to seg_theta[nseg] =
 *    seg_theta[0] + 2 pi.  Even pieces k are elastic (force slope 1,
 *    f = d - (1 - alpha) xp) with seg_val[k] = xp; odd pieces are yielding
 *    (slope alpha, f = alpha d + (1 - alpha) s) with seg_val[k] = s = +-1,
 *    the sign of d - xp.  Inner elastic loops lie inside an elastic piece.
 *    An element that stays elastic has one piece.
 *  - last_H, last_alpha, last_c, yielding, src: the call itself, for
 *    ssi_hb_bilinear_keep (src: the reversal whose value sets an elastic
 *    element's gauge offset, -1 if none).
 * The remaining fields are scratch. */
typedef struct ssi_hb_elem_ws {
    int nrev, nseg;
    int last_H, yielding, src;
    ssi_real last_alpha;
    ssi_real last_c[SSI_HB_NC(SSI_HB_H_MAX)];
    ssi_real rev_theta[SSI_HB_REV_MAX];
    ssi_real rev_d[SSI_HB_REV_MAX];
    signed char rev_max[SSI_HB_REV_MAX];
    ssi_real seg_theta[SSI_HB_SEG_MAX + 1];
    ssi_real seg_val[SSI_HB_SEG_MAX];
    /* scratch: cos/sin m theta, m <= 2H, at two piece ends; the yield set's cos/sin moments of orders -2H..2H;
     * one basis row; the samples (d' + i d'') and the FFT's twiddles */
    ssi_real trig[2][4 * SSI_HB_H_MAX];
    ssi_real ymom[2][4 * SSI_HB_H_MAX + 1];
    ssi_real sre[SSI_HB_NSAMP(SSI_HB_H_MAX)], sim[SSI_HB_NSAMP(SSI_HB_H_MAX)];
    ssi_real twr[SSI_HB_NSAMP(SSI_HB_H_MAX) / 2], twi[SSI_HB_NSAMP(SSI_HB_H_MAX) / 2];
    ssi_real mu[SSI_HB_NC(SSI_HB_H_MAX)], phi[SSI_HB_NC(SSI_HB_H_MAX)];
} ssi_hb_elem_ws;

/* What dF needs of one call, kept apart from the workspace so that one
 * workspace can serve several elements: the call's H, alpha and c, and its
 * pieces when there are at most SSI_HB_KEEP_MAX (a period with more is not
 * kept, and its dF needs a new call). */
#ifndef SSI_HB_KEEP_MAX
#define SSI_HB_KEEP_MAX 24
#endif
typedef struct ssi_hb_elem_kept {
    int H, nseg, yielding, has_src, has_angle;
    ssi_real alpha, src_theta;
    ssi_real c[SSI_HB_NC(SSI_HB_H_MAX)];
    ssi_real seg_theta[SSI_HB_KEEP_MAX + 1];
    ssi_real seg_val[SSI_HB_KEEP_MAX];
} ssi_hb_elem_kept;

/* Periodic steady state of the bilinear element of eq. (6) (unit yield displacement,
 * initial slope 1, post-yield slope alpha, 0 <= alpha <= 1):
 *   f = alpha d + (1 - alpha)(d - xp),  |d - xp| <= 1  (Jenkins/play element, same law as
 *   runtime/host/hysteresis.h's return mapping),
 * driven by the periodic deformation d(theta) above. F[n] = Fourier coefficients of f in
 * the same layout: F[0] = (1/2pi) int f, F[2k-1] = (1/pi) int f cos k theta, F[2k] = (1/pi) int f sin k theta.
 * dF[n*n] (nullable) row-major, dF[i*n+j] = dF_i/dc_j, exact for the piecewise law
 * (through the event times). info nullable.
 * Gauge for an element that stays elastic (dmax - dmin <= 2): its offset xp is not fixed by
 * the steady state; use xp = clamp(0, dmax - 1, dmin + 1) (the offset closest to the virgin
 * element's 0), which is continuous with the yielding case where dmax-dmin -> 2.
 * Returns SSI_SUCCESS, or SSI_EBADPARAM for H < 1, H > SSI_HB_H_MAX, alpha outside [0,1]
 * or non-finite input (status codes of runtime/core/ssi_core.h / status.c), or a NULL
 * c, F or ws; SSI_ENONFINITE for coefficients near the end of the range, sum (k+1)^3 |c_k|
 * above its largest value / 64, where d's derivatives or F would overflow (nothing is
 * kept then).
 *
 * The Jacobian.  With phi_j the basis functions (phi_0 = 1, phi_{2k-1} =
 * cos k theta, phi_{2k} = sin k theta), N_i = 2 pi for i = 0 and pi
 * otherwise, Y the union of the yielding pieces and E_q = [r_q, y_q] the
 * elastic pieces, each from the reversal r_q that set its offset (the
 * global maximum for the first) to the next yield point y_q:
 *   dF_i/dc_j = delta_ij - (1 - alpha)/N_i int_Y phi_i phi_j
 *               - (1 - alpha)/N_i sum_q phi_j(r_q) int_{E_q} phi_i.
 * f is continuous at every event, so the moving event times add nothing;
 * xp = d(r_q) - s with d'(r_q) = 0 gives d xp/dc_j = phi_j(r_q); inner
 * loops leave xp unchanged.  For the elastic gauge
 *   dF_i/dc_j = delta_ij - (1 - alpha) delta_i0 d xp/dc_j,
 * d xp/dc_j = phi_j(theta_max) when xp = dmax - 1 > 0, phi_j(theta_min)
 * when xp = dmin + 1 < 0, else 0.  At an event that appears or vanishes
 * (dmax - dmin = 2, a reversal pair being born, the clamp switching) F is
 * continuous and dF is one of the one-sided derivatives. */
int ssi_hb_bilinear(int H, const ssi_real *c, ssi_real alpha, ssi_real *F, ssi_real *dF,
                    ssi_hb_elem_info *info, ssi_hb_elem_ws *ws);

/* Keep what the last successful ssi_hb_bilinear call on ws needs for its
 * dF.  Returns 1, or 0 (kp->H = 0) when there is no such call or its period
 * has more than SSI_HB_KEEP_MAX pieces. */
int ssi_hb_bilinear_keep(const ssi_hb_elem_ws *ws, ssi_hb_elem_kept *kp);

/* Column 0 of that call's dF, dF_i/dc_0 = slope delta_i0: a shift t of the
 * mean of d shifts the periodic plastic offset by t where the element
 * yields or its gauge clamps (slope alpha), and not at all otherwise
 * (slope 1).  The slope, or -1 when nothing is kept. */
ssi_real ssi_hb_bilinear_mean_slope(const ssi_hb_elem_kept *kp);

/* dF[n*n] of the call kept in kp, without locating the events again: equal
 * bit for bit to the dF that call returns when asked.  H, c and alpha must
 * be that call's (checked: SSI_EBADPARAM otherwise, for a NULL argument or
 * for nothing kept); ws is scratch.  A Newton line search evaluates F alone
 * at its trial points and asks for dF only at the one it accepts.  odd = 1
 * computes, on a yielding element, column 0 and the block of the odd
 * harmonics' rows and columns only (those bit for bit, every other entry
 * 0): all that the Newton step at a half-wave-symmetric state reads; an
 * elastic element's dF is whole either way. */
int ssi_hb_bilinear_jac(int H, const ssi_real *c, ssi_real alpha,
                        const ssi_hb_elem_kept *kp, int odd, ssi_real *dF,
                        ssi_hb_elem_ws *ws);

/* F[2K + 1] of the call kept in kp at an order K >= kp->H, without
 * locating the events again: c is that call's coefficients with zeros
 * above kp->H (checked, SSI_EBADPARAM otherwise, or for a NULL argument,
 * nothing kept, K out of range, another alpha), the same deformation, so
 * the same pieces; only their integrals run to harmonic K.  Equal to
 * ssi_hb_bilinear's F at K to rounding (that call locates the same events
 * from its own samples).  *yield_frac gets the fraction of the period on
 * yielding pieces (ssi_hb_elem_info's).  SSI_ENONFINITE where F
 * overflows.  The slaved tail's first round (hb_tail.c) uses it. */
int ssi_hb_bilinear_raise(int K, const ssi_real *c, ssi_real alpha, const ssi_hb_elem_kept *kp,
                          ssi_real *F, ssi_real *yield_frac, ssi_hb_elem_ws *ws);

/* d(theta) of the trig polynomial c of order H (layout above); dd
 * (nullable) gets d'(theta).  SSI_EBADPARAM for H outside [0, SSI_HB_H_MAX]
 * or NULL c or d. */
int ssi_hb_eval(int H, const ssi_real *c, ssi_real theta, ssi_real *d, ssi_real *dd);

#ifdef __cplusplus
}
#endif

#endif
