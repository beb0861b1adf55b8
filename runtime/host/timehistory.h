/*
 * ssi host: time histories of the generated time-domain equations (eqs.
 * (1)-(7), ssi_model.td_*) with exact hysteretic elements (hysteresis.h),
 * integrated with GSL odeiv2 to steady state, and the first harmonics, true
 * peaks and KB-consistent harmonic states used to verify the KB solution.
 */
#ifndef SSI_TIMEHISTORY_H
#define SSI_TIMEHISTORY_H

#include "ssi_core.h"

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

/* Initial condition: the state x and the plastic offsets of the elements. */
typedef struct ssi_th_init {
    double x[SSI_NY_MAX];
    double xp[2];
} ssi_th_init;

/* Harmonic (first-harmonic) state: x(tau) = Re(X e^{i Omega tau}). */
typedef struct ssi_th_harm {
    int ny;
    double xr[SSI_NY_MAX], xi[SSI_NY_MAX];
    /* (Gamma_x, Gamma_theta, delta_1, delta_2) as complex amplitudes. */
    double qr[4], qi[4];
} ssi_th_harm;

/*
 * Harmonic balance of the time-domain equations with each element replaced
 * by a complex stiffness, f_i -> N_i delta_i (N = c - i s, the describing
 * function of eq. (25)): solve (i Omega I - A - B diag(N) D) X = g G_a,
 * with A, B, D from td_jac and g the ground-acceleration column of td_rhs.
 * N = (Re N1, Im N1, Re N2, Im N2); N = (1, 0, 1, 0) is the linear system.
 * This shares nothing with the frequency-domain elimination of derive/.
 * Returns SSI_TH_OK, SSI_TH_EBADMODEL, SSI_TH_ESINGULAR or SSI_TH_ENOMEM.
 */
int ssi_th_harmonic(const ssi_model *m, const ssi_real *p, double omega,
                    const double *N, ssi_th_harm *h);

/* Describing function of the element at amplitude a (unit yield): N = c - i s
 * from the generated ssi_gen_df; out = (Re N, Im N). */
void ssi_th_describing(double alpha, double a, double *out);

/* At rest: x = 0, virgin elements. */
void ssi_th_init_rest(const ssi_model *m, ssi_th_init *init);

/*
 * Start on a harmonic state: x(0) = Re X and each element driven once
 * around the loop of amplitude |delta_i| to its phase at tau = 0, so its
 * plastic offset is the one of the steady loop the harmonic motion traces.
 */
void ssi_th_init_harmonic(const ssi_model *m, const ssi_real *p,
                          const ssi_th_harm *h, ssi_th_init *init);

/* What a run found.  Harmonics are q(tau) = Re(Q e^{i Omega tau}) over the
 * last avg_cycles cycles, for q = Gamma_x, Gamma_theta, delta_1, delta_2
 * (eqs. (14), (7)); amp[k] = |Q_k| corresponds to A1, A2, A3, A4. */
typedef struct ssi_th_result {
    double qr[4], qi[4];
    double amp[4];
    double peak[2];    /* max |delta_i| over the last cycle (true ductility) */
    double half[2];    /* (max - min)/2 of delta_i over the last cycle      */
    double mean[2];    /* mean of delta_i over the last cycle (plastic drift) */
    double change;     /* steady-state measure of the last cycle            */
    int cycles;        /* cycles run                                        */
    long nfev;         /* right-hand side evaluations                       */
    long njev;         /* Jacobian evaluations                              */
    long relocations;  /* segments split at a located reversal              */
    int status;        /* enum ssi_th_status                                */
} ssi_th_result;

/*
 * Integrate x' = td_rhs(x, G_a cos(Omega tau), f(x)) from tau = 0 and
 * init until the steady-state criterion holds or max_cycles are run.  The
 * element forces f come from return mapping (ssi_hyst_force) from the
 * states committed at the last segment end, so inside a segment f is the
 * exact force for a monotone element path; reversals of yielding elements
 * inside a segment are located by Hermite interpolation and the segment
 * is split there (o->locate).  Returns r->status.
 */
int ssi_th_run(const ssi_model *m, const ssi_real *p, double omega,
               const ssi_th_opts *o, const ssi_th_init *init,
               ssi_th_result *r);

/* ---- the KB side and one verification point ---------------------------- */
/* Natural-parameter continuation of the KB solution (ssi_newton_solve) up
 * an ascending list of frequencies, the branch a slow upward sweep follows. */
typedef struct ssi_th_kb {
    const ssi_model *m;
    const ssi_real *p;
    double omega;            /* where z is a solution                       */
    ssi_real z[SSI_NZ_MAX];  /* KB unknowns, eq. (21)                        */
    int jumps;               /* folds jumped over so far                    */
} ssi_th_kb;

/* Linear guess and Newton at omega0 (building models, nz == 4).  Returns
 * an ssi_status. */
int ssi_th_kb_start(ssi_th_kb *k, const ssi_model *m, const ssi_real *p,
                    double omega0);

/*
 * Continue from k->omega up to omega >= k->omega in steps of at most 0.005,
 * halving a failed step up to 12 times.  When a step cannot be made (a fold
 * of the upward branch) the sweep jumps: Newton at the target from the
 * current z scaled by 0.9 ... 0.1 and from the linear guess, the first
 * converged solution with a smaller A3 + A4 is taken and *jumped set
 * (nullable).  Returns an ssi_status; on failure k is unchanged.
 */
int ssi_th_kb_advance(ssi_th_kb *k, double omega, int *jumped);

/* How the time history starts. */
enum ssi_th_start { SSI_TH_START_KB = 0, SSI_TH_START_REST = 1 };

/*
 * One verification point: the time history at omega for the KB solution z
 * (eq. (21) unknowns).  start KB: from the harmonic state of the time-domain
 * equations whose elements carry KB's describing functions at A3, A4
 * (ssi_th_harmonic, ssi_th_init_harmonic); REST: from rest.  Returns
 * r->status.
 */
int ssi_th_verify_point(const ssi_model *m, const ssi_real *p, double omega,
                        const ssi_real *z, int start, const ssi_th_opts *o,
                        ssi_th_result *r);

#endif
