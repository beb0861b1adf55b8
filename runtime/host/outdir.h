/*
 * ssi host: an output directory replaced as one set (`ssi figures --out
 * DIR`).  The new files are built in a sibling temporary directory and
 * swapped in only when complete, so an interrupted or failed run leaves
 * the old set whole and never a mix of two runs that looks complete.
 */
#ifndef SSI_OUTDIR_H
#define SSI_OUTDIR_H

#include "output.h"

typedef struct ssi_outdir {
    char dir[SSI_OUT_PATH_MAX];   /* DIR, symlinks resolved when it exists */
    char tmp[SSI_OUT_PATH_MAX];   /* where the new set is built            */
    int existed;                  /* DIR was there before the run          */
    int inside;                   /* tmp is inside DIR (parent read-only)  */
    int slot;                     /* clean-up slot of tmp                  */
} ssi_outdir;

/* Creates DIR's parents and the temporary directory (registered for
 * clean-up on SIGINT/SIGTERM).  Returns 0, or -1 with errno set and
 * nothing printed (the caller words the bad-input message). */
int ssi_outdir_open(ssi_outdir *d, const char *dir);
/* Puts a file written into d->tmp on the clean-up list (an interrupted
 * run removes it with the temporary directory). */
void ssi_outdir_track(const char *path);
/* Swaps the complete set in.  When DIR holds only files of the new set's
 * names it is exchanged atomically (renameat2); otherwise (files of the
 * user's own, or no renameat2) the files are moved in one by one with
 * index.html removed first and put back last, so a partial move never
 * looks complete.  Returns 0, or -1 with one message printed. */
int ssi_outdir_commit(ssi_outdir *d, const char *index_name);
/* Removes the temporary directory and everything in it; DIR untouched. */
void ssi_outdir_abort(ssi_outdir *d);

#endif
