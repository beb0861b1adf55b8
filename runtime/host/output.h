/*
 * ssi host: output files that never destroy what they should not touch,
 * and the clean-up of an interrupted run.
 *
 * A regular file (or a path that does not exist yet) is replaced
 * atomically: data goes to a temporary in the same directory, which is
 * fsync'd and renamed over the target only when complete.  A symlink is
 * resolved first, so the link stays and its target is replaced.  Anything
 * else (a device, a FIFO, /dev/stdout, /dev/fd/N) is opened and written
 * directly, as a shell redirection would.  path "-" means stdout.
 *
 * On SIGINT or SIGTERM the registered temporaries are removed and the
 * registered children ended, then the process exits with 128 + signal.
 */
#ifndef SSI_OUTPUT_H
#define SSI_OUTPUT_H

#include <stdio.h>
#include <sys/types.h>

#define SSI_OUT_PATH_MAX 4096

typedef struct ssi_out {
    FILE *fp;
    char path[SSI_OUT_PATH_MAX];   /* as given, for messages              */
    char target[SSI_OUT_PATH_MAX]; /* path with symlinks resolved         */
    char tmp[SSI_OUT_PATH_MAX];    /* temporary; "" when written directly */
    int is_stdout;
    int direct;                    /* no temporary: written in place      */
    int slot;                      /* clean-up slot of tmp, or -1         */
} ssi_out;

/* Opens path (or stdout for "-" or NULL).  Returns 0, or -1 with a one-line
 * message already printed on stderr. */
int ssi_out_open(ssi_out *o, const char *path);
/* Flushes, closes and (atomic mode) renames into place.  Returns 0 or -1
 * with one message naming the path printed; the caller exits 1. */
int ssi_out_commit(ssi_out *o);
/* For an error the caller saw first (ferror on o->fp): prints the one
 * message naming the path, removes the temporary, returns -1. */
int ssi_out_fail(ssi_out *o);
/* Closes and removes the temporary; the target is left untouched. */
void ssi_out_abort(ssi_out *o);

/* One CSV number: x so that it reads back to the same double, or nothing
 * when x is not finite (a field is empty, never "nan"). */
void ssi_csv_num(FILE *fp, double x);

/* End of a command that wrote to stdout: if the writes or the flush
 * failed, one line "PROG: error writing standard output: ..." and exit
 * status 1, else status unchanged. */
int ssi_stdout_finish(const char *prog, int status);

/* ---- clean-up on SIGINT / SIGTERM ----------------------------------------
 * Registered paths are unlinked, then the ones left (directories,
 * emptied by the first pass) removed with rmdir; registered children get SIGTERM and are waited for first, so that none
 * writes a file after it was removed.  The handlers are installed by the
 * first registration.  Slots are ints; -1 means none. */
int ssi_cleanup_add_path(const char *path);
int ssi_cleanup_add_child(pid_t pid);
void ssi_cleanup_drop(int slot);
/* Drops dir and every path below it (a set that was swapped in). */
void ssi_cleanup_drop_under(const char *dir);
/* fork() with the child registered before any signal can arrive; in the
 * child (0 returned) the signals are back to their defaults.  *slot gets
 * the parent's slot to drop once the child is reaped. */
pid_t ssi_cleanup_fork(int *slot);
/* In a forked child before exec: default signal actions, and the child
 * never runs the parent's clean-up. */
void ssi_cleanup_in_child(void);

#endif
