/*
 * The ABI of a declared model: what ssi-derive emits for each file in
 * derive/models/ and what the core and host tools read.  A declared model
 * embeds the ssi_model the Newton and continuation solvers take, and adds
 * its input table, constants, element kinematics, named outputs, check
 * points and the uneliminated time-domain matrices (for independent tests).
 * Depends on generated/ssi_gen.h only.
 */
#ifndef SSI_DMODEL_H
#define SSI_DMODEL_H

#include "ssi_gen.h" /* ssi_model.h (the ABI) and the laws' generated describing functions */

#ifdef __cplusplus
extern "C" {
#endif

/* Kinds of named outputs. */
enum ssi_output_kind {
    SSI_OUT_AMP = 0,       /* modulus of a linear form in the DOFs     */
    SSI_OUT_PHASE = 1,     /* its argument, atan2(im, re)              */
    SSI_OUT_DUCTILITY = 2  /* |delta_e|/yield_e of an element          */
};

/* Hysteretic laws (the law table of derive/reduce.cpp). */
enum ssi_law {
    SSI_LAW_BILINEAR = 0   /* bilinear(alpha): eq. (6), unit yield          */
};

typedef struct ssi_output_spec {
    const char *name;
    const char *doc;
    int kind;              /* enum ssi_output_kind                     */
    int index;             /* form index (amp, phase) or element index */
} ssi_output_spec;

typedef struct ssi_dmodel {
    /* nz = 2 ns unknowns z = (Re Gamma_1, Im Gamma_1, ...); sigma() gives
     * the nsigma per-frequency coefficients (H, G, C: see coef_layout) and
     * residual_sg() the averaged residual on them. */
    ssi_model base;
    const char *source;                  /* the model file             */
    int n_in;
    const ssi_input_spec *inputs;
    /* in[n_in] (validated by the caller) -> p[np]: the inputs, then the
     * constants in declaration order.  The caller checks p for finiteness. */
    void (*constants)(const double *in, ssi_real *p);
    /* base.ne elements, base.kinematics their deformations delta_e/yield_e. */
    int ns, nf;                          /* structure DOFs, all DOFs          */
    const char *const *dof_names;        /* nf, declaration order             */
    const int *structure;                /* ns indices into dof_names         */
    const char *const *element_names;    /* base.ne                           */
    int nforms;
    /* w[2 nforms] = the amp/phase outputs' linear forms (re, im). */
    void (*forms)(const ssi_real *z, const ssi_real *p, ssi_real *w);
    int nout;
    const ssi_output_spec *outputs;
    /* Uneliminated system, rows divided by the equation scales:
     *   M q'' + C q' + K q + G0 g + G1 g' + G2 g'' + E R = 0,
     * g'' = acc cos(Omega tau), R_e = ky_e f_e with f_e the unit law of
     * delta_e/yield_e = D_e . q.  M, C, K: nf x nf; G0..G2: nf; E: nf x ne;
     * D: ne x nf; ky: ne; scale: nf (DOF = scale * Gamma; 0 where
     * eliminated).  Every output nullable. */
    void (*td_matrices)(const ssi_real *p, ssi_real *M, ssi_real *C,
                        ssi_real *K, ssi_real *G0, ssi_real *G1, ssi_real *G2,
                        ssi_real *E, ssi_real *D, ssi_real *ky,
                        ssi_real *scale, ssi_real *acc);
    /* The hysteretic law of each element (enum ssi_law; base.ne entries;
     * NULL when base.ne == 0), for dispatch without names; law_names and
     * law_args below give its name and argument. */
    const int *laws;
    /* Check points of the model file: n_check full input vectors. */
    int n_check;
    const char *const *check_names;
    const double *checks;                /* n_check x n_in                   */
    /* The model this one reduces to at reduce_in (full input vector), or
     * NULL; the inputs of that model take the values of the same name. */
    const char *reduces_to;
    const double *reduce_in;
    /* Element laws, for the time-domain elements: law_names[base.ne] names
     * each element's law (a row of the law table of derive/reduce.cpp, e.g.
     * "bilinear"), law_args(p, a) gives a[base.ne], the argument of each
     * (bilinear(alpha): the post-yield stiffness ratio alpha).  NULL when
     * base.ne == 0. */
    const char *const *law_names;
    void (*law_args)(const ssi_real *p, ssi_real *a);
    /* massless[nf]: 1 where the dof line says `massless`.  Such a DOF has
     * no inertia of its own: ssi-derive checks (exactly, at a generic
     * point) that its column of M is a combination of the other DOFs'
     * columns, so each one lowers the rank of M by one at every input. */
    const int *massless;
    /* The model file's sigma lines: nsigmas real functions of Omega read
     * off H (the paper's sigma_1..4 of eqs. (9)-(10) for the single-storey
     * buildings).  sigmas(omega, p, s) gives s[nsigmas]; 0 and NULL where
     * the model declares none. */
    int nsigmas;
    const char *const *sigma_names;
    const char *const *sigma_docs;
    void (*sigmas)(ssi_real omega, const ssi_real *p, ssi_real *s);
} ssi_dmodel;

/* Layout of the nsigma = 2 (ns^2 + ns + ns ne) coefficients (ne = base.ne): complex
 * H (ns x ns, row-major), G (ns), C (ns x base.ne, row-major), each as (re, im):
 *   E_i = sum_j H_ij Gamma_j + G_i + sum_e C_ie N_e(Q_e) (delta_e/yield_e). */
#define SSI_DM_H(m, i, j) (2 * ((i) * (m)->ns + (j)))
#define SSI_DM_G(m, i) (2 * ((m)->ns * (m)->ns + (i)))
#define SSI_DM_C(m, i, e) (2 * ((m)->ns * (m)->ns + (m)->ns + (i) * (m)->base.ne + (e)))

#ifdef __cplusplus
}
#endif
#endif
