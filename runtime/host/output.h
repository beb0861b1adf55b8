/*
 * ssi host: all-or-nothing output files.  Data goes to a temporary next to
 * the target and is renamed over it only when complete, so a failed run
 * never leaves a half-written file.  path "-" means stdout.
 */
#ifndef SSI_OUTPUT_H
#define SSI_OUTPUT_H

#include <stdio.h>

typedef struct ssi_out {
    FILE *fp;
    char path[4096];
    char tmp[4096];
    int is_stdout;
} ssi_out;

/* Opens path (or stdout for "-" or NULL).  Returns 0, or -1 with a one-line
 * message already printed on stderr. */
int ssi_out_open(ssi_out *o, const char *path);
/* Flushes, closes and renames into place.  Returns 0 or -1 (message printed). */
int ssi_out_commit(ssi_out *o);
/* Closes and removes the temporary; the target is left untouched. */
void ssi_out_abort(ssi_out *o);

#endif
