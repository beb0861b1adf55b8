/*
 * ssi host: the figures of a declared model, `ssi figures --model NAME`
 * (dm_figures.c; the command line is cmd_figures.c's).
 */
#ifndef SSI_DM_FIGURES_H
#define SSI_DM_FIGURES_H

#include "findings.h"
#include "ssi_declared.h"

/* Every panel model m (inputs in[m->n_in], validated) provides what it
 * needs for, into o->outdir with index.html; the others skipped with the
 * reason.  Returns an SSI_EXIT_* status (one line printed on failure). */
int ssi_dm_figures_run(const ssi_dmodel *m, const double *in, const ssi_figures_opts *o,
                       ssi_figures_stats *st);

#endif
