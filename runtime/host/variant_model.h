/*
 * ssi host: the declared model (derive/models/) behind a built-in variant
 * (paper, rotary, rigid), for the commands that take --variant and add a
 * declared-model computation (harmonic balance).
 */
#ifndef SSI_VARIANT_MODEL_H
#define SSI_VARIANT_MODEL_H

#include "options.h"
#include "ssi_declared.h"

/* The declared model named like the selected variant, din[dm->n_in] its
 * defaults overridden by the variant's inputs of the same option name and
 * p[dm->base.np] its constants.  Returns 0, or -1 when no declared model
 * has that name or its constants are not finite. */
int ssi_variant_declared(const ssi_cli_model *mo, const ssi_dmodel **dm, double *din,
                         ssi_real *p);

#endif
