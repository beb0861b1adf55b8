/*
 * ssi host: time histories of a linear first-order system with exact
 * hysteretic elements (hysteresis.h), integrated with GSL odeiv2 to steady
 * state, and the first harmonics, true peaks and KB-consistent harmonic
 * states used to verify KB solutions.  The system is generic (ssi_th_sys):
 * the built-in variants give it from their generated td_jac/td_rhs/td_delta
 * (eqs. (1)-(7)), declared models from the first-order reduction of their
 * uneliminated matrices (dm_timedomain.h).
 */
#ifndef SSI_TIMEHISTORY_H
#define SSI_TIMEHISTORY_H

#include "ssi_core.h"
#include "ssi_models.h"

/* Status of a time-history run (0 is success; every value is named by
 * ssi_th_status_name). */
enum ssi_th_status {
    SSI_TH_OK = 0,          /* steady state reached by the criterion         */
    SSI_TH_NOSTEADY = 1,    /* max_cycles run without meeting the criterion;
                               the results are those of the last cycles     */
    SSI_TH_EINTEG = 2,      /* the odeiv2 driver failed (step underflow or
                               step limit)                                  */
    SSI_TH_ENONFINITE = 3,  /* the state became NaN or infinite             */
    SSI_TH_EBADMODEL = 4,   /* the model has no time-domain form            */
    SSI_TH_EBADPARAM = 5,   /* omega, options or inputs out of range        */
    SSI_TH_ENOMEM = 6,      /* GSL allocation failed                        */
    SSI_TH_ESINGULAR = 7    /* the harmonic system is singular              */
};

/* Short machine-readable name ("ok", "no_steady_state", ...); never NULL. */
const char *ssi_th_status_name(int status);

/* odeiv2 steppers that take the Jacobian (the foundation is stiff). */
enum ssi_th_stepper { SSI_TH_RK4IMP = 0, SSI_TH_BSIMP = 1, SSI_TH_MSBDF = 2,
                      SSI_TH_STEPPER_COUNT = 3 };
/* "rk4imp", "bsimp", "msbdf"; NULL for a bad value. */
const char *ssi_th_stepper_name(int stepper);

/* Integration and steady-state options (see docs/verification.md). */
typedef struct ssi_th_opts {
    int segments;     /* segments per forcing period (element states are
                         committed at segment ends), >= 16               */
    double rtol;      /* odeiv2 relative tolerance                       */
    double atol;      /* odeiv2 absolute tolerance                       */
    double ss_tol;    /* steady state: relative change of the complex
                         first harmonics between consecutive cycles      */
    int min_cycles;   /* cycles always run                               */
    int max_cycles;   /* cycles at most                                  */
    int avg_cycles;   /* final harmonics: mean over the last cycles      */
    int locate;       /* 1: locate reversals of yielding elements inside a
                         segment and commit there; 0: commit at ends only */
    int stepper;      /* enum ssi_th_stepper                             */
} ssi_th_opts;

/* segments 256, rtol 1e-10, atol 1e-12, ss_tol 1e-7, min_cycles 4,
 * max_cycles 4000, avg_cycles 2, locate 1, stepper rk4imp. */
void ssi_th_opts_default(ssi_th_opts *o);

/* Compiled maxima: states (a declared model's reduced state has at most
 * 2 nf entries), elements, tracked structure amplitudes and harmonics. */
#define SSI_TH_MAX2(a, b) ((a) > (b) ? (a) : (b))
#define SSI_TH_NY_MAX SSI_TH_MAX2(SSI_NY_MAX, 2 * SSI_DM_NF_MAX)
#define SSI_TH_NE_MAX SSI_TH_MAX2(2, SSI_DM_NE_MAX)
#define SSI_TH_NQ_MAX SSI_TH_MAX2(2, SSI_DM_NZ_MAX / 2)
#define SSI_TH_NH_MAX (SSI_TH_NQ_MAX + SSI_TH_NE_MAX)

/*
 * The generic time-domain system, first order in the state y[ny]:
 *   y' = A y + B f + Re(F e^{i Omega tau}),
 *   F = acc (G2 - i G1/Omega - G0/Omega^2),
 * the columns G0, G1, G2 multiplying the ground motion g, g', g'' with
 * g'' = acc cos(Omega tau) (so g' = acc sin(Omega tau)/Omega and
 * g = -acc cos(Omega tau)/Omega^2 in the steady state).  f_e is the unit
 * bilinear law (post-yield ratio alpha[e]) of delta_e/yield_e = D_e . y,
 * eqs. (6)-(7).  The tracked amplitudes are Gamma_j = Qm_j . y (eq. (14)
 * for the building variants; the structure DOFs over their scales for a
 * declared model).  Matrices are row-major: A ny x ny, B ny x ne,
 * D ne x ny, Qm nq x ny.
 */
typedef struct ssi_th_sys {
    int ny, ne, nq;
    double A[SSI_TH_NY_MAX * SSI_TH_NY_MAX];
    double B[SSI_TH_NY_MAX * SSI_TH_NE_MAX];
    double D[SSI_TH_NE_MAX * SSI_TH_NY_MAX];
    double G0[SSI_TH_NY_MAX], G1[SSI_TH_NY_MAX], G2[SSI_TH_NY_MAX];
    double acc;
    double Qm[SSI_TH_NQ_MAX * SSI_TH_NY_MAX];
    double alpha[SSI_TH_NE_MAX];
} ssi_th_sys;

/* The system of a built-in variant from its generated time-domain form:
 * A, B, D from td_jac, G2 the ground-acceleration column of td_rhs (G0 =
 * G1 = 0, acc = G_a), Qm from td_delta's (Gamma_x, Gamma_theta), alpha =
 * p[SSI_P_ALPHA] for both elements.  SSI_TH_OK or SSI_TH_EBADMODEL. */
int ssi_th_sys_variant(const ssi_model *m, const ssi_real *p, ssi_th_sys *s);

/* Initial condition: the state x and the plastic offsets of the elements. */
typedef struct ssi_th_init {
    double x[SSI_TH_NY_MAX];
    double xp[SSI_TH_NE_MAX];
} ssi_th_init;

/* Harmonic (first-harmonic) state: x(tau) = Re(X e^{i Omega tau}); q the
 * complex amplitudes of (Gamma_1..Gamma_nq, delta_1..delta_ne) (for the
 * building variants (Gamma_x, Gamma_theta, delta_1, delta_2)). */
typedef struct ssi_th_harm {
    int ny, nq, ne;
    double xr[SSI_TH_NY_MAX], xi[SSI_TH_NY_MAX];
    double qr[SSI_TH_NH_MAX], qi[SSI_TH_NH_MAX];
} ssi_th_harm;

/*
 * Harmonic balance of the time-domain equations with each element replaced
 * by a complex stiffness, f_e -> N_e delta_e (N = c - i s, the describing
 * function of eq. (25)): solve (i Omega I - A - B diag(N) D) X = F.
 * N = (Re N1, Im N1, Re N2, Im N2, ...), 2 ne entries; N_e = 1 is the
 * linear system.  This shares nothing with the frequency-domain
 * elimination of derive/.  Returns SSI_TH_OK, SSI_TH_EBADMODEL,
 * SSI_TH_EBADPARAM, SSI_TH_ESINGULAR or SSI_TH_ENOMEM.
 */
int ssi_th_harmonic_sys(const ssi_th_sys *s, double omega, const double *N,
                        ssi_th_harm *h);
/* The same for a built-in variant (ssi_th_sys_variant). */
int ssi_th_harmonic(const ssi_model *m, const ssi_real *p, double omega,
                    const double *N, ssi_th_harm *h);

/* Describing function of the element at amplitude a (unit yield): N = c - i s
 * from the generated ssi_gen_df; out = (Re N, Im N). */
void ssi_th_describing(double alpha, double a, double *out);

/* At rest: x = 0, virgin elements. */
void ssi_th_init_rest(const ssi_model *m, ssi_th_init *init);

/*
 * Start on a harmonic state: x(0) = Re X and each element driven once
 * around the loop of amplitude |delta_e| to its phase at tau = 0, so its
 * plastic offset is the one of the steady loop the harmonic motion traces.
 */
void ssi_th_init_harmonic_sys(const ssi_th_sys *s, const ssi_th_harm *h,
                              ssi_th_init *init);
/* The same for a built-in variant. */
void ssi_th_init_harmonic(const ssi_model *m, const ssi_real *p,
                          const ssi_th_harm *h, ssi_th_init *init);

/* What a run found.  Harmonics are q(tau) = Re(Q e^{i Omega tau}) over the
 * last avg_cycles cycles, for q = (Gamma_1..Gamma_nq, delta_1..delta_ne)
 * (building variants: Gamma_x, Gamma_theta, delta_1, delta_2, eqs. (14),
 * (7), so amp[k] = |Q_k| corresponds to A1, A2, A3, A4). */
typedef struct ssi_th_result {
    int nq, ne;
    double qr[SSI_TH_NH_MAX], qi[SSI_TH_NH_MAX];
    double amp[SSI_TH_NH_MAX];
    double peak[SSI_TH_NE_MAX]; /* max |delta_e| over the last cycle (true ductility) */
    double half[SSI_TH_NE_MAX]; /* (max - min)/2 of delta_e over the last cycle      */
    double mean[SSI_TH_NE_MAX]; /* mean of delta_e over the last cycle (plastic drift) */
    double change;     /* steady-state measure of the last cycle            */
    /* The state and the elements' plastic offsets at the end of the run,
     * tau = cycles T: a start for ssi_th_run_sys that continues it. */
    double x[SSI_TH_NY_MAX], xp[SSI_TH_NE_MAX];
    int cycles;        /* cycles run                                        */
    long nfev;         /* right-hand side evaluations                       */
    long njev;         /* Jacobian evaluations                              */
    long relocations;  /* segments split at a located reversal              */
    int status;        /* enum ssi_th_status                                */
} ssi_th_result;

/*
 * Integrate y' = A y + B f + Re(F e^{i Omega tau}) from tau = 0 and init
 * until the steady-state criterion holds or max_cycles are run.  The
 * element forces f come from return mapping (ssi_hyst_force) from the
 * states committed at the last segment end, so inside a segment f is the
 * exact force for a monotone element path; reversals of yielding elements
 * inside a segment are located by Hermite interpolation and the segment
 * is split there (o->locate).  init->x is the state at tau = 0 and
 * init->xp the elements' plastic offsets (any state: a perturbed steady
 * state too).  Returns r->status.
 */
int ssi_th_run_sys(const ssi_th_sys *s, double omega, const ssi_th_opts *o,
                   const ssi_th_init *init, ssi_th_result *r);
/* A result holding only status (zeroed otherwise); returns status. */
int ssi_th_fail(ssi_th_result *r, int status);
/* The same for a built-in variant (ssi_th_sys_variant). */
int ssi_th_run(const ssi_model *m, const ssi_real *p, double omega,
               const ssi_th_opts *o, const ssi_th_init *init,
               ssi_th_result *r);

/* ---- the KB side and one verification point (th_kb.c) ----------------- */
/* Natural-parameter continuation of the KB solution (ssi_newton_solve) up
 * an ascending list of frequencies, the branch a slow upward sweep follows.
 * Any model with element kinematics: the built-in variants and the base of
 * a declared model. */
typedef struct ssi_th_kb {
    const ssi_model *m;
    const ssi_real *p;
    double omega;            /* where z is a solution                       */
    ssi_real z[SSI_NZ_MAX];  /* KB unknowns, eq. (21)                        */
    int jumps;               /* folds jumped over so far                    */
} ssi_th_kb;

/* The elastic start (ssi_linear_guess for the building variants,
 * ssi_elastic_guess otherwise: the same linear solution) and Newton at
 * omega0.  Returns an ssi_status. */
int ssi_th_kb_start(ssi_th_kb *k, const ssi_model *m, const ssi_real *p,
                    double omega0);

/*
 * Continue from k->omega up to omega >= k->omega in steps of at most 0.005,
 * halving a failed step up to 12 times.  When a step cannot be made (a fold
 * of the upward branch) the sweep jumps: Newton at the target from the
 * current z scaled by 0.9 ... 0.1 and from the elastic start, the first
 * converged solution with a smaller sum of the element amplitudes (A3 + A4
 * for the building variants) is taken and *jumped set (nullable).  Returns
 * an ssi_status; on failure k is unchanged.
 */
int ssi_th_kb_advance(ssi_th_kb *k, double omega, int *jumped);

/* How the time history starts. */
enum ssi_th_start { SSI_TH_START_KB = 0, SSI_TH_START_REST = 1 };

/*
 * One verification point: the time history of s at omega for the KB
 * solution z of m (eq. (21) unknowns; m's elements are s's, in order).
 * start KB: from the harmonic state of the time-domain equations whose
 * elements carry KB's describing functions at KB's amplitudes |delta_e|
 * (ssi_th_harmonic_sys, ssi_th_init_harmonic_sys); REST: from rest.
 * Returns r->status.
 */
int ssi_th_verify_point_sys(const ssi_th_sys *s, const ssi_model *m,
                            const ssi_real *p, double omega, const ssi_real *z,
                            int start, const ssi_th_opts *o, ssi_th_result *r);
/* The same for a built-in variant (ssi_th_sys_variant). */
int ssi_th_verify_point(const ssi_model *m, const ssi_real *p, double omega,
                        const ssi_real *z, int start, const ssi_th_opts *o,
                        ssi_th_result *r);

#endif
