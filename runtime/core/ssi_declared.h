/*
 * ssi core: the model-generic runtime of declared models (derive/models/):
 * inputs and their ranges, constants, named outputs, the elastic initial
 * guess and the Newton solve, for any model of generated/ssi_models.h.
 * Freestanding like the rest of the core.
 */
#ifndef SSI_DECLARED_H
#define SSI_DECLARED_H

#include "ssi_core.h"
#include "ssi_models.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The declared model named name ('-' and '_' alike), or NULL. */
const ssi_dmodel *ssi_dm_find(const char *name);

/* Index of the input whose option name is name ('-' and '_' alike), or -1. */
int ssi_dm_input_index(const ssi_dmodel *m, const char *name);

/* in[m->n_in] = the defaults. */
void ssi_dm_defaults(const ssi_dmodel *m, double *in);

/* Range of input i given the other inputs' values in[] (for ends that refer
 * to another input).  lo/hi and their closedness nullable. */
void ssi_dm_range(const ssi_dmodel *m, const double *in, int i, double *lo,
                  int *lo_closed, double *hi, int *hi_closed);

/* SSI_SUCCESS, or SSI_EBADPARAM with *bad (nullable) the first input out of
 * range or not finite. */
int ssi_dm_validate(const ssi_dmodel *m, const double *in, int *bad);

/* Validate, then p[m->base.np] = the model constants.  SSI_EBADPARAM with
 * *bad = the input index, or *bad = -1 when the inputs are in range but a
 * constant is not finite (an extreme combination). */
int ssi_dm_constants(const ssi_dmodel *m, const double *in, ssi_real *p,
                     int *bad);

/* out[m->nout] = the named outputs at z: moduli and phases of the linear
 * forms, |delta_e|/yield_e for ductilities. */
void ssi_dm_outputs(const ssi_dmodel *m, const ssi_real *z, const ssi_real *p,
                    ssi_real *out);

/* The elastic steady state at omega: every element is elastic at z = 0, so
 * one Newton step from z = 0 on the model's own residual is exact there and
 * is the linear solution whenever no element yields. */
int ssi_dm_elastic_guess(const ssi_dmodel *m, const ssi_real *p,
                         ssi_real omega, ssi_real *z);

#ifdef __cplusplus
}
#endif
#endif
