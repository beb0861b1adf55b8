/*
 * ssi host: the command line of declared models (derive/models/).  With
 * --model NAME, a subcommand takes that model's own inputs as options,
 * named, defaulted and ranged by its model file.
 */
#ifndef SSI_DECLARED_CLI_H
#define SSI_DECLARED_CLI_H

#include "ssi_declared.h"

/* The NAME of a --model NAME (or --model=NAME) in argv, else NULL. */
const char *ssi_dm_cli_model_arg(int argc, char **argv);

/* `ssi solve --model NAME --omega W [--INPUT VALUE ...]`: the model's
 * named outputs at W, continued up from the quasi-static end.  Returns the
 * exit status (stdout is flushed by the caller). */
int ssi_dm_cmd_solve(const char *model, int argc, char **argv);

/* `ssi peak --model NAME [--omega-min A] [--omega-max B] [--INPUT V ...]`:
 * the peak ductility of every element over [A, B] (mu_e = max |delta_e|/
 * yield_e along the continuation curve, from the generated kinematics). */
int ssi_dm_cmd_peak(const char *model, int argc, char **argv);

/* Continuation of `ssi solve` (ssi.c), for any model. */
int ssi_solve_continuation(const ssi_model *m, const ssi_real *p, double omega,
                           ssi_real *z, double *reached, int *halvings_out);

#endif
