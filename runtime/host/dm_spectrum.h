/*
 * ssi host: `ssi spectrum --model NAME --grid a:b:n` for any declared model
 * (dm_spectrum.c), and its sweep, which `ssi study --model` reuses.
 */
#ifndef SSI_DM_SPECTRUM_H
#define SSI_DM_SPECTRUM_H

#include <stdio.h>

#include "hb_point.h"
#include "spectrum.h"

/* The command; returns its exit status (options.h). */
int ssi_dm_cmd_spectrum(const char *model, int argc, char **argv);

/* Columns of the sweep rows: omega,<named outputs>,status (H = 1), or
 * ssi_hb_csv_header's (H > 1; tail: with the tail column, for a w->tail
 * sweep). */
void ssi_dm_sweep_header(FILE *fp, const ssi_dmodel *m, int H, int tail);

typedef struct ssi_dm_sweep_sum {
    int failures;      /* rows that failed                     */
    int first;         /* ssi_status of the first of them      */
    double wfail;      /* its frequency                        */
    int truncated;     /* H > 1: solved rows that
                          ssi_hb_point_truncated               */
    int unsettled;     /* w->tail: solved rows whose tail did not
                          settle (ssi_hb_point_unsettled)      */
} ssi_dm_sweep_sum;

/* The KB steady state of m (constants p) swept up grid g (a fold jumped
 * to the lower branch, timehistory.h's KB sweep), one row per frequency,
 * each after the text key ("" for none); H > 1: each row by harmonic
 * balance from its KB solution in workspace w (unused for H = 1).
 * Returns nonzero on an output error. */
int ssi_dm_sweep(FILE *fp, const char *key, const ssi_dmodel *m, const ssi_real *p,
                 const ssi_grid *g, int H, int odd, ssi_hb_host *w, ssi_dm_sweep_sum *sum);

#endif
