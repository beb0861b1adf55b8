/*
 * The model ABI that generated code and the core share: the scalar type
 * ssi_real with its literal and libm macros, and the model struct the
 * Newton and continuation solvers take.  Generated files (generated/ssi_gen.h,
 * generated/ssi_dm_*.c through ssi_dmodel.h) include this header; ssi-derive
 * does not copy it.
 */
#ifndef SSI_MODEL_H
#define SSI_MODEL_H

#include <math.h>

/* Precision: define SSI_SINGLE for a float build (literals and libm calls
 * follow, so -Wdouble-promotion stays clean). */
#ifdef SSI_SINGLE
typedef float ssi_real;
#define SSI_C(x) x##f
#define SSI_SQRT sqrtf
#define SSI_ATAN2 atan2f
#define SSI_SIN sinf
#define SSI_COS cosf
#define SSI_FABS fabsf
#else
typedef double ssi_real;
#define SSI_C(x) x
#define SSI_SQRT sqrt
#define SSI_ATAN2 atan2
#define SSI_SIN sin
#define SSI_COS cos
#define SSI_FABS fabs
#endif

#define SSI_PI SSI_C(3.14159265358979323846)

/* One input of a model file: its CLI option, default and valid range.  A
 * range end is the number lo/hi, or, when lo_ref/hi_ref >= 0, the value of
 * that other input (e.g. ebar < omega-theta). */
typedef struct ssi_input_spec {
    const char *name;   /* option name, e.g. "h-ratio"         */
    const char *doc;    /* one line                             */
    double def;
    double lo, hi;      /* +-HUGE_VAL for an infinite end       */
    int lo_ref, hi_ref; /* index of the bounding input, or -1   */
    int lo_closed, hi_closed;
} ssi_input_spec;

/* The physics of a model file that a model's constants come from: its
 * input table and constants(in[n_in]) -> p[np] (the inputs, then the
 * constants in declaration order, named by param_names).  Every declared
 * model has one (generated/ssi_dm_<name>.c); a built-in variant points at
 * the model file of the same name, so the runtime holds no model physics. */
typedef struct ssi_model_source {
    const char *file;                    /* e.g. "derive/models/paper.model" */
    int n_in;
    const ssi_input_spec *inputs;
    int np;
    const char *const *param_names;
    void (*constants)(const double *in, ssi_real *p);
} ssi_model_source;

/*
 * One model variant.  All arrays are flat; matrices are row-major.
 * Nullable outputs are skipped when NULL.
 */
typedef struct ssi_model {
    const char *name;              /* "paper", "rotary", ...                 */
    const char *description;       /* one line                               */
    int nz;                        /* unknowns                               */
    int np;                        /* parameters read from p[]               */
    int nsigma;                    /* 4 for building models, 0 otherwise     */
    const char *const *z_names;    /* nz names of the unknowns               */
    const char *const *param_names;/* np names, in the order of p[]          */
    /* sigma[nsigma] at omega; dsigma (d sigma/d omega) nullable.
     * NULL when nsigma == 0. */
    void (*sigma)(ssi_real omega, const ssi_real *p, ssi_real *sigma,
                  ssi_real *dsigma);
    /* Production residual F[nz]; J[nz*nz] = dF/dz and dFdomega[nz] nullable. */
    void (*residual)(ssi_real omega, const ssi_real *z, const ssi_real *p,
                     ssi_real *F, ssi_real *J, ssi_real *dFdomega);
    /* The paper's polar form, eqs. (24a-d) with (23), unknowns
     * y = (A1, Phi1, A2, Phi2); NULL where the model has no polar form. */
    void (*residual_polar)(ssi_real omega, const ssi_real *y,
                           const ssi_real *p, ssi_real *F);
    /* Time-domain form of eqs. (1)-(7), first order in the state x[ny]
     * (ny == 0 and NULL functions where the model has none).  tau = w_x t;
     * ug_acc = ground acceleration u_g''(tau)/(delta_y w_x^2); f = (f1, f2)
     * the normalised element forces of eq. (6), R_ix = k_ix delta_y f_i. */
    int ny;
    const char *const *x_names;
    void (*td_rhs)(const ssi_real *x, ssi_real ug_acc, const ssi_real *f,
                   const ssi_real *p, ssi_real *dxdt);
    /* Constant Jacobians: dfdx[ny*ny] = d rhs/dx at fixed f,
     * dfdf[ny*2] = d rhs/d f, ddelta[2*ny] = d delta/dx; each nullable. */
    void (*td_jac)(const ssi_real *p, ssi_real *dfdx, ssi_real *dfdf,
                   ssi_real *ddelta);
    /* delta[2] = element displacements delta_i/delta_y, eq. (7);
     * gam[2] = (Gamma_x, Gamma_theta), eq. (14); gam nullable. */
    void (*td_delta)(const ssi_real *x, const ssi_real *p, ssi_real *delta,
                     ssi_real *gam);
    /* The production residual with sigma[nsigma] (and dsigma, read only
     * when dFdomega is non-NULL) supplied by the caller, so a solve at
     * fixed omega evaluates sigma once; residual == sigma + residual_sg.
     * NULL where the model has no sigma. */
    void (*residual_sg)(ssi_real omega, const ssi_real *sg, const ssi_real *dsg,
                        const ssi_real *z, const ssi_real *p, ssi_real *F,
                        ssi_real *J, ssi_real *dFdomega);
    /* Hysteretic elements (0 and NULL where the model has none) and their
     * kinematics, generated from the model's element deformations:
     * delta[2 ne] = delta_e/delta_y (re, im) at z, Q[ne] = |delta_e/delta_y|^2,
     * dQ[ne * nz] = dQ/dz; each output nullable. */
    int ne;
    void (*kinematics)(const ssi_real *z, const ssi_real *p, ssi_real *delta,
                       ssi_real *Q, ssi_real *dQ);
    /* The model file its constants come from (NULL for the test models,
     * which take p directly). */
    const ssi_model_source *source;
} ssi_model;

#endif
