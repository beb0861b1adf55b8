/*
 * The built-in variants' part of the model ABI (paper, rotary, rigid):
 * the compile-time maxima that size workspaces of any model, and the
 * parameter layout that runtime/core/params.c fills and the generated
 * variants (generated/ssi_gen_*.c) read.  generated/ssi_gen.h includes
 * it; the scalar type and the model interface are in ssi_model.h.
 */
#ifndef SSI_PARAMS_H
#define SSI_PARAMS_H
#include "ssi_model.h"

/* Largest unknown and time-domain state counts of any model (size caller
 * workspaces with these). */
#ifndef SSI_NZ_MAX
/* Unknowns the core's workspaces hold: 8 is two structure DOFs per storey
 * of a two-storey model; a firmware that embeds a one-storey model
 * compiles with -DSSI_NZ_MAX=4 (embedded/CMakeLists.txt) for its stack. */
#define SSI_NZ_MAX 8
#endif
#define SSI_NY_MAX 8
#define SSI_NSIGMA_MAX 4

/*
 * Model constants of the building models, nondimensional in the units
 * M1 = 1, w_x = 1, R = 1 (mass of the floor, rigid-base translational
 * frequency, footing radius).  runtime/core/params.c fills them from
 * Table 1's inputs; see docs/model.md.
 */
enum ssi_param {
    SSI_P_H1,          /* h1/R                                            */
    SSI_P_J1,          /* polar moment of inertia of the floor, J1        */
    SSI_P_I1,          /* floor's own rotary inertia I1 (rotary variant)  */
    SSI_P_KV,          /* foundation horizontal stiffness K_v             */
    SSI_P_CV,          /* foundation horizontal dashpot C_v               */
    SSI_P_KPHI,        /* foundation rocking stiffness K_phi              */
    SSI_P_CPHI,        /* foundation rocking dashpot C_phi                */
    SSI_P_KTHETA,      /* foundation torsional stiffness K_theta          */
    SSI_P_CTHETA,      /* foundation torsional dashpot C_theta            */
    SSI_P_ZETA_X,      /* zeta_x, eq. (11)                                */
    SSI_P_ZETA_THETA,  /* zeta_theta, eq. (11)                            */
    SSI_P_OMEGA_THETA, /* Omega_theta = w_theta/w_x = beta_2, eq. (17)    */
    SSI_P_ETA,         /* unbalanced stiffness factor eta, eq. (27)       */
    SSI_P_ALPHA,       /* bilinear coefficient alpha                      */
    SSI_P_GA,          /* G_a = u_g/(delta_y w_x^2)                       */
    SSI_NP
};

#endif /* SSI_PARAMS_H */
