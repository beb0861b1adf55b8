/*
 * ssi host: the engine of `ssi study`: the case grid spanned by several
 * --vary options, --shard k/N slices of it, and an OpenMP runner that
 * computes cases on all cores and emits them in case order through a
 * bounded reorder window (output independent of the thread count).
 */
#ifndef SSI_STUDY_H
#define SSI_STUDY_H

#include <stddef.h>

#include "options.h"
#include "spectrum.h"

/* At most this many --vary options, and this many cases in one study. */
#define SSI_STUDY_MAX_VARY 8
#define SSI_STUDY_MAX_CASES 1000000000000L

/* The grid: the Cartesian product of the varied inputs.  Case c has digit
 * idx[i] for vary i in mixed radix with the last --vary fastest, so the
 * cases run like nested loops in the order the options were given. */
typedef struct ssi_study {
    int nvary;
    ssi_vary vary[SSI_STUDY_MAX_VARY];
    long count[SSI_STUDY_MAX_VARY];
    long ncases;
} ssi_study;

/* Empty study: one case (the base model). */
void ssi_study_init(ssi_study *s);

/* Add a parsed --vary (arg is the option text, for messages).  Fails with
 * one stderr line if the name is varied twice, also given as a plain model
 * option in base, or the grid grows beyond SSI_STUDY_MAX_CASES. */
int ssi_study_add(ssi_study *s, const ssi_vary *v, const char *arg,
                  const ssi_cli_model *base);

/* Digits of case c (0 <= c < ncases) into idx[nvary]. */
void ssi_study_digits(const ssi_study *s, long c, long *idx);

/* Varied values of case c into values[nvary]. */
void ssi_study_values(const ssi_study *s, long c, double *values);

/* Per-case storage for the option text the model points into. */
typedef struct ssi_study_text {
    char t[SSI_STUDY_MAX_VARY][48];
} ssi_study_text;

/*
 * out = base (unfinished) with every varied input set to case c's value,
 * then finished (validated, constants).  out->arg[] points into *text.
 * Returns 0, or -1 after ssi_opt_model_finish's one-line message (e.g.
 * ebar >= omega-theta for this combination).  Reentrant.
 */
int ssi_study_case_model(const ssi_study *s, long c,
                         const ssi_cli_model *base, ssi_cli_model *out,
                         ssi_study_text *text);

/* --shard k/N: this run does the cases c with c % N == k - 1. */
typedef struct ssi_shard {
    long k, n;            /* 1 <= k <= n                                  */
} ssi_shard;

/* "k/N" with integers 1 <= k <= N <= 1000000.  One line and -1 on error. */
int ssi_parse_shard(const char *opt, const char *arg, ssi_shard *sh);
/* Cases of the shard, and the global case number of its j-th case. */
long ssi_shard_size(const ssi_shard *sh, long ncases);
long ssi_shard_case(const ssi_shard *sh, long j);

/*
 * Ordered parallel runner.  work(j) computes item j (0 <= j < count) into a
 * malloc'd buffer (*buf, *len; NULL/0 allowed) and returns a status that is
 * handed to sink with it; work may run on any thread, concurrently.
 * sink(j) is called for j = 0, 1, 2, ... in order, one at a time; a nonzero
 * return stops the run.  At most `window` items are computed ahead of the
 * last one emitted, so memory is bounded by window buffers whatever count
 * is.  threads <= 0 means the OpenMP default (all cores).  Returns 0, or
 * the sink's nonzero value.
 */
typedef int (*ssi_study_work_fn)(long j, char **buf, size_t *len, void *user);
typedef int (*ssi_study_sink_fn)(long j, int status, const char *buf,
                                 size_t len, void *user);
int ssi_study_run(long count, int window, int threads,
                  ssi_study_work_fn work, ssi_study_sink_fn sink, void *user);

/* Threads the runner uses for threads <= 0 (1 without OpenMP). */
int ssi_study_default_threads(void);

/* Counts the workers add to while the runner runs (harmonic balance's
 * truncated rows out of all rows, for one warning after the output). */
typedef struct ssi_study_tally {
    long flagged, rows;
} ssi_study_tally;
/* Adds flagged of rows to t, atomically. */
void ssi_study_tally_add(ssi_study_tally *t, long flagged, long rows);

#endif
