/*
 * ssi core: the freestanding solver around the generated model code.
 * Exports the status codes, the parameter set (Table 1 inputs -> model
 * constants, through the model file), response amplitudes and the damped
 * Newton solver.  Depends on <math.h> and generated/ssi_gen.h only.
 */
#ifndef SSI_CORE_H
#define SSI_CORE_H

#include "ssi_gen.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes: 0 is success, SSI_CONTINUE is the non-error "keep iterating". */
enum ssi_status {
    SSI_SUCCESS = 0,       /* converged / valid                                 */
    SSI_CONTINUE = 1,      /* iteration not finished yet (not an error)         */
    SSI_EBADPARAM = 2,     /* a parameter is outside its valid range or not finite */
    SSI_ESINGULAR = 3,     /* the Jacobian is singular to working precision     */
    SSI_EMAXITER = 4,      /* iteration limit reached without convergence       */
    SSI_ENOPROG = 5,       /* line search could not reduce the residual         */
    SSI_ENONFINITE = 6,    /* residual or iterate became NaN or infinite        */
    SSI_EBADMODEL = 7,     /* model struct unusable (sizes, missing function)    */
    SSI_ESTEP = 8          /* continuation step size underflow                  */
};

/* One-sentence description of a status code; never NULL. */
const char *ssi_strerror(int status);
/* Short machine-readable name ("ok", "no_convergence", ...); never NULL. */
const char *ssi_status_name(int status);

/* Which parameter failed validation (for messages): index into this list. */
enum ssi_input_id {
    SSI_IN_H_RATIO, SSI_IN_CHI, SSI_IN_NU, SSI_IN_DENSITY_RATIO, SSI_IN_EBAR,
    SSI_IN_OMEGA_THETA, SSI_IN_ZETA_X, SSI_IN_ZETA_THETA, SSI_IN_ALPHA,
    SSI_IN_GA, SSI_IN_GYRATION_RATIO, SSI_IN_FLOOR_GYRATION_RATIO,
    SSI_IN_COUNT
};

/* Table 1's nondimensional inputs (the `ssi` model options). */
typedef struct ssi_inputs {
    double h_ratio;              /* h1/R                         default 4      */
    double chi;                  /* 2 pi V_s/(h1 w_x)            default 100    */
    double nu;                   /* soil Poisson ratio           default 0.33   */
    double density_ratio;        /* M1/(pi R^2 h1 rho)           default 0.15   */
    double ebar;                 /* e'/r, eq. (27)               default 0.2    */
    double omega_theta;          /* w_theta/w_x                  default 1      */
    double zeta_x;               /* eq. (11)                     default 0.05   */
    double zeta_theta;           /* eq. (11)                     default 0.05   */
    double alpha;                /* bilinear coefficient         default 0.1    */
    double ga;                   /* u_g/(delta_y w_x^2)          default 1      */
    double gyration_ratio;       /* r/R, J1 = M1 r^2             default 1/sqrt2*/
    double floor_gyration_ratio; /* I1 = M1 (ratio R)^2, rotary  default 0.5    */
} ssi_inputs;

/* Fill with the defaults above. */
void ssi_inputs_default(ssi_inputs *in);

/* The field of input id (enum ssi_input_id), NULL for an unknown id: the
 * one map from ids to fields, so that callers loop over ids. */
double *ssi_inputs_at(ssi_inputs *in, int id);

/* Valid range of one input, for error messages: lo/hi and whether each end
 * is included (every output nullable; unbounded ends are HUGE_VAL).  For
 * ebar the upper bound is omega_theta, which validate checks; hi is
 * HUGE_VAL here.  Returns the option name ("h-ratio", ...), NULL for an
 * unknown id. */
const char *ssi_input_range(int id, double *lo, int *lo_closed, double *hi,
                            int *hi_closed);

/* Validate; on failure returns SSI_EBADPARAM and sets *bad to the id of the
 * first offending input (bad nullable). */
int ssi_inputs_validate(const ssi_inputs *in, int *bad);

/* Inputs -> model constants p[SSI_NP] for the building model m.  Validates
 * first.  The constants come from m's model file (m->source, generated
 * from derive/models/<name>.model): the core holds no model physics.  A
 * constant of p[] that the file lacks (I1 in paper) is 0, because the
 * variant does not read it.  SSI_EBADMODEL if m has no model file. */
int ssi_constants(const ssi_model *m, const ssi_inputs *in, ssi_real *p);

/* Response quantities of a building model from the production unknowns
 * z = (A1 cos Phi1, A1 sin Phi1, A2 cos Phi2, A2 sin Phi2):
 * out = (A1, Phi1, A2, Phi2, A3, A4), eqs. (21)-(23), with A3, A4 from the
 * model's kinematics (NAN when m has not exactly two elements). */
void ssi_response(const ssi_model *m, const ssi_real *p, const ssi_real *z,
                  ssi_real *out);

/* Inverse map (A1, Phi1, A2, Phi2) -> z. */
void ssi_polar_to_z(const ssi_real *y, ssi_real *z);

/* 1 when m is a built-in variant of generated/ssi_gen.h (its p[] has the
 * layout of enum ssi_param), else 0: told by its parameter table, not by
 * np, which a declared model may share. */
int ssi_model_is_builtin(const ssi_model *m);

/* Initial guess: the linear (alpha = 1) solution at omega.  The residual is
 * affine in z at alpha = 1, so one LU solve of the model's own residual
 * from z = 0 gives it exactly.  Requires a built-in variant with nz == 4. */
int ssi_linear_guess(const ssi_model *m, const ssi_real *p, ssi_real omega,
                     ssi_real *z);

/* Initial guess for any model whose elements are elastic at z = 0: one
 * Newton step from z = 0 on the model's residual, which is the elastic
 * steady state (exact while no element yields).  nz <= SSI_NZ_MAX. */
int ssi_elastic_guess(const ssi_model *m, const ssi_real *p, ssi_real omega,
                      ssi_real *z);

/* ---- damped Newton: INIT / ITERATE / TEST ------------------------------ */
typedef struct ssi_newton {
    const ssi_model *m;
    const ssi_real *p;
    ssi_real omega;
    int n;
    int iter;                          /* iterations taken                  */
    ssi_real z[SSI_NZ_MAX];            /* current iterate                   */
    ssi_real F[SSI_NZ_MAX];            /* residual at z                     */
    ssi_real J[SSI_NZ_MAX * SSI_NZ_MAX];
    ssi_real dz[SSI_NZ_MAX];           /* last step taken                   */
    ssi_real fnorm;                    /* max |F_i| at z                    */
    int have_sg;                       /* sg holds sigma(omega)             */
    ssi_real sg[SSI_NSIGMA_MAX];       /* sigma at omega, computed once     */
    ssi_real fround;                   /* rounding level of F (when stalled) */
    int stalled;                       /* last step did not halve max|F|    */
    ssi_real kappa;                    /* |F(z+dz)|/|dz|^2 of the last full
                                        * step, 0 if none (step test)       */
    int kappa_age;                     /* solves since kappa was measured   */
    int regime;                        /* yielding elements where measured  */
} ssi_newton;

int ssi_newton_init(ssi_newton *s, const ssi_model *m, const ssi_real *p,
                    ssi_real omega, const ssi_real *z0);
/* One damped step (Newton direction by LU with partial pivoting, then
 * backtracking on |F|^2). */
int ssi_newton_iterate(ssi_newton *s);
/* SSI_SUCCESS when fnorm <= ftol, or when the last step stalled (did not
 * halve max|F|) below fround, the rounding level of the residual's terms,
 * 64 eps max_i(|F_i| + sum_j |J_ij z_j|): ftol is absolute (units of the
 * yield force), and this keeps every scale of the forcing and unknowns
 * solvable.  Else SSI_CONTINUE. */
int ssi_newton_test(const ssi_newton *s, ssi_real ftol);
/* init + up to max_iter iterate/test.  z is in/out: on return it holds the
 * last accepted iterate, also on error.  *iters nullable.  Success means
 * the test above held for F evaluated at the returned z; a last Newton
 * step that the measured quadratic model expects to converge is checked by
 * F alone, without J (see newton.c). */
int ssi_newton_solve(const ssi_model *m, const ssi_real *p, ssi_real omega,
                     ssi_real *z, ssi_real ftol, int max_iter, int *iters);
/* Sweeps: the same solve on an initialised s at a new omega and start,
 * keeping model, p and the curvature estimate of earlier solves. */
int ssi_newton_resolve(ssi_newton *s, ssi_real omega, ssi_real *z,
                       ssi_real ftol, int max_iter, int *iters);

/* LU with partial pivoting of an n x n row-major matrix (n <= SSI_NZ_MAX + 1,
 * so continuation can solve its bordered systems),
 * in place; solves A x = b overwriting b.  SSI_ESINGULAR when a pivot is
 * <= n eps max|a_ij|; SSI_EBADPARAM for n out of range or NULL arguments;
 * SSI_ENONFINITE for non-finite entries. */
int ssi_lu_solve(int n, ssi_real *a, ssi_real *b);
/* The same for any n >= 1 with caller-owned scratch rdiag[n] (harmonic
 * balance solves systems of ns (2H + 1) unknowns). */
int ssi_lu_solve_w(int n, ssi_real *a, ssi_real *b, ssi_real *rdiag);

#ifdef __cplusplus
}
#endif
#endif
