/*
 * ssi host: an output directory replaced as one set (see outdir.h), for
 * `ssi figures --out DIR`.  _GNU_SOURCE for renameat2(RENAME_EXCHANGE),
 * the only way to swap two non-empty directories atomically on Linux;
 * without it the file-by-file move is used.
 */
#define _GNU_SOURCE
#include "outdir.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

/* "a/b" into buf; -1 if it does not fit. */
static int join(char *buf, size_t len, const char *dir, const char *name)
{
    int n = snprintf(buf, len, "%s/%s", dir, name);
    return (n < 0 || (size_t)n >= len) ? -1 : 0;
}

/* mkdir -p; 0 or -1 with errno set. */
static int make_dirs(const char *path)
{
    char buf[SSI_OUT_PATH_MAX];
    size_t i, n = strlen(path);
    struct stat sb;

    if (n + 1 > sizeof buf) {
        errno = ENAMETOOLONG;
        return -1;
    }
    memcpy(buf, path, n + 1);
    for (i = 1; i <= n; ++i) {
        if (buf[i] != '/' && buf[i] != '\0')
            continue;
        buf[i] = '\0';
        if (stat(buf, &sb) != 0) {
            if (mkdir(buf, 0777) != 0 && errno != EEXIST)
                return -1;
        } else if (!S_ISDIR(sb.st_mode)) {
            errno = ENOTDIR;
            return -1;
        }
        if (i < n)
            buf[i] = '/';
    }
    return 0;
}

int ssi_outdir_open(ssi_outdir *d, const char *dir)
{
    char parent[SSI_OUT_PATH_MAX], *slash;
    struct stat sb;
    size_t n;
    int r;

    memset(d, 0, sizeof d[0]);
    d->slot = -1;
    n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/')
        --n;  /* "figs/" names figs: its sibling is "figs.tmp.N" */
    if (n + 64 >= sizeof d->dir) {
        errno = ENAMETOOLONG;
        return -1;
    }
    if (stat(dir, &sb) == 0) {
        if (!S_ISDIR(sb.st_mode)) {
            errno = ENOTDIR;
            return -1;
        }
        /* The set replaces the directory a symlink names, not the link. */
        if (realpath(dir, parent) == NULL)
            return -1;
        if (strlen(parent) + 64 >= sizeof d->dir) {
            errno = ENAMETOOLONG;
            return -1;
        }
        strcpy(d->dir, parent);
        d->existed = 1;
    } else {
        if (errno != ENOENT)
            return -1;
        memcpy(d->dir, dir, n);
        d->dir[n] = '\0';
        strcpy(parent, d->dir);
        slash = strrchr(parent, '/');
        if (slash != NULL && slash != parent) {
            *slash = '\0';
            if (make_dirs(parent) != 0)
                return -1;
        }
    }

    r = snprintf(d->tmp, sizeof d->tmp, "%s.tmp.%ld", d->dir,
                 (long)getpid());
    if (r < 0 || (size_t)r >= sizeof d->tmp) {
        errno = ENAMETOOLONG;
        return -1;
    }
    /* Registered first, so no signal can orphan it. */
    d->slot = ssi_cleanup_add_path(d->tmp);
    if (mkdir(d->tmp, 0777) == 0) {
        if (d->existed)
            (void)chmod(d->tmp, sb.st_mode & 07777);
        return 0;
    }
    /* A writable DIR under a read-only parent (--out ~ with /home
     * root's): build inside DIR and move the files. */
    if (d->existed && (errno == EACCES || errno == EPERM || errno == EROFS)) {
        ssi_cleanup_drop(d->slot);
        if (join(d->tmp, sizeof d->tmp, d->dir, ".ssi-figures.tmp") != 0) {
            errno = ENAMETOOLONG;
            return -1;
        }
        r = (int)strlen(d->tmp);
        snprintf(d->tmp + r, sizeof d->tmp - (size_t)r, ".%ld",
                 (long)getpid());
        d->slot = ssi_cleanup_add_path(d->tmp);
        d->inside = 1;
        if (mkdir(d->tmp, 0777) == 0)
            return 0;
    }
    r = errno;
    ssi_cleanup_drop(d->slot);
    d->slot = -1;
    errno = r;
    return -1;
}

void ssi_outdir_track(const char *path)
{
    /* Full registry: the run goes on; an interrupt may then leave the
     * file in the temporary directory, never in DIR. */
    (void)ssi_cleanup_add_path(path);
}

/* Remove every entry of dir (files only: the set has no subdirectories),
 * then dir itself. */
static void purge(const char *dir)
{
    char p[SSI_OUT_PATH_MAX];
    struct dirent *e;
    DIR *dp = opendir(dir);

    if (dp != NULL) {
        while ((e = readdir(dp)) != NULL) {
            if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
                continue;
            if (join(p, sizeof p, dir, e->d_name) == 0)
                unlink(p);
        }
        closedir(dp);
    }
    rmdir(dir);
}

/* Does DIR hold nothing but regular files whose names the new set has?
 * Only then may the whole directory be exchanged without losing a file
 * of the user's. */
static int only_ours(const ssi_outdir *d)
{
    char p[SSI_OUT_PATH_MAX], q[SSI_OUT_PATH_MAX];
    struct dirent *e;
    struct stat sb, cwd;
    DIR *dp;
    int ok = 1;

    /* Never exchange the working directory away from under the shell. */
    if (stat(".", &cwd) == 0 && stat(d->dir, &sb) == 0 &&
        cwd.st_dev == sb.st_dev && cwd.st_ino == sb.st_ino)
        return 0;
    dp = opendir(d->dir);
    if (dp == NULL)
        return 0;
    while (ok && (e = readdir(dp)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        ok = join(p, sizeof p, d->dir, e->d_name) == 0 &&
             join(q, sizeof q, d->tmp, e->d_name) == 0 &&
             lstat(p, &sb) == 0 && S_ISREG(sb.st_mode) &&
             lstat(q, &sb) == 0 && S_ISREG(sb.st_mode);
    }
    closedir(dp);
    return ok;
}

/* Move the files of d->tmp into DIR, index last (see outdir.h). */
static int move_files(const ssi_outdir *d, const char *index_name)
{
    char from[SSI_OUT_PATH_MAX], to[SSI_OUT_PATH_MAX];
    struct dirent *e;
    DIR *dp;

    if (join(to, sizeof to, d->dir, index_name) != 0 ||
        (unlink(to) != 0 && errno != ENOENT)) {
        fprintf(stderr, "ssi: figures: cannot remove '%s': %s\n", to,
                strerror(errno));
        return -1;
    }
    dp = opendir(d->tmp);
    if (dp == NULL) {
        fprintf(stderr, "ssi: figures: cannot read '%s': %s\n", d->tmp,
                strerror(errno));
        return -1;
    }
    while ((e = readdir(dp)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0 ||
            strcmp(e->d_name, index_name) == 0)
            continue;
        if (join(from, sizeof from, d->tmp, e->d_name) != 0 ||
            join(to, sizeof to, d->dir, e->d_name) != 0 ||
            rename(from, to) != 0) {
            fprintf(stderr, "ssi: figures: cannot move '%s' into '%s': %s\n",
                    e->d_name, d->dir, strerror(errno));
            closedir(dp);
            return -1;
        }
    }
    closedir(dp);
    if (join(from, sizeof from, d->tmp, index_name) != 0 ||
        join(to, sizeof to, d->dir, index_name) != 0 ||
        rename(from, to) != 0) {
        fprintf(stderr, "ssi: figures: cannot move '%s' into '%s': %s\n",
                index_name, d->dir, strerror(errno));
        return -1;
    }
    return 0;
}

int ssi_outdir_commit(ssi_outdir *d, const char *index_name)
{
    int rc = 0;

    if (!d->existed && rename(d->tmp, d->dir) == 0)
        goto done;
    /* (DIR appeared meanwhile: treat it as existing.) */
#ifdef RENAME_EXCHANGE
    if (!d->inside && only_ours(d) &&
        renameat2(AT_FDCWD, d->tmp, AT_FDCWD, d->dir, RENAME_EXCHANGE) == 0)
        goto done;  /* d->tmp now holds the old set: purged below */
#endif
    rc = move_files(d, index_name);
done:
    purge(d->tmp);
    ssi_cleanup_drop_under(d->tmp);
    d->slot = -1;
    return rc;
}

void ssi_outdir_abort(ssi_outdir *d)
{
    if (d->slot < 0 && d->tmp[0] == '\0')
        return;
    purge(d->tmp);
    ssi_cleanup_drop_under(d->tmp);
    d->slot = -1;
}
