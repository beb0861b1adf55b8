/*
 * ssi host: output files that never destroy what they should not touch
 * (see output.h): atomic replace for regular files only, direct writes to
 * devices, FIFOs and inherited descriptors, and the SIGINT/SIGTERM
 * clean-up of temporaries and children; and the CSV number format.
 */
#define _POSIX_C_SOURCE 200809L
#include "options.h"
#include "output.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

/* ======================================================================
 * Clean-up registry.  The handler may run between any two statements of
 * the main program, so slots change only with the two signals blocked,
 * and the handler uses async-signal-safe calls only.
 * ====================================================================== */

#define CLEANUP_MAX 512

static char *volatile cl_path[CLEANUP_MAX];
static volatile pid_t cl_pid[CLEANUP_MAX];
static volatile sig_atomic_t cl_used;     /* slots [0, cl_used) may be set */
static volatile pid_t cl_owner;           /* 0 until the handlers exist    */

static void on_signal(int sig)
{
    int i;

    /* A forked child between fork and exec must not remove our files. */
    if (getpid() == cl_owner) {
        /* Children first: a gnuplot still running would write its image
         * after the temporary was removed. */
        for (i = 0; i < cl_used; ++i)
            if (cl_pid[i] > 0)
                kill(cl_pid[i], SIGKILL);
        for (i = 0; i < cl_used; ++i)
            if (cl_pid[i] > 0)
                while (waitpid(cl_pid[i], NULL, 0) < 0 && errno == EINTR)
                    ;
        /* Files, then the directories they were in. */
        for (i = 0; i < cl_used; ++i)
            if (cl_path[i] != NULL)
                unlink(cl_path[i]);
        for (i = 0; i < cl_used; ++i)
            if (cl_path[i] != NULL)
                rmdir(cl_path[i]);
    }
    _exit(128 + sig);
}

static void block_signals(sigset_t *old)
{
    sigset_t s;

    sigemptyset(&s);
    sigaddset(&s, SIGINT);
    sigaddset(&s, SIGTERM);
    sigprocmask(SIG_BLOCK, &s, old);
}

static void install_handlers(void)
{
    static const int sigs[2] = {SIGINT, SIGTERM};
    struct sigaction sa, prev;
    int i;

    if (cl_owner != 0)
        return;
    cl_owner = getpid();
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaddset(&sa.sa_mask, SIGINT);
    sigaddset(&sa.sa_mask, SIGTERM);
    for (i = 0; i < 2; ++i) {
        /* A signal ignored at start (nohup, `cmd &` without job control)
         * stays ignored, as the caller asked. */
        if (sigaction(sigs[i], NULL, &prev) == 0 && prev.sa_handler == SIG_IGN)
            continue;
        sigaction(sigs[i], &sa, NULL);
    }
}

/* A free slot, with the signals blocked by the caller; -1 if full. */
static int free_slot(void)
{
    int i;

    for (i = 0; i < cl_used; ++i)
        if (cl_path[i] == NULL && cl_pid[i] == 0)
            return i;
    if (cl_used >= CLEANUP_MAX)
        return -1;
    return cl_used++;
}

int ssi_cleanup_add_path(const char *path)
{
    sigset_t old;
    char *copy = malloc(strlen(path) + 1);
    int slot;

    if (copy == NULL)
        return -1;
    strcpy(copy, path);
    install_handlers();
    block_signals(&old);
    slot = free_slot();
    if (slot >= 0)
        cl_path[slot] = copy;
    sigprocmask(SIG_SETMASK, &old, NULL);
    if (slot < 0)
        free(copy);
    return slot;
}

int ssi_cleanup_add_child(pid_t pid)
{
    sigset_t old;
    int slot;

    install_handlers();
    block_signals(&old);
    slot = free_slot();
    if (slot >= 0)
        cl_pid[slot] = pid;
    sigprocmask(SIG_SETMASK, &old, NULL);
    return slot;
}

void ssi_cleanup_drop(int slot)
{
    sigset_t old;
    char *p;

    if (slot < 0 || slot >= CLEANUP_MAX)
        return;
    block_signals(&old);
    p = cl_path[slot];
    cl_path[slot] = NULL;
    cl_pid[slot] = 0;
    sigprocmask(SIG_SETMASK, &old, NULL);
    free(p);
}

pid_t ssi_cleanup_fork(int *slot)
{
    sigset_t old;
    pid_t pid;

    install_handlers();
    block_signals(&old);
    fflush(NULL);
    pid = fork();
    if (pid == 0) {
        ssi_cleanup_in_child();
    } else if (pid > 0) {
        *slot = free_slot();
        if (*slot >= 0)
            cl_pid[*slot] = pid;
    }
    sigprocmask(SIG_SETMASK, &old, NULL);
    return pid;
}

void ssi_cleanup_drop_under(const char *dir)
{
    size_t n = strlen(dir);
    int i;

    for (i = 0; i < cl_used; ++i) {
        const char *p = cl_path[i];
        if (p != NULL && strncmp(p, dir, n) == 0 &&
            (p[n] == '\0' || p[n] == '/'))
            ssi_cleanup_drop(i);
    }
}

void ssi_cleanup_in_child(void)
{
    struct sigaction prev;

    cl_owner = -1;
    if (sigaction(SIGINT, NULL, &prev) == 0 && prev.sa_handler == on_signal)
        signal(SIGINT, SIG_DFL);
    if (sigaction(SIGTERM, NULL, &prev) == 0 && prev.sa_handler == on_signal)
        signal(SIGTERM, SIG_DFL);
}

/* ======================================================================
 * Output files
 * ====================================================================== */

/* errno of a failed stdio call, or EIO when stdio left it unset (the
 * error flag can outlive the errno of the write that set it). */
static const char *why(int err)
{
    return strerror(err != 0 ? err : EIO);
}

int ssi_stdout_finish(const char *prog, int status)
{
    int err;

    errno = 0;
    if (fflush(stdout) != 0 || ferror(stdout)) {
        err = errno;
        fprintf(stderr, "%s: error writing standard output: %s\n", prog,
                why(err));
        return 1;
    }
    return status;
}

/* The descriptor a name stands for (/dev/stdout, /dev/fd/3, ...), or -1:
 * such a path means "the file the caller redirected", so it is written
 * through that descriptor rather than reopened or replaced. */
static int fd_name(const char *path)
{
    static const char *const prefix[] = {"/dev/fd/", "/proc/self/fd/"};
    size_t i, n;
    char *end;
    long fd;

    if (strcmp(path, "/dev/stdout") == 0)
        return 1;
    if (strcmp(path, "/dev/stderr") == 0)
        return 2;
    for (i = 0; i < 2; ++i) {
        n = strlen(prefix[i]);
        if (strncmp(path, prefix[i], n) != 0 || path[n] < '0' ||
            path[n] > '9')
            continue;
        errno = 0;
        fd = strtol(path + n, &end, 10);
        if (*end == '\0' && errno == 0 && fd <= 0x7fffffffL)
            return (int)fd;
    }
    return -1;
}

/*
 * Follow symlinks from path to the file they name (which may not exist
 * yet: a dangling link creates its target, as `sort -o` does).  Returns 0
 * with the result in out, 1 if the chain passes through /proc (a magic
 * link to an open file, not a path to replace), or -1 with errno set.
 */
static int resolve_links(const char *path, char *out, size_t len)
{
    char cur[SSI_OUT_PATH_MAX], link[SSI_OUT_PATH_MAX], *slash;
    struct stat sb;
    ssize_t n;
    int hops;

    if (strlen(path) >= sizeof cur) {
        errno = ENAMETOOLONG;
        return -1;
    }
    strcpy(cur, path);
    for (hops = 0; hops < 40; ++hops) {
        if (strncmp(cur, "/proc/", 6) == 0)
            return 1;
        if (lstat(cur, &sb) != 0 || !S_ISLNK(sb.st_mode)) {
            /* missing or not a link: this is the file to write */
            if (strlen(cur) >= len) {
                errno = ENAMETOOLONG;
                return -1;
            }
            strcpy(out, cur);
            return 0;
        }
        n = readlink(cur, link, sizeof link - 1);
        if (n < 0)
            return -1;
        link[n] = '\0';
        if (link[0] == '/') {
            strcpy(cur, link);
            continue;
        }
        /* relative: against the directory holding the link */
        slash = strrchr(cur, '/');
        if (slash == NULL) {
            strcpy(cur, link);
            continue;
        }
        slash[1] = '\0';
        if (strlen(cur) + (size_t)n >= sizeof cur) {
            errno = ENAMETOOLONG;
            return -1;
        }
        strcat(cur, link);
    }
    errno = ELOOP;
    return -1;
}

static int open_direct(ssi_out *o, int fd)
{
    if (fd < 0) {
        /* No O_TRUNC or O_CREAT: the node exists and is not a file. */
        fd = open(o->path, O_WRONLY | O_NOCTTY);
        if (fd < 0) {
            fprintf(stderr, "ssi: cannot write '%s': %s\n", o->path,
                    strerror(errno));
            return -1;
        }
    }
    o->fp = fdopen(fd, "w");
    if (o->fp == NULL) {
        fprintf(stderr, "ssi: cannot write '%s': %s\n", o->path,
                strerror(errno));
        close(fd);
        return -1;
    }
    o->direct = 1;
    return 0;
}

int ssi_out_open(ssi_out *o, const char *path)
{
    struct stat sb;
    int fd, r, have_old;

    memset(o, 0, sizeof *o);
    o->slot = -1;
    if (path == NULL || strcmp(path, "-") == 0) {
        o->fp = stdout;
        o->is_stdout = 1;
        return 0;
    }
    if (strlen(path) >= sizeof o->path) {
        fprintf(stderr, "ssi: --output: path too long: '%s'\n", path);
        return -1;
    }
    strcpy(o->path, path);

    fd = fd_name(path);
    if (fd >= 0) {
        int dupfd = dup(fd);
        if (dupfd < 0) {
            fprintf(stderr, "ssi: cannot write '%s': %s\n", path,
                    strerror(errno));
            return -1;
        }
        return open_direct(o, dupfd);
    }
    if (stat(path, &sb) == 0 && !S_ISREG(sb.st_mode))
        return open_direct(o, -1);

    r = resolve_links(path, o->target, sizeof o->target - 32);
    if (r == 1)
        return open_direct(o, -1);
    if (r != 0) {
        fprintf(stderr, "ssi: cannot write '%s': %s\n", path, strerror(errno));
        return -1;
    }
    have_old = stat(o->target, &sb) == 0 && S_ISREG(sb.st_mode);
    r = snprintf(o->tmp, sizeof o->tmp, "%s.tmp.%ld", o->target,
                 (long)getpid());
    if (r < 0 || (size_t)r >= sizeof o->tmp) {
        fprintf(stderr, "ssi: --output: path too long: '%s'\n", path);
        return -1;
    }
    /* Registered before it exists, so no signal can orphan it. */
    o->slot = ssi_cleanup_add_path(o->tmp);
    /* O_EXCL: never write through a file or link someone left there. */
    fd = open(o->tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0) {
        /* the path the user gave; the temporary only when it is in the way */
        if (errno == EEXIST)
            fprintf(stderr, "ssi: cannot write '%s': its temporary '%s' exists\n", path,
                    o->tmp);
        else
            fprintf(stderr, "ssi: cannot write '%s': %s\n", path, strerror(errno));
        ssi_cleanup_drop(o->slot);
        return -1;
    }
    /* The replacement keeps the old file's permissions, as an editor's
     * save would; failing that (not our file) the umask's are fine. */
    if (have_old)
        (void)fchmod(fd, sb.st_mode & 07777);
    o->fp = fdopen(fd, "w");
    if (o->fp == NULL) {
        fprintf(stderr, "ssi: cannot write '%s': %s\n", o->tmp,
                strerror(errno));
        close(fd);
        remove(o->tmp);
        ssi_cleanup_drop(o->slot);
        return -1;
    }
    return 0;
}

/* The directory entry of a rename survives a crash only once the
 * directory is synced; some file systems refuse, which costs nothing. */
static void sync_dir_of(const char *file)
{
    char dir[SSI_OUT_PATH_MAX];
    char *slash;
    int fd;

    strcpy(dir, file);
    slash = strrchr(dir, '/');
    if (slash == NULL)
        strcpy(dir, ".");
    else if (slash == dir)
        dir[1] = '\0';
    else
        *slash = '\0';
    fd = open(dir, O_RDONLY);
    if (fd >= 0) {
        (void)fsync(fd);
        close(fd);
    }
}

static void drop_tmp(ssi_out *o)
{
    if (o->tmp[0] != '\0')
        remove(o->tmp);
    ssi_cleanup_drop(o->slot);
    o->slot = -1;
}

int ssi_out_commit(ssi_out *o)
{
    int err;

    if (o->is_stdout)
        return ssi_stdout_finish("ssi", 0) == 0 ? 0 : -1;
    errno = 0;
    if (fflush(o->fp) != 0 || ferror(o->fp) ||
        (!o->direct && fsync(fileno(o->fp)) != 0))
        return ssi_out_fail(o);
    errno = 0;
    if (fclose(o->fp) != 0) {
        err = errno;
        o->fp = NULL;
        fprintf(stderr, "ssi: error writing '%s': %s\n", o->path, why(err));
        drop_tmp(o);
        return -1;
    }
    o->fp = NULL;
    if (o->direct)
        return 0;
    if (rename(o->tmp, o->target) != 0) {
        fprintf(stderr, "ssi: cannot rename '%s' to '%s': %s\n", o->tmp,
                o->target, strerror(errno));
        drop_tmp(o);
        return -1;
    }
    ssi_cleanup_drop(o->slot);
    o->slot = -1;
    sync_dir_of(o->target);
    return 0;
}

int ssi_out_fail(ssi_out *o)
{
    int err = errno;

    if (o->is_stdout) {
        fprintf(stderr, "ssi: error writing standard output: %s\n", why(err));
        return -1;
    }
    fprintf(stderr, "ssi: error writing '%s': %s\n", o->path, why(err));
    ssi_out_abort(o);
    return -1;
}

void ssi_out_abort(ssi_out *o)
{
    if (o->is_stdout || o->fp == NULL)
        return;
    fclose(o->fp);
    o->fp = NULL;
    if (!o->direct)
        drop_tmp(o);
}

void ssi_csv_num(FILE *fp, double x)
{
    char buf[40];

    if (isfinite(x)) {
        ssi_opt_format_double(buf, sizeof buf, x);
        fputs(buf, fp);
    }
}
