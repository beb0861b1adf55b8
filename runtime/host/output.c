/*
 * ssi host: all-or-nothing output files (see output.h): write to
 * "<path>.tmp.<pid>", then fflush/fsync/rename on commit.
 */
#define _POSIX_C_SOURCE 200809L
#include "output.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

int ssi_out_open(ssi_out *o, const char *path)
{
    memset(o, 0, sizeof *o);
    if (path == NULL || strcmp(path, "-") == 0) {
        o->fp = stdout;
        o->is_stdout = 1;
        return 0;
    }
    if (strlen(path) + 32 > sizeof o->tmp) {
        fprintf(stderr, "ssi: --output: path too long: '%s'\n", path);
        return -1;
    }
    strcpy(o->path, path);
    snprintf(o->tmp, sizeof o->tmp, "%s.tmp.%ld", path, (long)getpid());
    o->fp = fopen(o->tmp, "w");
    if (o->fp == NULL) {
        fprintf(stderr, "ssi: cannot write '%s': %s\n", o->tmp, strerror(errno));
        return -1;
    }
    return 0;
}

int ssi_out_commit(ssi_out *o)
{
    if (o->is_stdout)
        return fflush(stdout) == 0 ? 0 : -1;
    if (fflush(o->fp) != 0 || ferror(o->fp) || fsync(fileno(o->fp)) != 0) {
        fprintf(stderr, "ssi: write error on '%s': %s\n", o->tmp, strerror(errno));
        ssi_out_abort(o);
        return -1;
    }
    if (fclose(o->fp) != 0) {
        o->fp = NULL;
        fprintf(stderr, "ssi: write error on '%s': %s\n", o->tmp, strerror(errno));
        remove(o->tmp);
        return -1;
    }
    o->fp = NULL;
    if (rename(o->tmp, o->path) != 0) {
        fprintf(stderr, "ssi: cannot rename '%s' to '%s': %s\n", o->tmp, o->path,
                strerror(errno));
        remove(o->tmp);
        return -1;
    }
    return 0;
}

void ssi_out_abort(ssi_out *o)
{
    if (o->is_stdout || o->fp == NULL)
        return;
    fclose(o->fp);
    o->fp = NULL;
    remove(o->tmp);
}
