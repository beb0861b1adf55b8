/*
 * ssi host: the options of `ssi study` that do not depend on the model
 * (what is computed, the spectrum grid or peak range, shards, threads,
 * output, harmonic balance), parsed the same way for the built-in variants
 * (cmd_study.c) and the declared models (dm_study.c).  --vary, which names
 * a model's inputs, is each path's own.
 */
#ifndef SSI_STUDY_OPTS_H
#define SSI_STUDY_OPTS_H

#include <getopt.h>

#include "spectrum.h"
#include "study.h"

enum { SSI_STUDY_PEAK, SSI_STUDY_SPECTRUM };

/* Option k of the table is getopt code base + k; SSI_STUDY_OPT_VARY is
 * the caller's. */
enum {
    SSI_STUDY_OPT_VARY, SSI_STUDY_OPT_WHAT, SSI_STUDY_OPT_GRID, SSI_STUDY_OPT_OMIN,
    SSI_STUDY_OPT_OMAX, SSI_STUDY_OPT_SHARD, SSI_STUDY_OPT_HARM, SSI_STUDY_OPT_ODD,
    SSI_STUDY_OPT_OUTPUT, SSI_STUDY_OPT_PARTIAL, SSI_STUDY_OPT_THREADS, SSI_STUDY_OPT_WINDOW,
    SSI_STUDY_OPT_TAIL, SSI_STUDY_OPT_AUTO_TAIL, SSI_STUDY_NOPT
};

typedef struct ssi_study_opts {
    int what;                     /* SSI_STUDY_PEAK or SSI_STUDY_SPECTRUM    */
    int have_grid;
    const char *grid_arg;
    ssi_grid grid;
    double omega_min, omega_max;
    const char *omin_arg, *omax_arg;
    int have_shard;
    ssi_shard shard;
    const char *output;
    int allow_partial;
    long threads, window;         /* 0: the defaults                         */
    long harmonics;               /* > 1: harmonic balance                   */
    int odd;
    int tail;                     /* the slaved tail: SSI_HB_TAIL_* (hb_point.h,
                                     docs/hb-tail.md)                        */
} ssi_study_opts;

/* Defaults: peak over [SSI_SPEC_OMEGA_MIN, SSI_SPEC_OMEGA_MAX], stdout, KB. */
void ssi_study_opts_init(ssi_study_opts *o);

/* opts[SSI_STUDY_NOPT + 1]: the table, codes base + k, then a terminator. */
void ssi_study_longopts(struct option *opts, int base);

/* Option k (not --vary) with its argument: 0, or SSI_EXIT_USAGE after one
 * line naming option, value and range. */
int ssi_study_opt(int k, const char *arg, ssi_study_opts *o);

/* After all options: --odd and --tail need --harmonics, --grid only with spectrum
 * and not with an Omega range, omega-min < omega-max.  0, or
 * SSI_EXIT_USAGE after one line. */
int ssi_study_opts_check(const ssi_study_opts *o);

/* Cases this run computes (its shard, or all ncases), and the global case
 * number of its j-th. */
long ssi_study_opts_count(const ssi_study_opts *o, long ncases);
long ssi_study_opts_case(const ssi_study_opts *o, long j);

#endif
