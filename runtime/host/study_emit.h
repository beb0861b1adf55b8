/*
 * ssi host: the output side of `ssi study`, shared by the built-in variants
 * (cmd_study.c) and the declared models (dm_study.c): cases computed by
 * the ordered runner of study.h and streamed to the output in case order,
 * a progress bar on a terminal, and the closing verdict (exit status, one
 * line for cases that did not converge).
 */
#ifndef SSI_STUDY_EMIT_H
#define SSI_STUDY_EMIT_H

#include <stdio.h>

#include "output.h"
#include "study.h"

typedef struct ssi_study_emit {
    FILE *fp;
    long done, total, failures;
    int first_fail;              /* ssi_status of the first failed case */
    int progress;                /* draw the bar (stderr is a terminal) */
    double last_progress, t_start;
} ssi_study_emit;

/* Compute items 0..count-1 with work (user) on threads threads (<= 0: all
 * cores) at most window ahead (<= 0: 16 per thread) and write their bytes
 * to fp in order; a nonzero work status counts as a failed case.  Returns
 * 0, or nonzero on an output error. */
int ssi_study_stream(long count, int window, int threads, ssi_study_work_fn work, void *user,
                     FILE *fp, ssi_study_emit *e);

/* Commit or discard out after ssi_study_stream returned rc, and report
 * failed cases: the exit status of `ssi study`. */
int ssi_study_finish(ssi_out *out, int rc, const ssi_study_emit *e, int allow_partial);

#endif
